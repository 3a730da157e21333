//! What a frame costs for features a scene does not use: switched-off lights, spot cones, translucency. The same
//! sphere scene, timed in variants side by side in one run (median wall time of `Renderer::render`).

use std::fmt::Write as _;
use std::time::Instant;

use glam::{DVec3, DVec4};
use glint_render::Renderer;
use glint_scene::mesh::primitives;
use glint_scene::{Camera, Light, Material, ShadingMode, SpecularModel, Spot, Transform};

use super::measure::median;

/// One variant of the scene.
struct Variant {
    name: &'static str,
    lights: usize,
    enabled: usize,
    spot: bool,
    translucent: bool,
}

const VARIANTS: [Variant; 7] = [
    Variant {
        name: "1 point light",
        lights: 1,
        enabled: 1,
        spot: false,
        translucent: false,
    },
    Variant {
        name: "64 point lights, 63 switched off",
        lights: 64,
        enabled: 1,
        spot: false,
        translucent: false,
    },
    Variant {
        name: "64 point lights, all on",
        lights: 64,
        enabled: 64,
        spot: false,
        translucent: false,
    },
    Variant {
        name: "8 point lights",
        lights: 8,
        enabled: 8,
        spot: false,
        translucent: false,
    },
    Variant {
        name: "8 spot lights",
        lights: 8,
        enabled: 8,
        spot: true,
        translucent: false,
    },
    Variant {
        name: "opaque sphere",
        lights: 1,
        enabled: 1,
        spot: false,
        translucent: false,
    },
    Variant {
        name: "translucent sphere",
        lights: 1,
        enabled: 1,
        spot: false,
        translucent: true,
    },
];

fn scene(v: &Variant, size: u32) -> anyhow::Result<(bevy_app::App, bevy_ecs::entity::Entity)> {
    let mut app = crate::scene_app();
    let camera = Camera::perspective(0.7, 0.5, 20.0, size, size)?;
    let cam = app
        .world_mut()
        .spawn((
            camera,
            Transform::looking_at(DVec3::new(0.0, 0.5, 4.0), DVec3::ZERO, DVec3::Y)?,
        ))
        .id();
    let alpha = if v.translucent { 0.5 } else { 1.0 };
    let material = Material::new(
        DVec4::splat(0.1),
        DVec4::new(0.6, 0.4, 0.3, alpha),
        DVec4::splat(0.6),
        40.0,
        SpecularModel::Phong,
    )?;
    glint_scene::spawn_drawable(
        app.world_mut(),
        primitives::uv_sphere(64, 32)?,
        Transform::IDENTITY,
        material,
        ShadingMode::Phong,
    );
    for k in 0..v.lights {
        let angle = k as f64 / v.lights as f64 * std::f64::consts::TAU;
        let at = DVec3::new(2.0 * angle.cos(), 1.5, 2.0 + angle.sin());
        let mut light = Light::point().with_enabled(k < v.enabled);
        if v.spot {
            light = light.with_spot(Spot::new(-at, 0.6, 4.0)?)?;
        }
        app.world_mut().spawn((light, Transform::from_translation(at)));
    }
    app.update();
    Ok((app, cam))
}

/// Times every variant (`frames` timed frames after two warm-up frames) and returns the Markdown section.
pub fn features_markdown(renderer: &mut Renderer, size: u32, frames: usize) -> anyhow::Result<String> {
    let mut text = String::from("# What unused features cost\n\nThe same Phong-shaded sphere (64×32, one mesh) at ");
    writeln!(
        text,
        "{size}×{size} pixels, timed side by side in one run: median wall time of `Renderer::render` over {frames} \
         frames after two warm-up frames. A switched-off light is left out of the eye-space lights, so it costs \
         nothing; a scene without translucent objects draws no translucent pass.\n"
    )?;
    writeln!(
        text,
        "| scene | lights evaluated | draws | frame ms | CPU ms |\n|---|---|---|---|---|"
    )?;
    for v in &VARIANTS {
        let (app, camera) = scene(v, size)?;
        for _ in 0..2 {
            renderer.render(app.world(), camera)?;
        }
        let (mut wall, mut cpu) = (Vec::with_capacity(frames), Vec::with_capacity(frames));
        for _ in 0..frames {
            let t = Instant::now();
            renderer.render(app.world(), camera)?;
            wall.push(t.elapsed().as_secs_f64() * 1e3);
            cpu.push(renderer.last_stats().cpu().as_secs_f64() * 1e3);
        }
        let stats = renderer.last_stats();
        writeln!(
            text,
            "| {} | {} | {} | {:.2} | {:.3} |",
            v.name,
            stats.lights,
            stats.draws,
            median(&mut wall),
            median(&mut cpu)
        )?;
    }
    Ok(text)
}
