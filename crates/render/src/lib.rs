//! glint_render: the wgpu renderer — a headless image target, the GPU mesh store, object and light buffers, and
//! the flat, Gouraud and Phong pipelines. It only reads the ECS.

mod context;
pub mod deferred;
mod draw_plan;
mod draw_recorder;
mod error;
mod flat_layout;
mod frame_stats;
mod gpu_buffers;
mod gpu_memory;
mod gpu_timer;
pub mod gpu_types;
pub mod host_memory;
pub mod light_cache;
pub mod light_kinds;
pub mod light_lists;
pub mod limits;
mod mesh_chunks;
mod mesh_store;
mod pipelines;
mod plugin;
mod renderer;
pub mod shader;
mod target;
mod texture_store;
mod triangle_culling;
pub mod unrolled_lights;
pub mod variant;
mod window_target;

pub use context::{
    AdapterPreference, AdapterSummary, BackendChoice, ContextOptions, GpuContext, adapters, choice_rule, chosen_adapter,
};
pub use error::RenderError;
pub use frame_stats::FrameStats;
pub use gpu_memory::GpuMemory;
pub use plugin::{GpuFrame, GpuRenderer, RenderPlugin, RenderUnavailable, render_gpu_frames};
pub use renderer::Renderer;
pub use triangle_culling::CullPolicy;
/// The wgpu version glint renders with: its types appear in [`GpuContext`] and [`ContextOptions`].
pub use wgpu;
pub use window_target::{Overlay, Presented, WindowTarget, surface_format};

/// The types most programs need.
pub mod prelude {
    pub use crate::{
        AdapterPreference, BackendChoice, ContextOptions, GpuContext, GpuFrame, RenderError, RenderPlugin, Renderer,
    };
}
