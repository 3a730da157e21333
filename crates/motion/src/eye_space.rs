//! Per-camera derived state: the view matrix, each drawable's model-view and normal matrix, eye-space lights.

use std::collections::HashMap;

use bevy_ecs::prelude::*;
use glam::{DAffine3, DMat3, DMat4};
use glint_scene::{BaseColourTexture, Camera, EyeLight, GlobalTransform, Light, Material, MeshHandle, ShadingMode};

/// A camera's view (world → eye, the inverse of its world transform) and projection (eye → clip), both f64.
#[derive(Component, Debug, Clone, Copy, PartialEq, Default)]
pub struct ViewMatrices {
    /// World → eye.
    pub view: DAffine3,
    /// Eye → wgpu clip space.
    pub projection: DMat4,
}

/// One drawable as a camera sees it, composed in f64.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectView {
    /// The drawable entity.
    pub entity: Entity,
    /// Object → eye: `V · G`.
    pub model_view: DAffine3,
    /// The model-view's normal matrix from [`normal_matrix`]: outward normals stay outward under any scale or
    /// mirror, and nothing under- or overflows in f32.
    pub normal_matrix: DMat3,
    /// The model-view mirrors (det < 0): front faces wind clockwise on screen.
    pub mirrored: bool,
}

/// Every drawable's [`ObjectView`] for this camera, kept up to date incrementally: an entry is recomputed only
/// when its object's world transform, material, shading mode or mesh, or the camera's view changed.
///
/// Two counters let renderers reuse what they uploaded: [`Self::generation`] moves whenever any entry changed,
/// [`Self::layout_generation`] only when entries were added, removed or all rebuilt (the camera moved).
#[derive(Component, Debug, Clone, Default)]
pub struct ModelViews {
    views: Vec<ObjectView>,
    slots: HashMap<Entity, usize>,
    /// Indices into `views` written by the last update (all of them after a rebuild).
    changed: Vec<usize>,
    generation: u64,
    layout_generation: u64,
    layout_changed: bool,
}

impl ModelViews {
    /// The views, in no particular order.
    pub fn views(&self) -> &[ObjectView] {
        &self.views
    }

    /// The view of one drawable.
    pub fn get(&self, entity: Entity) -> Option<&ObjectView> {
        self.slots.get(&entity).map(|&i| &self.views[i])
    }

    /// Indices into [`Self::views`] written by the last update, for renderers that upload only what changed.
    pub fn changed(&self) -> &[usize] {
        &self.changed
    }

    /// Moves on every update that changed, added or removed an entry.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Moves on every update that added or removed entries or rebuilt them all; between two equal values the
    /// entries are the same drawables, and only [`Self::changed`] ones changed in each update.
    pub fn layout_generation(&self) -> u64 {
        self.layout_generation
    }

    fn upsert(&mut self, view: ObjectView) {
        let slot = match self.slots.get(&view.entity) {
            Some(&slot) => {
                self.views[slot] = view;
                slot
            }
            None => {
                self.slots.insert(view.entity, self.views.len());
                self.views.push(view);
                self.layout_changed = true;
                self.views.len() - 1
            }
        };
        self.changed.push(slot);
    }

    fn remove(&mut self, entity: Entity) {
        let Some(slot) = self.slots.remove(&entity) else { return };
        self.layout_changed = true;
        self.views.swap_remove(slot);
        if let Some(moved) = self.views.get(slot) {
            self.slots.insert(moved.entity, slot);
            self.changed.push(slot);
        }
        self.changed.retain(|&i| i < self.views.len());
    }
}

fn object_view(view: &DAffine3, entity: Entity, global: &GlobalTransform) -> ObjectView {
    let model_view = *view * global.0;
    let linear = model_view.matrix3;
    ObjectView {
        entity,
        model_view,
        normal_matrix: normal_matrix(linear),
        mirrored: linear.determinant() < 0.0,
    }
}

/// Every light in this camera's eye space, in entity order.
#[derive(Component, Debug, Clone, Default)]
pub struct EyeLights(pub Vec<EyeLight>);

/// The normal matrix of `m`: its cofactor matrix (= det(m) · m⁻ᵀ, defined for singular m too, no division),
/// times the sign of det(m) so that a mirror keeps outward normals outward (= |det| · m⁻ᵀ), scaled so that its
/// largest entry has magnitude 1 (the zero matrix stays zero). Only its direction matters: shaders normalise.
/// It also maps object-space cross products to outward eye-space face normals: `N·(u × v) ∥ ±(m·u) × (m·v)`.
pub fn normal_matrix(m: DMat3) -> DMat3 {
    let [c0, c1, c2] = [m.x_axis, m.y_axis, m.z_axis];
    let cofactor = DMat3::from_cols(c1.cross(c2), c2.cross(c0), c0.cross(c1));
    let signed = if m.determinant() < 0.0 { -cofactor } else { cofactor };
    let largest = signed.to_cols_array().iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if largest > 0.0 && largest.is_finite() {
        signed * (1.0 / largest)
    } else {
        signed
    }
}

/// Writes each camera's [`ViewMatrices`] from its world transform and projection.
///
/// Reads `Camera`, `GlobalTransform`; writes `ViewMatrices`. Set: [`crate::MotionSystems::EyeSpace`].
pub fn compute_view_matrices(mut cameras: Query<(&Camera, &GlobalTransform, &mut ViewMatrices)>) {
    for (camera, global, mut matrices) in &mut cameras {
        let new = ViewMatrices {
            view: global.0.inverse(),
            projection: camera.projection(),
        };
        if *matrices != new {
            *matrices = new;
        }
    }
}

/// Updates each camera's [`ModelViews`]: `V · G` per drawable in f64, its normal matrix and mirror flag. All
/// entries are recomputed when the camera's view changed; otherwise only those of drawables whose world transform,
/// mesh, material, shading mode or base-colour texture changed, or that were added or removed.
///
/// Reads `ViewMatrices`, drawables' `GlobalTransform`, removed `MeshHandle`s; writes `ModelViews`. Set:
/// `EyeSpace`, after [`compute_view_matrices`].
pub fn compute_model_views(
    mut cameras: Query<(Ref<ViewMatrices>, &mut ModelViews)>,
    all: Query<(Entity, &GlobalTransform), With<MeshHandle>>,
    moved: Query<
        (Entity, &GlobalTransform),
        (
            With<MeshHandle>,
            Or<(
                Changed<GlobalTransform>,
                Changed<MeshHandle>,
                Changed<Material>,
                Changed<ShadingMode>,
                Changed<BaseColourTexture>,
            )>,
        ),
    >,
    mut removed: RemovedComponents<MeshHandle>,
    mut untextured: RemovedComponents<BaseColourTexture>,
) {
    let removed: Vec<Entity> = removed.read().collect();
    let untextured: Vec<Entity> = untextured.read().collect();
    for (matrices, mut views) in &mut cameras {
        let views = views.as_mut();
        views.changed.clear();
        views.layout_changed = false;
        if matrices.is_changed() {
            views.views.clear();
            views.slots.clear();
            views.layout_changed = true;
            for (entity, global) in &all {
                views.upsert(object_view(&matrices.view, entity, global));
            }
        } else {
            for &entity in &removed {
                if !all.contains(entity) {
                    views.remove(entity);
                }
            }
            for (entity, global) in moved.iter().chain(untextured.iter().filter_map(|&e| all.get(e).ok())) {
                views.upsert(object_view(&matrices.view, entity, global));
            }
        }
        if views.layout_changed {
            views.layout_generation += 1;
        }
        if views.layout_changed || !views.changed.is_empty() {
            views.generation += 1;
        }
    }
}

/// Writes each camera's [`EyeLights`]: every switched-on light under `V · G_light`, w kept.
///
/// Reads `ViewMatrices`, `Light`, lights' `GlobalTransform`; writes `EyeLights`. Set: `EyeSpace`, after
/// [`compute_view_matrices`].
pub fn collect_eye_lights(
    mut cameras: Query<(&ViewMatrices, &mut EyeLights)>,
    lights: Query<(&Light, &GlobalTransform)>,
) {
    for (matrices, mut eye_lights) in &mut cameras {
        eye_lights.0.clear();
        eye_lights.0.extend(
            lights
                .iter()
                .filter(|(light, _)| light.is_enabled())
                .map(|(light, global)| EyeLight::new(light, &(matrices.view * global.0))),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn normal_matrix_keeps_normals_perpendicular_under_non_uniform_scale() {
        let m = DMat3::from_diagonal(DVec3::new(2.0, 0.5, 1.0)) * DMat3::from_rotation_z(0.3);
        let n = normal_matrix(m);
        let tangent = DVec3::new(1.0, -1.0, 0.0);
        let normal = DVec3::new(1.0, 1.0, 0.0);
        assert!((m * tangent).dot(n * normal).abs() < 1e-12);
    }

    #[test]
    fn normal_matrix_keeps_outward_normals_outward_under_a_mirror() {
        let m = DMat3::from_diagonal(DVec3::new(-2.0, 1.0, 1.0));
        // The outward normal +X of a unit cube's face at x = 1 lands at x = −2: outward is −X there.
        assert!((normal_matrix(m) * DVec3::X).x < 0.0);
    }

    #[test]
    fn normal_matrix_is_defined_for_zero_scale_and_scaled_to_unit_range() {
        let n = normal_matrix(DMat3::from_diagonal(DVec3::new(1.0, 1.0, 0.0)));
        assert_eq!(n, DMat3::from_diagonal(DVec3::new(0.0, 0.0, 1.0)));
        let tiny = normal_matrix(DMat3::from_diagonal(DVec3::splat(1e-30)));
        assert!((tiny - DMat3::IDENTITY).abs_diff_eq(DMat3::ZERO, 1e-12));
        assert!(normal_matrix(DMat3::ZERO).is_finite());
    }
}
