//! The trait a reflection model implements, and what its f64 mirror takes and gives.

use glam::{DVec3, DVec4};

/// A light's colour terms (RGB) as a reflection model sees them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightTerms {
    /// Ambient colour.
    pub ambient: DVec3,
    /// Diffuse colour.
    pub diffuse: DVec3,
    /// Specular colour.
    pub specular: DVec3,
}

/// A material's terms as a reflection model sees them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaterialTerms {
    /// Ambient reflectance (RGB).
    pub ambient: DVec3,
    /// Diffuse reflectance (RGB).
    pub diffuse: DVec3,
    /// Specular reflectance (RGB).
    pub specular: DVec3,
    /// The specular exponent.
    pub shininess: f64,
    /// The model's own parameters ([`crate::Material::model_params`]); their meaning is the model's.
    pub params: DVec4,
}

/// Where one light is reflected: unit eye-space vectors (zero where undefined) and the terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReflectionInput {
    /// The surface normal.
    pub normal: DVec3,
    /// The direction towards the light.
    pub to_light: DVec3,
    /// The direction towards the viewer.
    pub to_viewer: DVec3,
    /// The light's colours.
    pub light: LightTerms,
    /// The material's terms.
    pub material: MaterialTerms,
}

/// One light's reflected colour (linear RGB, before the light's attenuation and spot factor).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reflected {
    /// What a vertex colour and base-colour texture multiply: the ambient and diffuse terms.
    pub primary: DVec3,
    /// What is added after them: the specular term.
    pub secondary: DVec3,
}

/// A reflection model: a WGSL function for the GPU and its f64 mirror, the same equations term for term.
///
/// See the [module docs](super) for the WGSL signature. The f64 mirror is the truth the GPU is tested against
/// (`glint::model_check::assert_model_matches` renders a test scene both ways in every shading mode).
pub trait ReflectionModel: Send + Sync + 'static {
    /// The name materials, scene files and glTF extras use: an identifier (`[A-Za-z_][A-Za-z0-9_]*`), such as
    /// `Phong` or `OrenNayar`.
    fn name(&self) -> &'static str;

    /// The name of the WGSL function (an identifier, unique among the registered models).
    fn wgsl_function(&self) -> &'static str;

    /// WGSL source defining [`Self::wgsl_function`] (and any helpers it needs, with names of its own).
    fn wgsl(&self) -> &'static str;

    /// The f64 mirror of the WGSL function.
    fn reflect(&self, input: &ReflectionInput) -> Reflected;

    /// [`crate::Material::model_params`] that show the model's character: what `glint report --model` and the
    /// model check's test scene give their materials. Zero (the built-ins use none) unless the model says.
    fn showcase_params(&self) -> DVec4 {
        DVec4::ZERO
    }

    /// A bound g on what the model reflects, for the renderer's per-object light lists: every component of
    /// `primary + secondary` is at most g times that of `L.ambient·m.ambient + L.diffuse·m.diffuse +
    /// L.specular·m.specular`, for every n, l, v. `None` (the default) when the model has none: then no light is
    /// ever left out of an object's list for it.
    fn max_gain(&self) -> Option<f64> {
        None
    }
}
