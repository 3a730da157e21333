//! What the viewer remembers between frames: the viewport's camera and its orbit, the selection, the panels'
//! switches, the timeline and the last message. Everything about the scene itself stays in the world.

use std::collections::HashMap;

use bevy_ecs::{entity::Entity, resource::Resource, world::World};
use glint_scene::{Camera, ShadingMode, Transform};

use crate::orbit::Orbit;
use crate::stats::StatsHistory;
use crate::timeline::Timeline;

/// The viewer's own state, a resource of the app it views.
#[derive(Resource, Debug, Default)]
pub struct ViewerState {
    /// The camera the viewport shows (`None`: the first camera found, chosen on the next frame).
    pub camera: Option<Entity>,
    /// The viewport camera's orbit (set from the camera's pose when the camera is chosen).
    pub orbit: Option<Orbit>,
    /// Every scene camera's own pose and settings when the viewer first saw it, for "Reset camera".
    pub homes: HashMap<Entity, (Transform, Camera)>,
    /// The selected entity.
    pub selection: Option<Entity>,
    /// Which panels are open.
    pub panels: Panels,
    /// The timeline: playing, speed, loop.
    pub timeline: Timeline,
    /// Frame times of the last frames, for the stats panel.
    pub stats: StatsHistory,
    /// One shading mode for every object, when set from the global panel.
    pub global_shading: Option<ShadingMode>,
    /// The last edit refused or the last error, shown until the next one (or dismissed).
    pub message: Option<String>,
    /// The scene was edited in the viewer since it was opened or saved.
    pub edited: bool,
    /// The viewport's rectangle in the window, physical pixels (x, y, width, height), from the last UI pass.
    pub viewport: Option<[f32; 4]>,
    /// The UI asked for another frame (an edit, a drag in progress).
    pub redraw: bool,
    /// The window was asked to close with unsaved edits: the UI asks whether to quit.
    pub quit_asked: bool,
    /// The error view: the frame against the f64 reference.
    pub error_view: crate::error_view::ErrorView,
    /// "Screenshot" was pressed: the runner writes the viewport's image as a PNG.
    pub screenshot_asked: bool,
    /// The user confirmed quitting (or there was nothing to lose).
    pub quit_confirmed: bool,
}

/// Which panels are open.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Panels {
    /// The scene tree (left).
    pub tree: bool,
    /// The inspector of the selection and the global settings (right).
    pub inspector: bool,
    /// The timeline (bottom).
    pub timeline: bool,
    /// Frame statistics (bottom).
    pub stats: bool,
}

impl Default for Panels {
    fn default() -> Self {
        Self {
            tree: true,
            inspector: true,
            timeline: true,
            stats: true,
        }
    }
}

impl Panels {
    /// Every panel closed: the viewport alone.
    pub const NONE: Self = Self {
        tree: false,
        inspector: false,
        timeline: false,
        stats: false,
    };
}

/// The camera the viewport shows: the chosen one if it still exists, else the first camera by entity order (which
/// becomes the chosen one, its pose remembered as its home). `None` when the world has no camera.
pub fn viewport_camera(world: &mut World) -> Option<Entity> {
    let chosen = world.get_resource::<ViewerState>().and_then(|s| s.camera);
    if let Some(camera) = chosen.filter(|&c| world.get::<Camera>(c).is_some()) {
        return Some(camera);
    }
    let mut cameras: Vec<Entity> = world.query::<(Entity, &Camera)>().iter(world).map(|(e, _)| e).collect();
    cameras.sort();
    let first = *cameras.first()?;
    select_camera(world, first);
    Some(first)
}

/// Makes `camera` the viewport's: remembers its home pose the first time, and orbits from its pose.
pub fn select_camera(world: &mut World, camera: Entity) {
    let (Some(&pose), Some(&cam)) = (world.get::<Transform>(camera), world.get::<Camera>(camera)) else {
        return;
    };
    // The pose from the camera's own transform (and its parent's world transform): the camera's world transform
    // is not propagated yet when the scene was spawned this frame.
    let parent = world
        .get::<bevy_ecs::hierarchy::ChildOf>(camera)
        .and_then(|c| world.get::<glint_scene::GlobalTransform>(c.parent()))
        .map_or(glam::DAffine3::IDENTITY, |g| g.0);
    let global = parent * pose.to_affine();
    let focus = crate::orbit::scene_focus(world);
    let mut state = world.get_resource_or_init::<ViewerState>();
    state.homes.entry(camera).or_insert((pose, cam));
    state.camera = Some(camera);
    state.orbit = Some(Orbit::from_pose(&global, focus));
}
