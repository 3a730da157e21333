//! Sizes checked against the device's limits and glint's image memory budget before anything is drawn, so that
//! an oversized texture, image or buffer is an error naming it and the limit, not a wgpu validation dump or the
//! out-of-memory killer. What can be split instead (a mesh over the storage-binding limit) is split (`mesh_chunks`).

use crate::RenderError;

/// The default most memory an image target may take, bytes: 2 GiB for the colour image, its read-back buffer and
/// the image handed back (4 bytes a pixel each), the depth attachment (4 bytes a sample) and, with MSAA, the
/// multisampled colour attachment (4 bytes a sample). 8192×8192 without MSAA (1 GiB) passes; 16384×16384 (4 GiB)
/// does not. `Renderer::set_image_memory_budget` changes it.
pub const IMAGE_MEMORY_BUDGET: u64 = 2 << 30;

/// Bytes an image target of `width`×`height` pixels with `samples` samples a pixel takes (see
/// [`IMAGE_MEMORY_BUDGET`]).
pub fn image_bytes(width: u32, height: u32, samples: u32) -> u64 {
    let pixels = u64::from(width) * u64::from(height);
    let samples = u64::from(samples);
    let multisampled_colour = if samples > 1 { 4 * samples } else { 0 };
    pixels * (3 * 4 + 4 * samples + multisampled_colour)
}

/// The largest binding a buffer may have on `limits`, bytes.
pub fn max_binding(limits: &wgpu::Limits) -> u64 {
    limits.max_storage_buffer_binding_size.min(limits.max_buffer_size)
}

/// Checks an image of `width`×`height` with `samples` against the device's texture side and `budget` bytes.
pub fn check_image(
    limits: &wgpu::Limits,
    budget: u64,
    width: u32,
    height: u32,
    samples: u32,
) -> Result<(), RenderError> {
    check_side(
        limits,
        format!("the {width}×{height} image's longer side"),
        width,
        height,
        "pixels",
    )?;
    let bytes = image_bytes(width, height, samples);
    if bytes > budget {
        return Err(RenderError::OverLimit {
            what: format!("the {width}×{height} image with {samples} sample(s) a pixel (attachments and read-back)"),
            size: bytes,
            limit_name: "the image memory budget",
            limit: budget,
            unit: "bytes",
        });
    }
    Ok(())
}

/// Checks a texture of `width`×`height` texels, named `what`, against the device's largest texture side.
pub fn check_texture(limits: &wgpu::Limits, what: &str, width: u32, height: u32) -> Result<(), RenderError> {
    let what = format!("{what} ({width}×{height} texels): its longer side");
    check_side(limits, what, width, height, "texels")
}

/// Checks the longer side of a `width`×`height` texture (an image or a texture, `what`) against the device's.
fn check_side(
    limits: &wgpu::Limits,
    what: String,
    width: u32,
    height: u32,
    unit: &'static str,
) -> Result<(), RenderError> {
    let side = width.max(height);
    if side > limits.max_texture_dimension_2d {
        return Err(RenderError::OverLimit {
            what,
            size: u64::from(side),
            limit_name: "this adapter's largest texture side",
            limit: u64::from(limits.max_texture_dimension_2d),
            unit,
        });
    }
    Ok(())
}

/// Checks a per-frame buffer of `bytes` (the object records, the lights), named `what`, against the binding limit.
pub fn check_buffer(limits: &wgpu::Limits, what: &str, bytes: u64) -> Result<(), RenderError> {
    if bytes > max_binding(limits) {
        return Err(RenderError::OverLimit {
            what: what.to_string(),
            size: bytes,
            limit_name: "this adapter's largest storage-buffer binding",
            limit: max_binding(limits),
            unit: "bytes",
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budget_takes_8192_squared_and_refuses_16384_squared_naming_both_numbers() {
        let limits = wgpu::Limits {
            max_texture_dimension_2d: 16384,
            ..wgpu::Limits::default()
        };
        assert!(check_image(&limits, IMAGE_MEMORY_BUDGET, 8192, 8192, 1).is_ok());
        let error = check_image(&limits, IMAGE_MEMORY_BUDGET, 16384, 16384, 1)
            .unwrap_err()
            .to_string();
        assert!(error.contains("16384×16384"), "{error}");
        assert!(error.contains(&image_bytes(16384, 16384, 1).to_string()), "{error}");
        assert!(error.contains(&IMAGE_MEMORY_BUDGET.to_string()), "{error}");
    }

    #[test]
    fn msaa_counts_its_multisampled_colour_and_depth() {
        assert_eq!(image_bytes(10, 10, 1), 100 * 16);
        assert_eq!(image_bytes(10, 10, 4), 100 * (12 + 16 + 16));
    }

    #[test]
    fn a_side_over_the_device_limit_is_refused_with_the_limit() {
        let limits = wgpu::Limits::default();
        let side = limits.max_texture_dimension_2d + 1;
        let error = check_image(&limits, u64::MAX, side, 1, 1).unwrap_err().to_string();
        assert!(error.contains(&limits.max_texture_dimension_2d.to_string()), "{error}");
        let error = check_texture(&limits, "texture 3", side, 4).unwrap_err().to_string();
        assert!(error.contains("texture 3") && error.contains("texels"), "{error}");
    }
}
