//! The frame's lights read at constant indices. Where every object a shader lights is lit by every light of the
//! frame (each light list holds them all, in order) and there are at most [`UNROLLED_LIGHTS_MAX`], the shader — a
//! draw's that lights (`Variant::unrolled`), the deferred resolve, a cache-pass dispatch — is composed with
//! `UNROLLED_LIGHTS`: `light_model.inc.wgsl`'s `shade_parts` then reads the lights from the frame's uniform copy
//! (`frame_lights`, group 0 binding 5, [`FrameLights`]), one call per light in place of the list loop
//! ([`unrolled`]). A light count is one more pipeline per variant; the draws' other variants are unchanged.
//!
//! Why: gallivm (lavapipe) loads a storage buffer's words lane by lane wherever the index is not a constant, so a
//! light read through a light list costs each lane its 28 words; at a constant index it loads each word once for
//! all the lanes it shades together. Unrolled calls must not sit in a branch that lanes may skip: gallivm runs a
//! branch's code under a mask whichever way its lanes go (and leaves a loop at once where no lane is in it), so
//! there they would cost every lane every light. Measured in `report/sphere_grid.md` ("Deferred lighting",
//! "Lights at constant indices in every shader that lights").
//!
//! Nor may the light model branch on a light's fields: lavapipe inlines the uniform values a branch tests, and
//! recompiles the shader at every bind of its pipeline (`docs/architecture.md`, "No shader branches on a uniform's
//! value"; `tests/long_run.rs`).

use crate::gpu_types::LightData;

/// The most lights read at constant indices; over it, each object's light list is read.
pub const UNROLLED_LIGHTS_MAX: usize = 64;

/// The line of `light_model.inc.wgsl`'s unrolled `shade_parts` that [`unrolled`] replaces with one call per light.
const EACH_LIGHT: &str = "    // EACH LIGHT\n";

/// The composed `text` (composed with `UNROLLED_LIGHTS`) with its light marker replaced by `count` calls, one per
/// light in order.
pub fn unrolled(text: &str, count: usize) -> String {
    let calls: String = (0..count)
        .map(|k| format!("    lit = with_light(lit, light_contribution(p, n, v, m, frame_lights[{k}]));\n"))
        .collect();
    text.replacen(EACH_LIGHT, &calls, 1)
}

/// The light count to unroll for objects whose light lists hold `listed` lights each, of the frame's
/// `light_count`: `Some` where they hold every light and there are at most [`UNROLLED_LIGHTS_MAX`].
pub fn every_light(listed: impl IntoIterator<Item = u32>, light_count: usize) -> Option<u32> {
    let every = light_count <= UNROLLED_LIGHTS_MAX && listed.into_iter().all(|n| n as usize == light_count);
    every.then_some(light_count as u32)
}

/// The uniform copy of the frame's lights (`frame_lights: array<Light, 64>`), written only when they change.
pub struct FrameLights {
    buffer: wgpu::Buffer,
    written: Vec<u8>,
}

impl FrameLights {
    /// An empty copy, labelled `label`.
    pub fn new(device: &wgpu::Device, label: &'static str) -> Self {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: (UNROLLED_LIGHTS_MAX * size_of::<LightData>()) as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Self {
            buffer,
            written: Vec::new(),
        }
    }

    /// Writes the frame's lights (`LightData` records; the first [`UNROLLED_LIGHTS_MAX`]) where they differ from
    /// what it holds.
    pub fn write(&mut self, queue: &wgpu::Queue, lights: &[u8]) {
        let bytes = &lights[..lights.len().min(UNROLLED_LIGHTS_MAX * size_of::<LightData>())];
        if !bytes.is_empty() && bytes != self.written.as_slice() {
            queue.write_buffer(&self.buffer, 0, bytes);
            self.written = bytes.to_vec();
        }
    }

    /// The buffer, to bind as `frame_lights`.
    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }
}

/// The layout entry of `frame_lights` at `binding`, seen by `visibility`.
pub fn layout_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glint_scene::SpecularModel;

    fn validate(text: &str) {
        let module = naga::front::wgsl::parse_str(text).unwrap_or_else(|e| panic!("{}", e.emit_to_string(text)));
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
            .validate(&module)
            .unwrap();
    }

    #[test]
    fn unrolled_shaders_call_each_light_once_in_order_and_validate() {
        for name in [
            "deferred_resolve.wgsl",
            "light_cache.wgsl",
            "shade_gouraud.wgsl",
            "shade_flat.wgsl",
            "shade_phong.wgsl",
        ] {
            let defines = ["UNROLLED_LIGHTS", "POINT_LIGHTS", "LIT", "TEXTURED", "TWO_SIDED"];
            let text = crate::shader::compose_variant(name, SpecularModel::Phong, &defines).unwrap();
            assert_eq!(text.matches(EACH_LIGHT).count(), 1, "{name}");
            let three = unrolled(&text, 3);
            assert!(!three.contains(EACH_LIGHT));
            let calls: Vec<&str> = three.lines().filter(|l| l.contains("frame_lights[")).collect();
            assert_eq!(calls.len(), 3, "{name}: {calls:?}");
            for (k, call) in calls.iter().enumerate() {
                assert!(call.contains(&format!("frame_lights[{k}]")), "{call}");
            }
            validate(&unrolled(&text, UNROLLED_LIGHTS_MAX));
        }
    }

    #[test]
    fn shaders_without_the_define_keep_the_list_loop() {
        let text = crate::shader::compose_variant("light_cache.wgsl", SpecularModel::Phong, &["POINT_LIGHTS"]).unwrap();
        assert!(!text.contains(EACH_LIGHT));
        assert!(!text.contains("frame_lights"));
        assert!(text.contains("light_lists[list + 1u + k]"));
    }

    #[test]
    fn every_light_needs_every_list_full_and_at_most_the_maximum() {
        assert_eq!(every_light([3, 3, 3], 3), Some(3));
        assert_eq!(every_light([3, 2, 3], 3), None);
        assert_eq!(every_light([], 5), Some(5));
        assert_eq!(every_light([0], 0), Some(0));
        let max = UNROLLED_LIGHTS_MAX as u32;
        assert_eq!(every_light([max], UNROLLED_LIGHTS_MAX), Some(max));
        assert_eq!(every_light([max + 1], UNROLLED_LIGHTS_MAX + 1), None);
    }
}
