//! Error-bounded detail: a camera's [`Detail`] setting asks for each analytic primitive ([`AnalyticPrimitive`])
//! to be drawn at the coarsest tessellation whose model error against the exact surface stays within a bound.
//! The error laws and the system that applies them live in `glint_motion::detail`; this module holds the data.

mod primitive;

use serde::{Deserialize, Serialize};
use thiserror::Error;

pub use primitive::{AnalyticPrimitive, DETAIL_LEVELS, PrimitiveShape, Tessellation};

/// How a camera picks the tessellation of analytic primitives.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum Detail {
    /// Meshes are drawn as given (the default).
    #[default]
    Fixed,
    /// Each [`AnalyticPrimitive`] is drawn at the coarsest cached tessellation whose largest per-pixel colour error
    /// against the exact surface (colour units: 1/255 is one step of an 8-bit image) stays within this bound,
    /// finite and > 0. The measured error is whole 8-bit steps, so the bound counts in whole steps (0.0039, 1/255
    /// to four places, is one step); a bound no level can meet (below one step; flat shading at tight bounds) is
    /// counted as unmet (`glint_motion::detail::DetailStats`). A sphere in Phong shading is drawn on its exact
    /// surface (each fragment lit, and given its depth, where its pixel's ray meets the sphere, with a hull that
    /// contains it), which meets any bound of a step or more at the least cost
    /// (`glint_motion::detail::exact_surface`).
    MaxError(f64),
}

/// A bad detail setting.
#[derive(Debug, Clone, Copy, Error, PartialEq)]
pub enum DetailError {
    /// The error bound is not finite and positive.
    #[error("detail: MaxError({0}) must be finite and > 0 (colour units, e.g. 0.0039 for 1/255)")]
    MaxError(f64),
}

impl Detail {
    /// `MaxError(bound)`, checked: `bound` (colour units) finite and > 0.
    pub fn max_error(bound: f64) -> Result<Self, DetailError> {
        Self::MaxError(bound).checked()
    }

    /// This setting if it is valid: `Fixed`, or a `MaxError` bound that is finite and > 0.
    pub fn checked(self) -> Result<Self, DetailError> {
        match self {
            Self::MaxError(bound) if !(bound > 0.0 && bound.is_finite()) => Err(DetailError::MaxError(bound)),
            valid => Ok(valid),
        }
    }

    /// The error bound, colour units, of a valid `MaxError`; `None` for `Fixed` (or an unchecked bad bound).
    pub fn bound(self) -> Option<f64> {
        match self {
            Self::MaxError(bound) if bound > 0.0 && bound.is_finite() => Some(bound),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_bounds_are_refused_and_good_ones_kept() {
        for bad in [0.0, -1.0 / 255.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let error = Detail::max_error(bad).unwrap_err();
            assert!(error.to_string().contains("finite and > 0"), "{error}");
            assert_eq!(Detail::MaxError(bad).bound(), None);
        }
        assert_eq!(Detail::max_error(1.0 / 255.0), Ok(Detail::MaxError(1.0 / 255.0)));
        assert_eq!(Detail::MaxError(0.5).bound(), Some(0.5));
        assert_eq!(Detail::Fixed.checked(), Ok(Detail::Fixed));
        assert_eq!(Detail::default(), Detail::Fixed);
    }
}
