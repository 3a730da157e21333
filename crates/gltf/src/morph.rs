//! Morph targets of a primitive: POSITION and NORMAL displacements (TANGENT read and kept, though glint draws
//! no tangents), VEC3 of FLOAT or of normalized BYTE or SHORT (KHR_mesh_quantization's types), sparse or not,
//! one per vertex of the primitive. At most [`MAX_MORPH_TARGETS`] per primitive; every primitive of a mesh
//! must have as many as the others. Default weights come from the mesh's `weights` (a node's override them,
//! `node.rs`); a list of the wrong length is padded with zeros or cut, with a warning.

use glam::DVec3;
use glint_motion::deform::{MAX_MORPH_TARGETS, MorphTarget};
use gltf::json::accessor::ComponentType;

use crate::attribute::{Expected, read_per_vertex};
use crate::budget::MemoryBudget;
use crate::error::{Problem, WarningKind, Warnings};
use crate::mesh::MeshInput;

/// Reads the morph targets of a primitive with `count` vertices (none when it has none). `has_normals`: the
/// primitive has a NORMAL attribute (without one, NORMAL displacements are ignored with a warning: the face
/// normals are recomputed from the morphed corners anyway).
pub(crate) fn read_targets(
    input: &MeshInput,
    primitive: &gltf::json::mesh::Primitive,
    count: usize,
    has_normals: bool,
    at: &str,
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<Vec<MorphTarget>, Problem> {
    let Some(targets) = primitive.targets.as_ref().filter(|t| !t.is_empty()) else {
        return Ok(Vec::new());
    };
    if targets.len() > MAX_MORPH_TARGETS {
        return Err(Problem::data(
            at,
            format!(
                "{} morph targets: glint allows at most {MAX_MORPH_TARGETS}",
                targets.len()
            ),
        ));
    }
    let mut out = Vec::with_capacity(targets.len());
    for (k, target) in targets.iter().enumerate() {
        let at = format!("{at}.targets[{k}]");
        let read = |index: Option<usize>, what: &str, budget: &mut MemoryBudget| {
            index
                .map(|i| read_displacements(input, i, count, what, &at, budget))
                .transpose()
        };
        let positions = read(target.positions.map(|i| i.value()), "morph target POSITION", budget)?;
        let mut normals = read(target.normals.map(|i| i.value()), "morph target NORMAL", budget)?;
        let tangents = read(target.tangents.map(|i| i.value()), "morph target TANGENT", budget)?;
        if normals.is_some() && !has_normals {
            warnings.push(
                WarningKind::Repaired,
                &at,
                "a NORMAL displacement for a primitive without NORMAL: ignored (face normals are recomputed)",
            );
            normals = None;
        }
        let tangent = gltf::json::validation::Checked::Valid(gltf::json::mesh::Semantic::Tangents);
        if !primitive.attributes.contains_key(&tangent) && tangents.is_some() {
            warnings.push(
                WarningKind::Data,
                &at,
                "a TANGENT displacement for a primitive without TANGENT: kept, unused",
            );
        }
        out.push(MorphTarget {
            positions,
            normals,
            tangents,
        });
    }
    Ok(out)
}

/// A morph target's displacements: VEC3 of FLOAT, or of normalized BYTE or SHORT.
const DISPLACEMENTS: Expected = Expected {
    components: &[3],
    types: |v| {
        v.component_type == ComponentType::F32
            || (v.normalized && matches!(v.component_type, ComponentType::I8 | ComponentType::I16))
    },
    description: "VEC3 of FLOAT, or of normalized BYTE or SHORT",
};

fn read_displacements(
    input: &MeshInput,
    index: usize,
    count: usize,
    what: &str,
    at: &str,
    budget: &mut MemoryBudget,
) -> Result<Vec<DVec3>, Problem> {
    let values = read_per_vertex(input, index, count, what, at, budget, &DISPLACEMENTS)?;
    budget.charge_elements(count as u64, 24, at)?;
    let out = values.elements::<3>().map(DVec3::from_array).collect();
    budget.refund(values.data.len() as u64 * 8);
    Ok(out)
}

/// A weights list fitted to `targets` entries: padded with zeros or cut, with a warning at `at` when its length
/// is wrong.
pub(crate) fn fit_weights(weights: &[f32], targets: usize, at: &str, warnings: &mut Warnings) -> Vec<f64> {
    if weights.len() != targets {
        warnings.push(
            WarningKind::Repaired,
            at,
            format!(
                "weights has {} entries for {targets} morph targets: padded with 0 or cut",
                weights.len()
            ),
        );
    }
    let mut out: Vec<f64> = weights.iter().take(targets).map(|&w| f64::from(w)).collect();
    out.resize(targets, 0.0);
    out
}
