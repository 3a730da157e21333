//! Cached lighting: what the vertex-lit modes light — every vertex of a Gouraud object, every triangle of a flat
//! one — is lit by a compute pass (`shaders/light_cache.wgsl`) into a buffer kept from frame to frame, and lit
//! again only for the objects whose record changed (model-view, material), or for all of them when a light, the
//! global ambient or the viewer changed or the plan was rebuilt. The draws then read their colours from it: a
//! static frame does no lighting at all, whatever the number of lights, and flat shading lights each triangle once.
//! A flat object whose inputs changed is lit in its draw that frame (per fragment, as before) and cached the first
//! frame they hold still: a small object has fewer fragments than triangles, so lighting all its triangles every
//! frame while it moves would cost more (measured: 10,000 spinning spheres under 64 lights, 2.0 s a frame lit per
//! fragment against 6.2 s lit per triangle). In a draw drawn from a culled list (`triangle_culling`), an object
//! whose inputs changed is lit that frame only at what the list keeps ([`Listed`], [`lit_in_part`]), and whole the
//! first frame they hold still: a Gouraud object at the vertices (in its draw's vertex stage under few lights, by
//! the pass under many), a flat one at the triangles, by the pass, where the list keeps no more triangles than the
//! viewport has pixels.
//!
//! With its lighting, each cached object keeps its mesh vertices' eye-space positions (`eyes`, 16 bytes each, a
//! buffer of its own so that each fits the storage-binding limit), worked out by the pass from the same model-view
//! as the draws would: a cached vertex then loads three words and applies the projection (a uniform), where working
//! its position out loaded its object's model-view lane by lane (gallivm loads a storage word lane by lane wherever
//! the index is not a constant). Phong objects are cached too, for their surfaces alone: the eye-space positions and
//! normals (`normals`, 12 bytes a vertex, a third buffer) of the vertices of the Phong objects that held still since
//! the last frame, as the vertex stage would work them out; the fragments light them as before. A Phong object whose
//! inputs changed settles as a flat one does: drawn uncached that frame, cached the first frame they hold still.
//!
//! Each entry is `shade_sides`'s result packed as 16-bit unsigned normalised pairs: the colour RGBA in two `u32`s (8
//! bytes per vertex or triangle), and for a textured object the secondary RGB in two more (16 bytes); twice that
//! for a two-sided material. An untextured object's secondary part is 0, so it is not kept: 10,000 flat spheres of
//! 960 triangles then fit lavapipe's 128 MiB storage binding (77 MB, where 16-byte entries took 154). The colours
//! are clamped to [0, 1] before they are packed and are kept to 1/65535 (1/257 of 1/255); the f16 packing functions
//! would need a shader capability some devices lack. Objects are cached in plan order while the cache fits the
//! device's largest storage binding and [`LIGHT_CACHE_BUDGET`]; the others, meshes split into chunks, and every
//! object on a device without compute shaders are lit in their draws as before.
//!
//! This module lays the cache out and decides each frame what is lit again ([`LightCache::prepare`]); `pass`
//! records the compute dispatches that light it ([`LightCache::encode`]) and keeps their pipelines.

mod pass;

use bevy_ecs::world::World;
use glint_scene::{Material, ShadingMode, SpecularModel};

use crate::RenderError;
use crate::draw_plan::DrawPlan;
use crate::gpu_buffers::GrowBuffer;
use crate::gpu_types::{ObjectData, flags};
use crate::mesh_store::MeshStore;

use pass::ComputeParts;
pub use pass::{PassCounts, PassLights};

/// The most bytes each of the lighting cache's three buffers (colours, eye-space positions, Phong normals) takes (it
/// may take less: the device's largest storage binding).
pub const LIGHT_CACHE_BUDGET: u64 = 256 << 20;

/// A Gouraud object whose inputs changed in a culled draw is lit by the cache pass at the vertices the draw's list
/// keeps ([`InCulledDraw::InPart`]) when its light list holds at least this many lights and is read through the
/// list (it leaves a light out, or the frame has over `unrolled_lights::UNROLLED_LIGHTS_MAX` lights), and in its
/// draw's vertex stage otherwise ([`InCulledDraw::InDraw`]): [`lit_in_part`]. lavapipe runs the vertex stage on one
/// thread and the pass on every core, but the pass costs more per vertex. Reading lists, the pass won from 32
/// lights (rotating spheres at 64×64, the two ways alternating twice: 10,000 under 64 lights 437, 431 ms in the
/// pass against 581, 594 in the draw; under 8 lights it lost, 265, 258 against 246, 241). Reading the lights at
/// constant indices, both ways, the draw wins or is even under 8 and 64 lights (1,000 under 8: 15–17 ms in the
/// draw against 19–21 in the pass; 10,000 under 8: 91–95 against 100–102; 1,000 under 64: 25, 34 against 36, 39;
/// 10,000 under 64: 173, 173 against 170, 189).
pub const LIT_IN_PART_FROM_LIGHTS: u32 = 32;

/// Whether a moved object drawn in `mode` in a culled draw is lit by the cache pass, in part
/// ([`InCulledDraw::InPart`]): `listed` is how many of the frame's `light_count` lights its light list holds,
/// `kept_triangles` how many triangles its draw's list keeps, `pixels` the viewport's.
///
/// - **Gouraud:** from [`LIT_IN_PART_FROM_LIGHTS`] lights read through its list; in its draw's vertex stage
///   otherwise.
/// - **Flat:** where the list keeps no more triangles than the viewport has pixels. Otherwise its draw lights it per
///   fragment, deferred (`crate::deferred`): the resolve lights each pixel once, the pass each kept triangle, with
///   every light either way. Measured rotating, culled, against the deferred draw: at 1280×720, 0.85 of the frame
///   for 10,000 spheres under 1 light (809 against 956 ms), 0.74 under 8 (856, 1,151), 0.85 under 64 (1,240,
///   1,466), 0.93 for 1,000 under 8 and 64, even under 1 (the lists keep 5.5% and 30% of the triangles: 0.61 and
///   0.33 of the pixels); at 64×64 even for 1,000 (3,000 triangles, 4,096 pixels), and for 10,000 (10,000
///   triangles) even under 1 and 8 lights and 1.08 under 64 (73 against 68 ms, three rounds).
/// - **Phong:** never (its fragments light it).
pub fn lit_in_part(mode: ShadingMode, listed: u32, light_count: usize, kept_triangles: u64, pixels: u64) -> bool {
    match mode {
        ShadingMode::Flat => kept_triangles <= pixels,
        ShadingMode::Gouraud => {
            listed >= LIT_IN_PART_FROM_LIGHTS && crate::unrolled_lights::every_light([listed], light_count).is_none()
        }
        ShadingMode::Phong => false,
    }
}

/// Where an object whose inputs changed is lit this frame, as its draw is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InCulledDraw {
    /// Its draw is drawn whole: the cache pass lights all of a Gouraud object's vertices (a flat or Phong object is
    /// lit in its draw).
    #[default]
    No,
    /// Its draw is culled and it is lit in the draw: a Gouraud object with few lights, in the draw's vertex stage at
    /// the vertices the list keeps; a Phong one by its fragments.
    InDraw,
    /// Its draw is culled and the cache pass lights what the list keeps of it: a Gouraud object's vertices (many
    /// lights), a flat object's triangles.
    InPart,
}

/// Bytes of one cache unit: an entry is one unit (the colour) or, for a textured object, two (and the secondary
/// part), so that untextured objects take half the memory and more of them fit the storage-binding limit.
const UNIT_BYTES: u64 = 8;

/// Units per entry of an object with `record`: 2 where it is textured.
fn units(record: &ObjectData) -> u32 {
    if record.material.params[3] as u32 & flags::TEXTURED != 0 {
        2
    } else {
        1
    }
}

/// Where an object's entries are: `[first unit (a Phong object's: first normal), back side offset in units or 0,
/// cached 1/0, first eye-space position]` (WGSL `Object.cache`).
pub type CacheSlot = [u32; 4];

/// Bytes of one eye-space position.
const EYE_BYTES: u64 = 16;

/// Bytes of one Phong vertex's eye-space normal.
const NORMAL_BYTES: u64 = 12;

/// What invalidates every entry besides the lights: the global ambient and the viewer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameLighting {
    /// The global ambient term (bits of the f32 record).
    pub global_ambient: [u32; 4],
    /// The viewer at infinity.
    pub viewer_infinite: u32,
}

/// The lighting cache and what it was laid out for.
pub struct LightCache {
    compute: Option<ComputeParts>,
    cache: wgpu::Buffer,
    /// The cached objects' eye-space positions.
    eyes: wgpu::Buffer,
    /// The cached Phong objects' eye-space normals.
    normals: wgpu::Buffer,
    dirty: GrowBuffer,
    jobs: GrowBuffer,
    /// Group 3, remade when one of its buffers is.
    group: Option<wgpu::BindGroup>,
    /// Moves whenever `cache`, `eyes` or `normals` is replaced (the render group's bindings 4, 6 and 7 must follow).
    generation: u64,
    /// Per record slot.
    slots: Vec<CacheSlot>,
    /// Two-sided when laid out, per record slot.
    two_sided: Vec<bool>,
    /// Units per entry when laid out ([`units`]), per record slot.
    units: Vec<u32>,
    /// The shading mode when laid out, per record slot: a flat or Phong object settles (drawn uncached the frame its
    /// inputs change, cached once they hold still), and a Phong one keeps no lighting, only its surface.
    modes: Vec<Option<ShadingMode>>,
    /// Whether the record's entries hold its lighting (what its `cache[2]` on the GPU says), per record slot.
    valid: Vec<bool>,
    /// Objects lit in their draws or in part ([`Prepared::partly`]) last frame because their inputs changed: cached
    /// whole this frame if they hold still.
    settling: Vec<u32>,
    lighting: Option<FrameLighting>,
    job_stride: u64,
}

impl LightCache {
    /// The cache for `device` (no cache pass where the adapter lacks compute shaders). `mesh_layout` is the
    /// pipelines' group 1.
    pub fn new(
        device: &wgpu::Device,
        adapter: &wgpu::Adapter,
        mesh_layout: &wgpu::BindGroupLayout,
    ) -> Result<Self, RenderError> {
        let mut compute = adapter
            .get_downlevel_capabilities()
            .flags
            .contains(wgpu::DownlevelFlags::COMPUTE_SHADERS)
            .then(|| Self::compute_parts(device, mesh_layout));
        if let Some(parts) = &mut compute {
            parts.compile_defaults(device)?;
        }
        let job_stride = u64::from(device.limits().min_uniform_buffer_offset_alignment).max(16);
        Ok(Self {
            compute,
            cache: Self::allocate(device, 256),
            eyes: Self::allocate(device, 256),
            normals: Self::allocate(device, 256),
            dirty: GrowBuffer::new(device, "glint light cache dirty list", wgpu::BufferUsages::STORAGE),
            jobs: GrowBuffer::new(device, "glint light cache jobs", wgpu::BufferUsages::UNIFORM),
            group: None,
            generation: 0,
            slots: Vec::new(),
            two_sided: Vec::new(),
            units: Vec::new(),
            modes: Vec::new(),
            valid: Vec::new(),
            settling: Vec::new(),
            lighting: None,
            job_stride,
        })
    }

    fn allocate(device: &wgpu::Device, size: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("glint light cache"),
            size,
            usage: wgpu::BufferUsages::STORAGE,
            mapped_at_creation: false,
        })
    }

    /// The colour, eye-space position and normal buffers (the render pipelines' group 0, bindings 4, 6 and 7) and
    /// their generation.
    pub fn buffers(&self) -> ([&wgpu::Buffer; 3], u64) {
        ([&self.cache, &self.eyes, &self.normals], self.generation)
    }

    /// The layout of the cache pass's group 0, where the device has the pass.
    pub fn frame_layout(&self) -> Option<&wgpu::BindGroupLayout> {
        self.compute.as_ref().map(|c| &c.frame_layout)
    }

    /// Bytes on the GPU.
    pub fn bytes(&self) -> u64 {
        [
            &self.cache,
            &self.eyes,
            &self.normals,
            self.dirty.buffer(),
            self.jobs.buffer(),
        ]
        .iter()
        .map(|b| b.size())
        .sum()
    }

    /// Lays the plan's objects out in the cache on a new plan (`changed` is `None`) or where a changed object's
    /// sidedness changed, and decides what to light this frame. An object's inputs are stale when its record
    /// changed (`changed`), or for every object after a relayout, a change of `lighting` or `lights_changed`.
    /// A stale Gouraud object is lit again now, unless `in_culled_draw` (per record; shorter: [`InCulledDraw::No`])
    /// says it is in a culled draw this frame (`triangle_culling`), whose list keeps a few of its vertices where the
    /// cache pass would light them all: then only those are lit this frame, by the pass ([`Prepared::partly`], for
    /// [`Listed`] entries) or in the draw (uncached), and the whole object the first frame its inputs hold still. A
    /// stale flat object is drawn uncached, lit per fragment, the frame its inputs change, unless `in_culled_draw`
    /// says the pass lights the triangles its list keeps ([`InCulledDraw::InPart`]); cached whole once they hold
    /// still either way. Writes the [`CacheSlot`] of the records in [`Prepared::write`] into `plan.objects`.
    #[allow(clippy::too_many_arguments)]
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        world: &World,
        plan: &mut DrawPlan,
        meshes: &MeshStore,
        changed: Option<&[u32]>,
        lights_changed: bool,
        lighting: FrameLighting,
        in_culled_draw: &[InCulledDraw],
    ) -> Prepared {
        let records = plan.objects.len();
        let Some(_) = &self.compute else {
            return Prepared::default();
        };
        let two_sided = |slot: usize| {
            world
                .get::<Material>(plan.sources[slot].0)
                .is_some_and(Material::two_sided)
        };
        let sides_changed = changed.is_some_and(|c| {
            c.iter().any(|&s| {
                self.two_sided.get(s as usize) != Some(&two_sided(s as usize))
                    || self.units.get(s as usize) != Some(&units(&plan.objects[s as usize]))
            })
        });
        let relayout = changed.is_none() || sides_changed || self.slots.len() != records;
        if relayout {
            self.lay_out(device, world, plan, meshes);
        }
        let everything = relayout || lights_changed || self.lighting != Some(lighting);
        self.lighting = Some(lighting);
        let allocated = |slots: &[CacheSlot], s: u32| slots[s as usize][2] != 0;
        // A Phong object keeps no lighting: a light, the global ambient or the viewer leaves its surface as it was.
        let stale: Vec<u32> = if everything {
            (0..records as u32)
                .filter(|&s| {
                    allocated(&self.slots, s) && (relayout || self.modes[s as usize] != Some(ShadingMode::Phong))
                })
                .collect()
        } else {
            changed
                .unwrap_or_default()
                .iter()
                .copied()
                .filter(|&s| allocated(&self.slots, s))
                .collect()
        };
        // Which records the frame must write: those the plan rewrote (their cache slot was reset), and those whose
        // validity flips below.
        let mut write: Vec<u32> = if relayout {
            (0..records as u32).collect()
        } else {
            changed.unwrap_or_default().to_vec()
        };
        let mut dirty = Vec::new();
        let mut partly = Vec::new();
        let mut settling = Vec::new();
        let mut is_stale = vec![false; records];
        for &slot in &stale {
            is_stale[slot as usize] = true;
            let culled = in_culled_draw.get(slot as usize).copied().unwrap_or_default();
            let settles = matches!(self.modes[slot as usize], Some(ShadingMode::Flat | ShadingMode::Phong));
            if culled == InCulledDraw::InPart {
                // In a culled draw, a flat object, or a Gouraud one with many lights: the pass lights the triangles
                // or vertices its list keeps, and the whole object once its inputs hold still.
                self.set_valid(slot, true, &mut write);
                partly.push(slot);
                settling.push(slot);
            } else if settles || culled == InCulledDraw::InDraw {
                // A flat object drawn whole whose inputs changed is lit in its draw this frame and cached once they
                // hold still for a frame: lighting all its triangles every frame would cost more than its
                // fragments. So is a Gouraud one with few lights in a culled draw: its draw lights only the vertices
                // it keeps. A Phong one's draw works its surface out this frame.
                self.set_valid(slot, false, &mut write);
                settling.push(slot);
            } else {
                self.set_valid(slot, true, &mut write);
                dirty.push(slot);
            }
        }
        for slot in std::mem::take(&mut self.settling) {
            if (slot as usize) < records && !is_stale[slot as usize] && allocated(&self.slots, slot) {
                self.set_valid(slot, true, &mut write);
                dirty.push(slot);
            }
        }
        self.settling = settling;
        write.sort_unstable();
        write.dedup();
        for &slot in &write {
            let mut cache = self.slots[slot as usize];
            cache[2] = u32::from(self.valid[slot as usize]);
            plan.objects[slot as usize].cache = cache;
        }
        Prepared {
            dirty,
            partly,
            relaid: relayout,
            write,
        }
    }

    /// Marks the cache entries of record `slot` valid or not, noting the record in `write` when that flips.
    fn set_valid(&mut self, slot: u32, valid: bool, write: &mut Vec<u32>) {
        if self.valid[slot as usize] != valid {
            self.valid[slot as usize] = valid;
            write.push(slot);
        }
    }

    fn lay_out(&mut self, device: &wgpu::Device, world: &World, plan: &DrawPlan, meshes: &MeshStore) {
        let binding = device.limits().max_storage_buffer_binding_size.min(LIGHT_CACHE_BUDGET);
        let limits = [binding / UNIT_BYTES, binding / EYE_BYTES, binding / NORMAL_BYTES];
        // Next free unit of colours, eye-space position and normal.
        let mut next = [0u64; 3];
        self.slots.clear();
        self.two_sided.clear();
        self.units.clear();
        self.modes.clear();
        self.valid.clear();
        self.settling.clear();
        for (&(entity, mesh), record) in plan.sources.iter().zip(&plan.objects) {
            let material = world.get::<Material>(entity);
            let two_sided = material.is_some_and(Material::two_sided);
            self.two_sided.push(two_sided);
            let units = units(record);
            self.units.push(units);
            let mode = world.get::<ShadingMode>(entity).copied();
            self.modes.push(mode);
            self.valid.push(false);
            // Colour units (one side), eye-space positions and normals the object takes.
            let (side, eyes, normals) = match (mode, meshes.get(mesh)) {
                (Some(ShadingMode::Gouraud), Some(m)) if m.chunks.len() == 1 => (m.counts.0 * units, m.counts.0, 0),
                (Some(ShadingMode::Flat), Some(m)) if m.chunks.len() == 1 => (m.counts.1 * units, m.counts.0, 0),
                (Some(ShadingMode::Phong), Some(m)) if m.chunks.len() == 1 => (0, m.counts.0, m.counts.0),
                _ => (0, 0, 0),
            };
            let needed = [
                u64::from(side) * if two_sided { 2 } else { 1 },
                u64::from(eyes),
                u64::from(normals),
            ];
            if eyes == 0 || (0..3).any(|k| next[k] + needed[k] > limits[k]) {
                self.slots.push([0; 4]);
                continue;
            }
            let first = if normals > 0 { next[2] } else { next[0] };
            self.slots
                .push([first as u32, if two_sided { side } else { 0 }, 1, next[1] as u32]);
            for (n, k) in next.iter_mut().zip(needed) {
                *n += k;
            }
        }
        let bytes = [UNIT_BYTES, EYE_BYTES, NORMAL_BYTES];
        for ((buffer, count), size) in [&mut self.cache, &mut self.eyes, &mut self.normals]
            .into_iter()
            .zip(next)
            .zip(bytes)
        {
            let bytes = (count * size).max(256).next_power_of_two();
            if bytes > buffer.size() || bytes * 4 <= buffer.size() {
                *buffer = Self::allocate(device, bytes);
                self.generation += 1;
                self.group = None;
            }
        }
    }
}

/// What the cache pass lights this frame of one culled draw's objects ([`Prepared::partly`]), as the draw's list names
/// it (`r · V + v`: record r, vertex v, V the mesh's positions-binding vertex count): a Gouraud draw's vertices, once
/// each; a flat draw's kept triangles, each by its provoking corner (v a flat-layout vertex).
#[derive(Debug)]
pub struct Listed {
    /// The draw's mesh.
    pub mesh: glint_scene::MeshHandle,
    /// The draw's shading mode: Gouraud or flat.
    pub mode: ShadingMode,
    /// The draw's reflection model.
    pub model: SpecularModel,
    /// The record slots whose entries these are.
    pub slots: Vec<u32>,
    /// The vertices or provoking corners.
    pub corners: Vec<u32>,
}

/// What [`LightCache::prepare`] decided.
#[derive(Debug, Default)]
pub struct Prepared {
    /// Record slots to light again this frame, whole.
    pub dirty: Vec<u32>,
    /// Record slots of objects in culled draws to light again this frame only at the vertices (Gouraud) or triangles
    /// (flat) their draw's list keeps ([`Listed`]).
    pub partly: Vec<u32>,
    /// The objects were laid out anew: every record's cache slot changed.
    pub relaid: bool,
    /// Record slots whose cache field this frame rewrote (to upload, besides those the plan changed).
    pub write: Vec<u32>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_many_lights_read_through_the_lists_are_lit_in_part() {
        let max = crate::unrolled_lights::UNROLLED_LIGHTS_MAX;
        let many = LIT_IN_PART_FROM_LIGHTS;
        let gouraud = |listed, count| lit_in_part(ShadingMode::Gouraud, listed, count, 1, 1 << 20);
        assert!(!gouraud(many, many as usize), "every light, read at constant indices");
        assert!(gouraud(many, max), "a list that leaves lights out");
        assert!(!gouraud(many - 1, max + 10), "few lights");
        assert!(
            gouraud(max as u32 + 1, max + 1),
            "more lights than are read at constant indices"
        );
    }

    #[test]
    fn flat_objects_are_lit_in_part_where_their_lists_keep_no_more_triangles_than_there_are_pixels() {
        let pixels = 64 * 64;
        for (listed, count) in [(1, 1), (8, 8), (64, 64), (LIT_IN_PART_FROM_LIGHTS, 100)] {
            let flat = |kept| lit_in_part(ShadingMode::Flat, listed, count, kept, pixels);
            assert!(flat(3_000) && flat(pixels), "{listed} of {count} lights");
            assert!(!flat(pixels + 1), "{listed} of {count} lights");
            let phong = lit_in_part(ShadingMode::Phong, listed, count, 3_000, pixels);
            assert!(!phong, "Phong, {listed} of {count} lights");
        }
    }
}
