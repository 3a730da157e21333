//! A motion plugin of your own: a pendulum, in closed form like glint's `Spin` — the arm swings
//! θ(t) = θ₀·cos(√(g/L)·t) about its pivot — added to `MotionSystems::Animate`, so that propagation and the eye-space
//! systems see each frame's swing in that same frame. The bob is a child of the arm: the hierarchy carries it.
//! Writes `out/pendulum/` (or one animation: `--out pendulum.gif`).
//!
//! `cargo run --release --example pendulum`

use glam::{DQuat, DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

/// Swings its entity about `axis` through its local origin: θ(t) = `amplitude`·cos(√(g/`length`)·t).
#[derive(Component, Debug, Clone, Copy)]
#[require(Transform)]
struct Pendulum {
    /// Largest angle, radians.
    amplitude: f64,
    /// Arm length, metres (sets the period 2π·√(L/g)).
    length: f64,
    /// The swing axis (unit).
    axis: DVec3,
}

impl Pendulum {
    const GRAVITY: f64 = 9.81;

    /// The swing angle at scene time `t` seconds.
    fn angle_at(&self, t: f64) -> f64 {
        self.amplitude * ((Self::GRAVITY / self.length).sqrt() * t).cos()
    }
}

/// Writes every pendulum's rotation for the scene time. Reads `SceneTime`, `Pendulum`; writes `Transform`.
/// Set: `MotionSystems::Animate`.
fn swing_pendulums(time: Res<SceneTime>, mut pendulums: Query<(&Pendulum, &mut Transform)>) {
    for (pendulum, mut transform) in &mut pendulums {
        transform.rotation = DQuat::from_axis_angle(pendulum.axis, pendulum.angle_at(time.elapsed()));
    }
}

/// The plugin: one system, in the set where motions go.
struct PendulumPlugin;

impl Plugin for PendulumPlugin {
    fn build(&self, app: &mut App) {
        app.add_systems(PostUpdate, swing_pendulums.in_set(MotionSystems::Animate));
    }
}

fn main() -> anyhow::Result<()> {
    let mut app = headless_app();
    app.add_plugins(PendulumPlugin);
    let cam = spawn_example_camera(&mut app, DVec3::new(0.0, 0.5, 6.0))?;
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(2.0, 3.0, 4.0)));
    let length = 2.0;
    let arm = app
        .world_mut()
        .spawn((
            Transform::from_xyz(0.0, 2.0, 0.0),
            Pendulum {
                amplitude: 0.6,
                length,
                axis: DVec3::Z,
            },
        ))
        .id();
    let brass = Material::new(
        DVec4::new(0.2, 0.15, 0.05, 1.0),
        DVec4::new(0.8, 0.6, 0.2, 1.0),
        DVec4::splat(0.9),
        60.0,
        SpecularModel::BlinnPhong,
    )?;
    let rod = spawn_drawable(
        app.world_mut(),
        primitives::cube(),
        Transform::from_xyz(0.0, -length / 2.0, 0.0).with_scale(DVec3::new(0.02, length / 2.0, 0.02)),
        brass,
        ShadingMode::Gouraud,
    );
    let bob = spawn_drawable(
        app.world_mut(),
        primitives::uv_sphere(32, 16)?,
        Transform::from_xyz(0.0, -length, 0.0).with_scale(DVec3::splat(0.3)),
        brass,
        ShadingMode::Phong,
    );
    app.world_mut().entity_mut(rod).insert(ChildOf(arm));
    app.world_mut().entity_mut(bob).insert(ChildOf(arm));
    // One period, 2π·√(L/g) ≈ 2.84 s, in 24 frames.
    record_example(&mut app, cam, "pendulum", 24, 24.0 / 2.84)
}
