//! Propagation and eye-space state through a real App.

use bevy_app::App;
use bevy_ecs::prelude::*;
use glam::{DQuat, DVec3, DVec4};
use glint_motion::{EyeLights, ModelViews, MotionPlugin};
use glint_scene::prelude::*;

fn app() -> App {
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    app
}

#[test]
fn child_world_transform_composes_parent_and_local() {
    let mut app = app();
    let parent = app
        .world_mut()
        .spawn(Transform::from_xyz(1.0, 0.0, 0.0).with_rotation(DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2)))
        .id();
    let child = app
        .world_mut()
        .spawn((Transform::from_xyz(0.0, 0.0, 2.0), ChildOf(parent)))
        .id();
    app.update();
    let g = app.world().get::<GlobalTransform>(child).unwrap();
    assert!(
        (g.translation() - DVec3::new(3.0, 0.0, 0.0)).length() < 1e-12,
        "{}",
        g.translation()
    );
}

#[test]
fn light_child_of_camera_is_fixed_in_eye_space() {
    let mut app = app();
    let camera = Camera::perspective(1.0, 0.1, 100.0, 64, 64).unwrap();
    for eye in [DVec3::new(0.0, 0.0, 5.0), DVec3::new(7.0, 3.0, -2.0)] {
        let pose = Transform::looking_at(eye, DVec3::ZERO, DVec3::Y).unwrap();
        let cam = app.world_mut().spawn((camera, pose)).id();
        app.world_mut()
            .spawn((Light::point(), Transform::from_xyz(0.5, 1.0, 0.0), ChildOf(cam)));
        app.update();
        let lights = &app.world().get::<EyeLights>(cam).unwrap().0;
        let headlight = lights
            .iter()
            .find(|l| (l.position - DVec4::new(0.5, 1.0, 0.0, 1.0)).length() < 1e-12);
        assert!(
            headlight.is_some(),
            "headlight at (0.5, 1, 0) in eye space from {eye}: {lights:?}"
        );
    }
}

#[test]
fn model_view_is_composed_in_f64_far_from_the_origin() {
    let mut app = app();
    let far = DVec3::new(1e7, -3e7, 2e7);
    let camera = Camera::perspective(1.0, 0.1, 100.0, 64, 64).unwrap();
    let cam = app
        .world_mut()
        .spawn((
            camera,
            Transform::looking_at(far + DVec3::Z * 10.0, far, DVec3::Y).unwrap(),
        ))
        .id();
    let mesh = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(glint_scene::mesh::primitives::cube());
    app.world_mut()
        .spawn((mesh, Transform::from_translation(far + DVec3::new(0.25, 0.0, 0.0))));
    app.update();
    let views = &app.world().get::<ModelViews>(cam).unwrap().views();
    let t = views[0].model_view.translation;
    assert!((t - DVec3::new(0.25, 0.0, -10.0)).length() < 1e-8, "{t}");
}

/// How many `GlobalTransform`s changed in the last update (read in `Last`, after propagation).
#[derive(bevy_ecs::resource::Resource, Default)]
struct ChangedGlobals(usize);

fn count_changed(q: Query<(), Changed<GlobalTransform>>, mut count: bevy_ecs::system::ResMut<ChangedGlobals>) {
    count.0 = q.iter().count();
}

fn counting_app() -> App {
    let mut app = app();
    app.init_resource::<ChangedGlobals>()
        .add_systems(bevy_app::Last, count_changed);
    app
}

fn spawn_chain(app: &mut App, length: usize, step: DVec3) -> Vec<Entity> {
    let mut chain = vec![app.world_mut().spawn(Transform::from_translation(step)).id()];
    for _ in 1..length {
        let parent = *chain.last().unwrap();
        chain.push(
            app.world_mut()
                .spawn((Transform::from_translation(step), ChildOf(parent)))
                .id(),
        );
    }
    chain
}

#[test]
fn a_100_000_level_chain_propagates_without_overflowing_the_stack() {
    let mut app = counting_app();
    let chain = spawn_chain(&mut app, 100_000, DVec3::new(1e-3, 0.0, 0.0));
    app.update();
    let leaf = app
        .world()
        .get::<GlobalTransform>(*chain.last().unwrap())
        .unwrap()
        .translation();
    assert!((leaf.x - 100.0).abs() < 1e-6, "{leaf}");
    app.world_mut().get_mut::<Transform>(chain[0]).unwrap().translation.y = 5.0;
    app.update();
    assert_eq!(app.world().resource::<ChangedGlobals>().0, 100_000);
    assert_eq!(
        app.world()
            .get::<GlobalTransform>(*chain.last().unwrap())
            .unwrap()
            .translation()
            .y,
        5.0
    );
}

#[test]
fn only_the_changed_subtree_is_recomputed_and_a_static_frame_writes_nothing() {
    let mut app = counting_app();
    let a = spawn_chain(&mut app, 10, DVec3::X);
    let b = spawn_chain(&mut app, 10, DVec3::Y);
    app.update();
    assert_eq!(app.world().resource::<ChangedGlobals>().0, 20);
    app.update();
    assert_eq!(
        app.world().resource::<ChangedGlobals>().0,
        0,
        "a static frame changes nothing"
    );
    app.world_mut().get_mut::<Transform>(a[6]).unwrap().translation = DVec3::new(1.0, 1.0, 0.0);
    app.update();
    assert_eq!(app.world().resource::<ChangedGlobals>().0, 4, "a[6..10] only");
    let leaf = app.world().get::<GlobalTransform>(a[9]).unwrap().translation();
    assert_eq!(leaf, DVec3::new(10.0, 1.0, 0.0));
    let other = app.world().get::<GlobalTransform>(b[9]).unwrap().translation();
    assert_eq!(other, DVec3::new(0.0, 10.0, 0.0));
}

#[test]
fn reparenting_keeps_the_local_transform_and_recomputes_the_world_one() {
    let mut app = app();
    let p1 = app.world_mut().spawn(Transform::from_xyz(1.0, 0.0, 0.0)).id();
    let p2 = app.world_mut().spawn(Transform::from_xyz(0.0, 2.0, 0.0)).id();
    let child = app
        .world_mut()
        .spawn((Transform::from_xyz(0.0, 0.0, 3.0), ChildOf(p1)))
        .id();
    app.update();
    app.world_mut().entity_mut(child).insert(ChildOf(p2));
    app.update();
    assert_eq!(
        app.world().get::<GlobalTransform>(child).unwrap().translation(),
        DVec3::new(0.0, 2.0, 3.0)
    );
    app.world_mut().entity_mut(child).remove::<ChildOf>();
    app.update();
    assert_eq!(
        app.world().get::<GlobalTransform>(child).unwrap().translation(),
        DVec3::new(0.0, 0.0, 3.0)
    );
}

#[test]
fn reparent_keeping_world_keeps_the_world_transform() {
    let mut app = app();
    let rotated = Transform::from_xyz(1.0, 0.0, 0.0)
        .with_rotation(DQuat::from_rotation_z(0.7))
        .with_scale(DVec3::splat(2.0));
    let p1 = app.world_mut().spawn(rotated).id();
    let p2 = app
        .world_mut()
        .spawn(Transform::from_xyz(-4.0, 2.0, 0.5).with_rotation(DQuat::from_rotation_y(1.1)))
        .id();
    let child = app
        .world_mut()
        .spawn((Transform::from_xyz(0.0, 1.0, 3.0), ChildOf(p1)))
        .id();
    app.update();
    let before = app.world().get::<GlobalTransform>(child).unwrap().0;
    glint_motion::reparent_keeping_world(app.world_mut(), child, Some(p2));
    app.update();
    let after = app.world().get::<GlobalTransform>(child).unwrap().0;
    assert!(after.abs_diff_eq(before, 1e-12), "{before:?} vs {after:?}");
    assert_eq!(app.world().get::<ChildOf>(child).map(|c| c.parent()), Some(p2));
}

#[test]
fn model_views_update_for_moved_added_and_removed_drawables_only() {
    let mut app = app();
    let camera = Camera::perspective(1.0, 0.1, 100.0, 64, 64).unwrap();
    let cam = app
        .world_mut()
        .spawn((camera, Transform::from_xyz(0.0, 0.0, 10.0)))
        .id();
    let mesh = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(glint_scene::mesh::primitives::cube());
    let objects: Vec<Entity> = (0..5)
        .map(|i| {
            app.world_mut()
                .spawn((mesh, Transform::from_xyz(f64::from(i), 0.0, 0.0)))
                .id()
        })
        .collect();
    app.update();
    let views = app.world().get::<ModelViews>(cam).unwrap();
    assert_eq!((views.views().len(), views.changed().len()), (5, 5));
    let generation = views.generation();
    app.update();
    // A static frame moves nothing: the generation stays, and the changes that led to it are kept for a renderer
    // that skipped the update before.
    let views = app.world().get::<ModelViews>(cam).unwrap();
    assert_eq!(views.generation(), generation, "static frame");
    assert_eq!(views.changed().len(), 5, "the last changes are kept");
    app.world_mut().get_mut::<Transform>(objects[2]).unwrap().translation.y = 1.0;
    app.world_mut().despawn(objects[4]);
    app.update();
    let views = app.world().get::<ModelViews>(cam).unwrap();
    assert_eq!(views.views().len(), 4);
    assert_eq!(
        views.get(objects[2]).unwrap().model_view.translation,
        DVec3::new(2.0, 1.0, -10.0)
    );
    assert!(views.get(objects[4]).is_none());
}

#[test]
fn switched_off_lights_are_left_out_of_eye_space() {
    let mut app = app();
    let camera = Camera::perspective(1.0, 0.1, 100.0, 64, 64).unwrap();
    let cam = app.world_mut().spawn((camera, Transform::IDENTITY)).id();
    app.world_mut().spawn(Light::point());
    let off = app.world_mut().spawn(Light::point().with_enabled(false)).id();
    app.update();
    assert_eq!(app.world().get::<EyeLights>(cam).unwrap().0.len(), 1);
    app.world_mut().entity_mut(off).insert(Light::point());
    app.update();
    assert_eq!(
        app.world().get::<EyeLights>(cam).unwrap().0.len(),
        2,
        "switched back on"
    );
}

#[test]
fn model_views_keep_the_last_changes_through_static_frames() {
    let mut app = app();
    let camera = Camera::perspective(1.0, 0.1, 100.0, 64, 64).unwrap();
    let cam = app
        .world_mut()
        .spawn((camera, Transform::from_xyz(0.0, 0.0, 10.0)))
        .id();
    let mesh = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(glint_scene::mesh::primitives::cube());
    let objects: Vec<Entity> = (0..3)
        .map(|i| {
            app.world_mut()
                .spawn((mesh, Transform::from_xyz(f64::from(i), 0.0, 0.0)))
                .id()
        })
        .collect();
    app.update();
    let seen = app.world().get::<ModelViews>(cam).unwrap().generation();
    // One object moves, then two static frames: a renderer that last drew generation `seen` finds the one step
    // and the one changed entry.
    app.world_mut().get_mut::<Transform>(objects[1]).unwrap().translation.y = 1.0;
    app.update();
    app.update();
    app.update();
    let views = app.world().get::<ModelViews>(cam).unwrap();
    assert_eq!(views.generation(), seen + 1);
    let changed: Vec<Entity> = views.changed().iter().map(|&i| views.views()[i].entity).collect();
    assert_eq!(changed, vec![objects[1]]);
}
