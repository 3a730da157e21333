//! Skinning and morphing in f64: a cylinder bent by two joints keeps its normals perpendicular to the skinned
//! surface (non-uniform joint scale included) — exactly (1e-6) to the skinned tangents M·t everywhere, the cross
//! product of the skinned tangent vectors, and to the true surface and the neighbouring vertices where one joint
//! rules; in the blend, where linear blend skinning's true surface also bends with the weights, the deviation is
//! printed, not asserted — morph targets add before skinning, and the deform system draws a new mesh only when the
//! pose changed, with the same skin matrices 10⁷ units from the origin.

use std::sync::Arc;

use bevy_app::App;
use bevy_ecs::prelude::*;
use glam::{DAffine3, DQuat, DVec3, Vec3};
use glint_motion::deform::{Influences, MorphTarget, cofactor, deform_vertices_f64};
use glint_motion::{Deformable, MorphWeights, MotionPlugin, RestPose, SceneTime, Skin, TimeStep};
use glint_scene::{Mesh, MeshHandle, Meshes, Transform};

const RINGS: usize = 201;
const SEGMENTS: usize = 64;
const RADIUS: f64 = 0.5;

fn smoothstep(a: f64, b: f64, x: f64) -> f64 {
    let t = ((x - a) / (b - a)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A cylinder of radius 0.5 along y ∈ [0, 2], ring i at y = 2i/(RINGS − 1), segment j at θ = 2πj/SEGMENTS, with
/// joint 1's weight rising smoothly from 0 at y = 0.6 to 1 at y = 1.4.
fn cylinder() -> (RestPose, Vec<(f64, f64)>) {
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut joints = Vec::new();
    let mut weights = Vec::new();
    let mut params = Vec::new();
    for i in 0..RINGS {
        let y = 2.0 * i as f64 / (RINGS - 1) as f64;
        for j in 0..SEGMENTS {
            let theta = std::f64::consts::TAU * j as f64 / SEGMENTS as f64;
            positions.push(DVec3::new(RADIUS * theta.cos(), y, RADIUS * theta.sin()).as_vec3());
            normals.push(DVec3::new(theta.cos(), 0.0, theta.sin()).as_vec3());
            let w = smoothstep(0.6, 1.4, y);
            joints.extend([0u16, 1]);
            weights.extend([1.0 - w, w]);
            params.push((y, theta));
        }
    }
    let mut indices = Vec::new();
    for i in 0..RINGS - 1 {
        for j in 0..SEGMENTS {
            let (a, b) = ((i * SEGMENTS + j) as u32, (i * SEGMENTS + (j + 1) % SEGMENTS) as u32);
            let (c, d) = (a + SEGMENTS as u32, b + SEGMENTS as u32);
            indices.extend([a, c, b, b, c, d]);
        }
    }
    let mesh = Mesh::new(positions, normals, indices).unwrap();
    let influences = Influences::new(2, joints, weights).unwrap();
    (RestPose::new(mesh, false).with_influences(influences).unwrap(), params)
}

/// Skin matrices: joint 0 fixed at the origin; joint 1 bound at y = 1, posed rotated 60° about z and scaled by
/// `scale` in its own frame.
fn bend(scale: DVec3) -> Vec<DAffine3> {
    let bind = DAffine3::from_translation(DVec3::Y);
    let posed = DAffine3::from_translation(DVec3::Y)
        * DAffine3::from_quat(DQuat::from_rotation_z(60f64.to_radians()))
        * DAffine3::from_scale(scale);
    vec![DAffine3::IDENTITY, posed * bind.inverse()]
}

fn blend(joints: &[DAffine3], y: f64) -> DAffine3 {
    let w = smoothstep(0.6, 1.4, y);
    let mut m = DAffine3::ZERO;
    m.matrix3 = joints[0].matrix3 * (1.0 - w) + joints[1].matrix3 * w;
    m.translation = joints[0].translation * (1.0 - w) + joints[1].translation * w;
    m
}

/// Checks every vertex of the bent cylinder; returns the largest |n · t| over the rigid parts (exact surface
/// tangents) and over the blend (the skinned tangents M·t).
fn check_bent_cylinder(scale: DVec3) -> (f64, f64) {
    let (rest, params) = cylinder();
    let joints = bend(scale);
    let (positions, normals) = deform_vertices_f64(&rest, &joints, &[]);
    let (mut rigid, mut blended) = (0.0f64, 0.0f64);
    for (v, &(y, theta)) in params.iter().enumerate() {
        let n = normals[v];
        assert!((n.length() - 1.0).abs() < 1e-12, "vertex {v}: unit normal");
        let m = blend(&joints, y);
        let rest_p = rest.mesh().positions()[v].as_dvec3();
        assert!(
            (positions[v] - m.transform_point3(rest_p)).length() < 1e-12,
            "vertex {v}: Σ w J p"
        );
        // The rest surface's tangents at (y, θ): along the axis and around it.
        let around = DVec3::new(-theta.sin(), 0.0, theta.cos());
        let (t_axis, t_around) = (m.transform_vector3(DVec3::Y), m.transform_vector3(around));
        let worst = n.dot(t_axis.normalize()).abs().max(n.dot(t_around.normalize()).abs());
        if !(0.6..=1.4).contains(&y) {
            // Rigid: the skinned surface is the cylinder under one affine map; its tangents are exactly M·t.
            rigid = rigid.max(worst);
        } else {
            blended = blended.max(worst);
        }
        // Outward: away from the deformed axis point.
        let axis_point = m.transform_point3(DVec3::new(0.0, rest_p.y, 0.0));
        assert!(
            n.dot(positions[v] - axis_point) > 0.0,
            "vertex {v}: the normal points out"
        );
    }
    // Rigid parts by neighbouring vertices too: the central difference around a ring of the rigid top part.
    let ring = RINGS - 3;
    for j in 0..SEGMENTS {
        let at = |i: usize, j: usize| positions[i * SEGMENTS + j % SEGMENTS];
        let around = at(ring, j + 1) - at(ring, j + SEGMENTS - 1);
        let along = at(ring + 1, j) - at(ring - 1, j);
        let n_fd = along.cross(around).normalize();
        let n = normals[ring * SEGMENTS + j];
        assert!(
            n.dot(n_fd) > 1.0 - 1e-5,
            "segment {j}: the normal matches the neighbours' cross product"
        );
    }
    // In the blend, linear blend skinning's normal ignores how the weights change along the axis (the term
    // ∂w/∂y · (J₁ − J₀) p of the surface's true tangent): measured against the neighbours' cross product for the
    // record, not asserted.
    let mut deviations = Vec::new();
    for ring in 1..RINGS - 1 {
        let y = params[ring * SEGMENTS].0;
        if !(0.6..=1.4).contains(&y) {
            continue;
        }
        for j in 0..SEGMENTS {
            let at = |i: usize, j: usize| positions[i * SEGMENTS + j % SEGMENTS];
            let around = at(ring, j + 1) - at(ring, j + SEGMENTS - 1);
            let along = at(ring + 1, j) - at(ring - 1, j);
            let n_fd = along.cross(around).normalize();
            deviations.push(normals[ring * SEGMENTS + j].angle_between(n_fd));
        }
    }
    deviations.sort_by(f64::total_cmp);
    let folded = deviations.iter().filter(|&&d| d > std::f64::consts::FRAC_PI_2).count();
    println!(
        "blend region, skinned normal against the neighbours' cross product: median {:.2e} rad, 90th percentile \
         {:.2e}, {folded} of {} vertices where the skinned surface folds over (inner side of the bend)",
        deviations[deviations.len() / 2],
        deviations[deviations.len() * 9 / 10],
        deviations.len()
    );
    (rigid, blended)
}

#[test]
fn skinned_normals_of_a_bent_cylinder_are_perpendicular_to_the_skinned_surface() {
    let (rigid, blended) = check_bent_cylinder(DVec3::ONE);
    println!("uniform scale: max |n·t| rigid {rigid:.2e}, blend (skinned tangents) {blended:.2e}");
    assert!(rigid < 1e-6 && blended < 1e-6, "{rigid} {blended}");
}

#[test]
fn skinned_normals_stay_perpendicular_under_non_uniform_joint_scale() {
    let scale = DVec3::new(1.8, 0.6, 1.3);
    let (rigid, blended) = check_bent_cylinder(scale);
    println!("scale {scale}: max |n·t| rigid {rigid:.2e}, blend (skinned tangents) {blended:.2e}");
    assert!(rigid < 1e-6 && blended < 1e-6, "{rigid} {blended}");
    // The test can tell: normals transformed like positions (M·n) are not perpendicular under this scale.
    let joints = bend(scale);
    let m = joints[1].matrix3;
    let (n, t) = (DVec3::new(1.0, 1.0, 0.0), DVec3::new(1.0, -1.0, 0.0));
    let naive = (m * n).normalize().dot((m * t).normalize()).abs();
    let right = (cofactor(m) * n).normalize().dot((m * t).normalize()).abs();
    assert!(naive > 1e-2 && right < 1e-12, "naive {naive}, cofactor {right}");
}

#[test]
fn morph_targets_are_added_before_skinning() {
    let mesh = Mesh::new(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![Vec3::Z; 3], vec![0, 1, 2]).unwrap();
    let target = MorphTarget {
        positions: Some(vec![DVec3::new(0.0, 0.0, 1.0); 3]),
        normals: Some(vec![DVec3::new(1.0, 0.0, 0.0); 3]),
        tangents: None,
    };
    let influences = Influences::new(1, vec![0; 3], vec![1.0; 3]).unwrap();
    let rest = RestPose::new(mesh, false)
        .with_targets(vec![target])
        .unwrap()
        .with_influences(influences)
        .unwrap();
    let joint = DAffine3::from_translation(DVec3::new(5.0, 0.0, 0.0)) * DAffine3::from_scale(DVec3::new(2.0, 1.0, 1.0));
    let (p, n) = deform_vertices_f64(&rest, &[joint], &[0.5]);
    // p = J (p₀ + 0.5 Δp): (0, 0, 0.5) → (5, 0, 0.5); n = cof(J) (z + 0.5 x) normalised.
    assert!((p[0] - DVec3::new(5.0, 0.0, 0.5)).length() < 1e-12);
    assert!((p[1] - DVec3::new(7.0, 0.0, 0.5)).length() < 1e-12);
    let expected = (cofactor(joint.matrix3) * DVec3::new(0.5, 0.0, 1.0)).normalize();
    assert!((n[2] - expected).length() < 1e-12);
}

#[test]
fn invalid_skin_and_morph_data_is_refused() {
    assert!(
        Influences::new(4, vec![0; 4], vec![0.0; 4]).is_err(),
        "all-zero weights"
    );
    assert!(
        Influences::new(4, vec![0; 4], vec![-1.0, 2.0, 0.0, 0.0]).is_err(),
        "negative weight"
    );
    let i = Influences::new(2, vec![0, 1], vec![2.0, 2.0]).unwrap();
    assert_eq!(i.of(0).map(|(_, w)| w).collect::<Vec<_>>(), [0.5, 0.5], "renormalised");
    let mesh = Mesh::new(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![Vec3::Z; 3], vec![0, 1, 2]).unwrap();
    let too_many = vec![MorphTarget::default(); glint_motion::deform::MAX_MORPH_TARGETS + 1];
    assert!(RestPose::new(mesh.clone(), false).with_targets(too_many).is_err());
    let short = MorphTarget {
        positions: Some(vec![DVec3::ZERO; 2]),
        ..MorphTarget::default()
    };
    assert!(RestPose::new(mesh.clone(), false).with_targets(vec![short]).is_err());
    let skinned = RestPose::new(mesh, false)
        .with_influences(Influences::new(1, vec![3; 3], vec![1.0; 3]).unwrap())
        .unwrap();
    let skin = Skin::new(vec![Entity::PLACEHOLDER], Arc::from(vec![DAffine3::IDENTITY])).unwrap();
    assert!(
        Deformable::new(Arc::new(skinned), Some(skin), None).is_err(),
        "joint 3 of 1"
    );
    assert!(
        Skin::new(vec![Entity::PLACEHOLDER], Arc::from(vec![])).is_err(),
        "IBM count"
    );
}

/// An app with a skinned triangle whose one joint is a child of `root`, at `offset`.
fn skinned_app(offset: DVec3) -> (App, Entity, Entity, Entity) {
    let mut app = App::new();
    app.add_plugins((glint_scene::ScenePlugin, MotionPlugin));
    app.insert_resource(SceneTime::new(TimeStep::Manual));
    let mesh = Mesh::new(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![Vec3::Z; 3], vec![0, 1, 2]).unwrap();
    let rest = RestPose::new(mesh.clone(), false)
        .with_influences(Influences::new(1, vec![0; 3], vec![1.0; 3]).unwrap())
        .unwrap();
    let handle = app.world_mut().resource_mut::<Meshes>().add(mesh);
    let root = app.world_mut().spawn(Transform::from_translation(offset)).id();
    let joint = app
        .world_mut()
        .spawn((Transform::from_translation(DVec3::new(0.0, 1.0, 0.0)), ChildOf(root)))
        .id();
    let ibm: Arc<[DAffine3]> = Arc::from(vec![DAffine3::from_translation(DVec3::new(0.0, -1.0, 0.0))]);
    let skin = Skin::new(vec![joint], ibm).unwrap();
    let deformable = Deformable::new(Arc::new(rest), Some(skin), None).unwrap();
    let drawn = app
        .world_mut()
        .spawn((handle, deformable, Transform::IDENTITY, ChildOf(root)))
        .id();
    // A camera that goes with the character.
    let camera = glint_scene::Camera::perspective(0.8, 0.1, 100.0, 64, 64).unwrap();
    let eye = Transform::looking_at(DVec3::new(0.0, 1.0, 5.0), DVec3::Y, DVec3::Y).unwrap();
    app.world_mut().spawn((camera, eye, ChildOf(root)));
    (app, root, joint, drawn)
}

#[test]
fn a_pose_that_did_not_change_draws_no_new_mesh() {
    let (mut app, root, joint, drawn) = skinned_app(DVec3::ZERO);
    app.update();
    let first = *app.world().get::<MeshHandle>(drawn).unwrap();
    app.update();
    assert_eq!(
        *app.world().get::<MeshHandle>(drawn).unwrap(),
        first,
        "static: no new mesh"
    );
    // Moving the whole character moves mesh and joint together: the skin matrices stay, nothing is drawn anew.
    app.world_mut().get_mut::<Transform>(root).unwrap().translation = DVec3::new(3.0, 0.0, 0.0);
    app.update();
    assert_eq!(
        *app.world().get::<MeshHandle>(drawn).unwrap(),
        first,
        "moved rigidly: same mesh"
    );
    app.world_mut().get_mut::<Transform>(joint).unwrap().rotation = DQuat::from_rotation_z(0.5);
    app.update();
    let posed = *app.world().get::<MeshHandle>(drawn).unwrap();
    assert_ne!(posed, first, "a joint turned: a new mesh");
    // The new mesh is seen by the eye-space systems in the same frame (Deform runs before EyeSpace, and its
    // commands are applied in between): the drawable's view is among those the renderer re-uploads.
    let mut cameras = app.world_mut().query::<&glint_motion::ModelViews>();
    let views = cameras.single(app.world()).unwrap();
    let changed: Vec<Entity> = views.changed().iter().map(|&i| views.views()[i].entity).collect();
    assert_eq!(changed, [drawn], "only the re-deformed drawable changed this frame");
    let generation = views.generation();
    app.update();
    let mut cameras = app.world_mut().query::<&glint_motion::ModelViews>();
    let views = cameras.single(app.world()).unwrap();
    // An update that changes nothing keeps the generation (and the last change list, for a renderer that skipped
    // an update): a renderer that drew the last generation uploads nothing.
    assert_eq!(views.generation(), generation, "the pose held: nothing to re-upload");
    app.update();
    app.update();
    let meshes = app.world().resource::<Meshes>();
    assert_eq!(meshes.len(), 1, "the rest mesh and the first pose were released");
    let p = meshes.get(posed).unwrap().positions()[1];
    // J = G_mesh⁻¹ · G_joint · IBM = T(y) · R(0.5) · T(−y): the vertex turns about the joint at (0, 1, 0).
    let expected = DQuat::from_rotation_z(0.5) * (DVec3::X - DVec3::Y) + DVec3::Y;
    assert!((p.as_dvec3() - expected).length() < 1e-6, "{p}");
}

#[test]
fn skin_matrices_ten_million_units_from_the_origin_match_those_at_the_origin() {
    let pose = |offset: DVec3| {
        let (mut app, _, joint, drawn) = skinned_app(offset);
        app.world_mut().get_mut::<Transform>(joint).unwrap().rotation = DQuat::from_rotation_z(0.3);
        app.update();
        let handle = *app.world().get::<MeshHandle>(drawn).unwrap();
        app.world()
            .resource::<Meshes>()
            .get(handle)
            .unwrap()
            .positions()
            .to_vec()
    };
    let (near, far) = (pose(DVec3::ZERO), pose(DVec3::new(1e7, -1e7, 1e7)));
    for (a, b) in near.iter().zip(&far) {
        assert!((*a - *b).length() < 1e-6, "{a} vs {b}");
    }
    let _ = MorphWeights::default();
}
