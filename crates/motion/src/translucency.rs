//! The back-to-front order of translucent objects, per camera: derived once here, drawn alike by every renderer.
//!
//! Each translucent object (material alpha < 1) is drawn as two *shells*: its far side (back faces) and its near
//! side (front faces). A shell's depth is the object's bounding-sphere centre depth plus (far side) or minus (near
//! side) its bounding radius, and all shells are drawn farthest first. For objects apart from each other this is
//! plain back-to-front order by object, each object's back faces before its front faces; for objects nested inside
//! one another it draws every back side, outside in, then every front side, inside out — correct from any viewpoint.
//!
//! What sorting per object cannot fix: objects that intersect, translucent objects that overlap on screen and in
//! depth without one containing the other (their shells can interleave wrongly), and a concave object in front of
//! itself (a torus seen edge-on: within one shell, triangles are drawn in mesh order).

use bevy_ecs::prelude::*;
use glint_scene::{Material, MeshHandle, Meshes};

use crate::ModelViews;

/// Which side of a translucent object a shell draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ShellSide {
    /// The back faces (the far side).
    Back,
    /// The front faces (the near side).
    Front,
}

/// One draw of a translucent object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shell {
    /// The translucent drawable.
    pub entity: Entity,
    /// Which faces this draw keeps.
    pub side: ShellSide,
    /// Eye-space distance along the view axis used for sorting (larger is farther).
    pub depth: f64,
}

/// A camera's translucent shells, farthest first.
#[derive(Component, Debug, Clone, Default)]
pub struct TranslucentShells(pub Vec<Shell>);

/// True when a material is drawn blended ([`Material::is_translucent`]).
pub fn is_translucent(material: &Material) -> bool {
    material.is_translucent()
}

/// Sorts each camera's translucent drawables into back-to-front shells.
///
/// Reads `ModelViews`, drawables' `Material` and `MeshHandle`, `Meshes`; writes `TranslucentShells`. Set:
/// `EyeSpace`, after `compute_model_views`.
pub fn sort_translucent_shells(
    mut cameras: Query<(&ModelViews, &mut TranslucentShells)>,
    drawables: Query<(&Material, &MeshHandle)>,
    meshes: Option<Res<Meshes>>,
) {
    let Some(meshes) = meshes else { return };
    for (views, mut shells) in &mut cameras {
        shells.0.clear();
        for view in views.views() {
            let Ok((material, handle)) = drawables.get(view.entity) else {
                continue;
            };
            if !is_translucent(material) {
                continue;
            }
            let Some(mesh) = meshes.get(*handle) else { continue };
            let (centre, local_radius) = mesh.bounding_sphere();
            let m = view.model_view.matrix3;
            let scale = m.x_axis.length().max(m.y_axis.length()).max(m.z_axis.length());
            let depth = -view.model_view.transform_point3(centre.as_dvec3()).z;
            let radius = f64::from(local_radius) * scale;
            shells.0.push(Shell {
                entity: view.entity,
                side: ShellSide::Back,
                depth: depth + radius,
            });
            shells.0.push(Shell {
                entity: view.entity,
                side: ShellSide::Front,
                depth: depth - radius,
            });
        }
        // Farthest first; ties keep ModelViews order (stable sort), the same in every renderer.
        shells.0.sort_by(|a, b| b.depth.total_cmp(&a.depth));
    }
}
