//! glTF nodes → local transforms and a checked forest. A node's `matrix` is decomposed into translation,
//! rotation and scale (glint's `Transform`, which animations write); a matrix with shear or projection cannot be
//! represented and is approximated with a warning. A node graph that is not a forest (a node with two parents,
//! a cycle) has the offending edges dropped with a warning, so spawning always terminates.

use glam::{DAffine3, DMat4, DQuat, DVec3};
use glint_scene::Transform;
use gltf::json::Root;

use crate::error::{Problem, WarningKind, Warnings};

/// A node of the file, converted.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeDesc {
    /// The name in the file.
    pub name: Option<String>,
    /// Placement relative to the parent.
    pub transform: Transform,
    /// The glTF mesh it draws.
    pub mesh: Option<usize>,
    /// The glTF camera it carries.
    pub camera: Option<usize>,
    /// The KHR_lights_punctual light it carries.
    pub light: Option<usize>,
    /// Its children, after dropping edges that would break the forest.
    pub children: Vec<usize>,
    /// The skin that deforms its mesh.
    pub skin: Option<usize>,
    /// Its morph-target weights, overriding its mesh's (fitted to the mesh's number of targets).
    pub weights: Option<Vec<f64>>,
}

/// Converts every node and checks the hierarchy.
pub(crate) fn convert(root: &Root, warnings: &mut Warnings) -> Result<Vec<NodeDesc>, Problem> {
    let mut nodes = Vec::with_capacity(root.nodes.len());
    for (i, node) in root.nodes.iter().enumerate() {
        let at = format!("nodes[{i}]");
        let transform = transform(node, &at, warnings)?;
        if node.skin.is_some() && node.mesh.is_none() {
            warnings.push(WarningKind::Data, &at, "has a skin but no mesh: the skin is unused");
        }
        let weights = node.weights.as_ref().map(|w| {
            let targets = node
                .mesh
                .map_or(0, |m| crate::mesh::morph_target_count(root, m.value()));
            crate::morph::fit_weights(w, targets, format!("{at}.weights").as_str(), warnings)
        });
        nodes.push(NodeDesc {
            name: node.name.clone(),
            transform,
            mesh: node.mesh.map(|m| m.value()),
            camera: node.camera.map(|c| c.value()),
            light: node
                .extensions
                .as_ref()
                .and_then(|e| e.khr_lights_punctual.as_ref())
                .map(|l| l.light.value()),
            children: Vec::new(),
            skin: node.skin.map(|s| s.value()),
            weights,
        });
    }
    let parents = build_forest(root, &mut nodes, warnings);
    debug_assert_eq!(parents.len(), nodes.len());
    Ok(nodes)
}

/// Fills each node's `children` with the edges of a forest and returns each node's parent.
fn build_forest(root: &Root, nodes: &mut [NodeDesc], warnings: &mut Warnings) -> Vec<Option<usize>> {
    let n = nodes.len();
    let mut parent: Vec<Option<usize>> = vec![None; n];
    for (i, node) in root.nodes.iter().enumerate() {
        for child in node.children.iter().flatten().map(|c| c.value()) {
            let at = format!("nodes[{i}]");
            if child >= n {
                warnings.push(
                    WarningKind::Hierarchy,
                    at,
                    format!("child {child} does not exist: ignored"),
                );
            } else if child == i {
                warnings.push(WarningKind::Hierarchy, at, "is its own child: edge ignored");
            } else if let Some(p) = parent[child] {
                warnings.push(
                    WarningKind::Hierarchy,
                    at,
                    format!("child {child} already has parent {p}: this edge is ignored"),
                );
            } else {
                parent[child] = Some(i);
                nodes[i].children.push(child);
            }
        }
    }
    // With at most one parent each, a cycle is a parent chain that comes back to itself: cut it at the node where
    // the walk closes the loop.
    let mut state = vec![0u8; n]; // 0 unvisited, 1 on the current walk, 2 done
    for start in 0..n {
        let mut path = Vec::new();
        let mut at = start;
        loop {
            if state[at] == 2 {
                break;
            }
            if state[at] == 1 {
                // `at` is on the current walk: the loop closes at the edge parent[at] → at.
                if let Some(p) = parent[at] {
                    nodes[p].children.retain(|&c| c != at);
                    warnings.push(
                        WarningKind::Hierarchy,
                        format!("nodes[{p}]"),
                        format!("the edge to child {at} closes a cycle: ignored"),
                    );
                    parent[at] = None;
                }
                break;
            }
            state[at] = 1;
            path.push(at);
            match parent[at] {
                Some(p) => at = p,
                None => break,
            }
        }
        for v in path {
            state[v] = 2;
        }
    }
    parent
}

/// The roots of scene `index`: its listed nodes that exist, have no parent and are not listed twice.
pub(crate) fn scene_roots(root: &Root, index: usize, nodes: &[NodeDesc], warnings: &mut Warnings) -> Vec<usize> {
    let mut has_parent = vec![false; nodes.len()];
    for node in nodes {
        for &c in &node.children {
            has_parent[c] = true;
        }
    }
    let mut roots = Vec::new();
    let Some(scene) = root.scenes.get(index) else {
        return roots;
    };
    let at = format!("scenes[{index}]");
    for node in scene.nodes.iter().map(|n| n.value()) {
        if node >= nodes.len() {
            warnings.push(
                WarningKind::Hierarchy,
                &at,
                format!("node {node} does not exist: ignored"),
            );
        } else if has_parent[node] {
            warnings.push(
                WarningKind::Hierarchy,
                &at,
                format!("node {node} is not a root (it has a parent): it is spawned under its parent only"),
            );
        } else if roots.contains(&node) {
            warnings.push(
                WarningKind::Hierarchy,
                &at,
                format!("node {node} is listed twice: spawned once"),
            );
        } else {
            roots.push(node);
        }
    }
    roots
}

fn transform(node: &gltf::json::Node, at: &str, warnings: &mut Warnings) -> Result<Transform, Problem> {
    let bad = |what: &str| Problem::data(at, format!("{what} is not finite"));
    let trs_given = node.translation.is_some() || node.rotation.is_some() || node.scale.is_some();
    let t = if let Some(m) = node.matrix {
        if trs_given {
            warnings.push(
                WarningKind::Repaired,
                at,
                "has both matrix and translation/rotation/scale: the matrix is used",
            );
        }
        let m = DMat4::from_cols_array(&m.map(f64::from));
        if !m.is_finite() {
            return Err(bad("matrix"));
        }
        matrix_transform(m, at, warnings)
    } else {
        let translation = DVec3::from_array(node.translation.unwrap_or([0.0; 3]).map(f64::from));
        let scale = DVec3::from_array(node.scale.unwrap_or([1.0; 3]).map(f64::from));
        let q = node
            .rotation
            .map_or(DQuat::IDENTITY, |r| DQuat::from_array(r.0.map(f64::from)));
        if !q.is_finite() {
            return Err(bad("rotation"));
        }
        let length = q.length();
        let rotation = if length < 1e-12 {
            warnings.push(
                WarningKind::Repaired,
                at,
                "rotation is a zero quaternion: identity used",
            );
            DQuat::IDENTITY
        } else {
            if (length - 1.0).abs() > 1e-3 {
                warnings.push(
                    WarningKind::Repaired,
                    at,
                    format!("rotation has length {length}: normalised"),
                );
            }
            q / length
        };
        Transform {
            translation,
            rotation,
            scale,
        }
    };
    t.validate().map_err(|e| Problem::data(at, e.to_string()))?;
    Ok(t)
}

/// Decomposes a node matrix into T·R·S, warning when that loses shear or projection.
fn matrix_transform(m: DMat4, at: &str, warnings: &mut Warnings) -> Transform {
    if m.row(3) != glam::DVec4::new(0.0, 0.0, 0.0, 1.0) {
        warnings.push(
            WarningKind::Repaired,
            at,
            "matrix is projective (last row not 0 0 0 1): its affine part is used",
        );
    }
    let affine = DAffine3::from_mat4(m);
    let (scale, rotation, translation) = affine.to_scale_rotation_translation();
    let rotation = if rotation.is_finite() && rotation.length_squared() > 0.0 {
        rotation.normalize()
    } else {
        DQuat::IDENTITY
    };
    let t = Transform {
        translation,
        rotation,
        scale,
    };
    let error = (t.to_affine().matrix3 - affine.matrix3)
        .abs()
        .to_cols_array()
        .iter()
        .copied()
        .fold(0.0, f64::max);
    let size = affine.matrix3.abs().to_cols_array().iter().copied().fold(1.0, f64::max);
    if !t.scale.is_finite() || error > 1e-5 * size {
        warnings.push(
            WarningKind::Repaired,
            at,
            "matrix is not translation·rotation·scale (it shears): its closest decomposition is used",
        );
    }
    if !t.scale.is_finite() {
        return Transform::from_translation(translation);
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    fn json(text: &str) -> Root {
        gltf::json::Root::from_slice(text.as_bytes()).unwrap()
    }

    #[test]
    fn cycles_and_second_parents_are_cut_and_reported() {
        let root = json(
            r#"{"asset":{"version":"2.0"},"nodes":[{"children":[1]},{"children":[2]},{"children":[0, 3]},{},{"children":[3]}]}"#,
        );
        let mut w = Warnings::default();
        let nodes = convert(&root, &mut w).unwrap();
        let edges: usize = nodes.iter().map(|n| n.children.len()).sum();
        assert_eq!(
            edges, 3,
            "0→1, 1→2, 2→3 kept; 2→0 closes the cycle; 4→3 is a second parent"
        );
        assert!(nodes[2].children == vec![3]);
        assert_eq!(
            w.0.iter().filter(|w| w.kind == WarningKind::Hierarchy).count(),
            2,
            "{:?}",
            w.0
        );
    }

    #[test]
    fn matrices_decompose_into_translation_rotation_and_scale() {
        let affine = DAffine3::from_scale_rotation_translation(
            DVec3::new(2.0, 3.0, 0.5),
            DQuat::from_rotation_y(0.7),
            DVec3::new(1.0, -2.0, 5.0),
        );
        let mut w = Warnings::default();
        let t = matrix_transform(DMat4::from(affine), "n", &mut w);
        assert!(t.to_affine().abs_diff_eq(affine, 1e-12));
        assert!(w.0.is_empty());
        let shear = DMat4::from_cols_array(&[
            1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ]);
        matrix_transform(shear, "n", &mut w);
        assert_eq!(w.0.len(), 1);
    }
}
