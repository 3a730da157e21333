//! glint_viewer: the interactive viewer — a winit window showing an app's scene through a camera, with egui panels
//! over it (scene tree, inspector, timeline, stats), as a bevy_app plugin:
//! `App::new().add_plugins((DefaultPlugins, ViewerPlugin::default())).run()`.
//!
//! The panels hold no copy of the scene: they read components and write them back through the world, validated by
//! the scene crate's constructors, so the ECS stays the one truth and change detection sees every edit.

pub mod bounds;
pub mod camera_control;
pub mod document;
pub mod egui_pass;
pub mod error_view;
pub mod file_watch;
mod frame;
pub mod label;
pub mod orbit;
pub mod pick;
mod plugin;
mod runner;
pub mod scene_capture;
pub mod screenshot;
pub mod state;
pub mod stats;
pub mod timeline;
pub mod ui;

pub use egui;
pub use egui_pass::{EguiPass, UiFrame};
pub use frame::{frame_step, wants_continuous_redraw};
pub use label::NodeLabel;
pub use plugin::ViewerPlugin;
pub use runner::{ViewerOptions, run_viewer};
pub use state::{Panels, ViewerState};
pub use ui::viewer_ui;

/// How deep the tree shows nodes (a scene file nests at most 64 levels; a deeper glTF is cut off there).
pub const MAX_TREE_DEPTH: usize = 64;
