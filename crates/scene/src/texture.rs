//! Base-colour textures: sRGB images that tint a material's ambient and diffuse terms, and the exact (f64)
//! sampling rule both renderers follow.
//!
//! A sample at texture coordinates (u, v) — glTF's convention, (0, 0) the top-left corner of the image, v down —
//! reads texel rows top first, decodes each texel's RGB from sRGB to linear (alpha is linear), then filters, as
//! a GPU's `Rgba8UnormSrgb` texture does:
//!
//! ```text
//! Nearest: texel (⌊u·W⌋, ⌊v·H⌋), each index wrapped
//! Linear:  x = u·W − ½, y = v·H − ½; the four texels around (x, y), each index wrapped, weighted bilinearly
//!          by the fractions of x and y
//! Repeat: i mod n; MirroredRepeat: i mod 2n, reflected into [0, n); ClampToEdge: i clamped to [0, n − 1]
//! ```
//!
//! Level 0 only: glint builds no mipmaps, so a texture minified on screen aliases (the renderers agree on it).

use bevy_ecs::{component::Component, resource::Resource};
use glam::{DVec2, DVec4};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The largest texture side glint accepts: every GPU wgpu supports it (`max_texture_dimension_2d` is at least
/// 8192 in the default limits).
pub const MAX_TEXTURE_SIDE: u32 = 8192;

/// A texture that cannot be made.
#[derive(Debug, Error, PartialEq)]
pub enum TextureError {
    /// Zero or over [`MAX_TEXTURE_SIDE`] texels on a side.
    #[error("a texture of {width}×{height} texels: each side must be 1 to {MAX_TEXTURE_SIDE}")]
    Size {
        /// Width, texels.
        width: u32,
        /// Height, texels.
        height: u32,
    },
    /// The bytes are not four per texel.
    #[error("{got} bytes for {width}×{height} RGBA texels (expected {expected})")]
    Length {
        /// Width, texels.
        width: u32,
        /// Height, texels.
        height: u32,
        /// Bytes given.
        got: usize,
        /// Bytes needed.
        expected: usize,
    },
}

/// An RGBA8 image, RGB sRGB-encoded and alpha linear, rows top first.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    width: u32,
    height: u32,
    rgba: Vec<u8>,
}

/// sRGB-encoded value (0–255) → linear, by the exact piecewise formula.
fn srgb_to_linear(value: u8) -> f64 {
    let c = f64::from(value) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

impl Texture {
    /// A checked texture: 1 to [`MAX_TEXTURE_SIDE`] texels a side and four bytes (R, G, B sRGB-encoded, A linear)
    /// per texel, rows top first.
    pub fn new(width: u32, height: u32, rgba: Vec<u8>) -> Result<Self, TextureError> {
        if !(1..=MAX_TEXTURE_SIDE).contains(&width) || !(1..=MAX_TEXTURE_SIDE).contains(&height) {
            return Err(TextureError::Size { width, height });
        }
        let expected = width as usize * height as usize * 4;
        if rgba.len() != expected {
            return Err(TextureError::Length {
                width,
                height,
                got: rgba.len(),
                expected,
            });
        }
        Ok(Self { width, height, rgba })
    }

    /// A `size`×`size` checkerboard of `squares`×`squares` squares, `a` in the top-left one (sRGB RGBA8 colours).
    pub fn checkerboard(size: u32, squares: u32, a: [u8; 4], b: [u8; 4]) -> Result<Self, TextureError> {
        let side = size.max(1) as usize;
        let squares = squares.clamp(1, size.max(1)) as usize;
        let mut rgba = Vec::with_capacity(side * side * 4);
        for y in 0..side {
            for x in 0..side {
                let odd = (x * squares / side + y * squares / side) % 2 == 1;
                rgba.extend(if odd { b } else { a });
            }
        }
        Self::new(size, size, rgba)
    }

    /// Width, texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height, texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The texels as stored: RGBA8, RGB sRGB-encoded, rows top first.
    pub fn rgba8(&self) -> &[u8] {
        &self.rgba
    }

    /// Texel (x, y) (column, row from the top; both in range), linear RGBA.
    pub fn texel(&self, x: u32, y: u32) -> DVec4 {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        let t = &self.rgba[i..i + 4];
        DVec4::new(
            srgb_to_linear(t[0]),
            srgb_to_linear(t[1]),
            srgb_to_linear(t[2]),
            f64::from(t[3]) / 255.0,
        )
    }
}

/// What a texture coordinate outside [0, 1] reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize)]
pub enum Wrap {
    /// The texture tiles.
    #[default]
    Repeat,
    /// The texture tiles, every other copy mirrored.
    MirroredRepeat,
    /// The edge texels extend outwards.
    ClampToEdge,
}

impl Wrap {
    /// Texel index `i` of a side of `n` texels, wrapped into `0..n`.
    pub fn index(self, i: i64, n: u32) -> u32 {
        let n = i64::from(n.max(1));
        let wrapped = match self {
            Wrap::Repeat => i.rem_euclid(n),
            Wrap::MirroredRepeat => {
                let t = i.rem_euclid(2 * n);
                if t < n { t } else { 2 * n - 1 - t }
            }
            Wrap::ClampToEdge => i.clamp(0, n - 1),
        };
        wrapped as u32
    }
}

/// How texels are combined into a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize)]
pub enum Filter {
    /// The nearest texel.
    Nearest,
    /// Bilinear between the four nearest texel centres.
    #[default]
    Linear,
}

/// How a texture is read: wrapping per axis and one filter (glint samples level 0 only, so magnification and
/// minification filter alike).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize)]
pub struct Sampler {
    /// Wrapping along u.
    pub wrap_u: Wrap,
    /// Wrapping along v.
    pub wrap_v: Wrap,
    /// The filter.
    pub filter: Filter,
}

impl Sampler {
    /// The linear RGBA sample of `texture` at `uv`, by the rule in the module documentation. A non-finite
    /// coordinate reads texel (0, 0).
    pub fn sample(&self, texture: &Texture, uv: DVec2) -> DVec4 {
        let uv = if uv.is_finite() { uv } else { DVec2::ZERO };
        let (w, h) = (texture.width, texture.height);
        let scaled = uv * DVec2::new(f64::from(w), f64::from(h));
        // Beyond ±10¹⁵ texels (far past what an f32 coordinate resolves) indices are clamped, so that the
        // conversion to an integer is always defined.
        let to_index = |x: f64| x.floor().clamp(-1.0e15, 1.0e15) as i64;
        match self.filter {
            Filter::Nearest => {
                let x = self.wrap_u.index(to_index(scaled.x), w);
                let y = self.wrap_v.index(to_index(scaled.y), h);
                texture.texel(x, y)
            }
            Filter::Linear => {
                let p = scaled - DVec2::splat(0.5);
                let (x0, y0) = (to_index(p.x), to_index(p.y));
                let f = p - p.floor();
                let xs = [self.wrap_u.index(x0, w), self.wrap_u.index(x0 + 1, w)];
                let ys = [self.wrap_v.index(y0, h), self.wrap_v.index(y0 + 1, h)];
                let row = |y: u32| texture.texel(xs[0], y) * (1.0 - f.x) + texture.texel(xs[1], y) * f.x;
                row(ys[0]) * (1.0 - f.y) + row(ys[1]) * f.y
            }
        }
    }
}

/// A reference to a texture in the [`Textures`] store.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TextureHandle(u32);

impl TextureHandle {
    /// The handle's index in its store.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Every texture of the world, uploaded once and shared by the drawables that use it.
#[derive(Resource, Debug, Default)]
pub struct Textures {
    textures: Vec<Texture>,
}

impl Textures {
    /// Stores a texture and returns its handle.
    pub fn add(&mut self, texture: Texture) -> TextureHandle {
        let handle = TextureHandle(u32::try_from(self.textures.len()).expect("fewer than 2³² textures"));
        self.textures.push(texture);
        handle
    }

    /// The texture behind a handle, if it belongs to this store.
    pub fn get(&self, handle: TextureHandle) -> Option<&Texture> {
        self.textures.get(handle.index())
    }

    /// Number of stored textures.
    pub fn len(&self) -> usize {
        self.textures.len()
    }

    /// True when no texture is stored.
    pub fn is_empty(&self) -> bool {
        self.textures.is_empty()
    }
}

/// A drawable's base-colour texture: sampled at the mesh's texture coordinates, it multiplies the material's
/// ambient and diffuse terms (and its alpha) in every shading mode; the specular term is added after it, as
/// OpenGL's `GL_SEPARATE_SPECULAR_COLOR` adds it. The mesh must have texture coordinates.
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BaseColourTexture {
    /// The texture.
    pub texture: TextureHandle,
    /// How it is read.
    pub sampler: Sampler,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_by_one() -> Texture {
        Texture::new(2, 1, vec![0, 0, 0, 0, 255, 255, 255, 255]).unwrap()
    }

    #[test]
    fn sizes_and_lengths_are_checked() {
        assert!(Texture::new(0, 1, vec![]).is_err());
        assert!(Texture::new(MAX_TEXTURE_SIDE + 1, 1, vec![0; (MAX_TEXTURE_SIDE as usize + 1) * 4]).is_err());
        assert!(Texture::new(2, 2, vec![0; 15]).is_err());
        assert!(Texture::new(2, 2, vec![0; 16]).is_ok());
    }

    #[test]
    fn srgb_decodes_exactly_and_alpha_is_linear() {
        let t = Texture::new(1, 1, vec![255, 188, 0, 128]).unwrap();
        let c = t.texel(0, 0);
        assert_eq!(c.x, 1.0);
        assert!((c.y - 0.5029).abs() < 1e-4, "{}", c.y);
        assert_eq!(c.z, 0.0);
        assert_eq!(c.w, 128.0 / 255.0);
    }

    #[test]
    fn wrapping_repeats_mirrors_and_clamps() {
        let r: Vec<u32> = (-3..5).map(|i| Wrap::Repeat.index(i, 3)).collect();
        assert_eq!(r, [0, 1, 2, 0, 1, 2, 0, 1]);
        let m: Vec<u32> = (-3..5).map(|i| Wrap::MirroredRepeat.index(i, 3)).collect();
        assert_eq!(m, [2, 1, 0, 0, 1, 2, 2, 1]);
        let c: Vec<u32> = (-3..5).map(|i| Wrap::ClampToEdge.index(i, 3)).collect();
        assert_eq!(c, [0, 0, 0, 0, 1, 2, 2, 2]);
    }

    #[test]
    fn linear_filtering_blends_between_texel_centres_and_nearest_picks_one() {
        let t = two_by_one();
        let clamp = Sampler {
            wrap_u: Wrap::ClampToEdge,
            wrap_v: Wrap::ClampToEdge,
            filter: Filter::Linear,
        };
        // Texel centres at u = 0.25 and 0.75; halfway between them, half of each.
        assert_eq!(clamp.sample(&t, DVec2::new(0.25, 0.5)), DVec4::ZERO);
        assert_eq!(clamp.sample(&t, DVec2::new(0.5, 0.5)), DVec4::splat(0.5));
        assert_eq!(clamp.sample(&t, DVec2::new(0.75, 0.5)), DVec4::ONE);
        assert_eq!(
            clamp.sample(&t, DVec2::new(1.5, 0.5)),
            DVec4::ONE,
            "clamped past the edge"
        );
        // Repeat: at u = 0 the left texel's neighbour is the right one, wrapped round.
        let repeat = Sampler::default();
        assert_eq!(repeat.sample(&t, DVec2::new(0.0, 0.5)), DVec4::splat(0.5));
        let nearest = Sampler {
            filter: Filter::Nearest,
            ..repeat
        };
        assert_eq!(nearest.sample(&t, DVec2::new(0.49, 0.5)), DVec4::ZERO);
        assert_eq!(nearest.sample(&t, DVec2::new(0.51, 0.5)), DVec4::ONE);
        assert_eq!(nearest.sample(&t, DVec2::new(f64::NAN, 0.5)), DVec4::ZERO);
    }

    #[test]
    fn checkerboards_alternate_from_the_top_left() {
        let t = Texture::checkerboard(4, 2, [255; 4], [0, 0, 0, 255]).unwrap();
        assert_eq!(t.texel(0, 0), DVec4::ONE);
        assert_eq!(t.texel(1, 1), DVec4::ONE);
        assert_eq!(t.texel(2, 0), DVec4::new(0.0, 0.0, 0.0, 1.0));
        assert_eq!(t.texel(3, 3), DVec4::ONE);
    }
}
