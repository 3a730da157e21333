//! A system of your own that changes a light every frame: a candle whose diffuse colour flickers — a sum of sines at
//! unrelated frequencies of the scene time, so every frame is reproducible — running in `MotionSystems::Animate`,
//! before the eye-space systems read the lights. Writes `out/candle/` (or one animation: `--out candle.gif`).
//!
//! `cargo run --release --example candle`

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

/// Flickers its entity's light's diffuse (and specular) colour around `base` by up to ±`depth` of it.
#[derive(Component, Debug, Clone, Copy)]
struct Flicker {
    base: DVec4,
    depth: f64,
}

impl Flicker {
    /// The brightness factor at scene time `t`: 1 ± `depth`, never the same twice in a short while.
    fn factor_at(&self, t: f64) -> f64 {
        let wobble = (7.3 * t).sin() * 0.5 + (13.1 * t + 1.0).sin() * 0.3 + (29.7 * t + 2.0).sin() * 0.2;
        1.0 + self.depth * wobble
    }
}

/// Writes every flickering light's colours for the scene time. Reads `SceneTime`, `Flicker`; writes `Light`.
/// Set: `MotionSystems::Animate` (lights are read in `MotionSystems::EyeSpace`).
fn flicker_candles(time: Res<SceneTime>, mut candles: Query<(&Flicker, &mut Light)>) {
    for (flicker, mut light) in &mut candles {
        let colour = flicker.base * flicker.factor_at(time.elapsed());
        let colour = colour.with_w(flicker.base.w);
        if let Ok(lit) = light.with_colours(light.ambient(), colour, colour * 0.5) {
            *light = lit;
        }
    }
}

struct CandlePlugin;

impl Plugin for CandlePlugin {
    fn build(&self, app: &mut App) {
        app.add_systems(PostUpdate, flicker_candles.in_set(MotionSystems::Animate));
    }
}

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    app.add_plugins(CandlePlugin);
    let cam = spawn_example_camera(&mut app, DVec3::new(0.0, 1.5, 5.0))?;
    let flame = DVec4::new(1.0, 0.7, 0.35, 1.0);
    let candle_light = Light::point()
        .with_colours(DVec4::new(0.05, 0.04, 0.03, 1.0), flame, flame * 0.5)?
        .with_attenuation(Attenuation::new(1.0, 0.2, 0.1)?);
    app.world_mut().spawn((
        candle_light,
        Flicker {
            base: flame,
            depth: 0.25,
        },
        Transform::from_xyz(0.0, 0.9, 0.0),
    ));
    let wax = Material::new(
        DVec4::new(0.3, 0.28, 0.25, 1.0),
        DVec4::new(0.9, 0.85, 0.75, 1.0),
        DVec4::splat(0.3),
        12.0,
        SpecularModel::Phong,
    )?;
    spawn_drawable(
        app.world_mut(),
        primitives::uv_sphere(32, 16)?,
        Transform::from_xyz(-1.2, 0.0, 0.0).with_scale(DVec3::splat(0.6)),
        wax,
        ShadingMode::Phong,
    );
    spawn_drawable(
        app.world_mut(),
        primitives::torus(0.5, 0.2, 48, 24)?,
        Transform::from_xyz(1.2, 0.0, 0.0),
        wax,
        ShadingMode::Gouraud,
    );
    spawn_drawable(
        app.world_mut(),
        primitives::plane(8.0, 8)?,
        Transform::from_xyz(0.0, -0.6, 0.0),
        wax,
        ShadingMode::Phong,
    );
    record_example(&mut app, cam, "candle", 24, 12.0)
}
