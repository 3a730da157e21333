//! The world-space bounding box of a scene in its rest pose, and a camera that frames it.

use glam::{DAffine3, DVec3};
use glint_scene::{Camera, CameraError, Transform};

use crate::document::GltfScene;

/// An axis-aligned box, world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// The low corner.
    pub min: DVec3,
    /// The high corner.
    pub max: DVec3,
}

impl Bounds {
    /// The centre.
    pub fn centre(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    /// Half the diagonal: the radius of a sphere around the box.
    pub fn radius(&self) -> f64 {
        (self.max - self.min).length() * 0.5
    }

    fn grow(self, p: DVec3) -> Self {
        Self {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }
}

impl GltfScene {
    /// The box around every drawable primitive of `scene` with every node at its rest transform (animations not
    /// applied); `None` when the scene draws nothing.
    pub fn bounds(&self, scene: usize) -> Option<Bounds> {
        let mut bounds: Option<Bounds> = None;
        let mut stack: Vec<(usize, DAffine3)> = self
            .scenes
            .get(scene)?
            .roots
            .iter()
            .map(|&r| (r, DAffine3::IDENTITY))
            .collect();
        while let Some((node, parent)) = stack.pop() {
            let desc = &self.nodes[node];
            let world = parent * desc.transform.to_affine();
            if let Some(m) = desc.mesh {
                for (mesh, _) in self.mesh_primitives(m) {
                    for p in mesh.positions() {
                        let q = world.transform_point3(p.as_dvec3());
                        bounds = Some(match bounds {
                            Some(b) => b.grow(q),
                            None => Bounds { min: q, max: q },
                        });
                    }
                }
            }
            stack.extend(desc.children.iter().map(|&c| (c, world)));
        }
        bounds
    }
}

/// A perspective camera (vertical field of view 45°) and its pose, looking at `bounds` from the front (+Z) and a
/// little above, far enough back that the bounding sphere fits the narrower side of the image.
pub fn framing_camera(bounds: &Bounds, width: u32, height: u32) -> Result<(Camera, Transform), CameraError> {
    let fov_y = 45f64.to_radians();
    let radius = bounds.radius().max(1e-6);
    let aspect = f64::from(width) / f64::from(height);
    let half = (fov_y * 0.5).tan().atan().min((aspect * (fov_y * 0.5).tan()).atan());
    let distance = radius / half.sin() * 1.05;
    let direction = DVec3::new(0.0, 0.35, 1.0).normalize();
    let centre = bounds.centre();
    let eye = centre + direction * distance;
    let near = (distance - radius * 1.5).max(distance * 1e-3);
    let far = distance + radius * 1.5;
    let camera = Camera::perspective(fov_y, near, far, width, height)?;
    let pose = Transform::looking_at(eye, centre, DVec3::Y).unwrap_or(Transform::from_translation(eye));
    Ok((camera, pose))
}
