//! Errors (the file cannot be used) and warnings (the file is used, with something left out or repaired).

use std::fmt;
use std::path::PathBuf;

use thiserror::Error;

/// Why a glTF file could not be loaded or spawned. Every error names the file; nothing is spawned when one occurs.
#[derive(Debug, Error)]
#[error("{}: {problem}", path.display())]
pub struct GltfError {
    /// The .gltf or .glb file.
    pub path: PathBuf,
    /// What is wrong.
    pub problem: Problem,
}

/// What is wrong with a glTF file.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Problem {
    /// The file, or an external buffer it names, could not be read.
    #[error("cannot read {what}: {reason}")]
    Io {
        /// The file or URI.
        what: String,
        /// The operating system's reason.
        reason: String,
    },
    /// Reading the file would use more memory than its budget allows.
    #[error("over the memory budget: {0}")]
    Budget(String),
    /// The GLB container is malformed.
    #[error("invalid GLB container: {0}")]
    Glb(String),
    /// The JSON does not parse as glTF.
    #[error("invalid glTF JSON: {0}")]
    Json(String),
    /// The JSON parses but breaks the glTF schema (references out of range, missing required values, …).
    #[error("invalid glTF: {0}")]
    Schema(String),
    /// The file requires an extension glint does not implement.
    #[error("requires extension {0}, which glint does not support")]
    UnsupportedExtension(String),
    /// A buffer URI is not a data URI or a relative path inside the asset's folder.
    #[error("buffer {buffer}: {reason}")]
    Uri {
        /// The buffer index.
        buffer: usize,
        /// What is wrong with the URI.
        reason: String,
    },
    /// Binary data is inconsistent: a range outside its buffer, an index beyond the vertices, a non-finite position.
    #[error("{at}: {reason}")]
    Data {
        /// Where, e.g. `accessors[3]` or `meshes[0].primitives[1]`.
        at: String,
        /// What is wrong.
        reason: String,
    },
    /// The scene asked for does not exist.
    #[error("scene {index} does not exist (the file has {count})")]
    NoSuchScene {
        /// The index asked for.
        index: usize,
        /// How many scenes the file has.
        count: usize,
    },
    /// The file has no scene to spawn, and none was asked for.
    #[error("the file has no scene")]
    NoScene,
}

impl Problem {
    /// A data problem at `at`.
    pub(crate) fn data(at: impl Into<String>, reason: impl Into<String>) -> Self {
        Self::Data {
            at: at.into(),
            reason: reason.into(),
        }
    }
}

/// What a warning is about; each kind is listed in `docs/gltf.md` with what glint does about it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum WarningKind {
    /// A feature glint does not draw (points and lines, textures other than the base colour,
    /// texCoord ≠ 0, images that are not PNG or JPEG or are over glint's limits, unknown extensions): it is left
    /// out and the rest of the file is used.
    Unsupported,
    /// A value breaks the specification but is repaired or dropped: non-unit rotations are normalised, a broken
    /// camera, light or animation channel is left out, out-of-range factors and colours are clamped, a missing or
    /// undecodable image or an unresolved texture reference leaves its materials untextured, skin weights that do
    /// not sum to 1 are renormalised, a skin and a mesh that do not match leave the mesh unskinned.
    Repaired,
    /// The node graph is not a forest (a node with two parents, a cycle, a scene listing a non-root node): the
    /// offending edge is dropped.
    Hierarchy,
    /// Data that glint does not need is inconsistent (declared min/max that the data does not match, an
    /// unaligned offset, an unused accessor holding NaN): glint reads it as it is.
    Data,
}

/// Something glint left out of, or repaired in, a file it loaded.
#[derive(Debug, Clone, PartialEq)]
pub struct GltfWarning {
    /// The kind, for tallies and tests.
    pub kind: WarningKind,
    /// Where, as a JSON path (`nodes[2]`, `meshes[0].primitives[1]`).
    pub at: String,
    /// What was found and what glint did.
    pub message: String,
}

impl fmt::Display for GltfWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.at, self.message)
    }
}

/// Collects warnings while a file loads.
#[derive(Debug, Default)]
pub(crate) struct Warnings(pub Vec<GltfWarning>);

impl Warnings {
    /// Records a warning.
    pub fn push(&mut self, kind: WarningKind, at: impl Into<String>, message: impl Into<String>) {
        self.0.push(GltfWarning {
            kind,
            at: at.into(),
            message: message.into(),
        });
    }
}
