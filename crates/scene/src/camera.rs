//! Cameras: a perspective or orthographic projection and an image size. The camera's pose is its entity's `Transform`
//! (looking along local −Z with +Y up, as in OpenGL), so cameras animate and parent like anything else.

use bevy_ecs::component::Component;
use glam::{DMat4, DVec4};
use thiserror::Error;

use crate::OutputEncoding;
use crate::detail::{Detail, DetailError};

/// A bad camera parameter.
#[derive(Debug, Error, PartialEq)]
pub enum CameraError {
    /// The vertical field of view is not in (0, π) radians.
    #[error("field of view {0} rad is not in (0, π)")]
    FieldOfView(f64),
    /// The clip planes are not 0 < near < far, finite.
    #[error("clip planes near = {near}, far = {far} do not satisfy 0 < near < far < ∞")]
    ClipPlanes {
        /// The near plane distance.
        near: f64,
        /// The far plane distance.
        far: f64,
    },
    /// The image size has a zero side or is over 16384 pixels.
    #[error("image size {width}×{height} is not within 1..=16384 on each side")]
    ImageSize {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// The background colour is not finite.
    #[error("background colour is not finite")]
    Background,
    /// Multisampling other than 1 (off) or 4 samples per pixel.
    #[error("MSAA of {0} samples: only 1 (off) and 4 are offered")]
    Msaa(u32),
    /// An orthographic half-width or half-height is not finite and positive.
    #[error("orthographic magnification xmag = {xmag}, ymag = {ymag} must be finite and positive")]
    Magnification {
        /// Half the view volume's width, scene units.
        xmag: f64,
        /// Half the view volume's height, scene units.
        ymag: f64,
    },
    /// A detail setting that is not valid (a `MaxError` bound that is not finite and positive).
    #[error(transparent)]
    Detail(#[from] DetailError),
}

/// How a camera projects eye space onto its image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Projection {
    /// A pinhole camera with a vertical field of view, radians; the horizontal one follows from the image's aspect.
    Perspective {
        /// Vertical field of view, radians, in (0, π).
        fov_y: f64,
    },
    /// A parallel projection of the box |x| ≤ xmag, |y| ≤ ymag in front of the camera (glTF's orthographic
    /// camera): the image shows exactly that box, stretched if its aspect differs from the image's.
    Orthographic {
        /// Half the width of the view volume, scene units.
        xmag: f64,
        /// Half the height of the view volume, scene units.
        ymag: f64,
    },
}

/// Where the light model's viewer is, for a camera.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Viewer {
    /// At the eye: v points from each surface point towards the eye-space origin (OpenGL's local viewer).
    #[default]
    Local,
    /// Infinitely far along +Z: v = (0, 0, 1) in eye space everywhere (OpenGL's default).
    Infinite,
}

impl Viewer {
    /// The unit-or-zero-normalisable direction towards the viewer from eye-space point `p`.
    pub fn direction(self, p: glam::DVec3) -> glam::DVec3 {
        match self {
            Self::Local => -p,
            Self::Infinite => glam::DVec3::Z,
        }
    }
}

/// Largest accepted image side, in pixels.
pub const MAX_IMAGE_SIDE: u32 = 16_384;

/// A perspective or orthographic camera and the image it renders to.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    projection: Projection,
    near: f64,
    far: f64,
    width: u32,
    height: u32,
    encoding: OutputEncoding,
    background: DVec4,
    viewer: Viewer,
    msaa: u32,
    detail: Detail,
}

impl Camera {
    /// A perspective camera with vertical field of view `fov_y` (radians), clip distances `near` < `far` (scene
    /// units, both positive) and an image of `width`×`height` pixels; classic encoding, black opaque background.
    pub fn perspective(fov_y: f64, near: f64, far: f64, width: u32, height: u32) -> Result<Self, CameraError> {
        if !(fov_y > 0.0 && fov_y < std::f64::consts::PI) {
            return Err(CameraError::FieldOfView(fov_y));
        }
        if !(near > 0.0 && far > near && far.is_finite()) {
            return Err(CameraError::ClipPlanes { near, far });
        }
        check_size(width, height)?;
        Ok(Self::checked(
            Projection::Perspective { fov_y },
            near,
            far,
            width,
            height,
            Viewer::Local,
        ))
    }

    /// An orthographic camera showing the box |x| ≤ `xmag`, |y| ≤ `ymag` (scene units, both positive) between the
    /// clip distances `near` < `far` (0 ≤ near, far finite) on an image of `width`×`height` pixels; classic
    /// encoding, black opaque background. Its viewer is at infinity ([`Viewer::Infinite`]): the eye of a parallel
    /// projection is infinitely far away, so v = (0, 0, 1) everywhere.
    pub fn orthographic(
        xmag: f64,
        ymag: f64,
        near: f64,
        far: f64,
        width: u32,
        height: u32,
    ) -> Result<Self, CameraError> {
        if !(xmag > 0.0 && ymag > 0.0 && xmag.is_finite() && ymag.is_finite()) {
            return Err(CameraError::Magnification { xmag, ymag });
        }
        if !(near >= 0.0 && far > near && far.is_finite()) {
            return Err(CameraError::ClipPlanes { near, far });
        }
        check_size(width, height)?;
        Ok(Self::checked(
            Projection::Orthographic { xmag, ymag },
            near,
            far,
            width,
            height,
            Viewer::Infinite,
        ))
    }

    /// A camera from already checked parameters: classic encoding, black opaque background, no MSAA.
    fn checked(projection: Projection, near: f64, far: f64, width: u32, height: u32, viewer: Viewer) -> Self {
        Self {
            projection,
            near,
            far,
            width,
            height,
            encoding: OutputEncoding::Classic,
            background: DVec4::new(0.0, 0.0, 0.0, 1.0),
            viewer,
            msaa: 1,
            detail: Detail::Fixed,
        }
    }

    /// This camera with another output encoding.
    pub fn with_encoding(self, encoding: OutputEncoding) -> Self {
        Self { encoding, ..self }
    }

    /// This camera drawing with `samples` samples per pixel: 1 (no multisampling, the default) or 4 (4× MSAA,
    /// resolved into the image: smooth silhouettes, interiors shaded once per pixel as without it).
    pub fn with_msaa(self, samples: u32) -> Result<Self, CameraError> {
        if samples != 1 && samples != 4 {
            return Err(CameraError::Msaa(samples));
        }
        Ok(Self { msaa: samples, ..self })
    }

    /// This camera choosing analytic primitives' tessellation by `detail` (default [`Detail::Fixed`]: meshes as
    /// given); a `MaxError` bound must be finite and > 0.
    pub fn with_detail(self, detail: Detail) -> Result<Self, CameraError> {
        Ok(Self {
            detail: detail.checked()?,
            ..self
        })
    }

    /// How this camera picks analytic primitives' tessellation.
    pub fn detail(&self) -> Detail {
        self.detail
    }

    /// Samples per pixel: 1 or 4.
    pub fn msaa(&self) -> u32 {
        self.msaa
    }

    /// This camera with the light model's viewer local (the default) or at infinity.
    pub fn with_viewer(self, viewer: Viewer) -> Self {
        Self { viewer, ..self }
    }

    /// Where the light model's viewer is.
    pub fn viewer(&self) -> Viewer {
        self.viewer
    }

    /// This camera with another clear colour (RGBA, in the output's linear space).
    pub fn with_background(self, background: DVec4) -> Result<Self, CameraError> {
        if !background.is_finite() {
            return Err(CameraError::Background);
        }
        Ok(Self { background, ..self })
    }

    /// This camera rendering another image size; the field of view stays vertical.
    pub fn with_size(self, width: u32, height: u32) -> Result<Self, CameraError> {
        check_size(width, height)?;
        Ok(Self { width, height, ..self })
    }

    /// The kind of projection and its parameters.
    pub fn kind(&self) -> Projection {
        self.projection
    }

    /// Vertical field of view, radians, of a perspective camera; `None` for an orthographic one.
    pub fn fov_y(&self) -> Option<f64> {
        match self.projection {
            Projection::Perspective { fov_y } => Some(fov_y),
            Projection::Orthographic { .. } => None,
        }
    }

    /// Near clip distance, scene units.
    pub fn near(&self) -> f64 {
        self.near
    }

    /// Far clip distance, scene units.
    pub fn far(&self) -> f64 {
        self.far
    }

    /// Image width, pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Image height, pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The output encoding.
    pub fn encoding(&self) -> OutputEncoding {
        self.encoding
    }

    /// The clear colour, RGBA.
    pub fn background(&self) -> DVec4 {
        self.background
    }

    /// Width over height.
    pub fn aspect(&self) -> f64 {
        f64::from(self.width) / f64::from(self.height)
    }

    /// The projection from eye space (right-handed, looking down −Z) to wgpu clip space (depth in [0, 1]): the
    /// perspective one, or for an orthographic camera x/xmag, y/ymag and depth (−z − near)/(far − near), w = 1.
    pub fn projection(&self) -> DMat4 {
        // wgpu clip space is the D3D one: y up, depth in [0, 1].
        match self.projection {
            Projection::Perspective { fov_y } => {
                glam::dcamera::rh::proj::directx::perspective(fov_y, self.aspect(), self.near, self.far)
            }
            Projection::Orthographic { xmag, ymag } => {
                let depth = 1.0 / (self.near - self.far);
                DMat4::from_cols(
                    DVec4::new(1.0 / xmag, 0.0, 0.0, 0.0),
                    DVec4::new(0.0, 1.0 / ymag, 0.0, 0.0),
                    DVec4::new(0.0, 0.0, depth, 0.0),
                    DVec4::new(0.0, 0.0, self.near * depth, 1.0),
                )
            }
        }
    }
}

fn check_size(width: u32, height: u32) -> Result<(), CameraError> {
    if width == 0 || height == 0 || width > MAX_IMAGE_SIDE || height > MAX_IMAGE_SIDE {
        return Err(CameraError::ImageSize { width, height });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_are_rejected() {
        assert!(Camera::perspective(0.0, 0.1, 10.0, 64, 64).is_err());
        assert!(Camera::perspective(1.0, 1.0, 1.0, 64, 64).is_err(), "near = far");
        assert!(Camera::perspective(1.0, -1.0, 1.0, 64, 64).is_err());
        assert!(Camera::perspective(1.0, 0.1, f64::INFINITY, 64, 64).is_err());
        assert!(Camera::perspective(1.0, 0.1, 10.0, 0, 64).is_err());
        assert!(Camera::perspective(f64::NAN, 0.1, 10.0, 64, 64).is_err());
    }

    #[test]
    fn orthographic_projection_maps_the_view_box_to_clip_space() {
        let c = Camera::orthographic(2.0, 0.5, 0.1, 10.0, 128, 64).unwrap();
        assert_eq!(c.viewer(), Viewer::Infinite);
        assert_eq!(c.fov_y(), None);
        let p = c.projection();
        let corner = p * DVec4::new(2.0, -0.5, -0.1, 1.0);
        assert!((corner - DVec4::new(1.0, -1.0, 0.0, 1.0)).length() < 1e-12, "{corner}");
        let far = p * DVec4::new(-2.0, 0.5, -10.0, 1.0);
        assert!((far - DVec4::new(-1.0, 1.0, 1.0, 1.0)).length() < 1e-12, "{far}");
        assert!(Camera::orthographic(0.0, 1.0, 0.1, 1.0, 8, 8).is_err());
        assert!(Camera::orthographic(1.0, f64::INFINITY, 0.1, 1.0, 8, 8).is_err());
        assert!(Camera::orthographic(1.0, 1.0, 1.0, 1.0, 8, 8).is_err());
        assert!(
            Camera::orthographic(1.0, 1.0, 0.0, 1.0, 8, 8).is_ok(),
            "near 0 is fine without perspective"
        );
    }

    #[test]
    fn projection_maps_near_and_far_to_depth_zero_and_one() {
        let c = Camera::perspective(1.0, 0.5, 20.0, 128, 64).unwrap();
        let p = c.projection();
        let near = p * DVec4::new(0.0, 0.0, -0.5, 1.0);
        let far = p * DVec4::new(0.0, 0.0, -20.0, 1.0);
        assert!((near.z / near.w).abs() < 1e-12);
        assert!((far.z / far.w - 1.0).abs() < 1e-12);
    }
}
