//! The cache pass: the compute dispatches that light the dirty objects' entries (and keep their eye-space positions
//! and normals) into the cache, their pipelines by what they light, and their bind groups.

use std::collections::HashMap;

use glint_scene::{ShadingMode, SpecularModel};

use super::{LightCache, Listed};
use crate::RenderError;
use crate::draw_plan::DrawPlan;
use crate::light_kinds::LightKinds;
use crate::mesh_store::MeshStore;
use crate::unrolled_lights::{every_light, unrolled};

/// Invocations per workgroup in `light_cache.wgsl`.
const WORKGROUP: u32 = 64;

/// What one pipeline of the cache pass lights.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Entries {
    /// Every vertex of each dirty Gouraud object.
    Vertices,
    /// Every triangle of each dirty flat object.
    Triangles,
    /// The listed vertices of Gouraud objects in culled draws ([`Listed`]).
    ListedVertices,
    /// The listed triangles of flat objects in culled draws ([`Listed`]), with their corners' eye-space positions.
    ListedTriangles,
    /// The eye-space position of every mesh vertex of each dirty flat object (Gouraud objects' are kept with their
    /// vertices' lighting).
    Eyes,
    /// The eye-space position and normal of every mesh vertex of each dirty Phong object.
    Surfaces,
}

impl PassKey {
    /// The one pipeline of `entries` ([`Entries::Eyes`] or [`Entries::Surfaces`]): it lights nothing, so neither
    /// the model nor the lights matter.
    const fn unlit(entries: Entries) -> Self {
        Self {
            entries,
            model: SpecularModel::Phong,
            lights: LightKinds::ALL,
            unrolled: None,
            one_sided: true,
        }
    }
}

impl Entries {
    fn entry_point(self) -> &'static str {
        match self {
            Self::Vertices => "cache_vertices",
            Self::Triangles => "cache_triangles",
            Self::ListedVertices => "cache_listed_vertices",
            Self::ListedTriangles => "cache_listed_triangles",
            Self::Eyes => "cache_eyes",
            Self::Surfaces => "cache_surfaces",
        }
    }
}

/// What a cache-pass pipeline is made for: what it lights, and the reflection model and kinds of light it is
/// composed for (as the draws' are).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct PassKey {
    entries: Entries,
    model: SpecularModel,
    lights: LightKinds,
    /// The frame's light count where every object the dispatch lights lists every light: read at constant indices
    /// (`unrolled_lights`). `None`: each object's light list is read.
    unrolled: Option<u32>,
    /// Every object the dispatch lights is one-sided: no back side is lit (`ONE_SIDED`).
    one_sided: bool,
}

/// The frame's lights as the cache pass reads them.
pub struct PassLights<'a> {
    /// Their kinds.
    pub kinds: LightKinds,
    /// How many lights the frame has.
    pub count: usize,
    /// How many lights record slot `r`'s light list holds.
    pub listed: &'a dyn Fn(usize) -> u32,
}

impl PassLights<'_> {
    /// The key's `unrolled` for a dispatch lighting the objects of record `slots`.
    fn unrolled(&self, slots: impl IntoIterator<Item = u32>) -> Option<u32> {
        every_light(slots.into_iter().map(|slot| (self.listed)(slot as usize)), self.count)
    }
}

/// The compute side: the layouts of the pass's groups 0 and 3, and its pipelines by [`PassKey`], compiled on first
/// use.
pub(super) struct ComputeParts {
    /// Group 0 of the cache pass: the frame's buffers without the cache.
    pub(super) frame_layout: wgpu::BindGroupLayout,
    /// Group 3: the cache (read-write), the dirty list and the job uniform (dynamic offset).
    cache_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
    pipelines: HashMap<PassKey, wgpu::ComputePipeline>,
}

impl ComputeParts {
    /// Compiles the built-in default's pipelines that light whole objects, and the unlit ones, now: a device that
    /// cannot compile them fails when the cache is made.
    pub(super) fn compile_defaults(&mut self, device: &wgpu::Device) -> Result<(), RenderError> {
        for entries in [Entries::Vertices, Entries::Triangles] {
            let key = PassKey {
                entries,
                model: SpecularModel::Phong,
                lights: LightKinds::ALL,
                unrolled: None,
                one_sided: false,
            };
            self.pipeline(device, key)?;
        }
        self.pipeline(device, PassKey::unlit(Entries::Eyes))?;
        self.pipeline(device, PassKey::unlit(Entries::Surfaces))?;
        Ok(())
    }

    /// The pipeline of `key`.
    fn pipeline(&mut self, device: &wgpu::Device, key: PassKey) -> Result<&wgpu::ComputePipeline, RenderError> {
        if !self.pipelines.contains_key(&key) {
            let mut defines: Vec<&str> = key.lights.defines().collect();
            defines.extend(key.unrolled.map(|_| "UNROLLED_LIGHTS"));
            defines.extend(key.one_sided.then_some("ONE_SIDED"));
            let text = crate::shader::compose_variant("light_cache.wgsl", key.model, &defines)?;
            let text = match key.unrolled {
                Some(count) => unrolled(&text, count as usize),
                None => text,
            };
            let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
            let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("light_cache.wgsl"),
                source: wgpu::ShaderSource::Wgsl(text.into()),
            });
            let entry = key.entries.entry_point();
            let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry),
                layout: Some(&self.layout),
                module: &module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            });
            if let Some(e) = pollster::block_on(scope.pop()) {
                return Err(RenderError::Shader {
                    name: format!("light_cache.wgsl for reflection model {} ({key:?})", key.model),
                    reason: e.to_string(),
                });
            }
            self.pipelines.insert(key, pipeline);
        }
        Ok(&self.pipelines[&key])
    }
}

/// One dispatch of the cache pass.
#[derive(Clone, Copy)]
struct Job {
    key: PassKey,
    mesh: glint_scene::MeshHandle,
    first: u32,
    count: u32,
    entries: u32,
}

fn layout_entry(binding: u32, ty: wgpu::BindingType) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty,
        count: None,
    }
}

fn storage(read_only: bool) -> wgpu::BindingType {
    wgpu::BindingType::Buffer {
        ty: wgpu::BufferBindingType::Storage { read_only },
        has_dynamic_offset: false,
        min_binding_size: None,
    }
}

impl LightCache {
    pub(super) fn compute_parts(device: &wgpu::Device, mesh_layout: &wgpu::BindGroupLayout) -> ComputeParts {
        let uniform = wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        };
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("glint light cache frame"),
            entries: &[
                layout_entry(0, uniform),
                layout_entry(1, storage(true)),
                layout_entry(2, storage(true)),
                layout_entry(3, storage(true)),
                crate::unrolled_lights::layout_entry(5, wgpu::ShaderStages::COMPUTE),
            ],
        });
        let cache_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("glint light cache"),
            entries: &[
                layout_entry(0, storage(false)),
                layout_entry(1, storage(true)),
                layout_entry(
                    2,
                    wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: true,
                        min_binding_size: wgpu::BufferSize::new(16),
                    },
                ),
                layout_entry(3, storage(false)),
                layout_entry(4, storage(false)),
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("glint light cache"),
            bind_group_layouts: &[Some(&frame_layout), Some(mesh_layout), None, Some(&cache_layout)],
            immediate_size: 0,
        });
        ComputeParts {
            frame_layout,
            cache_layout,
            layout,
            pipelines: HashMap::new(),
        }
    }

    /// Records the cache pass for `dirty` (from [`Self::prepare`]) into `encoder`: one dispatch per run of dirty
    /// objects drawing the same mesh in the same mode, and per `listed` draw's vertices or triangles. `frame_group`
    /// is group 0 made with [`Self::frame_layout`]; `lights` are the frame's lights. Returns what it did.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        frame_group: &wgpu::BindGroup,
        plan: &DrawPlan,
        meshes: &MeshStore,
        dirty: &[u32],
        listed: &[Listed],
        lights: &PassLights,
    ) -> Result<PassCounts, RenderError> {
        if self.compute.is_none() || (dirty.is_empty() && listed.is_empty()) {
            return Ok(PassCounts::default());
        }
        // Runs of consecutive dirty slots in one draw (draws hold consecutive slots of one mesh and mode; a
        // translucent object has two draws of one slot, and is lit once).
        let mut is_dirty = vec![false; plan.objects.len()];
        for &s in dirty {
            is_dirty[s as usize] = true;
        }
        let mut order: Vec<u32> = Vec::with_capacity(dirty.len());
        let mut jobs: Vec<Job> = Vec::new();
        // Phong objects among them (their surfaces kept, nothing lit).
        let mut surfaces = 0;
        let max_count = device.limits().max_compute_workgroups_per_dimension;
        for draw in &plan.draws {
            let (entries_of, entries) = match (draw.key.mode, meshes.get(draw.mesh)) {
                (ShadingMode::Flat, Some(mesh)) => (Entries::Triangles, mesh.counts.1),
                (ShadingMode::Gouraud, Some(mesh)) => (Entries::Vertices, mesh.counts.0),
                (ShadingMode::Phong, Some(mesh)) => (Entries::Surfaces, mesh.counts.0),
                _ => continue,
            };
            for slot in draw.first..draw.first + draw.count {
                if !std::mem::take(&mut is_dirty[slot as usize]) {
                    continue;
                }
                let key = match entries_of {
                    Entries::Surfaces => PassKey::unlit(Entries::Surfaces),
                    _ => PassKey {
                        entries: entries_of,
                        model: draw.key.model,
                        lights: lights.kinds,
                        unrolled: lights.unrolled([slot]),
                        one_sided: !self.two_sided[slot as usize],
                    },
                };
                surfaces += usize::from(entries_of == Entries::Surfaces);
                match jobs.last_mut() {
                    Some(job)
                        if job.mesh == draw.mesh
                            && job.key == key
                            && job.first + job.count == order.len() as u32
                            && job.count < max_count =>
                    {
                        job.count += 1
                    }
                    _ => jobs.push(Job {
                        key,
                        mesh: draw.mesh,
                        first: order.len() as u32,
                        count: 1,
                        entries,
                    }),
                }
                order.push(slot);
            }
        }
        // A flat object's eye-space positions, for the same runs of objects.
        let eyes: Vec<Job> = jobs
            .iter()
            .filter(|job| job.key.entries == Entries::Triangles)
            .filter_map(|job| {
                Some(Job {
                    key: PassKey::unlit(Entries::Eyes),
                    entries: meshes.get(job.mesh)?.counts.0,
                    ..*job
                })
            })
            .collect();
        jobs.extend(eyes);
        let (objects_lit, whole) = (order.len() - surfaces, order.len());
        // Listed vertices and triangles follow the dirty slots in the same buffer, in dispatches of at most the
        // device's workgroups per dimension.
        let most = (max_count * WORKGROUP) as usize;
        let mut listed_triangles = 0;
        for draw in listed {
            let entries = match draw.mode {
                ShadingMode::Flat => Entries::ListedTriangles,
                _ => Entries::ListedVertices,
            };
            if entries == Entries::ListedTriangles {
                listed_triangles += draw.corners.len();
            }
            for part in draw.corners.chunks(most) {
                jobs.push(Job {
                    key: PassKey {
                        entries,
                        model: draw.model,
                        lights: lights.kinds,
                        unrolled: lights.unrolled(draw.slots.iter().copied()),
                        one_sided: draw.slots.iter().all(|&s| !self.two_sided[s as usize]),
                    },
                    mesh: draw.mesh,
                    first: order.len() as u32,
                    count: part.len() as u32,
                    entries: part.len() as u32,
                });
                order.extend_from_slice(part);
            }
        }
        let mut job_bytes = vec![0u8; jobs.len() * self.job_stride as usize];
        for (k, job) in jobs.iter().enumerate() {
            let at = k * self.job_stride as usize;
            job_bytes[at..at + 16].copy_from_slice(bytemuck::cast_slice(&[job.first, job.count, job.entries, 0]));
        }
        let grown =
            self.dirty.write(device, queue, bytemuck::cast_slice(&order)) | self.jobs.write(device, queue, &job_bytes);
        let Some(compute) = &mut self.compute else {
            return Ok(PassCounts::default());
        };
        for job in &jobs {
            compute.pipeline(device, job.key)?;
        }
        if grown || self.group.is_none() {
            self.group = Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("glint light cache"),
                layout: &compute.cache_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: self.cache.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: self.dirty.buffer().as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                            buffer: self.jobs.buffer(),
                            offset: 0,
                            size: wgpu::BufferSize::new(16),
                        }),
                    },
                    wgpu::BindGroupEntry {
                        binding: 3,
                        resource: self.eyes.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 4,
                        resource: self.normals.as_entire_binding(),
                    },
                ],
            }));
        }
        let group = self.group.as_ref().expect("made above");
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("glint light cache"),
            timestamp_writes: None,
        });
        pass.set_bind_group(0, frame_group, &[]);
        for (k, job) in jobs.iter().enumerate() {
            let Some(mesh) = meshes.get(job.mesh) else { continue };
            pass.set_pipeline(&compute.pipelines[&job.key]);
            pass.set_bind_group(1, &mesh.chunks[0].bind_group, &[]);
            pass.set_bind_group(3, group, &[(k as u64 * self.job_stride) as u32]);
            match job.key.entries {
                Entries::ListedVertices | Entries::ListedTriangles => {
                    pass.dispatch_workgroups(job.count.div_ceil(WORKGROUP), 1, 1)
                }
                _ => pass.dispatch_workgroups(job.entries.div_ceil(WORKGROUP), job.count, 1),
            }
        }
        Ok(PassCounts {
            objects_lit,
            listed_vertices: order.len() - whole - listed_triangles,
            listed_triangles,
            surfaces,
        })
    }
}

/// What the cache pass did in a frame ([`LightCache::encode`]).
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct PassCounts {
    /// Objects lit whole.
    pub objects_lit: usize,
    /// Vertices of Gouraud objects in culled draws lit ([`Listed`]).
    pub listed_vertices: usize,
    /// Triangles of flat objects in culled draws lit ([`Listed`]).
    pub listed_triangles: usize,
    /// Phong objects whose surfaces (eye-space positions and normals) were kept.
    pub surfaces: usize,
}
