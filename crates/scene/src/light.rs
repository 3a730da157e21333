//! Light sources of the classic model: RGBA ambient, diffuse and specular terms, a homogeneous position and
//! distance attenuation, optionally a spot cone.

use bevy_ecs::component::Component;
use glam::{DVec3, DVec4};
use thiserror::Error;

/// A bad light parameter.
#[derive(Debug, Error, PartialEq)]
pub enum LightError {
    /// A colour, position or direction holds NaN or infinity.
    #[error("light {0} is not finite")]
    NonFinite(&'static str),
    /// A colour component is negative.
    #[error("light {0} colour has a negative component")]
    NegativeColour(&'static str),
    /// A colour component is above [`MAX_COLOUR_COMPONENT`](crate::light_model::MAX_COLOUR_COMPONENT).
    #[error("light {0} colour has a component above 1e18")]
    ColourTooLarge(&'static str),
    /// The homogeneous w is neither 0 (directional) nor 1 (point).
    #[error("light position w = {0} is neither 0 (directional) nor 1 (point)")]
    PositionW(f64),
    /// A directional light with a zero direction.
    #[error("directional light has a zero direction")]
    ZeroDirection,
    /// Attenuation coefficients negative, non-finite or all zero.
    #[error("attenuation ({0}, {1}, {2}) must be finite, non-negative and not all zero")]
    Attenuation(f64, f64, f64),
    /// Spot parameters out of range.
    #[error("spot light: {0}")]
    Spot(&'static str),
    /// A range that is not finite and positive.
    #[error("light range {0} must be finite and > 0")]
    Range(f64),
}

/// Distance attenuation `1 / (constant + linear·d + quadratic·d²)`, applied to point lights only.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attenuation {
    /// The constant term a.
    pub constant: f64,
    /// The linear term b, per scene unit.
    pub linear: f64,
    /// The quadratic term c, per scene unit squared.
    pub quadratic: f64,
}

impl Attenuation {
    /// No attenuation: (1, 0, 0).
    pub const NONE: Self = Self {
        constant: 1.0,
        linear: 0.0,
        quadratic: 0.0,
    };

    /// Checked coefficients: finite, non-negative and not all zero.
    pub fn new(constant: f64, linear: f64, quadratic: f64) -> Result<Self, LightError> {
        let ok = [constant, linear, quadratic].iter().all(|c| c.is_finite() && *c >= 0.0)
            && constant + linear + quadratic > 0.0;
        if !ok {
            return Err(LightError::Attenuation(constant, linear, quadratic));
        }
        Ok(Self {
            constant,
            linear,
            quadratic,
        })
    }
}

impl Default for Attenuation {
    fn default() -> Self {
        Self::NONE
    }
}

/// A spot cone on a point light (the classic model's spot direction, cut-off and exponent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spot {
    /// The cone axis in the light entity's local space (normalised on use).
    pub direction: DVec3,
    /// Half-angle of the cone, radians, in [0, π/2].
    pub cutoff: f64,
    /// Falloff exponent: intensity is `cos(angle)^exponent` inside the cone, in [0, 128].
    pub exponent: f64,
}

impl Spot {
    /// Checked spot parameters.
    pub fn new(direction: DVec3, cutoff: f64, exponent: f64) -> Result<Self, LightError> {
        if !direction.is_finite() || direction.length_squared() == 0.0 {
            return Err(LightError::Spot("direction must be finite and non-zero"));
        }
        if !(0.0..=std::f64::consts::FRAC_PI_2).contains(&cutoff) {
            return Err(LightError::Spot("cut-off must be in [0, π/2] radians"));
        }
        if !(0.0..=128.0).contains(&exponent) {
            return Err(LightError::Spot("exponent must be in [0, 128]"));
        }
        Ok(Self {
            direction,
            cutoff,
            exponent,
        })
    }
}

/// A light source. Its position is homogeneous and in the light entity's local space: w = 1 is a point light at
/// (x, y, z), w = 0 a directional light shining from direction (x, y, z) (the direction *towards* the light).
/// Under the entity's world transform and the camera's view it becomes an `EyeLight` (`p_eye = V · G · p`).
#[derive(Component, Debug, Clone, Copy, PartialEq)]
#[require(crate::Transform)]
pub struct Light {
    ambient: DVec4,
    diffuse: DVec4,
    specular: DVec4,
    position: DVec4,
    attenuation: Attenuation,
    spot: Option<Spot>,
    range: Option<f64>,
    enabled: bool,
}

impl Light {
    /// A white point light at the local origin, no attenuation.
    pub fn point() -> Self {
        Self {
            ambient: DVec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: DVec4::ONE,
            specular: DVec4::ONE,
            position: DVec4::new(0.0, 0.0, 0.0, 1.0),
            attenuation: Attenuation::NONE,
            spot: None,
            range: None,
            enabled: true,
        }
    }

    /// A white directional light shining from `towards_light` (local space).
    pub fn directional(towards_light: DVec3) -> Result<Self, LightError> {
        Self::point().with_position(towards_light.extend(0.0))
    }

    /// This light with new RGBA colours for its ambient, diffuse and specular terms (each finite, ≥ 0 and ≤ 10¹⁸).
    pub fn with_colours(self, ambient: DVec4, diffuse: DVec4, specular: DVec4) -> Result<Self, LightError> {
        for (name, c) in [("ambient", ambient), ("diffuse", diffuse), ("specular", specular)] {
            if !c.is_finite() {
                return Err(LightError::NonFinite(name));
            }
            if c.min_element() < 0.0 {
                return Err(LightError::NegativeColour(name));
            }
            if c.max_element() > crate::light_model::MAX_COLOUR_COMPONENT {
                return Err(LightError::ColourTooLarge(name));
            }
        }
        Ok(Self {
            ambient,
            diffuse,
            specular,
            ..self
        })
    }

    /// This light at a new homogeneous position (w = 1 point, w = 0 direction towards the light).
    pub fn with_position(self, position: DVec4) -> Result<Self, LightError> {
        if !position.is_finite() {
            return Err(LightError::NonFinite("position"));
        }
        if position.w != 0.0 && position.w != 1.0 {
            return Err(LightError::PositionW(position.w));
        }
        if position.w == 0.0 && position.truncate().length_squared() == 0.0 {
            return Err(LightError::ZeroDirection);
        }
        if position.w == 0.0 && self.spot.is_some() {
            return Err(LightError::Spot("a directional light cannot have a spot cone"));
        }
        Ok(Self { position, ..self })
    }

    /// This light with distance attenuation (used by point lights; ignored by directional ones).
    pub fn with_attenuation(self, attenuation: Attenuation) -> Self {
        Self { attenuation, ..self }
    }

    /// This point light with a range (finite, > 0) or none (the default): beyond it the light contributes
    /// nothing, and its attenuation is multiplied by the smooth window `clamp(1 − (d/range)⁴, 0, 1)²` that reaches
    /// 0 there (KHR_lights_punctual's recommended falloff). Ignored by directional lights.
    pub fn with_range(self, range: Option<f64>) -> Result<Self, LightError> {
        if let Some(r) = range
            && !(r.is_finite() && r > 0.0)
        {
            return Err(LightError::Range(r));
        }
        Ok(Self { range, ..self })
    }

    /// The range, if any.
    pub fn range(&self) -> Option<f64> {
        self.range
    }

    /// This point light restricted to a spot cone.
    pub fn with_spot(self, spot: Spot) -> Result<Self, LightError> {
        if self.is_directional() {
            return Err(LightError::Spot("a directional light cannot have a spot cone"));
        }
        Ok(Self {
            spot: Some(spot),
            ..self
        })
    }

    /// This light switched on (the default) or off. A switched-off light is left out of the eye-space lights, so
    /// it costs a frame nothing.
    pub fn with_enabled(self, enabled: bool) -> Self {
        Self { enabled, ..self }
    }

    /// True when the light is switched on.
    pub fn is_enabled(&self) -> bool {
        self.enabled
    }

    /// Ambient RGBA.
    pub fn ambient(&self) -> DVec4 {
        self.ambient
    }

    /// Diffuse RGBA.
    pub fn diffuse(&self) -> DVec4 {
        self.diffuse
    }

    /// Specular RGBA.
    pub fn specular(&self) -> DVec4 {
        self.specular
    }

    /// Homogeneous local-space position.
    pub fn position(&self) -> DVec4 {
        self.position
    }

    /// Distance attenuation.
    pub fn attenuation(&self) -> Attenuation {
        self.attenuation
    }

    /// The spot cone, if any.
    pub fn spot(&self) -> Option<Spot> {
        self.spot
    }

    /// True for w = 0.
    pub fn is_directional(&self) -> bool {
        self.position.w == 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constructors_reject_bad_values() {
        assert_eq!(
            Light::point().with_position(DVec4::new(0.0, 0.0, 0.0, 2.0)),
            Err(LightError::PositionW(2.0))
        );
        assert_eq!(Light::directional(DVec3::ZERO), Err(LightError::ZeroDirection));
        assert!(Attenuation::new(0.0, 0.0, 0.0).is_err());
        assert!(Attenuation::new(1.0, -0.1, 0.0).is_err());
        assert!(
            Light::point()
                .with_colours(DVec4::ZERO, DVec4::splat(f64::NAN), DVec4::ZERO)
                .is_err()
        );
        assert_eq!(
            Light::point().with_colours(DVec4::ZERO, DVec4::splat(1e19), DVec4::ZERO),
            Err(LightError::ColourTooLarge("diffuse"))
        );
        let spot = Spot::new(DVec3::NEG_Z, 0.3, 2.0).unwrap();
        assert!(Light::directional(DVec3::Z).unwrap().with_spot(spot).is_err());
        assert!(Spot::new(DVec3::Z, 2.0, 1.0).is_err());
    }
}

/// The scene's global ambient light (RGBA), multiplied by each material's ambient reflectance; OpenGL's default is
/// 0.2 grey.
#[derive(bevy_ecs::resource::Resource, Debug, Clone, Copy, PartialEq)]
pub struct GlobalAmbient(pub DVec4);

impl Default for GlobalAmbient {
    fn default() -> Self {
        Self(DVec4::new(0.2, 0.2, 0.2, 1.0))
    }
}
