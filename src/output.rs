//! Writing output files so that a failure loses nothing: the folder made where needed, the file written under a
//! temporary name beside it and renamed into place.

use std::path::Path;

use anyhow::Context;

/// Creates the folder `path` will be written in (the current one for a bare file name).
pub fn create_parent_folder(path: &Path) -> anyhow::Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the folder", dir.display()))
}

/// Writes `image` to `out` as a PNG through a temporary file in the same folder renamed into place, so a failure
/// leaves any earlier file untouched.
pub fn write_png(image: &image::RgbaImage, out: &Path) -> anyhow::Result<()> {
    create_parent_folder(out)?;
    let tmp = out.with_extension("png.partial");
    image
        .save_with_format(&tmp, image::ImageFormat::Png)
        .with_context(|| format!("{}: cannot write", tmp.display()))?;
    std::fs::rename(&tmp, out).with_context(|| format!("{}: cannot write", out.display()))?;
    Ok(())
}
