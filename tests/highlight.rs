//! On a coarse sphere, Phong shading shows the highlight where the exact surface has it, while Gouraud shading,
//! which lights only the vertices, misses it (the seed's comparison of the two).

mod common;

use common::*;
use glam::{DVec3, DVec4};
use glint_motion::ViewMatrices;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;
use image::RgbaImage;

/// The exact highlight: the point p of the unit sphere (θ = 75°, φ = 285°, midway between the vertices of a
/// 12 × 6 sphere) where the reflection of the light is the view direction.
fn exact_highlight(eye: DVec3) -> (DVec3, DVec3) {
    let (theta, phi) = (75f64.to_radians(), 285f64.to_radians());
    let p = DVec3::new(theta.sin() * phi.cos(), theta.cos(), -theta.sin() * phi.sin());
    let v = (eye - p).normalize();
    let towards_light = 2.0 * p.dot(v) * p - v;
    (p, towards_light)
}

fn to_pixel(matrices: &ViewMatrices, p: DVec3) -> (f64, f64) {
    let clip = matrices.projection * (matrices.view.transform_point3(p)).extend(1.0);
    let ndc = clip.truncate() / clip.w;
    (
        (ndc.x + 1.0) / 2.0 * f64::from(WIDTH),
        (1.0 - ndc.y) / 2.0 * f64::from(HEIGHT),
    )
}

/// The brightest pixel by its dimmest channel (a white highlight on a dark red material).
fn brightest(image: &RgbaImage) -> ((f64, f64), u8) {
    let (mut best, mut at) = (0u8, (0.0, 0.0));
    for (x, y, p) in image.enumerate_pixels() {
        let v = p.0[..3].iter().copied().min().unwrap_or(0);
        if v > best {
            best = v;
            at = (f64::from(x) + 0.5, f64::from(y) + 0.5);
        }
    }
    (at, best)
}

fn phong_shows_the_highlight_at_the_exact_position_where_gouraud_misses_it() {
    let eye = DVec3::new(0.0, 0.0, 4.0);
    let (p, towards_light) = exact_highlight(eye);
    let material = Material::new(
        DVec4::new(0.1, 0.0, 0.0, 1.0),
        DVec4::new(0.4, 0.05, 0.05, 1.0),
        DVec4::ONE,
        60.0,
        SpecularModel::Phong,
    )
    .unwrap();
    let mut renderer = gpu();
    let mut results = Vec::new();
    for mode in [ShadingMode::Phong, ShadingMode::Gouraud] {
        let (mut app, camera) = app_with_camera(eye);
        spawn_object(
            &mut app,
            primitives::uv_sphere(12, 6).unwrap(),
            Transform::IDENTITY,
            material,
            mode,
        );
        app.world_mut().spawn(Light::directional(towards_light).unwrap());
        app.update();
        let image = renderer.render(app.world(), camera).unwrap();
        let exact = to_pixel(app.world().get::<ViewMatrices>(camera).unwrap(), p);
        let (at, peak) = brightest(&image);
        let distance = ((at.0 - exact.0).powi(2) + (at.1 - exact.1).powi(2)).sqrt();
        let there = image.get_pixel(exact.0 as u32, exact.1 as u32).0;
        println!(
            "{mode:?}: exact highlight at ({:.1}, {:.1}); brightest pixel {peak} at ({:.1}, {:.1}), {distance:.1} px away; \
             pixel at the exact point {there:?}",
            exact.0, exact.1, at.0, at.1
        );
        results.push((distance, peak, there));
    }
    let (phong, gouraud) = (results[0], results[1]);
    assert!(
        phong.0 <= 6.0,
        "Phong's highlight lies within 6 px of the exact one ({:.1} px)",
        phong.0
    );
    assert!(phong.1 >= 200, "Phong's highlight is nearly white ({})", phong.1);
    let gouraud_there = gouraud.2[..3].iter().copied().min().unwrap();
    let phong_there = phong.2[..3].iter().copied().min().unwrap();
    assert!(
        phong_there >= 150 && gouraud_there <= 60,
        "at the exact highlight Phong is bright ({phong_there}) and Gouraud shows none ({gouraud_there})"
    );
}

on_each_backend!(phong_shows_the_highlight_at_the_exact_position_where_gouraud_misses_it,);
