//! The inspector edits the world live through the scene crate's constructors: choosing "Flat" changes the object's
//! `ShadingMode` and the viewport; the shininess slider changes the `Material`; a negative shininess is refused
//! with the reason shown and the material left as it was; editing a camera keeps its error-bounded detail setting.

mod common;

use common::*;
use egui_kittest::kittest::Queryable;
use glint_scene::{Material, ShadingMode};
use glint_viewer::ViewerState;
use glint_viewer::egui;

#[test]
fn choosing_flat_for_an_object_changes_its_shading_mode_and_the_viewport() {
    let mut renderer = gpu();
    let mut h = harness(default_scene_app(), 1000.0, 700.0);
    let torus = named(h.state_mut(), "gouraud torus");
    let before = viewport_image(&mut renderer, h.state_mut());
    h.get_by_label("gouraud torus").click();
    h.run();
    assert_eq!(h.state().world().resource::<ViewerState>().selection, Some(torus));
    h.get_by_label("Flat").click();
    h.run();
    assert_eq!(h.state().world().get::<ShadingMode>(torus), Some(&ShadingMode::Flat));
    let after = viewport_image(&mut renderer, h.state_mut());
    let changed = before.pixels().zip(after.pixels()).filter(|(a, b)| a != b).count();
    println!("{changed} viewport pixels changed");
    assert!(
        changed > 50,
        "the torus is drawn flat now: only {changed} pixels changed"
    );
}

#[test]
fn the_shininess_slider_changes_the_material() {
    let mut h = harness(default_scene_app(), 1000.0, 700.0);
    let cube = named(h.state_mut(), "phong cube");
    let before = *h
        .state()
        .world()
        .get::<Material>(cube)
        .expect("the cube has a material");
    h.get_by_label("phong cube").click();
    h.run();
    h.get_by_role_and_label(egui::Role::Slider, "Shininess")
        .set_value_accesskit(250.0);
    h.run();
    let after = *h
        .state()
        .world()
        .get::<Material>(cube)
        .expect("the cube has a material");
    assert_ne!(before.shininess(), after.shininess());
    assert!(
        (after.shininess() - 250.0).abs() < 1e-9,
        "shininess {}",
        after.shininess()
    );
    assert_eq!(after.diffuse(), before.diffuse(), "nothing else changed");
    assert!(h.state().world().resource::<ViewerState>().edited);
}

#[test]
fn a_negative_shininess_is_refused_with_the_reason() {
    let mut h = harness(default_scene_app(), 1000.0, 700.0);
    let cube = named(h.state_mut(), "phong cube");
    let before = *h
        .state()
        .world()
        .get::<Material>(cube)
        .expect("the cube has a material");
    h.get_by_label("phong cube").click();
    h.run();
    h.get_by_label("Shininess (exact)").set_value_accesskit(-5.0);
    h.run();
    assert_eq!(
        h.state().world().get::<Material>(cube),
        Some(&before),
        "the material is unchanged"
    );
    let message = h.state().world().resource::<ViewerState>().message.clone();
    assert_eq!(
        message.as_deref(),
        Some("material: refused — shininess -5 must be finite and ≥ 0")
    );
    h.get_by_label_contains("shininess -5 must be finite");
}

#[test]
fn the_light_editor_writes_valid_attenuation_and_refuses_a_negative_one() {
    let mut h = harness(default_scene_app(), 1000.0, 700.0);
    let lamp = named(h.state_mut(), "point light");
    h.get_by_label("point light").click();
    h.run();
    h.get_by_label("Attenuation c").set_value_accesskit(0.25);
    h.run();
    let light = *h.state().world().get::<glint_scene::Light>(lamp).expect("a light");
    assert_eq!(light.attenuation().quadratic, 0.25);
    h.get_by_label("Attenuation b").set_value_accesskit(-1.0);
    h.run();
    assert_eq!(
        h.state().world().get::<glint_scene::Light>(lamp),
        Some(&light),
        "refused"
    );
    h.get_by_label_contains("attenuation: attenuation (");
    h.get_by_label("On").click();
    h.run();
    let off = h
        .state()
        .world()
        .get::<glint_scene::Light>(lamp)
        .map(|l| l.is_enabled());
    assert_eq!(off, Some(false), "switched off");
}

#[test]
fn editing_a_camera_keeps_its_detail_setting() {
    let mut app = default_scene_app();
    let camera = named(&mut app, "camera");
    let bounded = glint_scene::Detail::max_error(2.0 / 255.0).unwrap();
    let with_detail = app
        .world()
        .get::<glint_scene::Camera>(camera)
        .unwrap()
        .with_detail(bounded)
        .unwrap();
    app.world_mut().entity_mut(camera).insert(with_detail);
    let mut h = harness(app, 1000.0, 700.0);
    h.get_by_label("camera").click();
    h.run();
    h.get_by_role_and_label(egui::Role::Slider, "Field of view °")
        .set_value_accesskit(40.0);
    h.run();
    let after = *h.state().world().get::<glint_scene::Camera>(camera).unwrap();
    assert!(
        (after.fov_y().unwrap().to_degrees() - 40.0).abs() < 1e-9,
        "the edit was made"
    );
    assert_eq!(after.detail(), bounded, "and the detail setting kept");
}
