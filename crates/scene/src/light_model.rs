//! The classic light model in f64: the one function that is the truth for every renderer.
//!
//! `shaders/light_model.inc.wgsl` computes the same equations term for term, in the same order; the tests in
//! `glint_render` and the workspace compare the two. All vectors are in eye space.
//!
//! For a surface point p with unit normal n, unit direction v towards the viewer and material m:
//!
//! ```text
//! colour = m.emission + G·m.ambient + Σ_i att_i · spot_i · reflected_i
//! alpha  = m.diffuse.a
//! ```
//!
//! where `reflected_i` is what the material's reflection model ([`crate::reflection`]) gives for light i (its
//! primary and secondary parts summed); the built-in models give the classic
//!
//! ```text
//! reflected = L.ambient·m.ambient + max(n·l, 0) · L.diffuse·m.diffuse + [n·l > 0] · s · L.specular·m.specular
//! Phong:        s = max(r·v, 0)^α,  r = 2(n·l)n − l
//! Blinn-Phong matched to Phong: the same with β = 2α·|l + v| (= 4α·cos(φ/2), φ the angle between l and v)
//! Blinn-Phong:  s = max(n·h, 0)^β,  h = (l + v)/|l + v|, or 0 where |l + v|² ≤ MIN_HALFWAY_LENGTH_SQUARED
//! ```
//!
//! and around every model:
//!
//! ```text
//! att   = 1 / max(a + b·d + c·d², MIN_ATTENUATION_DENOMINATOR)   for point lights, 1 for directional ones,
//!         times clamp(1 − (d/range)⁴, 0, 1)² for a point light with a range
//! spot  = max(−l·s_dir, 0)^exponent inside the cone (−l·s_dir ≥ cos cut-off), 0 outside, 1 without a cone
//! ```
//!
//! Defined results for the hard cases (so that no NaN or inf ever reaches a pixel): a zero vector normalises to
//! zero; `x^0 = 1` for every x (shininess 0 gives specular 1 wherever n·l > 0) and `x^e = 0` for x ≤ 0, e > 0;
//! l + v ≈ 0 (|l + v|² ≤ `MIN_HALFWAY_LENGTH_SQUARED`: the light straight behind the point as the viewer sees it,
//! lit only through a shading normal that faces away from the viewer) gives h = 0, where rounding would otherwise
//! give h an arbitrary direction (differently in f32 and f64); the attenuation denominator is clamped below at `MIN_ATTENUATION_DENOMINATOR`.

use glam::{DAffine3, DVec3, DVec4};

use crate::reflection::{LightTerms, MaterialTerms, ReflectionInput};
use crate::{Attenuation, Light, Material};

/// The smallest attenuation denominator used: a light exactly on a surface with attenuation (0, 0, 1) gives a
/// finite factor of 10⁶, not infinity.
pub const MIN_ATTENUATION_DENOMINATOR: f64 = 1e-6;

/// The largest colour component a light or material accepts. The GPU evaluates the light model in f32: with every
/// component at most 10¹⁸, a product of two colours stays below 10³⁶ < f32::MAX, so no term overflows to infinity
/// and no `0 · ∞` (a spot cone's outside, a zero diffuse factor) makes a NaN.
pub const MAX_COLOUR_COMPONENT: f64 = 1e18;

/// |l + v|² at or below which the Blinn-Phong halfway vector is zero: within 10⁻⁴ rad of l = −v, where the
/// direction of l + v is rounding noise. Far above the rounding of two unit f32 vectors (|l + v|² ~ 10⁻¹³).
pub const MIN_HALFWAY_LENGTH_SQUARED: f64 = 1e-8;

/// A spot cone in eye space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EyeSpot {
    /// Unit cone axis, eye space.
    pub direction: DVec3,
    /// Cosine of the cut-off half-angle.
    pub cos_cutoff: f64,
    /// Falloff exponent.
    pub exponent: f64,
}

/// A light in eye space, as the light model consumes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EyeLight {
    /// Ambient RGBA.
    pub ambient: DVec4,
    /// Diffuse RGBA.
    pub diffuse: DVec4,
    /// Specular RGBA.
    pub specular: DVec4,
    /// Eye-space homogeneous position: w = 1 a point, w = 0 a unit direction towards the light.
    pub position: DVec4,
    /// Distance attenuation (point lights only).
    pub attenuation: Attenuation,
    /// Spot cone, if any.
    pub spot: Option<EyeSpot>,
    /// Range (point lights only), if any.
    pub range: Option<f64>,
}

impl EyeLight {
    /// The light under `eye_from_local` = V·G_light: points by the full affine map, directions and spot axes by
    /// its linear part and re-normalised, w kept. A direction that a singular matrix maps to zero stays zero (the
    /// light then contributes only where l = 0 would: nothing but its ambient term).
    pub fn new(light: &Light, eye_from_local: &DAffine3) -> Self {
        let p = light.position();
        let position = if light.is_directional() {
            eye_from_local
                .transform_vector3(p.truncate())
                .normalize_or_zero()
                .extend(0.0)
        } else {
            eye_from_local.transform_point3(p.truncate()).extend(1.0)
        };
        let spot = light.spot().map(|s| EyeSpot {
            direction: eye_from_local.transform_vector3(s.direction).normalize_or_zero(),
            cos_cutoff: s.cutoff.cos(),
            exponent: s.exponent,
        });
        Self {
            ambient: light.ambient(),
            diffuse: light.diffuse(),
            specular: light.specular(),
            position,
            attenuation: light.attenuation(),
            spot,
            range: light.range(),
        }
    }
}

/// Where the light model is evaluated: eye-space position, normal and view direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// Eye-space position.
    pub position: DVec3,
    /// Surface normal (normalised here; zero stays zero).
    pub normal: DVec3,
    /// Direction towards the viewer (normalised here): −position for a local viewer.
    pub view: DVec3,
}

impl SurfacePoint {
    /// A point seen by a local viewer at the eye-space origin: v = −p/|p|.
    pub fn local_viewer(position: DVec3, normal: DVec3) -> Self {
        Self {
            position,
            normal,
            view: -position,
        }
    }
}

/// `x^e` with the light model's conventions: 1 for e = 0, 0 for x ≤ 0 and e > 0.
pub fn safe_pow(x: f64, e: f64) -> f64 {
    if e == 0.0 {
        1.0
    } else if x <= 0.0 {
        0.0
    } else {
        x.powf(e)
    }
}

/// The unit vector along `v`, or zero where `v` is zero or not finite.
pub fn safe_normalize(v: DVec3) -> DVec3 {
    v.normalize_or_zero()
}

/// The Blinn-Phong halfway vector (l + v)/|l + v| of unit l and v, or zero where |l + v|² ≤
/// [`MIN_HALFWAY_LENGTH_SQUARED`].
pub fn halfway(l: DVec3, v: DVec3) -> DVec3 {
    let s = l + v;
    let length_squared = s.length_squared();
    if length_squared > MIN_HALFWAY_LENGTH_SQUARED {
        s / length_squared.sqrt()
    } else {
        DVec3::ZERO
    }
}

/// The Blinn-Phong exponent whose highlight matches Phong's `(r·v)^alpha`: β = 4α·cos(φ/2) = 2α·|l + v|, φ the
/// angle between l and v. Near the highlight r·v = cos(2θ·cos(φ/2)) to second order, θ the angle between n and h,
/// so (r·v)^α ≈ exp(−2α cos²(φ/2) θ²) and (n·h)^β ≈ exp(−β θ²/2): the two agree when β = 4α cos²(φ/2) in the
/// plane of incidence; the best least-squares fit over the whole lobe is β = 4α cos(φ/2) (measured in
/// `matched_exponent_fits_the_phong_lobe_better_than_four_alpha`).
pub fn matched_exponent(alpha: f64, l: DVec3, v: DVec3) -> f64 {
    2.0 * alpha * (l + v).length()
}

/// The light model's result split the way a texture modulates it (OpenGL's `GL_SEPARATE_SPECULAR_COLOR`): the
/// primary part, which a vertex colour and a base-colour texture multiply, and the secondary part, which they do
/// not. Linear, not clamped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LitColour {
    /// Global ambient + every light's ambient and diffuse terms (+ emission for a material with tinted emission).
    pub primary: DVec3,
    /// Every light's specular term (+ emission, unless the material's emission is tinted).
    pub secondary: DVec3,
    /// The material's alpha.
    pub alpha: f64,
}

impl LitColour {
    /// The colour under a tint (a vertex colour times a texture sample, RGBA; `DVec4::ONE` for none):
    /// `tint.rgb · primary + secondary`, alpha `tint.a · alpha`.
    pub fn tinted(&self, tint: DVec4) -> DVec4 {
        (tint.truncate() * self.primary + self.secondary).extend(tint.w * self.alpha)
    }

    /// The untinted colour: `primary + secondary`, the material's alpha.
    pub fn combined(&self) -> DVec4 {
        (self.primary + self.secondary).extend(self.alpha)
    }
}

/// Emission + ambient + diffuse + specular at `point` for `material` under `lights` and the scene's global ambient term.
/// Returns linear RGBA, not clamped; alpha is the material's diffuse alpha.
pub fn shade(point: &SurfacePoint, material: &Material, lights: &[EyeLight], global_ambient: DVec4) -> DVec4 {
    shade_parts(point, material, lights, global_ambient).combined()
}

/// [`shade`] split into the part a tint modulates and the part it does not ([`LitColour`]).
pub fn shade_parts(point: &SurfacePoint, material: &Material, lights: &[EyeLight], global_ambient: DVec4) -> LitColour {
    let n = safe_normalize(point.normal);
    let v = safe_normalize(point.view);
    let emission = material.emission().truncate();
    let ambient = global_ambient.truncate() * material.ambient().truncate();
    let (mut primary, mut secondary) = if material.tinted_emission() {
        (emission + ambient, DVec3::ZERO)
    } else {
        (ambient, emission)
    };
    for light in lights {
        let (ambient_diffuse, specular) = light_contribution(point.position, n, v, material, light);
        primary += ambient_diffuse;
        secondary += specular;
    }
    LitColour {
        primary,
        secondary,
        alpha: material.alpha(),
    }
}

/// The range window `clamp(1 − (d/range)⁴, 0, 1)²`: 1 at the light, 0 from `range` on.
pub fn range_window(d: f64, range: f64) -> f64 {
    let ratio = d / range;
    let w = (1.0 - ratio * ratio * ratio * ratio).clamp(0.0, 1.0);
    w * w
}

/// One light's terms of [`shade`], (ambient + diffuse, specular): n and v already unit (or zero).
fn light_contribution(p: DVec3, n: DVec3, v: DVec3, m: &Material, light: &EyeLight) -> (DVec3, DVec3) {
    let (l, attenuation) = if light.position.w == 0.0 {
        (safe_normalize(light.position.truncate()), 1.0)
    } else {
        let to_light = light.position.truncate() - p;
        let d = to_light.length();
        let a = light.attenuation;
        let denominator = a.constant + a.linear * d + a.quadratic * d * d;
        let window = light.range.map_or(1.0, |r| range_window(d, r));
        (
            safe_normalize(to_light),
            window / denominator.max(MIN_ATTENUATION_DENOMINATOR),
        )
    };
    let spot = match light.spot {
        None => 1.0,
        Some(s) => {
            let cos_angle = -l.dot(s.direction);
            if cos_angle < s.cos_cutoff {
                0.0
            } else {
                safe_pow(cos_angle, s.exponent)
            }
        }
    };
    let input = ReflectionInput {
        normal: n,
        to_light: l,
        to_viewer: v,
        light: LightTerms {
            ambient: light.ambient.truncate(),
            diffuse: light.diffuse.truncate(),
            specular: light.specular.truncate(),
        },
        material: MaterialTerms {
            ambient: m.ambient().truncate(),
            diffuse: m.diffuse().truncate(),
            specular: m.specular().truncate(),
            shininess: m.shininess(),
            params: m.model_params(),
        },
    };
    let reflected = m.specular_model().model().reflect(&input);
    let factor = attenuation * spot;
    (factor * reflected.primary, factor * reflected.secondary)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SpecularModel;

    fn shiny(model: SpecularModel, shininess: f64) -> Material {
        Material::new(
            DVec4::new(0.1, 0.1, 0.1, 1.0),
            DVec4::new(0.5, 0.5, 0.5, 1.0),
            DVec4::ONE,
            shininess,
            model,
        )
        .unwrap()
    }

    fn eye_light(position: DVec4) -> EyeLight {
        let light = Light::point().with_position(position).unwrap();
        EyeLight::new(&light, &DAffine3::IDENTITY)
    }

    #[test]
    fn head_on_light_gives_ambient_plus_diffuse_plus_full_specular() {
        let p = SurfacePoint::local_viewer(DVec3::new(0.0, 0.0, -5.0), DVec3::Z);
        let lights = [eye_light(DVec4::new(0.0, 0.0, 0.0, 1.0))];
        for model in [SpecularModel::Phong, SpecularModel::BlinnPhong] {
            let c = shade(&p, &shiny(model, 20.0), &lights, DVec4::new(0.2, 0.2, 0.2, 1.0));
            // 0.2·0.1 global + 0·0.1 light ambient + 1·0.5 diffuse + 1 specular
            assert!((c.x - (0.02 + 0.5 + 1.0)).abs() < 1e-12, "{model:?}: {c}");
            assert_eq!(c.w, 1.0);
        }
    }

    #[test]
    fn specular_is_zero_where_the_light_is_behind_the_surface() {
        // Viewer in front, light behind: n·l < 0, so only ambient remains even though r·v could be positive.
        let p = SurfacePoint {
            position: DVec3::ZERO,
            normal: DVec3::Z,
            view: DVec3::Z,
        };
        let lights = [eye_light(DVec4::new(0.0, 0.0, -1.0, 0.0))];
        for model in [SpecularModel::Phong, SpecularModel::BlinnPhong] {
            let c = shade(&p, &shiny(model, 0.0), &lights, DVec4::ZERO);
            assert_eq!(c.truncate(), DVec3::ZERO, "{model:?}");
        }
    }

    #[test]
    fn shininess_zero_gives_unit_specular_where_lit() {
        let p = SurfacePoint {
            position: DVec3::ZERO,
            normal: DVec3::Z,
            view: DVec3::X,
        };
        let lights = [eye_light(DVec4::new(0.0, 1.0, 1.0, 0.0))];
        let c = shade(&p, &shiny(SpecularModel::Phong, 0.0), &lights, DVec4::ZERO);
        let diffuse = 0.5 * std::f64::consts::FRAC_1_SQRT_2;
        assert!((c.x - (diffuse + 1.0)).abs() < 1e-12);
    }

    #[test]
    fn light_opposite_the_viewer_gives_a_finite_result() {
        // l = −v: the halfway vector is degenerate and defined as zero.
        let p = SurfacePoint {
            position: DVec3::ZERO,
            normal: DVec3::new(0.0, 1.0, 1.0),
            view: DVec3::Z,
        };
        let lights = [eye_light(DVec4::new(0.0, 0.0, -1.0, 0.0))];
        for shininess in [0.0, 1.0, 1e4] {
            let c = shade(&p, &shiny(SpecularModel::BlinnPhong, shininess), &lights, DVec4::ZERO);
            assert!(c.is_finite());
        }
    }

    #[test]
    fn halfway_vector_is_zero_near_l_equal_minus_v_and_unit_elsewhere() {
        let v = DVec3::new(0.0, 0.6, 0.8);
        let almost_opposite = (-v + DVec3::new(1e-9, 0.0, 0.0)).normalize();
        assert_eq!(halfway(almost_opposite, v), DVec3::ZERO);
        assert_eq!(halfway(-v, v), DVec3::ZERO);
        let h = halfway(DVec3::Z, v);
        assert!((h.length() - 1.0).abs() < 1e-15 && (h - (DVec3::Z + v).normalize()).length() < 1e-15);
    }

    #[test]
    fn light_on_the_surface_with_quadratic_attenuation_is_finite() {
        let light = Light::point().with_attenuation(Attenuation::new(0.0, 0.0, 1.0).unwrap());
        let lights = [EyeLight::new(&light, &DAffine3::IDENTITY)];
        let p = SurfacePoint {
            position: DVec3::ZERO,
            normal: DVec3::Z,
            view: DVec3::Z,
        };
        let c = shade(&p, &shiny(SpecularModel::Phong, 10.0), &lights, DVec4::ZERO);
        assert!(c.is_finite());
    }

    #[test]
    fn attenuation_follows_the_quadratic_law() {
        let light = Light::point().with_attenuation(Attenuation::new(1.0, 0.5, 0.25).unwrap());
        let lights = [EyeLight::new(&light, &DAffine3::IDENTITY)];
        let m = Material::new(DVec4::ZERO, DVec4::ONE, DVec4::ZERO, 1.0, SpecularModel::Phong).unwrap();
        let p = SurfacePoint {
            position: DVec3::new(0.0, 0.0, -2.0),
            normal: DVec3::Z,
            view: DVec3::Z,
        };
        let c = shade(&p, &m, &lights, DVec4::ZERO);
        assert!((c.x - 1.0 / (1.0 + 1.0 + 1.0)).abs() < 1e-12);
    }

    #[test]
    fn range_fades_the_light_smoothly_to_zero_at_its_end() {
        let light = Light::point().with_range(Some(4.0)).unwrap();
        assert!(Light::point().with_range(Some(0.0)).is_err());
        assert!(Light::point().with_range(Some(f64::NAN)).is_err());
        let lights = [EyeLight::new(&light, &DAffine3::IDENTITY)];
        let m = Material::new(DVec4::ZERO, DVec4::ONE, DVec4::ZERO, 1.0, SpecularModel::Phong).unwrap();
        let at = |z: f64| {
            let p = SurfacePoint {
                position: DVec3::new(0.0, 0.0, -z),
                normal: DVec3::Z,
                view: DVec3::Z,
            };
            shade(&p, &m, &lights, DVec4::ZERO).x
        };
        assert!((at(2.0) - (1.0 - 1.0 / 16.0f64).powi(2)).abs() < 1e-12);
        assert_eq!(at(4.0), 0.0);
        assert_eq!(at(5.0), 0.0);
        assert!(at(1.0) > at(2.0) && at(2.0) > at(3.0) && at(3.0) > 0.0);
    }

    #[test]
    fn spot_cone_cuts_off_outside_its_angle() {
        let spot = crate::Spot::new(DVec3::NEG_Z, 0.5, 0.0).unwrap();
        let light = Light::point().with_spot(spot).unwrap();
        let lights = [EyeLight::new(&light, &DAffine3::IDENTITY)];
        let m = Material::new(DVec4::ZERO, DVec4::ONE, DVec4::ZERO, 1.0, SpecularModel::Phong).unwrap();
        let inside = SurfacePoint {
            position: DVec3::new(0.4, 0.0, -1.0),
            normal: DVec3::Z,
            view: DVec3::Z,
        };
        let outside = SurfacePoint {
            position: DVec3::new(0.6, 0.0, -1.0),
            normal: DVec3::Z,
            view: DVec3::Z,
        };
        assert!(shade(&inside, &m, &lights, DVec4::ZERO).x > 0.0); // atan(0.4) = 0.38 < 0.5
        assert_eq!(shade(&outside, &m, &lights, DVec4::ZERO).x, 0.0); // atan(0.6) = 0.54 > 0.5
    }

    #[test]
    fn eye_light_keeps_w_and_renormalises_directions() {
        let light = Light::directional(DVec3::new(0.0, 3.0, 0.0)).unwrap();
        let m = DAffine3::from_scale(DVec3::splat(5.0));
        let e = EyeLight::new(&light, &m);
        assert_eq!(e.position, DVec4::new(0.0, 1.0, 0.0, 0.0));
        let p = EyeLight::new(&Light::point(), &DAffine3::from_translation(DVec3::new(1.0, 2.0, 3.0)));
        assert_eq!(p.position, DVec4::new(1.0, 2.0, 3.0, 1.0));
    }

    /// Least-squares difference between the Phong lobe `(r·v)^α` and a Blinn-Phong lobe `(n·h)^β(l, v)` over the
    /// normals around h (solid-angle weighted), relative to the Phong lobe's energy.
    fn lobe_difference(alpha: f64, phi: f64, beta: impl Fn(DVec3, DVec3) -> f64) -> f64 {
        let v = DVec3::Z;
        let l = DVec3::new(phi.sin(), 0.0, phi.cos());
        let h = (l + v).normalize();
        let (a, b) = (h.cross(DVec3::Y).normalize(), h.cross(h.cross(DVec3::Y)).normalize());
        let (mut diff, mut energy) = (0.0, 0.0);
        for i in 0..200 {
            let theta = 0.5 * f64::from(i) / 200.0;
            for j in 0..120 {
                let psi = std::f64::consts::TAU * f64::from(j) / 120.0;
                let n = theta.cos() * h + theta.sin() * (psi.cos() * a + psi.sin() * b);
                if n.dot(l) <= 0.0 {
                    continue;
                }
                let phong = safe_pow((2.0 * n.dot(l) * n - l).dot(v).max(0.0), alpha);
                let blinn = safe_pow(n.dot(h).max(0.0), beta(l, v));
                diff += theta.sin() * (phong - blinn).powi(2);
                energy += theta.sin() * phong * phong;
            }
        }
        (diff / energy).sqrt()
    }

    #[test]
    fn matched_exponent_fits_the_phong_lobe_better_than_four_alpha() {
        println!("relative RMS difference to the Phong lobe: α, φ, β = 4α, β = 2α|l+v|");
        for alpha in [10.0, 50.0, 200.0] {
            for degrees in [0.0, 30.0, 60.0, 80.0] {
                let phi = f64::to_radians(degrees);
                let fixed = lobe_difference(alpha, phi, |_, _| 4.0 * alpha);
                let matched = lobe_difference(alpha, phi, |l, v| matched_exponent(alpha, l, v));
                println!("{alpha:>5} {degrees:>4}°  {fixed:.3}  {matched:.3}");
                if degrees >= 60.0 || (alpha >= 50.0 && degrees > 0.0) {
                    assert!(
                        matched < fixed,
                        "α {alpha}, φ {degrees}°: matched {matched} vs 4α {fixed}"
                    );
                }
                assert!(
                    matched < 0.15,
                    "α {alpha}, φ {degrees}°: the matched lobe stays close ({matched})"
                );
            }
        }
        // At normal incidence the matched exponent is exactly the classic 4α.
        assert_eq!(matched_exponent(10.0, DVec3::Z, DVec3::Z), 40.0);
    }
}
