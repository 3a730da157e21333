//! glint_scene: the data of a glint scene — components, meshes, scene files — and the classic light model in f64.
//!
//! Everything here is plain data; the systems that derive world and eye-space state live in `glint_motion`, and the
//! renderers in `glint_render` (GPU) and `glint_reference` (CPU, f64).

pub mod camera;
pub mod detail;
pub mod encoding;
pub mod light;
pub mod light_model;
pub mod material;
pub mod mesh;
mod plugin;
pub mod reflection;
pub mod scene_file;
pub mod shading;
mod shared_store;
pub mod texture;
pub mod transform;

pub use camera::{Camera, CameraError, Projection, Viewer};
pub use detail::{AnalyticPrimitive, Detail, DetailError, PrimitiveShape, Tessellation};
pub use encoding::OutputEncoding;
pub use light::{Attenuation, GlobalAmbient, Light, LightError, Spot};
pub use light_model::{EyeLight, LitColour, SurfacePoint, shade, shade_parts};
pub use material::{AlphaMode, Material, MaterialError};
pub use mesh::{Mesh, MeshError, MeshFileReader, MeshHandle, Meshes, VertexNormalWeighting, spawn_drawable};
pub use plugin::{ScenePlugin, release_unused_assets};
pub use reflection::{ReflectionModel, ReflectionModelError, SpecularModel};
pub use scene_file::{SceneError, SceneFile, SpawnedScene, TextureFileReader};
pub use shading::ShadingMode;
pub use texture::{BaseColourTexture, Filter, Sampler, Texture, TextureError, TextureHandle, Textures, Wrap};
pub use transform::{GlobalTransform, Transform, TransformError};

/// The types most programs need, for `use glint_scene::prelude::*`.
pub mod prelude {
    pub use crate::reflection::{self, Reflected, ReflectionInput, ReflectionModel};
    pub use crate::{
        AnalyticPrimitive, Attenuation, Camera, Detail, GlobalAmbient, GlobalTransform, Light, Material, Mesh,
        MeshHandle, Meshes, OutputEncoding, ScenePlugin, ShadingMode, SpecularModel, Spot, Texture, Textures,
        Transform, Viewer,
    };
}
