//! One animated property: keyframe times, values and the interpolation between them, sampled as glTF 2.0
//! specifies (Appendix C: STEP holds the previous key, LINEAR lerps vectors and slerps rotations, CUBICSPLINE is
//! the Hermite spline with per-key in- and out-tangents scaled by the key interval; rotations are normalised).

use glam::{DQuat, DVec3};
use thiserror::Error;

/// A bad keyframe channel.
#[derive(Debug, Error, PartialEq)]
pub enum AnimationError {
    /// No keyframes.
    #[error("a channel needs at least one keyframe")]
    Empty,
    /// Times are not finite and strictly increasing.
    #[error("keyframe times must be finite and strictly increasing (at key {0})")]
    Times(usize),
    /// The number of values does not match the times (three per key for CUBICSPLINE).
    #[error("{values} values for {times} keyframes with {interpolation:?} interpolation")]
    Count {
        /// Number of keyframe times.
        times: usize,
        /// Number of values given.
        values: usize,
        /// The interpolation.
        interpolation: Interpolation,
    },
    /// A value is not finite, or a rotation value is zero.
    #[error("keyframe value {0} is not finite (or is a zero rotation)")]
    Value(usize),
}

/// How values between keyframes are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// The previous keyframe's value.
    Step,
    /// Linear for vectors, spherical linear (slerp) for rotations.
    Linear,
    /// Cubic Hermite spline; each key stores (in-tangent, value, out-tangent).
    CubicSpline,
}

/// Which part of a `Transform` a channel drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Property {
    /// `Transform::translation`.
    Translation,
    /// `Transform::rotation`.
    Rotation,
    /// `Transform::scale`.
    Scale,
}

/// Keyframe values of one property.
#[derive(Debug, Clone, PartialEq)]
pub enum Keys {
    /// Translations.
    Translation(Vec<DVec3>),
    /// Rotations (normalised on sampling).
    Rotation(Vec<DQuat>),
    /// Scales.
    Scale(Vec<DVec3>),
}

impl Keys {
    fn len(&self) -> usize {
        match self {
            Self::Translation(v) | Self::Scale(v) => v.len(),
            Self::Rotation(v) => v.len(),
        }
    }

    /// The first value that is not finite, or a rotation *value* (not a CUBICSPLINE tangent) that is zero.
    fn first_bad_value(&self, interpolation: Interpolation) -> Option<usize> {
        let is_value = |i: usize| interpolation != Interpolation::CubicSpline || i % 3 == 1;
        match self {
            Self::Translation(v) | Self::Scale(v) => v.iter().position(|x| !x.is_finite()),
            Self::Rotation(v) => {
                (0..v.len()).find(|&i| !v[i].is_finite() || (is_value(i) && v[i].length_squared() == 0.0))
            }
        }
    }
}

/// A sampled value of one property.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sample {
    /// A translation.
    Translation(DVec3),
    /// A unit rotation.
    Rotation(DQuat),
    /// A scale.
    Scale(DVec3),
}

/// Keyframes of one property.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    times: Vec<f64>,
    keys: Keys,
    interpolation: Interpolation,
}

impl Channel {
    /// A checked channel: times finite and strictly increasing; one value per key (three for CUBICSPLINE:
    /// in-tangent, value, out-tangent); every value finite, no zero rotation.
    pub fn new(times: Vec<f64>, keys: Keys, interpolation: Interpolation) -> Result<Self, AnimationError> {
        if times.is_empty() {
            return Err(AnimationError::Empty);
        }
        if let Some(i) = (0..times.len()).find(|&i| !times[i].is_finite() || (i > 0 && times[i] <= times[i - 1])) {
            return Err(AnimationError::Times(i));
        }
        let per_key = if interpolation == Interpolation::CubicSpline {
            3
        } else {
            1
        };
        if keys.len() != per_key * times.len() {
            return Err(AnimationError::Count {
                times: times.len(),
                values: keys.len(),
                interpolation,
            });
        }
        if let Some(i) = keys.first_bad_value(interpolation) {
            return Err(AnimationError::Value(i));
        }
        Ok(Self {
            times,
            keys,
            interpolation,
        })
    }

    /// The property driven.
    pub fn property(&self) -> Property {
        match self.keys {
            Keys::Translation(_) => Property::Translation,
            Keys::Rotation(_) => Property::Rotation,
            Keys::Scale(_) => Property::Scale,
        }
    }

    /// The last keyframe time, seconds.
    pub fn end(&self) -> f64 {
        *self.times.last().expect("channels are never empty")
    }

    /// The value at time `t` (seconds); before the first key the first value, after the last the last value.
    pub fn sample(&self, t: f64) -> Sample {
        let (k, s, dt) = key_span(&self.times, t);
        match &self.keys {
            Keys::Translation(v) => Sample::Translation(self.vector(v, k, s, dt)),
            Keys::Scale(v) => Sample::Scale(self.vector(v, k, s, dt)),
            Keys::Rotation(q) => Sample::Rotation(self.rotation(q, k, s, dt)),
        }
    }

    fn vector(&self, v: &[DVec3], k: usize, s: f64, dt: f64) -> DVec3 {
        match self.interpolation {
            Interpolation::Step => v[k],
            Interpolation::Linear if s == 0.0 => v[k],
            Interpolation::Linear => v[k].lerp(v[k + 1], s),
            Interpolation::CubicSpline if s == 0.0 => v[3 * k + 1],
            Interpolation::CubicSpline => {
                hermite(v[3 * k + 1], v[3 * k + 2], v[3 * (k + 1)], v[3 * (k + 1) + 1], s, dt)
            }
        }
    }

    fn rotation(&self, q: &[DQuat], k: usize, s: f64, dt: f64) -> DQuat {
        let r = match self.interpolation {
            Interpolation::Step => q[k],
            Interpolation::Linear if s == 0.0 => q[k],
            Interpolation::Linear => q[k].normalize().slerp(q[k + 1].normalize(), s),
            Interpolation::CubicSpline if s == 0.0 => q[3 * k + 1],
            Interpolation::CubicSpline => {
                let [a, b, c, d] =
                    [q[3 * k + 1], q[3 * k + 2], q[3 * (k + 1)], q[3 * (k + 1) + 1]].map(|q| q.to_array());
                let lane = |i: usize| {
                    hermite(
                        DVec3::splat(a[i]),
                        DVec3::splat(b[i]),
                        DVec3::splat(c[i]),
                        DVec3::splat(d[i]),
                        s,
                        dt,
                    )
                    .x
                };
                DQuat::from_array([lane(0), lane(1), lane(2), lane(3)])
            }
        };
        r.normalize()
    }
}

/// glTF's cubic Hermite: value v0 with out-tangent b0 at s = 0, value v1 with in-tangent a1 at s = 1, tangents
/// scaled by the key interval `dt`.
fn hermite(v0: DVec3, b0: DVec3, a1: DVec3, v1: DVec3, s: f64, dt: f64) -> DVec3 {
    let (s2, s3) = (s * s, s * s * s);
    (2.0 * s3 - 3.0 * s2 + 1.0) * v0 + dt * (s3 - 2.0 * s2 + s) * b0 + (-2.0 * s3 + 3.0 * s2) * v1 + dt * (s3 - s2) * a1
}

/// Where time `t` falls among the (non-empty, increasing) key times: `(k, s, dt)` with k the last key at or before
/// t (clamped to the first and last), s ∈ [0, 1] the position within [t_k, t_k+1] and dt its length (0 and 0
/// outside the keys).
pub(super) fn key_span(times: &[f64], t: f64) -> (usize, f64, f64) {
    let n = times.len();
    if n <= 1 || t <= times[0] {
        (0, 0.0, 0.0)
    } else if t >= times[n - 1] {
        (n - 1, 0.0, 0.0)
    } else {
        let k = times.partition_point(|&key| key <= t) - 1;
        let dt = times[k + 1] - times[k];
        (k, (t - times[k]) / dt, dt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TIMES: [f64; 3] = [0.5, 1.5, 3.5];

    fn translations() -> Vec<DVec3> {
        vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(2.0, -1.0, 4.0),
            DVec3::new(3.0, 5.0, -2.0),
        ]
    }

    fn vector(s: Sample) -> DVec3 {
        match s {
            Sample::Translation(v) | Sample::Scale(v) => v,
            Sample::Rotation(_) => panic!("not a vector"),
        }
    }

    fn rotation(s: Sample) -> DQuat {
        match s {
            Sample::Rotation(q) => q,
            _ => panic!("not a rotation"),
        }
    }

    #[test]
    fn step_holds_the_previous_key_and_clamps_past_the_ends() {
        let c = Channel::new(TIMES.to_vec(), Keys::Translation(translations()), Interpolation::Step).unwrap();
        let v = translations();
        for (t, expected) in [
            (0.0, v[0]),
            (0.5, v[0]),
            (1.49, v[0]),
            (1.5, v[1]),
            (3.0, v[1]),
            (3.5, v[2]),
            (9.0, v[2]),
        ] {
            assert_eq!(vector(c.sample(t)), expected, "t = {t}");
        }
    }

    #[test]
    fn linear_translation_is_the_lerp_of_the_bracketing_keys() {
        let c = Channel::new(TIMES.to_vec(), Keys::Translation(translations()), Interpolation::Linear).unwrap();
        let v = translations();
        // glTF: v = (1 − s)·v_k + s·v_k+1 with s = (t − t_k)/(t_k+1 − t_k).
        for t in [0.5, 0.9, 1.5, 2.0, 3.2, 3.5] {
            let k = usize::from(t >= 1.5);
            let s = ((t - TIMES[k]) / (TIMES[k + 1] - TIMES[k])).clamp(0.0, 1.0);
            let expected = (1.0 - s) * v[k] + s * v[k + 1];
            assert!((vector(c.sample(t)) - expected).length() < 1e-12, "t = {t}");
        }
        assert_eq!(vector(c.sample(-1.0)), v[0]);
        assert_eq!(vector(c.sample(10.0)), v[2]);
    }

    #[test]
    fn linear_rotation_follows_the_gltf_slerp_formula() {
        let q0 = DQuat::from_rotation_y(0.3);
        let q1 = DQuat::from_axis_angle(DVec3::new(1.0, 1.0, 0.0).normalize(), 2.0);
        let c = Channel::new(vec![0.0, 2.0], Keys::Rotation(vec![q0, q1]), Interpolation::Linear).unwrap();
        for t in [0.0, 0.4, 1.0, 1.7, 2.0] {
            let s = t / 2.0;
            // glTF 2.0 Appendix C: a = acos(|q0·q1|), s' = sign(q0·q1), slerp = sin(a(1−s))/sin(a)·q0 + s'·sin(a·s)/sin(a)·q1
            let d = q0.dot(q1);
            let a = d.abs().acos();
            let expected = q0 * ((a * (1.0 - s)).sin() / a.sin()) + q1 * (d.signum() * (a * s).sin() / a.sin());
            let got = rotation(c.sample(t));
            assert!(
                got.abs_diff_eq(expected.normalize(), 1e-12) || got.abs_diff_eq(-expected.normalize(), 1e-12),
                "t = {t}"
            );
        }
    }

    #[test]
    fn cubic_spline_follows_the_gltf_hermite_formula_and_hits_the_keys() {
        let v = translations();
        let a = [
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(0.0, 2.0, 0.0),
            DVec3::new(-1.0, 0.0, 1.0),
        ];
        let b = [
            DVec3::new(0.0, 0.0, 3.0),
            DVec3::new(1.0, 1.0, 1.0),
            DVec3::new(0.5, 0.0, 0.0),
        ];
        let keys = (0..3).flat_map(|k| [a[k], v[k], b[k]]).collect();
        let c = Channel::new(TIMES.to_vec(), Keys::Translation(keys), Interpolation::CubicSpline).unwrap();
        for (k, &t) in TIMES.iter().enumerate() {
            assert!((vector(c.sample(t)) - v[k]).length() < 1e-12, "at key {k}");
        }
        for t in [0.7, 1.0, 2.3, 3.4] {
            let k = usize::from(t >= 1.5);
            let td = TIMES[k + 1] - TIMES[k];
            let s = (t - TIMES[k]) / td;
            let expected = (2.0 * s.powi(3) - 3.0 * s.powi(2) + 1.0) * v[k]
                + td * (s.powi(3) - 2.0 * s.powi(2) + s) * b[k]
                + (-2.0 * s.powi(3) + 3.0 * s.powi(2)) * v[k + 1]
                + td * (s.powi(3) - s.powi(2)) * a[k + 1];
            assert!((vector(c.sample(t)) - expected).length() < 1e-12, "t = {t}");
        }
        assert_eq!(vector(c.sample(0.0)), v[0]);
        assert_eq!(vector(c.sample(100.0)), v[2]);
    }

    #[test]
    fn cubic_spline_rotation_is_normalised() {
        let q = [DQuat::from_rotation_x(0.1), DQuat::from_rotation_z(1.2)];
        let zero = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        let keys = vec![
            zero,
            q[0],
            DQuat::from_xyzw(0.3, 0.0, 0.0, 0.0),
            DQuat::from_xyzw(0.0, 0.0, 0.2, 0.0),
            q[1],
            zero,
        ];
        // Zero tangents are valid glTF (only values must be non-zero rotations).
        let mut zero_value = keys.clone();
        zero_value[1] = zero;
        let rejected = Channel::new(vec![0.0, 1.0], Keys::Rotation(zero_value), Interpolation::CubicSpline);
        assert_eq!(rejected, Err(AnimationError::Value(1)));
        let c = Channel::new(vec![0.0, 1.0], Keys::Rotation(keys), Interpolation::CubicSpline).unwrap();
        for t in [0.0, 0.3, 0.5, 1.0] {
            assert!((rotation(c.sample(t)).length() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn malformed_channels_are_rejected() {
        let v = translations();
        assert_eq!(
            Channel::new(vec![], Keys::Translation(vec![]), Interpolation::Linear),
            Err(AnimationError::Empty)
        );
        assert_eq!(
            Channel::new(vec![0.0, 0.0, 1.0], Keys::Translation(v.clone()), Interpolation::Linear),
            Err(AnimationError::Times(1))
        );
        assert!(matches!(
            Channel::new(TIMES.to_vec(), Keys::Translation(v.clone()), Interpolation::CubicSpline),
            Err(AnimationError::Count { .. })
        ));
        let mut bad = v;
        bad[2].y = f64::NAN;
        assert_eq!(
            Channel::new(TIMES.to_vec(), Keys::Scale(bad), Interpolation::Step),
            Err(AnimationError::Value(2))
        );
    }
}
