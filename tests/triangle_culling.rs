//! Triangle culling (`glint_render::CullPolicy`): a draw is drawn from a list of only the triangles that can colour
//! a pixel, made the first frame it held still (`WhenStill`) or every frame it moves (`EveryFrame`), of its
//! objects' parts: only a moved object's part is made again. The picture is the same as with culling off, in every
//! frame and mode, with mirrored objects and back faces kept; which draws are culled, which lists are made again
//! and how many objects are tested as objects and the camera move is counted (`FrameStats`).

mod common;

use common::*;
use glam::{DQuat, DVec3};
use glint_render::{CullPolicy, Renderer};
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

/// The scene's objects: eight in each of three rows.
const OBJECTS: usize = 24;
/// Objects in each of its draws: two of each kind in a row.
const PER_DRAW: usize = 2;

struct Scene {
    app: bevy_app::App,
    camera: bevy_ecs::entity::Entity,
    mover: bevy_ecs::entity::Entity,
}

/// Rows of small spheres and tori in each shading mode (one draw per mode and kind), one row mirrored, one with
/// back faces kept (two-sided), seen from `distance` in a `size`-pixel square image: from 9 at 192 pixels they
/// keep about half their triangles, from 19 at 64 pixels most cover no pixel centre.
fn scene(distance: f64, size: u32) -> Scene {
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.4, distance));
    let lens = Camera::perspective(0.7, 0.5, 40.0, size, size).unwrap();
    app.world_mut().entity_mut(camera).insert(lens);
    let sphere = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(24, 12).unwrap());
    let torus = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::torus(0.5, 0.2, 16, 8).unwrap());
    let one_sided = shiny(SpecularModel::BlinnPhong, 20.0);
    let two_sided = one_sided.with_faces(false, true);
    let mut mover = None;
    for (row, mode) in ShadingMode::ALL.into_iter().enumerate() {
        for i in 0..8 {
            let (mesh, material, scale) = match i % 4 {
                0 => (&sphere, one_sided, DVec3::splat(0.3)),
                1 => (&torus, one_sided, DVec3::splat(0.35)),
                2 => (&sphere, one_sided, DVec3::new(-0.3, 0.3, 0.3)),
                _ => (&torus, two_sided, DVec3::splat(0.35)),
            };
            let at = Transform::from_xyz(i as f64 * 0.8 - 2.8, 1.0 - row as f64, 0.0)
                .with_rotation(DQuat::from_rotation_x(0.3 + 0.4 * i as f64))
                .with_scale(scale);
            let entity = app.world_mut().spawn((*mesh, at, material, mode)).id();
            if row == 0 && i == 0 {
                mover = Some(entity);
            }
        }
    }
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(2.0, 2.0, 5.0)));
    Scene {
        app,
        camera,
        mover: mover.unwrap(),
    }
}

/// Renders the frame with culling on and off, checks the pictures are the same, and returns the culled stats. Where a
/// moved Gouraud object is lit in its culled draw but in the cache pass (16-bit colours) when drawn whole, a pixel
/// may round to the neighbouring 8-bit level; any other difference (a triangle missing) is an error.
fn frame(on: &mut Renderer, off: &mut Renderer, s: &mut Scene, what: &str) -> glint_render::FrameStats {
    s.app.update();
    let culled = on.render(s.app.world(), s.camera).unwrap();
    let whole = off.render(s.app.world(), s.camera).unwrap();
    let differing = culled.pixels().zip(whole.pixels()).filter(|(a, b)| a != b).count();
    let off_by_more = culled
        .pixels()
        .zip(whole.pixels())
        .filter(|(a, b)| a.0.iter().zip(b.0).any(|(x, y)| x.abs_diff(y) > 1))
        .count();
    let stats = on.last_stats();
    println!(
        "{what}: {} culled draws of {}, {} triangles left out, {} lists made, {} objects tested, {differing} \
         pixels differ ({off_by_more} by more than 1/255)",
        stats.culled_draws, stats.draws, stats.triangles_culled, stats.cull_lists_made, stats.cull_objects_tested
    );
    assert_eq!(off_by_more, 0, "{what}: culling changed the picture");
    assert_eq!(off.last_stats().culled_draws, 0);
    stats
}

fn draws_culled_when_still_give_the_same_picture_and_follow_what_moves() {
    let mut on = gpu();
    on.set_triangle_culling(CullPolicy::WhenStill);
    let mut off = gpu();
    off.set_triangle_culling(CullPolicy::Off);
    let mut s = scene(9.0, WIDTH);
    let first = frame(&mut on, &mut off, &mut s, "first frame");
    assert_eq!(first.culled_draws, 0, "nothing has held still yet");
    let still = frame(&mut on, &mut off, &mut s, "held still");
    assert_eq!(still.culled_draws, still.draws, "every draw held still");
    assert_eq!(still.cull_lists_made, still.draws);
    assert_eq!(still.cull_objects_tested, OBJECTS);
    assert!(still.triangles_culled > 0);
    let again = frame(&mut on, &mut off, &mut s, "static");
    assert_eq!(
        (again.culled_draws, again.cull_lists_made),
        (still.draws, 0),
        "the lists are kept"
    );
    assert_eq!(again.triangles_culled, still.triangles_culled);

    // One object moves: its draw is drawn whole, the others keep their lists; then it is culled again, and only the
    // moved object is tested.
    s.app.world_mut().get_mut::<Transform>(s.mover).unwrap().translation.y += 0.1;
    let moved = frame(&mut on, &mut off, &mut s, "one object moved");
    assert_eq!(moved.culled_draws, still.draws - 1);
    assert_eq!(moved.cull_lists_made, 0);
    let settled = frame(&mut on, &mut off, &mut s, "it held still");
    assert_eq!(
        (
            settled.culled_draws,
            settled.cull_lists_made,
            settled.cull_objects_tested
        ),
        (still.draws, 1, 1)
    );

    // The camera moves: every draw is drawn whole, then culled again.
    *s.app.world_mut().get_mut::<Transform>(s.camera).unwrap() =
        Transform::looking_at(DVec3::new(1.0, 0.0, 8.0), DVec3::ZERO, DVec3::Y).unwrap();
    let turned = frame(&mut on, &mut off, &mut s, "camera moved");
    assert_eq!(turned.culled_draws, 0);
    let after = frame(&mut on, &mut off, &mut s, "camera held still");
    assert_eq!(
        (after.culled_draws, after.cull_lists_made, after.cull_objects_tested),
        (still.draws, still.draws, OBJECTS)
    );
}

/// Culled every frame: the first frame is culled already, a static frame makes no list, and a moved object's draw
/// gets that object's part again that frame (every object's, when the camera moves), where its lists keep few
/// triangles.
fn draws_culled_every_frame_give_the_same_picture_and_remake_only_what_moved() {
    let mut on = gpu();
    on.set_triangle_culling(CullPolicy::EveryFrame);
    let mut off = gpu();
    off.set_triangle_culling(CullPolicy::Off);
    let mut s = scene(19.0, 64);
    let first = frame(&mut on, &mut off, &mut s, "first frame");
    assert_eq!((first.culled_draws, first.cull_lists_made), (first.draws, first.draws));
    assert!(first.triangles_culled > 0);
    let again = frame(&mut on, &mut off, &mut s, "static");
    assert_eq!((again.culled_draws, again.cull_lists_made), (first.draws, 0));
    s.app.world_mut().get_mut::<Transform>(s.mover).unwrap().translation.y += 0.1;
    let moved = frame(&mut on, &mut off, &mut s, "one object moved");
    assert_eq!(
        (moved.culled_draws, moved.cull_lists_made, moved.cull_objects_tested),
        (first.draws, 1, 1)
    );
    *s.app.world_mut().get_mut::<Transform>(s.camera).unwrap() =
        Transform::looking_at(DVec3::new(1.0, 0.0, 18.0), DVec3::ZERO, DVec3::Y).unwrap();
    let turned = frame(&mut on, &mut off, &mut s, "camera moved");
    assert_eq!(
        (turned.culled_draws, turned.cull_lists_made, turned.cull_objects_tested),
        (first.draws, first.draws, OBJECTS)
    );
}

/// Culled every frame, but a draw whose list kept more than `MOVING_KEEPS_AT_MOST` of its triangles is drawn whole
/// while all its objects move (testing them all would cost more than it saves) and culled again once they hold
/// still. One moved object of two is tested again where that pays.
fn draws_that_keep_most_triangles_are_drawn_whole_while_they_move() {
    let mut on = gpu();
    on.set_triangle_culling(CullPolicy::EveryFrame);
    let mut off = gpu();
    off.set_triangle_culling(CullPolicy::Off);
    let mut s = scene(9.0, WIDTH);
    let first = frame(&mut on, &mut off, &mut s, "first frame");
    assert_eq!(
        first.culled_draws, first.draws,
        "no list yet: every draw is culled to learn its share"
    );
    // The mover's draw (two one-sided spheres) keeps about half its triangles: testing one of the two again pays.
    s.app.world_mut().get_mut::<Transform>(s.mover).unwrap().translation.y += 0.1;
    let moved = frame(&mut on, &mut off, &mut s, "one object moved");
    assert_eq!(
        (moved.culled_draws, moved.cull_lists_made, moved.cull_objects_tested),
        (first.draws, 1, 1)
    );
    // The camera moves every object: only draws that keep at most MOVING_KEEPS_AT_MOST are tested again, each whole.
    *s.app.world_mut().get_mut::<Transform>(s.camera).unwrap() =
        Transform::looking_at(DVec3::new(0.5, 0.4, 8.5), DVec3::ZERO, DVec3::Y).unwrap();
    let turned = frame(&mut on, &mut off, &mut s, "camera moved");
    assert!(
        turned.culled_draws < first.draws,
        "draws that keep most are drawn whole"
    );
    assert_eq!(
        (turned.cull_lists_made, turned.cull_objects_tested),
        (turned.culled_draws, PER_DRAW * turned.culled_draws)
    );
    let settled = frame(&mut on, &mut off, &mut s, "it held still");
    let rest = first.draws - turned.culled_draws;
    assert_eq!(
        (
            settled.culled_draws,
            settled.cull_lists_made,
            settled.cull_objects_tested
        ),
        (first.draws, rest, PER_DRAW * rest)
    );
}

/// A draw of many objects, one of which turns every frame: culled every frame, only the turning object is tested
/// again, and the picture stays the unculled one; culled when still, the draw is drawn whole while the object
/// turns, and only its part is made again once it stops. Its part moves to the end of the list the first frame
/// it is made again, so from then on only that part is written to the index buffer, and the draw is drawn in two:
/// the still objects' parts from the lighting cache, the spinner's as it says. A flat spinner is lit by the cache
/// pass at the triangles its part keeps instead, and the draw is drawn from the cache in one. In each shading mode.
fn one_moving_object_among_many_is_the_only_one_tested_again() {
    let modes = [ShadingMode::Gouraud, ShadingMode::Flat, ShadingMode::Phong];
    for (policy, mode) in [CullPolicy::EveryFrame, CullPolicy::WhenStill]
        .into_iter()
        .flat_map(|p| modes.map(|m| (p, m)))
    {
        let mut on = gpu();
        on.set_triangle_culling(policy);
        let mut off = gpu();
        off.set_triangle_culling(CullPolicy::Off);
        let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.0, 9.0));
        let mesh = primitives::uv_sphere(24, 12).unwrap();
        let corners = mesh.indices().len() as u64;
        let sphere = app.world_mut().resource_mut::<Meshes>().add(mesh);
        let material = shiny(SpecularModel::Phong, 30.0);
        let mut spinner = None;
        for k in 0..30 {
            let at = Transform::from_xyz((k % 6) as f64 * 0.9 - 2.25, (k / 6) as f64 * 0.9 - 1.8, 0.0)
                .with_scale(DVec3::splat(0.35));
            let entity = app.world_mut().spawn((sphere, at, material, mode)).id();
            if k == 13 {
                spinner = Some(entity);
            }
        }
        app.world_mut()
            .spawn((Light::point(), Transform::from_xyz(2.0, 2.0, 5.0)));
        let mut s = Scene {
            app,
            camera,
            mover: spinner.unwrap(),
        };
        let what = format!("{policy:?}, {mode:?}");
        let first = frame(&mut on, &mut off, &mut s, &format!("{what}: first frame"));
        let still = frame(&mut on, &mut off, &mut s, &format!("{what}: held still"));
        assert_eq!((still.draws, still.culled_draws), (1, 1), "{what}");
        let list = first.cull_indices_written.max(still.cull_indices_written);
        assert!(
            list > 4 * corners,
            "{what}: the whole list written once ({list} indices)"
        );
        let again = first.cull_indices_written.min(still.cull_indices_written);
        assert_eq!(again, 0, "{what}: nothing written again while it holds");
        assert_eq!(still.split_draws, 0, "{what}: every object cached while they hold");
        for turn in 0..3 {
            let mut at = s.app.world_mut().get_mut::<Transform>(s.mover).unwrap();
            at.rotation *= DQuat::from_rotation_x(0.4);
            let turned = frame(&mut on, &mut off, &mut s, &format!("{what}: turn {turn}"));
            let expected = match policy {
                CullPolicy::EveryFrame => (1, 1, 1),
                _ => (0, 0, 0),
            };
            assert_eq!(
                (turned.culled_draws, turned.cull_lists_made, turned.cull_objects_tested),
                expected,
                "{what}: turn {turn}"
            );
            let written = turned.cull_indices_written;
            if policy == CullPolicy::EveryFrame {
                // The spinner is object 13 of 30: the first turn writes its list from its old part on, the next
                // ones its part alone.
                let most = if turn == 0 { list - list / 4 } else { corners };
                assert!(
                    0 < written && written <= most,
                    "{what}: turn {turn} wrote {written} of {list}"
                );
            } else {
                assert_eq!(written, 0, "{what}: turn {turn}, drawn whole");
            }
            let culled = policy == CullPolicy::EveryFrame;
            let in_part = culled && mode == ShadingMode::Flat;
            assert_eq!(
                turned.split_draws,
                usize::from(culled && !in_part),
                "{what}: turn {turn}, drawn in two while culled"
            );
            assert_eq!(
                (turned.objects_lit_in_part, turned.listed_triangles_lit > 0),
                (usize::from(in_part), in_part),
                "{what}: turn {turn}, a flat spinner lit in part while culled"
            );
        }
        let stopped = frame(&mut on, &mut off, &mut s, &format!("{what}: stopped"));
        let expected = match policy {
            CullPolicy::EveryFrame => (1, 0, 0),
            _ => (1, 1, 1),
        };
        assert_eq!(
            (
                stopped.culled_draws,
                stopped.cull_lists_made,
                stopped.cull_objects_tested
            ),
            expected,
            "{what}: stopped"
        );
        assert_eq!(stopped.split_draws, 0, "{what}: stopped, all cached again");
    }
}

/// The index buffer gives its memory back: with the camera moved far off, a draw of 48 fine spheres keeps a few
/// of its triangles, its list fits a quarter of its region, the region is laid out again at the list's size, and
/// the frame buffers shrink.
fn lists_that_shrink_give_their_memory_back() {
    let mut on = gpu();
    on.set_triangle_culling(CullPolicy::EveryFrame);
    let mut off = gpu();
    off.set_triangle_culling(CullPolicy::Off);
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.0, 6.0));
    let lens = Camera::perspective(0.7, 0.5, 60.0, WIDTH, WIDTH).unwrap();
    app.world_mut().entity_mut(camera).insert(lens);
    let sphere = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(48, 24).unwrap());
    let material = shiny(SpecularModel::Phong, 30.0);
    let mut mover = None;
    for k in 0..48 {
        let at = Transform::from_xyz((k % 8) as f64 * 0.6 - 2.1, (k / 8) as f64 * 0.6 - 1.5, 0.0)
            .with_scale(DVec3::splat(0.28));
        mover.get_or_insert(app.world_mut().spawn((sphere, at, material, ShadingMode::Gouraud)).id());
    }
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(2.0, 2.0, 5.0)));
    let mut s = Scene {
        app,
        camera,
        mover: mover.unwrap(),
    };
    let near = frame(&mut on, &mut off, &mut s, "near");
    let before = on.gpu_memory().frame_buffers;
    *s.app.world_mut().get_mut::<Transform>(s.camera).unwrap() =
        Transform::looking_at(DVec3::new(0.0, 0.0, 40.0), DVec3::ZERO, DVec3::Y).unwrap();
    let far = frame(&mut on, &mut off, &mut s, "far");
    let after = on.gpu_memory().frame_buffers;
    assert_eq!((near.culled_draws, far.culled_draws), (1, 1));
    assert!(
        far.cull_indices_written * 5 < near.cull_indices_written,
        "the list shrank under a fifth: {} indices written far, {} near",
        far.cull_indices_written,
        near.cull_indices_written
    );
    assert!(
        after < before,
        "{after} bytes of frame buffers far against {before} near"
    );
}

/// Sub-pixel spheres in every mode, at 600 pseudo-random places and sizes (0.4 to 1.8 pixels across) over a 64×64
/// image: nearly all their triangles cover no pixel centre, and the few that do lie anywhere against the pixel grid.
/// The device's margin (`Renderer::triangle_culling_margin`: 1/128 pixel on llvmpipe, which snaps vertices to
/// 1/256) leaves out every triangle it can and changes no pixel, still or turning, and on llvmpipe keeps under
/// three triangles a sphere (2.5: 1,489) where the conformant margin (1/16) keeps 22 (13,416).
fn sub_pixel_triangles_left_out_by_the_devices_margin_change_no_pixel() {
    let mut on = gpu();
    on.set_triangle_culling(CullPolicy::EveryFrame);
    let mut off = gpu();
    off.set_triangle_culling(CullPolicy::Off);
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.0, 20.0));
    let lens = Camera::perspective(0.7, 0.5, 40.0, 64, 64).unwrap();
    app.world_mut().entity_mut(camera).insert(lens);
    let sphere = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(24, 12).unwrap());
    let material = shiny(SpecularModel::BlinnPhong, 20.0);
    let mut seed = 12_345u32;
    let mut next = || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        f64::from(seed >> 8) / 16_777_216.0
    };
    let mut spheres = Vec::new();
    for i in 0..600 {
        let mode = ShadingMode::ALL[i % 3];
        let at = Transform::from_xyz(next() * 14.0 - 7.0, next() * 14.0 - 7.0, next() * 2.0 - 1.0)
            .with_rotation(DQuat::from_rotation_x(next() * 6.0))
            .with_scale(DVec3::splat(0.05 + 0.15 * next()));
        spheres.push(app.world_mut().spawn((sphere, at, material, mode)).id());
    }
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(2.0, 2.0, 25.0)));
    let mut s = Scene {
        app,
        camera,
        mover: spheres[0],
    };
    let first = frame(&mut on, &mut off, &mut s, "sub-pixel spheres");
    frame(&mut on, &mut off, &mut s, "still");
    for &entity in &spheres {
        let mut at = s.app.world_mut().get_mut::<Transform>(entity).unwrap();
        at.rotation = DQuat::from_rotation_y(0.7) * at.rotation;
    }
    let turned = frame(&mut on, &mut off, &mut s, "turned");
    let llvmpipe = on.context().describe().starts_with("llvmpipe");
    assert_eq!(
        on.triangle_culling_margin() < 1.0 / 16.0,
        llvmpipe,
        "{}",
        on.context().describe()
    );
    let triangles = 600 * primitives::uv_sphere(24, 12).unwrap().triangle_count() as u64;
    for stats in [first, turned] {
        assert_eq!(stats.culled_draws, stats.draws);
        let kept = triangles - stats.triangles_culled;
        assert!(kept * 20 < triangles, "{kept} of {triangles} triangles kept");
        if llvmpipe {
            assert!(kept < 3 * 600, "{kept} triangles kept for 600 spheres on llvmpipe");
        }
    }
}

common::on_each_backend!(
    lists_that_shrink_give_their_memory_back,
    draws_culled_when_still_give_the_same_picture_and_follow_what_moves,
    draws_culled_every_frame_give_the_same_picture_and_remake_only_what_moved,
    draws_that_keep_most_triangles_are_drawn_whole_while_they_move,
    one_moving_object_among_many_is_the_only_one_tested_again,
    sub_pixel_triangles_left_out_by_the_devices_margin_change_no_pixel,
);
