//! Fuzzes the glTF importer: any bytes, as a .gltf or a .glb, must load or fail with an error — never panic, abort
//! or hang — and whatever loads must spawn.
//!
//! `RUSTC_BOOTSTRAP=1 cargo fuzz run gltf_import -- -max_total_time=300` (from the repository root).

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // A folder that does not exist: external buffer URIs fail to resolve instead of reading the disk.
    let path = std::path::Path::new("/nonexistent-glint-fuzz/input.glb");
    if let Ok(scene) = glint_gltf::GltfScene::from_bytes(data.to_vec(), path, Default::default()) {
        let mut world = bevy_ecs::world::World::new();
        let _ = scene.spawn(&mut world, None);
    }
});
