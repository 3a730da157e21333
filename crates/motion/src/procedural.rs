//! Procedural motions: each a closed-form function of the scene time, so any frame can be evaluated directly.

use bevy_ecs::prelude::*;
use glam::{DQuat, DVec3};
use glint_scene::Transform;
use thiserror::Error;

use crate::SceneTime;

/// A bad procedural-motion parameter.
#[derive(Debug, Error, PartialEq)]
pub enum MotionError {
    /// A value is NaN or infinite.
    #[error("procedural motion parameter {0} is not finite")]
    NonFinite(&'static str),
    /// An axis or direction is zero.
    #[error("procedural motion {0} must not be zero")]
    Zero(&'static str),
}

fn unit(v: DVec3, name: &'static str) -> Result<DVec3, MotionError> {
    if !v.is_finite() {
        return Err(MotionError::NonFinite(name));
    }
    v.try_normalize().ok_or(MotionError::Zero(name))
}

fn finite(x: f64, name: &'static str) -> Result<f64, MotionError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(MotionError::NonFinite(name))
    }
}

/// Rotation about an axis through the local origin: `rotation = R(axis, phase + rate·t) · base`.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
#[require(Transform)]
pub struct Spin {
    axis: DVec3,
    rate: f64,
    phase: f64,
    base: DQuat,
}

impl Spin {
    /// Spin about `axis` at `rate` radians per second, from the identity orientation.
    pub fn new(axis: DVec3, rate: f64) -> Result<Self, MotionError> {
        Ok(Self {
            axis: unit(axis, "axis")?,
            rate: finite(rate, "rate")?,
            phase: 0.0,
            base: DQuat::IDENTITY,
        })
    }

    /// This spin starting at angle `phase` (radians) on top of orientation `base`.
    pub fn with_start(self, phase: f64, base: DQuat) -> Result<Self, MotionError> {
        if !base.is_finite() || base.length_squared() == 0.0 {
            return Err(MotionError::NonFinite("base"));
        }
        Ok(Self {
            phase: finite(phase, "phase")?,
            base: base.normalize(),
            ..self
        })
    }

    /// The rotation at scene time `t`.
    pub fn rotation_at(&self, t: f64) -> DQuat {
        DQuat::from_axis_angle(self.axis, self.phase + self.rate * t) * self.base
    }
}

/// Circular motion about `center`: `translation = center + R(axis, phase + rate·t) · offset`.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
#[require(Transform)]
pub struct Orbit {
    center: DVec3,
    offset: DVec3,
    axis: DVec3,
    rate: f64,
    phase: f64,
}

impl Orbit {
    /// Orbit `center` about `axis` at `rate` radians per second, starting at `center + offset`.
    pub fn new(center: DVec3, offset: DVec3, axis: DVec3, rate: f64) -> Result<Self, MotionError> {
        if !center.is_finite() || !offset.is_finite() {
            return Err(MotionError::NonFinite("center or offset"));
        }
        Ok(Self {
            center,
            offset,
            axis: unit(axis, "axis")?,
            rate: finite(rate, "rate")?,
            phase: 0.0,
        })
    }

    /// This orbit starting `phase` radians along.
    pub fn with_phase(self, phase: f64) -> Result<Self, MotionError> {
        Ok(Self {
            phase: finite(phase, "phase")?,
            ..self
        })
    }

    /// The translation at scene time `t`.
    pub fn translation_at(&self, t: f64) -> DVec3 {
        self.center + DQuat::from_axis_angle(self.axis, self.phase + self.rate * t) * self.offset
    }
}

/// Harmonic motion along a direction: `translation = base + direction · amplitude · sin(2π·frequency·t + phase)`.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
#[require(Transform)]
pub struct Bob {
    base: DVec3,
    direction: DVec3,
    amplitude: f64,
    frequency: f64,
    phase: f64,
}

impl Bob {
    /// Bob around `base` along `direction` by `amplitude` scene units at `frequency` hertz.
    pub fn new(base: DVec3, direction: DVec3, amplitude: f64, frequency: f64) -> Result<Self, MotionError> {
        if !base.is_finite() {
            return Err(MotionError::NonFinite("base"));
        }
        Ok(Self {
            base,
            direction: unit(direction, "direction")?,
            amplitude: finite(amplitude, "amplitude")?,
            frequency: finite(frequency, "frequency")?,
            phase: 0.0,
        })
    }

    /// The translation at scene time `t`.
    pub fn translation_at(&self, t: f64) -> DVec3 {
        let angle = std::f64::consts::TAU * self.frequency * t + self.phase;
        self.base + self.direction * (self.amplitude * angle.sin())
    }
}

/// Writes the `Transform` parts driven by [`Spin`], [`Orbit`] and [`Bob`] at the scene time, where they change.
///
/// Reads `SceneTime`, `Spin`, `Orbit`, `Bob`; writes `Transform`. Set: `Animate`, after `play_animations`.
pub fn apply_procedural_motion(
    time: Res<SceneTime>,
    mut moving: Query<
        (&mut Transform, Option<&Spin>, Option<&Orbit>, Option<&Bob>),
        Or<(With<Spin>, With<Orbit>, With<Bob>)>,
    >,
) {
    let t = time.elapsed();
    for (mut transform, spin, orbit, bob) in &mut moving {
        let mut next = *transform;
        if let Some(spin) = spin {
            next.rotation = spin.rotation_at(t);
        }
        if let Some(orbit) = orbit {
            next.translation = orbit.translation_at(t);
        }
        if let Some(bob) = bob {
            next.translation = bob.translation_at(t);
        }
        if next != *transform {
            *transform = next;
        }
    }
}
