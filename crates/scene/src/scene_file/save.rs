//! Writing scene files: [`SceneFile::to_ron`] gives the text, [`SceneFile::save`] writes it to a file. Every value
//! is written in a form that reads back to exactly it, bit for bit: numbers as RON writes them (the shortest
//! decimal that parses back to the same `f64`), angles as the degree values that convert back to the radians
//! kept, rotations as an axis and degrees where some read back exactly and as a `Quaternion` where none do.

use std::ffi::{OsStr, OsString};
use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use ron::extensions::Extensions;
use ron::ser::PrettyConfig;
use serde::ser::Error as _;
use serde::{Serialize, Serializer};

use super::desc::{
    CameraDesc, Colour, LightDesc, MaterialDesc, RawCamera, RawLight, RawMaterial, RawTransform, Rgba, SpotDesc,
    TransformDesc, same_bits,
};
use super::rotation::{RawRotation, exact_degrees};
use super::{SceneError, SceneFile, budget};

impl SceneFile {
    /// The scene as RON text that [`SceneFile::parse`] reads back into exactly this scene, every number to the
    /// bit: `Scene(...)` pretty-printed, with the field names of `docs/scene-format.md`, leaving out the fields
    /// that hold their defaults.
    ///
    /// Fails, naming [`path`](Self::path), where the text would not load (the scene has no camera or is over a
    /// [`budget`]) or a value has no exact form in the format: an orthographic camera, an angle set in radians
    /// that no degree value gives, a rotation that is not a unit quaternion, a number that is not finite.
    pub fn to_ron(&self) -> Result<String, SceneError> {
        self.ron_text(&self.path)
    }

    /// Writes [`to_ron`](Self::to_ron)'s text to `path`: into a new temporary file in `path`'s folder, flushed to
    /// disk, then renamed over `path`, so that `path` holds its old contents or the whole new scene, never a part.
    /// On failure an existing file is left untouched and no temporary file is left behind. Errors name `path`.
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), SceneError> {
        let path = path.as_ref();
        let text = self.ron_text(path)?;
        write_atomically(path, text.as_bytes()).map_err(|source| SceneError::Write {
            path: path.to_path_buf(),
            source,
        })
    }

    /// The text of [`to_ron`](Self::to_ron), its errors naming `path`; it is parsed back and compared before it
    /// is handed out.
    fn ron_text(&self, path: &Path) -> Result<String, SceneError> {
        let not_writable = |reason: String| SceneError::NotWritable {
            path: path.to_path_buf(),
            reason,
        };
        // The serializer recurses per level, as the parser does: refuse a tree the parser would refuse first.
        budget::check_tree(path, &self.desc.nodes)?;
        let config = PrettyConfig::new().new_line("\n").indentor("    ");
        let body = ron::Options::default()
            .with_default_extension(Extensions::IMPLICIT_SOME)
            .with_recursion_limit(budget::RON_RECURSION_LIMIT)
            .to_string_pretty(&self.desc, config)
            .map_err(|e| not_writable(e.to_string()))?;
        // The struct name is written for the top level only, as the format does (`Scene(...)`, nodes `(...)`).
        let text = format!("Scene{body}\n");
        let read_back = Self::parse(&text, path).map_err(|e| match e {
            SceneError::Parse { message, .. } => not_writable(message),
            other => other,
        })?;
        if read_back.desc != self.desc {
            return Err(not_writable(
                "a value would not read back unchanged (a number that is NaN?)".into(),
            ));
        }
        Ok(text)
    }
}

/// Writes `bytes` to a new temporary file beside `path`, flushes it to disk and renames it over `path`; removes
/// the temporary file if anything fails. A file replaced keeps its permissions.
fn write_atomically(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "the path names no file"))?;
    let folder = match path.parent() {
        Some(folder) if !folder.as_os_str().is_empty() => folder,
        _ => Path::new("."),
    };
    let (temporary, mut file) = create_temporary(folder, name)?;
    let written = (|| {
        file.write_all(bytes)?;
        if let Ok(existing) = std::fs::metadata(path) {
            file.set_permissions(existing.permissions())?;
        }
        file.sync_all()?;
        drop(file);
        std::fs::rename(&temporary, path)
    })();
    if written.is_err() {
        // The error that matters is the one above; a temporary file that cannot be removed is left.
        let _ = std::fs::remove_file(&temporary);
    }
    written
}

/// A new file `.NAME.PID.N.tmp` in `folder`, created here (never one that was there).
fn create_temporary(folder: &Path, name: &OsStr) -> io::Result<(PathBuf, File)> {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    for _ in 0..64 {
        let mut temporary = OsString::from(".");
        temporary.push(name);
        temporary.push(format!(
            ".{}.{}.tmp",
            std::process::id(),
            NEXT.fetch_add(1, Ordering::Relaxed)
        ));
        let temporary = folder.join(temporary);
        match OpenOptions::new().write(true).create_new(true).open(&temporary) {
            Ok(file) => return Ok((temporary, file)),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
    Err(io::Error::new(
        io::ErrorKind::AlreadyExists,
        "no free name for a temporary file",
    ))
}

impl From<Colour> for Rgba {
    fn from(colour: Colour) -> Self {
        colour.0.into()
    }
}

impl From<MaterialDesc> for RawMaterial {
    fn from(MaterialDesc(m): MaterialDesc) -> Self {
        Self {
            ambient: m.ambient().into(),
            diffuse: m.diffuse().into(),
            specular: m.specular().into(),
            shininess: m.shininess(),
            specular_model: m.specular_model(),
            model_params: m.model_params().into(),
            cull_back_faces: m.cull_back_faces(),
            two_sided: m.two_sided(),
            emission: m.emission().into(),
            alpha_mode: m.alpha_mode(),
            tinted_emission: m.tinted_emission(),
        }
    }
}

impl TryFrom<TransformDesc> for RawTransform {
    type Error = String;
    fn try_from(TransformDesc(t): TransformDesc) -> Result<Self, String> {
        let unless =
            |v: glam::DVec3, default: glam::DVec3| (!same_bits(v.to_array(), default.to_array())).then(|| v.into());
        Ok(Self {
            translation: unless(t.translation, glam::DVec3::ZERO),
            rotation: RawRotation::exact(t.rotation)?,
            look_at: None,
            scale: unless(t.scale, glam::DVec3::ONE),
        })
    }
}

impl TryFrom<LightDesc> for RawLight {
    type Error = String;
    fn try_from(LightDesc(l): LightDesc) -> Result<Self, String> {
        let spot = match l.spot() {
            None => None,
            Some(spot) => Some(SpotDesc {
                direction: spot.direction.into(),
                cutoff_degrees: exact_degrees(spot.cutoff)
                    .ok_or_else(|| format!("light: spot cut-off {} rad has no exact value in degrees", spot.cutoff))?,
                exponent: spot.exponent,
            }),
        };
        let a = l.attenuation();
        Ok(Self {
            position: l.position().into(),
            ambient: l.ambient().into(),
            diffuse: l.diffuse().into(),
            specular: l.specular().into(),
            attenuation: (a.constant, a.linear, a.quadratic),
            spot,
            range: l.range(),
            enabled: l.is_enabled(),
        })
    }
}

impl TryFrom<CameraDesc> for RawCamera {
    type Error = String;
    fn try_from(CameraDesc(c): CameraDesc) -> Result<Self, String> {
        let fov_y = c
            .fov_y()
            .ok_or("camera: the scene format has perspective cameras only, not orthographic ones")?;
        let fov_y_degrees = exact_degrees(fov_y)
            .ok_or_else(|| format!("camera: field of view {fov_y} rad has no exact value in degrees"))?;
        Ok(Self {
            fov_y_degrees,
            near: c.near(),
            far: c.far(),
            viewer: c.viewer(),
            msaa: c.msaa(),
            detail: c.detail(),
        })
    }
}

/// `Serialize` through the raw form `$raw`, whose conversion may fail (the message becomes the error).
macro_rules! serialize_through {
    ($($desc:ty => $raw:ty),* $(,)?) => {$(
        impl Serialize for $desc {
            fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                <$raw>::try_from(*self).map_err(S::Error::custom)?.serialize(serializer)
            }
        }
    )*};
}

serialize_through!(TransformDesc => RawTransform, LightDesc => RawLight, CameraDesc => RawCamera);

#[cfg(test)]
mod strategies;
#[cfg(test)]
mod tests;
