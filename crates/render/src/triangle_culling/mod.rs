//! Triangle culling: the CPU works out which of a draw's triangles can colour a pixel at all, and the draw sends
//! only those to the GPU. When ([`CullPolicy`]): a draw whose objects, projection and viewport held still since the
//! last frame is drawn from its list (`WhenStill`, the default on a GPU); besides, a moving draw is drawn from its
//! list each frame it moves while testing its moved objects again costs less than the triangles the list leaves
//! out ([`MOVING_KEEPS_AT_MOST`]; `EveryFrame`, the default where the device is the CPU itself, lavapipe or
//! llvmpipe). A draw's list is made of its objects' parts, and an object's part is made again only when its
//! model-view differs from the one it was made for: one object moving among a thousand still ones costs that
//! object's tests, not the draw's. A new projection, viewport, mesh or record range makes every part again.
//!
//! The parts made again go to the end of the list ([`splice`]), and each draw's list has a region of the index
//! buffer with room to grow, written from its first changed index on: while a few objects keep moving, a frame
//! writes their parts alone. The still objects' parts then come first, all cached where the lighting cache holds
//! them, so the renderer draws them apart from the rest ([`TriangleCulling::split`]) with a shader that reads the
//! cache alone.
//!
//! A triangle is left out when it cannot cover a sample: its screen bounding box, widened by a margin, holds no
//! pixel centre inside the viewport; or that box holds a few (at most four) and none lies inside the triangle
//! widened by the margin; or all its corners lie beyond the far plane or in front of the near plane; or it faces
//! away from the camera by more than the margin allows and the draw culls back faces. An object whose bounding
//! box, projected and widened by twice the margin, holds no pixel centre is left out whole, unlooked at. Any triangle with a
//! corner at or behind the eye plane (w ≤ 0) or a non-finite corner is kept. So the picture is the same as the
//! unculled draw's: a left-out triangle would have produced no fragment. The margin covers the rasteriser's
//! snapping of vertices to its sub-pixel grid and the f32 rounding between this module's transform and the vertex
//! shader's ([`margin_for`]): [`MARGIN`](coverage::MARGIN) (1/16 pixel) is twice the largest snapping a conformant rasteriser may do
//! (4 sub-pixel bits); llvmpipe, the rasteriser behind lavapipe and Mesa's software OpenGL, snaps to 1/256 pixel,
//! and takes [`LLVMPIPE_MARGIN`](coverage::LLVMPIPE_MARGIN) (1/128). The margin decides how many sub-pixel triangles are kept: the
//! benchmark's 10,000 spheres at 64×64 keep 190,092 of their 9.6 million triangles under 1/16 (19 a sphere) and
//! 10,065 under 1/128 (one), and their frames took 0.11–0.38 of the time (`report/sphere_grid.md`). On llvmpipe a
//! margin of 1/512 pixel, the farthest it moves a vertex along an axis, changes pixels of sub-pixel spheres, and
//! 1/256 does not (`tests/triangle_culling.rs`, sub-pixel spheres): 1/128 keeps twice that.
//!
//! Why: on a CPU rasteriser (lavapipe) a frame of many small objects costs what its triangles cost, covered or not:
//! the benchmark's 10,000 spheres of 960 triangles cover under a pixel each at 64×64, and the draw module
//! transforms and sets up 9.6 million triangles for them. The culled draw sends 0.1% of them (2% under the
//! conformant margin). Making the list cost about 27 ns per triangle on one core (255–264 ms for those 9.6
//! million), and about half that since each vertex's screen bounds are rounded once for the triangles that share it
//! (`Corner`), split over the machine's cores for large draws: less than lavapipe spends on the triangles it
//! leaves out, so on a CPU device even a moving draw is culled every frame (10,000 spheres rotating at 64×64,
//! against the code before culling in the same run: Phong 717 → 176 ms, flat 1,355 → 185; `report/sphere_grid.md`).
//! On a GPU the same list costs far more than drawing every triangle, so only draws that hold still are culled
//! there, once.
//!
//! A culled draw is one instance: each index names an object record and a vertex as `r · V + v`, V being the
//! vertex count of the mesh's positions binding (with the flat layout's added vertices), and the vertex shader pulls
//! the vertex from the storage bindings (`shaders/mesh_vertex.inc.wgsl`). Flat draws cull the flat layout's
//! triangles, so that each kept triangle still has its own provoking vertex. Left to the whole draw: translucent
//! passes (their order matters), multisampled targets (coverage is per sample), meshes split into chunks, and draws
//! whose `records · V` would not fit a `u32`.

mod coverage;
mod job;

use std::ops::Range;

use glam::Mat4;
use glint_scene::{MeshHandle, ShadingMode};

use crate::draw_plan::{Draw, DrawPlan};
use crate::flat_layout::Provoking;
use crate::gpu_buffers::GrowBuffer;
use crate::mesh_store::MeshStore;
use crate::pipelines::Pass;
use crate::variant::{Lighting, Variant};

pub use coverage::margin_for;
use job::Job;

/// What the CPU keeps of a mesh to cull its triangles: the mesh's positions and the two index lists. The flat
/// layout's added vertices are copies of mesh vertices, so a flat triangle's corners are looked up at the mesh
/// vertices its layout vertices are at: each object transforms the mesh's vertices alone (561 for the benchmarks'
/// sphere, against its 964 layout vertices).
pub struct CullMesh {
    /// The mesh's positions.
    positions: Vec<glam::Vec3>,
    /// Vertices of the positions binding: the mesh's, then the flat layout's added ones (V of the lists' `r · V +
    /// v`).
    pub binding_vertices: usize,
    /// The mesh's triangle list.
    indices: Vec<u32>,
    /// The flat layout's triangle list (`flat_layout`), what a flat list holds.
    flat_indices: Vec<u32>,
    /// The same triangles with each layout vertex replaced by the mesh vertex it is at: where their corners are.
    flat_corners: Vec<u32>,
    /// The least and greatest corner of the positions' bounding box, object space.
    bounds: [glam::Vec3; 2],
}

impl CullMesh {
    /// The culling data of a mesh of `positions` and triangle list `indices`, drawn flat with the layout's
    /// triangle list `flat_indices`, whose layout vertex `i` is at mesh vertex `flat_sources[i]` (the mesh's own
    /// vertices first, at themselves).
    pub fn new(positions: Vec<glam::Vec3>, indices: Vec<u32>, flat_indices: Vec<u32>, flat_sources: &[u32]) -> Self {
        let bounds = positions.iter().fold(
            [glam::Vec3::splat(f32::INFINITY), glam::Vec3::splat(f32::NEG_INFINITY)],
            |[lo, hi], &p| [lo.min(p), hi.max(p)],
        );
        let flat_corners = flat_indices.iter().map(|&i| flat_sources[i as usize]).collect();
        Self {
            binding_vertices: flat_sources.len().max(positions.len()),
            positions,
            indices,
            flat_indices,
            flat_corners,
            bounds,
        }
    }
}

/// What a draw's list depends on besides its objects' model-views; every object's part of the list is made again
/// when this changes.
#[derive(PartialEq)]
struct Inputs {
    /// The mesh's handle and upload (`GpuMesh::upload`: another world's handle is another mesh).
    mesh: (MeshHandle, u64),
    mode: ShadingMode,
    mirrored: bool,
    cull_back_faces: bool,
    first: u32,
    count: u32,
    projection: [[f32; 4]; 4],
    viewport: [u32; 2],
}

struct DrawState {
    inputs: Inputs,
    /// The objects' model-views in the last frame that drew the draw.
    model_views: Vec<[[f32; 4]; 4]>,
    /// The objects' parts of the list, kept while the inputs hold: an object's part is made again only when its
    /// model-view differs from the one it was made for.
    made: Option<Parts>,
    /// Drawn from `made` this frame (else whole).
    culled: bool,
    /// V of the list's `r · V + v` (the mesh's positions-binding vertex count).
    stride: u32,
    /// The share of its triangles the draw's last list kept, if it had one.
    kept: Option<f32>,
    /// The first index of `made`'s list that the draw's region of the index buffer does not hold yet (`None`: it
    /// holds the whole list).
    unwritten: Option<usize>,
}

/// A list made of objects' parts: their kept corners one after the other, in `order` (the draw's order as
/// [`Job::run`] makes them; [`splice`] moves the parts made again to the end).
#[cfg_attr(test, derive(Clone, Debug))]
struct Parts {
    list: Vec<u32>,
    /// Per object, where its corners are in `list` (start, end).
    spans: Vec<(u32, u32)>,
    /// The objects (indices into the draw) in the order their parts lie in `list`.
    order: Vec<u32>,
    /// Per object, the model-view its corners were made for (in the draw's parts; empty in [`Job::run`]'s).
    model_views: Vec<[[f32; 4]; 4]>,
}

impl Parts {
    /// No parts, room for `objects`.
    fn with_capacity(objects: usize) -> Self {
        Self {
            list: Vec::new(),
            spans: Vec::with_capacity(objects),
            order: Vec::with_capacity(objects),
            model_views: Vec::new(),
        }
    }

    /// Appends the next object's part, the corners `list` got since it held `start`.
    fn close_part(&mut self, start: usize) {
        self.order.push(self.spans.len() as u32);
        self.spans.push((start as u32, self.list.len() as u32));
    }

    /// Object `k`'s corners.
    fn part(&self, k: usize) -> &[u32] {
        let (start, end) = self.spans[k];
        &self.list[start as usize..end as usize]
    }
}

/// The parts of a draw drawn from its list this frame.
fn culled_list(state: &Option<DrawState>) -> Option<&Parts> {
    state.as_ref().filter(|s| s.culled).and_then(|s| s.made.as_ref())
}

/// Indices of room a draw's region of the index buffer gets past its list when the regions are laid out, so that a
/// list that grows a little (a moving object's part) is written in place: an eighth, and 256 more.
fn room_for(list: usize) -> usize {
    list + list / 8 + 256
}

/// Under [`CullPolicy::EveryFrame`], a draw whose objects all moved is culled only while its last list kept at most
/// this share of its triangles; past it the list costs more than the triangles it leaves out. Testing a triangle
/// costs about `1 − MOVING_KEEPS_AT_MOST` of drawing one, so a draw of which a share `m` of the objects moved is
/// culled while `m · (1 − MOVING_KEEPS_AT_MOST) ≤ 1 − kept` ([`moved_share_pays`]): the objects that held still keep
/// their parts of the list, and only the moved ones are tested again. Measured on lavapipe (`report/sphere_grid.md`,
/// stop 26): 1,000 rotating spheres at 1280×720 keep 40% (most of their front faces), and culling them every frame
/// took 0.82–0.98 of the frame drawn whole under 1 to 64 lights, 0.55 in Gouraud under 64 (lit only where kept).
/// Before the lists were made at half the cost and on every core, the share was a quarter.
pub const MOVING_KEEPS_AT_MOST: f32 = 0.6;

/// Whether testing again the triangles of a draw of which the share `moved` of the objects moved costs less than
/// drawing the triangles its list leaves out, its last list having kept the share `kept` (see
/// [`MOVING_KEEPS_AT_MOST`]).
fn moved_share_pays(moved: f32, kept: f32) -> bool {
    moved * (1.0 - MOVING_KEEPS_AT_MOST) <= 1.0 - kept
}

/// The culled lists of the plan's draws, and the index buffer they are drawn from.
pub struct TriangleCulling {
    /// Per draw of the plan, by position.
    draws: Vec<Option<DrawState>>,
    /// Per draw, the part of `buffer` its list may take (empty where it was not culled when they were laid out).
    regions: Vec<Range<u32>>,
    /// Per draw, its range in `buffer` (`None`: drawn whole).
    ranges: Vec<Option<Range<u32>>>,
    buffer: GrowBuffer,
    policy: CullPolicy,
    /// The rasteriser's margin ([`margin_for`]).
    margin: f32,
}

/// When draws are culled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CullPolicy {
    /// Never: every draw sends all its triangles.
    Off,
    /// A draw whose inputs held still since the last frame (its list made once, and after that the parts of the
    /// objects that moved since; kept while they hold).
    WhenStill,
    /// Every draw, every frame: a moving draw's moved objects are tested again each frame, while that costs less
    /// than the triangles its list leaves out. Pays where the device is the CPU itself, for which a list costs less
    /// than the triangles it leaves out.
    EveryFrame,
}

impl CullPolicy {
    /// The default for a device of `kind`: [`CullPolicy::EveryFrame`] on a CPU rasteriser, else
    /// [`CullPolicy::WhenStill`].
    pub fn for_device(kind: wgpu::DeviceType) -> Self {
        if kind == wgpu::DeviceType::Cpu {
            Self::EveryFrame
        } else {
            Self::WhenStill
        }
    }
}

/// What one frame's culling did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CullStats {
    /// Draws drawn from a culled list.
    pub draws: usize,
    /// Triangles of those draws left out.
    pub triangles_left_out: u64,
    /// Draws whose list was made this frame (whole, or in part for the objects that moved).
    pub lists_made: usize,
    /// Objects whose triangles were tested this frame, for those lists; the others kept their parts.
    pub objects_tested: usize,
    /// Indices written to the index buffer this frame.
    pub indices_written: u64,
}

impl TriangleCulling {
    /// No lists yet; culling as `policy` says, with `margin` pixels for the rasteriser's snapping ([`margin_for`]).
    pub fn new(device: &wgpu::Device, policy: CullPolicy, margin: f32) -> Self {
        Self {
            draws: Vec::new(),
            regions: Vec::new(),
            ranges: Vec::new(),
            buffer: GrowBuffer::new(device, "glint culled indices", wgpu::BufferUsages::INDEX),
            policy,
            margin,
        }
    }

    /// Culls as `policy` says from the next frame on.
    pub fn set_policy(&mut self, policy: CullPolicy) {
        self.policy = policy;
    }

    /// When draws are culled.
    pub fn policy(&self) -> CullPolicy {
        self.policy
    }

    /// The pixels each triangle is widened by ([`margin_for`]).
    pub fn margin(&self) -> f32 {
        self.margin
    }

    /// Brings the lists up to date with this frame's plan: a draw whose inputs changed is drawn whole and
    /// remembered; one that held still since last frame gets its list (made now if it has none).
    #[allow(clippy::too_many_arguments)]
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        plan: &DrawPlan,
        meshes: &MeshStore,
        projection: [[f32; 4]; 4],
        viewport: [u32; 2],
        samples: u32,
    ) -> CullStats {
        let mut stats = CullStats::default();
        self.draws.resize_with(plan.draws.len(), || None);
        for (i, draw) in plan.draws.iter().enumerate() {
            let gpu_mesh = meshes.get(draw.mesh);
            let upload = gpu_mesh.map_or(0, |m| m.upload);
            let mesh = gpu_mesh.and_then(|m| m.cull.as_ref());
            let eligible = self.policy != CullPolicy::Off
                && draw.key.pass == Pass::Opaque
                && samples == 1
                && mesh.is_some_and(|m| {
                    u64::from(draw.first + draw.count) * m.binding_vertices as u64 <= u64::from(u32::MAX)
                });
            let (Some(mesh), true) = (mesh, eligible) else {
                self.draws[i] = None;
                continue;
            };
            let same = self.draws[i]
                .as_ref()
                .is_some_and(|s| s.inputs == Inputs::of(draw, upload, projection, viewport));
            if !same {
                let last = self.draws[i].take();
                // What the same mesh's last list kept, to judge whether culling the moving draw pays.
                let kept = last
                    .filter(|s| s.inputs.mesh == (draw.mesh, upload))
                    .and_then(|s| s.kept);
                self.draws[i] = Some(DrawState {
                    inputs: Inputs::of(draw, upload, projection, viewport),
                    model_views: Vec::new(),
                    made: None,
                    culled: false,
                    stride: mesh.binding_vertices as u32,
                    kept,
                    unwritten: Some(0),
                });
            }
            let state = self.draws[i].as_mut().expect("set above");
            let still = same && state.model_views.iter().eq(records(draw, plan).map(|o| &o.model_view));
            if !still {
                state.model_views.clear();
                state.model_views.extend(records(draw, plan).map(|o| o.model_view));
            }
            // The objects whose parts are to be made: all, or those whose model-view changed since theirs was.
            let stale: Vec<usize> = match &state.made {
                None => (0..draw.count as usize).collect(),
                Some(made) => (0..draw.count as usize)
                    .filter(|&k| made.model_views[k] != state.model_views[k])
                    .collect(),
            };
            let moved = stale.len() as f32 / draw.count.max(1) as f32;
            let cull = still
                || (self.policy == CullPolicy::EveryFrame && state.kept.is_none_or(|k| moved_share_pays(moved, k)));
            if cull && !stale.is_empty() {
                let job = Job {
                    mesh,
                    flat: draw.key.mode == ShadingMode::Flat,
                    projection: Mat4::from_cols_array_2d(&projection),
                    viewport,
                    back: (draw.key.cull_back_faces).then_some(draw.key.mirrored),
                    margin: self.margin,
                };
                let objects: Vec<(u32, &[[f32; 4]; 4])> = stale
                    .iter()
                    .map(|&k| (draw.first + k as u32, &state.model_views[k]))
                    .collect();
                let fresh = job.run(&objects);
                let (made, first_changed) = splice(state.made.take(), &stale, fresh, &state.model_views);
                let corners = mesh.indices.len() * draw.count as usize;
                state.kept = Some(made.list.len() as f32 / corners.max(1) as f32);
                state.made = Some(made);
                state.unwritten = Some(state.unwritten.map_or(first_changed, |u| u.min(first_changed)));
                stats.lists_made += 1;
                stats.objects_tested += stale.len();
            }
            state.culled = cull;
        }
        stats.indices_written = self.write_lists(device, queue);
        for (draw, range) in plan.draws.iter().zip(&self.ranges) {
            if let Some(range) = range {
                let triangles = meshes.get(draw.mesh).map_or(0, |m| u64::from(m.counts.1)) * u64::from(draw.count);
                stats.draws += 1;
                stats.triangles_left_out += triangles.saturating_sub(u64::from(range.len() as u32 / 3));
            }
        }
        stats
    }

    /// Writes to the index buffer what the culled draws' regions do not hold yet, from each list's first changed
    /// index on (a draw whose moved objects' parts lie at its list's end writes only those), and sets the ranges
    /// drawn. The regions are laid out again, and every list written whole, when the plan's draws changed, a list
    /// outgrew its region, or the lists would fit a quarter of the regions (so that lists that shrank, or draws no
    /// longer culled, give the memory back, as `GrowBuffer` does). Returns how many indices it wrote.
    fn write_lists(&mut self, device: &wgpu::Device, queue: &wgpu::Queue) -> u64 {
        let outgrown = self
            .draws
            .iter()
            .zip(&self.regions)
            .any(|(s, region)| culled_list(s).is_some_and(|made| made.list.len() > region.len()));
        let needed: usize = self
            .draws
            .iter()
            .filter_map(culled_list)
            .map(|made| room_for(made.list.len()))
            .sum();
        let laid = self.regions.last().map_or(0, |r| r.end as usize);
        if outgrown || self.regions.len() != self.draws.len() || (laid > 0 && needed * 4 <= laid) {
            let mut next = 0u32;
            self.regions = self
                .draws
                .iter()
                .map(|s| {
                    let start = next;
                    next += culled_list(s).map_or(0, |made| room_for(made.list.len()) as u32);
                    start..next
                })
                .collect();
            self.buffer.reserve(device, u64::from(next) * 4);
            for state in self.draws.iter_mut().flatten() {
                state.unwritten = Some(0);
            }
        }
        self.ranges.clear();
        let mut written = 0;
        for (state, region) in self.draws.iter_mut().zip(&self.regions) {
            let Some((made, unwritten)) = state
                .as_mut()
                .filter(|s| s.culled)
                .and_then(|s| Some((s.made.as_ref()?, &mut s.unwritten)))
            else {
                self.ranges.push(None);
                continue;
            };
            if let Some(from) = unwritten.take() {
                let bytes = bytemuck::cast_slice(&made.list[from..]);
                if !bytes.is_empty() {
                    self.buffer
                        .write_at(queue, u64::from(region.start + from as u32) * 4, bytes);
                }
                written += (made.list.len() - from) as u64;
            }
            self.ranges
                .push(Some(region.start..region.start + made.list.len() as u32));
        }
        written
    }

    /// Whether draw `index` is drawn from a culled list this frame.
    pub fn is_culled(&self, index: usize) -> bool {
        self.ranges.get(index).is_some_and(Option::is_some)
    }

    /// Draw `index`'s culled list in [`Self::buffer`] (indices), or `None` where it is drawn whole this frame.
    pub fn list(&self, index: usize) -> Option<Range<u32>> {
        self.ranges.get(index).cloned().flatten()
    }

    /// Where draw `index`'s list, drawn from this frame, is best drawn in two: the index (into [`Self::buffer`]) at
    /// which the first part of an object not `cached` (by its index in the draw) starts, and the lighting of the
    /// objects whose parts lie from there on. The parts made again lie at the list's end ([`splice`]), so while a
    /// few objects move among still ones, the still ones' parts before that index are all cached, and can be drawn
    /// from the cache alone rather than by a shader that picks per object. `None` where every object is cached, the
    /// first part is such an object's, or nothing lies past it.
    pub fn split(&self, index: usize, cached: impl Fn(usize) -> bool) -> Option<(u32, Lighting)> {
        let range = self.list(index)?;
        let made = self.draws.get(index)?.as_ref()?.made.as_ref()?;
        let cut = made
            .order
            .iter()
            .position(|&k| !cached(k as usize))
            .filter(|&c| c > 0)?;
        let at = range.start + made.spans[made.order[cut] as usize].0;
        let rest = made.order[cut..].iter().map(|&k| cached(k as usize));
        (at < range.end).then(|| (at, Variant::lighting_of(rest)))
    }

    /// Draw `index`'s parts and the vertex stride of its indices (`V` in `r · V + v`), where it is drawn from its
    /// list this frame.
    fn culled_parts(&self, index: usize) -> Option<(&Parts, usize)> {
        let state = self.draws.get(index)?.as_ref().filter(|_| self.is_culled(index))?;
        Some((state.made.as_ref()?, state.stride as usize))
    }

    /// The vertices draw `index`'s list names, once each, for the records `wanted` picks (`wanted[k]` for record
    /// `first + k`, `first` being the draw's first record), as the list names them (`r · V + v`), in order of
    /// first use in each record's part (record by record): what a vertex stage would light for them. Only the wanted
    /// records' parts are read. Empty where the draw is drawn whole this frame.
    pub fn listed_vertices(&self, index: usize, first: u32, wanted: &[bool]) -> Vec<u32> {
        let Some((made, stride)) = self.culled_parts(index) else {
            return Vec::new();
        };
        let mut seen = vec![0u64; stride.div_ceil(64)];
        let mut vertices = Vec::new();
        for k in (0..wanted.len()).filter(|&k| wanted[k]) {
            let base = (first as usize + k) * stride;
            seen.fill(0);
            for &corner in made.part(k) {
                let local = corner as usize - base;
                let (word, bit) = (local / 64, local % 64);
                if seen[word] & (1 << bit) == 0 {
                    seen[word] |= 1 << bit;
                    vertices.push(corner);
                }
            }
        }
        vertices
    }

    /// The provoking corner of each triangle flat draw `index`'s list keeps, for the records `wanted` picks
    /// (`wanted[k]` for the draw's record k), as the list names it (`r · V + v`, v the layout vertex that names the
    /// triangle: `flat_layout`), record by record: what a cache pass would light for them. `provoking` is the
    /// device's convention, which the layout's triangles were rotated for. Empty where the draw is drawn whole this
    /// frame.
    pub fn listed_triangles(&self, index: usize, wanted: &[bool], provoking: Provoking) -> Vec<u32> {
        let Some((made, _)) = self.culled_parts(index) else {
            return Vec::new();
        };
        let at = match provoking {
            Provoking::First => 0,
            Provoking::Last => 2,
        };
        (0..wanted.len())
            .filter(|&k| wanted[k])
            .flat_map(|k| made.part(k).chunks_exact(3).map(move |t| t[at]))
            .collect()
    }

    /// The index buffer of every list.
    pub fn buffer(&self) -> &wgpu::Buffer {
        self.buffer.buffer()
    }

    /// Bytes on the GPU.
    pub fn bytes(&self) -> u64 {
        self.buffer.buffer().size()
    }
}

impl Inputs {
    fn of(draw: &Draw, upload: u64, projection: [[f32; 4]; 4], viewport: [u32; 2]) -> Self {
        Self {
            mesh: (draw.mesh, upload),
            mode: draw.key.mode,
            mirrored: draw.key.mirrored,
            cull_back_faces: draw.key.cull_back_faces,
            first: draw.first,
            count: draw.count,
            projection,
            viewport,
        }
    }
}

/// The draw's parts with those of the objects `stale` (indices into the draw, ascending) replaced by `fresh`'s
/// (in that order), all made for `model_views`, and the first index of the list that changed. The fresh parts go
/// to the end of the list, and the parts that lay after the first stale one close up behind it: the objects that
/// keep moving come to lie at the end, and a frame that makes only their parts again changes only the list's tail.
fn splice(last: Option<Parts>, stale: &[usize], fresh: Parts, model_views: &[[[f32; 4]; 4]]) -> (Parts, usize) {
    let count = model_views.len();
    let Some(mut made) = last.filter(|_| stale.len() < count) else {
        // Every object made again (or none made before): the fresh parts are the list.
        let made = Parts {
            model_views: model_views.to_vec(),
            ..fresh
        };
        return (made, 0);
    };
    let mut is_stale = vec![false; count];
    for &k in stale {
        is_stale[k] = true;
    }
    // Everything before the first stale part in the list's order stays where it is.
    let Some(cut) = made.order.iter().position(|&k| is_stale[k as usize]) else {
        made.model_views.clear();
        made.model_views.extend_from_slice(model_views);
        let unchanged = made.list.len();
        return (made, unchanged);
    };
    let first_changed = made.spans[made.order[cut] as usize].0 as usize;
    let (mut end, mut kept) = (first_changed, cut);
    for read in cut..count {
        let k = made.order[read] as usize;
        if is_stale[k] {
            continue;
        }
        let (start, stop) = made.spans[k];
        made.list.copy_within(start as usize..stop as usize, end);
        let moved_to = end as u32;
        end += (stop - start) as usize;
        made.spans[k] = (moved_to, end as u32);
        made.order[kept] = k as u32;
        kept += 1;
    }
    made.list.truncate(end);
    made.order.truncate(kept);
    for (j, &k) in stale.iter().enumerate() {
        let start = made.list.len() as u32;
        made.list.extend_from_slice(fresh.part(j));
        made.spans[k] = (start, made.list.len() as u32);
        made.order.push(k as u32);
    }
    made.model_views.clear();
    made.model_views.extend_from_slice(model_views);
    (made, first_changed)
}

fn records<'a>(draw: &Draw, plan: &'a DrawPlan) -> impl Iterator<Item = &'a crate::gpu_types::ObjectData> + Clone {
    plan.objects[draw.first as usize..(draw.first + draw.count) as usize].iter()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Parts of `lists`, one per object, in the draw's order.
    fn parts_of(lists: &[&[u32]]) -> Parts {
        let mut parts = Parts::with_capacity(lists.len());
        for list in lists {
            let start = parts.list.len();
            parts.list.extend_from_slice(list);
            parts.close_part(start);
        }
        parts
    }

    #[test]
    fn a_spliced_list_moves_the_parts_made_again_to_its_end_and_keeps_the_others() {
        let view = |x: f32| Mat4::from_translation(glam::Vec3::new(x, 0.0, 0.0)).to_cols_array_2d();
        let last = Parts {
            model_views: (0..4).map(|k| view(k as f32)).collect(),
            ..parts_of(&[&[1, 2, 3], &[], &[4, 5, 6], &[7, 8, 9]])
        };
        // Objects 1 and 2 moved: their fresh parts go to the end, object 3's closes up behind object 0's.
        let views: Vec<_> = [0.0, 5.0, 6.0, 3.0].map(view).into();
        let (made, first_changed) = splice(Some(last.clone()), &[1, 2], parts_of(&[&[20, 21, 22], &[]]), &views);
        assert_eq!(made.list, [1, 2, 3, 7, 8, 9, 20, 21, 22]);
        assert_eq!(made.order, [0, 3, 1, 2]);
        assert_eq!(
            (made.part(0), made.part(1), made.part(3)),
            (&[1, 2, 3][..], &[20, 21, 22][..], &[7, 8, 9][..])
        );
        assert!(made.part(2).is_empty());
        assert_eq!(first_changed, 3, "the list is the same up to object 1's old part");
        assert_eq!(made.model_views, views);
        // They move again: only the list's tail changes.
        let (again, first_changed) = splice(Some(made), &[1, 2], parts_of(&[&[30, 31, 32], &[40, 41, 42]]), &views);
        assert_eq!(again.list, [1, 2, 3, 7, 8, 9, 30, 31, 32, 40, 41, 42]);
        assert_eq!(first_changed, 6);
        assert_eq!((again.part(1), again.part(2)), (&[30, 31, 32][..], &[40, 41, 42][..]));
        // Object 0, at the front, moves: everything after it closes up.
        let (front, first_changed) = splice(Some(again), &[0], parts_of(&[&[50]]), &views);
        assert_eq!(front.list, [7, 8, 9, 30, 31, 32, 40, 41, 42, 50]);
        assert_eq!((front.order.as_slice(), first_changed), (&[3, 1, 2, 0][..], 0));
        // Every object made again, or none made before: the fresh parts are the list.
        let fresh = parts_of(&[&[60], &[61, 62], &[], &[63]]);
        for last in [Some(front), None] {
            let (whole, first_changed) = splice(last, &[0, 1, 2, 3], fresh.clone(), &views);
            assert_eq!(
                (whole.list, whole.order, first_changed),
                (vec![60, 61, 62, 63], vec![0, 1, 2, 3], 0)
            );
        }
    }

    #[test]
    fn testing_moved_objects_again_pays_while_they_cost_less_than_what_the_list_leaves_out() {
        // All moved: the old rule, at most MOVING_KEEPS_AT_MOST kept (1,000 spheres at 1280×720 keep 40%).
        assert!(moved_share_pays(1.0, MOVING_KEEPS_AT_MOST));
        assert!(moved_share_pays(1.0, 0.40));
        assert!(!moved_share_pays(1.0, 0.7));
        // One object in a hundred moved: pays even where the list keeps most.
        assert!(moved_share_pays(0.01, 0.54));
        assert!(moved_share_pays(0.01, 0.99));
        assert!(!moved_share_pays(0.5, 0.9));
    }
}
