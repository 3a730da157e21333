//! The probe scene error-bounded detail is measured on (its laws' data, its tests, `glint report`'s section): one
//! analytic primitive at the origin under one point light, seen from a given distance.

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DQuat, DVec3, DVec4};
use glint_reference::ExactSurface;
use glint_scene::prelude::*;
use glint_scene::{AnalyticPrimitive, Detail, PrimitiveShape, Tessellation};

/// One probe scene.
#[derive(Debug, Clone, Copy)]
pub struct Probe {
    /// The primitive; a torus is tilted 1 rad about X towards the camera.
    pub primitive: AnalyticPrimitive,
    /// Its material.
    pub material: Material,
    /// Its shading mode.
    pub mode: ShadingMode,
    /// The camera's distance from the origin, scene units (it looks at the origin from a little above).
    pub distance: f64,
    /// The image's side, pixels (a multiple of 64).
    pub size: u32,
    /// The camera's detail setting.
    pub detail: Detail,
}

/// The probe's drawable and camera in an app whose systems ran once.
pub struct ProbeScene {
    /// The app (`crate::scene_app`: the scene and motion plugins).
    pub app: App,
    /// The camera.
    pub camera: Entity,
    /// The primitive's drawable, which carries its [`ExactSurface`] too.
    pub object: Entity,
}

/// The shiny material of `glint report`'s scenes (diffuse 0.6, specular 0.7 at shininess 60), with another
/// specular colour and exponent.
pub fn probe_material(specular: f64, shininess: f64) -> Result<Material, glint_scene::MaterialError> {
    Material::new(
        DVec4::new(0.15, 0.12, 0.1, 1.0),
        DVec4::new(0.6, 0.35, 0.25, 1.0),
        DVec4::new(specular, specular, specular, 1.0),
        shininess,
        SpecularModel::Phong,
    )
}

/// The exact surface of `primitive`.
pub fn exact_surface(primitive: &AnalyticPrimitive) -> ExactSurface {
    match primitive.shape() {
        PrimitiveShape::Sphere => ExactSurface::Sphere { radius: 1.0 },
        PrimitiveShape::Torus { major, minor } => ExactSurface::Torus { major, minor },
        PrimitiveShape::Plane { size } => ExactSurface::Plane { size },
    }
}

impl Probe {
    /// Builds the scene with the primitive's mesh at `tessellation` (its authored one where `None`) and runs its
    /// systems once, so error-bounded detail has made its choice.
    pub fn build(&self, tessellation: Option<Tessellation>) -> anyhow::Result<ProbeScene> {
        let mut app = crate::scene_app();
        let camera = Camera::perspective(0.8, 0.1, 4.0 * self.distance + 10.0, self.size, self.size)?
            .with_detail(self.detail)?;
        let eye = DVec3::new(0.0, 0.6, 3.6).normalize() * self.distance;
        let pose = Transform::looking_at(eye, DVec3::ZERO, DVec3::Y)?;
        let camera = app.world_mut().spawn((camera, pose)).id();
        let shape = self.primitive.shape();
        let mesh = shape.mesh(tessellation.unwrap_or(self.primitive.authored()))?;
        let handle = app.world_mut().resource_mut::<Meshes>().add(mesh);
        let pose = match shape {
            PrimitiveShape::Torus { .. } => Transform::IDENTITY.with_rotation(DQuat::from_rotation_x(1.0)),
            _ => Transform::IDENTITY,
        };
        let object = app
            .world_mut()
            .spawn((
                handle,
                pose,
                self.material,
                self.mode,
                self.primitive,
                exact_surface(&self.primitive),
            ))
            .id();
        let light = Light::point()
            .with_colours(DVec4::ZERO, DVec4::new(1.2, 1.2, 1.2, 1.0), DVec4::ONE)?
            .with_attenuation(Attenuation::new(1.0, 0.02, 0.01)?);
        let at = DVec3::new(0.5, 0.6, 0.62).normalize() * 4.0;
        app.world_mut().spawn((light, Transform::from_translation(at)));
        app.update();
        Ok(ProbeScene { app, camera, object })
    }
}
