//! What the glTF tests share: where the sample models are (skipped with a printed reason where absent).

#![allow(dead_code)] // each test file uses part of it

use std::path::{Path, PathBuf};

/// `../shared/gltf-samples` beside the repository, or `None` (with the reason printed) where it is absent.
pub fn samples() -> Option<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/gltf-samples");
    if dir.is_dir() {
        Some(dir)
    } else {
        println!(
            "skipped: {} is absent (the glTF samples live beside the repository)",
            dir.display()
        );
        None
    }
}

/// The sample `name`'s .gltf file.
pub fn sample(name: &str) -> Option<PathBuf> {
    samples().map(|d| d.join(name).join(format!("{name}.gltf")))
}

/// A temporary folder that is removed, with everything in it, when dropped (when the test ends, passed or
/// failed); it derefs to its path. Keep it in a local for as long as its files are used.
pub struct TempDir(tempfile::TempDir);

impl std::ops::Deref for TempDir {
    type Target = Path;

    fn deref(&self) -> &Path {
        self.0.path()
    }
}

impl AsRef<Path> for TempDir {
    fn as_ref(&self) -> &Path {
        self.0.path()
    }
}

/// A fresh, empty temporary folder `glint-gltf-{name}-…` for one test, removed when the returned value drops.
pub fn temp_dir(name: &str) -> TempDir {
    TempDir(
        tempfile::Builder::new()
            .prefix(&format!("glint-gltf-{name}-"))
            .tempdir()
            .unwrap(),
    )
}

pub mod build;

/// Writes `bytes` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}
