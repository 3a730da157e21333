//! Keyframe animation of translation, rotation, scale and morph-target weights with glTF's STEP, LINEAR and
//! CUBICSPLINE interpolation.

mod channel;
mod player;
mod weights;

pub use channel::{AnimationError, Channel, Interpolation, Keys, Property};
pub use player::{AnimationClip, AnimationPlayer, PlayingClip, Repeat, play_animations};
pub use weights::WeightsChannel;
