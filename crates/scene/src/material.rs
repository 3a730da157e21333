//! Surface materials of the classic model.

use bevy_ecs::component::Component;
use glam::DVec4;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::SpecularModel;

/// A bad material parameter.
#[derive(Debug, Error, PartialEq)]
pub enum MaterialError {
    /// A colour is not finite, has a negative component or one above
    /// [`MAX_COLOUR_COMPONENT`](crate::light_model::MAX_COLOUR_COMPONENT).
    #[error("material {0} colour must be finite, non-negative and at most 1e18")]
    Colour(&'static str),
    /// The diffuse alpha is outside [0, 1].
    #[error("material alpha {0} is not in [0, 1]")]
    Alpha(f64),
    /// The shininess exponent is negative or not finite.
    #[error("shininess {0} must be finite and ≥ 0")]
    Shininess(f64),
    /// An alpha cut-off outside [0, 1].
    #[error("alpha cut-off {0} is not in [0, 1]")]
    Cutoff(f64),
    /// A reflection model parameter is not finite or its magnitude is above 10¹⁸.
    #[error("reflection model parameters {0} must be finite and at most 1e18 in magnitude")]
    ModelParams(DVec4),
}

/// How a material's alpha — the diffuse alpha times the vertex colour's and the base-colour texture's — is used.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum AlphaMode {
    /// Blended where the material's own alpha is below 1, opaque (alpha stored, not blended) where it is 1.
    #[default]
    Auto,
    /// Always drawn translucent, blended: for alpha that only a vertex colour or texture brings.
    Blend,
    /// Alpha-tested: fragments whose alpha is below the cut-off are discarded, the others drawn opaque with
    /// alpha 1 (glTF's MASK).
    Mask {
        /// The cut-off, in [0, 1].
        cutoff: f64,
    },
}

/// Ambient, diffuse and specular reflectances (RGBA), an emitted colour, a shininess exponent and the specular
/// model. The material's alpha (opacity) is the diffuse alpha.
#[derive(Component, Debug, Clone, Copy, PartialEq)]
pub struct Material {
    ambient: DVec4,
    diffuse: DVec4,
    specular: DVec4,
    emission: DVec4,
    shininess: f64,
    specular_model: SpecularModel,
    model_params: DVec4,
    cull_back_faces: bool,
    two_sided: bool,
    alpha_mode: AlphaMode,
    tinted_emission: bool,
}

impl Default for Material {
    /// OpenGL's default material: ambient 0.2, diffuse 0.8, no specular.
    fn default() -> Self {
        Self {
            ambient: DVec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: DVec4::new(0.8, 0.8, 0.8, 1.0),
            specular: DVec4::new(0.0, 0.0, 0.0, 1.0),
            emission: DVec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
            specular_model: SpecularModel::Phong,
            model_params: DVec4::ZERO,
            cull_back_faces: true,
            two_sided: false,
            alpha_mode: AlphaMode::Auto,
            tinted_emission: false,
        }
    }
}

impl Material {
    /// A checked material: colours finite, ≥ 0 and ≤ 10¹⁸ (`MAX_COLOUR_COMPONENT`), diffuse alpha in [0, 1], shininess finite and ≥ 0.
    pub fn new(
        ambient: DVec4,
        diffuse: DVec4,
        specular: DVec4,
        shininess: f64,
        specular_model: SpecularModel,
    ) -> Result<Self, MaterialError> {
        for (name, c) in [("ambient", ambient), ("diffuse", diffuse), ("specular", specular)] {
            if !c.is_finite() || c.min_element() < 0.0 || c.max_element() > crate::light_model::MAX_COLOUR_COMPONENT {
                return Err(MaterialError::Colour(name));
            }
        }
        if diffuse.w > 1.0 {
            return Err(MaterialError::Alpha(diffuse.w));
        }
        if !(shininess.is_finite() && shininess >= 0.0) {
            return Err(MaterialError::Shininess(shininess));
        }
        Ok(Self {
            ambient,
            diffuse,
            specular,
            emission: DVec4::new(0.0, 0.0, 0.0, 1.0),
            shininess,
            specular_model,
            model_params: DVec4::ZERO,
            cull_back_faces: true,
            two_sided: false,
            alpha_mode: AlphaMode::Auto,
            tinted_emission: false,
        })
    }

    /// This material with back faces culled (`true`, the default: closed meshes) or drawn (`false`), and with
    /// two-sided lighting on or off (off by default): a back face drawn with two-sided lighting is lit with its
    /// normal flipped, as OpenGL's `GL_LIGHT_MODEL_TWO_SIDE` does; without it a back face is lit with the normal as
    /// it is (so it usually gets only ambient light).
    pub fn with_faces(self, cull_back_faces: bool, two_sided: bool) -> Self {
        Self {
            cull_back_faces,
            two_sided,
            ..self
        }
    }

    /// This material emitting `emission` (RGBA; finite, ≥ 0, ≤ 10¹⁸; black by default): OpenGL's
    /// `GL_EMISSION`, added to the lit colour whatever the lights — glTF's `emissiveFactor`, and how glint draws
    /// KHR_materials_unlit surfaces.
    pub fn with_emission(self, emission: DVec4) -> Result<Self, MaterialError> {
        if !emission.is_finite()
            || emission.min_element() < 0.0
            || emission.max_element() > crate::light_model::MAX_COLOUR_COMPONENT
        {
            return Err(MaterialError::Colour("emission"));
        }
        Ok(Self { emission, ..self })
    }

    /// This material with its alpha used as `mode` says (`AlphaMode::Auto` by default); a `Mask` cut-off must be
    /// in [0, 1].
    pub fn with_alpha_mode(self, mode: AlphaMode) -> Result<Self, MaterialError> {
        if let AlphaMode::Mask { cutoff } = mode
            && !(0.0..=1.0).contains(&cutoff)
        {
            return Err(MaterialError::Cutoff(cutoff));
        }
        Ok(Self {
            alpha_mode: mode,
            ..self
        })
    }

    /// This material with its emission tinted (`true`) or not (`false`, the default) by the vertex colour and the
    /// base-colour texture, as ambient and diffuse always are: an unlit surface (KHR_materials_unlit) shows its
    /// base colour times its texture this way.
    pub fn with_tinted_emission(self, tinted: bool) -> Self {
        Self {
            tinted_emission: tinted,
            ..self
        }
    }

    /// How the alpha is used.
    pub fn alpha_mode(&self) -> AlphaMode {
        self.alpha_mode
    }

    /// Whether the vertex colour and base-colour texture tint the emission.
    pub fn tinted_emission(&self) -> bool {
        self.tinted_emission
    }

    /// Whether the material is drawn translucent, blended after the opaque objects: `Blend`, or `Auto` with an
    /// alpha below 1.
    pub fn is_translucent(&self) -> bool {
        match self.alpha_mode {
            AlphaMode::Auto => self.alpha() < 1.0,
            AlphaMode::Blend => true,
            AlphaMode::Mask { .. } => false,
        }
    }

    /// Emitted colour, RGBA (its alpha is not used).
    pub fn emission(&self) -> DVec4 {
        self.emission
    }

    /// Back faces are culled.
    pub fn cull_back_faces(&self) -> bool {
        self.cull_back_faces
    }

    /// Back faces are lit with the flipped normal.
    pub fn two_sided(&self) -> bool {
        self.two_sided
    }

    /// Ambient reflectance, RGBA.
    pub fn ambient(&self) -> DVec4 {
        self.ambient
    }

    /// Diffuse reflectance, RGBA; its alpha is the material's opacity.
    pub fn diffuse(&self) -> DVec4 {
        self.diffuse
    }

    /// Specular reflectance, RGBA.
    pub fn specular(&self) -> DVec4 {
        self.specular
    }

    /// The specular exponent (α for Phong, β for Blinn-Phong).
    pub fn shininess(&self) -> f64 {
        self.shininess
    }

    /// Which reflection model is used ([`crate::reflection`]).
    pub fn specular_model(&self) -> SpecularModel {
        self.specular_model
    }

    /// This material using reflection model `model`.
    pub fn with_specular_model(self, model: SpecularModel) -> Self {
        Self {
            specular_model: model,
            ..self
        }
    }

    /// The reflection model's own parameters (zero by default; the built-in models use none): what each component
    /// means is the model's, as its docs say (a roughness, a number of bands, …).
    pub fn model_params(&self) -> DVec4 {
        self.model_params
    }

    /// This material with the reflection model's parameters `params` (finite; their meaning is the model's).
    pub fn with_model_params(self, params: DVec4) -> Result<Self, MaterialError> {
        if !params.is_finite() || params.abs().max_element() > crate::light_model::MAX_COLOUR_COMPONENT {
            return Err(MaterialError::ModelParams(params));
        }
        Ok(Self {
            model_params: params,
            ..self
        })
    }

    /// Opacity: the diffuse alpha.
    pub fn alpha(&self) -> f64 {
        self.diffuse.w
    }
}
