//! What a renderer holds on the GPU, by kind.

/// Bytes a renderer holds on the GPU, by what they are for.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct GpuMemory {
    /// The uploaded meshes' vertex and index buffers.
    pub meshes: u64,
    /// The uploaded textures, every mipmap level.
    pub textures: u64,
    /// The frame uniform, light and object buffers.
    pub frame_buffers: u64,
    /// The headless image target: image, read-back buffer, depth and MSAA attachments, and deferred lighting's
    /// G-buffer.
    pub target: u64,
}

impl GpuMemory {
    /// All of it.
    pub fn total(&self) -> u64 {
        self.meshes + self.textures + self.frame_buffers + self.target
    }
}
