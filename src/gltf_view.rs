//! A glTF file as a headless app ready to render: the file's scene spawned, a camera chosen (the file's first, one
//! asked for, or one framing the scene's bounds when the file has none) and, where the file has no lights, a
//! white directional headlight carried by the camera so that the classic model has something to light with.

use bevy_app::App;
use bevy_ecs::{entity::Entity, hierarchy::ChildOf};
use glam::DVec3;
use glint_gltf::{GltfScene, SpawnOptions, SpawnedGltf, framing_camera};
use glint_motion::{Repeat, SceneTime, TimeStep};
use glint_scene::{Light, ShadingMode};

use crate::headless_app;

/// Image height used when no size is asked for; the width follows the camera's aspect ratio, if it has one.
pub const DEFAULT_HEIGHT: u32 = 384;

/// How a glTF file is set up for rendering.
#[derive(Debug, Clone, PartialEq)]
pub struct GltfViewOptions {
    /// The scene to spawn (`None`: the file's default scene).
    pub scene: Option<usize>,
    /// Which of the spawned cameras renders (`None`: the first; a framing camera when the file has none).
    pub camera: Option<usize>,
    /// Image size (`None`: [`DEFAULT_HEIGHT`] high, as wide as the camera's aspect ratio says, square without one).
    pub image_size: Option<(u32, u32)>,
    /// Shading mode of every primitive.
    pub shading: ShadingMode,
    /// Add a headlight when the file has no lights.
    pub headlight: bool,
    /// Animations loop (or hold their last pose).
    pub repeat: Repeat,
}

impl Default for GltfViewOptions {
    fn default() -> Self {
        Self {
            scene: None,
            camera: None,
            image_size: None,
            shading: ShadingMode::Phong,
            headlight: true,
            repeat: Repeat::Loop,
        }
    }
}

/// What [`gltf_app`] set up.
#[derive(Debug, Clone)]
pub struct GltfView {
    /// What the file spawned.
    pub spawned: SpawnedGltf,
    /// The camera that renders.
    pub camera: Entity,
    /// The camera frames the scene's bounds (the file has no camera).
    pub framed: bool,
    /// A headlight was added (the file has no lights).
    pub headlight: Option<Entity>,
}

/// The headlight's direction towards the light, in eye space: from above, a little left, behind the viewer.
const HEADLIGHT_FROM: DVec3 = DVec3::new(-0.3, 0.5, 1.0);

/// An app with [`crate::DefaultPlugins`], scene time stepped by hand, and `scene` spawned as `options` say; its
/// systems have run once at time 0.
pub fn gltf_app(scene: &GltfScene, options: &GltfViewOptions) -> anyhow::Result<(App, GltfView)> {
    let mut app = headless_app();
    app.insert_resource(SceneTime::new(TimeStep::Manual));
    let scene_index = match options.scene {
        Some(s) => s,
        None => scene
            .default_scene()
            .ok_or_else(|| anyhow::anyhow!("{}: the file has no scene", scene.path().display()))?,
    };
    let size = options
        .image_size
        .unwrap_or_else(|| default_size(scene, options.camera));
    let spawn = SpawnOptions {
        scene: Some(scene_index),
        image_size: size,
        shading: options.shading,
        repeat: options.repeat,
        ..SpawnOptions::default()
    };
    let spawned = scene.spawn_with(app.world_mut(), &spawn)?;
    let (camera, framed) = match (options.camera, spawned.cameras.first()) {
        (Some(i), _) => (
            *spawned.cameras.get(i).ok_or_else(|| {
                anyhow::anyhow!(
                    "{}: camera {i} does not exist (the scene has {})",
                    scene.path().display(),
                    spawned.cameras.len()
                )
            })?,
            false,
        ),
        (None, Some(&first)) => (first, false),
        (None, None) => {
            let bounds = scene.bounds(scene_index).unwrap_or(glint_gltf::Bounds {
                min: DVec3::splat(-1.0),
                max: DVec3::ONE,
            });
            let (camera, pose) = framing_camera(&bounds, size.0, size.1)?;
            (app.world_mut().spawn((camera, pose)).id(), true)
        }
    };
    let headlight = if options.headlight && spawned.lights.is_empty() {
        let light = Light::directional(HEADLIGHT_FROM)?;
        Some(app.world_mut().spawn((light, ChildOf(camera))).id())
    } else {
        None
    };
    app.update();
    Ok((
        app,
        GltfView {
            spawned,
            camera,
            framed,
            headlight,
        },
    ))
}

/// [`DEFAULT_HEIGHT`] high and as wide as the rendering camera's aspect ratio (square when it has none).
fn default_size(scene: &GltfScene, camera: Option<usize>) -> (u32, u32) {
    // Before spawning, the scene's cameras in spawn order are not known; the cameras the file's nodes name, in
    // node order, are close enough for choosing an aspect.
    let cameras: Vec<usize> = scene.nodes().iter().filter_map(|n| n.camera).collect();
    let aspect = cameras
        .get(camera.unwrap_or(0))
        .and_then(|&c| scene.cameras().get(c).copied().flatten())
        .and_then(|c| c.aspect())
        .filter(|a| a.is_finite() && *a > 0.0)
        .unwrap_or(1.0);
    let width = (f64::from(DEFAULT_HEIGHT) * aspect).round().clamp(1.0, 16_384.0) as u32;
    (width, DEFAULT_HEIGHT)
}
