//! Error-bounded detail: for every camera whose `Detail` is `MaxError(e)`, each [`AnalyticPrimitive`] is drawn at
//! the coarsest cached tessellation whose predicted model error (the [`laws`]) is within `e`, given its projected
//! size, its material and lights, and its shading mode. glTF and other meshes keep their own tessellation, and
//! with `Detail::Fixed` on every camera nothing changes (a primitive switched before gets its authored mesh back).
//!
//! The choice is a mesh-handle swap ([`choose_detail_levels`], set [`crate::MotionSystems::Detail`]): the
//! renderers key meshes by handle, so they draw the new tessellation like any changed mesh, and
//! `compute_model_views` sees the change (`Changed<MeshHandle>`). Variants are cached in [`DetailMeshes`] and shared
//! by every drawable; a variant no drawable uses is freed by the `Meshes` store's lifetime rule.

mod cache;
pub mod laws;
mod projection;

use bevy_ecs::prelude::*;

use crate::{frustum_planes, in_view};
use glint_scene::{
    AnalyticPrimitive, Camera, GlobalTransform, Light, Material, MeshHandle, Meshes, ShadingMode, Tessellation,
};

pub use cache::DetailMeshes;
pub use laws::{Gains, LevelChoice, choose_level, exact_surface, predicted_error};
pub use projection::projected_radius_px;

/// What error-bounded detail chose for a drawable (absent while every camera is `Detail::Fixed`).
#[derive(Component, Debug, Clone, Copy, PartialEq)]
pub struct ChosenDetail {
    /// The detail level, 0 (coarsest) to `DETAIL_LEVELS − 1`.
    pub level: u8,
    /// Its tessellation.
    pub tessellation: Tessellation,
    /// Whether the bound is predicted to hold; false where no level can meet it (flat shading at tight bounds, a
    /// bound below 1/255, a shiny Gouraud primitive large on screen): see `laws::choose_level` for the level
    /// given then.
    pub met: bool,
    /// Whether the renderers shade it with its exact surface per fragment ([`laws::exact_surface`]: a sphere in
    /// Phong shading): each fragment lit where its pixel's ray meets the sphere, with the exact normal.
    pub exact_surface: bool,
}

/// Whether the renderers draw `entity` on its exact sphere (`Variant::exact_sphere` on the GPU, `ExactSphere` in the
/// f64 reference): error-bounded detail chose so ([`ChosenDetail::exact_surface`]) and it is in Phong shading.
pub fn draws_exact_sphere(world: &bevy_ecs::world::World, entity: Entity) -> bool {
    world.get::<ShadingMode>(entity) == Some(&ShadingMode::Phong)
        && world.get::<ChosenDetail>(entity).is_some_and(|c| c.exact_surface)
}

/// What error-bounded detail did in the last frame it ran.
#[derive(Resource, Debug, Clone, Default, PartialEq)]
pub struct DetailStats {
    /// Analytic primitives given a level.
    pub primitives: usize,
    /// Of those, the ones whose bound no level can meet (`ChosenDetail::met` false).
    pub unmet: usize,
    /// Triangles of the chosen tessellations, summed over those primitives.
    pub triangles: u64,
    /// Analytic primitives no law covers in their shading mode (a plane in flat or Gouraud shading): they keep
    /// their authored tessellation.
    pub unbounded: usize,
    /// Drawables whose mesh was swapped this frame.
    pub swapped: usize,
}

fn triangles(t: Tessellation) -> u64 {
    2 * u64::from(t.0) * u64::from(t.1)
}

/// Picks each analytic primitive's tessellation for the cameras with `Detail::MaxError` and swaps its
/// `MeshHandle` to the cached variant where the choice changed; with several such cameras the finest choice wins,
/// and a primitive none of them can see (its bounding sphere outside each one's frustum) gets the coarsest level.
/// Under `Detail::Fixed` everywhere it restores the authored tessellation of drawables it had switched, and does
/// nothing else.
///
/// Reads cameras' `Camera` and `GlobalTransform`, drawables' `AnalyticPrimitive`, `GlobalTransform`, `Material`,
/// `ShadingMode` and `MeshHandle`, and every `Light`; writes `MeshHandle` and `ChosenDetail` (through commands),
/// the `Meshes` store (new variants), [`DetailMeshes`] and [`DetailStats`]. Set: [`crate::MotionSystems::Detail`],
/// after `Propagate` (world transforms final) and before `EyeSpace` (which sees the new handles).
pub fn choose_detail_levels(
    cameras: Query<(&Camera, &GlobalTransform)>,
    objects: Query<(
        Entity,
        &AnalyticPrimitive,
        &GlobalTransform,
        &Material,
        &ShadingMode,
        &MeshHandle,
        Option<&ChosenDetail>,
    )>,
    chosen: Query<(), With<ChosenDetail>>,
    lights: Query<&Light>,
    (mut meshes, mut cache, mut stats): (ResMut<Meshes>, ResMut<DetailMeshes>, ResMut<DetailStats>),
    mut commands: Commands,
) {
    let bounded: Vec<(&Camera, glam::DAffine3, [glam::DVec4; 6], f64)> = cameras
        .iter()
        .filter_map(|(camera, global)| {
            let bound = camera.detail().bound()?;
            Some((camera, global.0.inverse(), frustum_planes(&camera.projection()), bound))
        })
        .collect();
    if bounded.is_empty() {
        if !chosen.is_empty() {
            for (entity, primitive, _, _, _, handle, previous) in &objects {
                if previous.is_some() {
                    restore_authored(entity, primitive, *handle, &mut meshes, &mut cache, &mut commands);
                }
            }
        }
        if *stats != DetailStats::default() {
            *stats = DetailStats::default();
        }
        return;
    }
    let mut frame = DetailStats::default();
    let sums = laws::light_sums(lights.iter());
    for (entity, primitive, global, material, mode, handle, previous) in &objects {
        let shape = primitive.shape();
        let gains = Gains::with_light_sums(material, sums);
        let scale = global
            .0
            .matrix3
            .to_cols_array_2d()
            .map(|c| glam::DVec3::from_array(c).length());
        let radius = shape.bounding_radius() * scale.into_iter().fold(0.0, f64::max);
        if laws::law_constants(shape, *mode).is_none() {
            frame.unbounded += 1;
            if previous.is_some() {
                restore_authored(entity, primitive, *handle, &mut meshes, &mut cache, &mut commands);
            }
            continue;
        }
        let mut choice: Option<LevelChoice> = None;
        for (camera, view, planes, bound) in &bounded {
            // A camera that cannot see the primitive asks nothing of it.
            if !in_view(planes, &(*view * global.0), glam::DVec3::ZERO, shape.bounding_radius()) {
                continue;
            }
            let centre = view.transform_point3(global.0.translation);
            let radius_px = projected_radius_px(camera, centre, radius);
            let Some(mut this) = choose_level(shape, *mode, &gains, radius_px, *bound) else {
                continue;
            };
            if this.exact_surface {
                // The camera must be outside the hull, or it sees only the hull's back faces.
                this.level = laws::hull_level_outside(this.level, centre.length() / radius);
                this.tessellation = laws::hull_tessellation(this.level);
            }
            choice = Some(match choice {
                Some(c) if c.level >= this.level => LevelChoice {
                    met: c.met && this.met,
                    ..c
                },
                Some(c) => LevelChoice {
                    met: c.met && this.met,
                    ..this
                },
                None => this,
            });
        }
        // Seen by no bounded camera: the coarsest level.
        let choice = choice.unwrap_or_else(|| {
            let exact_surface = laws::exact_surface(shape, *mode);
            LevelChoice {
                level: 0,
                tessellation: if exact_surface {
                    laws::hull_tessellation(0)
                } else {
                    shape.level_tessellation(0)
                },
                met: true,
                exact_surface,
            }
        });
        frame.primitives += 1;
        frame.unmet += usize::from(!choice.met);
        frame.triangles += triangles(choice.tessellation);
        let wanted = match cache.handle(&mut meshes, shape, choice.tessellation, choice.exact_surface) {
            Ok(wanted) => wanted,
            Err(error) => {
                tracing::warn!("error-bounded detail: {entity}: {error}");
                continue;
            }
        };
        if wanted != *handle {
            commands.entity(entity).try_insert(wanted);
            frame.swapped += 1;
        }
        let record = ChosenDetail {
            level: choice.level,
            tessellation: choice.tessellation,
            met: choice.met,
            exact_surface: choice.exact_surface,
        };
        if previous != Some(&record) {
            commands.entity(entity).try_insert(record);
        }
    }
    if *stats != frame {
        // Said when it starts: a bound some primitives cannot meet is worth knowing (their error is larger than
        // asked, and those that would meet it when smaller take the finest level).
        if frame.unmet > 0 && stats.unmet == 0 {
            tracing::warn!(
                unmet = frame.unmet,
                primitives = frame.primitives,
                triangles = frame.triangles,
                "error-bounded detail: some analytic primitives cannot meet their camera's MaxError bound at any \
                 level; loosen the bound, or shade them in another mode"
            );
        }
        *stats = frame;
    }
}

/// Gives a drawable detail had switched its authored tessellation back, and forgets the choice.
fn restore_authored(
    entity: Entity,
    primitive: &AnalyticPrimitive,
    handle: MeshHandle,
    meshes: &mut Meshes,
    cache: &mut DetailMeshes,
    commands: &mut Commands,
) {
    commands.entity(entity).try_remove::<ChosenDetail>();
    match cache.handle(meshes, primitive.shape(), primitive.authored(), false) {
        Ok(authored) if authored != handle => {
            commands.entity(entity).try_insert(authored);
        }
        Ok(_) => {}
        Err(error) => tracing::warn!("error-bounded detail: {entity}: {error}"),
    }
}
