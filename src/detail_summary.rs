//! What error-bounded detail chose in a world, as text (`glint inspect SCENE.ron`): each camera's setting, each
//! analytic primitive's tessellation, whether it is shaded on its exact surface and whether its bound is met, and the totals of `DetailStats`.

use std::fmt::Write as _;

use bevy_ecs::world::World;
use glint_motion::{ChosenDetail, DetailStats};
use glint_scene::{AnalyticPrimitive, Camera, Detail, ShadingMode};

/// The summary of `world` after its systems ran: one line per camera, one per analytic primitive, then the totals.
pub fn detail_summary(world: &mut World) -> String {
    let mut out = String::new();
    let mut cameras = world.query::<&Camera>();
    for camera in cameras.iter(world) {
        let setting = match camera.detail() {
            Detail::Fixed => "Fixed (meshes as given)".to_string(),
            Detail::MaxError(e) => format!(
                "MaxError({e}): {}/255 in whole steps",
                glint_motion::detail::laws::whole_steps(e)
            ),
        };
        let _ = writeln!(out, "camera: detail {setting}");
    }
    let mut primitives = world.query::<(
        bevy_ecs::entity::Entity,
        &AnalyticPrimitive,
        &ShadingMode,
        Option<&ChosenDetail>,
    )>();
    for (entity, primitive, mode, chosen) in primitives.iter(world) {
        let authored = primitive.authored();
        let choice = match chosen {
            None => format!("{}×{} as authored", authored.0, authored.1),
            Some(c) => format!(
                "level {} ({}×{}){}{}",
                c.level,
                c.tessellation.0,
                c.tessellation.1,
                if c.exact_surface {
                    ", shaded on the exact surface"
                } else {
                    ""
                },
                if c.met { "" } else { ", bound NOT met" }
            ),
        };
        let _ = writeln!(out, "{entity}: {:?}, {}: {choice}", primitive.shape(), mode.name());
    }
    if let Some(stats) = world.get_resource::<DetailStats>() {
        let _ = writeln!(
            out,
            "detail: {} primitives, {} triangles, {} unmet, {} without a law (authored tessellation)",
            stats.primitives, stats.triangles, stats.unmet, stats.unbounded
        );
    }
    out
}
