//! Which kinds of light a frame has, so that the lighting code carries only their branches.
//!
//! `light_model.inc.wgsl` lights one light at a time through branches on the light: directional or point, a
//! range window or none, a spot cone or none. gallivm (lavapipe) cannot prove a branch on a light uniform across
//! the fragments or vertices it shades together, so it runs both sides of each, masked: every light paid for the
//! spot cone's `pow`, the range window and the directional case, used or not. The draw and cache-pass shaders are
//! therefore composed for the frame's [`LightKinds`] (the `#if` defines of [`LightKinds::defines`]), as they are for
//! a variant's features. A frame whose lights are all point lights without range or cone lights each with straight
//! code; a scene that adds a spot light gets pipelines with the cone, compiled once on first use.
//!
//! The arithmetic each kept branch does is unchanged, so the colours are the same bit for bit.
//!
//! Measured on lavapipe (the sphere grid's point lights, three alternating rounds, lowest frame): 1,000 spheres in
//! Phong at 1280×720 took 0.88× the frame with every branch under 8 lights and 0.85× under 64; 10,000 rotating
//! Gouraud spheres under 64 lights at 64×64, lit by the cache pass, 0.79×. `report/sphere_grid.md` has the rounds.

use crate::gpu_types::LightData;

/// The kinds of light among a frame's lights, as the shaders test them (`LightData`'s fields). The default is no
/// kind: a frame without lights.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LightKinds {
    /// A light at infinity (`position.w == 0`).
    pub directional: bool,
    /// A light at a point (`position.w != 0`).
    pub point: bool,
    /// A point light with a range (`attenuation.w > 0`), lit through the range window.
    pub ranged: bool,
    /// A light with a spot cone (`spot_params.y != 0`).
    pub spot: bool,
}

impl LightKinds {
    /// Every kind: the shaders with every branch, right for any lights.
    pub const ALL: Self = Self {
        directional: true,
        point: true,
        ranged: true,
        spot: true,
    };

    /// The kinds among `lights`. No lights: no kind (the light loop never runs).
    pub fn of(lights: &[LightData]) -> Self {
        let mut kinds = Self::default();
        for light in lights {
            let point = light.position[3] != 0.0;
            kinds.directional |= !point;
            kinds.point |= point;
            kinds.ranged |= point && light.attenuation[3] > 0.0;
            kinds.spot |= light.spot_params[1] != 0.0;
        }
        kinds
    }

    /// The shader defines (`shader::compose_variant`) of these kinds.
    pub fn defines(&self) -> impl Iterator<Item = &'static str> {
        [
            (self.directional, "DIRECTIONAL_LIGHTS"),
            (self.point, "POINT_LIGHTS"),
            (self.ranged, "RANGED_LIGHTS"),
            (self.spot, "SPOT_LIGHTS"),
        ]
        .into_iter()
        .filter_map(|(on, name)| on.then_some(name))
    }

    /// Every combination of kinds, for the tests that compose each.
    #[cfg(test)]
    pub(crate) fn every() -> impl Iterator<Item = Self> {
        (0..16u32).map(|bits| Self {
            directional: bits & 1 != 0,
            point: bits & 2 != 0,
            ranged: bits & 4 != 0,
            spot: bits & 8 != 0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec3, DVec4};
    use glint_scene::light_model::EyeSpot;
    use glint_scene::{Attenuation, EyeLight};

    fn light(position: DVec4) -> EyeLight {
        EyeLight {
            ambient: DVec4::ZERO,
            diffuse: DVec4::ONE,
            specular: DVec4::ONE,
            position,
            attenuation: Attenuation::default(),
            spot: None,
            range: None,
        }
    }

    fn defines(lights: &[EyeLight]) -> Vec<&'static str> {
        let data: Vec<LightData> = lights.iter().map(LightData::from).collect();
        LightKinds::of(&data).defines().collect()
    }

    #[test]
    fn kinds_follow_the_lights_records() {
        let point = light(DVec4::new(1.0, 2.0, 3.0, 1.0));
        let sun = light(DVec4::new(0.0, 0.0, 1.0, 0.0));
        assert!(defines(&[]).is_empty());
        assert_eq!(defines(&[point]), ["POINT_LIGHTS"]);
        assert_eq!(defines(&[sun]), ["DIRECTIONAL_LIGHTS"]);
        assert_eq!(defines(&[point, sun]), ["DIRECTIONAL_LIGHTS", "POINT_LIGHTS"]);
        let ranged = EyeLight {
            range: Some(5.0),
            ..point
        };
        let spot = EyeLight {
            spot: Some(EyeSpot {
                direction: DVec3::NEG_Z,
                cos_cutoff: 0.5,
                exponent: 2.0,
            }),
            ..sun
        };
        assert_eq!(defines(&[ranged]), ["POINT_LIGHTS", "RANGED_LIGHTS"]);
        assert_eq!(
            defines(&[spot, point]),
            ["DIRECTIONAL_LIGHTS", "POINT_LIGHTS", "SPOT_LIGHTS"]
        );
        assert_eq!(LightKinds::ALL.defines().count(), 4);
        assert_eq!(LightKinds::every().collect::<std::collections::HashSet<_>>().len(), 16);
    }
}
