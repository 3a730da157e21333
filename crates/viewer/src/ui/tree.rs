//! The scene tree: every node by name, children under their parents; clicking one selects it.

use bevy_ecs::{entity::Entity, hierarchy::ChildOf, hierarchy::Children, world::World};
use glint_scene::Transform;

use crate::label::label_of;
use crate::state::ViewerState;

/// Draws the tree.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    ui.heading("Scene");
    let mut roots: Vec<Entity> = world
        .query_filtered::<Entity, (bevy_ecs::query::With<Transform>, bevy_ecs::query::Without<ChildOf>)>()
        .iter(world)
        .collect();
    roots.sort();
    egui::ScrollArea::vertical().show(ui, |ui| {
        for root in roots {
            node(ui, world, root, 0);
        }
    });
}

fn node(ui: &mut egui::Ui, world: &mut World, entity: Entity, depth: usize) {
    let children: Vec<Entity> = world
        .get::<Children>(entity)
        .map(|c| c.iter().copied().collect())
        .unwrap_or_default();
    let selected = world.resource::<ViewerState>().selection == Some(entity);
    let label = label_of(world, entity);
    if children.is_empty() || depth >= crate::MAX_TREE_DEPTH {
        if ui.selectable_label(selected, label).clicked() {
            world.resource_mut::<ViewerState>().selection = Some(entity);
        }
        return;
    }
    let id = ui.make_persistent_id(("tree", entity));
    egui::collapsing_header::CollapsingState::load_with_default_open(ui.ctx(), id, true)
        .show_header(ui, |ui| {
            if ui.selectable_label(selected, label).clicked() {
                world.resource_mut::<ViewerState>().selection = Some(entity);
            }
        })
        .body(|ui| {
            for child in children {
                node(ui, world, child, depth + 1);
            }
        });
}
