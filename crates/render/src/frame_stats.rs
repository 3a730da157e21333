//! What the last frame cost.

use std::time::Duration;

/// Timings of the last rendered frame, measured side by side (wall-clock; the GPU part includes the read-back).
/// `Renderer::last_stats` returns it; `RenderPlugin` also keeps the last frame's as a resource.
#[derive(bevy_ecs::resource::Resource, Debug, Clone, Copy, Default, PartialEq)]
pub struct FrameStats {
    /// CPU: reading the camera's derived state and building the draw plan (object records, batches, order).
    pub extract: Duration,
    /// CPU: uploading meshes not yet on the GPU, object records, lights and the frame uniform.
    pub upload: Duration,
    /// CPU: recording and submitting the command buffer.
    pub encode: Duration,
    /// Wall time from submission until the image was read back (the GPU's work plus the copy).
    pub gpu_and_readback: Duration,
    /// GPU time of the render passes (the deferred surfaces' and the frame's) from timestamp queries, where the
    /// adapter has them.
    pub gpu_pass: Option<Duration>,
    /// Objects drawn.
    pub objects: usize,
    /// Draw calls issued.
    pub draws: usize,
    /// Lights evaluated.
    pub lights: usize,
    /// The kinds of light among them, which the frame's shaders were composed for (`glint_render::light_kinds`):
    /// only those kinds' branches run.
    pub light_kinds: crate::light_kinds::LightKinds,
    /// Object records uploaded (all of them after a layout change, the changed ones otherwise, none when nothing
    /// changed).
    pub records_uploaded: usize,
    /// Objects whose light list was rebuilt (`glint_render::light_lists`): those whose record was uploaded, or all
    /// of them when a light changed; none when nothing changed.
    pub light_lists_rebuilt: usize,
    /// Lights left out of the rebuilt lists, summed over those objects (each object's left-out lights add at most
    /// 1/512 to any colour component).
    pub lights_skipped: usize,
    /// Objects whose cached lighting (`glint_render::light_cache`: Gouraud vertices, flat triangles) was lit again
    /// by the cache pass: those whose record changed, or all cached ones when a light, the global ambient or the
    /// viewer changed; none in a static frame.
    pub objects_lit: usize,
    /// Objects whose inputs changed in a culled draw (`glint_render::triangle_culling`), lit by the cache pass this
    /// frame only at the vertices (Gouraud) or triangles (flat) their draw's list keeps, and whole the first frame
    /// they hold still.
    pub objects_lit_in_part: usize,
    /// The vertices lit for those Gouraud objects (each once).
    pub listed_vertices_lit: usize,
    /// The triangles lit for those flat objects.
    pub listed_triangles_lit: usize,
    /// Phong objects whose surfaces (eye-space positions and normals) the cache pass kept this frame: those that
    /// held still since their inputs last changed; none in a static frame.
    pub surfaces_kept: usize,
    /// Draws deferred (`glint_render::deferred`: opaque Phong draws and flat draws lit per fragment): their surfaces
    /// written to the G-buffer and lit once per pixel by the resolve.
    pub deferred_draws: usize,
    /// The resolve read the frame's lights at constant indices (`glint_render::deferred::Resolve::unrolled`): every
    /// deferred object was lit by every light. Otherwise it read each pixel's object's light list.
    pub resolve_unrolled: bool,
    /// Draws drawn from a culled triangle list (`glint_render::triangle_culling`), with only the triangles that can
    /// colour a pixel: draws that held still since the last frame, and under `CullPolicy::EveryFrame` moving draws
    /// whose moved objects were worth testing again.
    pub culled_draws: usize,
    /// Triangles those draws left out.
    pub triangles_culled: u64,
    /// Draws whose culled list was made this frame: whole (the first frame they are culled), or in part, for the
    /// objects that moved.
    pub cull_lists_made: usize,
    /// Objects whose triangles were tested for those lists this frame; an object that held still since its part of
    /// the list was made keeps it.
    pub cull_objects_tested: usize,
    /// Indices written to the culled lists' index buffer this frame: a list is written from its first changed
    /// index on, and the parts made again lie at its end, so an object that keeps moving costs its own part.
    pub cull_indices_written: u64,
    /// Culled draws drawn in two parts this frame (`TriangleCulling::split`): the parts of the cached objects
    /// before the first uncached one's from the cache alone, the rest as its objects say.
    pub split_draws: usize,
}

impl FrameStats {
    /// The CPU's part of the frame: extract + upload + encode.
    pub fn cpu(&self) -> Duration {
        self.extract + self.upload + self.encode
    }
}
