//! Local transforms → world transforms through the hierarchy, in f64, recomputing only what changed.
//!
//! Two systems, in order (both in [`crate::MotionSystems::Propagate`]):
//! 1. [`mark_dirty_trees`] walks up from every entity whose `Transform` or `ChildOf` changed (or that lost its
//!    parent) and flags the path to its root, stopping at the first ancestor already flagged;
//! 2. [`propagate_transforms`] descends from the roots into flagged paths only, and recomputes the whole subtree
//!    under each changed entity.
//!
//! A static frame therefore touches the roots and nothing else. Re-parenting keeps the child's local `Transform`
//! and recomputes its world transform under the new parent (as Bevy does); to keep the world placement instead,
//! use [`reparent_keeping_world`].

use bevy_ecs::prelude::*;
use glam::DAffine3;
use glint_scene::{GlobalTransform, Transform};

/// Propagation bookkeeping on every entity with a `Transform`; written only by the propagation systems.
#[derive(Component, Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct TransformTreeState {
    /// Something at or below this entity changed since the last propagation.
    pub subtree_dirty: bool,
    /// This entity must be recomputed even though its `Transform` did not change (it lost its parent).
    pub self_dirty: bool,
}

/// Flags the paths from changed entities up to their roots.
///
/// Reads `Transform` and `ChildOf` change ticks, removed `ChildOf`s; writes `TransformTreeState` (bypassing
/// change detection). Set: `Propagate`, before [`propagate_transforms`].
pub fn mark_dirty_trees(
    changed: Query<Entity, (With<Transform>, Or<(Changed<Transform>, Changed<ChildOf>)>)>,
    mut orphaned: RemovedComponents<ChildOf>,
    parents: Query<&ChildOf>,
    mut states: Query<&mut TransformTreeState>,
) {
    for entity in orphaned.read() {
        if let Ok(mut state) = states.get_mut(entity) {
            state.bypass_change_detection().self_dirty = true;
            mark_path(entity, &parents, &mut states);
        }
    }
    for entity in &changed {
        mark_path(entity, &parents, &mut states);
    }
}

fn mark_path(mut entity: Entity, parents: &Query<&ChildOf>, states: &mut Query<&mut TransformTreeState>) {
    loop {
        let Ok(mut state) = states.get_mut(entity) else { return };
        if state.subtree_dirty {
            return;
        }
        state.bypass_change_detection().subtree_dirty = true;
        let Ok(parent) = parents.get(entity) else { return };
        entity = parent.parent();
    }
}

/// One pending visit of the propagation walk (the reusable stack of [`propagate_transforms`]).
#[derive(Debug, Clone, Copy)]
pub struct Visit {
    entity: Entity,
    parent: DAffine3,
    /// An ancestor was recomputed: this entity must be too.
    forced: bool,
}

/// Writes `GlobalTransform = G_parent · T_local` for every entity on a flagged path that changed, and for the
/// whole subtree below it. Iterative (an explicit stack), so hierarchy depth is bounded by memory, not by the call
/// stack; an entity without a `Transform` ends its branch. A `GlobalTransform` is written only when its value
/// changes, so change detection downstream sees real changes only.
///
/// Reads `Transform`, `ChildOf`, `Children`, `TransformTreeState`; writes `GlobalTransform`,
/// `TransformTreeState`. Set: `Propagate`, after [`mark_dirty_trees`].
pub fn propagate_transforms(
    roots: Query<Entity, (With<Transform>, Without<ChildOf>)>,
    mut nodes: Query<(
        Ref<Transform>,
        Option<Ref<ChildOf>>,
        &mut GlobalTransform,
        &mut TransformTreeState,
        Option<&Children>,
    )>,
    mut stack: Local<Vec<Visit>>,
) {
    stack.clear();
    for root in &roots {
        stack.push(Visit {
            entity: root,
            parent: DAffine3::IDENTITY,
            forced: false,
        });
        while let Some(visit) = stack.pop() {
            let Ok((local, child_of, mut global, mut state, children)) = nodes.get_mut(visit.entity) else {
                continue;
            };
            if !visit.forced && !state.subtree_dirty {
                continue;
            }
            let changed = visit.forced
                || state.self_dirty
                || local.is_changed()
                || child_of.as_ref().is_some_and(|c| c.is_changed());
            *state.bypass_change_detection() = TransformTreeState::default();
            let world = if changed {
                let world = visit.parent * local.to_affine();
                if global.0 != world {
                    global.0 = world;
                }
                world
            } else {
                global.0
            };
            if let Some(children) = children {
                stack.extend(children.iter().map(|child| Visit {
                    entity: child,
                    parent: world,
                    forced: changed,
                }));
            }
        }
    }
}

/// Moves `child` under `new_parent` (or makes it a root for `None`) and rewrites its local `Transform` so that its
/// world transform stays where it is. The world transforms must be current (propagated); shear, which a TRS
/// `Transform` cannot hold, is dropped.
pub fn reparent_keeping_world(world: &mut World, child: Entity, new_parent: Option<Entity>) {
    let Some(child_global) = world.get::<GlobalTransform>(child).map(|g| g.0) else {
        return;
    };
    let parent_global = new_parent
        .and_then(|p| world.get::<GlobalTransform>(p))
        .map_or(DAffine3::IDENTITY, |g| g.0);
    let local = parent_global.inverse() * child_global;
    let (scale, rotation, translation) = local.to_scale_rotation_translation();
    let mut entity = world.entity_mut(child);
    entity.insert(Transform {
        translation,
        rotation,
        scale,
    });
    match new_parent {
        Some(parent) => entity.insert(ChildOf(parent)),
        None => entity.remove::<ChildOf>(),
    };
}
