//! Base-colour textures: sRGB images with their mipmaps that tint a material's ambient and diffuse terms, and the
//! exact (f64) sampling rule both renderers follow — Vulkan's, for an isotropic sampler without LOD bias.
//!
//! A sample at texture coordinates (u, v) — glTF's convention, (0, 0) the top-left corner of the image, v down —
//! reads texel rows top first, decodes each texel's RGB from sRGB to linear (alpha is linear), then filters, as
//! a GPU's `Rgba8UnormSrgb` texture does:
//!
//! ```text
//! level of detail  λ = log2 max(|∂(u·W, v·H)/∂x|, |∂(u·W, v·H)/∂y|), W×H the size of level 0, x and y pixels
//! λ ≤ 0            magnified: the magnification filter on level 0
//! λ > 0            minified: the minification filter on level 0 (no mipmaps), on level ⌈λ + ½⌉ − 1 (nearest
//!                  mipmap), or on levels ⌊λ⌋ and ⌊λ⌋ + 1 blended by λ − ⌊λ⌋ (linear mipmap); λ clamped to the
//!                  last level
//! Nearest          texel (⌊u·w⌋, ⌊v·h⌋) of a w×h level, each index wrapped
//! Linear           x = u·w − ½, y = v·h − ½; the four texels around (x, y), each index wrapped, weighted
//!                  bilinearly by the fractions of x and y
//! Repeat: i mod n; MirroredRepeat: i mod 2n, reflected into [0, n); ClampToEdge: i clamped to [0, n − 1]
//! ```
//!
//! Each mipmap level halves the one above (sides rounded down, at least 1): a texel is the mean, in linear light,
//! of the 2×2 texels above it (edge texels repeated where a side is odd or 1), re-encoded to sRGB. GPUs take the
//! derivatives in 2×2 pixel quads; the reference renderer does the same.

use bevy_ecs::{component::Component, lifecycle::HookContext, resource::Resource, world::DeferredWorld};
use std::sync::OnceLock;

use glam::{DVec2, DVec4};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::shared_store::{RawHandle, SharedStore};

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

/// One level of a texture: RGBA8, RGB sRGB-encoded and alpha linear, rows top first.
#[derive(Debug, Clone, PartialEq)]
pub struct Level {
    width: u32,
    height: u32,
    rgba: Vec<u8>,
}

impl Level {
    /// Width, texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height, texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The texels: RGBA8, RGB sRGB-encoded, rows top first.
    pub fn rgba8(&self) -> &[u8] {
        &self.rgba
    }

    /// Texel (x, y) (column, row from the top; both in range), linear RGBA.
    pub fn texel(&self, x: u32, y: u32) -> DVec4 {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        let t = &self.rgba[i..i + 4];
        let lut = srgb_table();
        DVec4::new(
            lut[t[0] as usize],
            lut[t[1] as usize],
            lut[t[2] as usize],
            f64::from(t[3]) / 255.0,
        )
    }

    /// The next mipmap level: half the size (rounded down, at least 1), each texel the linear mean of the 2×2
    /// texels above it (edge texels repeated where a side is odd or 1), re-encoded.
    fn half(&self) -> Self {
        let (w, h) = ((self.width / 2).max(1), (self.height / 2).max(1));
        let mut rgba = Vec::with_capacity(w as usize * h as usize * 4);
        for y in 0..h {
            for x in 0..w {
                let (x0, y0) = (2 * x, 2 * y);
                let (x1, y1) = ((x0 + 1).min(self.width - 1), (y0 + 1).min(self.height - 1));
                let mean = (self.texel(x0, y0) + self.texel(x1, y0) + self.texel(x0, y1) + self.texel(x1, y1)) / 4.0;
                rgba.extend([
                    linear_to_srgb8(mean.x),
                    linear_to_srgb8(mean.y),
                    linear_to_srgb8(mean.z),
                    (mean.w * 255.0).round() as u8,
                ]);
            }
        }
        Self {
            width: w,
            height: h,
            rgba,
        }
    }
}

/// An sRGB image and its mipmap chain down to 1×1.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    levels: Vec<Level>,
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

/// [`srgb_to_linear`] of every byte.
fn srgb_table() -> &'static [f64; 256] {
    static TABLE: OnceLock<[f64; 256]> = OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|i| srgb_to_linear(i as u8)))
}

/// Linear [0, 1] → the nearest sRGB-encoded byte.
fn linear_to_srgb8(value: f64) -> u8 {
    let c = value.clamp(0.0, 1.0);
    let encoded = if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    (encoded * 255.0).round() as u8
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
        let mut levels = vec![Level { width, height, rgba }];
        while let Some(last) = levels.last().filter(|l| l.width > 1 || l.height > 1) {
            let next = last.half();
            levels.push(next);
        }
        Ok(Self { levels })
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

    /// Width of level 0, texels.
    pub fn width(&self) -> u32 {
        self.levels[0].width
    }

    /// Height of level 0, texels.
    pub fn height(&self) -> u32 {
        self.levels[0].height
    }

    /// Level 0's texels as given: RGBA8, RGB sRGB-encoded, rows top first.
    pub fn rgba8(&self) -> &[u8] {
        &self.levels[0].rgba
    }

    /// Every level, level 0 first, down to 1×1.
    pub fn levels(&self) -> &[Level] {
        &self.levels
    }

    /// Texel (x, y) of level 0 (column, row from the top; both in range), linear RGBA.
    pub fn texel(&self, x: u32, y: u32) -> DVec4 {
        self.levels[0].texel(x, y)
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

/// How a texture is read: wrapping per axis, the filters within a level when magnified and when minified, and
/// how mipmap levels are chosen when minified (Vulkan's and glTF's sampler model; isotropic, no LOD bias).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Sampler {
    /// Wrapping along u.
    pub wrap_u: Wrap,
    /// Wrapping along v.
    pub wrap_v: Wrap,
    /// The filter where the texture is magnified (λ ≤ 0).
    pub mag_filter: Filter,
    /// The filter within a level where it is minified (λ > 0).
    pub min_filter: Filter,
    /// Between mipmap levels where minified: `None` reads level 0 only, `Nearest` the nearest level, `Linear`
    /// blends the two nearest (trilinear with linear filters).
    pub mipmap_filter: Option<Filter>,
}

impl Default for Sampler {
    /// Repeat on both axes, linear filters, linear between mipmaps (trilinear).
    fn default() -> Self {
        Self {
            wrap_u: Wrap::Repeat,
            wrap_v: Wrap::Repeat,
            mag_filter: Filter::Linear,
            min_filter: Filter::Linear,
            mipmap_filter: Some(Filter::Linear),
        }
    }
}

impl Sampler {
    /// A sampler that reads level 0 only with one `filter`, magnified or minified.
    pub fn single_level(wrap_u: Wrap, wrap_v: Wrap, filter: Filter) -> Self {
        Self {
            wrap_u,
            wrap_v,
            mag_filter: filter,
            min_filter: filter,
            mipmap_filter: None,
        }
    }

    /// The level of detail λ of a texture of level-0 size `size` where the texture coordinates change by `dx`
    /// per pixel to the right and `dy` per pixel down: log2 of the larger of |dx·size| and |dy·size|
    /// (−∞ where both are zero).
    pub fn level_of_detail(size: DVec2, dx: DVec2, dy: DVec2) -> f64 {
        let rho = (dx * size).length().max((dy * size).length());
        rho.log2()
    }

    /// The linear RGBA sample of `texture` at `uv` with level of detail `lambda`
    /// ([`Self::level_of_detail`]), by the rule in the module documentation. A non-finite coordinate reads
    /// (0, 0); a NaN λ is taken as magnification.
    pub fn sample(&self, texture: &Texture, uv: DVec2, lambda: f64) -> DVec4 {
        let uv = if uv.is_finite() { uv } else { DVec2::ZERO };
        if lambda.is_nan() || lambda <= 0.0 {
            return self.filter_level(&texture.levels[0], self.mag_filter, uv);
        }
        let last = (texture.levels.len() - 1) as f64;
        let lambda = lambda.min(last);
        match self.mipmap_filter {
            None => self.filter_level(&texture.levels[0], self.min_filter, uv),
            Some(Filter::Nearest) => {
                let d = ((lambda + 0.5).ceil() - 1.0).clamp(0.0, last) as usize;
                self.filter_level(&texture.levels[d], self.min_filter, uv)
            }
            Some(Filter::Linear) => {
                let d = lambda.floor();
                let (upper, lower) = (d as usize, (d + 1.0).min(last) as usize);
                let delta = lambda - d;
                let a = self.filter_level(&texture.levels[upper], self.min_filter, uv);
                let b = self.filter_level(&texture.levels[lower], self.min_filter, uv);
                a * (1.0 - delta) + b * delta
            }
        }
    }

    /// One level read with one filter.
    fn filter_level(&self, level: &Level, filter: Filter, uv: DVec2) -> DVec4 {
        let (w, h) = (level.width, level.height);
        let scaled = uv * DVec2::new(f64::from(w), f64::from(h));
        // Beyond ±10¹⁵ texels (far past what an f32 coordinate resolves) indices are clamped, so that the
        // conversion to an integer is always defined.
        let to_index = |x: f64| x.floor().clamp(-1.0e15, 1.0e15) as i64;
        match filter {
            Filter::Nearest => {
                let x = self.wrap_u.index(to_index(scaled.x), w);
                let y = self.wrap_v.index(to_index(scaled.y), h);
                level.texel(x, y)
            }
            Filter::Linear => {
                let p = scaled - DVec2::splat(0.5);
                let (x0, y0) = (to_index(p.x), to_index(p.y));
                let f = p - p.floor();
                let xs = [self.wrap_u.index(x0, w), self.wrap_u.index(x0 + 1, w)];
                let ys = [self.wrap_v.index(y0, h), self.wrap_v.index(y0 + 1, h)];
                let row = |y: u32| level.texel(xs[0], y) * (1.0 - f.x) + level.texel(xs[1], y) * f.x;
                row(ys[0]) * (1.0 - f.y) + row(ys[1]) * f.y
            }
        }
    }
}

/// A reference to a texture in the [`Textures`] store.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TextureHandle(RawHandle);

impl TextureHandle {
    /// The handle's slot in its store (a freed texture's slot is reused by a later one, under a new handle).
    pub fn index(self) -> usize {
        self.0.index as usize
    }
}

/// Every texture of the world, uploaded once and shared by the drawables that use it.
///
/// The lifetime rule of [`crate::Meshes`]: a texture lives until the last entity whose [`BaseColourTexture`] names
/// it lets go, and is freed at the next frame's start; one no entity has used yet stays until one does, or until
/// [`Textures::remove`].
#[derive(Resource, Debug, Default)]
pub struct Textures {
    store: SharedStore<Texture>,
}

impl Textures {
    /// Stores a texture and returns its handle.
    pub fn add(&mut self, texture: Texture) -> TextureHandle {
        TextureHandle(self.store.add(texture))
    }

    /// The texture behind a handle, if it belongs to this store and was not freed.
    pub fn get(&self, handle: TextureHandle) -> Option<&Texture> {
        self.store.get(handle.0)
    }

    /// Number of live textures.
    pub fn len(&self) -> usize {
        self.store.len()
    }

    /// True when no texture is stored.
    pub fn is_empty(&self) -> bool {
        self.store.len() == 0
    }

    /// How many entities use the texture behind `handle` now.
    pub fn users(&self, handle: TextureHandle) -> u32 {
        self.store.users(handle.0)
    }

    /// Frees a texture now, whoever still uses it (they then fail to render with an error naming the entity).
    pub fn remove(&mut self, handle: TextureHandle) -> Option<Texture> {
        self.store.remove(handle.0)
    }

    /// Frees every texture whose last user let go of it since the last call; returns how many.
    pub fn release_unused(&mut self) -> usize {
        self.store.release_unused()
    }

    /// How many textures were ever freed: the renderer's GPU textures sweep themselves when this changes.
    pub fn released(&self) -> u64 {
        self.store.released()
    }
}

fn count_texture_user(mut world: DeferredWorld, context: HookContext) {
    let Some(&binding) = world.get::<BaseColourTexture>(context.entity) else {
        return;
    };
    if let Some(mut textures) = world.get_resource_mut::<Textures>() {
        textures.store.acquire(binding.texture.0);
    }
}

fn uncount_texture_user(mut world: DeferredWorld, context: HookContext) {
    let Some(&binding) = world.get::<BaseColourTexture>(context.entity) else {
        return;
    };
    if let Some(mut textures) = world.get_resource_mut::<Textures>() {
        textures.store.release(binding.texture.0);
    }
}

/// A drawable's base-colour texture: sampled at the mesh's texture coordinates, it multiplies the material's
/// ambient and diffuse terms (and its alpha) in every shading mode; the specular term is added after it, as
/// OpenGL's `GL_SEPARATE_SPECULAR_COLOR` adds it. The mesh must have texture coordinates.
///
/// Immutable (replace it with `insert`), so that the texture store counts its users through the hooks.
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[component(immutable, on_insert = count_texture_user, on_discard = uncount_texture_user)]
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
        let clamp = Sampler::single_level(Wrap::ClampToEdge, Wrap::ClampToEdge, Filter::Linear);
        let magnified = -1.0;
        // Texel centres at u = 0.25 and 0.75; halfway between them, half of each.
        assert_eq!(clamp.sample(&t, DVec2::new(0.25, 0.5), magnified), DVec4::ZERO);
        assert_eq!(clamp.sample(&t, DVec2::new(0.5, 0.5), magnified), DVec4::splat(0.5));
        assert_eq!(clamp.sample(&t, DVec2::new(0.75, 0.5), magnified), DVec4::ONE);
        let past = clamp.sample(&t, DVec2::new(1.5, 0.5), magnified);
        assert_eq!(past, DVec4::ONE, "clamped past the edge");
        // Repeat: at u = 0 the left texel's neighbour is the right one, wrapped round.
        let repeat = Sampler::default();
        assert_eq!(repeat.sample(&t, DVec2::new(0.0, 0.5), magnified), DVec4::splat(0.5));
        let nearest = Sampler::single_level(Wrap::Repeat, Wrap::Repeat, Filter::Nearest);
        assert_eq!(nearest.sample(&t, DVec2::new(0.49, 0.5), magnified), DVec4::ZERO);
        assert_eq!(nearest.sample(&t, DVec2::new(0.51, 0.5), magnified), DVec4::ONE);
        assert_eq!(nearest.sample(&t, DVec2::new(f64::NAN, 0.5), magnified), DVec4::ZERO);
    }

    #[test]
    fn mipmaps_halve_down_to_one_texel_averaging_in_linear_light() {
        let t = Texture::checkerboard(8, 8, [255, 255, 255, 255], [0, 0, 0, 255]).unwrap();
        let sizes: Vec<(u32, u32)> = t.levels().iter().map(|l| (l.width(), l.height())).collect();
        assert_eq!(sizes, [(8, 8), (4, 4), (2, 2), (1, 1)]);
        // Half white, half black in linear light is linear 0.5: sRGB 188, not 128.
        assert_eq!(t.levels()[1].rgba8()[..4], [188, 188, 188, 255]);
        assert_eq!(t.levels()[3].rgba8(), [188, 188, 188, 255]);
        let odd = Texture::new(3, 1, vec![255; 12]).unwrap();
        let sizes: Vec<(u32, u32)> = odd.levels().iter().map(|l| (l.width(), l.height())).collect();
        assert_eq!(sizes, [(3, 1), (1, 1)]);
    }

    #[test]
    fn the_level_of_detail_picks_filters_and_levels() {
        let t = Texture::checkerboard(8, 8, [255, 255, 255, 255], [0, 0, 0, 255]).unwrap();
        let size = DVec2::splat(8.0);
        // One texel per pixel: λ = 0, magnified; four texels per pixel: λ = 2.
        assert_eq!(Sampler::level_of_detail(size, DVec2::new(0.125, 0.0), DVec2::ZERO), 0.0);
        assert_eq!(
            Sampler::level_of_detail(size, DVec2::new(0.0, 0.5), DVec2::new(0.1, 0.0)),
            2.0
        );
        let grey = srgb_to_linear(188);
        let trilinear = Sampler::default();
        let uv = DVec2::new(0.0625, 0.0625);
        assert_eq!(
            trilinear.sample(&t, uv, 0.0),
            DVec4::ONE,
            "magnified: level 0's white texel centre"
        );
        assert!((trilinear.sample(&t, uv, 1.0).x - grey).abs() < 1e-12);
        assert!(
            (trilinear.sample(&t, uv, 0.5).x - (1.0 + grey) / 2.0).abs() < 1e-12,
            "halfway to level 1"
        );
        assert!(
            (trilinear.sample(&t, uv, 9.0).x - grey).abs() < 1e-12,
            "clamped to the last level"
        );
        let nearest_level = Sampler {
            mipmap_filter: Some(Filter::Nearest),
            ..trilinear
        };
        assert_eq!(
            nearest_level.sample(&t, uv, 0.5),
            DVec4::ONE,
            "λ = ½ rounds down to level 0"
        );
        let level_zero = Sampler {
            mipmap_filter: None,
            ..trilinear
        };
        assert_eq!(
            level_zero.sample(&t, uv, 3.0),
            DVec4::ONE,
            "no mipmaps: level 0 even far away"
        );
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
