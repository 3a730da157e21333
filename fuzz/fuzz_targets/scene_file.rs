//! Fuzzes scene files: any bytes, parsed as a RON scene, must load or fail with an error — never panic, abort,
//! overflow the stack or hang — and whatever loads must spawn or fail with an error, nothing spawned half-way.
//!
//! The input is taken to live in `assets/scenes/`, and its `Gltf(path: …)` meshes and `File(path: …)` images are
//! read only from inside `assets/` (anything else is refused before it is opened), through glint_gltf's own
//! readers. Scenes whose primitives total more than 200,000 vertices, or with checkerboards over 512 texels, are
//! parsed but not spawned: the budgets past which a scene is refused are tested in glint_scene's unit tests, and
//! building a 40-million-vertex mesh per input would only slow the fuzzer down.
//!
//! `RUSTC_BOOTSTRAP=1 cargo fuzz run scene_file -- -max_total_time=300` (from the repository root; seed
//! `fuzz/corpus/scene_file/` with `assets/scenes/*.ron` first).

#![no_main]

use std::path::{Path, PathBuf};

use glint_scene::scene_file::desc::{ImageDesc, MeshDesc, NodeDesc};
use glint_scene::{Mesh, MeshError, MeshFileReader, SceneFile, Texture, TextureFileReader};
use libfuzzer_sys::fuzz_target;

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets")
}

/// `path` if it resolves to a file inside `assets/`.
fn confined(path: &Path) -> Option<PathBuf> {
    let root = assets().canonicalize().ok()?;
    path.canonicalize().ok().filter(|p| p.starts_with(&root))
}

fn read_mesh(path: &Path) -> Result<Mesh, MeshError> {
    match confined(path) {
        Some(inside) => glint_gltf::read_first_mesh(&inside),
        None => Err(MeshError::Invalid(format!("{}: outside the fuzz folder", path.display()))),
    }
}

fn read_texture(path: &Path) -> Result<Texture, String> {
    match confined(path) {
        Some(inside) => glint_gltf::image::read_texture_file(&inside),
        None => Err(format!("{}: outside the fuzz folder", path.display())),
    }
}

/// True when spawning the scene stays quick: small primitives and checkerboards.
fn small(nodes: &[NodeDesc]) -> bool {
    fn visit(nodes: &[NodeDesc], vertices: &mut u64) -> bool {
        nodes.iter().all(|node| {
            *vertices += node.mesh.as_ref().and_then(MeshDesc::vertex_count).unwrap_or(0);
            let texture_ok = match node.texture.as_ref().map(|t| &t.image) {
                Some(ImageDesc::Checkerboard { size, .. }) => *size <= 512,
                _ => true,
            };
            texture_ok && visit(&node.children, vertices)
        })
    }
    let mut vertices = 0;
    visit(nodes, &mut vertices) && vertices <= 200_000
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let path = assets().join("scenes/fuzz-input.ron");
    let Ok(scene) = SceneFile::parse(text, &path) else {
        return;
    };
    if !small(&scene.desc().nodes) {
        return;
    }
    let mut world = bevy_ecs::world::World::new();
    world.insert_resource(MeshFileReader(read_mesh));
    world.insert_resource(TextureFileReader(read_texture));
    let entities_before = world.entities().count_spawned();
    if scene.spawn(&mut world).is_err() {
        assert_eq!(world.entities().count_spawned(), entities_before, "a failed spawn spawned nothing");
    }
});
