//! The render crate's plugin: renders cameras that ask for it at the end of every frame.

use bevy_app::{App, Last, Plugin};
use bevy_ecs::prelude::*;
use image::RgbaImage;

use crate::{AdapterPreference, BackendChoice, ContextOptions, Renderer};

/// Put on a camera to have it rendered on the GPU at the end of every `App::update`; the result lands here.
#[derive(Component, Debug, Default)]
pub struct GpuFrame {
    /// The last image rendered, if the last render succeeded.
    pub image: Option<RgbaImage>,
    /// Why the last render failed, if it did.
    pub error: Option<String>,
}

/// The renderer the plugin opened, as a resource.
#[derive(Resource, Debug)]
pub struct GpuRenderer(pub Renderer);

/// Why the plugin has no renderer (no adapter, no device), as a resource; cameras' `GpuFrame`s get this error.
#[derive(Resource, Debug, Clone)]
pub struct RenderUnavailable(pub String);

/// Opens a renderer on the preferred adapter and adds [`render_gpu_frames`] to `Last`. Where no adapter exists
/// it logs why, inserts [`RenderUnavailable`] and every `GpuFrame` reports that error: the app still runs.
#[derive(Debug, Default, Clone, Copy)]
pub struct RenderPlugin {
    /// Which adapter to prefer.
    pub adapter: AdapterPreference,
    /// Which backend to open.
    pub backend: BackendChoice,
}

impl Plugin for RenderPlugin {
    fn build(&self, app: &mut App) {
        let options = ContextOptions {
            backend: self.backend,
            preference: self.adapter,
            ..ContextOptions::default()
        };
        match Renderer::open(options) {
            Ok(renderer) => app.insert_resource(GpuRenderer(renderer)),
            Err(e) => {
                tracing::warn!("{e}");
                app.insert_resource(RenderUnavailable(e.to_string()))
            }
        };
        app.add_systems(Last, render_gpu_frames);
    }
}

/// Renders every camera that has a [`GpuFrame`] into it.
///
/// Reads everything the renderer reads (the cameras' derived state, drawables, meshes); writes `GpuFrame` and the
/// [`crate::FrameStats`] resource (the last camera's frame).
/// Schedule: `Last`, after every `PostUpdate` system has derived the frame's state.
pub fn render_gpu_frames(world: &mut World) {
    let cameras: Vec<Entity> = world.query_filtered::<Entity, With<GpuFrame>>().iter(world).collect();
    let results: Vec<(Entity, Result<RgbaImage, String>)> = match world.get_resource::<RenderUnavailable>() {
        Some(why) => cameras.into_iter().map(|c| (c, Err(why.0.clone()))).collect(),
        None => {
            let (results, stats) = world.resource_scope(|world, mut renderer: Mut<GpuRenderer>| {
                let results: Vec<_> = cameras
                    .into_iter()
                    .map(|c| (c, renderer.0.render(world, c).map_err(|e| e.to_string())))
                    .collect();
                (results, renderer.0.last_stats())
            });
            world.insert_resource(stats);
            results
        }
    };
    for (camera, result) in results {
        if let Some(mut frame) = world.get_mut::<GpuFrame>(camera) {
            (frame.image, frame.error) = match result {
                Ok(image) => (Some(image), None),
                Err(e) => (None, Some(e)),
            };
        }
    }
}
