//! Test scenes: a real `App` with the scene and motion plugins, and exact geometry to compare against.

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DMat4, DVec3, DVec4};
use glint_motion::{EyeLights, ModelViews, MotionPlugin, ObjectView, ViewMatrices};
use glint_scene::{
    Camera, EyeLight, GlobalAmbient, Light, Material, Mesh, MeshHandle, Meshes, ScenePlugin, ShadingMode,
    SpecularModel, Transform,
};

use crate::{ReferenceImage, render};

/// An app with one camera; objects and lights are added, then [`TestScene::render`] steps the systems and renders.
pub(crate) struct TestScene {
    pub app: App,
    pub camera: Entity,
}

impl TestScene {
    /// A scene seen by `camera` placed at `pose`.
    pub fn new(camera: Camera, pose: Transform) -> Self {
        let mut app = App::new();
        app.add_plugins((ScenePlugin, MotionPlugin));
        let camera = app.world_mut().spawn((camera, pose)).id();
        Self { app, camera }
    }

    /// A square `width`×`height` camera with vertical field of view `fov_y` (radians), near 0.1, far 100, at `eye`
    /// looking at the origin with +Y up.
    pub fn looking_at_origin(eye: DVec3, fov_y: f64, width: u32, height: u32) -> Self {
        let camera = Camera::perspective(fov_y, 0.1, 100.0, width, height).unwrap();
        Self::new(camera, Transform::looking_at(eye, DVec3::ZERO, DVec3::Y).unwrap())
    }

    /// Stores `mesh` in the world's `Meshes`.
    pub fn add_mesh(&mut self, mesh: Mesh) -> MeshHandle {
        self.app.world_mut().resource_mut::<Meshes>().add(mesh)
    }

    /// Spawns a drawable.
    pub fn spawn_object(&mut self, mesh: MeshHandle, pose: Transform, material: Material, mode: ShadingMode) -> Entity {
        self.app.world_mut().spawn((mesh, pose, material, mode)).id()
    }

    /// Spawns a light at `pose`.
    pub fn spawn_light(&mut self, light: Light, pose: Transform) -> Entity {
        self.app.world_mut().spawn((light, pose)).id()
    }

    /// Runs the app's systems once and renders the camera's reference image.
    pub fn render(&mut self) -> ReferenceImage {
        self.app.update();
        render(self.app.world(), self.camera).unwrap()
    }

    /// The camera's projection (eye → clip), after a [`Self::render`].
    pub fn projection(&self) -> DMat4 {
        self.app.world().get::<ViewMatrices>(self.camera).unwrap().projection
    }

    /// The camera's eye-space lights, after a [`Self::render`].
    pub fn eye_lights(&self) -> Vec<EyeLight> {
        self.app.world().get::<EyeLights>(self.camera).unwrap().0.clone()
    }

    /// The scene's global ambient term.
    pub fn global_ambient(&self) -> DVec4 {
        self.app.world().resource::<GlobalAmbient>().0
    }

    /// The `index`-th object as the camera sees it, after a [`Self::render`].
    pub fn object_view(&self, index: usize) -> ObjectView {
        self.app.world().get::<ModelViews>(self.camera).unwrap().views()[index]
    }
}

/// A white-ish diffuse and specular material with the given shininess.
pub(crate) fn shiny_material(shininess: f64) -> Material {
    Material::new(
        DVec4::new(0.2, 0.1, 0.1, 1.0),
        DVec4::new(0.7, 0.5, 0.3, 1.0),
        DVec4::new(0.6, 0.6, 0.6, 1.0),
        shininess,
        SpecularModel::Phong,
    )
    .unwrap()
}

/// The eye-space direction (not normalised) of the ray from the eye through the centre of pixel (x, y).
pub(crate) fn pixel_ray(projection: &DMat4, width: u32, height: u32, x: u32, y: u32) -> DVec3 {
    let ndc_x = (f64::from(x) + 0.5) / f64::from(width) * 2.0 - 1.0;
    let ndc_y = 1.0 - (f64::from(y) + 0.5) / f64::from(height) * 2.0;
    let p = projection.inverse() * DVec4::new(ndc_x, ndc_y, 0.5, 1.0);
    p.truncate() / p.w
}

/// Where the ray from the eye origin along `direction` first meets the plane through `point` with normal `normal`
/// (eye space), as the ray parameter t (the hit is `t · direction`); `None` when parallel or behind.
pub(crate) fn ray_plane(direction: DVec3, point: DVec3, normal: DVec3) -> Option<f64> {
    let denominator = direction.dot(normal);
    let t = point.dot(normal) / denominator;
    (denominator != 0.0 && t > 0.0).then_some(t)
}
