//! The report's scenes: a shiny sphere and a torus under 1, 8 or 64 point or directional lights, built in code
//! for each shading mode, tessellation and specular model, plus their exact counterparts.

use std::fmt;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DQuat, DVec3, DVec4};
use glint_reference::ExactSurface;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

/// Which analytic shape a scene shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shape {
    /// The unit sphere, a UV sphere of `sectors × stacks`.
    Sphere,
    /// A torus of radii 1 and 0.4 tilted towards the camera, `ring × tube` segments.
    Torus,
}

impl Shape {
    /// The lower-case name used in the tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Sphere => "sphere",
            Self::Torus => "torus",
        }
    }

    /// The tessellated mesh at `(a, b)`: sectors × stacks for the sphere, ring × tube segments for the torus.
    fn mesh(self, (a, b): (u32, u32)) -> anyhow::Result<Mesh> {
        Ok(match self {
            Self::Sphere => primitives::uv_sphere(a, b)?,
            Self::Torus => primitives::torus(TORUS_MAJOR, TORUS_MINOR, a, b)?,
        })
    }

    fn surface(self) -> ExactSurface {
        match self {
            Self::Sphere => ExactSurface::Sphere { radius: 1.0 },
            Self::Torus => ExactSurface::Torus {
                major: TORUS_MAJOR,
                minor: TORUS_MINOR,
            },
        }
    }

    fn pose(self) -> Transform {
        match self {
            Self::Sphere => Transform::IDENTITY,
            Self::Torus => Transform::IDENTITY.with_rotation(DQuat::from_rotation_x(1.0)),
        }
    }
}

const TORUS_MAJOR: f64 = 1.0;
const TORUS_MINOR: f64 = 0.4;

/// Point lights (w = 1, with attenuation) or directional ones (w = 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum LightKind {
    /// Point lights 4 units from the origin, attenuation (1, 0.02, 0.01).
    Point,
    /// Directional lights from the same directions.
    Directional,
}

impl LightKind {
    /// The lower-case name used in the tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Point => "point",
            Self::Directional => "directional",
        }
    }
}

/// Everything but the tessellation and shading mode: one exact reference serves the whole group.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Group {
    /// The shape.
    pub shape: Shape,
    /// How many lights.
    pub lights: u32,
    /// Their kind.
    pub kind: LightKind,
    /// The material's specular model.
    pub specular: SpecularModel,
}

impl Group {
    /// The specular model's name as the tables print it.
    pub fn specular_name(&self) -> &'static str {
        match self.specular {
            SpecularModel::Phong => "Phong",
            SpecularModel::BlinnPhong => "Blinn-Phong",
            SpecularModel::BlinnPhongMatched => "Blinn-Phong matched",
            other => other.name(),
        }
    }
}

impl fmt::Display for Group {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let plural = if self.lights == 1 { "" } else { "s" };
        write!(
            f,
            "{}, {} {} light{plural}, {} {}",
            self.shape.name(),
            self.lights,
            self.kind.name(),
            self.specular_name(),
            if SpecularModel::BUILT_IN.contains(&self.specular) {
                "specular"
            } else {
                "reflection"
            }
        )
    }
}

/// One measured configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Config {
    /// The scene group.
    pub group: Group,
    /// The shading mode.
    pub mode: ShadingMode,
    /// The tessellation: sectors × stacks, or ring × tube segments.
    pub tessellation: (u32, u32),
}

/// The shiny material of every scene (its reflection model varies; a model's own parameters are its
/// `showcase_params`).
fn material(specular: SpecularModel) -> anyhow::Result<Material> {
    // Blinn-Phong's lobe is about four times wider at the same exponent; 4× keeps the highlights comparable.
    let shininess = match specular {
        SpecularModel::BlinnPhong => 240.0,
        _ => 60.0,
    };
    Ok(Material::new(
        DVec4::new(0.15, 0.12, 0.1, 1.0),
        DVec4::new(0.6, 0.35, 0.25, 1.0),
        DVec4::new(0.7, 0.7, 0.7, 1.0),
        shininess,
        specular,
    )?
    .with_model_params(specular.model().showcase_params())?)
}

/// `count` directions on the half of the unit sphere facing the camera (+Z), spread by the golden angle.
fn light_directions(count: u32) -> Vec<DVec3> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..count)
        .map(|i| {
            if count == 1 {
                return DVec3::new(0.5, 0.6, 0.62).normalize();
            }
            let z = 0.15 + 0.85 * (f64::from(i) + 0.5) / f64::from(count);
            let r = (1.0 - z * z).sqrt();
            let a = golden * f64::from(i);
            DVec3::new(r * a.cos(), r * a.sin(), z)
        })
        .collect()
}

/// The camera every scene uses: 3.6 units away on +Z, slightly above, looking at the origin.
fn spawn_camera(app: &mut App, size: u32) -> anyhow::Result<Entity> {
    let camera = Camera::perspective(0.8, 0.5, 20.0, size, size)?;
    let pose = Transform::looking_at(DVec3::new(0.0, 0.6, 3.6), DVec3::ZERO, DVec3::Y)?;
    Ok(app.world_mut().spawn((camera, pose)).id())
}

fn spawn_lights(app: &mut App, group: &Group) -> anyhow::Result<()> {
    // The lights share one unit of diffuse and specular light, so that more lights do not just saturate.
    let share = 1.0 / f64::from(group.lights);
    let colour = DVec4::new(share, share, share, 1.0);
    for direction in light_directions(group.lights) {
        let light = Light::point().with_colours(DVec4::ZERO, colour * 1.2, colour)?;
        match group.kind {
            LightKind::Point => {
                let light = light.with_attenuation(Attenuation::new(1.0, 0.02, 0.01)?);
                app.world_mut()
                    .spawn((light, Transform::from_translation(direction * 4.0)));
            }
            LightKind::Directional => {
                let light = light.with_position(direction.extend(0.0))?;
                app.world_mut().spawn((light, Transform::IDENTITY));
            }
        }
    }
    Ok(())
}

/// A ready-to-render app (systems run once) for `config` at `size`×`size` pixels, and its camera. The drawable
/// also carries its [`ExactSurface`].
pub fn build(config: &Config, size: u32) -> anyhow::Result<(App, Entity)> {
    let group = &config.group;
    let mut app = crate::scene_app();
    let camera = spawn_camera(&mut app, size)?;
    let mesh = group.shape.mesh(config.tessellation)?;
    let handle = app.world_mut().resource_mut::<Meshes>().add(mesh);
    app.world_mut().spawn((
        handle,
        group.shape.pose(),
        material(group.specular)?,
        config.mode,
        group.shape.surface(),
    ));
    spawn_lights(&mut app, group)?;
    app.update();
    Ok((app, camera))
}

/// Number of triangles of either shape at `tessellation` (two per grid cell; a sphere's pole cells are
/// zero-area triangles, drawn and counted all the same).
pub fn triangle_count(tessellation: (u32, u32)) -> u64 {
    2 * u64::from(tessellation.0) * u64::from(tessellation.1)
}
