//! glint_render: the wgpu renderer — a headless image target, the GPU mesh store, object and light buffers, and
//! the flat, Gouraud and Phong pipelines. It only reads the ECS.

mod context;
mod draw_plan;
mod error;
mod frame_stats;
mod gpu_buffers;
mod gpu_timer;
pub mod gpu_types;
mod mesh_store;
mod pipelines;
mod plugin;
mod renderer;
pub mod shader;
mod target;
mod texture_store;
mod window_target;

pub use context::{AdapterPreference, GpuContext};
pub use error::RenderError;
pub use frame_stats::FrameStats;
pub use plugin::{GpuFrame, GpuRenderer, RenderPlugin, RenderUnavailable, render_gpu_frames};
pub use renderer::Renderer;
pub use window_target::{Presented, WindowTarget, surface_format};

/// The types most programs need.
pub mod prelude {
    pub use crate::{AdapterPreference, GpuContext, GpuFrame, RenderError, RenderPlugin, Renderer};
}
