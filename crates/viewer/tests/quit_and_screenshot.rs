//! Closing the window with unsaved edits asks first (quit without saving, or cancel); a screenshot writes the
//! viewport camera's frame as a PNG.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;
use glint_viewer::ViewerState;
use glint_viewer::screenshot::write_screenshot;

#[test]
fn quitting_with_unsaved_edits_asks_first() {
    let mut h = harness(default_scene_app(), 1000.0, 700.0);
    h.run();
    {
        let mut state = h.state_mut().world_mut().resource_mut::<ViewerState>();
        state.edited = true;
        state.quit_asked = true;
    }
    h.run();
    h.get_by_label("Unsaved edits");
    h.get_by_label("Cancel").click();
    h.run();
    let state = h.state().world().resource::<ViewerState>();
    assert!(
        !state.quit_asked && !state.quit_confirmed,
        "cancelled: the viewer stays"
    );
    assert!(h.query_by_label("Unsaved edits").is_none());
    h.state_mut().world_mut().resource_mut::<ViewerState>().quit_asked = true;
    h.run();
    h.get_by_label("Quit without saving").click();
    h.run();
    assert!(h.state().world().resource::<ViewerState>().quit_confirmed);
}

#[test]
fn a_screenshot_is_the_viewport_cameras_frame() {
    let mut renderer = gpu();
    let mut app = default_scene_app();
    let dir = tempfile::tempdir().expect("a temporary folder");
    let camera = glint_viewer::state::viewport_camera(app.world_mut()).expect("a camera");
    let first = write_screenshot(&mut renderer, app.world(), camera, dir.path()).expect("written");
    let second = write_screenshot(&mut renderer, app.world(), camera, dir.path()).expect("written");
    assert_ne!(first, second, "a screenshot never overwrites another");
    let image = image::open(&first).expect("a PNG").to_rgba8();
    // The screenshot's frame and this one may light an object in its draw or read it from the 16-bit lighting
    // cache: a pixel may round to the neighbouring level, nothing more.
    let frame = viewport_image(&mut renderer, &mut app);
    assert_eq!(image.dimensions(), frame.dimensions());
    let most = image
        .pixels()
        .zip(frame.pixels())
        .flat_map(|(p, q)| p.0.iter().zip(q.0).map(|(x, y)| x.abs_diff(y)).collect::<Vec<_>>())
        .max();
    assert!(
        most <= Some(1),
        "the screenshot differs from the frame by {most:?} levels"
    );
}
