//! The caps on what a scene file may ask for, so that a file (user input) cannot exhaust memory or the stack: each
//! is checked before the work it bounds, and each refusal names the limit and the value that passed it.

use std::path::Path;

use super::SceneError;
#[cfg(doc)]
use super::desc::MeshDesc;
use super::desc::NodeDesc;

/// The largest scene file read, bytes (64 MiB: the shipped scenes are a few KiB).
pub const MAX_SCENE_FILE_BYTES: u64 = 64 << 20;
/// The deepest nesting of nodes (`children` inside `children`), levels: the hierarchy is walked recursively when
/// spawned, and RON's parser recurses per level too.
pub const MAX_NODE_DEPTH: usize = 64;
/// The most nodes a scene file may hold.
pub const MAX_NODES: usize = 100_000;
/// The most vertices the scene's primitive meshes may have together, each distinct description counted once
/// (40 million, about 1.3 GB of positions, normals and texture coordinates; a 4096×4096 sphere has 16.8 million).
/// glTF meshes are bounded by the importer's own budget.
pub const MAX_SCENE_VERTICES: u64 = 40_000_000;
/// RON's recursion limit while parsing: enough for [`MAX_NODE_DEPTH`] levels of nodes (each takes four levels
/// of RON's structs, sequences and options), so that passing it means the file nests too deeply.
pub(crate) const RON_RECURSION_LIMIT: usize = 4 * MAX_NODE_DEPTH + 16;

fn over(path: &Path, what: String, value: u64, limit: u64) -> SceneError {
    SceneError::OverBudget {
        path: path.to_path_buf(),
        what,
        value,
        limit,
    }
}

/// The error for nodes nested deeper than [`MAX_NODE_DEPTH`], found at `place`.
pub(crate) fn too_deep(path: &Path, place: String) -> SceneError {
    SceneError::TooDeep {
        path: path.to_path_buf(),
        place,
        limit: MAX_NODE_DEPTH,
    }
}

/// Checks the file's size before it is read.
pub(crate) fn check_file_size(path: &Path, bytes: u64) -> Result<(), SceneError> {
    if bytes > MAX_SCENE_FILE_BYTES {
        return Err(over(
            path,
            "the file's size in bytes".into(),
            bytes,
            MAX_SCENE_FILE_BYTES,
        ));
    }
    Ok(())
}

/// Checks the parsed tree's depth and node count.
pub(crate) fn check_tree(path: &Path, nodes: &[NodeDesc]) -> Result<(), SceneError> {
    fn measure(nodes: &[NodeDesc], depth: usize, deepest: &mut usize, count: &mut usize) {
        for node in nodes {
            *deepest = (*deepest).max(depth);
            *count += 1;
            // Below the limit only: a deeper tree is refused whatever lies further down.
            if depth <= MAX_NODE_DEPTH {
                measure(&node.children, depth + 1, deepest, count);
            }
        }
    }
    let (mut deepest, mut count) = (0, 0);
    measure(nodes, 1, &mut deepest, &mut count);
    if deepest > MAX_NODE_DEPTH {
        return Err(too_deep(path, format!("a node at level {}", MAX_NODE_DEPTH + 1)));
    }
    if count > MAX_NODES {
        return Err(over(path, "its number of nodes".into(), count as u64, MAX_NODES as u64));
    }
    Ok(())
}

/// Checks the vertices of the distinct primitive meshes ([`MeshDesc::vertex_count`], summed) before any is built.
pub(crate) fn check_vertices(path: &Path, total: u64) -> Result<(), SceneError> {
    if total > MAX_SCENE_VERTICES {
        let what = "the number of vertices of its primitive meshes".to_string();
        return Err(over(path, what, total, MAX_SCENE_VERTICES));
    }
    Ok(())
}
