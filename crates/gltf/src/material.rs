//! glTF metallic-roughness materials → classic materials, by one rule (documented in `docs/gltf.md`):
//!
//! - **ambient = diffuse = base colour** (`baseColorFactor`, linear RGB). The classic model has no environment to
//!   give a metal its colour, so metals keep their base colour as diffuse rather than turning black.
//! - **specular colour = F0 · (1 − roughness)**, F0 = mix(0.04, base colour, metallic) as in the metallic workflow:
//!   dielectrics get a faint white highlight, metals one of their own colour. The classic lobe's peak is 1 however
//!   wide it is, so the factor (1 − roughness) keeps broad lobes from outshining the physical ones; a fully rough
//!   surface (including glTF's default material) has no highlight.
//! - **shininess** (Blinn-Phong) = 2/α² − 2 with α = roughness² (the Blinn-Phong exponent whose lobe matches a GGX
//!   lobe of width α), clamped to [1, 10⁴].
//! - **baseColorTexture** (texCoord 0) and COLOR_0: glint multiplies ambient and diffuse (and the alpha) by the
//!   texture's sample and the vertex colour (the renderer does it per fragment; see `glint_scene::texture`), so
//!   ambient = diffuse = base colour × texture × COLOR_0, as glTF's base colour is. The texture is resolved here
//!   ([`MaterialDesc::base_colour_texture`]); the other textures are not drawn.
//! - **alphaMode**: OPAQUE forces alpha 1 (`AlphaMode::Auto`); BLEND keeps the base colour's alpha and is always
//!   blended (`AlphaMode::Blend`: the texture or COLOR_0 may bring alpha the factor lacks); MASK keeps the base
//!   alpha and tests base alpha × texture alpha × COLOR_0 alpha against `alphaCutoff` (default ½) per fragment
//!   (`AlphaMode::Mask`). Since texture and vertex alpha only ever lower the alpha, a MASK material whose base
//!   alpha is already below the cut-off hides its primitives whole ([`MaterialDesc::visible`]).
//! - **doubleSided**: back faces drawn and lit with the flipped normal (`with_faces(false, true)`).
//! - **emissiveFactor** → emission (added whatever the lights).
//! - **extras.glint**: the reflection model and its parameters (`crate::material_extras`), Blinn-Phong otherwise.
//! - **KHR_materials_unlit**: emission = base colour, tinted by the texture and COLOR_0
//!   (`with_tinted_emission`), and no ambient, diffuse or specular: the surface shows its base colour whatever the
//!   lights.

use glam::{DVec3, DVec4};
use glint_scene::{AlphaMode as GlintAlpha, Material, SpecularModel};
use gltf::json::material::AlphaMode;
use gltf::json::validation::Checked;

use crate::error::{WarningKind, Warnings};
use crate::image::ImageDesc;
use crate::texture::TextureDesc;

/// How a material's alpha is used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AlphaUse {
    /// Alpha ignored: opaque.
    Opaque,
    /// Alpha blended.
    Blend,
    /// Alpha tested against the cut-off.
    Mask {
        /// The cut-off.
        cutoff: f64,
    },
}

/// A file's material, converted.
#[derive(Debug, Clone, PartialEq)]
pub struct MaterialDesc {
    /// The name in the file.
    pub name: Option<String>,
    /// The classic material.
    pub material: Material,
    /// The glTF alpha mode.
    pub alpha: AlphaUse,
    /// False when MASK cuts the whole primitive away (its base alpha is below the cut-off, and texture and
    /// vertex alpha can only lower it): it is spawned without a mesh.
    pub visible: bool,
    /// KHR_materials_unlit.
    pub unlit: bool,
    /// The glTF texture (an index into [`GltfScene::textures`](crate::GltfScene::textures)) its base colour is
    /// multiplied by: set only where the texture exists, its image decoded and its texCoord is 0.
    pub base_colour_texture: Option<usize>,
    /// The textures the material names that glint does not draw (metallicRoughnessTexture, normalTexture,
    /// occlusionTexture, emissiveTexture).
    pub ignored_textures: Vec<&'static str>,
}

/// The classic material for glTF's default material (no `material` on the primitive): base colour 1, metallic 1,
/// roughness 1.
pub fn default_material() -> MaterialDesc {
    classic(DVec4::ONE, 1.0, 1.0, AlphaUse::Opaque, false, false, None)
}

/// Shininess for a roughness: the Blinn-Phong exponent 2/α² − 2 with α = roughness², clamped to [1, 10⁴].
pub fn shininess(roughness: f64) -> f64 {
    let alpha = roughness * roughness;
    if alpha <= 0.0 {
        return 1.0e4;
    }
    (2.0 / (alpha * alpha) - 2.0).clamp(1.0, 1.0e4)
}

fn classic(
    base: DVec4,
    metallic: f64,
    roughness: f64,
    alpha: AlphaUse,
    double_sided: bool,
    unlit: bool,
    name: Option<String>,
) -> MaterialDesc {
    let rgb = base.truncate();
    let (opacity, visible, mode) = match alpha {
        AlphaUse::Opaque => (1.0, true, GlintAlpha::Auto),
        AlphaUse::Blend => (base.w, true, GlintAlpha::Blend),
        // A cut-off above 1 hides everything (visible is false); the material's is kept in [0, 1].
        AlphaUse::Mask { cutoff } => (
            base.w,
            base.w >= cutoff,
            GlintAlpha::Mask {
                cutoff: cutoff.clamp(0.0, 1.0),
            },
        ),
    };
    let f0 = DVec3::splat(0.04).lerp(rgb, metallic);
    let specular = (f0 * (1.0 - roughness)).extend(1.0);
    let (ambient, diffuse, specular) = if unlit {
        (
            DVec3::ZERO.extend(1.0),
            DVec3::ZERO.extend(opacity),
            DVec3::ZERO.extend(1.0),
        )
    } else {
        (rgb.extend(1.0), rgb.extend(opacity), specular)
    };
    // Every input was clamped to [0, 1] by the caller, so the checked constructor cannot fail; fall back to the
    // default material rather than panic all the same.
    let material = Material::new(
        ambient,
        diffuse,
        specular,
        shininess(roughness),
        SpecularModel::BlinnPhong,
    )
    .unwrap_or_default();
    // The cut-off is in [0, 1], so the mode is always accepted.
    let material = material.with_alpha_mode(mode).unwrap_or(material);
    let material = if double_sided {
        material.with_faces(false, true)
    } else {
        material
    };
    // Base colours are clamped to [0, 1] by the caller, so the emission is always accepted.
    let material = if unlit {
        material
            .with_emission(rgb.extend(1.0))
            .unwrap_or(material)
            .with_tinted_emission(true)
    } else {
        material
    };
    MaterialDesc {
        name,
        material,
        alpha,
        visible,
        unlit,
        base_colour_texture: None,
        ignored_textures: Vec::new(),
    }
}

fn clamp_unit(value: f64, what: &str, at: &str, warnings: &mut Warnings) -> f64 {
    if (0.0..=1.0).contains(&value) {
        return value;
    }
    let fixed = if value.is_nan() { 0.0 } else { value.clamp(0.0, 1.0) };
    warnings.push(
        WarningKind::Repaired,
        at,
        format!("{what} {value} is outside [0, 1]: {fixed} used"),
    );
    fixed
}

/// What a material's textures can refer to.
pub(crate) struct TextureInput<'a> {
    /// The file's textures, converted.
    pub textures: &'a [TextureDesc],
    /// The file's images, decoded where used.
    pub images: &'a [ImageDesc],
}

/// The texture a material's `baseColorTexture` draws, or `None` with a warning saying why not.
fn base_colour_texture(
    info: &gltf::json::texture::Info,
    at: &str,
    input: &TextureInput,
    warnings: &mut Warnings,
) -> Option<usize> {
    let at = format!("{at}.pbrMetallicRoughness.baseColorTexture");
    let t = info.index.value();
    let why_not = match input.textures.get(t) {
        None => format!("texture {t} does not exist"),
        Some(_) if info.tex_coord != 0 => {
            format!("texCoord {} is not read (glint reads TEXCOORD_0 only)", info.tex_coord)
        }
        Some(TextureDesc { image: None, .. }) => format!("textures[{t}] has no image"),
        Some(TextureDesc { image: Some(i), .. }) => match input.images.get(*i) {
            Some(image) if image.texture.is_some() => return Some(t),
            _ => format!("textures[{t}]: images[{i}] could not be used (see its warning)"),
        },
    };
    let kind = if info.tex_coord != 0 {
        WarningKind::Unsupported
    } else {
        WarningKind::Repaired
    };
    warnings.push(kind, at, format!("{why_not}: drawn without a texture"));
    None
}

/// Converts material JSON, clamping out-of-range factors with a warning.
pub(crate) fn convert(
    json: &gltf::json::Material,
    at: &str,
    input: &TextureInput,
    warnings: &mut Warnings,
) -> MaterialDesc {
    let pbr = &json.pbr_metallic_roughness;
    let mut base = DVec4::from_array(pbr.base_color_factor.0.map(f64::from));
    for i in 0..4 {
        base[i] = clamp_unit(base[i], "baseColorFactor component", at, warnings);
    }
    let metallic = clamp_unit(f64::from(pbr.metallic_factor.0), "metallicFactor", at, warnings);
    let roughness = clamp_unit(f64::from(pbr.roughness_factor.0), "roughnessFactor", at, warnings);
    let alpha = match json.alpha_mode {
        Checked::Valid(AlphaMode::Opaque) => AlphaUse::Opaque,
        Checked::Valid(AlphaMode::Blend) => AlphaUse::Blend,
        Checked::Valid(AlphaMode::Mask) => {
            let cutoff = json.alpha_cutoff.map_or(0.5, |c| f64::from(c.0));
            let cutoff = if cutoff.is_finite() && cutoff >= 0.0 {
                cutoff
            } else {
                warnings.push(
                    WarningKind::Repaired,
                    at,
                    format!("alphaCutoff {cutoff} is not ≥ 0: 0.5 used"),
                );
                0.5
            };
            AlphaUse::Mask { cutoff }
        }
        Checked::Invalid => {
            warnings.push(WarningKind::Repaired, at, "invalid alphaMode: OPAQUE used");
            AlphaUse::Opaque
        }
    };
    let unlit = json.extensions.as_ref().is_some_and(|e| e.unlit.is_some());
    let mut desc = classic(
        base,
        metallic,
        roughness,
        alpha,
        json.double_sided,
        unlit,
        json.name.clone(),
    );
    if !unlit {
        let mut emissive = DVec3::from_array(json.emissive_factor.0.map(f64::from));
        for i in 0..3 {
            emissive[i] = clamp_unit(emissive[i], "emissiveFactor component", at, warnings);
        }
        if let Ok(m) = desc.material.with_emission(emissive.extend(1.0)) {
            desc.material = m;
        }
    }
    desc.material = crate::material_extras::with_glint_extras(json, at, desc.material, warnings);
    desc.base_colour_texture = pbr
        .base_color_texture
        .as_ref()
        .and_then(|info| base_colour_texture(info, at, input, warnings));
    let textures = [
        ("metallicRoughnessTexture", pbr.metallic_roughness_texture.is_some()),
        ("normalTexture", json.normal_texture.is_some()),
        ("occlusionTexture", json.occlusion_texture.is_some()),
        ("emissiveTexture", json.emissive_texture.is_some()),
    ];
    desc.ignored_textures = textures
        .iter()
        .filter(|(_, used)| *used)
        .map(|(name, _)| *name)
        .collect();
    if !desc.ignored_textures.is_empty() {
        warnings.push(
            WarningKind::Unsupported,
            at,
            format!(
                "glint draws base-colour textures only: {} ignored",
                desc.ignored_textures.join(", ")
            ),
        );
    }
    desc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base_colour_becomes_ambient_and_diffuse_and_metal_tints_the_highlight() {
        let gold = classic(
            DVec4::new(1.0, 0.8, 0.2, 1.0),
            1.0,
            0.5,
            AlphaUse::Opaque,
            false,
            false,
            None,
        );
        assert_eq!(gold.material.ambient(), DVec4::new(1.0, 0.8, 0.2, 1.0));
        assert_eq!(gold.material.diffuse(), DVec4::new(1.0, 0.8, 0.2, 1.0));
        assert!((gold.material.specular() - DVec4::new(0.5, 0.4, 0.1, 1.0)).length() < 1e-12);
        assert_eq!(gold.material.shininess(), 2.0 / 0.0625 - 2.0);
        let plastic = classic(
            DVec4::new(1.0, 0.0, 0.0, 1.0),
            0.0,
            0.0,
            AlphaUse::Opaque,
            false,
            false,
            None,
        );
        assert_eq!(plastic.material.specular(), DVec4::new(0.04, 0.04, 0.04, 1.0));
        assert_eq!(plastic.material.shininess(), 1.0e4);
        assert_eq!(default_material().material.specular().truncate(), DVec3::ZERO);
    }

    #[test]
    fn alpha_modes_set_opacity_and_mask_hides_what_is_below_the_cutoff() {
        let c = DVec4::new(1.0, 1.0, 1.0, 0.4);
        let opaque = classic(c, 0.0, 1.0, AlphaUse::Opaque, false, false, None).material;
        assert_eq!((opaque.alpha(), opaque.alpha_mode()), (1.0, GlintAlpha::Auto));
        let blend = classic(c, 0.0, 1.0, AlphaUse::Blend, false, false, None).material;
        assert_eq!((blend.alpha(), blend.alpha_mode()), (0.4, GlintAlpha::Blend));
        let solid_blend = classic(DVec4::ONE, 0.0, 1.0, AlphaUse::Blend, false, false, None).material;
        assert!(
            solid_blend.is_translucent(),
            "BLEND blends even at alpha 1: a texture may bring alpha"
        );
        assert!(!classic(c, 0.0, 1.0, AlphaUse::Mask { cutoff: 0.5 }, false, false, None).visible);
        let kept = classic(c, 0.0, 1.0, AlphaUse::Mask { cutoff: 0.3 }, false, false, None);
        assert!(kept.visible && kept.material.alpha() == 0.4);
        assert_eq!(kept.material.alpha_mode(), GlintAlpha::Mask { cutoff: 0.3 });
        assert!(!kept.material.is_translucent());
        let never = classic(DVec4::ONE, 0.0, 1.0, AlphaUse::Mask { cutoff: 1.5 }, false, false, None);
        assert!(!never.visible, "a cut-off above 1 hides everything");
        let two = classic(c, 0.0, 1.0, AlphaUse::Opaque, true, false, None).material;
        assert!(!two.cull_back_faces() && two.two_sided());
    }

    #[test]
    fn unlit_materials_emit_their_base_colour_and_reflect_nothing() {
        let m = classic(
            DVec4::new(0.2, 0.6, 0.9, 0.5),
            0.3,
            0.2,
            AlphaUse::Blend,
            false,
            true,
            None,
        )
        .material;
        assert_eq!(m.emission().truncate(), DVec3::new(0.2, 0.6, 0.9));
        assert!(m.tinted_emission(), "the texture and COLOR_0 tint the unlit colour");
        assert_eq!(
            m.ambient().truncate() + m.diffuse().truncate() + m.specular().truncate(),
            DVec3::ZERO
        );
        assert_eq!(m.alpha(), 0.5);
    }
}
