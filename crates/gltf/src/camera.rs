//! glTF cameras → glint cameras. Both look along the node's −Z with +Y up, so the node's transform is the pose.
//!
//! - perspective: `yfov` is the vertical field of view; `zfar` absent (an infinite far plane) becomes
//!   [`INFINITE_FAR_RATIO`] × `znear`, as glint's depth needs a finite far plane; `aspectRatio` is kept as the
//!   camera's preferred image aspect ([`CameraDesc::aspect`]) — the image size decides the aspect drawn.
//! - orthographic: `xmag` and `ymag` are the half-width and half-height of the view box
//!   ([`glint_scene::Camera::orthographic`]); its viewer is at infinity.

use glint_scene::Camera;
use gltf::json::camera::Type;
use gltf::json::validation::Checked;

/// far / near for a perspective camera whose file gives no far plane.
pub const INFINITE_FAR_RATIO: f64 = 1.0e5;

/// A camera of the file, before an image size is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraDesc {
    /// Its name in the file, if any (kept in the scene's node list).
    pub projection: CameraProjection,
    /// Near clip distance.
    pub near: f64,
    /// Far clip distance (finite).
    pub far: f64,
}

/// The projection part of a file's camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CameraProjection {
    /// Vertical field of view (radians) and the file's aspect ratio, if given.
    Perspective {
        /// Vertical field of view, radians.
        fov_y: f64,
        /// Width over height, if the file gives one.
        aspect: Option<f64>,
    },
    /// Half-width and half-height of the view box.
    Orthographic {
        /// Half-width, scene units.
        xmag: f64,
        /// Half-height, scene units.
        ymag: f64,
    },
}

impl CameraDesc {
    /// The image aspect (width / height) the file prefers: `aspectRatio`, or xmag/ymag for orthographic cameras.
    pub fn aspect(&self) -> Option<f64> {
        match self.projection {
            CameraProjection::Perspective { aspect, .. } => aspect,
            CameraProjection::Orthographic { xmag, ymag } => Some(xmag / ymag),
        }
    }

    /// The glint camera rendering a `width`×`height` image.
    pub fn camera(&self, width: u32, height: u32) -> Result<Camera, glint_scene::CameraError> {
        match self.projection {
            CameraProjection::Perspective { fov_y, .. } => {
                Camera::perspective(fov_y, self.near, self.far, width, height)
            }
            CameraProjection::Orthographic { xmag, ymag } => {
                Camera::orthographic(xmag, ymag, self.near, self.far, width, height)
            }
        }
    }
}

/// Converts camera JSON; `Err` says why it cannot be used (it is then left out with a warning).
pub(crate) fn convert(camera: &gltf::json::Camera) -> Result<CameraDesc, String> {
    let desc = match camera.type_ {
        Checked::Valid(Type::Perspective) => {
            let p = camera
                .perspective
                .as_ref()
                .ok_or("type is perspective but there is no perspective object")?;
            let near = f64::from(p.znear);
            let far = match p.zfar {
                Some(f) => f64::from(f),
                None => near * INFINITE_FAR_RATIO,
            };
            let aspect = p.aspect_ratio.map(f64::from);
            if aspect.is_some_and(|a| !(a.is_finite() && a > 0.0)) {
                return Err(format!("aspectRatio {aspect:?} is not positive"));
            }
            CameraDesc {
                projection: CameraProjection::Perspective {
                    fov_y: f64::from(p.yfov),
                    aspect,
                },
                near,
                far,
            }
        }
        Checked::Valid(Type::Orthographic) => {
            let o = camera
                .orthographic
                .as_ref()
                .ok_or("type is orthographic but there is no orthographic object")?;
            // glTF allows negative magnifications only as a mistake; its validator reports zero ones.
            CameraDesc {
                projection: CameraProjection::Orthographic {
                    xmag: f64::from(o.xmag).abs(),
                    ymag: f64::from(o.ymag).abs(),
                },
                near: f64::from(o.znear),
                far: f64::from(o.zfar),
            }
        }
        Checked::Invalid => return Err("invalid type".into()),
    };
    // Check every parameter now, with a placeholder image size, so that spawning cannot fail.
    desc.camera(1, 1).map_err(|e| e.to_string())?;
    Ok(desc)
}
