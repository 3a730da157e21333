//! The naive pipeline glint does not use, for comparisons: world and view matrices stored in f32 and composed in
//! f32 on the way to the GPU, as most engines do. Emulated exactly with glint's own pipeline by placing every
//! drawable at its naive f32 model-view, and every light at its naive f32 eye position, under an identity camera.

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DAffine3, Vec3};
use glint_scene::{Camera, GlobalTransform, Light, Material, Mesh, MeshHandle, Meshes, ShadingMode, Transform};

/// A copy of `app`'s scene as `camera` sees it through the naive f32 pipeline; the returned camera renders it.
/// `app`'s systems must have run (its `GlobalTransform`s are read). Shear that a TRS transform cannot hold is
/// dropped; scenes of translations, rotations and scales are reproduced exactly.
pub fn naive_f32_scene(app: &App, camera: Entity) -> anyhow::Result<(App, Entity)> {
    let world = app.world();
    let f32_affine = |a: DAffine3| a.as_affine3a();
    let camera_global = world
        .get::<GlobalTransform>(camera)
        .ok_or_else(|| anyhow::anyhow!("the camera has no world transform"))?;
    let view = f32_affine(camera_global.0).inverse();
    let mut naive = crate::scene_app();
    let settings = *world
        .get::<Camera>(camera)
        .ok_or_else(|| anyhow::anyhow!("not a camera"))?;
    let cam = naive.world_mut().spawn((settings, Transform::IDENTITY)).id();
    if let Some(meshes) = world.get_resource::<Meshes>() {
        let copies: Vec<Mesh> = meshes.iter().map(|(_, m)| m.clone()).collect();
        let mut store = naive.world_mut().resource_mut::<Meshes>();
        for mesh in copies {
            store.add(mesh);
        }
    }
    let mut drawables = world
        .try_query::<(&MeshHandle, &GlobalTransform, &Material, &ShadingMode)>()
        .ok_or_else(|| anyhow::anyhow!("the scene has no drawables"))?;
    for (handle, global, material, mode) in drawables.iter(world) {
        let (scale, rotation, translation) = (view * f32_affine(global.0)).to_scale_rotation_translation();
        let pose = Transform {
            translation: translation.as_dvec3(),
            rotation: rotation.as_dquat(),
            scale: scale.as_dvec3(),
        };
        naive.world_mut().spawn((*handle, pose, *material, *mode));
    }
    if let Some(mut lights) = world.try_query::<(&Light, &GlobalTransform)>() {
        for (light, global) in lights.iter(world) {
            let p = (view * f32_affine(global.0)).transform_point3(Vec3::ZERO);
            naive
                .world_mut()
                .spawn((*light, Transform::from_translation(p.as_dvec3())));
        }
    }
    naive.update();
    Ok((naive, cam))
}
