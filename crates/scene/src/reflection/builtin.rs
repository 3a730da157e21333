//! The built-in models — Phong, Blinn-Phong and Blinn-Phong matched to a Phong shininess — registered at ids 0,
//! 1 and 2 like any user model. Their WGSL is `shaders/models/*.wgsl`.

use glam::DVec3;

use super::{LightTerms, MaterialTerms, Reflected, ReflectionInput, ReflectionModel};
use crate::light_model::{halfway, matched_exponent, safe_pow};

/// The classic ambient and diffuse terms, `L.ambient·m.ambient + max(n·l, 0)·L.diffuse·m.diffuse` (WGSL:
/// `classic_primary`).
pub fn classic_primary(n: DVec3, l: DVec3, light: &LightTerms, material: &MaterialTerms) -> DVec3 {
    let diffuse = n.dot(l).max(0.0);
    light.ambient * material.ambient + diffuse * light.diffuse * material.diffuse
}

/// WGSL's `smoothstep(low, high, x)`: 0 below `low`, 1 above `high`, `t²(3 − 2t)` between.
pub fn smoothstep(low: f64, high: f64, x: f64) -> f64 {
    let t = ((x - low) / (high - low)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

fn with_specular(input: &ReflectionInput, specular: f64) -> Reflected {
    let ReflectionInput {
        normal,
        to_light,
        light,
        material,
        ..
    } = input;
    Reflected {
        primary: classic_primary(*normal, *to_light, light, material),
        secondary: specular * light.specular * material.specular,
    }
}

/// Phong: specular `max(r·v, 0)^shininess`, r = 2(n·l)n − l the reflection of l about n.
#[derive(Debug, Clone, Copy, Default)]
pub struct Phong;

impl ReflectionModel for Phong {
    fn name(&self) -> &'static str {
        "Phong"
    }
    fn wgsl_function(&self) -> &'static str {
        "reflect_phong"
    }
    fn wgsl(&self) -> &'static str {
        include_str!("../../../../shaders/models/phong.wgsl")
    }
    fn max_gain(&self) -> Option<f64> {
        Some(1.0)
    }
    fn reflect(&self, input: &ReflectionInput) -> Reflected {
        let (n, l) = (input.normal, input.to_light);
        let n_dot_l = n.dot(l);
        let specular = if n_dot_l > 0.0 {
            let r = 2.0 * n_dot_l * n - l;
            safe_pow(r.dot(input.to_viewer).max(0.0), input.material.shininess)
        } else {
            0.0
        };
        with_specular(input, specular)
    }
}

/// Blinn-Phong: specular `max(n·h, 0)^shininess`, h = (l + v)/|l + v| the halfway vector.
#[derive(Debug, Clone, Copy, Default)]
pub struct BlinnPhong;

impl ReflectionModel for BlinnPhong {
    fn name(&self) -> &'static str {
        "BlinnPhong"
    }
    fn wgsl_function(&self) -> &'static str {
        "reflect_blinn_phong"
    }
    fn wgsl(&self) -> &'static str {
        include_str!("../../../../shaders/models/blinn_phong.wgsl")
    }
    fn max_gain(&self) -> Option<f64> {
        Some(1.0)
    }
    fn reflect(&self, input: &ReflectionInput) -> Reflected {
        let specular = if input.normal.dot(input.to_light) > 0.0 {
            let h = halfway(input.to_light, input.to_viewer);
            safe_pow(input.normal.dot(h).max(0.0), input.material.shininess)
        } else {
            0.0
        };
        with_specular(input, specular)
    }
}

/// Blinn-Phong with its exponent matched to a Phong shininess α, so that the highlight has Phong's size:
/// `max(n·h, 0)^β` with β = 2α·|l + v| = 4α·cos(φ/2), φ the angle between l and v
/// ([`matched_exponent`](crate::light_model::matched_exponent)).
#[derive(Debug, Clone, Copy, Default)]
pub struct BlinnPhongMatched;

impl ReflectionModel for BlinnPhongMatched {
    fn name(&self) -> &'static str {
        "BlinnPhongMatched"
    }
    fn wgsl_function(&self) -> &'static str {
        "reflect_blinn_phong_matched"
    }
    fn wgsl(&self) -> &'static str {
        include_str!("../../../../shaders/models/blinn_phong_matched.wgsl")
    }
    fn max_gain(&self) -> Option<f64> {
        Some(1.0)
    }
    fn reflect(&self, input: &ReflectionInput) -> Reflected {
        let (l, v) = (input.to_light, input.to_viewer);
        let specular = if input.normal.dot(l) > 0.0 {
            let h = halfway(l, v);
            safe_pow(
                input.normal.dot(h).max(0.0),
                matched_exponent(input.material.shininess, l, v),
            )
        } else {
            0.0
        };
        with_specular(input, specular)
    }
}
