//! The error laws of error-bounded detail: the largest per-pixel error, in 1/255 steps, of an analytic primitive
//! drawn at a tessellation, by `glint report`'s metric (per pixel the largest RGB difference against the exact
//! reference, over the pixels both cover, one pixel away from the exact silhouette).
//!
//! # The law
//!
//! `E = SAFETY · 255 · ((a_d · diffuse + a_s · lobe) · h^p + (b_d · diffuse + b_s · lobe) · s_px)`, where
//! - h is the facet angle, the largest angle the exact normal turns across one facet (2π / sectors for a sphere,
//!   2π / segments for a torus); p = 2 for Gouraud and Phong (their interpolation errors are second order in h),
//!   p = 1 for flat (one colour per facet: first order) — the *shading* part, the same at any size;
//! - s_px = R (1 − cos(h/2)) is the sagitta, in pixels, of the bounding sphere (projected radius R pixels, from
//!   [`super::projected_radius_px`]) at that angle — the *silhouette* part, which grows with projected size: a
//!   mesh off the true surface by s_px changes what the near-grazing pixels see;
//! - diffuse and specular are [`Gains`] (the material's colours times the enabled lights' summed colours;
//!   attenuation is ignored, so they are upper bounds), lobe = specular · shininess^q ([`lobe`]), q = ½ for flat
//!   and Phong, ¾ for Gouraud; a black specular colour (or light) leaves the lobe out;
//! - (a_d, b_d, a_s, b_s) per shape and mode ([`law_constants`]), `SAFETY` = 1.25.
//!
//! The measured error is a whole number of 8-bit steps and the GPU's own rounding makes 1 common even for a
//! perfect mesh, so a bound counts in whole steps (⌊255 · bound⌋, at most `MAX_STEPS` = 16; 0.0039 counts as
//! 1/255, see [`whole_steps`]) and a level is taken
//! when E ≤ that many steps; an error of 1 step is then never a violation. Below 1/255 nothing can be met.
//!
//! # The data
//!
//! `cargo run --example detail_error_laws -- SIZE` renders a sphere (radius 1) and a torus (1, 0.4, tilted 1 rad)
//! at every level, in every mode, under one point light (diffuse 1.2, specular 1; `glint::detail_probe`), with
//! the report's material (diffuse 0.6; specular 0 at shininess 1, or 0.7 at 20, 60 and 200) at five distances, on
//! lavapipe. The diffuse constants are fitted on the matte runs, then the specular ones on the shiny runs: the
//! smallest (least summed log prediction) that lie on or above every measurement of 2/255 or more (capped at 16)
//! at 128 and 192 pixels (1,373 points; the prediction is then at least 1.25× each, median 8×). On the 64-pixel
//! run, held out, it is at least 1.01× every measurement (530 points, none under). All 2,880 measurements, with
//! this law's prediction, are in `report/detail_error_laws.csv`. Measured largest error / the law's prediction at
//! shininess 60 on 128×128 pixels, by projected radius R:
//!
//! | sphere level | Phong, 9.5 px | Phong, 63.1 px | Gouraud, 9.5 px | Gouraud, 63.1 px | flat, 9.5 px | flat, 63.1 px |
//! |---|--:|--:|--:|--:|--:|--:|
//! | 0 (8×4) | 90 / 203 | 131 / 371 | 109 / 22277 | 166 / 147190 | 99 / 1124 | 133 / 1124 |
//! | 1 (16×8) | 15 / 51 | 25 / 93 | 44 / 5623 | 148 / 37154 | 84 / 562 | 156 / 562 |
//! | 2 (32×16) | 5 / 13 | 9 / 23 | 45 / 1409 | 124 / 9311 | 42 / 281 | 130 / 281 |
//! | 3 (64×32) | 1 / 3.2 | 3 / 5.8 | 15 / 352 | 51 / 2329 | 70 / 140 | 103 / 140 |
//! | 4 (128×64) | 1 / 0.8 | 1 / 1.5 | 8 / 88 | 29 / 582 | 34 / 70 | 51 / 70 |
//! | 5 (256×128) | 1 / 0.2 | 1 / 0.4 | 2 / 22 | 12 / 146 | 11 / 35 | 21 / 35 |
//! | 6 (512×256) | 1 / 0.0 | 1 / 0.1 | 1 / 5.5 | 4 / 36 | 9 / 18 | 9 / 18 |
//! | 7 (1024×512) | 0 / 0.0 | 1 / 0.0 | 1 / 1.4 | 3 / 9.1 | 5 / 8.8 | 6 / 8.8 |
//!
//! | torus level | Phong, 13.3 px | Phong, 56.6 px | Gouraud, 13.3 px | Gouraud, 56.6 px | flat, 13.3 px | flat, 56.6 px |
//! |---|--:|--:|--:|--:|--:|--:|
//! | 0 (8×8) | 138 / 394 | 150 / 782 | 128 / 40820 | 153 / 41374 | 155 / 801 | 149 / 801 |
//! | 1 (16×16) | 53 / 99 | 72 / 197 | 107 / 10205 | 135 / 10345 | 99 / 400 | 145 / 400 |
//! | 2 (32×32) | 14 / 25 | 22 / 49 | 54 / 2551 | 85 / 2586 | 105 / 200 | 100 / 200 |
//! | 3 (64×64) | 4 / 6.2 | 5 / 12 | 28 / 638 | 40 / 647 | 39 / 100 | 61 / 100 |
//! | 4 (128×128) | 1 / 1.5 | 1 / 3.1 | 12 / 159 | 15 / 162 | 14 / 50 | 31 / 50 |
//! | 5 (256×256) | 1 / 0.4 | 1 / 0.8 | 2 / 40 | 9 / 40 | 15 / 25 | 16 / 25 |
//! | 6 (512×512) | 1 / 0.1 | 1 / 0.2 | 1 / 10 | 3 / 10 | 7 / 13 | 8 / 13 |
//! | 7 (1024×1024) | 0 / 0.0 | 1 / 0.0 | 1 / 2.5 | 2 / 2.5 | 3 / 6.3 | 4 / 6.3 |
//!
//! # What it means
//!
//! - Phong is given 1/255 at 256×128 (sphere; measured 1 already at 128×64) or 256×256 (torus) at 60 pixels'
//!   radius, and small objects get coarser levels. That is the law of the mesh's interpolated shading; under
//!   `MaxError` a Phong sphere is instead drawn on its exact surface ([`exact_surface`]), with the hull of least
//!   cost: the octahedron up to about 24 pixels' radius, finer hulls for larger spheres.
//! - Gouraud's envelope is set by its worst highlights: its law is conservative (often 5–10× the typical
//!   measurement), so Gouraud gets finer meshes than it usually needs; 1/255 is met for matte materials, a shiny
//!   one needs a few 1/255 at 1024×512.
//! - Flat's error does not shrink with projected size (one colour per facet, whatever its size): at the finest
//!   level the law predicts 8.8/255 for the shiny sphere (measured 6), 1.25/255 for a matte one — so tighter
//!   bounds take the finest level and are counted as unmet (`DetailStats::unmet`, `ChosenDetail::met`).
//! - A plane's normal is constant and Phong interpolates its positions exactly: 1 subdivision. No law was measured
//!   for a plane in flat or Gouraud shading (their error depends on where the lights are, not on a facet angle):
//!   such a plane keeps its authored tessellation (`DetailStats::unbounded`).
//! - The laws were fitted under one light with the report's materials; other reflection models are assumed no
//!   steeper than Phong's lobe at the same exponent (Blinn-Phong's is about 4× wider, so it is conservative).

use glint_scene::detail::DETAIL_LEVELS;
use glint_scene::{Light, Material, PrimitiveShape, ShadingMode, Tessellation};

/// How strongly a drawable's shading varies with its normal: the material's colours times the lights' summed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Largest RGB component of the material's diffuse colour times the enabled lights' summed largest diffuse
    /// component.
    pub diffuse: f64,
    /// The same for the specular colours; 0 where the material or every light has no specular colour.
    pub specular: f64,
    /// The material's specular exponent.
    pub shininess: f64,
}

fn largest_rgb(c: glam::DVec4) -> f64 {
    c.truncate().max_element().max(0.0)
}

impl Gains {
    /// The gains of `material` under `lights` (disabled ones left out; attenuation is not, so this is an upper bound).
    pub fn of<'a>(material: &Material, lights: impl Iterator<Item = &'a Light>) -> Self {
        Self::with_light_sums(material, light_sums(lights))
    }

    /// The gains of `material` under lights whose summed largest (diffuse, specular) components are `sums`
    /// ([`light_sums`]).
    pub fn with_light_sums(material: &Material, (diffuse, specular): (f64, f64)) -> Self {
        Self {
            diffuse: largest_rgb(material.diffuse()) * diffuse,
            specular: largest_rgb(material.specular()) * specular,
            shininess: material.shininess().max(0.0),
        }
    }
}

/// The enabled lights' summed largest diffuse and specular RGB components.
pub fn light_sums<'a>(lights: impl Iterator<Item = &'a Light>) -> (f64, f64) {
    lights.filter(|l| l.is_enabled()).fold((0.0, 0.0), |(d, s), l| {
        (d + largest_rgb(l.diffuse()), s + largest_rgb(l.specular()))
    })
}

/// A law's constants: the error, colour units, is
/// `(a_d · diffuse + a_s · lobe) · h^p + (b_d · diffuse + b_s · lobe) · s_px` (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawConstants {
    /// a_d: the diffuse shading part, per unit of diffuse gain.
    pub diffuse_shading: f64,
    /// b_d: the diffuse silhouette part, per unit of diffuse gain and pixel of sagitta.
    pub diffuse_silhouette: f64,
    /// a_s: the specular shading part, per unit of [`lobe`].
    pub specular_shading: f64,
    /// b_s: the specular silhouette part, per unit of lobe and pixel of sagitta.
    pub specular_silhouette: f64,
}

/// The fitted constants for a shape and mode (see the module docs for the data); `None` where no law was measured
/// (the plane in flat or Gouraud shading).
pub fn law_constants(shape: PrimitiveShape, mode: ShadingMode) -> Option<LawConstants> {
    let law = |diffuse_shading, diffuse_silhouette, specular_shading, specular_silhouette| {
        Some(LawConstants {
            diffuse_shading,
            diffuse_silhouette,
            specular_shading,
            specular_silhouette,
        })
    };
    match (shape, mode) {
        (PrimitiveShape::Sphere, ShadingMode::Phong) => law(0.0, 0.178, 0.163, 0.0001),
        (PrimitiveShape::Sphere, ShadingMode::Gouraud) => law(0.973, 0.727, 0.0, 6.33),
        (PrimitiveShape::Sphere, ShadingMode::Flat) => law(0.889, 0.0, 0.710, 0.0),
        (PrimitiveShape::Torus { .. }, ShadingMode::Phong) => law(0.144, 0.140, 0.239, 0.0495),
        (PrimitiveShape::Torus { .. }, ShadingMode::Gouraud) => law(0.0, 0.673, 13.7, 0.0028),
        (PrimitiveShape::Torus { .. }, ShadingMode::Flat) => law(0.889, 0.0, 0.472, 0.0),
        // A plane's normal is the same everywhere, and Phong interpolates positions exactly across it.
        (PrimitiveShape::Plane { .. }, ShadingMode::Phong) => law(0.0, 0.0, 0.0, 0.0),
        (PrimitiveShape::Plane { .. }, _) => None,
    }
}

/// Margin over the fitted envelope: predictions are this much above the largest error measured.
pub const SAFETY: f64 = 1.25;

/// The largest bound, in 1/255 steps, the laws were fitted for: a looser bound is taken as this one.
pub const MAX_STEPS: f64 = 16.0;

/// The specular lobe's weight in a law: specular gain · shininess^q, q = ½ for flat and Phong shading (the first
/// derivative of cos^n peaks near √n), ¾ for Gouraud (interpolating colours across a facet loses more of a narrow
/// highlight; the exponent is the one that fitted best, see the module docs).
pub fn lobe(mode: ShadingMode, gains: &Gains) -> f64 {
    let q = match mode {
        ShadingMode::Gouraud => 0.75,
        ShadingMode::Flat | ShadingMode::Phong => 0.5,
    };
    gains.specular * gains.shininess.powf(q)
}

/// The predicted largest per-pixel error, 1/255 units, of `shape` at `tessellation` in `mode` with `gains`, its
/// bounding sphere `radius_px` pixels in projected radius:
/// `SAFETY · 255 · ((a_d · diffuse + a_s · lobe) · h^p + (b_d · diffuse + b_s · lobe) · s_px)` with h the facet
/// angle, p = 1 for flat and 2 for Gouraud and Phong, s_px = radius_px · (1 − cos(h/2)) the bounding sphere's
/// sagitta at that angle in pixels, and the constants from [`law_constants`]. `None` where no law was measured.
pub fn predicted_error(
    shape: PrimitiveShape,
    mode: ShadingMode,
    gains: &Gains,
    tessellation: Tessellation,
    radius_px: f64,
) -> Option<f64> {
    let law = law_constants(shape, mode)?;
    let h = shape.facet_angle(tessellation);
    let sagitta_px = radius_px * (1.0 - (0.5 * h).cos());
    let p = if mode == ShadingMode::Flat { 1 } else { 2 };
    let (diffuse, lobe) = (gains.diffuse, lobe(mode, gains));
    let shading = law.diffuse_shading * diffuse + law.specular_shading * lobe;
    let silhouette = law.diffuse_silhouette * diffuse + law.specular_silhouette * lobe;
    let error = shading * h.powi(p) + silhouette * sagitta_px;
    // A NaN (an infinite radius times a zero sagitta) predicts the worst.
    Some(if error.is_nan() {
        f64::INFINITY
    } else {
        SAFETY * 255.0 * error
    })
}

/// A bound, colour units, in whole 1/255 steps: ⌊255 · bound⌋, at most [`MAX_STEPS`]; a bound within 1 % of a
/// step under it counts as that step, so that 0.0039, 1/255 written to four places, is one step.
pub fn whole_steps(bound: f64) -> f64 {
    (bound * 255.0 + 0.01).floor().min(MAX_STEPS)
}

/// Whether error-bounded detail draws `shape` in `mode` with its exact surface: a sphere in Phong shading. It is
/// then drawn with a hull, a UV sphere scaled to contain it (`glint_scene::mesh::primitives::sphere_hull`), and
/// each fragment is lit where its pixel's ray meets the sphere (the object's unit sphere under its model-view, so
/// an ellipsoid under a non-uniform scale), with the exact normal there, and given that point's depth; a fragment
/// whose ray misses the sphere is discarded. Shading, silhouette and depth are then the exact sphere's at any
/// level, up to the GPU's rounding, and the level only sets the cost ([`hull_cost`]). Gouraud and flat shading
/// light vertices and facets, which no per-fragment point can mend, and the torus keeps its interpolated normals.
pub fn exact_surface(shape: PrimitiveShape, mode: ShadingMode) -> bool {
    matches!(shape, PrimitiveShape::Sphere) && mode == ShadingMode::Phong
}

/// The hull of detail level `level` for a sphere drawn on its exact surface: `4·2^l` sectors and half as many
/// stacks, from the octahedron (4×2) at level 0 to 512×256 at the finest.
pub fn hull_tessellation(level: u8) -> Tessellation {
    let n = 4u32 << level.min(DETAIL_LEVELS - 1);
    Tessellation(n, n / 2)
}

/// What a triangle costs against one fragment, in the cost [`hull_cost`] minimises. Measured on lavapipe with
/// the sphere grid of `../shared/bench-scenes.md` (1,000 spheres of about 10 pixels' radius at 1280×720, static,
/// Phong, `MaxError(1/255)`; two alternating runs): 128, which gives every sphere the octahedron, took 55–56 ms a
/// frame; 32 (half octahedra, half 8×4 hulls) 62–68 ms; 8 (all 8×4) 74–77 ms. A discarded fragment only casts its
/// ray, and a small triangle's set-up and partly covered 4×4 blocks cost far more.
pub const TRIANGLE_COST_FRAGMENTS: f64 = 128.0;

/// The cost, in fragments, of drawing a sphere of projected radius `radius_px` with the hull at `tessellation`:
/// its front triangles (half) at [`TRIANGLE_COST_FRAGMENTS`] each, plus the fragments the hull covers (its radius
/// is the sphere's times the hull's scale), the discarded ones among them. A coarse hull wastes fragments, a fine
/// one triangles; the least cost lies between.
pub fn hull_cost(tessellation: Tessellation, radius_px: f64) -> f64 {
    let Tessellation(sectors, stacks) = tessellation;
    let scale = glint_scene::mesh::primitives::sphere_hull_scale(sectors, stacks).unwrap_or(f64::INFINITY);
    hull_cost_at(tessellation, scale, radius_px)
}

/// [`hull_cost`] with the hull's scale given.
fn hull_cost_at(tessellation: Tessellation, scale: f64, radius_px: f64) -> f64 {
    let triangles = 2.0 * f64::from(tessellation.0) * f64::from(tessellation.1);
    TRIANGLE_COST_FRAGMENTS * triangles / 2.0 + std::f64::consts::PI * (scale * radius_px).powi(2)
}

/// The scale of each level's hull ([`hull_tessellation`]), worked out once: the choice runs for every primitive
/// every frame.
fn hull_scales() -> &'static [f64; DETAIL_LEVELS as usize] {
    static SCALES: std::sync::OnceLock<[f64; DETAIL_LEVELS as usize]> = std::sync::OnceLock::new();
    SCALES.get_or_init(|| {
        std::array::from_fn(|level| {
            let Tessellation(sectors, stacks) = hull_tessellation(level as u8);
            glint_scene::mesh::primitives::sphere_hull_scale(sectors, stacks).unwrap_or(f64::INFINITY)
        })
    })
}

/// The coarsest hull level from `level` on whose hull a camera `distance` from the sphere's centre (in units of
/// the sphere's largest radius) is outside of: a camera inside the hull would see only its back faces. The hull
/// of level l lies within `scale_l` radii of the centre; the finest where none is far enough.
pub fn hull_level_outside(level: u8, distance: f64) -> u8 {
    let scales = hull_scales();
    (level..DETAIL_LEVELS)
        .find(|&l| scales[usize::from(l)] < distance)
        .unwrap_or(DETAIL_LEVELS - 1)
}

/// What [`choose_level`] chose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelChoice {
    /// The level, 0 to `DETAIL_LEVELS − 1`.
    pub level: u8,
    /// Its tessellation.
    pub tessellation: Tessellation,
    /// Whether the predicted error is within the bound (false: a level that still misses it, see
    /// [`choose_level`]).
    pub met: bool,
    /// Whether the primitive is drawn with its exact surface per fragment ([`exact_surface`]).
    pub exact_surface: bool,
}

/// The coarsest level whose predicted error is within `bound` (colour units), among the levels of at most
/// [`MAX_TRIANGLES_PER_PIXEL`] triangles per projected pixel ([`capped_level`]); where none is, the cap with `met`
/// false (flat shading at tight bounds, a shiny Gouraud primitive, a bound under one step). `None` where no law
/// covers the shape in this mode (it keeps its authored tessellation). The measured error is whole 1/255 steps, so
/// the bound counts in whole steps ([`whole_steps`]): below 1/255 nothing meets it.
///
/// A primitive drawn with its exact surface ([`exact_surface`]) has no error to bound beyond the GPU's rounding
/// (one step, which every bound of at least one step allows): it gets the hull level of least [`hull_cost`]
/// ([`hull_tessellation`]). Where the camera is inside it (an infinite projected radius) it gets the finest, unmet.
pub fn choose_level(
    shape: PrimitiveShape,
    mode: ShadingMode,
    gains: &Gains,
    radius_px: f64,
    bound: f64,
) -> Option<LevelChoice> {
    law_constants(shape, mode)?;
    let steps = whole_steps(bound);
    let finest = DETAIL_LEVELS - 1;
    if exact_surface(shape, mode) {
        let (level, met) = if radius_px.is_finite() {
            let scales = hull_scales();
            let cost = |level: u8| hull_cost_at(hull_tessellation(level), scales[usize::from(level)], radius_px);
            let mut best = (0, cost(0));
            for level in 1..DETAIL_LEVELS {
                let c = cost(level);
                if c < best.1 {
                    best = (level, c);
                }
            }
            (best.0, steps >= 1.0)
        } else {
            (finest, false)
        };
        return Some(LevelChoice {
            level,
            tessellation: hull_tessellation(level),
            met,
            exact_surface: true,
        });
    }
    // At most `MAX_TRIANGLES_PER_PIXEL` triangles per pixel, whatever the bound: where it would need more, it is
    // counted unmet at the cap. Both the levels that meet a bound and the cap grow with projected size and the
    // first shrinks as the bound loosens, so nearer is never coarser, nor a tighter bound.
    let cap = capped_level(shape, radius_px);
    for level in 0..=cap {
        let tessellation = shape.level_tessellation(level);
        let predicted = predicted_error(shape, mode, gains, tessellation, radius_px)?;
        if steps >= 1.0 && predicted <= steps {
            return Some(LevelChoice {
                level,
                tessellation,
                met: true,
                exact_surface: false,
            });
        }
    }
    Some(LevelChoice {
        level: cap,
        tessellation: shape.level_tessellation(cap),
        met: false,
        exact_surface: false,
    })
}

/// The most triangles error-bounded detail gives a primitive per pixel of its projected disc (at least one pixel),
/// whatever its bound. 256 a pixel are edges of about a tenth of a pixel, near the 1/16-pixel grid a rasteriser
/// need not resolve finer than (4 sub-pixel bits), where vertices start to snap together. Without a cap flat
/// shading, whose error does not shrink with size, took the finest level (a million triangles) at 1/255 however
/// small the primitive, and 10,000 of them ran a frame past the renderer's two minutes.
pub const MAX_TRIANGLES_PER_PIXEL: f64 = 256.0;

/// The finest level of `shape` with at most [`MAX_TRIANGLES_PER_PIXEL`] triangles per pixel of a disc of
/// `radius_px` pixels (at least one pixel; level 0 at the least), the finest where the radius is infinite or NaN.
pub fn capped_level(shape: PrimitiveShape, radius_px: f64) -> u8 {
    if radius_px.is_nan() {
        return DETAIL_LEVELS - 1;
    }
    let pixels = (std::f64::consts::PI * radius_px * radius_px).max(1.0);
    let budget = MAX_TRIANGLES_PER_PIXEL * pixels;
    (1..DETAIL_LEVELS)
        .take_while(|&level| {
            let Tessellation(a, b) = shape.level_tessellation(level);
            2.0 * f64::from(a) * f64::from(b) <= budget
        })
        .last()
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use glam::DVec4;
    use glint_scene::SpecularModel;

    use super::*;

    fn gains(specular: f64, shininess: f64) -> Gains {
        let material = Material::new(
            DVec4::splat(0.1),
            DVec4::new(0.6, 0.3, 0.2, 1.0),
            DVec4::new(specular, specular, specular, 1.0),
            shininess,
            SpecularModel::Phong,
        )
        .unwrap();
        Gains::of(&material, [Light::point()].iter())
    }

    #[test]
    fn the_prediction_falls_with_the_level_and_grows_with_size_and_shininess() {
        let torus = PrimitiveShape::Torus { major: 1.0, minor: 0.4 };
        for shape in [PrimitiveShape::Sphere, torus] {
            for mode in ShadingMode::ALL {
                let at = |level, radius, g: &Gains| {
                    predicted_error(shape, mode, g, shape.level_tessellation(level), radius).unwrap()
                };
                let shiny = gains(0.7, 60.0);
                for level in 1..DETAIL_LEVELS {
                    assert!(
                        at(level, 40.0, &shiny) < at(level - 1, 40.0, &shiny),
                        "{mode:?} {level}"
                    );
                }
                assert!(at(3, 40.0, &shiny) >= at(3, 5.0, &shiny));
                assert!(at(3, 40.0, &gains(0.7, 200.0)) > at(3, 40.0, &shiny));
                let matte = gains(0.0, 200.0);
                assert_eq!(
                    at(3, 40.0, &matte),
                    at(3, 40.0, &gains(0.0, 1.0)),
                    "no specular, no lobe"
                );
            }
        }
    }

    #[test]
    fn a_phong_sphere_is_drawn_exact_with_the_hull_of_least_cost() {
        let shiny = gains(0.7, 200.0);
        let sphere = PrimitiveShape::Sphere;
        let torus = PrimitiveShape::Torus { major: 1.0, minor: 0.4 };
        assert!(exact_surface(sphere, ShadingMode::Phong));
        assert!(!exact_surface(sphere, ShadingMode::Gouraud) && !exact_surface(sphere, ShadingMode::Flat));
        assert!(!exact_surface(torus, ShadingMode::Phong));
        assert_eq!(hull_tessellation(0), Tessellation(4, 2));
        let mut last = 0;
        for radius in [0.5, 3.0, 10.0, 40.0, 160.0, 640.0] {
            let choice = choose_level(sphere, ShadingMode::Phong, &shiny, radius, 1.0 / 255.0).unwrap();
            assert!(choice.met && choice.exact_surface, "{radius}: {choice:?}");
            assert_eq!(choice.tessellation, hull_tessellation(choice.level));
            let cost = |level| hull_cost(hull_tessellation(level), radius);
            assert!(
                (0..DETAIL_LEVELS).all(|l| cost(choice.level) <= cost(l)),
                "{radius}: {choice:?}"
            );
            assert!(choice.level >= last, "nearer, not coarser");
            last = choice.level;
        }
        assert_eq!(hull_level_outside(0, 2.0), 0, "outside the octahedron's vertices");
        let near = hull_level_outside(0, 1.5);
        assert!(near > 0 && hull_scales()[usize::from(near)] < 1.5 && hull_scales()[usize::from(near) - 1] >= 1.5);
        assert_eq!(
            hull_level_outside(0, 1.0),
            DETAIL_LEVELS - 1,
            "on the sphere: the finest"
        );
        let small = choose_level(sphere, ShadingMode::Phong, &shiny, 3.0, 1.0 / 255.0).unwrap();
        assert_eq!(small.level, 0, "a few pixels: the octahedron");
        assert!(last > 1, "large: a finer hull");
        // The shininess does not matter, a bound under a step still cannot be met, and neither can a sphere the
        // camera is inside.
        let matte = choose_level(sphere, ShadingMode::Phong, &gains(0.0, 1.0), 40.0, 1.0 / 255.0).unwrap();
        assert_eq!(
            matte,
            choose_level(sphere, ShadingMode::Phong, &shiny, 40.0, 1.0 / 255.0).unwrap()
        );
        assert!(
            !choose_level(sphere, ShadingMode::Phong, &shiny, 3.0, 0.5 / 255.0)
                .unwrap()
                .met
        );
        assert!(
            !choose_level(sphere, ShadingMode::Phong, &shiny, f64::INFINITY, 1.0 / 255.0)
                .unwrap()
                .met
        );
        let gouraud = choose_level(sphere, ShadingMode::Gouraud, &shiny, 40.0, 16.0 / 255.0).unwrap();
        assert!(!gouraud.exact_surface);
    }

    #[test]
    fn levels_are_capped_per_pixel_and_nearer_or_tighter_is_never_coarser() {
        let sphere = PrimitiveShape::Sphere;
        for g in [gains(0.7, 60.0), gains(0.0, 1.0)] {
            for (mode, bound) in [
                (ShadingMode::Flat, 1.0),
                (ShadingMode::Gouraud, 1.0),
                (ShadingMode::Gouraud, 3.0),
            ] {
                let mut last = 0;
                for radius in [0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0, f64::INFINITY] {
                    let choice = choose_level(sphere, mode, &g, radius, bound / 255.0).unwrap();
                    assert!(choice.level >= last, "{mode:?} {bound}: {radius}: {choice:?}");
                    last = choice.level;
                    if !choice.met && mode == ShadingMode::Flat {
                        assert_eq!(choice.level, capped_level(sphere, radius), "{radius}");
                    }
                }
            }
        }
        // A tighter bound is never coarser either, the cap included.
        for mode in ShadingMode::ALL {
            for radius in [0.5, 3.0, 30.0, 300.0] {
                let levels: Vec<u8> = [16.0, 8.0, 4.0, 2.0, 1.0]
                    .map(|steps| {
                        choose_level(sphere, mode, &gains(0.7, 60.0), radius, steps / 255.0)
                            .unwrap()
                            .level
                    })
                    .to_vec();
                assert!(
                    levels.windows(2).all(|w| w[0] <= w[1]),
                    "{mode:?} at {radius}: {levels:?}"
                );
            }
        }
        // Flat at 1/255 is unmet at any size: 256 triangles per pixel of the disc, counted as one pixel at least.
        let flat = |radius| choose_level(sphere, ShadingMode::Flat, &gains(0.7, 60.0), radius, 1.0 / 255.0).unwrap();
        assert_eq!(
            flat(0.3).tessellation,
            Tessellation(16, 8),
            "256 triangles for under a pixel"
        );
        assert_eq!(
            flat(3.0).tessellation,
            Tessellation(64, 32),
            "4,096 triangles for 28 pixels"
        );
        assert_eq!(flat(f64::INFINITY).level, DETAIL_LEVELS - 1);
        assert!(!flat(3.0).met);
    }

    #[test]
    fn gains_sum_the_enabled_lights_and_see_a_black_specular() {
        let material = Material::new(
            DVec4::splat(0.1),
            DVec4::new(0.5, 0.25, 0.2, 1.0),
            DVec4::new(0.0, 0.0, 0.0, 1.0),
            80.0,
            SpecularModel::Phong,
        )
        .unwrap();
        let lights = [Light::point(), Light::point(), Light::point().with_enabled(false)];
        let g = Gains::of(&material, lights.iter());
        assert_eq!((g.diffuse, g.specular, g.shininess), (1.0, 0.0, 80.0));
        assert_eq!(lobe(ShadingMode::Phong, &g), 0.0);
    }

    #[test]
    fn levels_are_chosen_in_whole_steps_and_unreachable_bounds_are_flagged() {
        let shiny = gains(0.7, 60.0);
        // The torus: a Phong sphere is drawn exact, whatever the bound (see the test above).
        let torus = PrimitiveShape::Torus { major: 1.0, minor: 0.4 };
        let matte = gains(0.0, 1.0);
        let choose = |mode, radius, bound| choose_level(torus, mode, &matte, radius, bound).unwrap();
        let near = choose(ShadingMode::Phong, 60.0, 1.0 / 255.0);
        let far = choose(ShadingMode::Phong, 10.0, 1.0 / 255.0);
        assert!(near.met && far.met && far.level < near.level, "{near:?} {far:?}");
        assert_eq!(
            choose(ShadingMode::Phong, 60.0, 1.5 / 255.0),
            near,
            "1.5/255 counts as 1 step"
        );
        assert!(choose(ShadingMode::Phong, 60.0, 4.0 / 255.0).level < near.level);
        assert_eq!(
            choose(ShadingMode::Phong, 60.0, 0.0039),
            near,
            "0.0039 is 1/255 to four places"
        );
        let below_a_step = choose(ShadingMode::Phong, 3.0, 0.9 / 255.0);
        assert!(!below_a_step.met && below_a_step.level == capped_level(torus, 3.0));
        assert!(
            below_a_step.level < DETAIL_LEVELS - 1,
            "not a million triangles for 28 pixels"
        );
        assert!(!choose(ShadingMode::Flat, 30.0, 1.0 / 255.0).met);
        assert!(
            !choose(ShadingMode::Phong, f64::INFINITY, 1.0 / 255.0).met,
            "inside the object: the finest"
        );
        let plane = PrimitiveShape::Plane { size: 4.0 };
        let flat_plane = choose_level(plane, ShadingMode::Phong, &shiny, 100.0, 1.0 / 255.0).unwrap();
        assert_eq!((flat_plane.level, flat_plane.tessellation), (0, Tessellation(1, 1)));
        assert_eq!(
            choose_level(plane, ShadingMode::Gouraud, &shiny, 100.0, 1.0 / 255.0),
            None
        );
    }
}
