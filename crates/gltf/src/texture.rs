//! glTF textures and samplers → an image index and a glint [`Sampler`].
//!
//! Samplers: `wrapS`/`wrapT` map to [`Wrap`] one for one (REPEAT, MIRRORED_REPEAT, CLAMP_TO_EDGE); `magFilter`
//! NEAREST/LINEAR to the magnification filter; `minFilter` to the minification filter and the mipmap filter:
//! NEAREST and LINEAR read level 0 only, `X_MIPMAP_Y` filters within a level by X and between levels by Y.
//! glTF leaves absent filters to the implementation: glint uses linear magnification and trilinear
//! (LINEAR_MIPMAP_LINEAR) minification. A texture without a sampler gets that too, with repeat on both axes.

use glint_scene::{Filter, Sampler, Wrap};
use gltf::json::Root;
use gltf::json::texture::{MagFilter, MinFilter, WrappingMode};
use gltf::json::validation::Checked;

use crate::error::{WarningKind, Warnings};

/// One texture of the file: which image and how it is sampled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TextureDesc {
    /// The image (`None` where the texture has no source or names an image that does not exist).
    pub image: Option<usize>,
    /// How it is read.
    pub sampler: Sampler,
}

/// glTF's sampler JSON as a glint sampler (the rule in the module documentation).
pub fn sampler(json: &gltf::json::texture::Sampler) -> Sampler {
    let wrap = |mode: Checked<WrappingMode>| match mode {
        Checked::Valid(WrappingMode::ClampToEdge) => Wrap::ClampToEdge,
        Checked::Valid(WrappingMode::MirroredRepeat) => Wrap::MirroredRepeat,
        Checked::Valid(WrappingMode::Repeat) | Checked::Invalid => Wrap::Repeat,
    };
    let (min_filter, mipmap_filter) = match json.min_filter {
        Some(Checked::Valid(MinFilter::Nearest)) => (Filter::Nearest, None),
        Some(Checked::Valid(MinFilter::Linear)) => (Filter::Linear, None),
        Some(Checked::Valid(MinFilter::NearestMipmapNearest)) => (Filter::Nearest, Some(Filter::Nearest)),
        Some(Checked::Valid(MinFilter::LinearMipmapNearest)) => (Filter::Linear, Some(Filter::Nearest)),
        Some(Checked::Valid(MinFilter::NearestMipmapLinear)) => (Filter::Nearest, Some(Filter::Linear)),
        Some(Checked::Valid(MinFilter::LinearMipmapLinear)) | Some(Checked::Invalid) | None => {
            (Filter::Linear, Some(Filter::Linear))
        }
    };
    Sampler {
        wrap_u: wrap(json.wrap_s),
        wrap_v: wrap(json.wrap_t),
        mag_filter: match json.mag_filter {
            Some(Checked::Valid(MagFilter::Nearest)) => Filter::Nearest,
            _ => Filter::Linear,
        },
        min_filter,
        mipmap_filter,
    }
}

/// Converts every texture; a source or sampler that does not exist gives a warning (no image; the default
/// sampler).
pub(crate) fn convert(root: &Root, warnings: &mut Warnings) -> Vec<TextureDesc> {
    root.textures
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let source = t.source.value();
            let image = if source < root.images.len() {
                Some(source)
            } else {
                // gltf-json reads an absent source as u32::MAX.
                let reason = if source == u32::MAX as usize {
                    "has no source".to_string()
                } else {
                    format!("source {source} does not exist")
                };
                warnings.push(
                    WarningKind::Repaired,
                    format!("textures[{i}]"),
                    format!("{reason}: materials using it are drawn without a texture"),
                );
                None
            };
            let sampler = match t.sampler.map(|s| s.value()) {
                None => Sampler::default(),
                Some(s) => match root.samplers.get(s) {
                    Some(json) => sampler(json),
                    None => {
                        warnings.push(
                            WarningKind::Repaired,
                            format!("textures[{i}].sampler"),
                            format!("sampler {s} does not exist: the default sampler (repeat, linear) is used"),
                        );
                        Sampler::default()
                    }
                },
            };
            TextureDesc { image, sampler }
        })
        .collect()
}

/// The images a base-colour texture that glint draws (texCoord 0) uses, so that only they are decoded.
pub(crate) fn used_images(root: &Root) -> Vec<bool> {
    let mut used = vec![false; root.images.len()];
    for m in &root.materials {
        let Some(info) = &m.pbr_metallic_roughness.base_color_texture else {
            continue;
        };
        if info.tex_coord != 0 {
            continue;
        }
        let image = root.textures.get(info.index.value()).map(|t| t.source.value());
        if let Some(flag) = image.and_then(|i| used.get_mut(i)) {
            *flag = true;
        }
    }
    used
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(json: &str) -> gltf::json::texture::Sampler {
        gltf::json::deserialize::from_str(json).unwrap()
    }

    #[test]
    fn samplers_map_wrap_modes_and_filters() {
        assert_eq!(sampler(&parse("{}")), Sampler::default());
        let s = sampler(&parse(
            r#"{"magFilter":9728,"minFilter":9987,"wrapS":33071,"wrapT":33648}"#,
        ));
        assert_eq!(
            s,
            Sampler {
                wrap_u: Wrap::ClampToEdge,
                wrap_v: Wrap::MirroredRepeat,
                mag_filter: Filter::Nearest,
                min_filter: Filter::Linear,
                mipmap_filter: Some(Filter::Linear),
            }
        );
        let level_zero = sampler(&parse(r#"{"minFilter":9728}"#));
        assert_eq!(
            (level_zero.mag_filter, level_zero.min_filter, level_zero.mipmap_filter),
            (Filter::Linear, Filter::Nearest, None)
        );
        let nearest_levels = sampler(&parse(r#"{"minFilter":9986}"#));
        assert_eq!(
            (nearest_levels.min_filter, nearest_levels.mipmap_filter),
            (Filter::Nearest, Some(Filter::Linear))
        );
        assert_eq!(
            sampler(&parse(r#"{"magFilter":9729,"wrapS":10497}"#)),
            Sampler::default()
        );
    }
}
