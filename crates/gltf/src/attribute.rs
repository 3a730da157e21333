//! Per-vertex attributes beyond POSITION and NORMAL: TEXCOORD_0 (texture coordinates) and COLOR_0 (vertex
//! colours), read through the checked accessor reader, their counts checked against POSITION and every value
//! checked to be finite. Float colours outside [0, 1] are clamped with a warning.

use glam::{Vec2, Vec4};
use gltf::json::accessor::ComponentType;

use crate::accessor::{self, Values};
use crate::budget::MemoryBudget;
use crate::error::{Problem, WarningKind, Warnings};
use crate::mesh::MeshInput;

/// FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT: the component types glTF allows for TEXCOORD_n, COLOR_n
/// and WEIGHTS_n.
pub(crate) fn float_or_unsigned_normalized(values: &Values) -> bool {
    match values.component_type {
        ComponentType::F32 => true,
        ComponentType::U8 | ComponentType::U16 => values.normalized,
        _ => false,
    }
}

/// What a per-vertex accessor must hold.
pub(crate) struct Expected {
    /// The element sizes allowed (2 for VEC2, …).
    pub components: &'static [usize],
    /// The component types allowed.
    pub types: fn(&Values) -> bool,
    /// Both, as the error says them: "VEC2 of FLOAT, or of normalized UNSIGNED_BYTE or UNSIGNED_SHORT".
    pub description: &'static str,
}

/// Reads accessor `index` as per-vertex data `what` of a primitive (at `at`) with `count` vertices: its element
/// and component types as `expected` says, one element per vertex, every value finite.
pub(crate) fn read_per_vertex(
    input: &MeshInput,
    index: usize,
    count: usize,
    what: &str,
    at: &str,
    budget: &mut MemoryBudget,
    expected: &Expected,
) -> Result<Values, Problem> {
    let values = accessor::read(input.root, input.buffers, index, budget)?;
    if !expected.components.contains(&values.components) || !(expected.types)(&values) {
        return Err(Problem::data(
            format!("accessors[{index}]"),
            format!("{what} must be {}", expected.description),
        ));
    }
    if values.count() != count {
        return Err(Problem::data(
            at,
            format!(
                "{what} (accessors[{index}]) has {} elements but POSITION has {count}",
                values.count()
            ),
        ));
    }
    if let Some(i) = values.data.iter().position(|v| !v.is_finite()) {
        return Err(Problem::data(
            at,
            format!(
                "{what} (accessors[{index}]) element {} is not finite",
                i / values.components.max(1)
            ),
        ));
    }
    Ok(values)
}

/// TEXCOORD_0 of a primitive with `count` vertices: VEC2 of FLOAT, or of normalized UNSIGNED_BYTE or
/// UNSIGNED_SHORT.
pub(crate) fn texture_coordinates(
    input: &MeshInput,
    index: usize,
    count: usize,
    at: &str,
    budget: &mut MemoryBudget,
) -> Result<Vec<Vec2>, Problem> {
    let expected = Expected {
        components: &[2],
        types: float_or_unsigned_normalized,
        description: "VEC2 of FLOAT, or of normalized UNSIGNED_BYTE or UNSIGNED_SHORT",
    };
    let values = read_per_vertex(input, index, count, "TEXCOORD_0", at, budget, &expected)?;
    budget.charge_elements(count as u64, 8, at)?;
    let uvs = values
        .elements::<2>()
        .map(|[u, v]| Vec2::new(u as f32, v as f32))
        .collect();
    budget.refund(values.data.len() as u64 * 8);
    Ok(uvs)
}

/// COLOR_0 of a primitive with `count` vertices: VEC3 (alpha 1) or VEC4 of FLOAT, or of normalized UNSIGNED_BYTE
/// or UNSIGNED_SHORT; linear RGBA. Float components outside [0, 1] are clamped, with a warning.
pub(crate) fn colours(
    input: &MeshInput,
    index: usize,
    count: usize,
    at: &str,
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<Vec<Vec4>, Problem> {
    let expected = Expected {
        components: &[3, 4],
        types: float_or_unsigned_normalized,
        description: "VEC3 or VEC4 of FLOAT, or of normalized UNSIGNED_BYTE or UNSIGNED_SHORT",
    };
    let values = read_per_vertex(input, index, count, "COLOR_0", at, budget, &expected)?;
    let n = values.components;
    budget.charge_elements(count as u64, 16, at)?;
    let mut clamped = 0usize;
    let mut unit = |v: f64| {
        if (0.0..=1.0).contains(&v) {
            v as f32
        } else {
            clamped += 1;
            v.clamp(0.0, 1.0) as f32
        }
    };
    let colours = values
        .data
        .chunks_exact(n)
        .map(|c| {
            let alpha = if n == 4 { unit(c[3]) } else { 1.0 };
            Vec4::new(unit(c[0]), unit(c[1]), unit(c[2]), alpha)
        })
        .collect();
    budget.refund(values.data.len() as u64 * 8);
    if clamped > 0 {
        warnings.push(
            WarningKind::Repaired,
            at,
            format!("COLOR_0 (accessors[{index}]) has {clamped} components outside [0, 1]: clamped"),
        );
    }
    Ok(colours)
}
