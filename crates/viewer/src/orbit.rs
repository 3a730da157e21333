//! The viewport's orbit camera: yaw and pitch about a target at a distance, in f64. Dragging orbits, a second
//! button pans, the wheel zooms; "frame" aims at a bounding sphere.

use bevy_ecs::{entity::Entity, hierarchy::ChildOf, world::World};
use glam::{DAffine3, DVec3};
use glint_scene::{GlobalTransform, Transform};

use crate::bounds::{Sphere, scene_sphere};

/// Radians of orbit per pixel dragged.
pub const RADIANS_PER_PIXEL: f64 = 0.01;
/// How far the pitch may go towards the poles, radians short of ±π/2 (looking straight down has no up vector).
const POLE_MARGIN: f64 = 1e-3;
/// The distance when nothing tells how far the target is, world units.
const DEFAULT_DISTANCE: f64 = 5.0;

/// An orbit about `target`: the eye is `distance` away along the direction given by `yaw` (about +Y, radians,
/// 0 = on +Z) and `pitch` (above the horizon, radians), looking at the target with +Y up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    /// The point orbited, world space.
    pub target: DVec3,
    /// Eye to target, world units (> 0).
    pub distance: f64,
    /// Radians about +Y; 0 puts the eye on the target's +Z side.
    pub yaw: f64,
    /// Radians above the horizontal plane through the target.
    pub pitch: f64,
}

impl Orbit {
    /// The orbit that reproduces `pose` (a camera's world transform, looking down its −Z): the target is `focus`
    /// projected onto the view direction when it lies in front, else `DEFAULT_DISTANCE` ahead.
    pub fn from_pose(pose: &DAffine3, focus: Option<DVec3>) -> Self {
        let eye = pose.translation;
        let forward = pose.matrix3.mul_vec3(-DVec3::Z).try_normalize().unwrap_or(-DVec3::Z);
        let distance = focus
            .map(|f| (f - eye).dot(forward))
            .filter(|d| d.is_finite() && *d > 1e-6)
            .unwrap_or(DEFAULT_DISTANCE);
        let back = -forward;
        Self {
            target: eye + forward * distance,
            distance,
            yaw: back.x.atan2(back.z),
            pitch: back.y.clamp(-1.0, 1.0).asin(),
        }
    }

    /// Unit vector from the target towards the eye.
    pub fn back(&self) -> DVec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        DVec3::new(cp * sy, sp, cp * cy)
    }

    /// The eye, world space.
    pub fn eye(&self) -> DVec3 {
        self.target + self.back() * self.distance
    }

    /// The camera's world pose: at the eye, looking at the target, +Y up.
    pub fn pose(&self) -> Transform {
        // Built from yaw and pitch directly (−Z turned onto the view direction), defined at the poles as well.
        let rotation = glam::DQuat::from_rotation_y(self.yaw) * glam::DQuat::from_rotation_x(-self.pitch);
        Transform {
            translation: self.eye(),
            rotation,
            scale: DVec3::ONE,
        }
    }

    /// Orbits by a drag of `dx`, `dy` pixels (right and down positive).
    pub fn rotate(&mut self, dx: f64, dy: f64) {
        self.yaw -= dx * RADIANS_PER_PIXEL;
        let limit = std::f64::consts::FRAC_PI_2 - POLE_MARGIN;
        self.pitch = (self.pitch + dy * RADIANS_PER_PIXEL).clamp(-limit, limit);
    }

    /// Pans by a drag of `dx`, `dy` pixels in a viewport `height` pixels high under a vertical field of view of
    /// `fov_y` radians: the point under the cursor at the target's depth follows the cursor.
    pub fn pan(&mut self, dx: f64, dy: f64, height: f64, fov_y: f64) {
        let per_pixel = 2.0 * self.distance * (0.5 * fov_y).tan() / height.max(1.0);
        let right = DVec3::new(self.yaw.cos(), 0.0, -self.yaw.sin());
        let up = self.back().cross(right);
        self.target += (-dx * right + dy * up) * per_pixel;
    }

    /// Zooms in by `steps` wheel notches (negative: out): each notch takes a tenth of the distance.
    pub fn zoom(&mut self, steps: f64) {
        self.distance = (self.distance * 0.9f64.powf(steps)).clamp(1e-4, 1e9);
    }

    /// Aims at `sphere` from the same direction, near enough that it fills the vertical field of view `fov_y`.
    pub fn frame(&mut self, sphere: Sphere, fov_y: f64) {
        self.target = sphere.centre;
        let half = (0.5 * fov_y).clamp(1e-3, 1.5);
        self.distance = (sphere.radius.max(1e-3) / half.sin() * 1.05).clamp(1e-4, 1e9);
    }
}

/// The centre of every drawable's bounding sphere together: where the orbit aims first.
pub fn scene_focus(world: &mut World) -> Option<DVec3> {
    scene_sphere(world).map(|s| s.centre)
}

/// Puts `camera` at `orbit`'s pose in world space: its local transform is the pose seen from its parent (if any).
pub fn apply_orbit(world: &mut World, camera: Entity, orbit: &Orbit) {
    let pose = orbit.pose();
    let parent = world
        .get::<ChildOf>(camera)
        .and_then(|c| world.get::<GlobalTransform>(c.parent()))
        .map(|g| g.0);
    let local = match parent {
        Some(parent) => {
            let (scale, rotation, translation) = (parent.inverse() * pose.to_affine()).to_scale_rotation_translation();
            Transform {
                translation,
                rotation,
                scale,
            }
        }
        None => pose,
    };
    if local.validate().is_ok() && world.get::<Transform>(camera) != Some(&local) {
        world.entity_mut(camera).insert(local);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_orbit_taken_from_a_pose_gives_the_pose_back() {
        let pose = Transform::looking_at(DVec3::new(3.0, 2.0, 5.0), DVec3::new(0.5, 0.0, 0.0), DVec3::Y).unwrap();
        let orbit = Orbit::from_pose(&pose.to_affine(), Some(DVec3::new(0.5, 0.0, 0.0)));
        assert!((orbit.target - DVec3::new(0.5, 0.0, 0.0)).length() < 1e-9);
        assert!((orbit.eye() - pose.translation).length() < 1e-9);
        let back = orbit.pose().to_affine();
        let forward = back.matrix3.mul_vec3(-DVec3::Z);
        assert!((forward - (orbit.target - orbit.eye()).normalize()).length() < 1e-9);
        let up = back.matrix3.mul_vec3(DVec3::Y);
        assert!(up.y > 0.0, "no roll: up stays above the horizon");
    }

    #[test]
    fn orbiting_keeps_the_distance_and_zoom_shortens_it() {
        let mut orbit = Orbit {
            target: DVec3::ONE,
            distance: 4.0,
            yaw: 0.0,
            pitch: 0.0,
        };
        orbit.rotate(100.0, 30.0);
        assert!(((orbit.eye() - orbit.target).length() - 4.0).abs() < 1e-12);
        orbit.rotate(0.0, 1e6);
        assert!(
            orbit.pitch < std::f64::consts::FRAC_PI_2,
            "the pitch stops short of the pole"
        );
        orbit.zoom(1.0);
        assert!((orbit.distance - 3.6).abs() < 1e-12);
    }

    #[test]
    fn panning_moves_the_target_across_the_view_not_along_it() {
        let mut orbit = Orbit {
            target: DVec3::ZERO,
            distance: 2.0,
            yaw: 0.3,
            pitch: 0.2,
        };
        let before = orbit;
        orbit.pan(10.0, -5.0, 100.0, 0.8);
        let moved = orbit.target - before.target;
        assert!(moved.length() > 0.0);
        assert!(moved.dot(before.back()).abs() < 1e-12);
    }

    #[test]
    fn framing_a_sphere_puts_it_inside_the_field_of_view() {
        let mut orbit = Orbit {
            target: DVec3::ZERO,
            distance: 100.0,
            yaw: 1.0,
            pitch: 0.5,
        };
        let sphere = Sphere {
            centre: DVec3::new(1.0, 2.0, 3.0),
            radius: 2.0,
        };
        orbit.frame(sphere, 0.8);
        assert_eq!(orbit.target, sphere.centre);
        assert!(orbit.distance * 0.4f64.sin() >= 2.0);
    }
}
