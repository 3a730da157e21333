//! glTF images → glint textures. Only the images a base-colour texture uses are read, each once however many
//! textures use it: data URIs, relative paths inside the asset's folder (resolved as buffer URIs are) or a
//! buffer view (GLB-embedded images). The bytes are read with the size cap and charged to the file's memory
//! budget; PNG and JPEG are decoded by the `image` crate under [`image::Limits`] — at most
//! [`MAX_TEXTURE_SIDE`] texels a side and no more memory than the budget has left — so a header claiming a huge
//! size fails before anything is allocated, and the decoded RGBA8 texels are charged too.
//!
//! An image that is missing, cannot be decoded, is not PNG or JPEG, or is too big never fails the file: it gives
//! a warning naming `images[i]` and the reason, and the materials using it are drawn without a texture.

use std::io::Cursor;
use std::path::Path;

use glint_scene::Texture;
use glint_scene::texture::MAX_TEXTURE_SIDE;
use gltf::json::Root;
use image::{DynamicImage, ImageDecoder, ImageFormat, ImageReader, Limits};

use crate::budget::MemoryBudget;
use crate::error::{WarningKind, Warnings};
use crate::source::{self, BufferSource};

/// Where an image's bytes come from, as the file says.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ImageSource {
    /// A `data:` URI, with its media type.
    DataUri {
        /// The media type in the URI (`image/png`, …).
        mime: String,
    },
    /// A file, by its URI as written (relative to the asset's folder).
    File {
        /// The URI.
        uri: String,
    },
    /// A buffer view (how a GLB embeds images).
    BufferView {
        /// The buffer view index.
        view: usize,
    },
    /// Neither a URI nor a buffer view.
    Nothing,
}

impl std::fmt::Display for ImageSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::DataUri { mime } => write!(f, "data URI ({mime})"),
            Self::File { uri } => write!(f, "file {uri:?}"),
            Self::BufferView { view } => write!(f, "bufferViews[{view}]"),
            Self::Nothing => write!(f, "no source"),
        }
    }
}

/// One image of the file.
#[derive(Debug, Clone, PartialEq)]
pub struct ImageDesc {
    /// The name in the file.
    pub name: Option<String>,
    /// Where its bytes come from.
    pub source: ImageSource,
    /// The declared `mimeType`, if any.
    pub mime_type: Option<String>,
    /// A base-colour texture uses it, so glint tried to decode it.
    pub used: bool,
    /// The decoded texels; `None` when unused, or when decoding failed (there is a warning naming the image).
    pub texture: Option<Texture>,
}

/// Why an image could not be used, and which kind of warning that is.
struct Failure {
    kind: WarningKind,
    reason: String,
}

impl Failure {
    fn broken(reason: impl Into<String>) -> Self {
        Self {
            kind: WarningKind::Repaired,
            reason: reason.into(),
        }
    }

    fn unsupported(reason: impl Into<String>) -> Self {
        Self {
            kind: WarningKind::Unsupported,
            reason: reason.into(),
        }
    }
}

/// Reads every image of the file, decoding those marked in `used` (a warning for each one that fails, and one
/// listing the images no base-colour texture uses).
pub(crate) fn load(
    root: &Root,
    buffers: &[Vec<u8>],
    base: &Path,
    used: &[bool],
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Vec<ImageDesc> {
    let mut out = Vec::with_capacity(root.images.len());
    let mut unused = Vec::new();
    for (i, json) in root.images.iter().enumerate() {
        let used = used.get(i).copied().unwrap_or(false);
        let source = match (&json.uri, json.buffer_view) {
            (Some(uri), _) if uri.starts_with("data:") => ImageSource::DataUri {
                mime: uri["data:".len()..]
                    .split([';', ','])
                    .next()
                    .unwrap_or_default()
                    .to_string(),
            },
            (Some(uri), _) => ImageSource::File { uri: uri.clone() },
            (None, Some(view)) => ImageSource::BufferView { view: view.value() },
            (None, None) => ImageSource::Nothing,
        };
        let mut desc = ImageDesc {
            name: json.name.clone(),
            source,
            mime_type: json.mime_type.as_ref().map(|m| m.0.clone()),
            used,
            texture: None,
        };
        if used {
            let at = format!("images[{i}]");
            let before = budget.remaining();
            match read_and_decode(root, buffers, base, json, budget, &at, warnings) {
                Ok(texture) => desc.texture = Some(texture),
                Err(f) => {
                    // Whatever a failed image had charged (bytes read before a decoding error) is given back.
                    budget.refund(before.saturating_sub(budget.remaining()));
                    warnings.push(
                        f.kind,
                        &at,
                        format!("{}: materials using it are drawn without a texture", f.reason),
                    );
                }
            }
        } else {
            unused.push(i);
        }
        out.push(desc);
    }
    if !unused.is_empty() {
        warnings.push(
            WarningKind::Unsupported,
            "images",
            format!(
                "images {unused:?} are used by no base-colour texture (the only textures glint draws): not decoded"
            ),
        );
    }
    out
}

/// Reads a PNG or JPEG file into a texture (a scene file's `File(path: …)` texture; [`crate::GltfPlugin`]
/// registers this as the world's `TextureFileReader`): read with the glTF files' size cap and decoded under the
/// same limits, within [`crate::DEFAULT_MEMORY_BUDGET`]. The error names the file and what is wrong.
pub fn read_texture_file(path: &Path) -> Result<Texture, String> {
    let mut budget = MemoryBudget::new(crate::DEFAULT_MEMORY_BUDGET);
    let named = |reason: String| format!("{}: {reason}", path.display());
    let bytes = source::read_capped(path, &mut budget).map_err(|e| named(e.to_string()))?;
    let format = Format::of_bytes(&bytes).ok_or_else(|| named("neither a PNG nor a JPEG image".into()))?;
    decode(&bytes, format, &mut budget).map_err(|f| named(f.reason))
}

/// The image formats glint decodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Format {
    Png,
    Jpeg,
}

impl Format {
    fn of_mime(mime: &str) -> Option<Self> {
        match mime {
            "image/png" => Some(Self::Png),
            "image/jpeg" => Some(Self::Jpeg),
            _ => None,
        }
    }

    /// The format the bytes' signature says.
    fn of_bytes(bytes: &[u8]) -> Option<Self> {
        if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
            Some(Self::Png)
        } else if bytes.starts_with(&[0xFF, 0xD8, 0xFF]) {
            Some(Self::Jpeg)
        } else {
            None
        }
    }

    fn mime(self) -> &'static str {
        match self {
            Self::Png => "image/png",
            Self::Jpeg => "image/jpeg",
        }
    }
}

fn read_and_decode(
    root: &Root,
    buffers: &[Vec<u8>],
    base: &Path,
    json: &gltf::json::Image,
    budget: &mut MemoryBudget,
    at: &str,
    warnings: &mut Warnings,
) -> Result<Texture, Failure> {
    let declared = json.mime_type.as_ref().map(|m| m.0.as_str());
    if json.uri.is_some() && json.buffer_view.is_some() {
        warnings.push(
            WarningKind::Data,
            at,
            "has both a uri and a bufferView (glTF allows one): the uri is read",
        );
    }
    // The encoded bytes: borrowed from a buffer, or read (and charged) here and refunded once decoded.
    let (bytes, charged, data_mime): (std::borrow::Cow<[u8]>, u64, Option<&str>) = match (&json.uri, json.buffer_view) {
        (Some(uri), _) => match source::resolve_uri(Some(uri), base).map_err(Failure::broken)? {
            BufferSource::Data { mime, payload, base64 } => {
                let before = budget.remaining();
                let data = source::decode_data(payload, base64, budget, at)
                    .map_err(|e| Failure::broken(format!("its data URI: {e}")))?;
                (data.into(), before - budget.remaining(), Some(mime))
            }
            BufferSource::File(file) => {
                let before = budget.remaining();
                let data = source::read_capped(&file, budget).map_err(|e| Failure::broken(e.to_string()))?;
                (data.into(), before - budget.remaining(), None)
            }
            BufferSource::Bin => return Err(Failure::broken("has no URI")),
        },
        (None, Some(view)) => {
            if declared.is_none() {
                warnings.push(
                    WarningKind::Data,
                    at,
                    "a bufferView image without a mimeType (glTF requires one)",
                );
            }
            let v = view.value();
            if root.buffer_views.get(v).is_some_and(|v| v.byte_stride.is_some()) {
                warnings.push(WarningKind::Data, at, "the image's bufferView has a byteStride");
            }
            let (bytes, _) = crate::accessor::view_bytes(root, buffers, v).map_err(Failure::broken)?;
            (bytes.into(), 0, None)
        }
        (None, None) => return Err(Failure::broken("has neither a uri nor a bufferView")),
    };
    // A data URI's media type and the mimeType both declare the format; application/octet-stream declares nothing.
    let declared = [data_mime, declared]
        .into_iter()
        .flatten()
        .find(|m| !m.is_empty() && *m != "application/octet-stream");
    if let Some(m) = declared
        && Format::of_mime(m).is_none()
    {
        budget.refund(charged);
        return Err(Failure::unsupported(format!(
            "media type {m:?} is not image/png or image/jpeg"
        )));
    }
    let Some(format) = Format::of_bytes(&bytes) else {
        budget.refund(charged);
        return Err(Failure::unsupported("its data is neither PNG nor JPEG"));
    };
    if let Some(m) = declared.filter(|m| *m != format.mime()) {
        warnings.push(
            WarningKind::Data,
            at,
            format!("declared {m:?} but the data is {}: decoded as that", format.mime()),
        );
    }
    let texture = decode(&bytes, format, budget);
    drop(bytes);
    budget.refund(charged);
    texture
}

/// The bytes of a `width`×`height` RGBA8 texture with its mipmap chain down to 1×1 (what `Texture::new` keeps).
fn mipmapped_bytes(width: u32, height: u32) -> u64 {
    let (mut w, mut h, mut total) = (u64::from(width), u64::from(height), 0u64);
    loop {
        total += w * h * 4;
        if w == 1 && h == 1 {
            return total;
        }
        (w, h) = ((w / 2).max(1), (h / 2).max(1));
    }
}

/// Decodes PNG or JPEG bytes into an RGBA8 texture, charging the texels with their mipmaps (and the decoder's own
/// output buffer while it lives) to the budget before they are allocated.
fn decode(bytes: &[u8], format: Format, budget: &mut MemoryBudget) -> Result<Texture, Failure> {
    let limits = |max_alloc: u64| {
        let mut limits = Limits::default();
        limits.max_image_width = Some(MAX_TEXTURE_SIDE);
        limits.max_image_height = Some(MAX_TEXTURE_SIDE);
        limits.max_alloc = Some(max_alloc);
        limits
    };
    let image_format = match format {
        Format::Png => ImageFormat::Png,
        Format::Jpeg => ImageFormat::Jpeg,
    };
    let mut reader = ImageReader::with_format(Cursor::new(bytes), image_format);
    reader.limits(limits(budget.remaining()));
    let name = format.mime();
    let mut decoder = reader.into_decoder().map_err(|e| match e {
        image::ImageError::Limits(_) => Failure::unsupported(format!(
            "the {name} header claims more than {MAX_TEXTURE_SIDE} texels a side or more memory than the \
             file's budget has left ({e})"
        )),
        e => Failure::broken(format!("cannot decode the {name} header: {}", one_line(&e))),
    })?;
    let (width, height) = decoder.dimensions();
    if width == 0 || height == 0 || width > MAX_TEXTURE_SIDE || height > MAX_TEXTURE_SIDE {
        return Err(Failure::unsupported(format!(
            "{width}×{height} texels: each side must be 1 to {MAX_TEXTURE_SIDE}"
        )));
    }
    let texels = mipmapped_bytes(width, height);
    let output = decoder.total_bytes();
    let charge = texels.saturating_add(output);
    budget
        .charge(charge, "the decoded image")
        .map_err(|e| Failure::unsupported(format!("{width}×{height} texels: {e}")))?;
    // The decoder's own allocations: its output (charged above) and what the budget has left.
    if let Err(e) = decoder.set_limits(limits(budget.remaining().saturating_add(output))) {
        budget.refund(charge);
        return Err(Failure::unsupported(format!("{width}×{height} texels: {e}")));
    }
    let decoded = DynamicImage::from_decoder(decoder).map_err(|e| {
        budget.refund(charge);
        Failure::broken(format!(
            "cannot decode the {width}×{height} {name} image: {}",
            one_line(&e)
        ))
    })?;
    // The conversion to RGBA8 (free where the image already is RGBA8) frees the decoder's output.
    let rgba = decoded.into_rgba8().into_raw();
    budget.refund(output);
    Texture::new(width, height, rgba).map_err(|e| {
        budget.refund(texels);
        Failure::broken(e.to_string())
    })
}

/// A decoder's message on one line (some end in a newline).
fn one_line(e: &image::ImageError) -> String {
    e.to_string().split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(width: u32, height: u32, rgba: &[u8]) -> Vec<u8> {
        let mut out = Vec::new();
        image::RgbaImage::from_raw(width, height, rgba.to_vec())
            .unwrap()
            .write_to(&mut Cursor::new(&mut out), ImageFormat::Png)
            .unwrap();
        out
    }

    /// A PNG whose IHDR claims `width`×`height` RGBA8 texels, followed by an empty IDAT and IEND: a header that
    /// parses, and no image data.
    fn png_header(width: u32, height: u32) -> Vec<u8> {
        let mut ihdr = Vec::new();
        ihdr.extend(width.to_be_bytes());
        ihdr.extend(height.to_be_bytes());
        ihdr.extend([8, 6, 0, 0, 0]);
        let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
        for (kind, data) in [(b"IHDR", ihdr.as_slice()), (b"IDAT", &[]), (b"IEND", &[])] {
            out.extend((data.len() as u32).to_be_bytes());
            let mut chunk = kind.to_vec();
            chunk.extend(data);
            out.extend(&chunk);
            out.extend(crc32(&chunk).to_be_bytes());
        }
        out
    }

    fn crc32(bytes: &[u8]) -> u32 {
        let mut crc = 0xFFFF_FFFFu32;
        for &b in bytes {
            crc ^= u32::from(b);
            for _ in 0..8 {
                crc = if crc & 1 == 1 {
                    (crc >> 1) ^ 0xEDB8_8320
                } else {
                    crc >> 1
                };
            }
        }
        !crc
    }

    #[test]
    fn a_png_decodes_to_its_rgba8_texels_and_the_texels_are_charged() {
        let texels = [255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0, 10, 20, 30, 40];
        let mut budget = MemoryBudget::new(1 << 20);
        let texture = decode(&png(2, 2, &texels), Format::Png, &mut budget)
            .map_err(|f| f.reason)
            .unwrap();
        assert_eq!((texture.width(), texture.height()), (2, 2));
        assert_eq!(texture.rgba8(), texels);
        assert_eq!(budget.remaining(), (1 << 20) - 20, "2×2 texels and the 1×1 mipmap");
    }

    #[test]
    fn a_header_claiming_a_huge_image_fails_without_allocating() {
        let mut budget = MemoryBudget::new(1 << 30);
        let start = std::time::Instant::now();
        let f = decode(&png_header(100_000, 100_000), Format::Png, &mut budget)
            .err()
            .unwrap();
        assert_eq!(f.kind, WarningKind::Unsupported, "{}", f.reason);
        assert_eq!(budget.remaining(), 1 << 30);
        assert!(start.elapsed().as_secs_f64() < 1.0);
        // Within the side limit but over the budget: refused by the budget, nothing charged.
        let mut small = MemoryBudget::new(1 << 20);
        let f = decode(&png_header(8192, 8192), Format::Png, &mut small).err().unwrap();
        assert_eq!(f.kind, WarningKind::Unsupported, "{}", f.reason);
        assert_eq!(small.remaining(), 1 << 20);
    }

    #[test]
    fn a_failed_image_gives_back_what_it_charged() {
        use base64::Engine;
        let uri = |bytes: &[u8]| {
            format!(
                "data:image/png;base64,{}",
                base64::engine::general_purpose::STANDARD.encode(bytes)
            )
        };
        // 80000 base64 characters charged as 60000 bytes, then refused for the bad last character.
        let bad_base64 = format!("data:image/png;base64,{}!", "A".repeat(79_999));
        let text = format!(
            r#"{{"asset":{{"version":"2.0"}},"images":[{{"uri":"{bad_base64}"}},{{"uri":"{bad_base64}"}},{{"uri":"{}"}}]}}"#,
            uri(&png(1, 1, &[1, 2, 3, 4]))
        );
        let root = Root::from_str(&text).unwrap();
        // Room for the bad image's charge once, not twice.
        let mut budget = MemoryBudget::new(100_000);
        let mut warnings = Warnings::default();
        let images = load(
            &root,
            &[],
            Path::new("."),
            &[true, true, true],
            &mut budget,
            &mut warnings,
        );
        assert!(images[2].texture.is_some(), "{:?}", warnings.0);
        assert_eq!(warnings.0.len(), 2);
        assert!(warnings.0[1].message.contains("base64"), "{}", warnings.0[1]);
        assert_eq!(budget.remaining(), 100_000 - 4, "only the decoded texels stay charged");
    }

    #[test]
    fn truncated_and_foreign_bytes_are_refused_and_refunded() {
        let mut budget = MemoryBudget::new(1 << 20);
        let f = decode(&png_header(4, 4), Format::Png, &mut budget).err().unwrap();
        assert_eq!(f.kind, WarningKind::Repaired, "{}", f.reason);
        assert_eq!(budget.remaining(), 1 << 20);
        assert!(decode(b"\xFF\xD8\xFF not really", Format::Jpeg, &mut budget).is_err());
        assert_eq!(budget.remaining(), 1 << 20);
        assert_eq!(Format::of_bytes(b"GIF89a"), None);
    }
}
