//! Picking agrees with what is drawn: the f64 ray through a pixel's centre hits the object the reference renderer
//! drew there, and nothing where it drew the background (pixels away from silhouettes).

mod common;

use common::*;
use glam::DVec2;
use glint_motion::ModelViews;
use glint_viewer::pick::{camera_ray, pick};

#[test]
fn the_ray_through_a_pixel_hits_the_object_drawn_there() {
    let mut app = default_scene_app();
    let camera = glint_viewer::state::viewport_camera(app.world_mut()).expect("a camera");
    let reference = glint_reference::render(app.world(), camera).expect("the reference renders");
    let views: Vec<_> = app
        .world()
        .get::<ModelViews>(camera)
        .expect("model views")
        .views()
        .iter()
        .map(|v| v.entity)
        .collect();
    let (w, h) = (reference.width as usize, reference.height as usize);
    let object = |x: usize, y: usize| reference.object[y * w + x];
    let (mut checked, mut background) = (0, 0);
    for y in (1..h - 1).step_by(3) {
        for x in (1..w - 1).step_by(3) {
            let own = object(x, y);
            if !(y - 1..=y + 1).all(|ny| (x - 1..=x + 1).all(|nx| object(nx, ny) == own)) {
                continue;
            }
            let ndc = DVec2::new(
                (x as f64 + 0.5) / w as f64 * 2.0 - 1.0,
                1.0 - (y as f64 + 0.5) / h as f64 * 2.0,
            );
            let ray = camera_ray(app.world(), camera, ndc).expect("a ray");
            let hit = pick(app.world_mut(), &ray).map(|(e, _)| e);
            let drawn = own.map(|i| views[i as usize]);
            assert_eq!(hit, drawn, "pixel ({x}, {y})");
            if drawn.is_some() {
                checked += 1;
            } else {
                background += 1;
            }
        }
    }
    println!("{checked} object pixels and {background} background pixels picked right");
    assert!(checked > 100 && background > 100);
}
