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
use bevy_tasks::{ComputeTaskPool, TaskPool};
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

/// One pending visit of the propagation walk.
#[derive(Debug, Clone, Copy)]
pub struct Visit {
    entity: Entity,
    parent: DAffine3,
    /// An ancestor was recomputed: this entity must be too.
    forced: bool,
}

type Nodes<'w, 's> = Query<
    'w,
    's,
    (
        Ref<'static, Transform>,
        Option<Ref<'static, ChildOf>>,
        &'static mut GlobalTransform,
        &'static mut TransformTreeState,
        Option<&'static Children>,
    ),
>;

/// Visits one entity: recomputes its world transform if it or an ancestor changed and clears its flags. Returns
/// its world transform, whether it was recomputed, and its children — or `None` when nothing below it needs a visit.
///
/// # Safety
/// No other reference to `entity`'s components may be alive, here or on another thread.
unsafe fn visit_node<'n>(
    nodes: &'n Nodes,
    entity: Entity,
    parent: &DAffine3,
    forced: bool,
) -> Option<(DAffine3, bool, Option<&'n Children>)> {
    // SAFETY: the caller guarantees exclusive access to this entity.
    let (local, child_of, mut global, mut state, children) = unsafe { nodes.get_unchecked(entity) }.ok()?;
    if !forced && !state.subtree_dirty {
        return None;
    }
    let changed = forced || state.self_dirty || local.is_changed() || child_of.as_ref().is_some_and(|c| c.is_changed());
    *state.bypass_change_detection() = TransformTreeState::default();
    let world = if changed {
        let world = *parent * local.to_affine();
        if global.0 != world {
            global.0 = world;
        }
        world
    } else {
        global.0
    };
    Some((world, changed, children))
}

/// [`visit_node`] for the breadth-first upper levels: children are queued with their parent's transform by value.
///
/// # Safety
/// As for [`visit_node`].
unsafe fn visit(nodes: &Nodes, v: Visit, out: &mut Vec<Visit>) {
    // SAFETY: forwarded from the caller.
    if let Some((world, changed, Some(children))) = unsafe { visit_node(nodes, v.entity, &v.parent, v.forced) } {
        out.extend(children.iter().map(|child| Visit {
            entity: child,
            parent: world,
            forced: changed,
        }));
    }
}

/// Walks the subtrees under `subtrees` depth-first. Each recomputed parent's transform is stored once in `parents`
/// and its children refer to it by index, so a pending visit is 16 bytes, not a copied matrix.
///
/// # Safety
/// As for [`visit_node`], for every entity of the subtrees.
unsafe fn walk(nodes: &Nodes, subtrees: &[Visit]) {
    let mut parents: Vec<DAffine3> = Vec::new();
    let mut stack: Vec<(Entity, u32, bool)> = Vec::new();
    for v in subtrees {
        parents.clear();
        parents.push(v.parent);
        stack.push((v.entity, 0, v.forced));
        while let Some((entity, parent, forced)) = stack.pop() {
            // SAFETY: forwarded from the caller; each entity is reached once.
            let visited = unsafe { visit_node(nodes, entity, &parents[parent as usize], forced) };
            if let Some((world, changed, Some(children))) = visited {
                let index = parents.len() as u32;
                parents.push(world);
                stack.extend(children.iter().map(|child| (child, index, changed)));
            }
        }
    }
}

/// Writes `GlobalTransform = G_parent · T_local` for every entity on a flagged path that changed, and for the
/// whole subtree below it. Iterative (explicit stacks), so hierarchy depth is bounded by memory, not by the call
/// stack; an entity without a `Transform` ends its branch. A `GlobalTransform` is written only when its value
/// changes, so change detection downstream sees real changes only.
///
/// The upper levels are walked breadth-first on this thread until there are a few independent subtrees per
/// worker of the compute task pool; those subtrees are then walked in parallel.
///
/// Reads `Transform`, `ChildOf`, `Children`, `TransformTreeState`; writes `GlobalTransform`,
/// `TransformTreeState`. Set: `Propagate`, after [`mark_dirty_trees`].
pub fn propagate_transforms(
    roots: Query<Entity, (With<Transform>, Without<ChildOf>)>,
    nodes: Nodes,
    mut frontier: Local<Vec<Visit>>,
    mut next: Local<Vec<Visit>>,
) {
    let pool = ComputeTaskPool::get_or_init(TaskPool::default);
    let workers = pool.thread_num().max(1);
    let wanted = if workers > 1 { 8 * workers } else { 1 };
    frontier.clear();
    // Only roots with something dirty below them (mark_dirty_trees flags every changed entity's own state too).
    let dirty = |root: &Entity| nodes.get(*root).is_ok_and(|(.., state, _)| state.subtree_dirty);
    frontier.extend(roots.iter().filter(dirty).map(|root| Visit {
        entity: root,
        parent: DAffine3::IDENTITY,
        forced: false,
    }));
    // SAFETY (both phases): the hierarchy is a forest — every entity is one root or in exactly one parent's
    // `Children` — so the visits in `frontier` reach disjoint sets of entities, and each entity is visited once.
    while !frontier.is_empty() && frontier.len() < wanted {
        next.clear();
        for &v in frontier.iter() {
            unsafe { visit(&nodes, v, &mut next) };
        }
        std::mem::swap(&mut *frontier, &mut *next);
    }
    if frontier.is_empty() {
        return;
    }
    let walk = |subtrees: &[Visit]| unsafe { walk(&nodes, subtrees) };
    if workers == 1 {
        walk(&frontier);
        return;
    }
    let chunk = frontier.len().div_ceil(4 * workers);
    pool.scope(|scope| {
        for subtrees in frontier.chunks(chunk) {
            scope.spawn(async move { walk(subtrees) });
        }
    });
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
