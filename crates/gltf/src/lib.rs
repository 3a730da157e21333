//! glint_gltf: glTF 2.0 files as glint scenes — meshes (with TEXCOORD_0 and COLOR_0), the node hierarchy, skins
//! and morph targets (deformed by glint_motion's `deform`), cameras, KHR_lights_punctual lights,
//! metallic-roughness materials mapped to the classic model with their base-colour textures (PNG and JPEG images,
//! glTF samplers) and alpha modes, and animations (transforms and morph weights) as glint_motion clips.
//!
//! Untrusted input is read defensively: files are read with a size cap, GLB containers and buffer URIs are
//! handled here (not by the gltf crate's importers), every accessor range is checked with overflow-checked
//! arithmetic before a byte is read, images are decoded under size and memory limits, and one memory budget per
//! file bounds everything allocated. Bad input is an
//! error naming the file, or a warning ([`GltfWarning`]) where glint can use the rest; never a panic.
//! `docs/gltf.md` documents the mappings and every warning.

mod accessor;
pub mod animation;
mod attribute;
mod bounds;
mod budget;
pub mod camera;
mod document;
mod error;
mod first_mesh;
pub mod image;
mod influence;
mod inspect;
mod json_shape;
pub mod light;
pub mod material;
mod material_extras;
mod mesh;
mod morph;
pub mod node;
mod plugin;
mod skin;
mod source;
mod spawn;
pub mod texture;

pub use animation::AnimationDesc;
pub use bounds::{Bounds, framing_camera};
pub use budget::DEFAULT_MEMORY_BUDGET;
pub use camera::{CameraDesc, CameraProjection};
pub use document::{FileCounts, GltfScene, LoadOptions, SUPPORTED_EXTENSIONS, SceneDesc};
pub use error::{GltfError, GltfWarning, Problem, WarningKind};
pub use first_mesh::read_first_mesh;
pub use image::{ImageDesc, ImageSource};
pub use light::{LightDesc, LightKind};
pub use material::{AlphaUse, MaterialDesc};
pub use node::NodeDesc;
pub use plugin::GltfPlugin;
pub use skin::SkinDesc;
pub use source::MAX_FILE_BYTES;
pub use spawn::{AnimationChoice, GltfNode, GltfPrimitive, SpawnOptions, SpawnedGltf};
pub use texture::TextureDesc;
