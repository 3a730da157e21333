//! The first mesh of a file as one glint mesh, for scene files' `Gltf(path: …)` meshes.

use std::path::Path;

use glint_scene::{Mesh, MeshError};

use crate::document::GltfScene;

/// Reads the first mesh of a .gltf/.glb file, every drawable primitive merged into one mesh (materials are not
/// kept: the scene file gives the node its material). Texture coordinates and vertex colours are kept where every
/// primitive has them. Primitives without normals have flat normals.
pub fn read_first_mesh(path: &Path) -> Result<Mesh, MeshError> {
    let file_error = |reason: String| MeshError::File {
        path: path.to_path_buf(),
        reason,
    };
    let scene = GltfScene::load(path).map_err(|e| file_error(e.problem.to_string()))?;
    if scene.mesh_count() == 0 {
        return Err(file_error("the file has no mesh".into()));
    }
    let (mut positions, mut normals, mut indices) = (Vec::new(), Vec::new(), Vec::new());
    let (mut uvs, mut colours) = (Some(Vec::new()), Some(Vec::new()));
    for (mesh, _) in scene.mesh_primitives(0) {
        let base = u32::try_from(positions.len()).map_err(|_| file_error("too many vertices".into()))?;
        positions.extend_from_slice(mesh.positions());
        normals.extend_from_slice(mesh.normals());
        uvs = uvs.zip(mesh.texture_coordinates()).map(|(mut all, these)| {
            all.extend_from_slice(these);
            all
        });
        colours = colours.zip(mesh.colours()).map(|(mut all, these)| {
            all.extend_from_slice(these);
            all
        });
        for &i in mesh.indices() {
            indices.push(
                base.checked_add(i)
                    .ok_or_else(|| file_error("too many vertices".into()))?,
            );
        }
    }
    if indices.is_empty() {
        return Err(file_error("the first mesh has no triangles".into()));
    }
    let mut mesh = Mesh::new(positions, normals, indices)?;
    if let Some(uvs) = uvs {
        mesh = mesh.with_texture_coordinates(uvs)?;
    }
    if let Some(colours) = colours {
        mesh = mesh.with_colours(colours)?;
    }
    Ok(mesh)
}
