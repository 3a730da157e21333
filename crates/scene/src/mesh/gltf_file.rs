//! Reading the first mesh of a .gltf/.glb file, defensively: the file is read with a size cap, GLB chunks and
//! buffer URIs are resolved here (never by the gltf crate's importers, which trust what a header claims), and every
//! accessor range is checked with overflow-checked arithmetic before a byte is read.

use std::path::{Component, Path, PathBuf};

use base64::Engine;
use glam::Vec3;
use gltf::accessor::{DataType, Dimensions};
use gltf::mesh::Mode;

use super::{Mesh, MeshError, normals};

/// The largest glTF/GLB file, or external buffer, that is read.
pub const MAX_FILE_BYTES: u64 = 256 * 1024 * 1024;

struct Reader<'a> {
    path: &'a Path,
}

impl Reader<'_> {
    fn error(&self, reason: impl Into<String>) -> MeshError {
        MeshError::File {
            path: self.path.to_path_buf(),
            reason: reason.into(),
        }
    }
}

pub(super) fn read_first_mesh(path: &Path) -> Result<Mesh, MeshError> {
    let r = Reader { path };
    let bytes = read_capped(path).map_err(|e| r.error(e))?;
    let (json, blob) = if bytes.starts_with(b"glTF") {
        split_glb(&bytes).map_err(|e| r.error(e))?
    } else {
        (&bytes[..], None)
    };
    let root = gltf::json::Root::from_slice(json).map_err(|e| r.error(format!("invalid glTF JSON: {e}")))?;
    let document = gltf::Document::from_json(root).map_err(|e| r.error(format!("invalid glTF: {e}")))?;
    let base = path.parent().unwrap_or(Path::new("."));
    let buffers = document
        .buffers()
        .map(|b| load_buffer(&b, blob, base).map_err(|e| r.error(format!("buffer {}: {e}", b.index()))))
        .collect::<Result<Vec<_>, _>>()?;
    let mesh = document
        .meshes()
        .next()
        .ok_or_else(|| r.error("the file has no mesh"))?;
    let mut merged = MeshParts::default();
    for primitive in mesh.primitives() {
        let at = |what: &str| format!("mesh {} primitive {}: {what}", mesh.index(), primitive.index());
        if primitive.mode() != Mode::Triangles {
            return Err(r.error(at(&format!(
                "mode {:?} is not supported (triangles only)",
                primitive.mode()
            ))));
        }
        let positions = primitive
            .get(&gltf::Semantic::Positions)
            .ok_or_else(|| r.error(at("no POSITION attribute")))?;
        let positions = read_vec3(&positions, &buffers).map_err(|e| r.error(at(&format!("POSITION: {e}"))))?;
        if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
            return Err(r.error(at(&format!("POSITION {i} is not finite"))));
        }
        let normals = match primitive.get(&gltf::Semantic::Normals) {
            Some(a) => Some(read_vec3(&a, &buffers).map_err(|e| r.error(at(&format!("NORMAL: {e}"))))?),
            None => None,
        };
        if normals.as_ref().is_some_and(|n| n.len() != positions.len()) {
            return Err(r.error(at("NORMAL and POSITION counts differ")));
        }
        let indices = match primitive.indices() {
            Some(a) => read_indices(&a, &buffers).map_err(|e| r.error(at(&format!("indices: {e}"))))?,
            None => (0..u32::try_from(positions.len()).map_err(|_| r.error(at("too many vertices")))?).collect(),
        };
        if let Some(&bad) = indices.iter().find(|&&i| i as usize >= positions.len()) {
            return Err(r.error(at(&format!("index {bad} is beyond the {} vertices", positions.len()))));
        }
        if !indices.len().is_multiple_of(3) {
            return Err(r.error(at("index count is not a multiple of 3")));
        }
        merged
            .append(positions, normals, &indices)
            .map_err(|e| r.error(at(&e)))?;
    }
    Mesh::new(merged.positions, merged.normals, merged.indices).map_err(|e| r.error(e.to_string()))
}

#[derive(Default)]
struct MeshParts {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    indices: Vec<u32>,
}

impl MeshParts {
    /// Appends one primitive; without normals its triangles are unwelded and get flat normals (glTF 2.0 §3.7.2.1).
    fn append(&mut self, positions: Vec<Vec3>, normals: Option<Vec<Vec3>>, indices: &[u32]) -> Result<(), String> {
        let base = u32::try_from(self.positions.len()).map_err(|_| "too many vertices".to_string())?;
        match normals {
            Some(n) => {
                self.positions.extend(positions);
                self.normals.extend(n);
                for &i in indices {
                    self.indices.push(base.checked_add(i).ok_or("too many vertices")?);
                }
            }
            None => {
                for (k, tri) in indices.chunks_exact(3).enumerate() {
                    let p = [0, 1, 2].map(|v| positions[tri[v] as usize]);
                    let n = normals::unit_face_normal(p);
                    self.positions.extend(p);
                    self.normals.extend([n; 3]);
                    let first = base.checked_add(3 * k as u32).ok_or("too many vertices")?;
                    self.indices.extend([first, first + 1, first + 2]);
                }
            }
        }
        Ok(())
    }
}

fn read_capped(path: &Path) -> Result<Vec<u8>, String> {
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read: {e}"))?;
    if meta.len() > MAX_FILE_BYTES {
        return Err(format!("{} bytes is over the {MAX_FILE_BYTES}-byte limit", meta.len()));
    }
    std::fs::read(path).map_err(|e| format!("cannot read: {e}"))
}

fn u32_at(bytes: &[u8], at: usize) -> Option<u32> {
    bytes
        .get(at..at.checked_add(4)?)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
}

/// Splits a GLB container into its JSON chunk and optional BIN chunk, checking every length it claims.
fn split_glb(bytes: &[u8]) -> Result<(&[u8], Option<&[u8]>), String> {
    let version = u32_at(bytes, 4).ok_or("truncated GLB header")?;
    if version != 2 {
        return Err(format!("GLB version {version} is not 2"));
    }
    let length = u32_at(bytes, 8).ok_or("truncated GLB header")? as usize;
    if length > bytes.len() {
        return Err(format!(
            "GLB header claims {length} bytes but the file has {}",
            bytes.len()
        ));
    }
    let mut chunks = Vec::new();
    let mut at = 12usize;
    while at < length {
        let len = u32_at(bytes, at).ok_or(format!("truncated chunk header at byte {at}"))? as usize;
        let kind = u32_at(bytes, at + 4).ok_or(format!("truncated chunk header at byte {at}"))?;
        let start = at + 8;
        let end = start
            .checked_add(len)
            .filter(|&e| e <= length)
            .ok_or(format!("chunk at byte {at} overruns the file"))?;
        chunks.push((kind, &bytes[start..end]));
        at = end;
    }
    const JSON: u32 = 0x4E4F_534A;
    const BIN: u32 = 0x004E_4942;
    match chunks.as_slice() {
        [(JSON, json), rest @ ..] => Ok((json, rest.iter().find(|(k, _)| *k == BIN).map(|(_, b)| *b))),
        _ => Err("the first GLB chunk is not JSON".into()),
    }
}

/// A buffer's bytes: the GLB blob, a data URI, or a file beside the asset (no absolute paths, no escapes upward).
fn load_buffer(buffer: &gltf::Buffer, blob: Option<&[u8]>, base: &Path) -> Result<Vec<u8>, String> {
    let data = match buffer.source() {
        gltf::buffer::Source::Bin => blob.ok_or("refers to a GLB BIN chunk the file does not have")?.to_vec(),
        gltf::buffer::Source::Uri(uri) => {
            if let Some(rest) = uri.strip_prefix("data:") {
                let (_, payload) = rest.split_once(";base64,").ok_or("data URI is not base64")?;
                base64::engine::general_purpose::STANDARD
                    .decode(payload)
                    .map_err(|e| format!("bad base64: {e}"))?
            } else {
                read_capped(&resolve_relative(base, uri)?)?
            }
        }
    };
    if data.len() < buffer.length() {
        return Err(format!(
            "byteLength {} but only {} bytes are there",
            buffer.length(),
            data.len()
        ));
    }
    Ok(data)
}

fn resolve_relative(base: &Path, uri: &str) -> Result<PathBuf, String> {
    if uri.contains(':') {
        return Err(format!(
            "URI {uri:?} has a scheme; only relative paths and data URIs are read"
        ));
    }
    let relative = Path::new(uri);
    if relative
        .components()
        .any(|c| !matches!(c, Component::Normal(_) | Component::CurDir))
    {
        return Err(format!("URI {uri:?} leaves the asset's folder"));
    }
    Ok(base.join(relative))
}

/// The bytes of each element of an accessor, after checking the whole range lies inside its view and buffer.
fn elements<'b>(accessor: &gltf::Accessor, buffers: &'b [Vec<u8>]) -> Result<Vec<&'b [u8]>, String> {
    if accessor.sparse().is_some() {
        return Err("sparse accessors are not supported here".into());
    }
    let view = accessor.view().ok_or("accessor has no buffer view")?;
    let buffer = buffers
        .get(view.buffer().index())
        .ok_or("buffer view refers to a missing buffer")?;
    let size = accessor.size();
    let stride = view.stride().unwrap_or(size);
    if stride < size {
        return Err(format!("byteStride {stride} is smaller than the element size {size}"));
    }
    let view_end = view
        .offset()
        .checked_add(view.length())
        .ok_or("buffer view range overflows")?;
    if view_end > buffer.len() {
        return Err(format!(
            "buffer view ends at byte {view_end}, past the buffer's {}",
            buffer.len()
        ));
    }
    let count = accessor.count();
    if count == 0 {
        return Ok(Vec::new());
    }
    let last_end = (count - 1)
        .checked_mul(stride)
        .and_then(|x| x.checked_add(accessor.offset()))
        .and_then(|x| x.checked_add(size))
        .ok_or("accessor range overflows")?;
    if last_end > view.length() {
        return Err(format!(
            "{count} elements need {last_end} bytes but the view has {}",
            view.length()
        ));
    }
    let start = view.offset() + accessor.offset();
    Ok((0..count)
        .map(|i| &buffer[start + i * stride..start + i * stride + size])
        .collect())
}

fn read_vec3(accessor: &gltf::Accessor, buffers: &[Vec<u8>]) -> Result<Vec<Vec3>, String> {
    if accessor.data_type() != DataType::F32 || accessor.dimensions() != Dimensions::Vec3 {
        return Err(format!(
            "expected VEC3 of FLOAT, got {:?} of {:?}",
            accessor.dimensions(),
            accessor.data_type()
        ));
    }
    let f = |b: &[u8], k: usize| f32::from_le_bytes([b[4 * k], b[4 * k + 1], b[4 * k + 2], b[4 * k + 3]]);
    Ok(elements(accessor, buffers)?
        .into_iter()
        .map(|b| Vec3::new(f(b, 0), f(b, 1), f(b, 2)))
        .collect())
}

fn read_indices(accessor: &gltf::Accessor, buffers: &[Vec<u8>]) -> Result<Vec<u32>, String> {
    if accessor.dimensions() != Dimensions::Scalar {
        return Err(format!("expected SCALAR indices, got {:?}", accessor.dimensions()));
    }
    let read: fn(&[u8]) -> u32 = match accessor.data_type() {
        DataType::U8 => |b| u32::from(b[0]),
        DataType::U16 => |b| u32::from(u16::from_le_bytes([b[0], b[1]])),
        DataType::U32 => |b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]),
        other => return Err(format!("index type {other:?} is not u8, u16 or u32")),
    };
    Ok(elements(accessor, buffers)?.into_iter().map(read).collect())
}
