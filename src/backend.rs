//! Choosing between the GPU renderer and the CPU reference renderer.

use bevy_ecs::{entity::Entity, world::World};
use glint_render::{AdapterPreference, BackendChoice, ContextOptions, RenderError, Renderer};
use image::RgbaImage;

/// Which renderer draws a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Backend {
    /// The GPU on the best backend present (Vulkan, else OpenGL), else the CPU reference renderer.
    #[default]
    Auto,
    /// The GPU on the best backend present; fails where no adapter exists.
    Gpu,
    /// The GPU through Vulkan only; fails where Vulkan has no adapter.
    Vulkan,
    /// The GPU through OpenGL (EGL) only; fails where OpenGL has no adapter.
    Gl,
    /// The CPU f64 reference renderer.
    Cpu,
}

impl Backend {
    /// The GPU backend this choice opens, `None` for the CPU renderer.
    pub fn gpu_backend(self) -> Option<BackendChoice> {
        match self {
            Self::Auto | Self::Gpu => Some(BackendChoice::Auto),
            Self::Vulkan => Some(BackendChoice::Vulkan),
            Self::Gl => Some(BackendChoice::Gl),
            Self::Cpu => None,
        }
    }

    /// The options a GPU renderer of this choice opens with (a high-performance adapter first).
    pub fn context_options(self) -> Option<ContextOptions> {
        self.gpu_backend().map(|backend| ContextOptions {
            backend,
            preference: AdapterPreference::HighPerformance,
            ..ContextOptions::default()
        })
    }
}

/// A renderer behind a backend choice.
#[derive(Debug)]
pub enum FrameRenderer {
    /// wgpu.
    Gpu(Box<Renderer>),
    /// The f64 reference rasteriser.
    Cpu,
}

impl FrameRenderer {
    /// Opens the chosen backend. `Auto` falls back to the CPU renderer where no GPU adapter exists, and says so
    /// once through `tracing`; the other GPU choices return the error instead.
    pub fn open(backend: Backend) -> Result<Self, RenderError> {
        let Some(options) = backend.context_options() else {
            return Ok(Self::Cpu);
        };
        match Renderer::open(options) {
            Ok(r) => Ok(Self::Gpu(Box::new(r))),
            Err(e) if backend == Backend::Auto => {
                tracing::warn!("{e}; rendering on the CPU with the reference renderer instead");
                Ok(Self::Cpu)
            }
            Err(e) => Err(e),
        }
    }

    /// A one-line description of the backend in use.
    pub fn describe(&self) -> String {
        match self {
            Self::Gpu(r) => format!("GPU: {}", r.context().describe()),
            Self::Cpu => "CPU reference renderer (f64)".to_string(),
        }
    }

    /// Renders what `camera` sees.
    pub fn render(&mut self, world: &World, camera: Entity) -> anyhow::Result<RgbaImage> {
        Ok(match self {
            Self::Gpu(r) => r.render(world, camera)?,
            Self::Cpu => glint_reference::render(world, camera)?.to_rgba8(),
        })
    }
}
