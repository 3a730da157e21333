//! A snapshot of the viewer's panels on the default scene with the cube selected (the stats panel, whose numbers
//! are timings, closed). `UPDATE_SNAPSHOTS=1 cargo test -p glint_viewer --test panels_snapshot` writes it anew
//! into `tests/snapshots/`.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;
use glint_viewer::{Panels, ViewerState};

#[test]
fn the_panels_look_as_they_did() {
    let mut app = default_scene_app();
    app.world_mut().resource_mut::<ViewerState>().panels = Panels {
        stats: false,
        ..Panels::default()
    };
    let mut h = harness(app, 820.0, 560.0);
    h.run();
    h.get_by_label("phong cube").click();
    h.run();
    h.snapshot("viewer_panels");
}
