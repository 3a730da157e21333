//! Per-camera derived state: the view matrix, each drawable's model-view and normal matrix, eye-space lights.

use std::collections::HashMap;

use bevy_ecs::prelude::*;
use glam::{DAffine3, DMat3, DMat4, DVec3, DVec4};
use glint_scene::{
    BaseColourTexture, Camera, EyeLight, GlobalTransform, Light, Material, MeshHandle, Meshes, ShadingMode,
};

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

/// The [`ObjectView`] of every drawable this camera can see, kept up to date incrementally: an entry is recomputed
/// only when its object's world transform, material, shading mode or mesh, or the camera's view changed.
///
/// Drawables whose bounding sphere lies wholly outside the camera's view frustum are left out (culled in f64, see
/// [`in_view`]): neither renderer draws or lights them. A drawable with a non-finite model-view is kept, so that the
/// renderers' boundary check reports it.
///
/// Two counters let renderers reuse what they uploaded: [`Self::generation`] moves whenever any entry changed,
/// [`Self::layout_generation`] only when entries were added, removed or all rebuilt (the camera moved).
#[derive(Component, Debug, Clone, Default)]
pub struct ModelViews {
    views: Vec<ObjectView>,
    slots: HashMap<Entity, usize>,
    /// Indices into `views` written by the last update that wrote any (all of them after a rebuild).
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

    /// Indices into [`Self::views`] written by the last update that changed anything — the step to
    /// [`Self::generation`] from the one before — for renderers that upload only what changed.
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

/// The six planes of the view frustum of `projection` (eye → wgpu clip space, depth 0..1), in eye space: a point
/// `p` is inside where `plane.xyz · p + plane.w ≥ 0` for all six (left, right, bottom, top, near, far). From the
/// rows of the projection (Gribb and Hartmann), so perspective and orthographic cameras alike.
pub fn frustum_planes(projection: &DMat4) -> [DVec4; 6] {
    let row = |i| projection.row(i);
    let (x, y, z, w) = (row(0), row(1), row(2), row(3));
    [w + x, w - x, w + y, w - y, z, w - z]
}

/// Whether a mesh's bounding sphere (`centre`, `radius`, in mesh space) under `model_view` can reach the frustum
/// `planes`: false only when it lies wholly outside one plane. The radius is scaled by the model-view's largest
/// column length, so non-uniform scale stays conservative. Non-finite input counts as in view.
pub fn in_view(planes: &[DVec4; 6], model_view: &DAffine3, centre: DVec3, radius: f64) -> bool {
    let c = model_view.transform_point3(centre);
    let m = model_view.matrix3;
    let scale = m.x_axis.length().max(m.y_axis.length()).max(m.z_axis.length());
    let r = radius * scale;
    if !(c.is_finite() && r.is_finite()) {
        return true;
    }
    planes.iter().all(|p| {
        let n = p.truncate();
        // A relative margin for rounding: culling must never remove a pixel.
        n.dot(c) + p.w >= -(r * n.length()) * (1.0 + 1e-9) - 1e-12 * n.length()
    })
}

/// Mesh bounding spheres by handle, computed once per mesh and forgotten when the store frees meshes.
#[derive(Default)]
pub struct MeshBounds {
    released: u64,
    spheres: HashMap<MeshHandle, (DVec3, f64)>,
}

impl MeshBounds {
    /// The bounding sphere of `handle`'s mesh, `None` where the store lacks it.
    fn sphere(&mut self, meshes: &Meshes, handle: MeshHandle) -> Option<(DVec3, f64)> {
        if meshes.released() != self.released {
            self.released = meshes.released();
            self.spheres.clear();
        }
        if let Some(&sphere) = self.spheres.get(&handle) {
            return Some(sphere);
        }
        let (centre, radius) = meshes.get(handle)?.bounding_sphere();
        let sphere = (centre.as_dvec3(), f64::from(radius));
        self.spheres.insert(handle, sphere);
        Some(sphere)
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

/// Updates each camera's [`ModelViews`]: `V · G` per drawable in f64, its normal matrix and mirror flag, for the
/// drawables in the camera's view frustum. All entries are recomputed when the camera's view or projection
/// changed; otherwise only those of drawables whose world transform, mesh, material, shading mode, base-colour
/// texture or [`crate::ChosenDetail`] changed (entering or leaving the view with it), or that were added or removed.
///
/// Reads `ViewMatrices`, drawables' `GlobalTransform` and `MeshHandle`, the `Meshes` store (bounding spheres,
/// computed once per mesh), removed `MeshHandle`s; writes `ModelViews`. Set: `EyeSpace`, after
/// [`compute_view_matrices`].
pub fn compute_model_views(
    mut cameras: Query<(Ref<ViewMatrices>, &mut ModelViews)>,
    all: Query<(Entity, &GlobalTransform, &MeshHandle)>,
    moved: Query<
        (Entity, &GlobalTransform, &MeshHandle),
        (
            With<MeshHandle>,
            Or<(
                Changed<GlobalTransform>,
                Changed<MeshHandle>,
                Changed<Material>,
                Changed<ShadingMode>,
                Changed<BaseColourTexture>,
                Changed<crate::ChosenDetail>,
            )>,
        ),
    >,
    (mut removed, mut untextured, mut undetailed): (
        RemovedComponents<MeshHandle>,
        RemovedComponents<BaseColourTexture>,
        RemovedComponents<crate::ChosenDetail>,
    ),
    meshes: Option<Res<Meshes>>,
    mut bounds: Local<MeshBounds>,
) {
    let removed: Vec<Entity> = removed.read().collect();
    // Drawables that lost their texture or their detail choice (the renderers' records read both).
    let untextured: Vec<Entity> = untextured.read().chain(undetailed.read()).collect();
    for (matrices, mut views) in &mut cameras {
        let views = views.as_mut();
        // An update that changes nothing keeps the last changes (and the generation): a renderer that skipped
        // that update still finds, one generation on, the entries that moved since it last drew.
        let previous = std::mem::take(&mut views.changed);
        views.layout_changed = false;
        let planes = frustum_planes(&matrices.projection);
        // In view, or not to be judged here (a mesh missing from the store is the renderers' error to report).
        let mut visible = |view: &ObjectView, handle: MeshHandle| {
            let sphere = meshes.as_deref().and_then(|m| bounds.sphere(m, handle));
            sphere.is_none_or(|(centre, radius)| in_view(&planes, &view.model_view, centre, radius))
        };
        if matrices.is_changed() {
            views.views.clear();
            views.slots.clear();
            views.layout_changed = true;
            for (entity, global, &handle) in &all {
                let view = object_view(&matrices.view, entity, global);
                if visible(&view, handle) {
                    views.upsert(view);
                }
            }
        } else {
            for &entity in &removed {
                if !all.contains(entity) {
                    views.remove(entity);
                }
            }
            for (entity, global, &handle) in moved.iter().chain(untextured.iter().filter_map(|&e| all.get(e).ok())) {
                let view = object_view(&matrices.view, entity, global);
                if visible(&view, handle) {
                    views.upsert(view);
                } else {
                    views.remove(entity);
                }
            }
        }
        if views.layout_changed {
            views.layout_generation += 1;
        }
        if views.layout_changed || !views.changed.is_empty() {
            views.generation += 1;
        } else {
            views.changed = previous;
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

    /// A 90° perspective camera, aspect 1, near 0.5, far 10, looking down −Z; and an orthographic one.
    fn cameras() -> [[DVec4; 6]; 2] {
        let perspective = Camera::perspective(std::f64::consts::FRAC_PI_2, 0.5, 10.0, 64, 64).unwrap();
        let orthographic = Camera::orthographic(2.0, 2.0, 0.5, 10.0, 64, 64).unwrap();
        [perspective, orthographic].map(|c| frustum_planes(&c.projection()))
    }

    fn sees(planes: &[DVec4; 6], at: DVec3, radius: f64) -> bool {
        in_view(planes, &DAffine3::from_translation(at), DVec3::ZERO, radius)
    }

    #[test]
    fn spheres_outside_any_plane_are_culled_and_those_touching_the_frustum_kept() {
        for planes in cameras() {
            assert!(sees(&planes, DVec3::new(0.0, 0.0, -3.0), 0.5), "in front");
            assert!(!sees(&planes, DVec3::new(0.0, 0.0, 3.0), 0.5), "behind the camera");
            assert!(!sees(&planes, DVec3::new(0.0, 0.0, -12.0), 1.0), "beyond the far plane");
            assert!(
                sees(&planes, DVec3::new(0.0, 0.0, -10.5), 1.0),
                "reaching back over the far plane"
            );
            assert!(!sees(&planes, DVec3::new(-20.0, 0.0, -3.0), 1.0), "far to the left");
            assert!(!sees(&planes, DVec3::new(0.0, 20.0, -3.0), 1.0), "far above");
            assert!(
                sees(&planes, DVec3::new(0.0, 0.0, -0.3), 0.4),
                "reaching over the near plane"
            );
            assert!(
                !sees(&planes, DVec3::new(0.0, 0.0, 0.2), 0.4),
                "between the eye and the near plane"
            );
        }
        // The perspective frustum's side plane at z = −3 lies at x = −3: a sphere straddling it is kept, one just
        // clear of it is culled.
        let [perspective, _] = cameras();
        assert!(sees(&perspective, DVec3::new(-3.2, 0.0, -3.0), 0.3));
        assert!(!sees(&perspective, DVec3::new(-3.5, 0.0, -3.0), 0.3));
    }

    #[test]
    fn scale_grows_the_sphere_and_non_finite_input_is_kept_for_the_boundary_check() {
        let [planes, _] = cameras();
        let far_left = DAffine3::from_translation(DVec3::new(-8.0, 0.0, -3.0));
        assert!(!in_view(&planes, &far_left, DVec3::ZERO, 1.0));
        let stretched = far_left * DAffine3::from_scale(DVec3::new(6.0, 0.1, 0.1));
        assert!(
            in_view(&planes, &stretched, DVec3::ZERO, 1.0),
            "stretched along x it reaches the view"
        );
        let broken = DAffine3::from_translation(DVec3::new(f64::NAN, 0.0, 100.0));
        assert!(in_view(&planes, &broken, DVec3::ZERO, 1.0));
    }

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
