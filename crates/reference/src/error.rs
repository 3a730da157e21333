//! What can go wrong when rendering a reference image or comparing images.

use bevy_ecs::entity::Entity;
use thiserror::Error;

/// A reference render or comparison that cannot be done.
#[derive(Debug, Error, PartialEq)]
pub enum ReferenceError {
    /// The image would take more memory than the reference renderer's budget
    /// ([`crate::image::MAX_REFERENCE_IMAGE_BYTES`]).
    #[error(
        "a {width}×{height} reference image takes {bytes} bytes ({} bytes a pixel in f64), over the reference renderer's budget of {budget} bytes",
        crate::image::BYTES_PER_PIXEL
    )]
    ImageTooLarge {
        /// Width, pixels.
        width: u32,
        /// Height, pixels.
        height: u32,
        /// What it would take.
        bytes: u64,
        /// The budget.
        budget: u64,
    },
    /// The entity does not exist in the world.
    #[error("entity {0} does not exist")]
    NoSuchEntity(Entity),
    /// The entity lacks a component the reference renderer reads.
    #[error("entity {entity} has no {component} component")]
    MissingComponent {
        /// The entity.
        entity: Entity,
        /// The component's type name.
        component: &'static str,
    },
    /// The world has no `Meshes` resource (add `glint_scene::ScenePlugin`).
    #[error("the world has no Meshes resource")]
    MissingMeshes,
    /// An object's `MeshHandle` is not in the world's `Meshes` store.
    #[error("entity {entity} refers to mesh {mesh}, which is not in the Meshes store")]
    MissingMesh {
        /// The drawable entity.
        entity: Entity,
        /// The handle's index.
        mesh: usize,
    },
    /// An object's `BaseColourTexture` names a texture that is not in the world's `Textures` store.
    #[error("entity {entity} refers to texture {texture}, which is not in the Textures store")]
    MissingTexture {
        /// The drawable entity.
        entity: Entity,
        /// The handle's index.
        texture: usize,
    },
    /// An object has a base-colour texture but its mesh has no texture coordinates.
    #[error("entity {entity} has a base-colour texture but its mesh has no texture coordinates")]
    NoTextureCoordinates {
        /// The drawable entity.
        entity: Entity,
    },
    /// Two images (or an image and a mask) that must have the same size do not.
    #[error("size mismatch: {expected_width}×{expected_height} against {found_width}×{found_height}")]
    SizeMismatch {
        /// Width of the first image, pixels.
        expected_width: u32,
        /// Height of the first image, pixels.
        expected_height: u32,
        /// Width of the other image or mask, pixels.
        found_width: u32,
        /// Height of the other image or mask, pixels.
        found_height: u32,
    },
    /// A drawable's exact surface cannot be ray cast: bad parameters or a model-view that is not invertible.
    #[error("entity {entity}: {reason}")]
    InvalidSurface {
        /// The drawable entity.
        entity: Entity,
        /// What is wrong.
        reason: String,
    },
    /// The camera is of a kind the exact references do not cast rays for (they assume a perspective camera).
    #[error("camera {entity}: {what}")]
    UnsupportedCamera {
        /// The camera.
        entity: Entity,
        /// What is not supported.
        what: &'static str,
    },
    /// A camera's view, a drawable's model-view or an eye-space light holds NaN or infinity.
    #[error("entity {entity}: {what} is not finite (a NaN, infinite or singular transform)")]
    NonFinite {
        /// The drawable, or the camera for its view and its lights.
        entity: Entity,
        /// What is not finite.
        what: &'static str,
    },
    /// A mask's bit vector does not hold one entry per pixel.
    #[error("mask of {width}×{height} pixels given {found} entries")]
    MaskLength {
        /// Mask width, pixels.
        width: u32,
        /// Mask height, pixels.
        height: u32,
        /// Entries given.
        found: usize,
    },
}
