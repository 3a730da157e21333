//! The renderer: reads a camera's derived state from the ECS, uploads what the frame needs and draws it.

use bevy_ecs::{entity::Entity, world::World};
use glint_motion::{EyeLights, ModelViews, ViewMatrices};
use glint_scene::{Camera, GlobalAmbient, Material, MeshHandle, Meshes, ShadingMode};
use image::RgbaImage;
use wgpu::util::DeviceExt;

use crate::gpu_types::{FrameUniform, LightData, ObjectData};
use crate::mesh_store::MeshStore;
use crate::pipelines::{PipelineKey, Pipelines};
use crate::target::{ImageTarget, colour_format};
use crate::{AdapterPreference, GpuContext, RenderError};

/// A run of objects drawn with one pipeline and one mesh: instances `first..first + count` of the object buffer.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Batch {
    key: PipelineKey,
    mesh: MeshHandle,
    first: u32,
    count: u32,
}

/// Renders cameras of a world to images. Owns the GPU context, pipelines, uploaded meshes and the target.
pub struct Renderer {
    context: GpuContext,
    pipelines: Pipelines,
    meshes: MeshStore,
    target: Option<ImageTarget>,
}

impl std::fmt::Debug for Renderer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Renderer({:?})", self.context)
    }
}

fn storage_buffer(device: &wgpu::Device, label: &str, bytes: &[u8]) -> wgpu::Buffer {
    let contents: &[u8] = if bytes.is_empty() { &[0; 256] } else { bytes };
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents,
        usage: wgpu::BufferUsages::STORAGE,
    })
}

impl Renderer {
    /// A renderer on a new device of the preferred adapter.
    pub fn new(preference: AdapterPreference) -> Result<Self, RenderError> {
        Self::with_context(GpuContext::new(preference)?)
    }

    /// A renderer on an existing device.
    pub fn with_context(context: GpuContext) -> Result<Self, RenderError> {
        let pipelines = Pipelines::new(&context.device)?;
        Ok(Self {
            context,
            pipelines,
            meshes: MeshStore::default(),
            target: None,
        })
    }

    /// The GPU context.
    pub fn context(&self) -> &GpuContext {
        &self.context
    }

    /// Renders what `camera` sees, from the state the motion systems derived (run the app's systems first),
    /// and reads the image back.
    pub fn render(&mut self, world: &World, camera: Entity) -> Result<RgbaImage, RenderError> {
        let missing = |missing| RenderError::NotACamera {
            entity: camera,
            missing,
        };
        let cam = world.get::<Camera>(camera).ok_or(missing("Camera"))?;
        let matrices = world.get::<ViewMatrices>(camera).ok_or(missing("ViewMatrices"))?;
        let views = world.get::<ModelViews>(camera).ok_or(missing("ModelViews"))?;
        let lights = world.get::<EyeLights>(camera).ok_or(missing("EyeLights"))?;
        let ambient = world.get_resource::<GlobalAmbient>().copied().unwrap_or_default();
        let meshes = world.get_resource::<Meshes>();
        self.meshes.use_world(world.id());
        // NaN or infinity in a transform stops here, at the GPU's boundary, instead of becoming pixels.
        if !(matrices.view.is_finite() && matrices.projection.is_finite()) {
            return Err(RenderError::NonFinite {
                entity: camera,
                what: "the camera's view or projection",
            });
        }
        if !lights
            .0
            .iter()
            .all(|l| l.position.is_finite() && l.spot.is_none_or(|s| s.direction.is_finite()))
        {
            return Err(RenderError::NonFinite {
                entity: camera,
                what: "an eye-space light's position or direction",
            });
        }

        // Objects sorted by pipeline and mesh, so that each run of equal keys is one instanced draw.
        let mut objects = Vec::with_capacity(views.views().len());
        for view in views.views() {
            let drawable = |reason| RenderError::Drawable {
                entity: view.entity,
                reason,
            };
            if !(view.model_view.is_finite() && view.normal_matrix.is_finite()) {
                return Err(RenderError::NonFinite {
                    entity: view.entity,
                    what: "the model-view",
                });
            }
            let handle = *world.get::<MeshHandle>(view.entity).ok_or(drawable("no MeshHandle"))?;
            let material = world.get::<Material>(view.entity).ok_or(drawable("no Material"))?;
            let mode = *world
                .get::<ShadingMode>(view.entity)
                .ok_or(drawable("no ShadingMode"))?;
            let mesh = meshes
                .and_then(|m| m.get(handle))
                .ok_or(drawable("its mesh is not in the Meshes store"))?;
            self.meshes
                .ensure(&self.context.device, &self.pipelines.mesh_layout, handle, mesh);
            let key = PipelineKey {
                mode,
                mirrored: view.mirrored,
                cull_back_faces: material.cull_back_faces(),
            };
            objects.push((key, handle, ObjectData::new(view, material)));
        }
        objects.sort_by_key(|(key, mesh, _)| (*key, *mesh));
        let batches = batches(objects.iter().map(|(k, m, _)| (*k, *m)));
        let object_data: Vec<ObjectData> = objects.iter().map(|(_, _, d)| *d).collect();
        let light_data: Vec<LightData> = lights.0.iter().map(LightData::from).collect();

        let device = &self.context.device;
        let frame = FrameUniform::new(matrices.projection, ambient.0, light_data.len() as u32, cam.viewer());
        let frame_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("glint frame"),
            contents: bytemuck::bytes_of(&frame),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let light_buffer = storage_buffer(device, "glint lights", bytemuck::cast_slice(&light_data));
        let object_buffer = storage_buffer(device, "glint objects", bytemuck::cast_slice(&object_data));
        let frame_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("glint frame"),
            layout: &self.pipelines.frame_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: frame_buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: light_buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: object_buffer.as_entire_binding(),
                },
            ],
        });

        let format = colour_format(cam.encoding());
        let (width, height) = (cam.width(), cam.height());
        if !self
            .target
            .as_ref()
            .is_some_and(|t| (t.width, t.height, t.format) == (width, height, format))
        {
            self.target = Some(ImageTarget::new(device, width, height, format));
        }
        for batch in &batches {
            self.pipelines.get(device, batch.key, format)?;
        }
        let target = self.target.as_ref().expect("target was just created");
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("glint") });
        {
            let bg = cam.background();
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("glint opaque"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &target.colour_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: bg.x,
                            g: bg.y,
                            b: bg.z,
                            a: bg.w,
                        }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &target.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &frame_group, &[]);
            for batch in &batches {
                let pipeline = self.pipelines.get(device, batch.key, format)?;
                let mesh = self
                    .meshes
                    .get(batch.mesh)
                    .expect("every batch's mesh was uploaded above");
                let instances = batch.first..batch.first + batch.count;
                pass.set_pipeline(pipeline);
                pass.set_bind_group(1, &mesh.bind_group, &[]);
                if batch.key.mode == ShadingMode::Flat {
                    pass.draw(0..mesh.index_count, instances);
                } else {
                    pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..mesh.index_count, 0, instances);
                }
            }
        }
        target.encode_copy(&mut encoder);
        let submission = self.context.queue.submit([encoder.finish()]);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu {
                during: "recording the frame",
                reason: e.to_string(),
            });
        }
        target.read(device, submission)
    }
}

/// Runs of equal (pipeline, mesh) in a sorted sequence.
fn batches(keys: impl Iterator<Item = (PipelineKey, MeshHandle)>) -> Vec<Batch> {
    let mut out: Vec<Batch> = Vec::new();
    for (i, (key, mesh)) in keys.enumerate() {
        match out.last_mut() {
            Some(b) if b.key == key && b.mesh == mesh => b.count += 1,
            _ => out.push(Batch {
                key,
                mesh,
                first: i as u32,
                count: 1,
            }),
        }
    }
    out
}
