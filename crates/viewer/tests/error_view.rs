//! The error view renders the frame again with the f64 reference renderer on a background thread and reports
//! |GPU − reference|: on the default scene, at most 1/255 away from triangle edges (on them the two rasterisers
//! may break coverage ties differently, as the project's GPU-against-reference tests allow for).

mod common;

use std::time::{Duration, Instant};

use common::*;
use egui_kittest::kittest::Queryable;
use glint_viewer::ViewerState;

#[test]
fn the_error_view_on_the_default_scene_reports_at_most_one_255th() {
    let mut h = harness_serving_the_error_view(default_scene_app(), 1000.0, 700.0);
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
    assert!(saw_progress, "the progress was shown while the reference rendered");
    assert!(report.max <= 1.0, "max {}/255", report.max);
    assert_eq!(report.size, (WIDTH, HEIGHT));
    h.get_by_label_contains("|GPU − reference|: max");
}
