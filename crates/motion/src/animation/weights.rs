//! Morph-target weights keyframes: one value per target per key, sampled as glTF 2.0 specifies for `weights`
//! channels (Appendix C: STEP holds the previous key, LINEAR lerps each weight, CUBICSPLINE is the Hermite
//! spline with per-key in- and out-tangents scaled by the key interval; weights are not clamped).

use super::channel::{AnimationError, Interpolation};

/// Keyframes of a mesh's morph-target weights: `targets` weights per key (three times that for CUBICSPLINE:
/// in-tangents, values, out-tangents, each `targets` long).
#[derive(Debug, Clone, PartialEq)]
pub struct WeightsChannel {
    times: Vec<f64>,
    values: Vec<f64>,
    targets: usize,
    interpolation: Interpolation,
}

impl WeightsChannel {
    /// A checked channel: at least one target, times finite and strictly increasing, `targets` values per key
    /// (`3 · targets` for CUBICSPLINE), every value finite.
    pub fn new(
        times: Vec<f64>,
        values: Vec<f64>,
        targets: usize,
        interpolation: Interpolation,
    ) -> Result<Self, AnimationError> {
        if times.is_empty() || targets == 0 {
            return Err(AnimationError::Empty);
        }
        if let Some(i) = (0..times.len()).find(|&i| !times[i].is_finite() || (i > 0 && times[i] <= times[i - 1])) {
            return Err(AnimationError::Times(i));
        }
        let per_key = if interpolation == Interpolation::CubicSpline {
            3 * targets
        } else {
            targets
        };
        if Some(values.len()) != per_key.checked_mul(times.len()) {
            return Err(AnimationError::Count {
                times: times.len(),
                values: values.len(),
                interpolation,
            });
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(AnimationError::Value(i));
        }
        Ok(Self {
            times,
            values,
            targets,
            interpolation,
        })
    }

    /// Weights per key: the number of morph targets driven.
    pub fn targets(&self) -> usize {
        self.targets
    }

    /// The last keyframe time, seconds.
    pub fn end(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0)
    }

    /// Writes the weights at time `t` (seconds) into `out` (its first `targets` entries; a shorter `out` gets
    /// the first `out.len()`); before the first key the first values, after the last the last values.
    pub fn sample(&self, t: f64, out: &mut [f64]) {
        let (k, s, dt) = super::channel::key_span(&self.times, t);
        let m = self.targets;
        let v = &self.values;
        for (i, w) in out.iter_mut().enumerate().take(m) {
            *w = match self.interpolation {
                Interpolation::Step => v[k * m + i],
                Interpolation::Linear if s == 0.0 => v[k * m + i],
                Interpolation::Linear => (1.0 - s) * v[k * m + i] + s * v[(k + 1) * m + i],
                Interpolation::CubicSpline => {
                    // Key k: in-tangent at 3km, value at (3k + 1)m, out-tangent at (3k + 2)m.
                    let value = |key: usize| v[(3 * key + 1) * m + i];
                    if s == 0.0 {
                        value(k)
                    } else {
                        let (b0, a1) = (v[(3 * k + 2) * m + i], v[3 * (k + 1) * m + i]);
                        let (s2, s3) = (s * s, s * s * s);
                        (2.0 * s3 - 3.0 * s2 + 1.0) * value(k)
                            + dt * (s3 - 2.0 * s2 + s) * b0
                            + (-2.0 * s3 + 3.0 * s2) * value(k + 1)
                            + dt * (s3 - s2) * a1
                    }
                }
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(c: &WeightsChannel, t: f64) -> Vec<f64> {
        let mut out = vec![0.0; c.targets()];
        c.sample(t, &mut out);
        out
    }

    #[test]
    fn step_and_linear_weights_follow_the_keys() {
        let values = vec![0.0, 1.0, 1.0, 0.0, 0.5, 0.5];
        let step = WeightsChannel::new(vec![0.0, 1.0, 3.0], values.clone(), 2, Interpolation::Step).unwrap();
        assert_eq!(at(&step, 0.9), [0.0, 1.0]);
        assert_eq!(at(&step, 1.0), [1.0, 0.0]);
        assert_eq!(at(&step, 7.0), [0.5, 0.5]);
        let linear = WeightsChannel::new(vec![0.0, 1.0, 3.0], values, 2, Interpolation::Linear).unwrap();
        assert_eq!(at(&linear, 0.25), [0.25, 0.75]);
        assert_eq!(at(&linear, 2.0), [0.75, 0.25]);
        assert_eq!(at(&linear, -1.0), [0.0, 1.0]);
    }

    #[test]
    fn cubic_weights_follow_the_gltf_hermite_formula() {
        // One target, keys at 0 and 2: (a, v, b) = (0, 0, 1.5) and (−0.5, 1, 0).
        let c = WeightsChannel::new(
            vec![0.0, 2.0],
            vec![0.0, 0.0, 1.5, -0.5, 1.0, 0.0],
            1,
            Interpolation::CubicSpline,
        )
        .unwrap();
        for t in [0.0, 0.5, 1.0, 1.7, 2.0] {
            let (s, dt) = (t / 2.0, 2.0);
            let expected = (-2.0 * s * s * s + 3.0 * s * s) * 1.0
                + dt * (s * s * s - 2.0 * s * s + s) * 1.5
                + dt * (s * s * s - s * s) * -0.5;
            assert!((at(&c, t)[0] - expected).abs() < 1e-12, "t = {t}");
        }
    }

    #[test]
    fn malformed_weights_channels_are_rejected() {
        let bad = |times: Vec<f64>, values: Vec<f64>, targets, i| WeightsChannel::new(times, values, targets, i);
        assert_eq!(
            bad(vec![], vec![], 1, Interpolation::Linear),
            Err(AnimationError::Empty)
        );
        assert_eq!(
            bad(vec![0.0], vec![1.0], 0, Interpolation::Linear),
            Err(AnimationError::Empty)
        );
        assert!(matches!(
            bad(vec![0.0, 1.0], vec![0.0; 4], 2, Interpolation::CubicSpline),
            Err(AnimationError::Count { .. })
        ));
        assert_eq!(
            bad(vec![0.0, 1.0], vec![0.0, f64::NAN], 1, Interpolation::Step),
            Err(AnimationError::Value(1))
        );
        assert_eq!(
            bad(vec![1.0, 1.0], vec![0.0, 1.0], 1, Interpolation::Step),
            Err(AnimationError::Times(1))
        );
    }
}
