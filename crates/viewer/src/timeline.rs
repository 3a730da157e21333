//! The timeline: the viewer drives the scene time by hand (play, pause, speed, scrub, loop), so that what the
//! viewport shows is a function of the timeline's time alone.

use bevy_ecs::{entity::Entity, world::World};
use glint_motion::{AnimationPlayer, Bob, Orbit, SceneTime, Spin, TimeStep};

/// The loop length when the scene has no clip: procedural motions run for ever, and ten seconds show them.
pub const DEFAULT_LENGTH: f64 = 10.0;

/// Play state of the scene time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timeline {
    /// Time advances with the wall clock (times `speed`).
    pub playing: bool,
    /// Scene seconds per wall-clock second.
    pub speed: f64,
    /// At the end, start again (or stop there).
    pub looping: bool,
    /// The scene time, seconds.
    pub time: f64,
}

impl Default for Timeline {
    fn default() -> Self {
        Self {
            playing: true,
            speed: 1.0,
            looping: true,
            time: 0.0,
        }
    }
}

impl Timeline {
    /// Advances by `wall_seconds` of the wall clock if playing, wrapping (or stopping) at `length`.
    pub fn advance(&mut self, wall_seconds: f64, length: f64) {
        if !self.playing || !wall_seconds.is_finite() {
            return;
        }
        self.time += wall_seconds * self.speed;
        if length > 0.0 && self.time > length {
            if self.looping {
                self.time = self.time.rem_euclid(length);
            } else {
                self.time = length;
                self.playing = false;
            }
        }
        if self.time < 0.0 {
            self.time = if self.looping {
                self.time.rem_euclid(length.max(1e-9))
            } else {
                0.0
            };
        }
    }
}

/// What animates in the scene: keyframe clips (entity, clip name, duration in seconds) and procedural motions
/// (entity, kind).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Motions {
    /// Keyframe clips playing on entities.
    pub clips: Vec<(Entity, String, f64)>,
    /// Procedural motions: "spin", "orbit", "bob".
    pub procedural: Vec<(Entity, &'static str)>,
}

impl Motions {
    /// Everything that animates in `world`.
    pub fn of(world: &mut World) -> Self {
        let mut motions = Self::default();
        for (entity, player) in world.query::<(Entity, &AnimationPlayer)>().iter(world) {
            for playing in &player.clips {
                motions
                    .clips
                    .push((entity, playing.clip.name.clone(), playing.clip.duration()));
            }
        }
        for (entity, _) in world.query::<(Entity, &Spin)>().iter(world) {
            motions.procedural.push((entity, "spin"));
        }
        for (entity, _) in world.query::<(Entity, &Orbit)>().iter(world) {
            motions.procedural.push((entity, "orbit"));
        }
        for (entity, _) in world.query::<(Entity, &Bob)>().iter(world) {
            motions.procedural.push((entity, "bob"));
        }
        motions.clips.sort_by_key(|c| c.0);
        motions.procedural.sort_by_key(|c| c.0);
        motions
    }

    /// Nothing animates.
    pub fn is_empty(&self) -> bool {
        self.clips.is_empty() && self.procedural.is_empty()
    }

    /// The timeline's length: the longest clip, or [`DEFAULT_LENGTH`].
    pub fn length(&self) -> f64 {
        self.clips
            .iter()
            .map(|c| c.2)
            .filter(|d| d.is_finite() && *d > 0.0)
            .fold(None, |m: Option<f64>, d| Some(m.map_or(d, |m| m.max(d))))
            .unwrap_or(DEFAULT_LENGTH)
    }
}

/// Sets the world's scene time to the timeline's (stepped by hand, so that nothing else moves it).
pub fn write_scene_time(world: &mut World, time: f64) {
    let mut scene_time = world.get_resource_or_insert_with(|| SceneTime::new(TimeStep::Manual));
    if scene_time.step() != TimeStep::Manual {
        scene_time.set_step(TimeStep::Manual);
    }
    if scene_time.elapsed() != time {
        scene_time.set_elapsed(time);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_timeline_loops_or_stops_at_its_length() {
        let mut t = Timeline::default();
        t.advance(2.5, 2.0);
        assert!((t.time - 0.5).abs() < 1e-12);
        t.looping = false;
        t.advance(3.0, 2.0);
        assert_eq!((t.time, t.playing), (2.0, false));
        t.advance(1.0, 2.0);
        assert_eq!(t.time, 2.0, "paused: time stays");
    }
}
