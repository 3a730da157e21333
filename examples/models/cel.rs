//! A cel (toon) reflection model: the diffuse term quantised into bands and a hard-edged specular disc — written
//! as a user of glint would write one, with only `glint::prelude` and `glint::scene::reflection`.
//!
//! `Material::model_params`: x = the number of bands (rounded, at least 1; 0 means 4), y = the width of a band's
//! edge in n·l (0 means 0.04). The edges are smooth over that width, so the picture is the same on every GPU and in
//! f64 (a hard step would flip a pixel wholly between bands for a rounding difference).

use glint::prelude::*;
use glint::scene::reflection::{self, Reflected, ReflectionInput, ReflectionModel, smoothstep};

/// The cel model (registered as `Cel`).
#[derive(Debug, Clone, Copy, Default)]
pub struct Cel;

/// (bands, edge width) with the defaults for zero.
fn bands_and_edge(params: glam::DVec4) -> (f64, f64) {
    // floor(x + 0.5), not round(): WGSL rounds halves to even, Rust away from zero.
    let bands = if params.x == 0.0 {
        4.0
    } else {
        (params.x + 0.5).floor().max(1.0)
    };
    let edge = if params.y == 0.0 { 0.04 } else { params.y.abs() };
    // Edges no wider than a band, so that each band's step ends before the next begins.
    (bands, edge.min(0.5 / bands))
}

impl ReflectionModel for Cel {
    fn name(&self) -> &'static str {
        "Cel"
    }

    fn wgsl_function(&self) -> &'static str {
        "reflect_cel"
    }

    fn wgsl(&self) -> &'static str {
        include_str!("cel.wgsl")
    }

    fn reflect(&self, input: &ReflectionInput) -> Reflected {
        let (n, l, v) = (input.normal, input.to_light, input.to_viewer);
        let (light, material) = (&input.light, &input.material);
        let (bands, edge) = bands_and_edge(material.params);
        let diffuse = n.dot(l).max(0.0);
        // The band below, plus a smooth step up to the next one at the band's middle.
        let t = diffuse * bands;
        let band = t.floor();
        let level = (band + smoothstep(0.5 - edge * bands, 0.5 + edge * bands, t - band)) / bands;
        let specular = if n.dot(l) > 0.0 {
            let h = reflection::halfway(l, v);
            let lobe = reflection::safe_pow(n.dot(h).max(0.0), material.shininess);
            smoothstep(0.5 - edge, 0.5 + edge, lobe)
        } else {
            0.0
        };
        Reflected {
            primary: light.ambient * material.ambient + level * light.diffuse * material.diffuse,
            secondary: specular * light.specular * material.specular,
        }
    }

    /// The bands and the highlight's step are at most 1.
    fn max_gain(&self) -> Option<f64> {
        Some(1.0)
    }

    fn showcase_params(&self) -> glam::DVec4 {
        glam::DVec4::new(3.0, 0.04, 0.0, 0.0)
    }
}

/// Registers [`Cel`].
#[derive(Debug, Clone, Copy, Default)]
pub struct CelPlugin;

impl Plugin for CelPlugin {
    fn build(&self, _app: &mut App) {
        // The WGSL is known to compile (the tests register it); a failure is reported, never a panic.
        if let Err(e) = reflection::register(Cel) {
            eprintln!("the cel model was not registered: {e}");
        }
    }
}
