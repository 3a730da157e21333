//! KHR_lights_punctual → classic lights. The light sits at its node's origin and shines along the node's −Z.
//!
//! The mapping (documented in `docs/gltf.md`):
//! - **colour and intensity**: the classic light's diffuse and specular colours are the glTF `color` (linear RGB);
//!   its ambient is black (glTF lights have no ambient term).
//! - **directional** (`intensity` E in lux): diffuse = specular = color · E/π, the radiance a white Lambertian
//!   surface facing the light reflects (glTF's BRDF has the 1/π that the classic model's diffuse term lacks);
//!   position w = 0 with direction +Z (towards the light).
//! - **point and spot** (`intensity` I in candela): diffuse = specular = color, attenuation
//!   (a, b, c) = (1, 0, π/I): 1/(1 + π d²/I) is glTF's inverse-square law I/(π d²) wherever that is below 1, and
//!   stays bounded (at the colour) as d → 0 where the inverse-square law would blow up.
//! - **range**: the light's range (`Light::with_range`), with the specification's recommended smooth window
//!   clamp(1 − (d/range)⁴, 0, 1)² on top of the attenuation: nothing is lit beyond it.
//! - **spot cone**: cut-off = `outerConeAngle`; the exponent e makes cos(θ)^e fall to ½ halfway between the inner and
//!   outer cone angles, e = ln ½ / ln cos((inner + outer)/2), clamped to [0, 128]; a hard-edged cone
//!   (inner = outer) gets e = 0.
//! - an intensity of 0 gives black colours (the light adds nothing) and no attenuation.

use glam::{DVec3, DVec4};
use glint_scene::{Attenuation, Light, Spot};
use gltf::json::extensions::scene::khr_lights_punctual::{Light as LightJson, Type};
use gltf::json::validation::Checked;

/// Which KHR_lights_punctual type a light is (for inspection).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightKind {
    /// A directional light.
    Directional,
    /// A point light.
    Point,
    /// A spot light.
    Spot,
}

/// A file's light, converted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightDesc {
    /// The glTF type.
    pub kind: LightKind,
    /// The classic light.
    pub light: Light,
    /// The file's `range` (applied to point and spot lights).
    pub range: Option<f64>,
}

/// The spot exponent for a glTF cone (radians): cos^e is ½ halfway between the inner and outer angles.
pub fn spot_exponent(inner: f64, outer: f64) -> f64 {
    let mid = 0.5 * (inner + outer);
    if outer - inner <= 1e-6 || mid <= 0.0 {
        return 0.0;
    }
    (0.5f64.ln() / mid.cos().ln()).clamp(0.0, 128.0)
}

/// Converts light JSON; `Err` says why it cannot be used (it is then left out with a warning).
pub(crate) fn convert(json: &LightJson) -> Result<LightDesc, String> {
    let colour = DVec3::from_array(json.color.map(f64::from));
    let intensity = f64::from(json.intensity);
    if !(colour.is_finite() && colour.min_element() >= 0.0) {
        return Err(format!("color {colour} must be finite and non-negative"));
    }
    if !(intensity.is_finite() && intensity >= 0.0) {
        return Err(format!("intensity {intensity} must be finite and non-negative"));
    }
    let range = json.range.map(f64::from);
    if range.is_some_and(|r| !(r.is_finite() && r > 0.0)) {
        return Err(format!("range {range:?} must be positive"));
    }
    let kind = match json.type_ {
        Checked::Valid(Type::Directional) => LightKind::Directional,
        Checked::Valid(Type::Point) => LightKind::Point,
        Checked::Valid(Type::Spot) => LightKind::Spot,
        Checked::Invalid => return Err("invalid type".into()),
    };
    let e = |e: glint_scene::LightError| e.to_string();
    let black = DVec4::new(0.0, 0.0, 0.0, 1.0);
    let enabled = intensity > 0.0 && colour.max_element() > 0.0;
    let light = match kind {
        LightKind::Directional => {
            let c = (colour * intensity / std::f64::consts::PI).extend(1.0);
            Light::directional(DVec3::Z)
                .map_err(e)?
                .with_colours(black, c, c)
                .map_err(e)?
        }
        LightKind::Point | LightKind::Spot => {
            let c = if enabled { colour.extend(1.0) } else { black };
            let quadratic = if enabled { std::f64::consts::PI / intensity } else { 0.0 };
            let mut light = Light::point()
                .with_colours(black, c, c)
                .map_err(e)?
                .with_attenuation(Attenuation::new(1.0, 0.0, quadratic).map_err(e)?)
                .with_range(range)
                .map_err(e)?;
            if kind == LightKind::Spot {
                let spot = json.spot.as_ref().ok_or("type is spot but there is no spot object")?;
                let (inner, outer) = (f64::from(spot.inner_cone_angle), f64::from(spot.outer_cone_angle));
                if !(0.0 <= inner && inner < outer && outer <= std::f64::consts::FRAC_PI_2) {
                    return Err(format!(
                        "spot angles inner {inner} and outer {outer} must satisfy 0 ≤ inner < outer ≤ π/2"
                    ));
                }
                let cone = Spot::new(DVec3::NEG_Z, outer, spot_exponent(inner, outer)).map_err(e)?;
                light = light.with_spot(cone).map_err(e)?;
            }
            light
        }
    };
    Ok(LightDesc { kind, light, range })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_becomes_the_lights_range_and_a_bad_one_is_refused() {
        let json = |range: &str| -> LightJson {
            gltf::json::deserialize::from_str(&format!(r#"{{"type":"point","intensity":10{range}}}"#)).unwrap()
        };
        assert_eq!(convert(&json(r#","range":4"#)).unwrap().light.range(), Some(4.0));
        assert_eq!(convert(&json("")).unwrap().light.range(), None);
        assert!(convert(&json(r#","range":-1"#)).is_err());
    }

    #[test]
    fn spot_exponent_halves_the_intensity_midway_between_the_cones() {
        let (inner, outer) = (0.2, 0.6);
        let e = spot_exponent(inner, outer);
        assert!((0.4f64.cos().powf(e) - 0.5).abs() < 1e-12);
        assert_eq!(spot_exponent(0.5, 0.5), 0.0, "a hard edge");
        assert_eq!(spot_exponent(0.0, 1e-4), 128.0, "clamped");
    }
}
