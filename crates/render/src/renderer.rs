//! The renderer: reads a camera's derived state from the ECS, uploads what the frame needs and draws it.

use std::time::Instant;

use bevy_ecs::{
    entity::Entity,
    world::{World, WorldId},
};
use glint_motion::{EyeLights, ModelViews, TranslucentShells, ViewMatrices};
use glint_scene::{Camera, GlobalAmbient, Meshes, ShadingMode, Textures};
use image::RgbaImage;

use crate::deferred::Deferred;
use crate::draw_plan::{Draw, DrawPlan};
use crate::draw_recorder::{Recorder, draw_parts};
use crate::flat_layout::Provoking;
use crate::frame_stats::FrameStats;
use crate::gpu_buffers::{CacheBinding, FrameBindings, SlotUpload};
use crate::gpu_timer::PassTimer;
use crate::gpu_types::{FrameUniform, LightData};
use crate::light_cache::{FrameLighting, InCulledDraw, LightCache, Listed, PassCounts, PassLights, lit_in_part};
use crate::light_kinds::LightKinds;
use crate::light_lists::{EyeSphere, LightLists};
use crate::mesh_store::MeshStore;
use crate::pipelines::{Pass, Pipelines};
use crate::target::{ImageTarget, colour_format};
use crate::texture_store::TextureStore;
use crate::triangle_culling::{CullPolicy, TriangleCulling};
use crate::variant::Lighting;
use crate::{AdapterPreference, ContextOptions, GpuContext, GpuMemory, RenderError, limits};

/// Storage buffers the vertex stage binds: lights, objects, light lists, the lighting cache's colours, eye-space
/// positions and normals, and a mesh's positions, normals, indices, texture coordinates, colours and flat layout.
pub const STORAGE_BUFFERS_PER_STAGE: u32 = 12;

/// Which object records a frame uploads.
enum Upload {
    All,
    Slots(Vec<u32>),
    Nothing,
}

impl Upload {
    /// This upload, with the records whose cache field the lighting cache rewrote (`write`) added, or every record
    /// where the cache was laid out anew (`relaid`).
    fn with_cache_writes(self, relaid: bool, write: &[u32]) -> Self {
        match self {
            _ if relaid => Upload::All,
            Upload::All => Upload::All,
            Upload::Slots(mut slots) => {
                slots.extend(write);
                slots.sort_unstable();
                slots.dedup();
                Upload::Slots(slots)
            }
            Upload::Nothing if write.is_empty() => Upload::Nothing,
            Upload::Nothing => Upload::Slots(write.to_vec()),
        }
    }
}

/// Renders cameras of a world to images. Owns the GPU context, pipelines, uploaded meshes, the frame's buffers and
/// the target, all kept from frame to frame.
///
/// Everything it holds on the GPU is derived from the world, so a lost device costs nothing but time: the next frame
/// finds the loss, opens a new device on the same adapter, and rebuilds every resource from the world (saying so
/// once through `tracing`'s warning).
pub struct Renderer {
    context: GpuContext,
    pipelines: Pipelines,
    meshes: MeshStore,
    textures: TextureStore,
    bindings: FrameBindings,
    target: Option<ImageTarget>,
    stats: FrameStats,
    timer: Option<PassTimer>,
    /// The plan whose records the object buffer holds, and whose `ModelViews` state it reflects.
    cached: Option<CachedPlan>,
    /// How many times a lost device was replaced.
    device_losses: u32,
    /// The most bytes an image target may take.
    image_budget: u64,
    /// The objects' light lists, as the light-list buffer holds them.
    light_lists: LightLists,
    /// Cached per-vertex and per-triangle lighting.
    light_cache: LightCache,
    /// The culled index lists of the draws (`CullPolicy`).
    culling: TriangleCulling,
    /// The device's provoking-vertex convention, which the meshes' flat layouts are built for.
    provoking: Provoking,
    /// Deferred lighting: the G-buffer and the resolve.
    deferred: Deferred,
}

/// A draw plan kept between frames, valid for one camera of one world.
struct CachedPlan {
    world: WorldId,
    camera: Entity,
    generation: u64,
    layout_generation: u64,
    plan: DrawPlan,
}

impl std::fmt::Debug for Renderer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Renderer({:?})", self.context)
    }
}

impl Renderer {
    /// A renderer on a new device of the preferred adapter of the best backend present.
    pub fn new(preference: AdapterPreference) -> Result<Self, RenderError> {
        Self::with_context(GpuContext::new(preference)?)
    }

    /// A renderer on a new device opened as `options` say (a backend by name, lower limits).
    pub fn open(options: ContextOptions) -> Result<Self, RenderError> {
        Self::with_context(GpuContext::open(&options)?)
    }

    /// A renderer on an existing device.
    pub fn with_context(context: GpuContext) -> Result<Self, RenderError> {
        // The vertex stage binds the lights, objects, light lists, the lighting cache's three buffers and a mesh's
        // six arrays.
        let storage = context.device.limits().max_storage_buffers_per_shader_stage;
        if storage < STORAGE_BUFFERS_PER_STAGE {
            return Err(RenderError::OverLimit {
                what: "the shading pipelines' storage buffers per shader stage".into(),
                size: u64::from(STORAGE_BUFFERS_PER_STAGE),
                limit_name: "this device's max_storage_buffers_per_shader_stage",
                limit: u64::from(storage),
                unit: "buffers",
            });
        }
        let pipelines = Pipelines::new(&context.device)?;
        let bindings = FrameBindings::new(&context.device);
        let timer = PassTimer::new(&context.device, &context.queue);
        let textures = TextureStore::new(&context.device, &context.queue, &pipelines.texture_layout);
        let light_cache = LightCache::new(&context.device, &context.adapter, &pipelines.mesh_layout)?;
        let culling = TriangleCulling::new(
            &context.device,
            CullPolicy::for_device(context.adapter.get_info().device_type),
            crate::triangle_culling::margin_for(&context.adapter.get_info()),
        );
        let provoking = Provoking::of(context.adapter.get_info().backend);
        let deferred = Deferred::new(&context.device, &pipelines.frame_layout);
        Ok(Self {
            context,
            pipelines,
            meshes: MeshStore::default(),
            textures,
            bindings,
            target: None,
            stats: FrameStats::default(),
            cached: None,
            timer,
            device_losses: 0,
            image_budget: limits::IMAGE_MEMORY_BUDGET,
            light_lists: LightLists::default(),
            light_cache,
            culling,
            provoking,
            deferred,
        })
    }

    /// What this renderer holds on the GPU: meshes, textures, the frame's buffers and the image target. Meshes
    /// and textures the world's stores freed are let go at the next frame drawn from that world.
    pub fn gpu_memory(&self) -> GpuMemory {
        GpuMemory {
            meshes: self.meshes.bytes(),
            textures: self.textures.bytes(),
            frame_buffers: self.bindings.bytes() + self.light_cache.bytes() + self.culling.bytes(),
            target: self.target.as_ref().map_or(0, ImageTarget::gpu_bytes) + self.deferred.bytes(),
        }
    }

    /// How many times this renderer found its device lost and replaced it.
    pub fn device_losses(&self) -> u32 {
        self.device_losses
    }

    /// Sets the most bytes an image target may take ([`limits::IMAGE_MEMORY_BUDGET`] by default); a larger image
    /// is refused with an error naming both numbers.
    pub fn set_image_memory_budget(&mut self, bytes: u64) {
        self.image_budget = bytes;
    }

    /// Replaces a lost device: a new one on the same adapter, and every GPU resource dropped so that the frame
    /// rebuilds it from the world. Does nothing while the device is well.
    pub(crate) fn recover_lost_device(&mut self) -> Result<(), RenderError> {
        if !self.context.is_lost() {
            return Ok(());
        }
        let context = self.context.reopen()?;
        tracing::warn!(
            "the GPU device was lost; opened a new one on {} and rebuilt every GPU resource from the world",
            context.describe()
        );
        let (losses, budget) = (self.device_losses + 1, self.image_budget);
        *self = Self::with_context(context)?;
        self.device_losses = losses;
        self.image_budget = budget;
        Ok(())
    }

    /// The GPU context.
    pub fn context(&self) -> &GpuContext {
        &self.context
    }

    /// What the last frame cost.
    pub fn last_stats(&self) -> FrameStats {
        self.stats
    }

    /// When draws are drawn from lists of only the triangles that can colour a pixel (`CullPolicy`; the default
    /// is `CullPolicy::for_device`). The picture is the same under every policy; only the work differs.
    pub fn set_triangle_culling(&mut self, policy: CullPolicy) {
        self.culling.set_policy(policy);
    }

    /// When draws are culled.
    pub fn triangle_culling(&self) -> CullPolicy {
        self.culling.policy()
    }

    /// How far (pixels) triangle culling widens each triangle for the device's vertex snapping: 1/128 on llvmpipe,
    /// which snaps to 1/256 pixel, and 1/16 on any other device, twice the most a conformant one may snap.
    pub fn triangle_culling_margin(&self) -> f32 {
        self.culling.margin()
    }

    /// Whether the opaque draws lit per fragment — Phong, and flat draws of moving objects — are deferred
    /// (`glint_render::deferred`: their surfaces written to a G-buffer and lit once per pixel; on by default). The
    /// picture is the same either way; only the work differs.
    pub fn set_deferred_lighting(&mut self, on: bool) {
        self.deferred.set_enabled(on);
    }

    /// Whether the draws lit per fragment are deferred.
    pub fn deferred_lighting(&self) -> bool {
        self.deferred.enabled()
    }

    /// Renders what `camera` sees, from the state the motion systems derived (run the app's systems first),
    /// and reads the image back: opaque objects first, then translucent ones back to front, blended.
    ///
    /// A device lost before or during the frame is replaced and the frame drawn again on the new one.
    pub fn render(&mut self, world: &World, camera: Entity) -> Result<RgbaImage, RenderError> {
        match self.render_once(world, camera) {
            Err(_) if self.context.is_lost() => {
                self.recover_lost_device()?;
                self.render_once(world, camera)
            }
            result => result,
        }
    }

    fn render_once(&mut self, world: &World, camera: Entity) -> Result<RgbaImage, RenderError> {
        self.recover_lost_device()?;
        let cam = *world.get::<Camera>(camera).ok_or(RenderError::NotACamera {
            entity: camera,
            missing: "Camera",
        })?;
        let format = colour_format(cam.encoding());
        let (width, height, samples) = (cam.width(), cam.height(), cam.msaa());
        limits::check_image(&self.context.device.limits(), self.image_budget, width, height, samples)?;
        let target = match self.target.take() {
            Some(t) if t.attachments.fit(width, height, format, samples) => t,
            _ => ImageTarget::new(&self.context.device, width, height, format, samples),
        };
        let views = target.views();
        let drawn = self.draw(world, camera, &views, |encoder| target.encode_copy(encoder));
        let result = drawn.and_then(|(submission, submitted)| {
            let image = target.read(&self.context.device, submission)?;
            self.finish_stats(submitted)?;
            Ok(image)
        });
        self.target = Some(target);
        result
    }

    /// Uploads the meshes and textures `plan` draws that are not on the GPU yet, and frees those `world` no longer
    /// holds.
    fn ensure_assets(
        &mut self,
        world: &World,
        plan: &DrawPlan,
        device_limits: &wgpu::Limits,
    ) -> Result<(), RenderError> {
        let device = &self.context.device;
        self.meshes.use_world(world.id());
        if let Some(store) = world.get_resource::<Meshes>() {
            self.meshes.sweep(store);
            let max_binding = limits::max_binding(device_limits);
            for &handle in &plan.meshes {
                let mesh = store.get(handle).expect("the plan checked every mesh");
                self.meshes.ensure(
                    device,
                    &self.pipelines.mesh_layout,
                    handle,
                    mesh,
                    max_binding,
                    self.provoking,
                );
            }
        }
        self.textures.use_world(world.id());
        if let Some(store) = world.get_resource::<Textures>() {
            self.textures.sweep(store);
            for &binding in &plan.textures {
                let texture = store.get(binding.texture).expect("the plan checked every texture");
                let name = format!("texture {}", binding.texture.index());
                limits::check_texture(device_limits, &name, texture.width(), texture.height())?;
                self.textures.ensure(
                    device,
                    &self.context.queue,
                    &self.pipelines.texture_layout,
                    binding,
                    texture,
                );
            }
        }
        Ok(())
    }

    /// Records the GPU part of the last frame's stats once its submission is done: the wait since `submitted` and
    /// the pass time from the timestamps.
    pub(crate) fn finish_stats(&mut self, submitted: Instant) -> Result<(), RenderError> {
        self.stats.gpu_and_readback = submitted.elapsed();
        self.stats.gpu_pass = self.timer.as_ref().map(|t| t.read(&self.context.device)).transpose()?;
        Ok(())
    }

    /// Draws what `camera` sees into `views` — the one path below every target, headless or window — then lets
    /// `after` record what the target needs (a copy for read-back), and submits. Returns the submission and when
    /// it was made.
    pub(crate) fn draw(
        &mut self,
        world: &World,
        camera: Entity,
        into: &FrameViews,
        after: impl FnOnce(&mut wgpu::CommandEncoder),
    ) -> Result<(wgpu::SubmissionIndex, Instant), RenderError> {
        let start = Instant::now();
        let missing = |missing| RenderError::NotACamera {
            entity: camera,
            missing,
        };
        let cam = world.get::<Camera>(camera).ok_or(missing("Camera"))?;
        let matrices = world.get::<ViewMatrices>(camera).ok_or(missing("ViewMatrices"))?;
        let views = world.get::<ModelViews>(camera).ok_or(missing("ModelViews"))?;
        let lights = world.get::<EyeLights>(camera).ok_or(missing("EyeLights"))?;
        let ambient = world.get_resource::<GlobalAmbient>().copied().unwrap_or_default();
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
        // Reuse the plan (and the uploaded records) while the same camera's drawables keep their layout: no change
        // at all costs nothing, a change costs the changed records.
        let shells = world.get::<TranslucentShells>(camera);
        let reusable = self.cached.take().filter(|c| {
            c.world == world.id() && c.camera == camera && c.layout_generation == views.layout_generation()
        });
        let (mut plan, mut upload) = match reusable {
            Some(c) if c.generation == views.generation() => (c.plan, Upload::Nothing),
            Some(mut c) if c.generation + 1 == views.generation() => {
                match c.plan.update(world, views, views.changed(), shells)? {
                    Some(slots) => (c.plan, Upload::Slots(slots)),
                    None => (DrawPlan::new(world, views, shells)?, Upload::All),
                }
            }
            _ => (DrawPlan::new(world, views, shells)?, Upload::All),
        };
        let light_data: Vec<LightData> = lights.0.iter().map(LightData::from).collect();
        let light_kinds = LightKinds::of(&light_data);
        let frame = FrameUniform::new(matrices.projection, ambient.0, light_data.len() as u32, cam.viewer());
        let device_limits = self.context.device.limits();
        limits::check_buffer(
            &device_limits,
            "the frame's object records",
            size_of_val(plan.objects.as_slice()) as u64,
        )?;
        limits::check_buffer(
            &device_limits,
            "the frame's lights",
            size_of_val(light_data.as_slice()) as u64,
        )?;
        let extracted = Instant::now();

        self.ensure_assets(world, &plan, &device_limits)?;
        let device = &self.context.device;
        let lights_changed = self.light_lists.lights_changed(&lights.0);
        let rebuilt = update_light_lists(
            &mut self.light_lists,
            &self.meshes,
            world,
            views,
            &lights.0,
            &plan,
            &upload,
        );
        let (light_lists_rebuilt, lights_skipped) = (rebuilt.slots.len(), rebuilt.skipped);
        // The lists rebuilt, and only those unless all were.
        let lists = bytemuck::cast_slice(&self.light_lists.data);
        let light_list_upload = match (light_lists_rebuilt, rebuilt.all) {
            (0, _) => None,
            (_, true) => Some(SlotUpload::All(lists)),
            (_, false) => Some(SlotUpload::Slots {
                records: lists,
                record_size: self.light_lists.stride() * size_of::<u32>(),
                slots: &rebuilt.slots,
            }),
        };
        limits::check_buffer(
            &device_limits,
            "the frame's light lists",
            size_of_val(self.light_lists.data.as_slice()) as u64,
        )?;
        let lighting = FrameLighting {
            global_ambient: bytemuck::cast(frame.global_ambient),
            viewer_infinite: frame.viewer_infinite,
        };
        let changed = match &upload {
            Upload::All => None,
            Upload::Slots(slots) => Some(slots.as_slice()),
            Upload::Nothing => Some(&[][..]),
        };
        // Which draws are drawn from a culled list (triangle_culling); a moved Gouraud object in one is lit at the
        // vertices its list keeps, by the cache pass where it has many lights, else in the draw; a moved flat one at
        // the triangles it keeps, by the pass, where the list keeps no more triangles than the viewport has pixels.
        let viewport = into.viewport.map_or(into.size, |[_, _, w, h]| [w, h]);
        let cull_stats = self.culling.prepare(
            device,
            &self.context.queue,
            &plan,
            &self.meshes,
            frame.projection,
            viewport,
            into.samples,
        );
        let pixels = u64::from(viewport[0]) * u64::from(viewport[1]);
        let in_culled_draw = in_culled_draws(&self.culling, &self.light_lists, &plan, light_data.len(), pixels);
        let prepared = self.light_cache.prepare(
            device,
            world,
            &mut plan,
            &self.meshes,
            changed,
            lights_changed,
            lighting,
            &in_culled_draw,
        );
        upload = upload.with_cache_writes(prepared.relaid, &prepared.write);
        let ([cache_buffer, eyes, normals], cache_generation) = self.light_cache.buffers();
        self.bindings.upload(
            device,
            &self.context.queue,
            &self.pipelines.frame_layout,
            bytemuck::bytes_of(&frame),
            bytemuck::cast_slice(&light_data),
            match &upload {
                Upload::All => SlotUpload::All(bytemuck::cast_slice(&plan.objects)),
                Upload::Slots(slots) => SlotUpload::Slots {
                    records: bytemuck::cast_slice(&plan.objects),
                    record_size: size_of::<crate::gpu_types::ObjectData>(),
                    slots,
                },
                Upload::Nothing => SlotUpload::Slots {
                    records: &[],
                    record_size: 0,
                    slots: &[],
                },
            },
            light_list_upload,
            CacheBinding {
                buffer: cache_buffer,
                eyes,
                normals,
                generation: cache_generation,
                compute_layout: self.light_cache.frame_layout(),
            },
        );
        let (format, samples) = (into.format, into.samples);
        // A draw's shader reads the cache (a vertex-lit draw's colours and positions, a Phong draw's surfaces), works
        // them out, or picks per object, as its objects' cache flags say, and keeps the branches of the frame's kinds
        // of light alone. A draw lit per fragment may be deferred: it then writes its surfaces to the G-buffer.
        // A culled draw whose list holds cached objects' parts before the first uncached one's (the moved objects,
        // whose parts its list keeps at its end) is drawn in two: that part from the cache alone, the rest as its
        // objects say. One draw that picked per object would cost every vertex the uncached path (gallivm runs a
        // branch's code under a mask even where no lane takes it).
        let (parts, mut keys, split_draws) = draw_parts(&plan, &self.culling, samples, light_kinds);
        // Both parts of a split draw name all its records: whether their lights can be read at constant indices is
        // judged over all of them, which holds for either part.
        let part_draws: Vec<Draw> = parts.iter().map(|p| plan.draws[p.draw]).collect();
        let resolve = self.deferred.choose(
            &mut keys,
            &part_draws,
            into.size,
            light_kinds,
            light_data.len(),
            |slot| self.light_lists.count(slot),
        );
        // A draw that lights all its objects in its shader reads the lights at constant indices where they all list
        // every light. Not a vertex-lit draw that picks per object (`Lighting::Either`): gallivm runs the lighting
        // branch's code under a mask even where no lane takes it, and unrolled it would cost its cached objects every
        // light, where the list's loop stops at once. A forward Phong draw lights every fragment, whatever its
        // surfaces' `Lighting`.
        for (key, draw) in keys.iter_mut().zip(&part_draws) {
            let lights_all = key.variant.lighting == Lighting::Lit || key.mode == ShadingMode::Phong;
            if !key.variant.deferred && lights_all {
                let listed = (draw.first..draw.first + draw.count).map(|slot| self.light_lists.count(slot as usize));
                key.variant.unrolled = crate::unrolled_lights::every_light(listed, light_data.len());
            }
        }
        let deferred_draws = keys.iter().filter(|k| k.variant.deferred).count();
        for &key in &keys {
            self.pipelines.get(device, key, format)?;
        }
        if let Some(resolve) = resolve {
            self.deferred.prepare(device, into.size, resolve, format)?;
        }
        let uploaded = Instant::now();

        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("glint") });
        let listed = listed_entries(&self.culling, &plan, &prepared.partly, self.provoking);
        let pass = match self.bindings.compute_group() {
            Some(frame_group) => self.light_cache.encode(
                device,
                &self.context.queue,
                &mut encoder,
                frame_group,
                &plan,
                &self.meshes,
                &prepared.dirty,
                &listed,
                &PassLights {
                    kinds: light_kinds,
                    count: light_data.len(),
                    listed: &|slot| self.light_lists.count(slot),
                },
            )?,
            None => PassCounts::default(),
        };
        let group = self.bindings.group().expect("uploaded above");
        let draws = Recorder {
            device,
            format,
            plan: &plan,
            parts: &parts,
            keys: &keys,
            meshes: &self.meshes,
            textures: &self.textures,
            culling: &self.culling,
            viewport: into.viewport,
            group,
        };
        if deferred_draws > 0 {
            let timestamps = self.timer.as_ref().map(|t| t.writes(true, false));
            let mut pass = self.deferred.begin_surfaces(&mut encoder, into.depth, timestamps);
            draws.record(&mut pass, &mut self.pipelines, |key| key.variant.deferred)?;
        }
        {
            let timestamps = self.timer.as_ref().map(|t| t.writes(deferred_draws == 0, true));
            let mut pass = begin_frame_pass(&mut encoder, into, cam.background(), deferred_draws > 0, timestamps);
            if let Some(resolve) = resolve {
                // The deferred draws' pixels lit first, once each; the forward draws test against their depth.
                draws.begin(&mut pass);
                pass.set_pipeline(self.deferred.resolve(resolve, format).expect("prepared above"));
                pass.set_bind_group(3, self.deferred.group().expect("prepared above"), &[]);
                pass.draw(0..3, 0..1);
            }
            // Opaque draws come first in the plan, translucent shells after them, farthest first.
            debug_assert!(
                plan.draws
                    .windows(2)
                    .all(|w| w[0].key.pass == Pass::Opaque || w[1].key.pass != Pass::Opaque)
            );
            draws.record(&mut pass, &mut self.pipelines, |key| !key.variant.deferred)?;
        }
        after(&mut encoder);
        if let Some(timer) = &self.timer {
            timer.encode_resolve(&mut encoder);
        }
        let submission = self.context.queue.submit([encoder.finish()]);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu {
                during: "recording the frame",
                reason: e.to_string(),
            });
        }
        let submitted = Instant::now();
        self.stats = FrameStats {
            extract: extracted - start,
            upload: uploaded - extracted,
            encode: submitted - uploaded,
            gpu_and_readback: std::time::Duration::ZERO,
            gpu_pass: None,
            objects: plan.objects.len(),
            draws: plan.draws.len(),
            lights: light_data.len(),
            light_kinds,
            records_uploaded: match &upload {
                Upload::All => plan.objects.len(),
                Upload::Slots(slots) => slots.len(),
                Upload::Nothing => 0,
            },
            light_lists_rebuilt,
            lights_skipped,
            objects_lit: pass.objects_lit,
            objects_lit_in_part: prepared.partly.len(),
            listed_vertices_lit: pass.listed_vertices,
            listed_triangles_lit: pass.listed_triangles,
            surfaces_kept: pass.surfaces,
            deferred_draws,
            resolve_unrolled: resolve.is_some_and(|r| r.unrolled.is_some()),
            culled_draws: cull_stats.draws,
            triangles_culled: cull_stats.triangles_left_out,
            cull_lists_made: cull_stats.lists_made,
            cull_objects_tested: cull_stats.objects_tested,
            cull_indices_written: cull_stats.indices_written,
            split_draws,
        };
        self.cached = Some(CachedPlan {
            world: world.id(),
            camera,
            generation: views.generation(),
            layout_generation: views.layout_generation(),
            plan,
        });
        Ok((submission, submitted))
    }
}

/// Where each record of `plan` is lit if its inputs changed, as its draw is drawn this frame: in a culled draw, by
/// the cache pass at the vertices or triangles the list keeps where [`lit_in_part`] says (`pixels`: the viewport's),
/// else in the draw; outside one, [`InCulledDraw::No`].
fn in_culled_draws(
    culling: &TriangleCulling,
    lists: &LightLists,
    plan: &DrawPlan,
    light_count: usize,
    pixels: u64,
) -> Vec<InCulledDraw> {
    let mut in_culled_draw = vec![InCulledDraw::No; plan.objects.len()];
    for (index, draw) in plan.draws.iter().enumerate() {
        let Some(list) = culling.list(index) else { continue };
        let kept = u64::from(list.end - list.start) / 3;
        let first = draw.first as usize;
        for (slot, culled) in in_culled_draw[first..first + draw.count as usize]
            .iter_mut()
            .enumerate()
        {
            *culled = if lit_in_part(draw.key.mode, lists.count(first + slot), light_count, kept, pixels) {
                InCulledDraw::InPart
            } else {
                InCulledDraw::InDraw
            };
        }
    }
    in_culled_draw
}

/// Begins the frame's render pass into `into`: its colour cleared to `background`, its depth kept where the deferred
/// surfaces' pass wrote it first (`depth_written`), else cleared.
fn begin_frame_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    into: &FrameViews,
    background: glam::DVec4,
    depth_written: bool,
    timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> wgpu::RenderPass<'e> {
    let bg = background;
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("glint frame"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: into.colour,
            depth_slice: None,
            resolve_target: into.resolve,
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
            view: into.depth,
            depth_ops: Some(wgpu::Operations {
                load: if depth_written {
                    wgpu::LoadOp::Load
                } else {
                    wgpu::LoadOp::Clear(1.0)
                },
                store: wgpu::StoreOp::Discard,
            }),
            stencil_ops: None,
        }),
        timestamp_writes: timestamps,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// What the cache pass lights of the culled draws for the records `partly` ([`LightCache::prepare`]): a Gouraud
/// draw's kept vertices, a flat draw's kept triangles (by their provoking corners, for the device's `provoking`
/// convention).
fn listed_entries(culling: &TriangleCulling, plan: &DrawPlan, partly: &[u32], provoking: Provoking) -> Vec<Listed> {
    if partly.is_empty() {
        return Vec::new();
    }
    let mut wanted = vec![false; plan.objects.len()];
    for &slot in partly {
        wanted[slot as usize] = true;
    }
    plan.draws
        .iter()
        .enumerate()
        .filter_map(|(index, draw)| {
            let records = &wanted[draw.first as usize..(draw.first + draw.count) as usize];
            if !records.contains(&true) {
                return None;
            }
            let corners = match draw.key.mode {
                ShadingMode::Gouraud => culling.listed_vertices(index, draw.first, records),
                ShadingMode::Flat => culling.listed_triangles(index, records, provoking),
                ShadingMode::Phong => return None,
            };
            let slots = (draw.first..draw.first + draw.count)
                .filter(|&slot| wanted[slot as usize])
                .collect();
            (!corners.is_empty()).then_some(Listed {
                mesh: draw.mesh,
                mode: draw.key.mode,
                model: draw.key.model,
                slots,
                corners,
            })
        })
        .collect()
}

/// The light lists a frame rebuilt.
struct ListsRebuilt {
    /// Their record slots.
    slots: Vec<u32>,
    /// Every list was (the buffer is to be written whole).
    all: bool,
    /// Lights left out of them.
    skipped: usize,
}

/// Rebuilds the light lists that this frame's changes touch: every list when a light changed or the plan is new,
/// else those of the records uploaded.
fn update_light_lists(
    light_lists: &mut LightLists,
    meshes: &MeshStore,
    world: &World,
    views: &ModelViews,
    lights: &[glint_scene::EyeLight],
    plan: &DrawPlan,
    upload: &Upload,
) -> ListsRebuilt {
    let records = plan.objects.len();
    let all = light_lists.lights_changed(lights)
        || matches!(upload, Upload::All)
        || light_lists.data.len() != records * (lights.len() + 1);
    let slots: Vec<u32> = if all {
        light_lists.reset(lights, records);
        (0..records as u32).collect()
    } else {
        match upload {
            Upload::Slots(slots) => slots.clone(),
            Upload::All | Upload::Nothing => Vec::new(),
        }
    };
    let skipped_before = light_lists.skipped;
    for &slot in &slots {
        let slot = slot as usize;
        let (entity, mesh) = plan.sources[slot];
        let (Some(view), Some(material), Some(gpu_mesh)) = (
            views.get(entity),
            world.get::<glint_scene::Material>(entity),
            meshes.get(mesh),
        ) else {
            // The plan checked all three; were one missing, the object would be lit by every light.
            light_lists.keep_all(slot);
            continue;
        };
        let (centre, radius) = gpu_mesh.bounds;
        let sphere = EyeSphere::new(&view.model_view, centre, radius);
        light_lists.rebuild(slot, &sphere, material);
    }
    ListsRebuilt {
        slots,
        all,
        skipped: light_lists.skipped - skipped_before,
    }
}

/// The attachments a frame is drawn into, from whichever target.
pub(crate) struct FrameViews<'a> {
    /// Where the pass draws (the multisampled attachment with MSAA).
    pub colour: &'a wgpu::TextureView,
    /// What a multisampled attachment resolves into.
    pub resolve: Option<&'a wgpu::TextureView>,
    /// The depth attachment (as many samples as `colour`).
    pub depth: &'a wgpu::TextureView,
    /// The colour format.
    pub format: wgpu::TextureFormat,
    /// Samples per pixel.
    pub samples: u32,
    /// The attachments' width and height in pixels.
    pub size: [u32; 2],
    /// The rectangle drawn into (x, y, width, height in pixels; `None`: all of it). Outside it the pass only
    /// clears.
    pub viewport: Option<[u32; 4]>,
}
