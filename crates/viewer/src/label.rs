//! Names of scene nodes, for the tree and the inspector: the scene file's or glTF's node names, or what the entity
//! is.

use bevy_ecs::{component::Component, entity::Entity, world::World};
use glint_scene::{Camera, Light, MeshHandle};

/// A node's name as its file gave it.
#[derive(Component, Debug, Clone, PartialEq, Eq)]
pub struct NodeLabel(pub String);

/// The name to show for `entity`: its [`NodeLabel`], else what it is ("Camera 3", "Light 5", "Mesh 7", "Node 2").
pub fn label_of(world: &World, entity: Entity) -> String {
    if let Some(label) = world.get::<NodeLabel>(entity) {
        return label.0.clone();
    }
    let kind = if world.get::<Camera>(entity).is_some() {
        "Camera"
    } else if world.get::<Light>(entity).is_some() {
        "Light"
    } else if world.get::<MeshHandle>(entity).is_some() {
        "Mesh"
    } else {
        "Node"
    };
    format!("{kind} {}", entity.index_u32())
}

/// Labels the entities a scene file spawned with its nodes' names (`spawned` parents first, as the file's
/// nodes in depth-first order).
pub fn label_scene_file(world: &mut World, file: &glint_scene::SceneFile, spawned: &[Entity]) {
    fn names(nodes: &[glint_scene::scene_file::desc::NodeDesc], out: &mut Vec<Option<String>>) {
        for node in nodes {
            out.push(node.name.clone());
            names(&node.children, out);
        }
    }
    let mut all = Vec::new();
    names(&file.desc().nodes, &mut all);
    for (&entity, name) in spawned.iter().zip(all) {
        if let Some(name) = name {
            world.entity_mut(entity).insert(NodeLabel(name));
        }
    }
}
