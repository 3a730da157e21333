//! Scene time: real, fixed-step or set by hand, so that tests and headless renders step a scene deterministically.

use std::time::Instant;

use bevy_ecs::prelude::*;

/// How [`SceneTime`] advances each `App::update`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TimeStep {
    /// By the wall-clock time since the previous update (zero on the first).
    Real,
    /// By a fixed number of seconds per update.
    Fixed(f64),
    /// Not at all: only [`SceneTime::set_elapsed`] moves it.
    Manual,
}

/// The time animations and procedural motions are evaluated at, in seconds.
#[derive(Resource, Debug, Clone)]
pub struct SceneTime {
    elapsed: f64,
    delta: f64,
    step: TimeStep,
    last: Option<Instant>,
}

impl Default for SceneTime {
    fn default() -> Self {
        Self::new(TimeStep::Real)
    }
}

impl SceneTime {
    /// Time zero, advancing as `step` says.
    pub fn new(step: TimeStep) -> Self {
        Self {
            elapsed: 0.0,
            delta: 0.0,
            step,
            last: None,
        }
    }

    /// Seconds since the start.
    pub fn elapsed(&self) -> f64 {
        self.elapsed
    }

    /// Seconds the last update advanced.
    pub fn delta(&self) -> f64 {
        self.delta
    }

    /// How time advances.
    pub fn step(&self) -> TimeStep {
        self.step
    }

    /// Jumps to `seconds` (finite); the next update evaluates the scene there (plus its step, if not manual).
    pub fn set_elapsed(&mut self, seconds: f64) {
        if seconds.is_finite() {
            self.delta = seconds - self.elapsed;
            self.elapsed = seconds;
        }
    }

    /// Changes how time advances from the next update on.
    pub fn set_step(&mut self, step: TimeStep) {
        self.step = step;
        self.last = None;
    }
}

/// Advances [`SceneTime`] by its step.
///
/// Writes `SceneTime`. Schedule: `First`.
pub fn advance_scene_time(mut time: ResMut<SceneTime>) {
    let delta = match time.step {
        TimeStep::Manual => return,
        TimeStep::Fixed(dt) => dt,
        TimeStep::Real => {
            let now = Instant::now();
            let delta = time.last.map_or(0.0, |last| (now - last).as_secs_f64());
            time.last = Some(now);
            delta
        }
    };
    time.delta = delta;
    time.elapsed += delta;
}
