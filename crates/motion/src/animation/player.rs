//! Clips (channels on one entity) and the player that applies them at the scene time.

use std::sync::Arc;

use bevy_ecs::prelude::*;
use glint_scene::Transform;

use super::channel::{Channel, Sample};
use super::weights::WeightsChannel;
use crate::SceneTime;
use crate::deform::MorphWeights;

/// A named set of channels that animate one entity's `Transform` and, optionally, its [`MorphWeights`].
#[derive(Debug, Clone, PartialEq)]
pub struct AnimationClip {
    /// A name, for messages.
    pub name: String,
    channels: Vec<Channel>,
    weights: Option<WeightsChannel>,
}

impl AnimationClip {
    /// A clip of `channels` (later channels on the same property win).
    pub fn new(name: impl Into<String>, channels: Vec<Channel>) -> Self {
        Self {
            name: name.into(),
            channels,
            weights: None,
        }
    }

    /// This clip also driving the entity's morph-target weights (a `weights` channel replaces any earlier one).
    pub fn with_weights(self, weights: WeightsChannel) -> Self {
        Self {
            weights: Some(weights),
            ..self
        }
    }

    /// The morph-target weights channel, if the clip has one.
    pub fn weights(&self) -> Option<&WeightsChannel> {
        self.weights.as_ref()
    }

    /// The channels.
    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }

    /// The last keyframe time of any channel, seconds.
    pub fn duration(&self) -> f64 {
        let weights = self.weights.as_ref().map_or(0.0, WeightsChannel::end);
        self.channels.iter().map(Channel::end).fold(weights, f64::max)
    }

    /// Writes the clip's values at clip time `t` (seconds) into `transform`.
    pub fn apply(&self, t: f64, transform: &mut Transform) {
        for channel in &self.channels {
            match channel.sample(t) {
                Sample::Translation(v) => transform.translation = v,
                Sample::Rotation(q) => transform.rotation = q,
                Sample::Scale(v) => transform.scale = v,
            }
        }
    }

    /// Writes the clip's morph-target weights at clip time `t` (seconds) into `weights` (nothing when the clip
    /// has no weights channel; a channel with fewer targets than `weights` leaves the others as they are).
    pub fn apply_weights(&self, t: f64, weights: &mut MorphWeights) {
        if let Some(channel) = &self.weights {
            channel.sample(t, &mut weights.0);
        }
    }
}

/// What happens past a clip's end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Repeat {
    /// Hold the last keyframe.
    #[default]
    Clamp,
    /// Start again from time 0.
    Loop,
}

/// One clip being played.
#[derive(Debug, Clone)]
pub struct PlayingClip {
    /// The clip, shared between entities.
    pub clip: Arc<AnimationClip>,
    /// Scene time at which clip time 0 plays, seconds.
    pub start: f64,
    /// Clip seconds per scene second.
    pub speed: f64,
    /// Past the end: clamp or loop.
    pub repeat: Repeat,
}

impl PlayingClip {
    /// Plays `clip` from scene time 0 at normal speed.
    pub fn new(clip: Arc<AnimationClip>, repeat: Repeat) -> Self {
        Self {
            clip,
            start: 0.0,
            speed: 1.0,
            repeat,
        }
    }

    /// The clip time at scene time `t`.
    pub fn clip_time(&self, t: f64) -> f64 {
        let local = (t - self.start) * self.speed;
        let duration = self.clip.duration();
        match self.repeat {
            Repeat::Loop if duration > 0.0 => local.rem_euclid(duration),
            _ => local,
        }
    }
}

/// The clips playing on an entity, applied in order (a later clip overrides what an earlier one set).
#[derive(Component, Debug, Clone, Default)]
#[require(Transform)]
pub struct AnimationPlayer {
    /// The clips.
    pub clips: Vec<PlayingClip>,
}

impl AnimationPlayer {
    /// A player of one clip.
    pub fn playing(clip: Arc<AnimationClip>, repeat: Repeat) -> Self {
        Self {
            clips: vec![PlayingClip::new(clip, repeat)],
        }
    }
}

/// Samples every player's clips at the scene time and writes the entity's `Transform`, and its `MorphWeights`
/// where it has them and a clip animates them, where the value changed (so that an unchanged pose triggers no
/// propagation and no re-deformation).
///
/// Reads `SceneTime`, `AnimationPlayer`; writes `Transform`, `MorphWeights`. Set:
/// [`crate::MotionSystems::Animate`].
pub fn play_animations(
    time: Res<SceneTime>,
    mut players: Query<(&AnimationPlayer, &mut Transform, Option<&mut MorphWeights>)>,
) {
    let t = time.elapsed();
    for (player, mut transform, weights) in &mut players {
        let mut next = *transform;
        for playing in &player.clips {
            playing.clip.apply(playing.clip_time(t), &mut next);
        }
        if next != *transform {
            *transform = next;
        }
        let Some(mut weights) = weights else { continue };
        if player.clips.iter().all(|p| p.clip.weights().is_none()) {
            continue;
        }
        let mut next = weights.clone();
        for playing in &player.clips {
            playing.clip.apply_weights(playing.clip_time(t), &mut next);
        }
        if next != *weights {
            *weights = next;
        }
    }
}
