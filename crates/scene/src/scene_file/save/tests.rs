use std::path::Path;

use glam::{DQuat, DVec3};
use proptest::prelude::*;

use super::strategies;
use super::*;
use crate::scene_file::desc::{CameraDesc, NodeDesc, TransformDesc};
use crate::scene_file::rotation;
use crate::{Camera, Transform};

/// Asserts that `a` and `b` are the same scene bit for bit: equal, and with equal `Debug` text (which tells 0
/// from −0 and prints every number exactly).
fn assert_same(a: &SceneFile, b: &SceneFile) {
    assert_eq!(a.desc(), b.desc());
    assert_eq!(format!("{:?}", a.desc()), format!("{:?}", b.desc()));
}

/// Writes `scene`, parses the text and checks that it is the same scene, and that writing it again gives the same
/// text; returns the text.
fn round_trip(scene: &SceneFile) -> String {
    let text = scene.to_ron().unwrap_or_else(|e| panic!("{e}"));
    let read = SceneFile::parse(&text, scene.path()).unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_same(&read, scene);
    assert_eq!(read.to_ron().unwrap(), text, "writing is deterministic");
    text
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn any_scene_survives_to_ron_and_parse_unchanged(scene in strategies::scene()) {
        round_trip(&scene);
    }

    #[test]
    fn ron_writes_every_f64_so_that_it_reads_back_exactly(bits in any::<u64>()) {
        let value = f64::from_bits(bits);
        prop_assume!(!value.is_nan());
        let options = ron::Options::default();
        let text = options.to_string_pretty(&value, ron::ser::PrettyConfig::new()).unwrap();
        let read: f64 = options.from_str(&text).unwrap();
        prop_assert_eq!(read.to_bits(), bits, "{}", text);
    }

    #[test]
    fn any_unit_rotation_is_written_in_a_form_that_reads_back_exactly(
        q in (-1.0..=1.0f64, -1.0..=1.0f64, -1.0..=1.0f64, -1.0..=1.0f64)
    ) {
        let q = DQuat::from_xyzw(q.0, q.1, q.2, q.3);
        prop_assume!(q.length_squared() > 1e-6);
        let q = q.normalize();
        let written = rotation::RawRotation::exact(q).unwrap().unwrap();
        prop_assert_eq!(written.to_quat().unwrap().to_array().map(f64::to_bits), q.to_array().map(f64::to_bits));
    }
}

#[test]
fn ron_writes_the_edge_cases_of_f64_so_that_they_read_back_exactly() {
    let options = ron::Options::default();
    let edges = [
        0.0,
        -0.0,
        f64::MIN_POSITIVE,
        f64::from_bits(1),
        -f64::from_bits(1),
        f64::MIN_POSITIVE.next_down(),
        f64::MAX,
        f64::MIN,
        f64::EPSILON,
        0.1 + 0.2,
        1.0 / 3.0,
        2f64.powi(53) + 2.0,
        1e21,
        1e-7,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    for value in edges {
        let text = options.to_string(&value).unwrap();
        let read: f64 = options.from_str(&text).unwrap();
        assert_eq!(read.to_bits(), value.to_bits(), "{value:?} written as {text}");
    }
}

fn shipped_scenes() -> Vec<PathBuf> {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes");
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|e| e == "ron"))
        .collect();
    scenes.sort();
    scenes
}

#[test]
fn the_shipped_scenes_survive_load_save_load_unchanged() {
    let scenes = shipped_scenes();
    assert!(scenes.len() >= 2, "{scenes:?}");
    let folder = tempfile::tempdir().unwrap();
    for path in scenes {
        let scene = SceneFile::load(&path).unwrap();
        let text = round_trip(&scene);
        assert!(text.starts_with("Scene(\n"), "{text}");
        let saved = folder.path().join(path.file_name().unwrap());
        scene.save(&saved).unwrap();
        assert_same(&SceneFile::load(&saved).unwrap(), &scene);
        assert_eq!(std::fs::read_to_string(&saved).unwrap(), text);
    }
}

#[test]
fn rotations_are_written_as_axis_and_degrees_where_those_read_back_exactly() {
    let text = round_trip(&SceneFile::default_scene());
    // The torus's and the cube's rotations, as the file gives them (the cube's as +X and 35°, the same bits).
    assert!(
        text.contains("axis: (1.0, 0.0, 0.0),\n                    degrees: 60.0,"),
        "{text}"
    );
    assert!(text.contains("degrees: 35.0"), "{text}");
    assert!(text.contains("fov_y_degrees: 32.0"), "{text}");
    // The camera's look-at rotation has no short axis and angle: it is written as its quaternion.
    assert!(text.contains("rotation: Quaternion("), "{text}");
    assert!(!text.contains("look_at") && !text.contains("Some("), "{text}");
}

fn scene_with(node: NodeDesc) -> SceneFile {
    let mut scene = SceneFile::default_scene();
    scene.desc_mut().nodes.push(node);
    scene
}

fn node(transform: Transform) -> NodeDesc {
    let mut node = SceneFile::default_scene().desc().nodes[1].clone();
    node.transform = TransformDesc(transform);
    node
}

#[test]
fn quaternions_read_as_written_when_unit_and_normalised_when_not() {
    let camera = "(camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0))";
    let read = |rotation: &str| {
        let text = format!("Scene(nodes: [{camera}, (transform: (rotation: {rotation}))])");
        SceneFile::parse(&text, Path::new("q.ron")).map(|s| s.desc().nodes[1].transform.0.rotation)
    };
    let half = std::f64::consts::FRAC_1_SQRT_2;
    let exact = read(&format!("Quaternion(0.0, {half:?}, 0.0, {half:?})")).unwrap();
    assert_eq!(exact.to_array(), [0.0, half, 0.0, half]);
    let scaled = read("Quaternion(0, 2, 0, 2)").unwrap();
    assert!(
        (scaled.length() - 1.0).abs() < 1e-15 && scaled.y == scaled.w,
        "{scaled}"
    );
    for bad in [
        "Quaternion(0.0, 0.0, 0.0, 0.0)",
        "Quaternion(0.0, 0.0, 1.0)",
        "Quaternion(1.0, inf, 0.0, 0.0)",
    ] {
        let error = read(bad).unwrap_err().to_string();
        assert!(error.starts_with("q.ron:1:"), "{bad}: {error}");
    }
    let error = read("(axis: (0.0, 1.0, 0.0), degree: 30.0)").unwrap_err().to_string();
    assert!(error.contains("degree"), "{error}");
    let text = format!(
        "Scene(nodes: [{camera}, (transform: (rotation: Quaternion(0, 0, 0, 1), look_at: (target: (1, 0, 0))))])"
    );
    let error = SceneFile::parse(&text, Path::new("q.ron")).unwrap_err().to_string();
    assert!(error.contains("not both"), "{error}");
}

#[test]
fn an_axis_of_any_finite_length_gives_a_unit_rotation() {
    // Squared lengths that overflow or underflow once gave a zero axis and a rotation that was not unit.
    for axis in ["(0.0, 0.0, 1e300)", "(1e-170, 0.0, 1e-170)", "(5e-324, 0.0, 0.0)"] {
        let text = format!(
            "Scene(nodes: [(camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0), \
             transform: (rotation: (axis: {axis}, degrees: 90.0)))])"
        );
        let scene = SceneFile::parse(&text, Path::new("axis.ron")).unwrap();
        let rotation = scene.desc().nodes[0].transform.0.rotation;
        assert!((rotation.length() - 1.0).abs() < 1e-15, "{axis}: {rotation}");
        assert!(
            (rotation.w - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15,
            "{axis}: {rotation}"
        );
        round_trip(&scene);
    }
}

#[test]
fn values_with_no_exact_form_are_refused_naming_the_field() {
    // A field of view in radians that no degree value converts to.
    let fov = std::iter::successors(Some(0.7f64), |f| Some(f.next_up()))
        .find(|&f| rotation::exact_degrees(f).is_none())
        .unwrap();
    let mut viewer = node(Transform::IDENTITY);
    viewer.camera = Some(CameraDesc(Camera::perspective(fov, 0.1, 10.0, 1, 1).unwrap()));
    let error = scene_with(viewer.clone()).to_ron().unwrap_err().to_string();
    assert!(
        error.contains("field of view") && error.contains("default.ron"),
        "{error}"
    );
    viewer.camera = Some(CameraDesc(Camera::orthographic(1.0, 1.0, 0.1, 10.0, 1, 1).unwrap()));
    let error = scene_with(viewer).to_ron().unwrap_err().to_string();
    assert!(error.contains("orthographic"), "{error}");
    let skewed = node_with_rotation(DQuat::from_xyzw(0.0, 0.0, 0.0, 2.0));
    let error = scene_with(skewed).to_ron().unwrap_err().to_string();
    assert!(
        error.contains("transform.rotation") && error.contains("unit"),
        "{error}"
    );
    let nan = node(Transform::from_xyz(f64::NAN, 0.0, 0.0));
    let error = scene_with(nan).to_ron().unwrap_err().to_string();
    assert!(
        error.contains("cannot be written") && error.contains("translation"),
        "{error}"
    );
    let mut no_camera = SceneFile::default_scene();
    no_camera.desc_mut().nodes.retain(|n| n.camera.is_none());
    assert!(matches!(no_camera.to_ron(), Err(SceneError::NoCamera { .. })));
}

fn node_with_rotation(rotation: DQuat) -> NodeDesc {
    node(Transform::IDENTITY.with_rotation(rotation))
}

#[test]
fn programmatic_values_round_trip_too() {
    // Rotations made in code, a mirrored scale and a −0 translation: each is written exactly.
    let mut scene = SceneFile::default_scene();
    let rotations = [
        DQuat::from_rotation_z(0.1) * DQuat::from_rotation_x(2.0),
        DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), -7.0),
        DQuat::from_xyzw(-0.0, 0.0, 0.0, 1.0),
        DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0),
    ];
    for r in rotations {
        let t = Transform::from_xyz(-0.0, 1e-300, 1e300)
            .with_rotation(r)
            .with_scale(DVec3::new(-1.0, 0.0, 5e-324));
        scene.desc_mut().nodes.push(node(t));
    }
    round_trip(&scene);
}

#[test]
fn nodes_nested_to_the_depth_limit_are_written() {
    let mut scene = SceneFile::default_scene();
    let mut deepest = node(Transform::from_xyz(0.0, 1.0, 0.0));
    for _ in 1..budget::MAX_NODE_DEPTH {
        let mut parent = node(Transform::IDENTITY);
        parent.children.push(deepest);
        deepest = parent;
    }
    scene.desc_mut().nodes = vec![deepest];
    scene.desc_mut().nodes[0].camera = SceneFile::default_scene().desc().nodes[0].camera;
    round_trip(&scene);
}

#[test]
fn save_replaces_a_file_whole_and_a_failure_leaves_it_untouched() {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("scene.ron");
    std::fs::write(&path, "old contents").unwrap();
    let scene = SceneFile::default_scene();
    scene.save(&path).unwrap();
    assert_same(&SceneFile::load(&path).unwrap(), &scene);
    let listing = |dir: &Path| {
        let mut names: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        names.sort();
        names
    };
    assert_eq!(listing(folder.path()), ["scene.ron"], "no temporary file is left");

    // A scene that cannot be written leaves the file as it was, and names the path it was to go to.
    let before = std::fs::read(&path).unwrap();
    let mut broken = scene.clone();
    broken.desc_mut().nodes.retain(|n| n.camera.is_none());
    let error = broken.save(&path).unwrap_err().to_string();
    assert!(error.contains(&path.display().to_string()), "{error}");
    assert_eq!(std::fs::read(&path).unwrap(), before);

    // So does a folder that is not there, or a path that is a folder.
    let missing = folder.path().join("missing").join("scene.ron");
    let error = scene.save(&missing).unwrap_err();
    assert!(matches!(error, SceneError::Write { .. }), "{error}");
    assert!(error.to_string().contains(&missing.display().to_string()), "{error}");
    std::fs::create_dir(folder.path().join("dir.ron")).unwrap();
    let error = scene.save(folder.path().join("dir.ron")).unwrap_err();
    assert!(matches!(error, SceneError::Write { .. }), "{error}");
    assert_eq!(
        listing(folder.path()),
        ["dir.ron", "scene.ron"],
        "no temporary file is left"
    );
}

#[cfg(unix)]
#[test]
fn save_keeps_the_permissions_of_the_file_it_replaces() {
    use std::os::unix::fs::PermissionsExt;
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("scene.ron");
    std::fs::write(&path, "old").unwrap();
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o640)).unwrap();
    SceneFile::default_scene().save(&path).unwrap();
    assert_eq!(std::fs::metadata(&path).unwrap().permissions().mode() & 0o777, 0o640);
}
