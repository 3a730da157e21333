//! Extending glint as an outside crate would, with `glint::prelude::*` alone: a user plugin adds a component and a
//! closed-form motion system in `MotionSystems::Animate`; the frame shows the motion on the GPU as the f64
//! reference renders it, in every shading mode; a user plugin adding a reflection model of its own (a WGSL function
//! and its f64 mirror) renders like the reference in every mode too. And the extension examples run headless.

use std::path::PathBuf;
use std::process::Command;

use glam::{DQuat, DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;

/// A user's motion: tilts its entity about X by `amplitude`·sin(t).
#[derive(Component, Debug, Clone, Copy)]
#[require(Transform)]
struct Nod {
    amplitude: f64,
}

fn nod(time: Res<SceneTime>, mut nodding: Query<(&Nod, &mut Transform)>) {
    for (nod, mut transform) in &mut nodding {
        transform.rotation = DQuat::from_rotation_x(nod.amplitude * time.elapsed().sin());
    }
}

struct NodPlugin;

impl Plugin for NodPlugin {
    fn build(&self, app: &mut App) {
        app.add_systems(PostUpdate, nod.in_set(MotionSystems::Animate));
    }
}

#[test]
fn a_user_plugins_motion_is_applied_in_the_same_frame_and_renders_like_the_reference() {
    let mut app = headless_app();
    app.add_plugins(NodPlugin);
    app.world_mut().resource_mut::<SceneTime>().set_step(TimeStep::Manual);
    let camera = Camera::perspective(0.7, 0.5, 20.0, 192, 128).unwrap();
    let pose = Transform::looking_at(DVec3::new(0.0, 0.5, 5.0), DVec3::ZERO, DVec3::Y).unwrap();
    let camera = app.world_mut().spawn((camera, pose)).id();
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(1.5, 2.0, 3.0)));
    let material = Material::new(
        DVec4::splat(0.15),
        DVec4::new(0.7, 0.5, 0.3, 1.0),
        DVec4::splat(0.8),
        25.0,
        SpecularModel::BlinnPhong,
    )
    .unwrap();
    let cubes: Vec<Entity> = ShadingMode::ALL
        .iter()
        .enumerate()
        .map(|(i, &mode)| {
            let at = Transform::from_xyz(i as f64 * 1.6 - 1.6, 0.0, 0.0).with_scale(DVec3::splat(0.5));
            let cube = spawn_drawable(app.world_mut(), primitives::cube(), at, material, mode);
            app.world_mut().entity_mut(cube).insert(Nod { amplitude: 0.8 });
            cube
        })
        .collect();
    app.world_mut().resource_mut::<SceneTime>().set_elapsed(0.7);
    app.update();
    let expected = DQuat::from_rotation_x(0.8 * 0.7f64.sin());
    for &cube in &cubes {
        let global = app.world().get::<GlobalTransform>(cube).unwrap();
        let (_, rotation, _) = global.0.to_scale_rotation_translation();
        assert!(
            rotation.angle_between(expected) < 1e-12,
            "propagated in the frame the motion ran"
        );
    }
    let mut renderer = Renderer::new(AdapterPreference::Cpu).unwrap();
    let gpu = renderer.render(app.world(), camera).unwrap();
    let reference = glint::reference::render(app.world(), camera).unwrap();
    let mask = glint::reference::Mask::triangle_interiors(&reference, 1);
    let stats = glint::reference::compare(&gpu, &reference.to_rgba8(), &mask).unwrap();
    println!("nodding cubes, every mode: {stats}");
    assert!(stats.pixels > 1000 && stats.max <= 1.0, "{stats}");
}

/// A user's reflection model: "wrapped" diffuse, light reaching past the terminator by `params.x` (0: Lambert),
/// `max((n·l + w)/(1 + w), 0)`, with a Phong highlight.
struct Wrapped;

impl ReflectionModel for Wrapped {
    fn name(&self) -> &'static str {
        "UserWrapped"
    }
    fn wgsl_function(&self) -> &'static str {
        "reflect_user_wrapped"
    }
    fn wgsl(&self) -> &'static str {
        "fn reflect_user_wrapped(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, light: ReflectionLight, \
         material: ReflectionMaterial) -> Reflected {
    let w = material.params.x;
    let diffuse = max((dot(n, l) + w) / (1.0 + w), 0.0);
    var specular = 0.0;
    if dot(n, l) > 0.0 {
        let r = 2.0 * dot(n, l) * n - l;
        specular = safe_pow(max(dot(r, v), 0.0), material.shininess);
    }
    return Reflected(light.ambient * material.ambient + diffuse * light.diffuse * material.diffuse,
                     specular * light.specular * material.specular);
}"
    }
    fn reflect(&self, input: &ReflectionInput) -> Reflected {
        let (n, l, v) = (input.normal, input.to_light, input.to_viewer);
        let (light, material) = (&input.light, &input.material);
        let w = material.params.x;
        let diffuse = ((n.dot(l) + w) / (1.0 + w)).max(0.0);
        let specular = if n.dot(l) > 0.0 {
            let r = 2.0 * n.dot(l) * n - l;
            reflection::safe_pow(r.dot(v).max(0.0), material.shininess)
        } else {
            0.0
        };
        Reflected {
            primary: light.ambient * material.ambient + diffuse * light.diffuse * material.diffuse,
            secondary: specular * light.specular * material.specular,
        }
    }
    fn showcase_params(&self) -> DVec4 {
        DVec4::new(0.5, 0.0, 0.0, 0.0)
    }
}

/// The user's plugin: the model and the motion together.
struct WrappedNodPlugin;

impl Plugin for WrappedNodPlugin {
    fn build(&self, app: &mut App) {
        if let Err(e) = reflection::register(Wrapped) {
            panic!("the test model's WGSL compiles: {e}");
        }
        app.add_plugins(NodPlugin);
    }
}

#[test]
fn a_user_plugins_reflection_model_and_motion_render_like_the_reference_in_every_mode() {
    let mut app = headless_app();
    app.add_plugins(WrappedNodPlugin);
    let wrapped = SpecularModel::named("UserWrapped").unwrap();
    app.world_mut().resource_mut::<SceneTime>().set_step(TimeStep::Manual);
    let camera = Camera::perspective(0.7, 0.5, 20.0, 192, 128).unwrap();
    let pose = Transform::looking_at(DVec3::new(0.0, 0.5, 5.0), DVec3::ZERO, DVec3::Y).unwrap();
    let camera = app.world_mut().spawn((camera, pose)).id();
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(-2.0, 2.0, 3.0)));
    let material = Material::new(
        DVec4::splat(0.1),
        DVec4::new(0.3, 0.6, 0.8, 1.0),
        DVec4::splat(0.7),
        30.0,
        wrapped,
    )
    .unwrap()
    .with_model_params(DVec4::new(0.6, 0.0, 0.0, 0.0))
    .unwrap();
    let spheres: Vec<Entity> = (0..3)
        .map(|i| {
            let at = Transform::from_xyz(i as f64 * 1.6 - 1.6, 0.0, 0.0).with_scale(DVec3::splat(0.6));
            let sphere = spawn_drawable(
                app.world_mut(),
                primitives::uv_sphere(16, 8).unwrap(),
                at,
                material,
                ShadingMode::Phong,
            );
            app.world_mut().entity_mut(sphere).insert(Nod { amplitude: 0.8 });
            sphere
        })
        .collect();
    app.world_mut().resource_mut::<SceneTime>().set_elapsed(0.7);
    let mut renderer = Renderer::new(AdapterPreference::Cpu).unwrap();
    for mode in ShadingMode::ALL {
        for &sphere in &spheres {
            app.world_mut().entity_mut(sphere).insert(mode);
        }
        app.update();
        let gpu = renderer.render(app.world(), camera).unwrap();
        let reference = glint::reference::render(app.world(), camera).unwrap();
        let mask = match mode {
            ShadingMode::Flat => glint::reference::Mask::triangle_interiors(&reference, 1),
            _ => glint::reference::Mask::object_interiors(&reference, 1),
        };
        let stats = glint::reference::compare(&gpu, &reference.to_rgba8(), &mask).unwrap();
        println!("wrapped, nodding spheres, {}: {stats}", mode.name());
        assert!(stats.pixels > 300 && stats.max <= 1.0, "{}: {stats}", mode.name());
    }
    // And the helper any user calls for their own model, on its own test scene.
    assert_model_matches(&mut renderer, wrapped);
}

/// The examples' folder beside this test binary (`target/debug/examples`), which `cargo test` builds.
fn example(name: &str) -> PathBuf {
    let deps = std::env::current_exe().unwrap();
    deps.parent().unwrap().parent().unwrap().join("examples").join(name)
}

#[test]
fn the_extension_examples_run_headless_and_write_their_animations() {
    let dir = tempfile::Builder::new().prefix("glint-examples-").tempdir().unwrap();
    for name in ["pendulum", "candle", "cel", "oren_nayar"] {
        let program = example(name);
        if !program.exists() {
            println!("skipped: {} is not built", program.display());
            continue;
        }
        let out = dir.path().join(format!("{name}.gif"));
        let result = Command::new(&program)
            .args(["--frames", "3", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            result.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&result.stderr)
        );
        let size = std::fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
        assert!(size > 1000, "{name} wrote its animation ({size} bytes)");
    }
}
