//! The three shading modes as the GPU pipelines compute them, on top of the f64 light model `glint_scene::shade`.

use glam::{DVec3, DVec4};
use glint_scene::{EyeLight, Material, ShadingMode, SurfacePoint, Viewer, shade};

use crate::clip::ClipVertex;

#[cfg(test)]
mod tests;

/// Everything one object's shading needs besides geometry: its material and mode, the camera's eye-space lights
/// and the scene's global ambient term.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ObjectShading<'a> {
    /// The object's material.
    pub material: &'a Material,
    /// Where the light model is evaluated.
    pub mode: ShadingMode,
    /// The lights, in eye space.
    pub lights: &'a [EyeLight],
    /// Global ambient RGBA.
    pub global_ambient: DVec4,
    /// Where the light model's viewer is.
    pub viewer: Viewer,
}

/// RGB and alpha clamped to [0, 1], as the classic pipeline clamps per-vertex colours (`clamp_colour` in WGSL).
fn clamp_colour(c: DVec4) -> DVec4 {
    c.clamp(DVec4::ZERO, DVec4::ONE)
}

/// `Σ weights[k] · values[k]`.
fn interpolate<T>(values: [T; 3], weights: [f64; 3]) -> T
where
    T: std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T> + Copy,
{
    values[0] * weights[0] + values[1] * weights[1] + values[2] * weights[2]
}

impl ObjectShading<'_> {
    /// The light model at an eye-space point and (unnormalised) normal, seen by the camera's viewer.
    fn lit(&self, position: DVec3, normal: DVec3) -> DVec4 {
        shade(
            &SurfacePoint {
                position,
                normal,
                view: self.viewer.direction(position),
            },
            self.material,
            self.lights,
            self.global_ambient,
        )
    }

    /// Gouraud's vertex colour: lit at the vertex, clamped; zero for the other modes, which do not use it.
    pub fn vertex_colour(&self, eye: DVec3, normal: DVec3) -> DVec4 {
        match self.mode {
            ShadingMode::Gouraud => clamp_colour(self.lit(eye, normal)),
            ShadingMode::Flat | ShadingMode::Phong => DVec4::ZERO,
        }
    }

    /// The normal a fragment is lit with: flipped on the back faces of a two-sided material.
    fn sided(&self, normal: DVec3, front_facing: bool) -> DVec3 {
        if self.material.two_sided() && !front_facing {
            -normal
        } else {
            normal
        }
    }

    /// Flat shading's triangle colour: lit once at the eye-space centroid of the (unclipped) triangle with its
    /// eye-space face normal (flipped for the back side of a two-sided material), clamped.
    pub fn flat_colour(&self, eye: [DVec3; 3], face_normal: DVec3, front_facing: bool) -> DVec4 {
        let centroid = (eye[0] + eye[1] + eye[2]) / 3.0;
        clamp_colour(self.lit(centroid, self.sided(face_normal, front_facing)))
    }

    /// A fragment's colour from the three (clipped) vertices of its screen triangle, its perspective-correct
    /// weights and the side it shows; `flat` gives the triangle's colour for a side.
    pub fn fragment_colour(
        &self,
        vertices: &[ClipVertex; 3],
        weights: [f64; 3],
        front_facing: bool,
        flat: &mut impl FnMut(bool) -> DVec4,
    ) -> DVec4 {
        match self.mode {
            ShadingMode::Flat => flat(front_facing),
            ShadingMode::Gouraud if self.material.two_sided() && !front_facing => {
                interpolate(vertices.map(|v| v.back_colour), weights)
            }
            ShadingMode::Gouraud => interpolate(vertices.map(|v| v.colour), weights),
            ShadingMode::Phong => self.lit(
                interpolate(vertices.map(|v| v.eye), weights),
                self.sided(interpolate(vertices.map(|v| v.normal), weights), front_facing),
            ),
        }
    }
}
