//! glTF animations → glint_motion clips: every channel on translation, rotation and scale, STEP, LINEAR and
//! CUBICSPLINE. Each glTF animation gives one `AnimationClip` per animated node.
//!
//! A glTF animation is one timeline over many nodes, while a glint clip loops over its own channels' length. So
//! that every node of a looping animation starts again together, each node's clip is padded to the whole
//! animation's duration: its longest channel gets one more key at the animation's end, holding its last value
//! (for CUBICSPLINE with zero tangents; the last key's out-tangent, which glTF ignores, is set to zero too).

use std::collections::BTreeMap;
use std::sync::Arc;

use glam::{DQuat, DVec3};
use glint_motion::AnimationClip;
use glint_motion::animation::{Channel, Interpolation, Keys};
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
    /// Channels left out (morph-target weights, or invalid ones; each has a warning).
    pub skipped: usize,
}

struct RawChannel {
    times: Vec<f64>,
    keys: Keys,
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
            Keys::Translation(v) | Keys::Scale(v) => hold(v, cubic, DVec3::ZERO),
            Keys::Rotation(v) => hold(v, cubic, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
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
            Checked::Valid(JsonProperty::MorphTargetWeights) => {
                warnings.push(
                    WarningKind::Unsupported,
                    &at,
                    "morph target weights are not animated: channel skipped",
                );
                skipped += 1;
                continue;
            }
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
        if root.nodes[node].matrix.is_some() {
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
            property,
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
        for raw in raws {
            match Channel::new(raw.times, raw.keys, raw.interpolation) {
                Ok(ch) => built.push(ch),
                Err(e) => {
                    warnings.push(
                        WarningKind::Repaired,
                        format!("animations[{index}]"),
                        format!("node {node}: {e}: channel skipped"),
                    );
                    skipped += 1;
                }
            }
        }
        channels += built.len();
        if !built.is_empty() {
            let label = format!(
                "{}/node {node}",
                name.clone().unwrap_or_else(|| format!("animation {index}"))
            );
            clips.push((node, Arc::new(AnimationClip::new(label, built))));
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
    property: JsonProperty,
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
    let keys = match property {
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
    };
    Ok(Some(RawChannel {
        times,
        keys,
        interpolation,
    }))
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
            keys: Keys::Translation(vec![DVec3::ZERO, DVec3::X]),
            interpolation: Interpolation::Linear,
        };
        raw.pad_to(3.0);
        let c = Channel::new(raw.times, raw.keys, raw.interpolation).unwrap();
        assert_eq!(c.end(), 3.0);
        for t in [1.0, 2.0, 3.0] {
            assert_eq!(translation_at(c.clone(), t), DVec3::X, "t = {t}");
        }
    }

    #[test]
    fn cubic_padding_is_flat_after_the_last_key() {
        let v = |x: f64| DVec3::new(x, 0.0, 0.0);
        let mut raw = RawChannel {
            times: vec![0.0, 1.0],
            keys: Keys::Translation(vec![v(0.0), v(0.0), v(5.0), v(-3.0), v(1.0), v(7.0)]),
            interpolation: Interpolation::CubicSpline,
        };
        raw.pad_to(2.0);
        let c = Channel::new(raw.times, raw.keys, raw.interpolation).unwrap();
        for t in [1.0, 1.3, 1.7, 2.0] {
            assert_eq!(translation_at(c.clone(), t), v(1.0), "t = {t}");
        }
    }
}
