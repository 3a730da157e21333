//! Meshes on the GPU: uploaded once per `MeshHandle` and shared by every object that draws them; a mesh whose
//! vertex arrays exceed the device's largest storage-buffer binding is uploaded as chunks that fit
//! (`mesh_chunks`), drawn one after the other.

use std::collections::HashMap;

use bevy_ecs::world::WorldId;
use glint_scene::{Mesh, MeshHandle, Meshes};
use wgpu::util::DeviceExt;

use crate::flat_layout::{FlatLayout, Provoking};
use crate::triangle_culling::CullMesh;

/// One uploaded mesh: one chunk, or several where it exceeds the storage-binding limit.
pub struct GpuMesh {
    /// The chunks, drawn in order with the same instances.
    pub chunks: Vec<GpuMeshChunk>,
    /// The mesh's bounding sphere (local centre, radius), for the per-object light lists.
    pub bounds: (glam::DVec3, f64),
    /// Vertices and triangles of the whole mesh (what the lighting cache keeps an entry for).
    pub counts: (u32, u32),
    /// What triangle culling (`triangle_culling`) reads of a mesh in one chunk; `None` for a split mesh.
    pub cull: Option<CullMesh>,
    /// Which upload this is, unique in the store's life: a handle of another world, or uploaded again, is
    /// another mesh.
    pub upload: u64,
}

/// A part of a mesh that fits every binding: its own vertex arrays and indices.
pub struct GpuMeshChunk {
    /// Positions, normals, indices, texture coordinates and colours, bound as group 1 (the last two a 16-byte
    /// placeholder where the mesh has none: the object's flags say whether to read them).
    pub bind_group: wgpu::BindGroup,
    /// The indices, also bound as the index buffer for the indexed (Gouraud, Phong) draws.
    pub indices: wgpu::Buffer,
    /// Positions, normals, texture coordinates and colours: the buffers of the storage bindings, also bound as the
    /// Gouraud and Phong draws' vertex buffers (one upload for every mode).
    pub vertex_buffers: [wgpu::Buffer; 4],
    /// The flat draw's index buffer and second vertex buffer (`flat_layout`, also bound as storage for culled
    /// draws): per layout vertex, 32 bytes: the mesh vertex it is at and the triangle it provokes (its positions are
    /// in `vertex_buffers[0]`, after the mesh's own), then that triangle's object-space centroid and face normal
    /// (not normalised), worked out once here in f64 instead of by every lit vertex invocation from three indices
    /// and three positions ([`flat_vertices`]).
    pub flat: [wgpu::Buffer; 2],
    /// Number of indices (three per triangle).
    pub index_count: u32,
    /// Bytes of its buffers.
    pub bytes: u64,
}

/// Every mesh uploaded so far, from one world: a `MeshHandle` is an index into that world's `Meshes`, so another
/// world's handle 0 is another mesh.
#[derive(Default)]
pub struct MeshStore {
    meshes: HashMap<MeshHandle, GpuMesh>,
    world: Option<WorldId>,
    /// `Meshes::released` when the store last swept itself.
    released_seen: u64,
    /// Meshes uploaded so far (the next `GpuMesh::upload`).
    uploads: u64,
}

/// A storage buffer may not be empty: pad an empty slice to one element.
fn non_empty(bytes: &[u8]) -> &[u8] {
    if bytes.is_empty() { &[0; 16] } else { bytes }
}

impl MeshStore {
    /// Makes the store hold meshes of `world`: switching worlds drops every mesh uploaded for the previous one.
    pub fn use_world(&mut self, world: WorldId) {
        if self.world != Some(world) {
            self.meshes.clear();
            self.world = Some(world);
            self.released_seen = 0;
        }
    }

    /// Drops the GPU copies of meshes the world's store has freed. Costs nothing when the store freed nothing since
    /// the last sweep.
    pub fn sweep(&mut self, meshes: &Meshes) {
        if meshes.released() == self.released_seen {
            return;
        }
        self.released_seen = meshes.released();
        self.meshes.retain(|&handle, _| meshes.get(handle).is_some());
    }

    /// Bytes of the meshes uploaded.
    pub fn bytes(&self) -> u64 {
        self.meshes.values().flat_map(|m| &m.chunks).map(|c| c.bytes).sum()
    }

    /// Uploads `mesh` under `handle` unless it is there already, split into chunks where one of its arrays is
    /// larger than `max_binding` bytes.
    pub fn ensure(
        &mut self,
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        handle: MeshHandle,
        mesh: &Mesh,
        max_binding: u64,
        provoking: Provoking,
    ) {
        let uploads = &mut self.uploads;
        self.meshes.entry(handle).or_insert_with(|| {
            *uploads += 1;
            let mut cull = None;
            let chunks = match crate::mesh_chunks::split(mesh, max_binding) {
                None => {
                    let (chunk, kept) = upload(device, layout, mesh, provoking);
                    cull = Some(kept);
                    vec![chunk]
                }
                Some(parts) => {
                    tracing::debug!(
                        chunks = parts.len(),
                        max_binding,
                        "mesh split over the storage-binding limit"
                    );
                    parts
                        .iter()
                        .map(|part| upload(device, layout, part, provoking).0)
                        .collect()
                }
            };
            let (centre, radius) = mesh.bounding_sphere();
            GpuMesh {
                chunks,
                bounds: (centre.as_dvec3(), f64::from(radius)),
                counts: (mesh.positions().len() as u32, mesh.triangle_count() as u32),
                cull,
                upload: *uploads,
            }
        });
    }

    /// The uploaded mesh for `handle`.
    pub fn get(&self, handle: MeshHandle) -> Option<&GpuMesh> {
        self.meshes.get(&handle)
    }
}

/// Uploads one mesh (or chunk) that fits every binding; returns it with what culling its triangles reads.
fn upload(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    mesh: &Mesh,
    provoking: Provoking,
) -> (GpuMeshChunk, CullMesh) {
    let buffer = |label: &str, contents: &[u8], usage: wgpu::BufferUsages| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: non_empty(contents),
            usage,
        })
    };
    let storage = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::VERTEX;
    // The flat layout's added vertices (copies of mesh vertices) get their positions after the mesh's, so that the
    // flat draw reads positions as a vertex buffer too; the other modes never index past the mesh's own.
    let flat = FlatLayout::new(mesh.indices(), mesh.positions().len(), provoking);
    let mut all_positions = mesh.positions().to_vec();
    all_positions.extend(
        flat.vertices[mesh.positions().len()..]
            .iter()
            .map(|&[v, _]| mesh.positions()[v as usize]),
    );
    let positions = buffer("positions", bytemuck::cast_slice(&all_positions), storage);
    let normals = buffer("normals", bytemuck::cast_slice(mesh.normals()), storage);
    let indices = buffer(
        "indices",
        bytemuck::cast_slice(mesh.indices()),
        wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::INDEX,
    );
    let uvs = buffer(
        "texture coordinates",
        bytemuck::cast_slice(mesh.texture_coordinates().unwrap_or_default()),
        storage,
    );
    let colours = buffer(
        "colours",
        bytemuck::cast_slice(mesh.colours().unwrap_or_default()),
        storage,
    );
    let layout_vertices = flat_vertices(mesh, &flat.vertices);
    let layout_indices = flat.indices.clone();
    let layout_sources: Vec<u32> = flat.vertices.iter().map(|&[v, _]| v).collect();
    let flat = [
        buffer(
            "flat indices",
            bytemuck::cast_slice(&flat.indices),
            wgpu::BufferUsages::INDEX,
        ),
        buffer("flat vertices", bytemuck::cast_slice(&layout_vertices), storage),
    ];
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("glint mesh"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: positions.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: normals.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: indices.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 3,
                resource: uvs.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 4,
                resource: colours.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 5,
                resource: flat[1].as_entire_binding(),
            },
        ],
    });
    let cull = CullMesh::new(
        mesh.positions().to_vec(),
        mesh.indices().to_vec(),
        layout_indices,
        &layout_sources,
    );
    let chunk = GpuMeshChunk {
        bytes: [&positions, &normals, &indices, &uvs, &colours, &flat[0], &flat[1]]
            .iter()
            .map(|b| b.size())
            .sum(),
        bind_group,
        indices,
        index_count: mesh.indices().len() as u32,
        vertex_buffers: [positions, normals, uvs, colours],
        flat,
    };
    (chunk, cull)
}

/// The flat layout's vertices as the flat draw reads them (`GpuMeshChunk::flat`): per layout vertex (`[mesh vertex,
/// triangle it provokes]`), those two, then the object-space centroid and face normal of its triangle
/// (`cross(b − a, c − a)` over the mesh's corners in order), in f64 rounded to f32, as bits: eight words.
fn flat_vertices(mesh: &Mesh, layout: &[[u32; 2]]) -> Vec<[u32; 8]> {
    let corner = |i: u32| mesh.positions()[i as usize].as_dvec3();
    let faces: Vec<[f32; 6]> = mesh
        .indices()
        .chunks_exact(3)
        .map(|t| {
            let [a, b, c] = [corner(t[0]), corner(t[1]), corner(t[2])];
            let centroid = ((a + b + c) / 3.0).as_vec3();
            let normal = (b - a).cross(c - a).as_vec3();
            [centroid.x, centroid.y, centroid.z, normal.x, normal.y, normal.z]
        })
        .collect();
    layout
        .iter()
        .map(|&[v, t]| {
            let face = faces.get(t as usize).copied().unwrap_or_default();
            let mut out = [v, t, 0, 0, 0, 0, 0, 0];
            for (word, value) in out[2..].iter_mut().zip(face) {
                *word = value.to_bits();
            }
            out
        })
        .collect()
}
