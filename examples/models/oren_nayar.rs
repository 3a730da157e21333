//! Oren–Nayar diffuse reflection (rough surfaces: the qualitative model of Oren and Nayar, 1994) with a
//! Blinn-Phong specular term — written as a user of glint would write a model, with only `glint::prelude` and
//! `glint::scene::reflection`.
//!
//! `Material::model_params.x` is the roughness σ (radians, the standard deviation of the facets' slope; 0 gives
//! Lambert's law). With θi, θr the angles of l and v from n, α = max(θi, θr), β = min(θi, θr) and φ the angle
//! between l and v projected on the tangent plane:
//!
//! ```text
//! diffuse = max(n·l, 0) · (A + B · max(cos φ, 0) · sin α · tan β)
//! A = 1 − σ²/(2(σ² + 0.33)),   B = 0.45 σ²/(σ² + 0.09)
//! ```
//!
//! computed from cosines alone (sin α = √(1 − cos²α), tan β = √(1 − cos²β)/cos β), with no inverse cosine, so f32
//! and f64 agree near the normal where acos is ill-conditioned.

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::reflection::{self, Reflected, ReflectionInput, ReflectionModel};

/// The Oren–Nayar model (registered as `OrenNayar`).
#[derive(Debug, Clone, Copy, Default)]
pub struct OrenNayar;

/// The Oren–Nayar factor multiplying `max(n·l, 0)`, for unit n, l, v and roughness `sigma`.
pub fn oren_nayar_factor(n: DVec3, l: DVec3, v: DVec3, sigma: f64) -> f64 {
    let s2 = sigma * sigma;
    let a = 1.0 - 0.5 * s2 / (s2 + 0.33);
    let b = 0.45 * s2 / (s2 + 0.09);
    let cos_i = n.dot(l).clamp(0.0, 1.0);
    let cos_r = n.dot(v).clamp(0.0, 1.0);
    let cos_phi = reflection::safe_normalize(l - n * n.dot(l)).dot(reflection::safe_normalize(v - n * n.dot(v)));
    // α is the larger angle (the smaller cosine), β the smaller.
    let cos_alpha = cos_i.min(cos_r);
    let cos_beta = cos_i.max(cos_r);
    let sin_alpha = (1.0 - cos_alpha * cos_alpha).max(0.0).sqrt();
    let tan_beta = if cos_beta > 0.0 {
        (1.0 - cos_beta * cos_beta).max(0.0).sqrt() / cos_beta
    } else {
        0.0
    };
    a + b * cos_phi.max(0.0) * sin_alpha * tan_beta
}

impl ReflectionModel for OrenNayar {
    fn name(&self) -> &'static str {
        "OrenNayar"
    }

    fn wgsl_function(&self) -> &'static str {
        "reflect_oren_nayar"
    }

    fn wgsl(&self) -> &'static str {
        include_str!("oren_nayar.wgsl")
    }

    fn reflect(&self, input: &ReflectionInput) -> Reflected {
        let (n, l, v) = (input.normal, input.to_light, input.to_viewer);
        let (light, material) = (&input.light, &input.material);
        let n_dot_l = n.dot(l);
        let diffuse = n_dot_l.max(0.0) * oren_nayar_factor(n, l, v, material.params.x);
        let specular = if n_dot_l > 0.0 {
            let h = reflection::halfway(l, v);
            reflection::safe_pow(n.dot(h).max(0.0), material.shininess)
        } else {
            0.0
        };
        Reflected {
            primary: light.ambient * material.ambient + diffuse * light.diffuse * material.diffuse,
            secondary: specular * light.specular * material.specular,
        }
    }

    /// n·l·(A + B·cos φ·sin α·tan β) ≤ A + B ≤ 1.45, since n·l ≤ cos β makes n·l·tan β ≤ sin β ≤ 1.
    fn max_gain(&self) -> Option<f64> {
        Some(1.45)
    }

    fn showcase_params(&self) -> DVec4 {
        DVec4::new(0.5, 0.0, 0.0, 0.0)
    }
}

/// Registers [`OrenNayar`].
#[derive(Debug, Clone, Copy, Default)]
pub struct OrenNayarPlugin;

impl Plugin for OrenNayarPlugin {
    fn build(&self, _app: &mut App) {
        // The WGSL is known to compile (the tests register it); a failure is reported, never a panic.
        if let Err(e) = reflection::register(OrenNayar) {
            eprintln!("the Oren–Nayar model was not registered: {e}");
        }
    }
}
