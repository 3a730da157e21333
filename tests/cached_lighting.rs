//! Cached lighting (`glint_render::light_cache`): Gouraud vertices and flat triangles are lit by a compute pass and
//! kept between frames. The picture matches the f64 reference in every frame, on each backend; a static frame
//! lights nothing; moving one object lights that one again; a light, the global ambient or the viewer lights every
//! cached object again, and so does the camera (the cache keeps eye-space positions); Phong objects keep only their
//! surfaces, which lights leave as they were (counts from `FrameStats::objects_lit` and `surfaces_kept`).

mod common;

use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;
use glint_reference::{Mask, compare};
use glint_render::CullPolicy;

struct Scene {
    app: App,
    camera: Entity,
    objects: Vec<Entity>,
    light: Entity,
}

/// Two Gouraud spheres (one two-sided and open to show its inside), two flat tori and a Phong cube, under a point
/// light and 7 dim directional ones, 8 lights in all.
fn scene() -> Scene {
    scene_with(7)
}

/// [`scene`] with `directional` dim directional lights.
fn scene_with(directional: usize) -> Scene {
    let mut app = headless_app();
    let camera = Camera::perspective(0.7, 0.5, 40.0, 384, 192).unwrap();
    let pose = Transform::looking_at(DVec3::new(0.0, 1.5, 9.0), DVec3::ZERO, DVec3::Y).unwrap();
    let camera = app.world_mut().spawn((camera, pose)).id();
    let material = |model| {
        Material::new(
            DVec4::splat(0.15),
            DVec4::new(0.7, 0.45, 0.3, 1.0),
            DVec4::splat(0.8),
            30.0,
            model,
        )
        .unwrap()
    };
    let two_sided = material(SpecularModel::Phong).with_faces(false, true);
    let specs = [
        (
            primitives::uv_sphere(20, 10).unwrap(),
            -3.0,
            material(SpecularModel::Phong),
            ShadingMode::Gouraud,
        ),
        (
            primitives::plane(1.6, 4).unwrap(),
            -1.5,
            two_sided,
            ShadingMode::Gouraud,
        ),
        (
            primitives::torus(0.6, 0.25, 20, 10).unwrap(),
            0.0,
            material(SpecularModel::BlinnPhong),
            ShadingMode::Flat,
        ),
        (
            primitives::torus(0.6, 0.25, 20, 10).unwrap(),
            1.5,
            two_sided,
            ShadingMode::Flat,
        ),
        (
            primitives::cube(),
            3.0,
            material(SpecularModel::Phong),
            ShadingMode::Phong,
        ),
    ];
    let objects = specs
        .into_iter()
        .map(|(mesh, x, m, mode)| {
            let at = Transform::from_xyz(x, 0.0, 0.0)
                .with_rotation(glam::DQuat::from_rotation_x(0.9))
                .with_scale(DVec3::splat(0.7));
            spawn_drawable(app.world_mut(), mesh, at, m, mode)
        })
        .collect();
    let light = app
        .world_mut()
        .spawn((
            Light::point().with_attenuation(Attenuation::new(1.0, 0.05, 0.01).unwrap()),
            Transform::from_xyz(2.0, 3.0, 4.0),
        ))
        .id();
    for k in 0..directional {
        let d = directional as f64;
        let dim = DVec4::new(0.35 / d, 0.35 / d, 0.42 / d, 1.0);
        let direction = DVec3::new(k as f64 % 7.0 - 3.0, 1.0, 1.0 + (k / 7) as f64 * 0.3);
        app.world_mut().spawn((
            Light::directional(direction)
                .unwrap()
                .with_colours(DVec4::ZERO, dim, dim)
                .unwrap(),
            Transform::IDENTITY,
        ));
    }
    Scene {
        app,
        camera,
        objects,
        light,
    }
}

/// Renders a frame and checks it against the reference; returns the objects the cache pass lit.
fn frame(renderer: &mut Renderer, s: &mut Scene) -> (usize, image::RgbaImage) {
    s.app.update();
    let gpu = renderer.render(s.app.world(), s.camera).unwrap();
    let lit = renderer.last_stats().objects_lit;
    let reference = glint_reference::render(s.app.world(), s.camera).unwrap();
    // Flat objects' triangle edges and every silhouette left out.
    let mask = Mask::triangle_interiors(&reference, 1);
    let diff = compare(&gpu, &reference.to_rgba8(), &mask).unwrap();
    assert!(diff.pixels > 1000 && diff.max <= 1.0, "{diff}");
    (lit, gpu)
}

fn cached_lighting_matches_the_reference_and_lights_only_what_changed() {
    let mut renderer = common::gpu();
    renderer.set_triangle_culling(CullPolicy::WhenStill);
    let mut s = scene();
    let mut lit = |s: &mut Scene| frame(&mut renderer, s).0;
    // Gouraud objects are lit into the cache the frame their inputs change; flat ones are lit in their draws that
    // frame and cached the first frame their inputs hold still.
    assert_eq!(
        lit(&mut s),
        2,
        "the first frame lights the two Gouraud objects (not the Phong cube)"
    );
    assert_eq!(lit(&mut s), 2, "the flat ones held still: now they are cached");
    assert_eq!(lit(&mut s), 0, "a static frame lights nothing");

    s.app.world_mut().get_mut::<Transform>(s.objects[2]).unwrap().rotation *= glam::DQuat::from_rotation_y(0.4);
    assert_eq!(lit(&mut s), 0, "a flat torus turned: drawn uncached");
    assert_eq!(lit(&mut s), 1, "and cached once it held still");
    s.app.world_mut().get_mut::<Transform>(s.objects[0]).unwrap().rotation *= glam::DQuat::from_rotation_y(0.4);
    assert_eq!(lit(&mut s), 1, "a Gouraud sphere turned");
    s.app
        .world_mut()
        .get_mut::<Transform>(s.objects[4])
        .unwrap()
        .translation
        .y += 0.2;
    assert_eq!(lit(&mut s), 0, "the Phong cube moved: nothing cached to light");
    s.app.world_mut().get_mut::<Transform>(s.light).unwrap().translation.x -= 1.0;
    // Every draw held still and is culled (CullPolicy::WhenStill), so its Gouraud objects settle too.
    assert_eq!((lit(&mut s), lit(&mut s)), (0, 4), "the light moved");
    s.app
        .world_mut()
        .insert_resource(GlobalAmbient(DVec4::new(0.3, 0.2, 0.1, 1.0)));
    assert_eq!((lit(&mut s), lit(&mut s)), (0, 4), "the global ambient changed");
    let m = s.app.world().get::<Material>(s.objects[0]).copied().unwrap();
    s.app
        .world_mut()
        .entity_mut(s.objects[0])
        .insert(m.with_faces(true, true));
    assert_eq!(
        (lit(&mut s), lit(&mut s)),
        (0, 4),
        "an object became two-sided: the cache is laid out again"
    );
    // The same pose, another field of view (`frame` checks the picture against the reference): the camera's
    // matrices changed, so the plan is made anew, as in the first frame.
    let zoomed = Camera::perspective(0.6, 0.5, 40.0, 384, 192).unwrap();
    s.app.world_mut().entity_mut(s.camera).insert(zoomed);
    assert_eq!((lit(&mut s), lit(&mut s)), (2, 2), "the projection changed");
    let (lit_now, still) = frame(&mut renderer, &mut s);
    let (lit_again, again) = frame(&mut renderer, &mut s);
    assert_eq!((lit_now, lit_again), (0, 0));
    assert!(still == again, "a static frame draws the same picture from the cache");
}

/// Where a draw is culled (`CullPolicy::EveryFrame` culls every draw the first frame, and draws that hold still),
/// a Gouraud object in it under fewer than `LIT_IN_PART_FROM_LIGHTS` lights settles: lit in its draw the frame its
/// inputs change, cached the first frame they hold still. The flat tori are lit in part by the cache pass meanwhile
/// (their lists keep fewer triangles than the image has pixels), and cached whole once they hold still.
fn gouraud_objects_settle_where_moving_draws_are_culled() {
    let mut renderer = common::gpu();
    renderer.set_triangle_culling(CullPolicy::EveryFrame);
    // The point light and this many directional ones: one light fewer than the pass takes over at.
    let directional = glint_render::light_cache::LIT_IN_PART_FROM_LIGHTS as usize - 2;
    let mut s = scene_with(directional);
    let mut lit = |s: &mut Scene| {
        let (whole, _) = frame(&mut renderer, s);
        let stats = renderer.last_stats();
        (whole, stats.objects_lit_in_part, stats.listed_vertices_lit)
    };
    assert_eq!(
        lit(&mut s),
        (0, 2, 0),
        "the first frame lights the Gouraud objects in their draws, the two flat tori in part"
    );
    assert_eq!(
        lit(&mut s),
        (4, 0, 0),
        "everything held still: the two Gouraud and two flat objects are cached"
    );
    assert_eq!(lit(&mut s), (0, 0, 0), "a static frame lights nothing");
    s.app.world_mut().get_mut::<Transform>(s.light).unwrap().translation.x -= 1.0;
    assert_eq!(
        (lit(&mut s), lit(&mut s)),
        ((0, 2, 0), (4, 0, 0)),
        "the light moved: the draws held still and are culled"
    );
}

/// Under at least `LIT_IN_PART_FROM_LIGHTS` lights read through the lists (here more than the shaders read at
/// constant indices), a Gouraud object in a culled draw is lit by the cache pass the frame its inputs change, only
/// at the vertices its list keeps, and whole the first frame they hold still; so are the flat ones, at the triangles
/// theirs keep. Every frame matches the reference (`frame`), so a vertex the list needs and the pass left out would
/// show.
fn under_many_lights_gouraud_objects_in_culled_draws_are_lit_at_the_vertices_their_lists_keep() {
    let mut renderer = common::gpu();
    renderer.set_triangle_culling(CullPolicy::EveryFrame);
    let directional = glint_render::unrolled_lights::UNROLLED_LIGHTS_MAX;
    assert!(directional as u32 + 1 >= glint_render::light_cache::LIT_IN_PART_FROM_LIGHTS);
    let mut s = scene_with(directional);
    // The two Gouraud meshes' vertices: a 20×10 UV sphere and a plane of 4×4 quads.
    let gouraud_vertices = 21 * 11 + 5 * 5;
    let lit = |renderer: &mut glint_render::Renderer, s: &mut Scene| {
        let (whole, _) = frame(renderer, s);
        let stats = renderer.last_stats();
        (whole, stats.objects_lit_in_part, stats.listed_vertices_lit)
    };
    let (whole, in_part, vertices) = lit(&mut renderer, &mut s);
    assert_eq!(
        (whole, in_part),
        (0, 4),
        "the first frame lights the Gouraud objects and the flat ones in part"
    );
    assert!(
        vertices > 20 && vertices < gouraud_vertices,
        "{vertices} of {gouraud_vertices} vertices: the sphere's back is left out"
    );
    assert_eq!(
        lit(&mut renderer, &mut s),
        (4, 0, 0),
        "everything held still: the two Gouraud and two flat objects are cached whole"
    );
    assert_eq!(lit(&mut renderer, &mut s), (0, 0, 0), "a static frame lights nothing");
    let turn = |s: &mut Scene| {
        s.app.world_mut().get_mut::<Transform>(s.objects[0]).unwrap().rotation *= glam::DQuat::from_rotation_y(0.4);
    };
    turn(&mut s);
    let (whole, in_part, vertices) = lit(&mut renderer, &mut s);
    assert_eq!(
        (whole, in_part),
        (0, 1),
        "the Gouraud sphere turned: its list keeps about half its triangles (at most MOVING_KEEPS_AT_MOST), so its \
         draw is culled as it moves and the sphere lit at the vertices the list keeps"
    );
    assert!(
        vertices > 20 && vertices < 21 * 11,
        "{vertices} of the sphere's vertices"
    );
    renderer.set_triangle_culling(CullPolicy::WhenStill);
    turn(&mut s);
    assert_eq!(
        lit(&mut renderer, &mut s),
        (1, 0, 0),
        "turned again, culled only when still: the moving draw is drawn whole and the sphere lit whole"
    );
    renderer.set_triangle_culling(CullPolicy::EveryFrame);
    s.app.world_mut().get_mut::<Transform>(s.light).unwrap().translation.x -= 1.0;
    let ((whole, in_part, vertices), then) = (lit(&mut renderer, &mut s), lit(&mut renderer, &mut s));
    assert_eq!(
        ((whole, in_part), then),
        ((0, 4), (4, 0, 0)),
        "the light moved: the draws held still and are culled, their objects lit in part, then whole"
    );
    assert!(
        vertices > 20 && vertices < gouraud_vertices,
        "{vertices} of {gouraud_vertices}"
    );
}

/// Four flat planes one behind the other, each of 48×48 quads (4,608 triangles), reaching well past the view (so
/// that a moving draw of them is culled: `MOVING_KEEPS_AT_MOST`), under a near point light: every triangle a colour
/// of its own.
fn stacked_planes(width: u32, height: u32) -> Scene {
    let mut app = headless_app();
    let camera = Camera::perspective(0.7, 0.5, 40.0, width, height).unwrap();
    let camera = app.world_mut().spawn((camera, Transform::from_xyz(0.0, 0.0, 5.0))).id();
    let material = Material::new(
        DVec4::splat(0.1),
        DVec4::new(0.7, 0.5, 0.3, 1.0),
        DVec4::splat(0.9),
        20.0,
        SpecularModel::Phong,
    )
    .unwrap();
    // One mesh: the four planes are one draw, and its list keeps the triangles of all four.
    let mesh = app
        .world_mut()
        .get_resource_or_init::<Meshes>()
        .add(primitives::plane(1.0, 48).unwrap());
    let objects = (0..4)
        .map(|k| {
            // The plane faces +Y: turned to face the camera, and stretched past the 2:1 view.
            let at = Transform::from_xyz(0.0, 0.0, -0.5 * k as f64)
                .with_rotation(glam::DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2))
                .with_scale(DVec3::new(16.0, 1.0, 8.0));
            let drawn = (mesh, at, material, ShadingMode::Flat);
            app.world_mut().spawn(drawn).id()
        })
        .collect();
    let light = app
        .world_mut()
        .spawn((Light::point(), Transform::from_xyz(0.5, 0.3, 1.5)))
        .id();
    Scene {
        app,
        camera,
        objects,
        light,
    }
}

/// A flat object whose inputs changed, in a culled draw, is lit by the cache pass at the triangles its draw's list
/// keeps where the list keeps no more triangles than the viewport has pixels (`light_cache::lit_in_part`), and in
/// its draw, per pixel (deferred), where it keeps more: then one plane turning among still ones is drawn apart from
/// them (`split_draws`), the still ones from the cache. Either way the picture is the one drawn unculled, and the
/// pass lights exactly the triangles the list keeps.
fn flat_objects_in_culled_draws_are_lit_at_their_kept_triangles_where_those_are_fewer_than_the_pixels() {
    let mut culled = common::gpu();
    culled.set_triangle_culling(CullPolicy::EveryFrame);
    let mut whole = common::gpu();
    whole.set_triangle_culling(CullPolicy::Off);
    // The list keeps about 5,000 of the 18,432 triangles: fewer than 384×192 has pixels, more than 64×32 has.
    let triangles = 4 * 4608;
    for (width, height, in_part) in [(384, 192, true), (64, 32, false)] {
        let mut s = stacked_planes(width, height);
        // Three frames with every plane turning, one with all still, one with the first plane turning alone.
        for (step, turning) in [4, 4, 4, 0, 1].into_iter().enumerate() {
            for &plane in &s.objects[..turning] {
                let mut at = s.app.world_mut().get_mut::<Transform>(plane).unwrap();
                at.rotation *= glam::DQuat::from_rotation_z(0.05 * step as f64);
            }
            s.app.update();
            let image = culled.render(s.app.world(), s.camera).unwrap();
            let unculled = whole.render(s.app.world(), s.camera).unwrap();
            let stats = culled.last_stats();
            let kept = triangles - stats.triangles_culled as usize;
            let label = format!("{width}×{height}, step {step}, {turning} planes turning");
            assert_eq!(stats.culled_draws, 1, "{label}");
            assert!(kept > 64 * 32 && kept < triangles / 2, "{label}: {kept} triangles kept");
            let lit = (stats.objects_lit_in_part, stats.listed_triangles_lit);
            match (turning, in_part) {
                (4, true) => assert_eq!(lit, (4, kept), "{label}: every kept triangle lit by the pass"),
                (1, true) => assert!(
                    lit.0 == 1 && lit.1 > 0 && lit.1 < kept / 2,
                    "{label}: the turning plane's kept triangles lit by the pass, {lit:?}"
                ),
                _ => assert_eq!(lit, (0, 0), "{label}: nothing lit in part"),
            }
            let lit_in_draw = turning > 0 && !in_part;
            assert_eq!(stats.deferred_draws, usize::from(lit_in_draw), "{label}");
            assert_eq!(stats.split_draws, usize::from(lit_in_draw && turning < 4), "{label}");
            let held = if turning == 0 { 4 } else { 0 };
            assert_eq!(stats.objects_lit, held, "{label}: cached whole once they hold still");
            let differs = common::max_difference(&image, &unculled);
            assert!(differs <= 1, "{label}: {differs}/255 from the picture drawn unculled");
        }
    }
}

/// A Phong object's surface (its vertices' eye-space positions and normals) is kept by the cache pass the first
/// frame it holds still and read from the cache after; lights do not change it. Every frame matches the reference
/// (`frame`), so a surface kept wrong, or read where it is stale, would show.
fn phong_surfaces_are_kept_once_objects_hold_still() {
    let mut renderer = common::gpu();
    let mut s = scene();
    let mut kept = |s: &mut Scene| {
        frame(&mut renderer, s);
        renderer.last_stats().surfaces_kept
    };
    assert_eq!(
        kept(&mut s),
        0,
        "the first frame works the cube's surface out in its draw"
    );
    assert_eq!(kept(&mut s), 1, "it held still: now it is kept");
    assert_eq!(kept(&mut s), 0, "a static frame keeps nothing");
    s.app.world_mut().get_mut::<Transform>(s.objects[4]).unwrap().rotation *= glam::DQuat::from_rotation_y(0.4);
    assert_eq!(kept(&mut s), 0, "the cube turned: drawn uncached");
    assert_eq!(kept(&mut s), 1, "and kept once it held still");
    s.app.world_mut().get_mut::<Transform>(s.light).unwrap().translation.x -= 1.0;
    assert_eq!((kept(&mut s), kept(&mut s)), (0, 0), "a light moved: the surface stays");
    let zoomed = Camera::perspective(0.6, 0.5, 40.0, 384, 192).unwrap();
    s.app.world_mut().entity_mut(s.camera).insert(zoomed);
    assert_eq!(
        (kept(&mut s), kept(&mut s)),
        (0, 1),
        "the camera changed: kept again once it held still"
    );
}

common::on_each_backend!(
    cached_lighting_matches_the_reference_and_lights_only_what_changed,
    phong_surfaces_are_kept_once_objects_hold_still,
    gouraud_objects_settle_where_moving_draws_are_culled,
    under_many_lights_gouraud_objects_in_culled_draws_are_lit_at_the_vertices_their_lists_keep,
    flat_objects_in_culled_draws_are_lit_at_their_kept_triangles_where_those_are_fewer_than_the_pixels,
);
