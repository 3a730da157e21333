//! How a lighting result becomes a stored pixel.

use serde::{Deserialize, Serialize};

/// The output encoding of a camera's image.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum OutputEncoding {
    /// The lighting result, clamped to [0, 1], is stored as is (OpenGL fixed-function and WebGL behaviour).
    #[default]
    Classic,
    /// Colours and lighting are linear; the result is clamped and encoded with the sRGB transfer function.
    Srgb,
}

impl OutputEncoding {
    /// Encodes one clamped linear channel value in [0, 1] (alpha is never encoded).
    pub fn encode(self, value: f64) -> f64 {
        let v = if value.is_nan() { 0.0 } else { value.clamp(0.0, 1.0) };
        match self {
            Self::Classic => v,
            Self::Srgb => {
                if v <= 0.003_130_8 {
                    12.92 * v
                } else {
                    1.055 * v.powf(1.0 / 2.4) - 0.055
                }
            }
        }
    }

    /// Encodes and quantises a channel to 8 bits, rounding to nearest as unorm render targets do.
    pub fn to_u8(self, value: f64) -> u8 {
        (self.encode(value) * 255.0).round() as u8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_encoding_matches_the_standard_at_known_points() {
        assert_eq!(OutputEncoding::Srgb.to_u8(0.0), 0);
        assert_eq!(OutputEncoding::Srgb.to_u8(1.0), 255);
        assert_eq!(OutputEncoding::Srgb.to_u8(0.215_860_5), 128);
        assert_eq!(OutputEncoding::Classic.to_u8(0.5), 128);
        assert_eq!(OutputEncoding::Classic.to_u8(f64::NAN), 0);
        assert_eq!(OutputEncoding::Classic.to_u8(7.0), 255);
    }
}
