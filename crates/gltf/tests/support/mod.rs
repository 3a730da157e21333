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

/// A fresh temporary folder for one test.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("glint-gltf-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub mod build;

/// Writes `bytes` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}
