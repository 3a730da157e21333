//! Churn: a few hundred frames of objects, meshes, textures, lights and a glTF model coming and going (the soak
//! benchmark's scene, `benches/churn`), after which the stores, the entity table and the renderer's GPU memory
//! for meshes and textures are back at their starting size.

#[path = "../benches/churn/mod.rs"]
mod churn;
mod common;

use churn::Churn;

fn after_churn_the_stores_and_gpu_memory_return_to_their_starting_size() {
    let mut renderer = common::gpu();
    let mut scene = Churn::new(64, 64);
    renderer.render(scene.app.world(), scene.camera).unwrap();
    let (start, start_gpu) = (scene.sizes(), renderer.gpu_memory());
    let mut peak = start;
    for _ in 0..250 {
        scene.step();
        renderer.render(scene.app.world(), scene.camera).unwrap();
        let now = scene.sizes();
        peak.meshes = peak.meshes.max(now.meshes);
        peak.textures = peak.textures.max(now.textures);
    }
    let churned_gpu = renderer.gpu_memory();
    scene.settle();
    renderer.render(scene.app.world(), scene.camera).unwrap();
    let (end, end_gpu) = (scene.sizes(), renderer.gpu_memory());
    println!("start {start:?} {start_gpu:?}\npeak {peak:?} {churned_gpu:?}\nend {end:?} {end_gpu:?}");
    assert!(
        peak.meshes > start.meshes + 3 && peak.textures >= 3,
        "the churn made meshes and textures"
    );
    assert!(churned_gpu.meshes > start_gpu.meshes && churned_gpu.textures > start_gpu.textures);
    assert_eq!(
        end, start,
        "the stores and the entity table are back at their starting size"
    );
    assert_eq!(
        (end_gpu.meshes, end_gpu.textures),
        (start_gpu.meshes, start_gpu.textures),
        "the GPU copies of freed meshes and textures are gone"
    );
    assert_eq!(end_gpu.target, start_gpu.target);
    assert!(
        end_gpu.frame_buffers <= 4 * start_gpu.frame_buffers.max(1024),
        "the frame's buffers shrank back: {end_gpu:?}"
    );
}

use common::on_each_backend;

on_each_backend!(after_churn_the_stores_and_gpu_memory_return_to_their_starting_size);
