//! The opened file: saving writes a RON scene that loads back equal, with the viewer's edits; a change on disk is
//! reloaded; a broken edit keeps the last good scene and shows the error with its file:line:column.

mod common;

use std::path::Path;
use std::time::{Duration, Instant};

use common::*;
use egui_kittest::kittest::Queryable;
use glint_scene::scene_file::DEFAULT_SCENE;
use glint_scene::{Material, SceneFile, ShadingMode};
use glint_viewer::ViewerState;
use glint_viewer::document::{Document, open, reload, save, watch_document};

/// An app with a copy of the default scene, written to `dir/scene.ron`, open.
fn app_with_file(dir: &Path) -> (bevy_app::App, std::path::PathBuf) {
    let path = dir.join("scene.ron");
    std::fs::write(&path, DEFAULT_SCENE).expect("the scene is written");
    let mut app = plugins_app();
    open(app.world_mut(), &path).expect("the scene opens");
    glint_viewer::frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    (app, path)
}

#[test]
fn a_saved_scene_loads_back_equal_with_the_edits() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let (mut app, _) = app_with_file(dir.path());
    let torus = named(&mut app, "gouraud torus");
    let material = app.world().get::<Material>(torus).copied().expect("a material");
    let edited = Material::new(
        material.ambient(),
        material.diffuse(),
        material.specular(),
        77.0,
        material.specular_model(),
    )
    .expect("a valid material");
    app.world_mut().entity_mut(torus).insert((edited, ShadingMode::Flat));
    app.world_mut().resource_mut::<ViewerState>().edited = true;
    glint_viewer::frame_step(&mut app, 0.0, WIDTH, HEIGHT);

    let captured = app
        .world()
        .resource::<Document>()
        .capture(app.world())
        .expect("a RON scene is captured");
    let out = dir.path().join("saved.ron");
    save(app.world_mut(), Some(&out)).expect("the scene saves");
    assert!(!app.world().resource::<ViewerState>().edited, "saved: no unsaved edits");
    let loaded = SceneFile::load(&out).expect("the saved scene loads");
    assert_eq!(
        loaded.desc(),
        captured.desc(),
        "the file holds exactly the captured scene"
    );

    let mut fresh = plugins_app();
    open(fresh.world_mut(), &out).expect("the saved scene opens");
    let torus = named(&mut fresh, "gouraud torus");
    assert_eq!(fresh.world().get::<Material>(torus), Some(&edited));
    assert_eq!(fresh.world().get::<ShadingMode>(torus), Some(&ShadingMode::Flat));
}

#[test]
fn a_broken_reload_keeps_the_old_scene_and_shows_the_error() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let (app, path) = app_with_file(dir.path());
    let mut h = harness(app, 1000.0, 700.0);
    h.run();
    let torus = named(h.state_mut(), "gouraud torus");
    std::fs::write(
        &path,
        "Scene(\n  image: (width: 64, height: 64),\n  nodes: [ oops ],\n)\n",
    )
    .expect("written");
    assert!(reload(h.state_mut().world_mut(), &path));
    h.run();
    assert!(
        h.state().world().get_entity(torus).is_ok(),
        "the last good scene is still shown"
    );
    let message = h
        .state()
        .world()
        .resource::<ViewerState>()
        .message
        .clone()
        .unwrap_or_default();
    println!("{message}");
    let place = format!("{}:3:", path.display());
    assert!(
        message.contains(&place),
        "the message names file:line:column: {message}"
    );
    h.get_by_label_contains(&place);
    assert!(h.state().world().resource::<Document>().error.is_some());
}

#[test]
fn a_change_on_disk_is_reloaded() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let (mut app, path) = app_with_file(dir.path());
    let old = named(&mut app, "gouraud torus");
    assert!(!watch_document(app.world_mut()), "nothing changed yet");
    assert!(
        app.world().resource::<Document>().is_watched(),
        "notify watches the file"
    );
    // The same scene with the torus renamed; the modification time moves forward.
    std::fs::write(&path, DEFAULT_SCENE.replace("gouraud torus", "renamed torus")).expect("written");
    let file = std::fs::File::options().write(true).open(&path).expect("opened");
    file.set_modified(std::time::SystemTime::now() + Duration::from_secs(2))
        .expect("the time is set");
    // Bounded, not timed: notify's event arrives within milliseconds.
    let start = Instant::now();
    while !watch_document(app.world_mut()) && start.elapsed() < Duration::from_secs(5) {
        std::thread::sleep(Duration::from_millis(50));
    }
    assert!(app.world().get_entity(old).is_err(), "the old scene is gone");
    named(&mut app, "renamed torus");
}

#[test]
fn a_gltf_model_opens_with_its_node_names_a_camera_and_a_light() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/gltf/lit_room.gltf");
    let mut app = plugins_app();
    open(app.world_mut(), &path).expect("the model opens");
    glint_viewer::frame_step(&mut app, 0.0, WIDTH, HEIGHT);
    let world = app.world_mut();
    let labels = world.query::<&glint_viewer::NodeLabel>().iter(world).count();
    let cameras = world.query::<&glint_scene::Camera>().iter(world).count();
    let lights = world.query::<&glint_scene::Light>().iter(world).count();
    println!("{labels} named nodes, {cameras} cameras, {lights} lights");
    assert!(labels > 0 && cameras > 0 && lights > 0);
    let mut renderer = gpu();
    let image = viewport_image(&mut renderer, &mut app);
    let background = *image.get_pixel(0, 0);
    assert!(
        image.pixels().filter(|p| **p != background).count() > 500,
        "the model is drawn"
    );
    let saved = save(app.world_mut(), Some(&std::env::temp_dir().join("never.ron")));
    assert!(
        saved.is_err_and(|e| e.to_string().contains("only a RON scene")),
        "a glTF document is not saved as RON"
    );
}

#[test]
fn a_file_typed_in_the_menu_opens_and_a_missing_one_is_refused_by_name() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let (app, _) = app_with_file(dir.path());
    let other = dir.path().join("other.ron");
    std::fs::write(&other, DEFAULT_SCENE.replace("flat sphere", "other sphere")).expect("written");
    let mut h = harness(app, 1000.0, 700.0);
    h.run();
    h.get_by_label("Path to open").click();
    h.run();
    h.get_by_label("Path to open").type_text(&other.display().to_string());
    h.run();
    h.get_by_label("Open").click();
    h.run();
    named(h.state_mut(), "other sphere");
    assert_eq!(h.state().world().resource::<Document>().path(), other.as_path());

    let missing = dir.path().join("missing.ron");
    let result = open(h.state_mut().world_mut(), &missing);
    let message = result.err().map(|e| e.to_string()).unwrap_or_default();
    assert!(message.contains("missing.ron"), "the error names the file: {message}");
    named(h.state_mut(), "other sphere");
}
