//! glint: an ECS scene engine for animated, lit 3D scenes on the classic lighting model.
//!
//! The workspace's crates, re-exported: [`scene`] (components, meshes, scene files, the f64 light model),
//! [`motion`] (propagation and eye-space systems), [`render`] (the wgpu renderer), [`reference`](mod@reference)
//! (the CPU f64 reference renderer and image metrics), [`gltf`] (the glTF 2.0 importer), [`viewer`] (the
//! interactive viewer) and [`report`] (`glint report`, speed against error, and its measuring tools, also here as
//! [`model_error`], [`detail_probe`] and [`naive_f32`]). [`DefaultPlugins`] adds every plugin to a `bevy_app::App`.

// The example models under examples/models/ are written as an outside crate would, naming `glint::…`.
extern crate self as glint;

pub mod animation_file;
pub mod backend;
pub mod detail_summary;
pub mod gltf_view;
pub mod model_check;
pub mod models;
pub mod output;
mod plugins;
pub mod sequence;
pub mod view;

pub use animation_file::{AnimationFormat, AnimationWriter};
pub use backend::{Backend, FrameRenderer};
pub use glint_gltf as gltf;
pub use glint_motion as motion;
pub use glint_reference as reference;
pub use glint_render as render;
pub use glint_report as report;
pub use glint_report::{detail_probe, model_error, naive_f32};
pub use glint_scene as scene;
pub use glint_scene::spawn_drawable;
pub use glint_viewer as viewer;
pub use gltf_view::{GltfView, GltfViewOptions, gltf_app};
pub use output::write_png;
pub use plugins::{DefaultPlugins, headless_app, scene_app};
pub use sequence::{for_each_frame, record_example, render_animation, render_sequence, spawn_example_camera};

/// Everything a typical program needs, plugins included: bevy's `App`, `Plugin` and schedules and the ECS prelude
/// (`Component`, `Query`, `Res`, `IntoScheduleConfigs` for `.in_set(…)`, …), so a user's plugin needs nothing else.
pub mod prelude {
    pub use crate::model_check::assert_model_matches;
    pub use crate::{
        Backend, DefaultPlugins, FrameRenderer, headless_app, record_example, render_sequence, scene_app,
        spawn_drawable, spawn_example_camera,
    };
    pub use bevy_app::{App, First, Last, Plugin, PostUpdate, PreUpdate, Startup, Update};
    pub use bevy_ecs::prelude::*;
    pub use glint_motion::prelude::*;
    pub use glint_render::prelude::*;
    pub use glint_scene::prelude::*;
}
