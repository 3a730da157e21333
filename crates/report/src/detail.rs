//! Error-bounded detail against fixed tessellations: a row of spheres and tori receding from the camera (the
//! nearest a quarter of the image across, the farthest a few pixels), drawn in each shading mode with every
//! primitive at one fixed detail level, and with `Detail::MaxError` at 1/255, 2/255 and 4/255 choosing each one's
//! level; frame time on the GPU, triangles drawn, and the error against the exact reference (`crate::model_error`).

use std::fmt::Write as _;
use std::time::Instant;

use crate::detail_probe::{exact_surface, probe_material};
use crate::model_error::model_error;
use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DQuat, DVec3, DVec4};
use glint_motion::DetailStats;
use glint_render::Renderer;
use glint_scene::{
    AnalyticPrimitive, Attenuation, Camera, Detail, Light, Meshes, PrimitiveShape, ShadingMode, Transform,
};

use super::measure::median;

/// How a row is tessellated.
#[derive(Debug, Clone, Copy)]
enum Setting {
    /// Every primitive at this detail level.
    Fixed(u8),
    /// `Detail::MaxError` of this many 1/255 steps.
    Bound(f64),
}

/// The row of primitives (the nearest a quarter of the image across) and its camera, systems run once.
fn row(size: u32, mode: ShadingMode, setting: Setting) -> anyhow::Result<(App, Entity)> {
    let mut app = crate::scene_app();
    let detail = match setting {
        Setting::Fixed(_) => Detail::Fixed,
        Setting::Bound(steps) => Detail::max_error(steps / 255.0)?,
    };
    let camera = Camera::perspective(0.8, 0.1, 300.0, size, size)?.with_detail(detail)?;
    let camera = app.world_mut().spawn((camera, Transform::IDENTITY)).id();
    let material = probe_material(0.7, 60.0)?;
    let primitives = [
        AnalyticPrimitive::sphere(32, 16)?,
        AnalyticPrimitive::torus(1.0, 0.4, 32, 32)?,
    ];
    // (direction x, direction y, depth): each one twice as far as the last, spread over the image so that they
    // hardly overlap; projected radii from a quarter of the image's width to a few pixels.
    let placements = [
        (-0.15, -0.15, 4.0),
        (0.2, 0.17, 7.0),
        (0.25, -0.25, 14.0),
        (-0.3, 0.28, 28.0),
        (0.0, 0.33, 56.0),
        (0.33, 0.0, 112.0),
    ];
    for (i, (x, y, depth)) in placements.into_iter().enumerate() {
        let primitive = primitives[i % 2];
        let at = DVec3::new(x * depth, y * depth, -depth);
        let rotation = match primitive.shape() {
            PrimitiveShape::Torus { .. } => DQuat::from_rotation_x(1.0),
            _ => DQuat::IDENTITY,
        };
        let tessellation = match setting {
            Setting::Fixed(level) => primitive.shape().level_tessellation(level),
            Setting::Bound(_) => primitive.authored(),
        };
        let mesh = primitive.shape().mesh(tessellation)?;
        let handle = app.world_mut().resource_mut::<Meshes>().add(mesh);
        let pose = Transform::from_translation(at).with_rotation(rotation);
        app.world_mut()
            .spawn((handle, pose, material, mode, primitive, exact_surface(&primitive)));
    }
    let light = Light::point()
        .with_colours(DVec4::ZERO, DVec4::new(1.2, 1.2, 1.2, 1.0), DVec4::ONE)?
        .with_attenuation(Attenuation::new(1.0, 0.0, 0.0)?);
    app.world_mut()
        .spawn((light, Transform::from_translation(DVec3::new(2.0, 2.4, 2.5))));
    app.update();
    Ok((app, camera))
}

/// One row of the table.
struct Measured {
    setting: Setting,
    triangles: u64,
    ms: f64,
    max: f64,
    p99: f64,
    unmet: usize,
}

fn measure(
    renderer: &mut Renderer,
    size: u32,
    mode: ShadingMode,
    setting: Setting,
    frames: usize,
) -> anyhow::Result<Measured> {
    let (app, camera) = row(size, mode, setting)?;
    let world = app.world();
    let meshes = world.resource::<Meshes>();
    let triangles = meshes
        .iter()
        .map(|(handle, mesh)| mesh.triangle_count() as u64 * u64::from(meshes.users(handle)))
        .sum();
    let mut image = renderer.render(world, camera)?;
    let mut times = Vec::with_capacity(frames);
    for _ in 0..frames {
        let t = Instant::now();
        image = renderer.render(world, camera)?;
        times.push(renderer.last_stats().gpu_pass.unwrap_or(t.elapsed()).as_secs_f64() * 1e3);
    }
    let exact = glint_reference::render_exact(world, camera)?;
    let error = model_error(&image, &exact, [0, 0, 0])?;
    Ok(Measured {
        setting,
        triangles,
        ms: median(&mut times),
        max: error.stats.max,
        p99: error.stats.p99,
        unmet: world.resource::<DetailStats>().unmet,
    })
}

fn setting_text(setting: Setting) -> String {
    match setting {
        Setting::Fixed(level) => {
            let s = PrimitiveShape::Sphere.level_tessellation(level);
            let t = PrimitiveShape::Torus { major: 1.0, minor: 0.4 }.level_tessellation(level);
            format!("fixed {}×{} (torus {}×{})", s.0, s.1, t.0, t.1)
        }
        Setting::Bound(steps) => format!("MaxError({steps}/255)"),
    }
}

/// The section's Markdown: per shading mode, fixed levels and bounds, `frames` timed frames each; `quick`: Phong
/// only (Gouraud's and flat's tight bounds take meshes of millions of triangles), two fixed levels.
pub fn detail_markdown(renderer: &mut Renderer, size: u32, frames: usize, quick: bool) -> anyhow::Result<String> {
    let (modes, levels): (&[ShadingMode], &[u8]) = if quick {
        (&[ShadingMode::Phong], &[2, 4])
    } else {
        (&ShadingMode::ALL, &[1, 2, 4, 6])
    };
    let mut md = String::from("# Error-bounded detail\n\n");
    let _ = writeln!(
        md,
        "Six shiny primitives (spheres and tori alternating, specular 0.7 at shininess 60, one point light) in a row \
         from 4 to 112 units away, {size}×{size} pixels: every primitive at one fixed tessellation, or `Detail::MaxError` \
         choosing each one's from its projected size, material and shading mode (`glint_motion::detail::laws`). \
         Frame time is the median of {frames} frames' render-pass GPU time (wall time where the adapter has no \
         timestamps); error is `glint report`'s metric against the exact reference, in 1/255 units; `unmet` counts \
         the primitives whose bound no level can meet (`glint_motion::detail::laws::choose_level` says which level \
         they get then). Spheres in Phong shading under `MaxError` are drawn on their exact surface \
         (`glint_motion::detail::exact_surface`).\n"
    );
    for &mode in modes {
        let _ = writeln!(md, "## {}\n", mode.name());
        md.push_str("| detail | triangles | ms | max | p99 | unmet |\n|---|--:|--:|--:|--:|--:|\n");
        let settings = levels
            .iter()
            .map(|&l| Setting::Fixed(l))
            .chain([1.0, 2.0, 4.0].map(Setting::Bound));
        for setting in settings {
            let m = measure(renderer, size, mode, setting, frames)?;
            let _ = writeln!(
                md,
                "| {} | {} | {:.2} | {} | {} | {} |",
                setting_text(m.setting),
                m.triangles,
                m.ms,
                m.max,
                m.p99,
                if matches!(m.setting, Setting::Fixed(_)) {
                    "–".to_string()
                } else {
                    m.unmet.to_string()
                }
            );
        }
        md.push('\n');
    }
    Ok(md)
}
