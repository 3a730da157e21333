//! glTF animations → glint_motion clips: every channel on translation, rotation, scale and morph-target
//! `weights` (as many per key as the node's mesh has targets), STEP, LINEAR and CUBICSPLINE. Each glTF animation
//! gives one `AnimationClip` per animated node.
//!
//! A glTF animation is one timeline over many nodes, while a glint clip loops over its own channels' length. So
//! that every node of a looping animation starts again together, each node's clip is padded to the whole
//! animation's duration: its longest channel gets one more key at the animation's end, holding its last value
//! (for CUBICSPLINE with zero tangents; the last key's out-tangent, which glTF ignores, is set to zero too).

use std::collections::BTreeMap;
use std::sync::Arc;

use glam::{DQuat, DVec3};
use glint_motion::AnimationClip;
use glint_motion::animation::{Channel, Interpolation, Keys, WeightsChannel};
use gltf::json::Root;
use gltf::json::accessor::ComponentType;
use gltf::json::animation::{Interpolation as JsonInterpolation, Property as JsonProperty};
use gltf::json::validation::Checked;

use crate::accessor;
use crate::budget::MemoryBudget;
use crate::error::{Problem, WarningKind, Warnings};

/// One glTF animation, converted.
#[derive(Debug, Clone)]
pub struct AnimationDesc {
    /// The name in the file.
    pub name: Option<String>,
    /// The last keyframe time of any of its channels, seconds.
    pub duration: f64,
    /// The clip of each animated node (glTF node index → clip).
    pub clips: Vec<(usize, Arc<AnimationClip>)>,
    /// Channels converted.
    pub channels: usize,
    /// Channels left out (invalid ones; each has a warning).
    pub skipped: usize,
}

/// A channel's values as read: a transform property's, or `targets` morph weights per key.
enum RawKeys {
    Transform(Keys),
    Weights { values: Vec<f64>, targets: usize },
}

struct RawChannel {
    times: Vec<f64>,
    keys: RawKeys,
    interpolation: Interpolation,
}

impl RawChannel {
    fn end(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0)
    }

    /// Appends a key at `end` holding the last value (see the module comment).
    fn pad_to(&mut self, end: f64) {
        if end.partial_cmp(&self.end()) != Some(std::cmp::Ordering::Greater) {
            return;
        }
        self.times.push(end);
        fn hold<T: Copy>(v: &mut Vec<T>, cubic: bool, zero: T) {
            if cubic {
                let n = v.len();
                if n >= 3 {
                    let last = v[n - 2];
                    v[n - 1] = zero;
                    v.extend([zero, last, zero]);
                }
            } else if let Some(&last) = v.last() {
                v.push(last);
            }
        }
        let cubic = self.interpolation == Interpolation::CubicSpline;
        match &mut self.keys {
            RawKeys::Transform(Keys::Translation(v) | Keys::Scale(v)) => hold(v, cubic, DVec3::ZERO),
            RawKeys::Transform(Keys::Rotation(v)) => hold(v, cubic, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
            RawKeys::Weights { values, targets } => {
                let m = *targets;
                let n = values.len();
                if cubic && n >= 3 * m && m > 0 {
                    // The last key's out-tangent becomes zero; the new key holds its value with zero tangents.
                    let last: Vec<f64> = values[n - 2 * m..n - m].to_vec();
                    values[n - m..].fill(0.0);
                    values.extend(std::iter::repeat_n(0.0, m));
                    values.extend(last);
                    values.extend(std::iter::repeat_n(0.0, m));
                } else if !cubic && n >= m && m > 0 {
                    let last: Vec<f64> = values[n - m..].to_vec();
                    values.extend(last);
                }
            }
        }
    }
}

/// Converts animation `index`. Accessor ranges out of bounds are errors; channels glint cannot use are skipped
/// with a warning.
pub(crate) fn convert(
    root: &Root,
    buffers: &[Vec<u8>],
    index: usize,
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<AnimationDesc, Problem> {
    let animation = root
        .animations
        .get(index)
        .ok_or_else(|| Problem::data(format!("animations[{index}]"), "does not exist"))?;
    let mut per_node: BTreeMap<usize, Vec<RawChannel>> = BTreeMap::new();
    let mut targets = std::collections::HashSet::new();
    let mut skipped = 0;
    for (c, channel) in animation.channels.iter().enumerate() {
        let at = format!("animations[{index}].channels[{c}]");
        let node = channel.target.node.value();
        let property = match channel.target.path {
            Checked::Valid(p) => p,
            Checked::Invalid => {
                warnings.push(WarningKind::Repaired, &at, "invalid target path: channel skipped");
                skipped += 1;
                continue;
            }
        };
        if node >= root.nodes.len() {
            warnings.push(
                WarningKind::Repaired,
                &at,
                format!("target node {node} does not exist: channel skipped"),
            );
            skipped += 1;
            continue;
        }
        if !targets.insert((node, property as u32)) {
            warnings.push(
                WarningKind::Repaired,
                &at,
                format!("a second channel on node {node}'s {property:?}: the later one wins"),
            );
        }
        if root.nodes[node].matrix.is_some() && property != JsonProperty::MorphTargetWeights {
            warnings.push(
                WarningKind::Repaired,
                &at,
                format!("node {node} has a matrix; the animation replaces its decomposed {property:?}"),
            );
        }
        match read_channel(
            root,
            buffers,
            animation,
            channel.sampler.value(),
            (node, property),
            &at,
            budget,
            warnings,
        )? {
            Some(raw) => per_node.entry(node).or_default().push(raw),
            None => skipped += 1,
        }
    }
    let duration = per_node.values().flatten().map(RawChannel::end).fold(0.0, f64::max);
    let name = animation.name.clone();
    let mut clips = Vec::new();
    let mut channels = 0;
    for (node, mut raws) in per_node {
        if let Some(longest) = raws.iter_mut().max_by(|a, b| a.end().total_cmp(&b.end())) {
            longest.pad_to(duration);
        }
        let mut built = Vec::new();
        let mut weights = None;
        for raw in raws {
            let result = match raw.keys {
                RawKeys::Transform(keys) => Channel::new(raw.times, keys, raw.interpolation).map(|c| built.push(c)),
                RawKeys::Weights { values, targets } => {
                    WeightsChannel::new(raw.times, values, targets, raw.interpolation).map(|c| weights = Some(c))
                }
            };
            if let Err(e) = result {
                warnings.push(
                    WarningKind::Repaired,
                    format!("animations[{index}]"),
                    format!("node {node}: {e}: channel skipped"),
                );
                skipped += 1;
            }
        }
        channels += built.len() + usize::from(weights.is_some());
        if !built.is_empty() || weights.is_some() {
            let label = format!(
                "{}/node {node}",
                name.clone().unwrap_or_else(|| format!("animation {index}"))
            );
            let clip = AnimationClip::new(label, built);
            let clip = match weights {
                Some(w) => clip.with_weights(w),
                None => clip,
            };
            clips.push((node, Arc::new(clip)));
        }
    }
    Ok(AnimationDesc {
        name,
        duration,
        clips,
        channels,
        skipped,
    })
}

#[allow(clippy::too_many_arguments)]
fn read_channel(
    root: &Root,
    buffers: &[Vec<u8>],
    animation: &gltf::json::Animation,
    sampler: usize,
    (node, property): (usize, JsonProperty),
    at: &str,
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<Option<RawChannel>, Problem> {
    let Some(sampler) = animation.samplers.get(sampler) else {
        warnings.push(WarningKind::Repaired, at, "its sampler does not exist: channel skipped");
        return Ok(None);
    };
    let interpolation = match sampler.interpolation {
        Checked::Valid(JsonInterpolation::Step) => Interpolation::Step,
        Checked::Valid(JsonInterpolation::Linear) => Interpolation::Linear,
        Checked::Valid(JsonInterpolation::CubicSpline) => Interpolation::CubicSpline,
        Checked::Invalid => {
            warnings.push(WarningKind::Repaired, at, "invalid interpolation: channel skipped");
            return Ok(None);
        }
    };
    let input = accessor::read(root, buffers, sampler.input.value(), budget)?;
    if input.components != 1 || input.component_type != ComponentType::F32 {
        warnings.push(
            WarningKind::Repaired,
            at,
            "sampler input is not SCALAR FLOAT: channel skipped",
        );
        return Ok(None);
    }
    let times = input.data;
    if times.first().is_some_and(|&t| t < 0.0) {
        warnings.push(
            WarningKind::Data,
            at,
            "keyframe times before 0: glint plays them as they are",
        );
    }
    let output = accessor::read(root, buffers, sampler.output.value(), budget)?;
    if property == JsonProperty::MorphTargetWeights {
        return Ok(weights_channel(root, node, times, output, interpolation, at, warnings));
    }
    let want = if property == JsonProperty::Rotation { 4 } else { 3 };
    let float_only = property != JsonProperty::Rotation;
    let type_ok = output.components == want
        && (output.component_type == ComponentType::F32 || (!float_only && output.normalized));
    if !type_ok {
        warnings.push(
            WarningKind::Repaired,
            at,
            format!("sampler output is not VEC{want} of the allowed component types: channel skipped"),
        );
        return Ok(None);
    }
    let keys = RawKeys::Transform(match property {
        JsonProperty::Translation => Keys::Translation(output.elements::<3>().map(DVec3::from_array).collect()),
        JsonProperty::Scale => Keys::Scale(output.elements::<3>().map(DVec3::from_array).collect()),
        _ => {
            let q: Vec<DQuat> = output.elements::<4>().map(DQuat::from_array).collect();
            let is_value = |i: usize| interpolation != Interpolation::CubicSpline || i % 3 == 1;
            if q.iter()
                .enumerate()
                .any(|(i, q)| is_value(i) && (q.length() - 1.0).abs() > 1e-3)
            {
                warnings.push(
                    WarningKind::Repaired,
                    at,
                    "rotation keys are not unit quaternions: normalised",
                );
            }
            Keys::Rotation(q)
        }
    });
    Ok(Some(RawChannel {
        times,
        keys,
        interpolation,
    }))
}

/// A `weights` channel of node `node`: SCALAR output of FLOAT or normalized integers, as many values per key as
/// the node's mesh has morph targets (checked when the channel is built).
fn weights_channel(
    root: &Root,
    node: usize,
    times: Vec<f64>,
    output: accessor::Values,
    interpolation: Interpolation,
    at: &str,
    warnings: &mut Warnings,
) -> Option<RawChannel> {
    let targets = root.nodes[node]
        .mesh
        .map_or(0, |m| crate::mesh::morph_target_count(root, m.value()));
    if targets == 0 {
        warnings.push(
            WarningKind::Repaired,
            at,
            format!("node {node} has no mesh with morph targets: weights channel skipped"),
        );
        return None;
    }
    let type_ok = output.components == 1 && (output.component_type == ComponentType::F32 || output.normalized);
    if !type_ok {
        warnings.push(
            WarningKind::Repaired,
            at,
            "sampler output is not SCALAR of FLOAT or normalized integers: weights channel skipped",
        );
        return None;
    }
    Some(RawChannel {
        times,
        keys: RawKeys::Weights {
            values: output.data,
            targets,
        },
        interpolation,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn translation_at(channel: Channel, t: f64) -> DVec3 {
        let mut transform = glint_scene::Transform::IDENTITY;
        AnimationClip::new("test", vec![channel]).apply(t, &mut transform);
        transform.translation
    }

    #[test]
    fn padding_holds_the_last_value_until_the_animation_ends() {
        let mut raw = RawChannel {
            times: vec![0.0, 1.0],
            keys: RawKeys::Transform(Keys::Translation(vec![DVec3::ZERO, DVec3::X])),
            interpolation: Interpolation::Linear,
        };
        raw.pad_to(3.0);
        let RawKeys::Transform(keys) = raw.keys else {
            unreachable!()
        };
        let c = Channel::new(raw.times, keys, raw.interpolation).unwrap();
        assert_eq!(c.end(), 3.0);
        for t in [1.0, 2.0, 3.0] {
            assert_eq!(translation_at(c.clone(), t), DVec3::X, "t = {t}");
        }
    }

    #[test]
    fn weights_padding_holds_the_last_weights_step_linear_and_cubic() {
        for interpolation in [Interpolation::Linear, Interpolation::CubicSpline] {
            let values = if interpolation == Interpolation::Linear {
                vec![0.0, 1.0, 0.25, 0.75]
            } else {
                vec![0.0, 0.0, 0.0, 1.0, 9.0, 9.0, 7.0, 7.0, 0.25, 0.75, 3.0, 3.0]
            };
            let mut raw = RawChannel {
                times: vec![0.0, 1.0],
                keys: RawKeys::Weights { values, targets: 2 },
                interpolation,
            };
            raw.pad_to(2.0);
            let RawKeys::Weights { values, targets } = raw.keys else {
                unreachable!()
            };
            let c = WeightsChannel::new(raw.times, values, targets, interpolation).unwrap();
            for t in [1.0, 1.5, 2.0] {
                let mut w = [0.0; 2];
                c.sample(t, &mut w);
                assert_eq!(w, [0.25, 0.75], "{interpolation:?} t = {t}");
            }
        }
    }

    #[test]
    fn cubic_padding_is_flat_after_the_last_key() {
        let v = |x: f64| DVec3::new(x, 0.0, 0.0);
        let mut raw = RawChannel {
            times: vec![0.0, 1.0],
            keys: RawKeys::Transform(Keys::Translation(vec![v(0.0), v(0.0), v(5.0), v(-3.0), v(1.0), v(7.0)])),
            interpolation: Interpolation::CubicSpline,
        };
        raw.pad_to(2.0);
        let RawKeys::Transform(keys) = raw.keys else {
            unreachable!()
        };
        let c = Channel::new(raw.times, keys, raw.interpolation).unwrap();
        for t in [1.0, 1.3, 1.7, 2.0] {
            assert_eq!(translation_at(c.clone(), t), v(1.0), "t = {t}");
        }
    }
}
