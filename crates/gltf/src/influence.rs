//! JOINTS_n / WEIGHTS_n → per-vertex joint influences: four per set, every set the primitive has (JOINTS_0 and
//! WEIGHTS_0, then _1, …). Joints are VEC4 of UNSIGNED_BYTE or UNSIGNED_SHORT; weights VEC4 of FLOAT or of
//! normalized UNSIGNED_BYTE or UNSIGNED_SHORT — every component type glTF 2.0 §3.7.2.1 allows. Every weight
//! must be finite and ≥ 0 and every vertex needs one above 0 (else an error; a weights accessor without any data
//! — no bufferView, no sparse — binds nothing and leaves the primitive unskinned, with a warning); a vertex whose weights do not sum
//! to 1 (within 2·10⁻³, looser than the quantisation of normalized bytes) is renormalised with one warning per
//! primitive naming the accessor. Joint indices are checked against the skin at the node (`document.rs`).

use gltf::json::accessor::ComponentType;
use gltf::json::mesh::Semantic;
use gltf::json::validation::Checked;

use crate::accessor::Values;
use crate::attribute::{Expected, float_or_unsigned_normalized, read_per_vertex};
use crate::budget::MemoryBudget;
use crate::error::{Problem, WarningKind, Warnings};
use crate::mesh::MeshInput;

/// How far a vertex's weights may sum from 1 before it is reported (it is renormalised either way).
const SUM_TOLERANCE: f64 = 2e-3;

/// A primitive's joint influences as read, before they are tied to a skin.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct RawInfluences {
    /// Influences per vertex (4 per JOINTS_n/WEIGHTS_n set).
    pub per_vertex: usize,
    /// Joint indices, `per_vertex` per vertex.
    pub joints: Vec<u16>,
    /// Weights, renormalised to sum to 1 per vertex.
    pub weights: Vec<f64>,
    /// The JOINTS_0 accessor, for messages.
    pub joints_accessor: usize,
    /// The largest joint index with a weight above 0.
    pub max_joint: u16,
}

impl RawInfluences {
    /// The same influences per triangle corner (for a primitive unwelded for its face normals).
    pub fn unwelded(&self, corners: &[u32]) -> Self {
        let n = self.per_vertex;
        let mut joints = Vec::with_capacity(corners.len() * n);
        let mut weights = Vec::with_capacity(corners.len() * n);
        for &v in corners {
            let range = v as usize * n..(v as usize + 1) * n;
            joints.extend_from_slice(&self.joints[range.clone()]);
            weights.extend_from_slice(&self.weights[range]);
        }
        Self {
            joints,
            weights,
            ..self.clone()
        }
    }
}

/// Reads every JOINTS_n/WEIGHTS_n set of a primitive with `count` vertices (`None` when it has no JOINTS_0).
pub(crate) fn read(
    input: &MeshInput,
    primitive: &gltf::json::mesh::Primitive,
    count: usize,
    at: &str,
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<Option<RawInfluences>, Problem> {
    let attribute = |semantic: Semantic| primitive.attributes.get(&Checked::Valid(semantic)).map(|i| i.value());
    let mut sets = Vec::new();
    for set in 0u32.. {
        match (attribute(Semantic::Joints(set)), attribute(Semantic::Weights(set))) {
            (Some(j), Some(w)) => sets.push((j, w)),
            (None, None) => break,
            (Some(j), None) => {
                return Err(Problem::data(
                    at,
                    format!("JOINTS_{set} (accessors[{j}]) has no WEIGHTS_{set}"),
                ));
            }
            (None, Some(w)) => {
                return Err(Problem::data(
                    at,
                    format!("WEIGHTS_{set} (accessors[{w}]) has no JOINTS_{set}"),
                ));
            }
        }
    }
    let Some(&(joints_accessor, weights_accessor)) = sets.first() else {
        return Ok(None);
    };
    let no_data = |a: usize| {
        input
            .root
            .accessors
            .get(a)
            .is_some_and(|a| a.buffer_view.is_none() && a.sparse.is_none())
    };
    if let Some(&(_, w)) = sets.iter().find(|(_, w)| no_data(*w)) {
        // glTF reads such an accessor as all zeros: valid, but it binds no vertex to any joint.
        warnings.push(
            WarningKind::Repaired,
            at,
            format!("WEIGHTS (accessors[{w}]) has no bufferView or sparse data, so every weight is 0: drawn unskinned"),
        );
        return Ok(None);
    }
    let per_vertex = 4 * sets.len();
    budget.charge_elements(count as u64, per_vertex as u64 * 10, at)?;
    let mut joints = vec![0u16; count * per_vertex];
    let mut weights = vec![0.0f64; count * per_vertex];
    for (s, &(j, w)) in sets.iter().enumerate() {
        let jv = read_per_vertex(input, j, count, &format!("JOINTS_{s}"), at, budget, &JOINTS)?;
        let wv = read_per_vertex(input, w, count, &format!("WEIGHTS_{s}"), at, budget, &WEIGHTS)?;
        for v in 0..count {
            for c in 0..4 {
                let k = v * per_vertex + 4 * s + c;
                joints[k] = jv.data[4 * v + c] as u16;
                let weight = wv.data[4 * v + c];
                if !weight.is_finite() || weight < 0.0 {
                    return Err(Problem::data(
                        at,
                        format!("WEIGHTS_{s} (accessors[{w}]) vertex {v} has weight {weight}: weights must be ≥ 0"),
                    ));
                }
                weights[k] = weight;
            }
        }
        budget.refund((jv.data.len() + wv.data.len()) as u64 * 8);
    }
    let mut off = 0usize;
    let mut example = None;
    let mut max_joint = 0u16;
    for (v, w) in weights.chunks_exact_mut(per_vertex).enumerate() {
        let sum: f64 = w.iter().sum();
        if sum <= 0.0 {
            return Err(Problem::data(
                at,
                format!("WEIGHTS_0 (accessors[{weights_accessor}]) vertex {v}: every weight is 0"),
            ));
        }
        if (sum - 1.0).abs() > SUM_TOLERANCE {
            off += 1;
            example.get_or_insert((v, sum));
        }
        w.iter_mut().for_each(|x| *x /= sum);
        for (c, x) in w.iter().enumerate() {
            if *x > 0.0 {
                max_joint = max_joint.max(joints[v * per_vertex + c]);
            }
        }
    }
    if let Some((v, sum)) = example {
        warnings.push(
            WarningKind::Repaired,
            at,
            format!(
                "WEIGHTS_0 (accessors[{weights_accessor}]): {off} vertices' weights do not sum to 1 (vertex {v}: \
                 {sum}): renormalised"
            ),
        );
    }
    Ok(Some(RawInfluences {
        per_vertex,
        joints,
        weights,
        joints_accessor,
        max_joint,
    }))
}

fn joints_ok(v: &Values) -> bool {
    !v.normalized && matches!(v.component_type, ComponentType::U8 | ComponentType::U16)
}

/// JOINTS_n: VEC4 of UNSIGNED_BYTE or UNSIGNED_SHORT, not normalized.
const JOINTS: Expected = Expected {
    components: &[4],
    types: joints_ok,
    description: "VEC4 of UNSIGNED_BYTE or UNSIGNED_SHORT (not normalized)",
};

/// WEIGHTS_n: VEC4 of FLOAT, or of normalized UNSIGNED_BYTE or UNSIGNED_SHORT.
const WEIGHTS: Expected = Expected {
    components: &[4],
    types: float_or_unsigned_normalized,
    description: "VEC4 of FLOAT, or of normalized UNSIGNED_BYTE or UNSIGNED_SHORT",
};
