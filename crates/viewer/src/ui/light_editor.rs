//! The light editor: point or directional, position or direction, RGBA terms, attenuation, spot cone, range, on/off
//! — each through `Light`'s checked constructors — and the light's motion: with an object (its child), fixed in the
//! world, orbiting on its own, or a headlight (a child of the camera). Switching motion re-parents the light live,
//! keeping where it is in the world.

use bevy_ecs::{entity::Entity, hierarchy::ChildOf, world::World};
use glam::{DVec3, DVec4};
use glint_motion::{Orbit, SceneTime, reparent_keeping_world};
use glint_scene::{Attenuation, Camera, GlobalTransform, Light, MeshHandle, Spot};

use super::edit::{number, rgba_row, vec3_row};
use super::inspector::{refuse, write};
use crate::label::label_of;
use crate::state::ViewerState;

/// Radians per second of a light set orbiting from the dropdown.
pub const ORBIT_RATE: f64 = 0.8;

/// How a light moves, as the scene graph says: the four shapes of `p_eye = V · G_light · p_local`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightMotion {
    /// A child of this drawable: it moves with it.
    WithObject(Entity),
    /// A root with no motion of its own: fixed in the world.
    Fixed,
    /// A root with an `Orbit` motion of its own.
    Orbiting,
    /// A child of a camera: fixed in eye space.
    Headlight,
}

impl LightMotion {
    /// The dropdown's name of the motion.
    pub fn name(self) -> &'static str {
        match self {
            Self::WithObject(_) => "With an object",
            Self::Fixed => "Fixed in world",
            Self::Orbiting => "Orbiting",
            Self::Headlight => "Headlight",
        }
    }
}

/// How `light` moves now.
pub fn light_motion(world: &World, light: Entity) -> LightMotion {
    let parent = world.get::<ChildOf>(light).map(ChildOf::parent);
    match parent {
        Some(p) if world.get::<Camera>(p).is_some() => LightMotion::Headlight,
        Some(p) if world.get::<MeshHandle>(p).is_some() => LightMotion::WithObject(p),
        _ if world.get::<Orbit>(light).is_some() => LightMotion::Orbiting,
        _ => LightMotion::Fixed,
    }
}

/// Makes `light` move as `motion` says, keeping its world placement (world transforms must be current): a
/// headlight becomes a child of `camera`, a light with an object a child of it, a fixed or orbiting light a root
/// (an orbiting one about the scene's centre, from where it is now, about +Y).
pub fn set_light_motion(world: &mut World, light: Entity, motion: LightMotion, camera: Option<Entity>) {
    if light_motion(world, light) == motion {
        return;
    }
    world.entity_mut(light).remove::<Orbit>();
    match motion {
        LightMotion::Headlight => {
            let Some(camera) = camera else { return };
            reparent_keeping_world(world, light, Some(camera));
        }
        LightMotion::WithObject(object) => reparent_keeping_world(world, light, Some(object)),
        LightMotion::Fixed => reparent_keeping_world(world, light, None),
        LightMotion::Orbiting => {
            reparent_keeping_world(world, light, None);
            let here = world
                .get::<GlobalTransform>(light)
                .map_or(DVec3::ZERO, GlobalTransform::translation);
            let focus = crate::orbit::scene_focus(world).unwrap_or(DVec3::ZERO);
            let centre = DVec3::new(focus.x, here.y, focus.z);
            let now = world.get_resource::<SceneTime>().map_or(0.0, SceneTime::elapsed);
            let orbit =
                Orbit::new(centre, here - centre, DVec3::Y, ORBIT_RATE).and_then(|o| o.with_phase(-ORBIT_RATE * now));
            match orbit {
                Ok(orbit) => {
                    world.entity_mut(light).insert(orbit);
                }
                Err(e) => refuse(world, "orbit", e),
            }
        }
    }
    let mut state = world.resource_mut::<ViewerState>();
    state.edited = true;
    state.redraw = true;
}

/// Draws the editor of `entity`'s light.
pub fn show(ui: &mut egui::Ui, world: &mut World, entity: Entity) {
    let Some(&light) = world.get::<Light>(entity) else {
        return;
    };
    egui::CollapsingHeader::new("Light").default_open(true).show(ui, |ui| {
        motion_dropdown(ui, world, entity);
        let mut enabled = light.is_enabled();
        if ui.checkbox(&mut enabled, "On").changed() {
            write(world, entity, light.with_enabled(enabled));
        }
        let mut position = light.position();
        let mut directional = light.is_directional();
        ui.horizontal(|ui| {
            ui.label("Kind");
            ui.selectable_value(&mut directional, false, "Point");
            ui.selectable_value(&mut directional, true, "Directional");
        });
        let mut xyz = position.truncate();
        let label = if directional { "Towards light" } else { "Position" };
        let moved = vec3_row(ui, label, &mut xyz, 0.01);
        if moved || directional != light.is_directional() {
            position = DVec4::from((xyz, if directional { 0.0 } else { 1.0 }));
            match light.with_position(position) {
                Ok(l) => write(world, entity, l),
                Err(e) => refuse(world, "light position", e),
            }
        }
        let (mut ambient, mut diffuse, mut specular) = (light.ambient(), light.diffuse(), light.specular());
        let mut coloured = rgba_row(ui, "Ambient", &mut ambient);
        coloured |= rgba_row(ui, "Diffuse", &mut diffuse);
        coloured |= rgba_row(ui, "Specular", &mut specular);
        if coloured {
            match light.with_colours(ambient, diffuse, specular) {
                Ok(l) => write(world, entity, l),
                Err(e) => refuse(world, "light colour", e),
            }
        }
        let a = light.attenuation();
        let (mut c, mut l, mut q) = (a.constant, a.linear, a.quadratic);
        let mut attenuated = number(ui, "Attenuation a", &mut c, 0.01);
        attenuated |= number(ui, "Attenuation b", &mut l, 0.01);
        attenuated |= number(ui, "Attenuation c", &mut q, 0.01);
        if attenuated {
            match Attenuation::new(c, l, q) {
                Ok(a) => write(world, entity, light.with_attenuation(a)),
                Err(e) => refuse(world, "attenuation", e),
            }
        }
        spot_rows(ui, world, entity, light);
        let mut ranged = light.range().is_some();
        let mut range = light.range().unwrap_or(10.0);
        let mut changed = ui.checkbox(&mut ranged, "Range").changed();
        if ranged {
            changed |= number(ui, "Range", &mut range, 0.05);
        }
        if changed {
            match light.with_range(ranged.then_some(range)) {
                Ok(l) => write(world, entity, l),
                Err(e) => refuse(world, "range", e),
            }
        }
    });
}

fn spot_rows(ui: &mut egui::Ui, world: &mut World, entity: Entity, light: Light) {
    if light.is_directional() {
        return;
    }
    let mut spotted = light.spot().is_some();
    let spot = light.spot();
    let mut direction = spot.map_or(-DVec3::Z, |s| s.direction);
    let mut cutoff = spot.map_or(30.0, |s| s.cutoff.to_degrees());
    let mut exponent = spot.map_or(0.0, |s| s.exponent);
    let mut changed = ui.checkbox(&mut spotted, "Spot").changed();
    if spotted {
        changed |= vec3_row(ui, "Spot direction", &mut direction, 0.01);
        changed |= number(ui, "Cone °", &mut cutoff, 0.5);
        changed |= number(ui, "Spot exponent", &mut exponent, 0.1);
    }
    if !changed {
        return;
    }
    let rebuilt = if spotted {
        Spot::new(direction, cutoff.to_radians(), exponent).and_then(|s| light.with_spot(s))
    } else {
        without_spot(light)
    };
    match rebuilt {
        Ok(l) => write(world, entity, l),
        Err(e) => refuse(world, "spot", e),
    }
}

/// The same light without a spot cone, rebuilt through the constructors.
fn without_spot(light: Light) -> Result<Light, glint_scene::LightError> {
    Ok(Light::point()
        .with_colours(light.ambient(), light.diffuse(), light.specular())?
        .with_position(light.position())?
        .with_attenuation(light.attenuation())
        .with_range(light.range())?
        .with_enabled(light.is_enabled()))
}

fn motion_dropdown(ui: &mut egui::Ui, world: &mut World, light: Entity) {
    let current = light_motion(world, light);
    let mut objects: Vec<Entity> = world
        .query::<(Entity, &MeshHandle)>()
        .iter(world)
        .map(|(e, _)| e)
        .collect();
    objects.sort();
    let mut chosen = current;
    let selected_text = match current {
        LightMotion::WithObject(o) => format!("With {}", label_of(world, o)),
        other => other.name().to_string(),
    };
    ui.horizontal(|ui| {
        let label = ui.label("Light motion");
        egui::ComboBox::from_id_salt(("light motion", light))
            .selected_text(selected_text)
            .show_ui(ui, |ui| {
                for object in &objects {
                    let name = format!("With {}", label_of(world, *object));
                    ui.selectable_value(&mut chosen, LightMotion::WithObject(*object), name);
                }
                ui.selectable_value(&mut chosen, LightMotion::Fixed, LightMotion::Fixed.name());
                ui.selectable_value(&mut chosen, LightMotion::Orbiting, LightMotion::Orbiting.name());
                ui.selectable_value(&mut chosen, LightMotion::Headlight, LightMotion::Headlight.name());
            })
            .response
            .labelled_by(label.id);
    });
    if chosen != current {
        let camera = world.resource::<ViewerState>().camera;
        set_light_motion(world, light, chosen, camera);
    }
}
