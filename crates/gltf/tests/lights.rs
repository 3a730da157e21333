//! KHR_lights_punctual: the project's own assets/gltf/lit_room.gltf puts a point light on a cube, a spot light
//! and a sun pointing down; after spawning, each lands in eye space where the file's numbers put it, with the
//! documented colour, attenuation and cone.

use bevy_app::App;
use glam::{DQuat, DVec3, DVec4};
use glint_gltf::{GltfScene, LightKind, SpawnOptions};
use glint_motion::{EyeLights, MotionPlugin};
use glint_scene::{Light, ScenePlugin};

fn lit_room() -> GltfScene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/gltf/lit_room.gltf");
    GltfScene::load(path).unwrap()
}

#[test]
fn the_lights_of_the_lit_room_land_in_eye_space_where_the_file_puts_them() {
    let scene = lit_room();
    assert!(scene.warnings().is_empty(), "{:?}", scene.warnings());
    let mut app = App::new();
    app.add_plugins((ScenePlugin, MotionPlugin));
    let spawned = scene.spawn_with(app.world_mut(), &SpawnOptions::default()).unwrap();
    assert_eq!(
        (spawned.lights.len(), spawned.cameras.len(), spawned.drawables.len()),
        (3, 1, 2)
    );
    app.update();
    // The file's numbers, by hand: the camera at (0, 2, 6) turned 15° down about X.
    let camera_rotation = DQuat::from_rotation_x(-15f64.to_radians());
    let to_eye = |p: DVec3| camera_rotation.inverse() * (p - DVec3::new(0.0, 2.0, 6.0));
    let expected = [
        // The lamp: (1, 1.5, 0.5) under the cube at (0, 0.5, 0).
        DVec4::from((to_eye(DVec3::new(1.0, 2.0, 0.5)), 1.0)),
        // The spot at (−1, 3, 0).
        DVec4::from((to_eye(DVec3::new(-1.0, 3.0, 0.0)), 1.0)),
        // The sun: shining straight down, so the direction towards it is +Y.
        DVec4::from((camera_rotation.inverse() * DVec3::Y, 0.0)),
    ];
    let eye_lights = &app.world().get::<EyeLights>(spawned.cameras[0]).unwrap().0;
    assert_eq!(eye_lights.len(), 3);
    for want in expected {
        let found = eye_lights.iter().any(|l| (l.position - want).length() < 1e-6);
        assert!(
            found,
            "a light at {want}; eye lights: {:?}",
            eye_lights.iter().map(|l| l.position).collect::<Vec<_>>()
        );
    }
    let spot = eye_lights.iter().find_map(|l| l.spot).expect("the spot keeps its cone");
    let down = camera_rotation.inverse() * DVec3::NEG_Y;
    assert!(
        (spot.direction - down).length() < 1e-6,
        "the spot points down: {}",
        spot.direction
    );
}

#[test]
fn intensity_range_and_cone_map_to_the_documented_classic_terms() {
    let scene = lit_room();
    let lights: Vec<_> = scene.lights().iter().map(|l| l.unwrap()).collect();
    let pi = std::f64::consts::PI;
    let point: &Light = &lights[0].light;
    assert_eq!(lights[0].kind, LightKind::Point);
    assert!((point.diffuse() - DVec4::new(1.0, 0.9, 0.7, 1.0)).length() < 1e-6);
    assert_eq!(point.specular(), point.diffuse());
    assert_eq!(point.ambient().truncate(), DVec3::ZERO);
    let a = point.attenuation();
    assert_eq!((a.constant, a.linear), (1.0, 0.0));
    assert!((a.quadratic - pi / 20.0).abs() < 1e-12, "1/(1 + π d²/I) with I = 20 cd");
    let spot = lights[1];
    assert_eq!((spot.kind, spot.range), (LightKind::Spot, Some(12.0)));
    let cone = spot.light.spot().unwrap();
    assert!((cone.cutoff - 0.6).abs() < 1e-6, "cut-off = outer cone angle");
    assert!(
        (0.45f64.cos().powf(cone.exponent) - 0.5).abs() < 1e-6,
        "½ midway between the cones"
    );
    let sun = lights[2];
    assert_eq!(sun.kind, LightKind::Directional);
    assert!(sun.light.is_directional());
    assert!(
        (sun.light.diffuse() - DVec4::new(2.0 / pi, 2.0 / pi, 2.0 / pi, 1.0)).length() < 1e-6,
        "E/π for 2 lux"
    );
}
