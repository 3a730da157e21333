//! Frame statistics over the last frames: where each frame's CPU time went and the GPU pass time, for the plot.

use std::collections::VecDeque;
use std::time::Duration;

use glint_render::FrameStats;

/// How many frames the plot shows.
pub const HISTORY: usize = 120;

/// One frame's costs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrameSample {
    /// `App::update`: the user's and the motion systems.
    pub update: Duration,
    /// The user interface: building the panels, tessellating, recording its pass.
    pub ui: Duration,
    /// What the renderer measured: extraction, upload, encoding, the GPU pass.
    pub render: FrameStats,
}

impl FrameSample {
    /// The CPU time of the frame: update + extraction + upload + encoding + UI.
    pub fn cpu(&self) -> Duration {
        self.update + self.render.cpu() + self.ui
    }
}

/// The last [`HISTORY`] frames, oldest first.
#[derive(Debug, Clone, Default)]
pub struct StatsHistory {
    frames: VecDeque<FrameSample>,
}

impl StatsHistory {
    /// Records a frame, forgetting the oldest beyond [`HISTORY`].
    pub fn push(&mut self, sample: FrameSample) {
        if self.frames.len() == HISTORY {
            self.frames.pop_front();
        }
        self.frames.push_back(sample);
    }

    /// The frames, oldest first.
    pub fn frames(&self) -> impl ExactSizeIterator<Item = &FrameSample> {
        self.frames.iter()
    }

    /// The last frame, if any.
    pub fn last(&self) -> Option<&FrameSample> {
        self.frames.back()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_history_keeps_the_last_frames() {
        let mut history = StatsHistory::default();
        for i in 0..HISTORY + 5 {
            history.push(FrameSample {
                update: Duration::from_micros(i as u64),
                ..FrameSample::default()
            });
        }
        assert_eq!(history.frames().len(), HISTORY);
        assert_eq!(
            history.last().map(|f| f.update),
            Some(Duration::from_micros(HISTORY as u64 + 4))
        );
    }
}
