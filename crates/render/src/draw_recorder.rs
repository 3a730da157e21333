//! The frame's draw calls ([`draw_parts`]: each draw whole, from its culled list, or split in two) and recording
//! them into a render pass: the pipeline, bind groups, buffers and draw call of each, from its mesh's chunks or its
//! culled list.

use std::ops::Range;

use glint_scene::ShadingMode;

use crate::RenderError;
use crate::draw_plan::DrawPlan;
use crate::light_kinds::LightKinds;
use crate::mesh_store::MeshStore;
use crate::pipelines::{PipelineKey, Pipelines};
use crate::texture_store::TextureStore;
use crate::triangle_culling::TriangleCulling;
use crate::variant::{Lighting, Variant};

/// One draw call: a draw of the plan, whole or from a range of its culled list. A culled draw may be drawn in two
/// parts with different pipelines (`TriangleCulling::split`: its still objects' parts from the lighting cache, the
/// rest as their objects say).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct DrawPart {
    /// The draw's index in the plan.
    pub draw: usize,
    /// The range of the culled lists' index buffer it draws, or `None`: the draw whole, from its mesh's chunks.
    pub list: Option<Range<u32>>,
}

/// The frame's draw calls and each one's pipeline key: each draw of `plan` whole or from its culled list, and a
/// culled draw whose cached objects' parts come before the first uncached one's in two (that part from the cache
/// alone, the rest as its objects say: `TriangleCulling::split`), composed for `samples` and the frame's
/// `light_kinds`. Also returns how many draws were split.
pub(crate) fn draw_parts(
    plan: &DrawPlan,
    culling: &TriangleCulling,
    samples: u32,
    light_kinds: LightKinds,
) -> (Vec<DrawPart>, Vec<PipelineKey>, usize) {
    let (mut parts, mut keys) = (
        Vec::with_capacity(plan.draws.len()),
        Vec::with_capacity(plan.draws.len()),
    );
    let mut split_draws = 0;
    for (index, draw) in plan.draws.iter().enumerate() {
        let mut key = PipelineKey { samples, ..draw.key };
        let list = culling.list(index);
        key.variant.culled = list.is_some();
        key.variant.lights = light_kinds;
        let objects = &plan.objects[draw.first as usize..(draw.first + draw.count) as usize];
        let cached = |k: usize| objects[k].cache[2] != 0;
        match (list, culling.split(index, cached)) {
            (Some(list), Some((at, rest))) => {
                split_draws += 1;
                for (range, lighting) in [(list.start..at, Lighting::Cached), (at..list.end, rest)] {
                    parts.push(DrawPart {
                        draw: index,
                        list: Some(range),
                    });
                    key.variant.lighting = lighting;
                    keys.push(key);
                }
            }
            (list, _) => {
                key.variant.lighting = Variant::lighting_of(objects.iter().map(|o| o.cache[2] != 0));
                parts.push(DrawPart { draw: index, list });
                keys.push(key);
            }
        }
    }
    (parts, keys, split_draws)
}

/// What recording a frame's draws into a pass reads.
pub(crate) struct Recorder<'a> {
    /// The device the pipelines are made on.
    pub device: &'a wgpu::Device,
    /// The target's colour format.
    pub format: wgpu::TextureFormat,
    /// The frame's plan.
    pub plan: &'a DrawPlan,
    /// The frame's draw calls, in the plan's order.
    pub parts: &'a [DrawPart],
    /// The pipeline of each of `parts`, this frame.
    pub keys: &'a [PipelineKey],
    /// The uploaded meshes.
    pub meshes: &'a MeshStore,
    /// The uploaded textures' bind groups.
    pub textures: &'a TextureStore,
    /// The draws' culled lists.
    pub culling: &'a TriangleCulling,
    /// The rectangle drawn into (`FrameViews::viewport`).
    pub viewport: Option<[u32; 4]>,
    /// The frame's bind group (group 0).
    pub group: &'a wgpu::BindGroup,
}

impl Recorder<'_> {
    /// Sets what every draw of a pass shares: the viewport and the frame's bind group.
    pub fn begin(&self, pass: &mut wgpu::RenderPass<'_>) {
        if let Some([x, y, w, h]) = self.viewport {
            pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
            pass.set_scissor_rect(x, y, w, h);
        }
        pass.set_bind_group(0, self.group, &[]);
    }

    /// Records the draw calls whose pipeline `which` picks, in the plan's order (after [`Self::begin`]).
    pub fn record(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipelines: &mut Pipelines,
        which: impl Fn(&PipelineKey) -> bool,
    ) -> Result<(), RenderError> {
        self.begin(pass);
        for (part, &key) in self.parts.iter().zip(self.keys) {
            if which(&key) {
                self.record_one(pass, pipelines, part, key)?;
            }
        }
        Ok(())
    }

    fn record_one(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipelines: &mut Pipelines,
        part: &DrawPart,
        key: PipelineKey,
    ) -> Result<(), RenderError> {
        let draw = &self.plan.draws[part.draw];
        let pipeline = pipelines.get(self.device, key, self.format)?;
        let mesh = self
            .meshes
            .get(draw.mesh)
            .expect("every mesh of the plan was uploaded above");
        let instances = draw.first..draw.first + draw.count;
        pass.set_pipeline(pipeline);
        pass.set_bind_group(2, self.textures.group(draw.texture), &[]);
        if let Some(list) = part.list.clone() {
            // One chunk; each index names its object record (module triangle_culling).
            if !list.is_empty() {
                pass.set_bind_group(1, &mesh.chunks[0].bind_group, &[]);
                pass.set_index_buffer(self.culling.buffer().slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(list, 0, 0..1);
            }
            return Ok(());
        }
        for chunk in &mesh.chunks {
            pass.set_bind_group(1, &chunk.bind_group, &[]);
            if key.mode == ShadingMode::Flat {
                pass.set_vertex_buffer(0, chunk.vertex_buffers[0].slice(..));
                pass.set_vertex_buffer(1, chunk.flat[1].slice(..));
                pass.set_index_buffer(chunk.flat[0].slice(..), wgpu::IndexFormat::Uint32);
            } else {
                let used = [true, true, key.variant.textured, key.variant.tinted];
                for (slot, buffer) in chunk.vertex_buffers.iter().enumerate() {
                    if used[slot] {
                        pass.set_vertex_buffer(slot as u32, buffer.slice(..));
                    }
                }
                pass.set_index_buffer(chunk.indices.slice(..), wgpu::IndexFormat::Uint32);
            }
            pass.draw_indexed(0..chunk.index_count, 0, instances.clone());
        }
        Ok(())
    }
}
