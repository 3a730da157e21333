//! glTF mesh primitives → glint meshes: POSITION and NORMAL (flat normals where a primitive has none, as glTF 2.0
//! §3.7.2.1 requires), TEXCOORD_0 and COLOR_0 (`attribute.rs`; kept through the flat-normal unwelding),
//! JOINTS_n/WEIGHTS_n (`influence.rs`) and morph targets (`morph.rs`), both unwelded with the corners too,
//! u8/u16/u32 indices or none, TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN as triangle lists. Points and lines are
//! reported and skipped; TEXCOORD_1 and above, COLOR_1 and above are not read.

use glam::Vec3;
use glint_scene::Mesh;
use gltf::json::Root;
use gltf::json::accessor::ComponentType;
use gltf::json::mesh::{Mode, Semantic};
use gltf::json::validation::Checked;

use glint_motion::deform::MorphTarget;

use crate::accessor::{self, Values};
use crate::attribute;
use crate::budget::MemoryBudget;
use crate::error::{Problem, WarningKind, Warnings};
use crate::influence::{self, RawInfluences};
use crate::morph;

/// One drawable primitive of a glTF mesh.
#[derive(Debug, Clone)]
pub(crate) struct Primitive {
    /// The triangles.
    pub mesh: Mesh,
    /// The glTF material index (`None`: glTF's default material).
    pub material: Option<usize>,
    /// The primitive's index in its glTF mesh.
    pub index: usize,
    /// What deforms it: joint influences and morph targets, per vertex of `mesh`.
    pub deform: Deform,
}

/// The deformation data of a primitive, per vertex of its glint mesh.
#[derive(Debug, Clone, Default)]
pub(crate) struct Deform {
    /// JOINTS_n/WEIGHTS_n.
    pub influences: Option<RawInfluences>,
    /// Morph targets.
    pub targets: Vec<MorphTarget>,
    /// The normals are generated face normals (the primitive has no NORMAL).
    pub face_normals: bool,
}

impl Deform {
    /// Whether anything deforms the primitive.
    pub fn any(&self) -> bool {
        self.influences.is_some() || !self.targets.is_empty()
    }
}

/// Everything needed while converting.
pub(crate) struct MeshInput<'a> {
    pub root: &'a Root,
    pub buffers: &'a [Vec<u8>],
}

/// Converts every primitive of mesh `index`; primitives glint cannot draw are skipped with a warning.
pub(crate) fn convert(
    input: &MeshInput,
    index: usize,
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<Vec<Primitive>, Problem> {
    let Some(mesh) = input.root.meshes.get(index) else {
        return Err(Problem::data(format!("meshes[{index}]"), "does not exist"));
    };
    let counts: Vec<usize> = mesh
        .primitives
        .iter()
        .map(|p| p.targets.as_ref().map_or(0, Vec::len))
        .collect();
    if counts.windows(2).any(|w| w[0] != w[1]) {
        return Err(Problem::data(
            format!("meshes[{index}]"),
            format!("its primitives have different numbers of morph targets ({counts:?})"),
        ));
    }
    let mut out = Vec::new();
    for (p, primitive) in mesh.primitives.iter().enumerate() {
        let at = format!("meshes[{index}].primitives[{p}]");
        if let Some((mesh, deform)) = convert_primitive(input, primitive, &at, budget, warnings)? {
            out.push(Primitive {
                mesh,
                material: primitive.material.map(|m| m.value()),
                index: p,
                deform,
            });
        }
    }
    Ok(out)
}

/// The number of morph targets of mesh `index` (the same for all its primitives) and its default weights.
pub(crate) fn default_weights(root: &Root, index: usize, warnings: &mut Warnings) -> Vec<f64> {
    let Some(mesh) = root.meshes.get(index) else {
        return Vec::new();
    };
    let targets = morph_target_count(root, index);
    match &mesh.weights {
        Some(w) => morph::fit_weights(w, targets, &format!("meshes[{index}].weights"), warnings),
        None => vec![0.0; targets],
    }
}

/// The number of morph targets of mesh `index` (its first primitive's).
pub(crate) fn morph_target_count(root: &Root, index: usize) -> usize {
    root.meshes
        .get(index)
        .and_then(|m| m.primitives.first())
        .and_then(|p| p.targets.as_ref())
        .map_or(0, Vec::len)
}

fn convert_primitive(
    input: &MeshInput,
    primitive: &gltf::json::mesh::Primitive,
    at: &str,
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<Option<(Mesh, Deform)>, Problem> {
    let fail = |reason: String| Problem::data(at, reason);
    let mode = match primitive.mode {
        Checked::Valid(m) => m,
        Checked::Invalid => return Err(fail("invalid mode".into())),
    };
    if !matches!(mode, Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan) {
        warnings.push(
            WarningKind::Unsupported,
            at,
            format!("mode {mode:?} is not drawn (glint draws triangles only): primitive skipped"),
        );
        return Ok(None);
    }
    let attribute = |semantic: Semantic| primitive.attributes.get(&Checked::Valid(semantic)).map(|i| i.value());
    let Some(position_index) = attribute(Semantic::Positions) else {
        warnings.push(WarningKind::Unsupported, at, "no POSITION attribute: primitive skipped");
        return Ok(None);
    };
    let positions = read_vec3(input, position_index, budget, "POSITION")?;
    if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
        return Err(fail(format!(
            "POSITION (accessors[{position_index}]) element {i} is not finite"
        )));
    }
    let normals = match attribute(Semantic::Normals) {
        Some(n) => {
            let normals = read_vec3(input, n, budget, "NORMAL")?;
            if normals.len() != positions.len() {
                return Err(fail(format!(
                    "NORMAL has {} elements but POSITION has {}",
                    normals.len(),
                    positions.len()
                )));
            }
            if let Some(i) = normals.iter().position(|p| !p.is_finite()) {
                return Err(fail(format!("NORMAL (accessors[{n}]) element {i} is not finite")));
            }
            Some(normals)
        }
        None => None,
    };
    let vertex_count = u32::try_from(positions.len()).map_err(|_| fail("more than 2³² vertices".into()))?;
    let order = match primitive.indices {
        Some(i) => read_indices(input, i.value(), budget)?,
        None => {
            budget.charge_elements(u64::from(vertex_count), 4, at)?;
            (0..vertex_count).collect()
        }
    };
    if let Some((k, &bad)) = order.iter().enumerate().find(|(_, i)| **i >= vertex_count) {
        return Err(fail(format!(
            "index {bad} (element {k}) is beyond the {vertex_count} vertices"
        )));
    }
    let triangles = triangulate(mode, &order, budget, at)?;
    if mode == Mode::Triangles && order.len() % 3 != 0 {
        warnings.push(
            WarningKind::Repaired,
            at,
            format!(
                "{} indices is not a whole number of triangles: the last {} are ignored",
                order.len(),
                order.len() % 3
            ),
        );
    }
    if triangles.is_empty() {
        warnings.push(WarningKind::Repaired, at, "no complete triangle: primitive skipped");
        return Ok(None);
    }
    let count = positions.len();
    let uvs = attribute(Semantic::TexCoords(0))
        .map(|i| attribute::texture_coordinates(input, i, count, at, budget))
        .transpose()?;
    let colours = attribute(Semantic::Colors(0))
        .map(|i| attribute::colours(input, i, count, at, budget, warnings))
        .transpose()?;
    let mut deform = Deform {
        influences: influence::read(input, primitive, count, at, budget, warnings)?,
        targets: morph::read_targets(input, primitive, count, normals.is_some(), at, budget, warnings)?,
        face_normals: normals.is_none(),
    };
    if deform.face_normals && deform.any() {
        // The mesh is unwelded below, corner after corner of `triangles`: so are its influences and targets.
        let unweld =
            |v: &Option<Vec<glam::DVec3>>| v.as_ref().map(|v| triangles.iter().map(|&i| v[i as usize]).collect());
        budget.charge_elements(triangles.len() as u64, 24 * 3 * deform.targets.len() as u64 + 40, at)?;
        deform.influences = deform.influences.map(|i| i.unwelded(&triangles));
        for t in &mut deform.targets {
            *t = MorphTarget {
                positions: unweld(&t.positions),
                normals: None,
                tangents: unweld(&t.tangents),
            };
        }
    }
    let mesh = match normals {
        Some(normals) => {
            budget.charge_elements(count as u64, 24, at)?;
            Mesh::new(positions, normals, triangles).and_then(|m| with_attributes(m, uvs, colours))
        }
        None => {
            // Per corner: position and normal (24 bytes), index (4), texture coordinates (8), colour (16); and the
            // indexed mesh's placeholder normals while it is unwelded.
            let corner = 28 + if uvs.is_some() { 8 } else { 0 } + if colours.is_some() { 16 } else { 0 };
            budget.charge_elements(triangles.len() as u64, corner, at)?;
            budget.charge_elements(count as u64, 12, at)?;
            let flat = flat_shaded(positions, triangles, uvs, colours);
            budget.refund(count as u64 * 12);
            flat
        }
    };
    mesh.map(|m| Some((m, deform))).map_err(|e| fail(e.to_string()))
}

/// A mesh with the texture coordinates and colours it has.
fn with_attributes(
    mesh: Mesh,
    uvs: Option<Vec<glam::Vec2>>,
    colours: Option<Vec<glam::Vec4>>,
) -> Result<Mesh, glint_scene::MeshError> {
    let mesh = match uvs {
        Some(uvs) => mesh.with_texture_coordinates(uvs)?,
        None => mesh,
    };
    match colours {
        Some(colours) => mesh.with_colours(colours),
        None => Ok(mesh),
    }
}

/// Unwelds every triangle and gives its three vertices its face normal, their texture coordinates and colours.
fn flat_shaded(
    positions: Vec<Vec3>,
    triangles: Vec<u32>,
    uvs: Option<Vec<glam::Vec2>>,
    colours: Option<Vec<glam::Vec4>>,
) -> Result<Mesh, glint_scene::MeshError> {
    let placeholder = vec![Vec3::ZERO; positions.len()];
    let indexed = with_attributes(Mesh::new(positions, placeholder, triangles)?, uvs, colours)?;
    Ok(indexed.unwelded_with_face_normals())
}

/// The triangle list of a primitive's vertex order (glTF 2.0 §3.7.2.1): lists as they are (a trailing partial
/// triangle dropped), strips alternating their winding so that every triangle faces the same way, fans around
/// the first vertex.
pub(crate) fn triangulate(mode: Mode, order: &[u32], budget: &mut MemoryBudget, at: &str) -> Result<Vec<u32>, Problem> {
    let n = order.len();
    let triangles = match mode {
        Mode::Triangles => n / 3,
        Mode::TriangleStrip | Mode::TriangleFan => n.saturating_sub(2),
        _ => 0,
    };
    budget.charge_elements(triangles as u64, 12, at)?;
    let mut out = Vec::with_capacity(3 * triangles);
    match mode {
        Mode::Triangles => out.extend_from_slice(&order[..3 * triangles]),
        Mode::TriangleStrip => {
            for i in 0..triangles {
                let (a, b) = if i % 2 == 0 { (i + 1, i + 2) } else { (i + 2, i + 1) };
                out.extend([order[i], order[a], order[b]]);
            }
        }
        Mode::TriangleFan => {
            for i in 0..triangles {
                out.extend([order[i + 1], order[i + 2], order[0]]);
            }
        }
        _ => {}
    }
    Ok(out)
}

fn read_vec3(input: &MeshInput, index: usize, budget: &mut MemoryBudget, what: &str) -> Result<Vec<Vec3>, Problem> {
    let values = accessor::read(input.root, input.buffers, index, budget)?;
    if values.components != 3 || values.component_type != ComponentType::F32 {
        return Err(Problem::data(
            format!("accessors[{index}]"),
            format!("{what} must be VEC3 of FLOAT"),
        ));
    }
    budget.charge_elements(values.count() as u64, 12, what)?;
    Ok(values
        .elements::<3>()
        .map(|[x, y, z]| Vec3::new(x as f32, y as f32, z as f32))
        .collect())
}

fn read_indices(input: &MeshInput, index: usize, budget: &mut MemoryBudget) -> Result<Vec<u32>, Problem> {
    let values: Values = accessor::read(input.root, input.buffers, index, budget)?;
    let ok = values.components == 1
        && !values.normalized
        && matches!(
            values.component_type,
            ComponentType::U8 | ComponentType::U16 | ComponentType::U32
        );
    if !ok {
        return Err(Problem::data(
            format!("accessors[{index}]"),
            "indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not normalized",
        ));
    }
    budget.charge_elements(values.count() as u64, 4, "indices")?;
    Ok(values.data.iter().map(|&v| v as u32).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tris(mode: Mode, n: u32) -> Vec<u32> {
        let order: Vec<u32> = (0..n).collect();
        triangulate(mode, &order, &mut MemoryBudget::new(1 << 20), "t").unwrap()
    }

    #[test]
    fn strips_alternate_winding_and_fans_turn_around_the_first_vertex() {
        assert_eq!(tris(Mode::TriangleStrip, 5), vec![0, 1, 2, 1, 3, 2, 2, 3, 4]);
        assert_eq!(tris(Mode::TriangleFan, 5), vec![1, 2, 0, 2, 3, 0, 3, 4, 0]);
        assert_eq!(tris(Mode::Triangles, 7), vec![0, 1, 2, 3, 4, 5]);
        assert!(tris(Mode::TriangleStrip, 2).is_empty());
    }

    #[test]
    fn flat_shading_gives_each_triangle_its_own_vertices_face_normal_uvs_and_colours() {
        let p = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::new(0.0, 0.0, -1.0)];
        let uvs = (0..4).map(|i| glam::Vec2::splat(i as f32)).collect();
        let colours = (0..4).map(|i| glam::Vec4::splat(i as f32 / 4.0)).collect();
        let m = flat_shaded(p, vec![0, 1, 2, 0, 3, 1], Some(uvs), Some(colours)).unwrap();
        assert_eq!(m.positions().len(), 6);
        assert_eq!(m.normals()[0], Vec3::Z);
        assert_eq!(m.normals()[3], Vec3::NEG_Y);
        let corner_uvs: Vec<f32> = m.texture_coordinates().unwrap().iter().map(|t| t.x).collect();
        assert_eq!(corner_uvs, [0.0, 1.0, 2.0, 0.0, 3.0, 1.0]);
        assert_eq!(m.colours().unwrap()[4], glam::Vec4::splat(0.75));
    }
}
