//! Reflection models: what one light reflects at a surface point, as a WGSL function for the GPU paired with its
//! f64 mirror for the reference renderers — registered by name, chosen per material.
//!
//! The light model ([`crate::light_model`]) does everything around a model: unit vectors, the light's
//! attenuation, range window and spot factor, the sum over lights, emission and global ambient. A model maps one
//! light's terms at one point — eye-space unit n, l, v, the light's ambient/diffuse/specular and the material's
//! colours, shininess and [`Material::model_params`](crate::Material::model_params) — to the primary part (what a
//! vertex colour and base-colour texture multiply: ambient and diffuse) and the secondary part (added after them:
//! specular). The WGSL function has the fixed signature of `shaders/reflection.inc.wgsl`:
//!
//! ```text
//! fn NAME(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, material: ReflectionMaterial) -> Reflected
//! ```
//!
//! and may call that file's `safe_pow`, `safe_normalize`, `halfway` and `classic_primary`. [`register`] checks the
//! WGSL with naga (parsed, validated and called with that signature) and refuses it with naga's message; the GPU
//! renderer composes every registered function into the flat, Gouraud and Phong shaders through its `#include`
//! expander, and the reference renderers call [`ReflectionModel::reflect`].
//!
//! The registry is one per process (a model is code, like a shader, not scene data): a material holds a small
//! [`SpecularModel`] id, so materials stay `Copy` and scene files and glTF extras name a model and are resolved
//! when they are read. The built-in Phong, Blinn-Phong and matched Blinn-Phong are registrations like any other,
//! at ids 0, 1 and 2. Registering the same model type under the same name again (every `App` of a process adds
//! its plugins) returns the id it already has.

mod builtin;
mod model;
mod registry;
mod specular_model;
mod wgsl_check;

pub use crate::light_model::{halfway, safe_normalize, safe_pow};
pub use builtin::{BlinnPhong, BlinnPhongMatched, Phong, classic_primary, smoothstep};
pub use model::{LightTerms, MaterialTerms, Reflected, ReflectionInput, ReflectionModel};
pub use registry::{MAX_REFLECTION_MODELS, ReflectionModelError, register, registered, registered_count};
pub use specular_model::SpecularModel;
pub use wgsl_check::{INTERFACE_WGSL, check_wgsl};

#[cfg(test)]
mod tests;
