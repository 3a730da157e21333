//! Clips (channels on one entity) and the player that applies them at the scene time.

use std::sync::Arc;

use bevy_ecs::prelude::*;
use glint_scene::Transform;

use super::channel::{Channel, Sample};
use crate::SceneTime;

/// A named set of channels that animate one entity's `Transform`.
#[derive(Debug, Clone, PartialEq)]
pub struct AnimationClip {
    /// A name, for messages.
    pub name: String,
    channels: Vec<Channel>,
}

impl AnimationClip {
    /// A clip of `channels` (later channels on the same property win).
    pub fn new(name: impl Into<String>, channels: Vec<Channel>) -> Self {
        Self {
            name: name.into(),
            channels,
        }
    }

    /// The channels.
    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }

    /// The last keyframe time of any channel, seconds.
    pub fn duration(&self) -> f64 {
        self.channels.iter().map(Channel::end).fold(0.0, f64::max)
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

/// Samples every player's clips at the scene time and writes the entity's `Transform` where the value changed.
///
/// Reads `SceneTime`, `AnimationPlayer`; writes `Transform`. Set: [`crate::MotionSystems::Animate`].
pub fn play_animations(time: Res<SceneTime>, mut players: Query<(&AnimationPlayer, &mut Transform)>) {
    let t = time.elapsed();
    for (player, mut transform) in &mut players {
        let mut next = *transform;
        for playing in &player.clips {
            playing.clip.apply(playing.clip_time(t), &mut next);
        }
        if next != *transform {
            *transform = next;
        }
    }
}
