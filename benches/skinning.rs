//! What skinning and morphing cost, side by side in one run: frames (update + render through lavapipe at
//! 256×256, + read-back) and updates alone (the CPU systems, where the f64 deformation runs) of
//! - `rigid, no Deform set`: 200 spinning spheres with `MotionSystems::Deform` switched off — glint as it was
//!   before skinning;
//! - `rigid`: the same with the set on and nothing deformable — the cost every scene without skins pays;
//! - `rigid + idle character`: the same with a skinned character (a 4-joint, 8,256-vertex tube) whose pose does not
//!   change — it must cost nothing more;
//! - `rigid + skinned character`: the same character animated every frame (every joint turning);
//! - `rigid + morphed sphere`: a 64×32 sphere (2,145 vertices) blending two morph targets every frame.
//!
//! `cargo bench --bench skinning` (criterion's filters apply, e.g. `-- update/`).

use std::sync::Arc;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use criterion::{Criterion, criterion_group, criterion_main};
use glam::{DAffine3, DQuat, DVec3, DVec4, Vec3};
use glint::motion::animation::{Channel, Interpolation, Keys, WeightsChannel};
use glint::motion::deform::{Influences, MorphTarget};
use glint::motion::{AnimationClip, AnimationPlayer, Deformable, MorphWeights, RestPose, Skin};
use glint::prelude::*;
use glint::scene::mesh::primitives;

const SIZE: u32 = 256;
const RINGS: usize = 128;
const SEGMENTS: usize = 64;
const JOINTS: usize = 4;

#[derive(Clone, Copy, PartialEq)]
enum Case {
    RigidWithoutDeform,
    Rigid,
    IdleCharacter,
    SkinnedCharacter,
    MorphedSphere,
}

impl Case {
    fn name(self) -> &'static str {
        match self {
            Self::RigidWithoutDeform => "rigid, no Deform set",
            Self::Rigid => "rigid",
            Self::IdleCharacter => "rigid + idle character",
            Self::SkinnedCharacter => "rigid + skinned character",
            Self::MorphedSphere => "rigid + morphed sphere",
        }
    }
}

fn material() -> Material {
    Material::new(
        DVec4::splat(0.1),
        DVec4::new(0.7, 0.5, 0.3, 1.0),
        DVec4::splat(0.5),
        30.0,
        SpecularModel::Phong,
    )
    .unwrap()
}

/// A tube of radius 0.3 along y ∈ [0, 4] skinned to a chain of JOINTS joints one unit apart, each vertex
/// weighted between the two joints nearest to it.
fn character_rest() -> RestPose {
    let (mut positions, mut normals, mut joints, mut weights) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for i in 0..=RINGS {
        let y = 4.0 * i as f64 / RINGS as f64;
        let below = (y.floor() as usize).min(JOINTS - 1);
        let above = (below + 1).min(JOINTS - 1);
        let w = y - below as f64;
        for j in 0..SEGMENTS {
            let a = std::f64::consts::TAU * j as f64 / SEGMENTS as f64;
            positions.push(Vec3::new(0.3 * a.cos() as f32, y as f32, 0.3 * a.sin() as f32));
            normals.push(Vec3::new(a.cos() as f32, 0.0, a.sin() as f32));
            joints.extend([below as u16, above as u16]);
            weights.extend([1.0 - w, w]);
        }
    }
    let mut indices = Vec::new();
    for i in 0..RINGS {
        for j in 0..SEGMENTS {
            let (a, b) = ((i * SEGMENTS + j) as u32, (i * SEGMENTS + (j + 1) % SEGMENTS) as u32);
            let (c, d) = (a + SEGMENTS as u32, b + SEGMENTS as u32);
            indices.extend([a, c, b, b, c, d]);
        }
    }
    let mesh = Mesh::new(positions, normals, indices).unwrap();
    RestPose::new(mesh, false)
        .with_influences(Influences::new(2, joints, weights).unwrap())
        .unwrap()
}

fn spawn_character(app: &mut App, animated: bool) {
    let rest = character_rest();
    let mesh = app.world_mut().resource_mut::<Meshes>().add(rest.mesh().clone());
    let root = app.world_mut().spawn(Transform::from_xyz(0.0, 0.5, 0.0)).id();
    let mut chain = Vec::new();
    let mut parent = root;
    for k in 0..JOINTS {
        let offset = if k == 0 { 0.0 } else { 1.0 };
        let joint = app
            .world_mut()
            .spawn((Transform::from_xyz(0.0, offset, 0.0), ChildOf(parent)))
            .id();
        if animated && k > 0 {
            let keys = Keys::Rotation(vec![
                DQuat::IDENTITY,
                DQuat::from_rotation_z(0.5),
                DQuat::from_rotation_x(-0.4),
                DQuat::IDENTITY,
            ]);
            let channel = Channel::new(vec![0.0, 0.5, 1.0, 1.5], keys, Interpolation::Linear).unwrap();
            let clip = Arc::new(AnimationClip::new("bend", vec![channel]));
            app.world_mut()
                .entity_mut(joint)
                .insert(AnimationPlayer::playing(clip, Repeat::Loop));
        }
        chain.push(joint);
        parent = joint;
    }
    let ibm: Vec<DAffine3> = (0..JOINTS)
        .map(|k| DAffine3::from_translation(DVec3::new(0.0, -(k as f64), 0.0)))
        .collect();
    let skin = Skin::new(chain, Arc::from(ibm)).unwrap();
    let deformable = Deformable::new(Arc::new(rest), Some(skin), None).unwrap();
    app.world_mut().spawn((
        mesh,
        deformable,
        Transform::IDENTITY,
        ChildOf(root),
        material(),
        ShadingMode::Phong,
    ));
}

fn spawn_morphed_sphere(app: &mut App) {
    let sphere = primitives::uv_sphere(64, 32).unwrap();
    let n = sphere.positions().len();
    let squash = MorphTarget {
        positions: Some(
            sphere
                .positions()
                .iter()
                .map(|p| DVec3::new(0.0, -0.5 * f64::from(p.y), 0.0))
                .collect(),
        ),
        normals: None,
        tangents: None,
    };
    let bulge = MorphTarget {
        positions: Some(sphere.positions().iter().map(|p| 0.3 * p.as_dvec3()).collect()),
        normals: None,
        tangents: None,
    };
    let mesh = app.world_mut().resource_mut::<Meshes>().add(sphere.clone());
    let rest = RestPose::new(sphere, false).with_targets(vec![squash, bulge]).unwrap();
    assert_eq!(rest.targets()[0].positions.as_ref().map(Vec::len), Some(n));
    let weights = WeightsChannel::new(
        vec![0.0, 1.0, 2.0],
        vec![0.0, 0.0, 1.0, 0.5, 0.0, 0.0],
        2,
        Interpolation::Linear,
    )
    .unwrap();
    let clip = Arc::new(AnimationClip::new("blend", Vec::new()).with_weights(weights));
    app.world_mut().spawn((
        mesh,
        Deformable::new(Arc::new(rest), None, None).unwrap(),
        MorphWeights(vec![0.0, 0.0]),
        AnimationPlayer::playing(clip, Repeat::Loop),
        Transform::from_xyz(2.0, 1.0, 0.0),
        material(),
        ShadingMode::Phong,
    ));
}

fn scene(case: Case) -> (App, Entity) {
    let mut app = headless_app();
    app.world_mut()
        .resource_mut::<SceneTime>()
        .set_step(TimeStep::Fixed(1.0 / 60.0));
    let camera = Camera::perspective(0.9, 0.5, 60.0, SIZE, SIZE).unwrap();
    let eye = DVec3::new(0.0, 8.0, 14.0);
    let cam = app
        .world_mut()
        .spawn((
            camera,
            Transform::looking_at(eye, DVec3::new(0.0, 1.0, 0.0), DVec3::Y).unwrap(),
        ))
        .id();
    let sphere = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(16, 8).unwrap());
    for i in 0..200 {
        let (x, z) = ((i % 20) as f64 - 10.0, (i / 20) as f64 - 10.0);
        let pose = Transform::from_xyz(x, 0.0, z).with_scale(DVec3::splat(0.3));
        let spin = Spin::new(DVec3::Y, 1.0 + i as f64 * 1e-3).unwrap();
        app.world_mut()
            .spawn((sphere, pose, material(), ShadingMode::Phong, spin));
    }
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(3.0, 8.0, 6.0)));
    match case {
        Case::RigidWithoutDeform => {
            app.configure_sets(bevy_app::PostUpdate, MotionSystems::Deform.run_if(|| false));
        }
        Case::Rigid => {}
        Case::IdleCharacter => spawn_character(&mut app, false),
        Case::SkinnedCharacter => spawn_character(&mut app, true),
        Case::MorphedSphere => spawn_morphed_sphere(&mut app),
    }
    app.update();
    (app, cam)
}

fn costs(c: &mut Criterion) {
    let cases = [
        Case::RigidWithoutDeform,
        Case::Rigid,
        Case::IdleCharacter,
        Case::SkinnedCharacter,
        Case::MorphedSphere,
    ];
    let mut updates = c.benchmark_group("update");
    for case in cases {
        let (mut app, _) = scene(case);
        updates.bench_function(case.name(), |b| b.iter(|| app.update()));
    }
    updates.finish();
    let mut renderer = Renderer::open(ContextOptions {
        preference: AdapterPreference::Cpu,
        ..ContextOptions::default()
    })
    .unwrap();
    let mut frames = c.benchmark_group("frame");
    frames.sample_size(20);
    for case in cases {
        let (mut app, camera) = scene(case);
        frames.bench_function(case.name(), |b| {
            b.iter(|| {
                app.update();
                renderer.render(app.world(), camera).unwrap()
            })
        });
    }
    frames.finish();
}

criterion_group!(benches, costs);
criterion_main!(benches);
