//! Choosing between the GPU renderer and the CPU reference renderer.

use bevy_ecs::{entity::Entity, world::World};
use glint_render::{AdapterPreference, RenderError, Renderer};
use image::RgbaImage;

/// Which renderer draws a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Backend {
    /// The GPU if an adapter exists, else the CPU reference renderer.
    #[default]
    Auto,
    /// The GPU renderer (wgpu); fails where no adapter exists.
    Gpu,
    /// The CPU f64 reference renderer.
    Cpu,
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
    /// once through `tracing`; `Gpu` returns the error instead.
    pub fn open(backend: Backend) -> Result<Self, RenderError> {
        match backend {
            Backend::Cpu => Ok(Self::Cpu),
            Backend::Gpu => Ok(Self::Gpu(Box::new(Renderer::new(AdapterPreference::HighPerformance)?))),
            Backend::Auto => match Renderer::new(AdapterPreference::HighPerformance) {
                Ok(r) => Ok(Self::Gpu(Box::new(r))),
                Err(e) => {
                    tracing::warn!("{e}; rendering on the CPU with the reference renderer instead");
                    Ok(Self::Cpu)
                }
            },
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
