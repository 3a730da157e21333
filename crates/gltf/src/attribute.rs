//! Per-vertex attributes beyond POSITION and NORMAL: TEXCOORD_0 (texture coordinates) and COLOR_0 (vertex
//! colours), read through the checked accessor reader, their counts checked against POSITION and every value
//! checked to be finite. Float colours outside [0, 1] are clamped with a warning.

use glam::{Vec2, Vec4};
use gltf::json::accessor::ComponentType;

use crate::accessor::{self, Values};
use crate::budget::MemoryBudget;
use crate::error::{Problem, WarningKind, Warnings};
use crate::mesh::MeshInput;

/// FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT: the component types glTF allows for TEXCOORD_n and
/// COLOR_n.
fn allowed(values: &Values) -> bool {
    match values.component_type {
        ComponentType::F32 => true,
        ComponentType::U8 | ComponentType::U16 => values.normalized,
        _ => false,
    }
}

/// Reads accessor `index` as attribute `what` of a primitive (at `at`) with `count` vertices: the component type
/// and count checked, every value finite. The caller checks the element type.
fn read(
    input: &MeshInput,
    index: usize,
    count: usize,
    what: &str,
    at: &str,
    budget: &mut MemoryBudget,
) -> Result<Values, Problem> {
    let values = accessor::read(input.root, input.buffers, index, budget)?;
    if !allowed(&values) {
        return Err(Problem::data(
            format!("accessors[{index}]"),
            format!("{what} must be FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT"),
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
    let values = read(input, index, count, "TEXCOORD_0", at, budget)?;
    if values.components != 2 {
        return Err(Problem::data(format!("accessors[{index}]"), "TEXCOORD_0 must be VEC2"));
    }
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
    let values = read(input, index, count, "COLOR_0", at, budget)?;
    let n = values.components;
    if n != 3 && n != 4 {
        return Err(Problem::data(
            format!("accessors[{index}]"),
            "COLOR_0 must be VEC3 or VEC4",
        ));
    }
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
