//! Keyframe animation of translation, rotation and scale with glTF's STEP, LINEAR and CUBICSPLINE interpolation.

mod channel;
mod player;

pub use channel::{AnimationError, Channel, Interpolation, Keys, Property};
pub use player::{AnimationClip, AnimationPlayer, PlayingClip, Repeat, play_animations};
