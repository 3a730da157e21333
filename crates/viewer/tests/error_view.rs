//! The error view renders the frame again with the f64 reference renderer on a background thread and reports
//! |GPU − reference|: on the default scene, at most 1/255 away from triangle edges (on them the two rasterisers
//! may break coverage ties differently, as the project's GPU-against-reference tests allow for).

mod common;

use std::time::{Duration, Instant};

use common::*;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use glint_viewer::ViewerState;

/// Opens the error view on `app` and waits for its report: the largest difference away from edges (1/255), the
/// image size, whether the progress was shown meanwhile, and the harness.
fn error_view_report(app: bevy_app::App) -> (f64, (u32, u32), bool, Harness<'static, bevy_app::App>) {
    let mut h = harness_serving_the_error_view(app, 1000.0, 700.0);
    h.run();
    h.get_by_label("Error view").click();
    let started = Instant::now();
    let mut saw_progress = false;
    loop {
        h.step();
        saw_progress |= h.query_by_label_contains("rendering the f64 reference").is_some();
        let done = h.state().world().resource::<ViewerState>().error_view.result.is_some();
        if done {
            break;
        }
        assert!(started.elapsed() < Duration::from_secs(300), "the reference finished");
        std::thread::sleep(Duration::from_millis(20));
    }
    h.step();
    h.step();
    let view = &h.state().world().resource::<ViewerState>().error_view;
    let report = match view.result.as_ref() {
        Some(Ok(report)) => report.clone(),
        other => panic!("the comparison failed: {other:?}"),
    };
    println!(
        "away from edges: max {} p99 {} RMSE {:.4}; every pixel: max {}; in 1/255 over {:?} ({:?} pixels \
         compared); progress shown: {saw_progress}",
        report.max, report.p99, report.rmse, report.max_all, report.size, report.pixels
    );
    (report.max, report.size, saw_progress, h)
}

#[test]
fn the_error_view_on_the_default_scene_reports_at_most_one_255th() {
    let (max, size, saw_progress, h) = error_view_report(default_scene_app());
    assert!(saw_progress, "the progress was shown while the reference rendered");
    assert!(max <= 1.0, "max {max}/255");
    assert_eq!(size, (WIDTH, HEIGHT));
    h.get_by_label_contains("|GPU − reference|: max");
}

#[test]
fn the_error_view_shades_a_sphere_on_its_exact_surface_as_the_gpu_does() {
    // The default scene's sphere in Phong shading under MaxError: drawn with a hull, lit on the exact sphere. The
    // reference's copy of the frame must carry that choice, or it shades the hull by interpolation.
    let mut app = default_scene_app();
    let sphere = named(&mut app, "flat sphere");
    app.world_mut()
        .entity_mut(sphere)
        .insert(glint_scene::ShadingMode::Phong);
    let camera = named(&mut app, "camera");
    let settings = *app.world().get::<glint_scene::Camera>(camera).unwrap();
    let bounded = settings
        .with_detail(glint_scene::Detail::max_error(1.0 / 255.0).unwrap())
        .unwrap();
    app.world_mut().entity_mut(camera).insert(bounded);
    glint_viewer::frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    let chosen = *app.world().get::<glint_motion::ChosenDetail>(sphere).unwrap();
    assert!(chosen.exact_surface, "{chosen:?}");
    let (max, ..) = error_view_report(app);
    assert!(max <= 1.0, "max {max}/255");
}
