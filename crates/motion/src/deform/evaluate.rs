//! The deformation itself, in f64: morph targets, then linear blend skinning with cofactor normals.

use glam::{DAffine3, DMat3, DVec3, Vec3};

use super::rest_pose::RestPose;

/// The cofactor matrix of `m` (det · inverse-transpose, defined for singular matrices): it maps normals of a
/// surface to normals of the surface mapped by `m`, keeping their side (`(m a) × (m b) = cof(m) (a × b)`).
pub fn cofactor(m: DMat3) -> DMat3 {
    DMat3::from_cols(
        m.y_axis.cross(m.z_axis),
        m.z_axis.cross(m.x_axis),
        m.x_axis.cross(m.y_axis),
    )
}

/// [`deform_vertices_f64`] rounded to f32 once, at the end: the mesh that is drawn.
pub fn deform_vertices(rest: &RestPose, joints: &[DAffine3], weights: &[f64]) -> (Vec<Vec3>, Vec<Vec3>) {
    let (positions, normals) = deform_vertices_f64(rest, joints, weights);
    (
        positions.iter().map(|p| p.as_vec3()).collect(),
        normals.iter().map(|n| n.as_vec3()).collect(),
    )
}

/// The deformed positions and unit (or zero) normals of `rest`, in the frame the skin matrices map into: morph
/// targets weighted by `weights` (missing weights count as 0), then skinned by `joints[i]` (the skin matrix of
/// joint `i`, `G_mesh⁻¹ · G_joint · IBM`; ignored when the rest pose has no influences; a missing one is the
/// identity). All arithmetic is f64. Face-normal meshes get each triangle's face normal from its deformed corners.
pub fn deform_vertices_f64(rest: &RestPose, joints: &[DAffine3], weights: &[f64]) -> (Vec<DVec3>, Vec<DVec3>) {
    let mesh = rest.mesh();
    let n = mesh.positions().len();
    let mut positions: Vec<DVec3> = mesh.positions().iter().map(|p| p.as_dvec3()).collect();
    let mut normals: Vec<DVec3> = mesh.normals().iter().map(|p| p.as_dvec3()).collect();
    for (target, &w) in rest.targets().iter().zip(weights) {
        if w == 0.0 {
            continue;
        }
        if let Some(d) = &target.positions {
            positions.iter_mut().zip(d).for_each(|(p, d)| *p += w * *d);
        }
        if let Some(d) = &target.normals {
            normals.iter_mut().zip(d).for_each(|(p, d)| *p += w * *d);
        }
    }
    if let Some(influences) = rest.influences() {
        for v in 0..n {
            let mut blend = DAffine3::ZERO;
            for (j, w) in influences.of(v) {
                if w == 0.0 {
                    continue;
                }
                let m = joints.get(usize::from(j)).copied().unwrap_or(DAffine3::IDENTITY);
                blend.matrix3 += m.matrix3 * w;
                blend.translation += m.translation * w;
            }
            positions[v] = blend.transform_point3(positions[v]);
            normals[v] = cofactor(blend.matrix3) * normals[v];
        }
    }
    if rest.face_normals() {
        for tri in mesh.indices().chunks_exact(3) {
            let [a, b, c] = [0, 1, 2].map(|k| positions[tri[k] as usize]);
            let face = (b - a).cross(c - a).normalize_or_zero();
            for &k in tri {
                normals[k as usize] = face;
            }
        }
    }
    normals.iter_mut().for_each(|n| *n = n.normalize_or_zero());
    (positions, normals)
}
