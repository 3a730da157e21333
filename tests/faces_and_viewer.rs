//! Faces and viewer: back-face culling per material, two-sided lighting of an open surface's back face, and the
//! viewer at infinity — each against the f64 reference and against what it must change.

mod common;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use common::*;
use glam::{DQuat, DVec3, DVec4};
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;

fn matches_reference(label: &str, app: &App, camera: Entity) -> glint_reference::ReferenceImage {
    let (image, reference) = render_both(&mut gpu(), app, camera);
    let stats = compare(label, &image, &reference, &Mask::triangle_interiors(&reference, 1));
    assert!(
        stats.pixels > 500 && stats.max <= 3.0 && stats.share_within(1.0) >= 0.995,
        "{label}: {stats}"
    );
    reference
}

/// A plane seen from below (its back side), lit from below.
fn plane_from_below(material: Material, mode: ShadingMode) -> (App, Entity) {
    let (mut app, camera) = app_with_camera(DVec3::new(0.3, -3.0, 2.0));
    spawn_object(
        &mut app,
        primitives::plane(2.5, 8).unwrap(),
        Transform::IDENTITY,
        material,
        mode,
    );
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(0.5, -2.0, 1.0)));
    app.update();
    (app, camera)
}

fn culling_removes_back_faces_only_where_the_material_asks() {
    let culled = plane_from_below(shiny(SpecularModel::Phong, 10.0), ShadingMode::Phong);
    let reference = glint_reference::render(culled.0.world(), culled.1).unwrap();
    assert_eq!(reference.covered_count(), 0, "the back of a culled plane draws nothing");
    let image = gpu().render(culled.0.world(), culled.1).unwrap();
    assert!(image.pixels().all(|p| p.0 == [0, 0, 0, 255]), "the GPU culls it too");
    for mode in ShadingMode::ALL {
        let (app, camera) = plane_from_below(shiny(SpecularModel::Phong, 10.0).with_faces(false, false), mode);
        let reference = matches_reference(&format!("{mode:?} unculled back face"), &app, camera);
        assert!(reference.covered_count() > 5000);
    }
}

fn two_sided_lighting_lights_an_open_surfaces_back_face() {
    for mode in ShadingMode::ALL {
        let one_sided = plane_from_below(shiny(SpecularModel::Phong, 10.0).with_faces(false, false), mode);
        let two_sided = plane_from_below(shiny(SpecularModel::Phong, 10.0).with_faces(false, true), mode);
        let dark = matches_reference(&format!("{mode:?} one-sided"), &one_sided.0, one_sided.1);
        let lit = matches_reference(&format!("{mode:?} two-sided"), &two_sided.0, two_sided.1);
        let mean = |r: &glint_reference::ReferenceImage| {
            let covered: Vec<DVec4> = r
                .colour
                .iter()
                .zip(&r.object)
                .filter(|(_, o)| o.is_some())
                .map(|(c, _)| *c)
                .collect();
            covered.iter().map(|c| c.x).sum::<f64>() / covered.len() as f64
        };
        println!(
            "{mode:?}: back face mean red {:.3} one-sided, {:.3} two-sided",
            mean(&dark),
            mean(&lit)
        );
        assert!(
            mean(&lit) > mean(&dark) + 0.2,
            "{mode:?}: the back face is lit only with two-sided lighting"
        );
    }
}

/// The back side of a two-sided surface from the lighting cache: the first frame lights the plane in its draw, the
/// second has the cache pass light both its sides, the third only reads them, and each matches the reference.
fn a_cached_two_sided_back_face_matches_the_reference() {
    for mode in [ShadingMode::Flat, ShadingMode::Gouraud] {
        let (app, camera) = plane_from_below(shiny(SpecularModel::Phong, 10.0).with_faces(false, true), mode);
        let reference = glint_reference::render(app.world(), camera).unwrap();
        let mut renderer = gpu();
        let mut lit = Vec::new();
        for frame in 0..3 {
            let image = renderer.render(app.world(), camera).unwrap();
            let label = format!("{mode:?}, frame {frame}");
            let stats = compare(&label, &image, &reference, &Mask::triangle_interiors(&reference, 1));
            assert!(
                stats.pixels > 500 && stats.max <= 3.0 && stats.share_within(1.0) >= 0.995,
                "{label}: {stats}"
            );
            lit.push(renderer.last_stats().objects_lit);
        }
        assert_eq!(
            lit,
            [0, 1, 0],
            "{mode:?}: the cache pass lit the plane in the second frame alone"
        );
    }
}

fn viewer_at_infinity_matches_the_reference_and_moves_the_highlight() {
    let mut images = Vec::new();
    for viewer in [Viewer::Local, Viewer::Infinite] {
        let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.0, 3.0));
        let cam = app.world().get::<Camera>(camera).unwrap().with_viewer(viewer);
        app.world_mut().entity_mut(camera).insert(cam);
        let pose = Transform::from_xyz(0.6, 0.0, 0.0).with_rotation(DQuat::from_rotation_y(0.3));
        spawn_object(
            &mut app,
            primitives::uv_sphere(48, 24).unwrap(),
            pose,
            shiny(SpecularModel::Phong, 40.0),
            ShadingMode::Phong,
        );
        app.world_mut()
            .spawn(Light::directional(DVec3::new(0.0, 0.0, 1.0)).unwrap());
        app.update();
        matches_reference(&format!("{viewer:?} viewer"), &app, camera);
        images.push(gpu().render(app.world(), camera).unwrap());
    }
    let everywhere = Mask::new(WIDTH, HEIGHT, vec![true; (WIDTH * HEIGHT) as usize]).unwrap();
    let change = glint_reference::compare(&images[0], &images[1], &everywhere).unwrap();
    assert!(
        change.max > 20.0,
        "the viewer's position changes the specular term: {change}"
    );
}

on_each_backend!(
    culling_removes_back_faces_only_where_the_material_asks,
    two_sided_lighting_lights_an_open_surfaces_back_face,
    a_cached_two_sided_back_face_matches_the_reference,
    viewer_at_infinity_matches_the_reference_and_moves_the_highlight,
);
