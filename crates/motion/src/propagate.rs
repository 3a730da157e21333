//! Local transforms → world transforms through the hierarchy, in f64.

use bevy_ecs::prelude::*;
use glam::DAffine3;
use glint_scene::{GlobalTransform, Transform};

/// Writes every `GlobalTransform` as `G = G_parent · T_local` down the `ChildOf`/`Children` hierarchy, roots
/// being the entities without a parent. Iterative (an explicit stack), so hierarchy depth is bounded by memory,
/// not by the call stack; an entity without a `Transform` ends its branch. A `GlobalTransform` is written only
/// when its value changes, so change detection sees real changes only.
///
/// Reads `Transform`, `Children`, `ChildOf`; writes `GlobalTransform`. Set: [`crate::MotionSystems::Propagate`].
pub fn propagate_transforms(
    roots: Query<Entity, (With<Transform>, Without<ChildOf>)>,
    mut nodes: Query<(&Transform, &mut GlobalTransform, Option<&Children>)>,
    mut stack: Local<Vec<(Entity, DAffine3)>>,
) {
    stack.clear();
    stack.extend(roots.iter().map(|root| (root, DAffine3::IDENTITY)));
    while let Some((entity, parent)) = stack.pop() {
        let Ok((local, mut global, children)) = nodes.get_mut(entity) else {
            continue;
        };
        let world = parent * local.to_affine();
        if global.0 != world {
            global.0 = world;
        }
        if let Some(children) = children {
            stack.extend(children.iter().map(|child| (child, world)));
        }
    }
}
