//! The per-object shading mode.

use bevy_ecs::component::Component;
use serde::{Deserialize, Serialize};

/// Where the light model is evaluated for an object.
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize)]
pub enum ShadingMode {
    /// Once per triangle, at its centroid with its face normal: one colour per polygon.
    Flat,
    /// Once per vertex with the vertex normal; colours are interpolated across the triangle.
    Gouraud,
    /// Once per fragment with the interpolated, re-normalised normal and eye-space position.
    #[default]
    Phong,
}

impl ShadingMode {
    /// All modes, in the order flat, Gouraud, Phong.
    pub const ALL: [Self; 3] = [Self::Flat, Self::Gouraud, Self::Phong];

    /// The lower-case name used on the command line and in file names.
    pub fn name(self) -> &'static str {
        match self {
            Self::Flat => "flat",
            Self::Gouraud => "gouraud",
            Self::Phong => "phong",
        }
    }
}
