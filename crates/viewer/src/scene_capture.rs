//! Capturing the world's scene into a scene file's nodes: the viewer's edits written back over the file's
//! description, node by node (the file's nodes and the spawned entities in the same depth-first order).

use bevy_ecs::{entity::Entity, hierarchy::ChildOf, world::World};
use glint_scene::scene_file::desc::{CameraDesc, LightDesc, MaterialDesc, NodeDesc, TransformDesc};
use glint_scene::{Camera, GlobalTransform, Light, Material, ShadingMode, Transform};

/// Writes into `nodes` (and their children) the transforms, materials, shading modes, lights and cameras the
/// world holds for `entities` (taken in the nodes' depth-first order; `file_parent` is the entity of the nodes'
/// parent). A node that the viewer moved under another parent is written under its file parent, where it is in the
/// world; a value equal to what the file says (or to its default) is left as the file has it.
pub fn capture_nodes(
    world: &World,
    nodes: &mut [NodeDesc],
    file_parent: Option<Entity>,
    entities: &mut impl Iterator<Item = Entity>,
) {
    for node in nodes {
        let Some(entity) = entities.next() else { return };
        if let Some(&local) = world.get::<Transform>(entity) {
            let parent = world.get::<ChildOf>(entity).map(ChildOf::parent);
            let transform = if parent == file_parent {
                local
            } else {
                relative_to(world, entity, file_parent).unwrap_or(local)
            };
            if transform != node.transform.0 {
                node.transform = TransformDesc(transform);
            }
        }
        if node.mesh.is_some() {
            if let Some(&material) = world.get::<Material>(entity)
                && node.material.map(|m| m.0).unwrap_or_default() != material
            {
                node.material = Some(MaterialDesc(material));
            }
            if let Some(&mode) = world.get::<ShadingMode>(entity) {
                node.shading = mode;
            }
        }
        if let Some(&light) = world.get::<Light>(entity)
            && node.light.map(|l| l.0) != Some(light)
        {
            node.light = Some(LightDesc(light));
        }
        if let (Some(camera), Some(desc)) = (world.get::<Camera>(entity), node.camera.as_mut()) {
            // The file's cameras share one image size; the window's is not the scene's.
            if let Ok(sized) = camera.with_size(desc.0.width(), desc.0.height()) {
                *desc = CameraDesc(sized);
            }
        }
        capture_nodes(world, &mut node.children, Some(entity), entities);
    }
}

/// `entity`'s world transform seen from `parent` (the world for `None`), as a TRS transform.
fn relative_to(world: &World, entity: Entity, parent: Option<Entity>) -> Option<Transform> {
    let global = world.get::<GlobalTransform>(entity)?.0;
    let parent = match parent {
        Some(p) => world.get::<GlobalTransform>(p)?.0,
        None => glam::DAffine3::IDENTITY,
    };
    let (scale, rotation, translation) = (parent.inverse() * global).to_scale_rotation_translation();
    let t = Transform {
        translation,
        rotation,
        scale,
    };
    t.validate().is_ok().then_some(t)
}
