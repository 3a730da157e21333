//! Local and world transforms, in f64.

use bevy_ecs::component::Component;
use glam::{DAffine3, DMat3, DQuat, DVec3};
use thiserror::Error;

/// A bad value handed to a transform constructor.
#[derive(Debug, Error, PartialEq)]
pub enum TransformError {
    /// A component is NaN or infinite.
    #[error("transform has a non-finite {0}")]
    NonFinite(&'static str),
    /// `looking_at` with the eye on the target, or `up` parallel to the view direction.
    #[error("look-at is degenerate: {0}")]
    DegenerateLookAt(&'static str),
}

/// An entity's placement relative to its parent (or the world, for a root): scale, then rotate, then translate.
///
/// Authored by users and animation; read by `glint_motion::propagate_transforms`.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
#[require(GlobalTransform)]
pub struct Transform {
    /// Translation in the parent's units.
    pub translation: DVec3,
    /// Rotation: a unit quaternion. It is used as it is (propagation does not re-normalise it), so keep it unit:
    /// every constructor, clip sampler and motion in glint does.
    pub rotation: DQuat,
    /// Scale per local axis; negative values mirror, zero flattens.
    pub scale: DVec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Transform {
    /// No translation, rotation or scale.
    pub const IDENTITY: Self = Self {
        translation: DVec3::ZERO,
        rotation: DQuat::IDENTITY,
        scale: DVec3::ONE,
    };

    /// A pure translation.
    pub fn from_xyz(x: f64, y: f64, z: f64) -> Self {
        Self::from_translation(DVec3::new(x, y, z))
    }

    /// A pure translation.
    pub fn from_translation(translation: DVec3) -> Self {
        Self {
            translation,
            ..Self::IDENTITY
        }
    }

    /// This transform with its rotation replaced.
    pub fn with_rotation(self, rotation: DQuat) -> Self {
        Self { rotation, ..self }
    }

    /// This transform with its scale replaced.
    pub fn with_scale(self, scale: DVec3) -> Self {
        Self { scale, ..self }
    }

    /// A transform at `eye` whose local −Z axis points at `target` and whose +Y is as close to `up` as possible
    /// (the OpenGL camera convention). Fails when eye = target, `up` is parallel to the view direction, or any
    /// value is not finite.
    pub fn looking_at(eye: DVec3, target: DVec3, up: DVec3) -> Result<Self, TransformError> {
        if !(eye.is_finite() && target.is_finite() && up.is_finite()) {
            return Err(TransformError::NonFinite("look-at vector"));
        }
        let forward = target - eye;
        let len = forward.length();
        if len <= f64::EPSILON * eye.length().max(target.length()).max(1.0) {
            return Err(TransformError::DegenerateLookAt("eye and target coincide"));
        }
        let back = -forward / len;
        let right = up.cross(back);
        let right_len = right.length();
        if right_len <= 1e-12 * up.length() || right_len == 0.0 {
            return Err(TransformError::DegenerateLookAt("up is parallel to the view direction"));
        }
        let right = right / right_len;
        let true_up = back.cross(right);
        let rotation = DQuat::from_mat3(&DMat3::from_cols(right, true_up, back)).normalize();
        Ok(Self::from_translation(eye).with_rotation(rotation))
    }

    /// Checks that every component is finite and the rotation is not zero; the boundary check for user data.
    pub fn validate(&self) -> Result<(), TransformError> {
        if !self.translation.is_finite() {
            return Err(TransformError::NonFinite("translation"));
        }
        if !self.rotation.is_finite() || self.rotation.length_squared() < 1e-12 {
            return Err(TransformError::NonFinite("rotation"));
        }
        if !self.scale.is_finite() {
            return Err(TransformError::NonFinite("scale"));
        }
        Ok(())
    }

    /// The affine matrix `T · R · S` (`rotation` taken as unit).
    pub fn to_affine(&self) -> DAffine3 {
        DAffine3::from_scale_rotation_translation(self.scale, self.rotation, self.translation)
    }
}

/// An entity's world transform (f64), derived from the `Transform`s along its ancestry.
///
/// Written only by `glint_motion::propagate_transforms`.
#[derive(Component, Debug, Clone, Copy, PartialEq, Default)]
pub struct GlobalTransform(pub DAffine3);

impl GlobalTransform {
    /// The world-space position of the local origin.
    pub fn translation(&self) -> DVec3 {
        self.0.translation
    }

    /// The affine matrix.
    pub fn affine(&self) -> DAffine3 {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn looking_at_points_minus_z_at_target() {
        let t = Transform::looking_at(DVec3::new(1.0, 2.0, 3.0), DVec3::new(4.0, -1.0, 0.5), DVec3::Y).unwrap();
        let forward = t.rotation * DVec3::NEG_Z;
        let expected = (DVec3::new(4.0, -1.0, 0.5) - DVec3::new(1.0, 2.0, 3.0)).normalize();
        assert!((forward - expected).length() < 1e-12);
        let up = t.rotation * DVec3::Y;
        assert!(up.y > 0.0 && up.dot(forward).abs() < 1e-12);
    }

    #[test]
    fn degenerate_look_at_is_rejected() {
        assert!(Transform::looking_at(DVec3::ONE, DVec3::ONE, DVec3::Y).is_err());
        assert!(Transform::looking_at(DVec3::ZERO, DVec3::Y, DVec3::Y).is_err());
        assert!(Transform::looking_at(DVec3::ZERO, DVec3::new(f64::NAN, 0.0, 0.0), DVec3::Y).is_err());
    }

    #[test]
    fn nan_transform_fails_validation() {
        let t = Transform::from_xyz(f64::NAN, 0.0, 0.0);
        assert_eq!(t.validate(), Err(TransformError::NonFinite("translation")));
        assert!(Transform::IDENTITY.validate().is_ok());
    }
}
