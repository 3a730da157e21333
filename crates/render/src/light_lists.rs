//! Per-object light lists: each object is lit only by the lights that can change its colour. A light is left out
//! of an object's list when the most it could add anywhere on the object's bounding sphere is small, and the sum
//! of what all the lights left out could add stays within [`SKIPPED_LIGHT_BOUND`] (1/512) per colour component —
//! so skipping changes no pixel by more than 1/512, below the GPU's 1/255 tolerance against the f64 reference.
//!
//! The bound of light L at a sphere (eye-space centre c, radius r) for material m, per colour component:
//!
//! ```text
//! bound = att_max · spot_max · g · (L.ambient·m.ambient + L.diffuse·m.diffuse + L.specular·m.specular)
//! ```
//!
//! with `att_max` the attenuation and range window at the sphere's nearest distance from the light (both fall
//! with distance; 1 for a directional light), `spot_max` the spot factor at the smallest angle between the cone's
//! axis and the sphere as the light sees it (0 where the sphere lies wholly outside the cone), and `g` the
//! reflection model's [`max_gain`](glint_scene::ReflectionModel::max_gain) (a model without one keeps every
//! light). Vertex colours and textures are in [0, 1], so they only lower what a light adds. The reference
//! renderers light with every light: the tests compare the two.
//!
//! The list of the object in record slot s is at `s · (lights + 1)` in one buffer: its length, then its light
//! indices. Lists are rebuilt for the records the frame re-uploads, and for all of them when a light changed; only
//! the lists rebuilt are uploaded.

use glam::{DAffine3, DVec3};
use glint_scene::light_model::{MIN_ATTENUATION_DENOMINATOR, range_window, safe_pow};
use glint_scene::{EyeLight, Material};

/// The most that the lights left out of one object's list may add, together, to any colour component.
pub const SKIPPED_LIGHT_BOUND: f64 = 1.0 / 512.0;

/// An object's bounding sphere in eye space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EyeSphere {
    /// Centre, eye space.
    pub centre: DVec3,
    /// Radius (≥ 0).
    pub radius: f64,
}

impl EyeSphere {
    /// The sphere of a mesh's local bounding sphere (`centre`, `radius`) under `model_view`: the centre mapped, the
    /// radius scaled by the most the linear part stretches a vector — its largest column length where the columns
    /// are orthogonal (rotations and axis scales), else the Frobenius norm, which bounds it for any matrix.
    pub fn new(model_view: &DAffine3, centre: DVec3, radius: f64) -> Self {
        let m = model_view.matrix3;
        let lengths = [m.x_axis.length(), m.y_axis.length(), m.z_axis.length()];
        let orthogonal = [(m.x_axis, m.y_axis), (m.y_axis, m.z_axis), (m.z_axis, m.x_axis)]
            .iter()
            .all(|(a, b)| a.dot(*b).abs() <= 1e-12 * a.length_squared().max(b.length_squared()));
        let stretch = if orthogonal {
            lengths[0].max(lengths[1]).max(lengths[2])
        } else {
            lengths.iter().map(|l| l * l).sum::<f64>().sqrt()
        };
        Self {
            centre: model_view.transform_point3(centre),
            radius: radius * stretch,
        }
    }
}

/// The most `light` can add to any colour component of `material` anywhere on `sphere`: an upper bound, infinite
/// where none is known (the reflection model has no gain bound, or the sphere is not finite).
pub fn light_bound(light: &EyeLight, sphere: &EyeSphere, material: &Material) -> f64 {
    let Some(gain) = material.specular_model().model().max_gain() else {
        return f64::INFINITY;
    };
    if !(sphere.centre.is_finite() && sphere.radius.is_finite()) {
        return f64::INFINITY;
    }
    let terms =
        light.ambient * material.ambient() + light.diffuse * material.diffuse() + light.specular * material.specular();
    let colour = gain * terms.truncate().max_element();
    if colour == 0.0 {
        return 0.0;
    }
    let position = light.position.truncate();
    let (attenuation, spot) = if light.position.w == 0.0 {
        // A directional light: the same direction and spot factor everywhere.
        let l = position.normalize_or_zero();
        let spot = light.spot.map_or(1.0, |s| {
            let cos_angle = -l.dot(s.direction);
            if cos_angle < s.cos_cutoff {
                0.0
            } else {
                safe_pow(cos_angle, s.exponent)
            }
        });
        (1.0, spot)
    } else {
        let to_centre = sphere.centre - position;
        let distance = to_centre.length();
        let nearest = (distance - sphere.radius).max(0.0);
        let a = light.attenuation;
        let denominator = a.constant + a.linear * nearest + a.quadratic * nearest * nearest;
        let window = light.range.map_or(1.0, |r| range_window(nearest, r));
        let attenuation = window / denominator.max(MIN_ATTENUATION_DENOMINATOR);
        let spot = light.spot.map_or(1.0, |s| {
            if distance <= sphere.radius {
                return 1.0; // the light is inside the sphere: every direction reaches it
            }
            // The smallest angle between the cone's axis and a ray from the light to the sphere.
            let axis_angle = to_centre.angle_between(s.direction);
            let half_width = (sphere.radius / distance).clamp(0.0, 1.0).asin();
            let cos_nearest = (axis_angle - half_width).max(0.0).cos();
            // Rounding in the angles could cut a sliver of the cone: judge "outside" with a margin.
            if cos_nearest < s.cos_cutoff - 1e-9 {
                0.0
            } else {
                safe_pow(cos_nearest.min(1.0), s.exponent)
            }
        });
        (attenuation, spot)
    };
    attenuation * spot * colour
}

/// Builds object light lists into one buffer of `u32`s, `lights + 1` per record slot.
#[derive(Debug, Default)]
pub struct LightLists {
    /// Per record slot: the list's length, then its light indices (padding after).
    pub data: Vec<u32>,
    /// The light data the lists were built for.
    lights: Vec<EyeLight>,
    /// Lights left out of lists by the last rebuild, summed over the objects rebuilt.
    pub skipped: usize,
    /// (bound, light) pairs of the object being rebuilt, kept to spare an allocation per object.
    scratch: Vec<(f64, u32)>,
}

impl LightLists {
    /// Entries per record slot.
    pub fn stride(&self) -> usize {
        self.lights.len() + 1
    }

    /// How many lights record `slot`'s list holds (0 for a slot past the lists).
    pub fn count(&self, slot: usize) -> u32 {
        self.data.get(slot * self.stride()).copied().unwrap_or(0)
    }

    /// Whether `lights` differ from those the lists were built for (then every list must be rebuilt).
    pub fn lights_changed(&self, lights: &[EyeLight]) -> bool {
        self.lights.as_slice() != lights
    }

    /// Starts a rebuild of every list for `records` slots under `lights`.
    pub fn reset(&mut self, lights: &[EyeLight], records: usize) {
        self.lights = lights.to_vec();
        self.data.clear();
        self.data.resize(records * self.stride(), 0);
        self.skipped = 0;
    }

    /// Rebuilds the list of record `slot`, an object of `material` on `sphere`: the lights in index order, less
    /// the weakest whose bounds sum to at most [`SKIPPED_LIGHT_BOUND`].
    pub fn rebuild(&mut self, slot: usize, sphere: &EyeSphere, material: &Material) {
        let stride = self.stride();
        let mut bounds = std::mem::take(&mut self.scratch);
        bounds.clear();
        bounds.extend(
            self.lights
                .iter()
                .enumerate()
                .map(|(i, light)| (light_bound(light, sphere, material), i as u32)),
        );
        let list = &mut self.data[slot * stride..(slot + 1) * stride];
        // The common case, lights that reach the whole scene: not even the weakest can be left out.
        if bounds.iter().all(|&(bound, _)| bound > SKIPPED_LIGHT_BOUND) {
            list[0] = bounds.len() as u32;
            for (entry, &(_, i)) in list[1..].iter_mut().zip(&bounds) {
                *entry = i;
            }
            self.scratch = bounds;
            return;
        }
        bounds.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut left_out = 0.0;
        let mut skip = 0;
        for &(bound, _) in bounds.iter() {
            if left_out + bound > SKIPPED_LIGHT_BOUND {
                break;
            }
            left_out += bound;
            skip += 1;
        }
        let kept = &mut bounds[skip..];
        kept.sort_unstable_by_key(|&(_, i)| i);
        list[0] = kept.len() as u32;
        for (entry, &(_, i)) in list[1..].iter_mut().zip(kept.iter()) {
            *entry = i;
        }
        list[kept.len() + 1..].fill(0);
        self.skipped += skip;
        self.scratch = bounds;
    }

    /// Gives record `slot` every light (for an object whose bounds are not known).
    pub fn keep_all(&mut self, slot: usize) {
        let stride = self.stride();
        let list = &mut self.data[slot * stride..(slot + 1) * stride];
        list[0] = (stride - 1) as u32;
        for (k, entry) in list[1..].iter_mut().enumerate() {
            *entry = k as u32;
        }
    }

    /// Lights in the list of record `slot` (for tests and stats).
    pub fn list(&self, slot: usize) -> &[u32] {
        let start = slot * self.stride();
        let len = self.data[start] as usize;
        &self.data[start + 1..start + 1 + len]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec4;
    use glint_scene::{Attenuation, Light, SpecularModel, Spot};

    fn material() -> Material {
        Material::new(
            DVec4::splat(0.2),
            DVec4::splat(0.8),
            DVec4::ONE,
            20.0,
            SpecularModel::Phong,
        )
        .unwrap()
    }

    fn eye(light: Light, at: DVec3) -> EyeLight {
        EyeLight::new(&light, &DAffine3::from_translation(at))
    }

    /// The largest colour component `light` gives at points of `sphere` (sampled densely), every normal and view.
    fn sampled_max(light: &EyeLight, sphere: &EyeSphere, m: &Material) -> f64 {
        let mut max: f64 = 0.0;
        for i in 0..40 {
            for j in 0..20 {
                let (phi, theta) = (
                    i as f64 / 40.0 * std::f64::consts::TAU,
                    j as f64 / 19.0 * std::f64::consts::PI,
                );
                let d = DVec3::new(theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
                for scale in [0.0, 0.5, 1.0] {
                    let p = sphere.centre + d * sphere.radius * scale;
                    let to_light = if light.position.w == 0.0 {
                        light.position.truncate()
                    } else {
                        light.position.truncate() - p
                    };
                    // The brightest normal faces the light and the viewer sits on its mirror direction.
                    let n = to_light.normalize_or_zero();
                    let point = glint_scene::SurfacePoint {
                        position: p,
                        normal: n,
                        view: n,
                    };
                    let c = glint_scene::shade(&point, m, std::slice::from_ref(light), DVec4::ZERO);
                    max = max.max(c.truncate().max_element());
                }
            }
        }
        max
    }

    #[test]
    fn the_bound_holds_over_the_sphere_for_points_spots_ranges_and_directions() {
        let m = material();
        let sphere = EyeSphere {
            centre: DVec3::new(0.0, 0.0, -10.0),
            radius: 1.5,
        };
        let lights = [
            eye(Light::point(), DVec3::new(3.0, 1.0, -6.0)),
            eye(
                Light::point().with_attenuation(Attenuation::new(1.0, 0.3, 0.2).unwrap()),
                DVec3::new(0.0, 6.0, -10.0),
            ),
            eye(
                Light::point().with_range(Some(9.0)).unwrap(),
                DVec3::new(8.0, 0.0, -10.0),
            ),
            eye(
                Light::point()
                    .with_spot(Spot::new(DVec3::new(0.0, 0.0, -1.0), 0.2, 10.0).unwrap())
                    .unwrap(),
                DVec3::new(0.5, 0.0, 0.0),
            ),
            eye(Light::directional(DVec3::new(0.0, 1.0, 1.0)).unwrap(), DVec3::ZERO),
        ];
        for light in &lights {
            let bound = light_bound(light, &sphere, &m);
            let sampled = sampled_max(light, &sphere, &m);
            assert!(
                bound.is_finite() && sampled <= bound * (1.0 + 1e-12),
                "{light:?}: {sampled} > {bound}"
            );
        }
    }

    #[test]
    fn far_dim_and_outside_the_cone_lights_are_bounded_near_zero() {
        let m = material();
        let sphere = EyeSphere {
            centre: DVec3::new(0.0, 0.0, -10.0),
            radius: 1.0,
        };
        let out_of_range = eye(
            Light::point().with_range(Some(5.0)).unwrap(),
            DVec3::new(20.0, 0.0, -10.0),
        );
        assert_eq!(light_bound(&out_of_range, &sphere, &m), 0.0);
        let spot_away = eye(
            Light::point()
                .with_spot(Spot::new(DVec3::X, 0.3, 2.0).unwrap())
                .unwrap(),
            DVec3::new(-5.0, 0.0, -10.0) + DVec3::new(0.0, 0.0, 0.0),
        );
        // The cone points along +X from x = −5, straight at the sphere: lit.
        assert!(light_bound(&spot_away, &sphere, &m) > 0.1);
        let spot_elsewhere = eye(
            Light::point()
                .with_spot(Spot::new(DVec3::Y, 0.3, 2.0).unwrap())
                .unwrap(),
            DVec3::new(-5.0, 0.0, -10.0),
        );
        assert_eq!(light_bound(&spot_elsewhere, &sphere, &m), 0.0);
        let faint = eye(
            Light::point().with_attenuation(Attenuation::new(0.0, 0.0, 1.0).unwrap()),
            DVec3::new(0.0, 0.0, -200.0),
        );
        assert!(light_bound(&faint, &sphere, &m) < 1e-4);
    }

    #[test]
    fn lists_leave_out_only_lights_whose_bounds_sum_to_at_most_1_512() {
        let m = material();
        let sphere = EyeSphere {
            centre: DVec3::new(0.0, 0.0, -10.0),
            radius: 1.0,
        };
        // Ten faint lights of about 1/4000 each (together above 1/512) and one bright one.
        let mut lights: Vec<EyeLight> = (0..10)
            .map(|k| {
                eye(
                    Light::point().with_attenuation(Attenuation::new(0.0, 0.0, 1.0).unwrap()),
                    DVec3::new(0.0, 0.0, -10.0 - 70.0 - k as f64),
                )
            })
            .collect();
        lights.push(eye(Light::point(), DVec3::new(0.0, 3.0, -6.0)));
        let mut lists = LightLists::default();
        lists.reset(&lights, 1);
        lists.rebuild(0, &sphere, &m);
        let kept = lists.list(0);
        assert!(kept.contains(&10), "the bright light is kept: {kept:?}");
        let left_out: f64 = (0..11u32)
            .filter(|i| !kept.contains(i))
            .map(|i| light_bound(&lights[i as usize], &sphere, &m))
            .sum();
        assert!(
            left_out <= SKIPPED_LIGHT_BOUND && lists.skipped > 0 && kept.len() > 1,
            "{kept:?} {left_out}"
        );
        assert!(!lists.lights_changed(&lights));
        assert!(lists.lights_changed(&lights[1..]));
    }
}
