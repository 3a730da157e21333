//! Deferred lighting: the frame's opaque draws that are lit per fragment — Phong draws, and flat draws none of whose
//! objects is cached — write their surfaces (the eye-space point, the normal and the object record of each pixel's
//! nearest fragment) to a G-buffer in a pass of their own. One full-screen resolve
//! (`shaders/deferred_resolve.wgsl`) then lights each covered pixel once, in the frame's pass, before the other draws.
//!
//! Why: a GPU shades a triangle's fragments in groups (2×2 quads on hardware, 4×4 blocks of 8-lane vectors on
//! lavapipe), every lane running the whole light loop whether or not its pixel is covered. The sphere grid's spheres
//! at 1280×720 are about 1 pixel per triangle, so most lanes of a forward fragment shader lit nothing, and a fragment
//! hidden behind a nearer one was lit too. The resolve lights whole blocks of covered pixels, each once. Where every
//! deferred object is lit by every light, and there are at most
//! [`UNROLLED_LIGHTS_MAX`](crate::unrolled_lights::UNROLLED_LIGHTS_MAX), it reads the lights at constant indices
//! ([`Resolve::unrolled`], `unrolled_lights`). The measurements are in `report/sphere_grid.md` ("Deferred
//! lighting").
//!
//! What is deferred: those draws with no base-colour texture, vertex colours or alpha mask (their tint is 1, so the
//! surface is all the resolve needs), of one reflection model (the one with the most such objects: the resolve is
//! composed for one model, as every shader is), into a single-sampled target whose G-buffer fits [`MEMORY_CAP`].
//! Every other draw is drawn forward as before. A Phong surface is the fragment's interpolated (or exact-sphere)
//! point and normal, a flat one its triangle's centroid and face normal; the resolve computes the forward shader's
//! colour from them with the same code, so the picture does not change.

use std::collections::HashMap;

use glint_scene::{ShadingMode, SpecularModel};

use crate::RenderError;
use crate::draw_plan::Draw;
use crate::light_kinds::LightKinds;
use crate::pipelines::{DEPTH_FORMAT, Pass, PipelineKey};
use crate::unrolled_lights::unrolled;
use crate::variant::Lighting;

/// The G-buffer's two targets: the eye-space point's bits and the object record; the normal's bits.
pub const SURFACE_TARGETS: [wgpu::ColorTargetState; 2] = [TARGET, TARGET];

const TARGET: wgpu::ColorTargetState = wgpu::ColorTargetState {
    format: wgpu::TextureFormat::Rgba32Uint,
    blend: None,
    write_mask: wgpu::ColorWrites::ALL,
};

/// Bytes of G-buffer per pixel.
pub const BYTES_PER_PIXEL: u64 = 32;

/// The largest G-buffer the renderer makes (a 3840×2160 target takes 253 MiB); a larger target is drawn forward.
pub const MEMORY_CAP: u64 = 256 << 20;

/// Which resolve a frame draws with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Resolve {
    /// The reflection model of the deferred draws.
    pub model: SpecularModel,
    /// The frame's kinds of light.
    pub lights: LightKinds,
    /// The frame's light count, where every deferred object is lit by every light (at most
    /// [`UNROLLED_LIGHTS_MAX`](crate::unrolled_lights::UNROLLED_LIGHTS_MAX)): the lights are read at constant
    /// indices, in a loop unrolled that many times.
    /// `None`: each pixel's object's light list is read, as the forward shader does.
    pub unrolled: Option<u32>,
}

/// Whether a draw of `key` may be deferred (before the one-model rule): an opaque Phong draw, or a flat one lit in
/// the draw (none of its objects cached), untextured, untinted and unmasked, into a single-sampled target.
pub fn eligible(key: &PipelineKey) -> bool {
    let v = key.variant;
    let lit_per_fragment = match key.mode {
        ShadingMode::Phong => true,
        ShadingMode::Flat => v.lighting == Lighting::Lit,
        ShadingMode::Gouraud => false,
    };
    lit_per_fragment && key.pass == Pass::Opaque && key.samples == 1 && !(v.textured || v.tinted || v.masked)
}

/// A target's G-buffer and its bind group.
struct GBuffer {
    size: [u32; 2],
    views: [wgpu::TextureView; 2],
    group: wgpu::BindGroup,
}

/// The G-buffer, the resolve's layout and its pipelines.
pub struct Deferred {
    enabled: bool,
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    resolves: HashMap<(Resolve, wgpu::TextureFormat), wgpu::RenderPipeline>,
    modules: HashMap<Resolve, wgpu::ShaderModule>,
    gbuffer: Option<GBuffer>,
}

impl Deferred {
    /// Deferred lighting on, with the frame's bind group layout (group 0 of the resolve).
    pub fn new(device: &wgpu::Device, frame_layout: &wgpu::BindGroupLayout) -> Self {
        let entry = |binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Uint,
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("glint G-buffer"),
            entries: &[entry(0), entry(1)],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("glint resolve"),
            bind_group_layouts: &[Some(frame_layout), None, None, Some(&layout)],
            immediate_size: 0,
        });
        Self {
            enabled: true,
            layout,
            pipeline_layout,
            resolves: HashMap::new(),
            modules: HashMap::new(),
            gbuffer: None,
        }
    }

    /// Whether draws lit per fragment are deferred (on by default). Off, every draw is drawn forward; the picture is
    /// the same.
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Turns deferred lighting on or off.
    pub fn set_enabled(&mut self, on: bool) {
        self.enabled = on;
        if !on {
            self.gbuffer = None;
        }
    }

    /// Marks the frame's deferred draws among `keys` (one per draw of `draws`, lighting and kinds of light already
    /// narrowed) and returns the resolve that lights them, or `None` where none is deferred. `listed(slot)` is the
    /// number of lights in object record `slot`'s light list, of the frame's `light_count`.
    pub fn choose(
        &self,
        keys: &mut [PipelineKey],
        draws: &[Draw],
        size: [u32; 2],
        lights: LightKinds,
        light_count: usize,
        listed: impl Fn(usize) -> u32,
    ) -> Option<Resolve> {
        let model = self.model(keys.iter().zip(draws).map(|(&key, d)| (key, d.count)), size)?;
        for key in keys.iter_mut() {
            key.variant.deferred = key.model == model && eligible(key);
        }
        let mut deferred = keys
            .iter()
            .zip(draws)
            .filter(|(key, _)| key.variant.deferred)
            .peekable();
        deferred.peek()?;
        let records = deferred.flat_map(|(_, d)| d.first as usize..(d.first + d.count) as usize);
        Some(Resolve {
            model,
            lights,
            unrolled: crate::unrolled_lights::every_light(records.map(listed), light_count),
        })
    }

    /// The reflection model the frame defers, from its draws' keys and object counts: the eligible model with the
    /// most objects (the first of them on a tie), if deferred lighting is on and a G-buffer of `size` fits the cap.
    fn model(&self, draws: impl Iterator<Item = (PipelineKey, u32)>, size: [u32; 2]) -> Option<SpecularModel> {
        let bytes = u64::from(size[0]) * u64::from(size[1]) * BYTES_PER_PIXEL;
        if !self.enabled || bytes > MEMORY_CAP {
            return None;
        }
        let mut objects: Vec<(SpecularModel, u64)> = Vec::new();
        for (key, count) in draws.filter(|(key, _)| eligible(key)) {
            match objects.iter_mut().find(|(m, _)| *m == key.model) {
                Some((_, n)) => *n += u64::from(count),
                None => objects.push((key.model, u64::from(count))),
            }
        }
        let most = objects.iter().map(|&(_, n)| n).max()?;
        objects.into_iter().find(|&(_, n)| n == most).map(|(m, _)| m)
    }

    /// Bytes of G-buffer held.
    pub fn bytes(&self) -> u64 {
        self.gbuffer
            .as_ref()
            .map_or(0, |g| u64::from(g.size[0]) * u64::from(g.size[1]) * BYTES_PER_PIXEL)
    }

    /// Makes what a frame that defers draws needs: the G-buffer for its target's `size`, and `resolve` drawing into
    /// colour `format`.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        size: [u32; 2],
        resolve: Resolve,
        format: wgpu::TextureFormat,
    ) -> Result<(), RenderError> {
        self.ensure_gbuffer(device, size);
        self.ensure_resolve(device, resolve, format)
    }

    /// Begins the pass the deferred draws write their surfaces in (once prepared): into the G-buffer, which is not
    /// cleared (the resolve reads only where this pass leaves a nearer depth), and the frame's `depth`, cleared and
    /// kept for the frame's pass.
    pub fn begin_surfaces<'e>(
        &self,
        encoder: &'e mut wgpu::CommandEncoder,
        depth: &wgpu::TextureView,
        timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> wgpu::RenderPass<'e> {
        let views = &self.gbuffer.as_ref().expect("prepared before the pass").views;
        let surfaces = views.each_ref().map(|view| {
            Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Load,
                    store: wgpu::StoreOp::Store,
                },
            })
        });
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("glint surfaces"),
            color_attachments: &surfaces,
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes,
            occlusion_query_set: None,
            multiview_mask: None,
        })
    }

    /// The G-buffer's bind group (group 3 of the resolve), once prepared.
    pub fn group(&self) -> Option<&wgpu::BindGroup> {
        self.gbuffer.as_ref().map(|g| &g.group)
    }

    /// The pipeline prepared for `resolve` and `format`.
    pub fn resolve(&self, resolve: Resolve, format: wgpu::TextureFormat) -> Option<&wgpu::RenderPipeline> {
        self.resolves.get(&(resolve, format))
    }

    /// Makes the G-buffer for a target of `size` when the size changed.
    fn ensure_gbuffer(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        if self.gbuffer.as_ref().is_none_or(|g| g.size != size) {
            let view = |label| {
                device
                    .create_texture(&wgpu::TextureDescriptor {
                        label: Some(label),
                        size: wgpu::Extent3d {
                            width: size[0],
                            height: size[1],
                            depth_or_array_layers: 1,
                        },
                        mip_level_count: 1,
                        sample_count: 1,
                        dimension: wgpu::TextureDimension::D2,
                        format: TARGET.format,
                        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
                        view_formats: &[],
                    })
                    .create_view(&Default::default())
            };
            let views = [view("glint G-buffer: positions"), view("glint G-buffer: normals")];
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("glint G-buffer"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&views[0]),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::TextureView(&views[1]),
                    },
                ],
            });
            self.gbuffer = Some(GBuffer { size, views, group });
        }
    }

    /// Makes the pipeline for `resolve` drawing into `format` on first use.
    fn ensure_resolve(
        &mut self,
        device: &wgpu::Device,
        resolve: Resolve,
        format: wgpu::TextureFormat,
    ) -> Result<(), RenderError> {
        if !self.resolves.contains_key(&(resolve, format)) {
            let name = "deferred_resolve.wgsl";
            if let std::collections::hash_map::Entry::Vacant(entry) = self.modules.entry(resolve) {
                let mut defines: Vec<&str> = resolve.lights.defines().collect();
                defines.extend(resolve.unrolled.map(|_| "UNROLLED_LIGHTS"));
                let text = crate::shader::compose_variant(name, resolve.model, &defines)?;
                let text = match resolve.unrolled {
                    Some(count) => unrolled(&text, count as usize),
                    None => text,
                };
                entry.insert(crate::shader::create_module(device, name, text, || {
                    format!("{name} for {resolve:?}")
                })?);
            }
            let module = &self.modules[&resolve];
            let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
            let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(name),
                layout: Some(&self.pipeline_layout),
                vertex: wgpu::VertexState {
                    module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: Default::default(),
                // At the far plane, passing only where a deferred draw left a nearer depth; nothing written.
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(false),
                    depth_compare: Some(wgpu::CompareFunction::Greater),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            });
            if let Some(e) = pollster::block_on(scope.pop()) {
                return Err(RenderError::Gpu {
                    during: "creating the deferred resolve's pipeline",
                    reason: e.to_string(),
                });
            }
            self.resolves.insert((resolve, format), pipeline);
        }
        Ok(())
    }
}
