//! glTF skins → joints (node indices) and inverse bind matrices: MAT4 of FLOAT, one per joint (identity for
//! all when the skin gives none). A count that differs from the joints', a matrix that is not finite or no
//! joints at all is an error; an accessor without data (all zeros) is replaced by identities; a matrix whose last row is not (0, 0, 0, 1) is used by its affine part, with a
//! warning. Whether a skin's joints are in the scene spawned is checked when it is spawned (`spawn.rs`).

use std::sync::Arc;

use glam::{DAffine3, DMat4, DVec4};
use gltf::json::Root;
use gltf::json::accessor::ComponentType;

use crate::accessor;
use crate::budget::MemoryBudget;
use crate::error::{Problem, WarningKind, Warnings};

/// One skin of the file, converted.
#[derive(Debug, Clone, PartialEq)]
pub struct SkinDesc {
    /// The name in the file.
    pub name: Option<String>,
    /// The joints' node indices, in the order vertices' JOINTS_n refer to them.
    pub joints: Vec<usize>,
    /// One inverse bind matrix per joint.
    pub inverse_bind_matrices: Arc<[DAffine3]>,
    /// The file gave inverse bind matrices (otherwise they are all the identity).
    pub has_inverse_bind_matrices: bool,
}

/// Converts every skin of the file.
pub(crate) fn convert(
    root: &Root,
    buffers: &[Vec<u8>],
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<Vec<SkinDesc>, Problem> {
    let mut out = Vec::with_capacity(root.skins.len());
    for (i, skin) in root.skins.iter().enumerate() {
        let at = format!("skins[{i}]");
        let joints: Vec<usize> = skin.joints.iter().map(|j| j.value()).collect();
        if joints.is_empty() {
            return Err(Problem::data(&at, "has no joints"));
        }
        if let Some(j) = joints.iter().find(|&&j| j >= root.nodes.len()) {
            return Err(Problem::data(&at, format!("joint node {j} does not exist")));
        }
        let mut seen = std::collections::HashSet::new();
        if let Some(j) = joints.iter().find(|j| !seen.insert(**j)) {
            warnings.push(WarningKind::Data, &at, format!("joint node {j} is listed twice"));
        }
        let no_data = skin
            .inverse_bind_matrices
            .and_then(|a| root.accessors.get(a.value()))
            .is_some_and(|a| a.buffer_view.is_none() && a.sparse.is_none());
        if no_data {
            warnings.push(
                WarningKind::Repaired,
                format!("{at}.inverseBindMatrices"),
                "the accessor has no bufferView or sparse data (all zeros): the identity is used",
            );
        }
        let matrices: Vec<DAffine3> = match skin.inverse_bind_matrices.filter(|_| !no_data) {
            None => vec![DAffine3::IDENTITY; joints.len()],
            Some(a) => {
                let a = a.value();
                let values = accessor::read(root, buffers, a, budget)?;
                let name = format!("{at}.inverseBindMatrices (accessors[{a}])");
                if values.components != 16 || values.component_type != ComponentType::F32 {
                    return Err(Problem::data(name, "must be MAT4 of FLOAT"));
                }
                if values.count() != joints.len() {
                    return Err(Problem::data(
                        name,
                        format!("has {} matrices for {} joints", values.count(), joints.len()),
                    ));
                }
                let mut matrices = Vec::with_capacity(joints.len());
                let mut projective = 0;
                for (k, m) in values.elements::<16>().enumerate() {
                    let m = DMat4::from_cols_array(&m);
                    if !m.is_finite() {
                        return Err(Problem::data(&name, format!("matrix {k} is not finite")));
                    }
                    if m.row(3) != DVec4::new(0.0, 0.0, 0.0, 1.0) {
                        projective += 1;
                    }
                    matrices.push(DAffine3::from_mat4(m));
                }
                if projective > 0 {
                    warnings.push(
                        WarningKind::Repaired,
                        &name,
                        format!("{projective} matrices' last row is not (0, 0, 0, 1): their affine part is used"),
                    );
                }
                matrices
            }
        };
        out.push(SkinDesc {
            name: skin.name.clone(),
            joints,
            inverse_bind_matrices: Arc::from(matrices),
            has_inverse_bind_matrices: skin.inverse_bind_matrices.is_some(),
        });
    }
    Ok(out)
}
