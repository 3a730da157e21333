//! The bind group layouts and the render pipelines: one per shading mode, winding, culling, pass, reflection model
//! and shader variant (`variant`).

use std::collections::HashMap;

use glint_scene::{ShadingMode, SpecularModel};

use crate::variant::{Lighting, Variant};
use crate::{RenderError, shader};

/// The depth buffer's format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Which pass of the frame a pipeline draws in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Pass {
    /// Opaque objects: depth test and write, no blending, back faces culled as the material says.
    Opaque,
    /// A translucent object's back faces: blended over what is behind, depth tested, not written.
    TranslucentBack,
    /// A translucent object's front faces, after its back faces.
    TranslucentFront,
}

/// Which pipeline draws a batch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PipelineKey {
    /// The shading mode.
    pub mode: ShadingMode,
    /// Front faces wind clockwise (the object's model-view mirrors).
    pub mirrored: bool,
    /// Back faces are culled (the material's choice; opaque pass only).
    pub cull_back_faces: bool,
    /// The pass.
    pub pass: Pass,
    /// Samples per pixel of the target (1, or 4 for MSAA).
    pub samples: u32,
    /// The objects' reflection model: each pipeline's shader is composed for one.
    pub model: SpecularModel,
    /// What the objects use (texture, vertex colours, sides, mask) and where their colours come from.
    pub variant: Variant,
}

/// The vertex buffers of a draw. Gouraud and Phong: slot 0 positions, 1 normals, 2 texture coordinates (textured
/// only), 3 vertex colours (tinted only); the same buffers the storage bindings read. Flat: slot 0 positions (with the
/// flat layout's added vertices after the mesh's), 1 the mesh's flat layout (`flat_layout`): per layout vertex the
/// mesh vertex and the triangle it provokes, and where the draw lights (not `Lighting::Cached`) that triangle's
/// centroid and face normal (`GpuMeshChunk::flat`); the shader pulls the rest. A culled draw
/// (`Variant::culled`): none; the shader pulls every attribute from the storage bindings.
fn vertex_buffers(mode: ShadingMode, variant: Variant) -> Vec<Option<wgpu::VertexBufferLayout<'static>>> {
    const POSITION: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![0 => Float32x3];
    const NORMAL: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![1 => Float32x3];
    const UV: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![2 => Float32x2];
    const COLOUR: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![3 => Float32x4];
    const FLAT: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![1 => Uint32x2];
    // The same 32-byte layout vertex with its triangle's centroid and face normal after the two words.
    const FLAT_LIT: [wgpu::VertexAttribute; 3] =
        wgpu::vertex_attr_array![1 => Uint32x2, 5 => Float32x3, 6 => Float32x3];
    let layout = |stride: u64, attributes: &'static [wgpu::VertexAttribute]| wgpu::VertexBufferLayout {
        array_stride: stride,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes,
    };
    if variant.culled {
        return Vec::new();
    }
    if mode == ShadingMode::Flat {
        let lit = variant.lighting != Lighting::Cached;
        return vec![
            Some(layout(12, &POSITION)),
            Some(layout(32, if lit { &FLAT_LIT } else { &FLAT })),
        ];
    }
    vec![
        Some(layout(12, &POSITION)),
        Some(layout(12, &NORMAL)),
        variant.textured.then(|| layout(8, &UV)),
        variant.tinted.then(|| layout(16, &COLOUR)),
    ]
}

/// Layouts and pipelines for one colour format.
pub struct Pipelines {
    /// Group 0: frame uniform, lights, objects, the objects' light lists, the cached lighting.
    pub frame_layout: wgpu::BindGroupLayout,
    /// Group 1: a mesh's positions, normals, indices, texture coordinates, colours and flat layout (also the cache
    /// pass's).
    pub mesh_layout: wgpu::BindGroupLayout,
    /// Group 2: the base-colour texture and its sampler.
    pub texture_layout: wgpu::BindGroupLayout,
    pipelines: HashMap<(PipelineKey, wgpu::TextureFormat), wgpu::RenderPipeline>,
    /// Shader modules by shading mode, reflection model and variant, compiled on first use.
    modules: HashMap<(ShadingMode, SpecularModel, Variant), wgpu::ShaderModule>,
    layout: wgpu::PipelineLayout,
}

fn storage(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: true },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

fn shader_name(mode: ShadingMode) -> &'static str {
    match mode {
        ShadingMode::Flat => "shade_flat.wgsl",
        ShadingMode::Gouraud => "shade_gouraud.wgsl",
        ShadingMode::Phong => "shade_phong.wgsl",
    }
}

/// The shader module of `mode` composed for reflection model `model` and `variant`.
fn compile_module(
    device: &wgpu::Device,
    mode: ShadingMode,
    model: SpecularModel,
    variant: Variant,
) -> Result<wgpu::ShaderModule, RenderError> {
    let name = shader_name(mode);
    let text = shader::compose_variant(name, model, &variant.defines())?;
    let text = match variant.unrolled {
        Some(count) => crate::unrolled_lights::unrolled(&text, count as usize),
        None => text,
    };
    shader::create_module(device, name, text, || {
        format!("{name} for reflection model {model}, {variant:?}")
    })
}

impl Pipelines {
    /// Compiles the three shading modes' shaders and the shared layouts.
    pub fn new(device: &wgpu::Device) -> Result<Self, RenderError> {
        let both = wgpu::ShaderStages::VERTEX_FRAGMENT;
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("glint frame"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: both,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                storage(1, both),
                storage(2, both),
                storage(3, both),
                storage(4, wgpu::ShaderStages::VERTEX),
                crate::unrolled_lights::layout_entry(5, both),
                storage(6, wgpu::ShaderStages::VERTEX),
                storage(7, wgpu::ShaderStages::VERTEX),
            ],
        });
        // The cache pass (light_cache) reads meshes too.
        let vertex = wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::COMPUTE;
        let mesh_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("glint mesh"),
            entries: &[
                storage(0, vertex),
                storage(1, vertex),
                storage(2, vertex),
                storage(3, vertex),
                storage(4, vertex),
                storage(5, vertex),
            ],
        });
        let fragment = wgpu::ShaderStages::FRAGMENT;
        let texture_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("glint base colour"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: fragment,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: fragment,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("glint shading"),
            bind_group_layouts: &[Some(&frame_layout), Some(&mesh_layout), Some(&texture_layout)],
            immediate_size: 0,
        });
        // The fullest variant of each mode for the built-in default now, so that a device that cannot compile the
        // shaders fails here.
        let mut modules = HashMap::new();
        let fullest = Variant {
            textured: true,
            tinted: true,
            two_sided: true,
            masked: true,
            lighting: Lighting::Either,
            culled: false,
            exact_sphere: false,
            deferred: false,
            lights: crate::light_kinds::LightKinds::ALL,
            unrolled: None,
        };
        for mode in ShadingMode::ALL {
            let variant = fullest;
            modules.insert(
                (mode, SpecularModel::Phong, variant),
                compile_module(device, mode, SpecularModel::Phong, variant)?,
            );
        }
        Ok(Self {
            frame_layout,
            mesh_layout,
            texture_layout,
            pipelines: HashMap::new(),
            modules,
            layout,
        })
    }

    /// The pipeline for `key` drawing into `format`, created on first use.
    pub fn get(
        &mut self,
        device: &wgpu::Device,
        key: PipelineKey,
        format: wgpu::TextureFormat,
    ) -> Result<&wgpu::RenderPipeline, RenderError> {
        if !self.pipelines.contains_key(&(key, format)) {
            if let std::collections::hash_map::Entry::Vacant(entry) =
                self.modules.entry((key.mode, key.model, key.variant))
            {
                entry.insert(compile_module(device, key.mode, key.model, key.variant)?);
            }
            let pipeline = self.create(device, key, format)?;
            self.pipelines.insert((key, format), pipeline);
        }
        Ok(&self.pipelines[&(key, format)])
    }

    fn create(
        &self,
        device: &wgpu::Device,
        key: PipelineKey,
        format: wgpu::TextureFormat,
    ) -> Result<wgpu::RenderPipeline, RenderError> {
        let module = &self.modules[&(key.mode, key.model, key.variant)];
        let buffers = vertex_buffers(key.mode, key.variant);
        // Translucent: colour = src·α + dst·(1 − α); alpha composites "over".
        let blend = (key.pass != Pass::Opaque).then_some(wgpu::BlendState {
            color: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::SrcAlpha,
                dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                operation: wgpu::BlendOperation::Add,
            },
            alpha: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::One,
                dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                operation: wgpu::BlendOperation::Add,
            },
        });
        let targets = if key.variant.deferred {
            crate::deferred::SURFACE_TARGETS.map(Some).to_vec()
        } else {
            vec![Some(wgpu::ColorTargetState {
                format,
                blend,
                write_mask: wgpu::ColorWrites::ALL,
            })]
        };
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(shader_name(key.mode)),
            layout: Some(&self.layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &buffers,
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                front_face: if key.mirrored {
                    wgpu::FrontFace::Cw
                } else {
                    wgpu::FrontFace::Ccw
                },
                cull_mode: match key.pass {
                    Pass::Opaque => key.cull_back_faces.then_some(wgpu::Face::Back),
                    Pass::TranslucentBack => Some(wgpu::Face::Front),
                    Pass::TranslucentFront => Some(wgpu::Face::Back),
                },
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(key.pass == Pass::Opaque),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: key.samples,
                ..Default::default()
            },
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &targets,
            }),
            multiview_mask: None,
            cache: None,
        });
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu {
                during: "creating a pipeline",
                reason: e.to_string(),
            });
        }
        Ok(pipeline)
    }
}
