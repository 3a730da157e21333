use super::*;
use crate::{Camera, Light, ShadingMode, Transform};

#[test]
fn default_scene_has_one_object_per_mode_and_two_lights() {
    let scene = SceneFile::default_scene();
    let mut world = World::new();
    let spawned = scene.spawn(&mut world).unwrap();
    assert_eq!(spawned.cameras.len(), 1);
    let mut modes: Vec<ShadingMode> = world.query::<&ShadingMode>().iter(&world).copied().collect();
    modes.sort_by_key(|m| m.name());
    assert_eq!(modes, vec![ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong]);
    let lights: Vec<Light> = world.query::<&Light>().iter(&world).copied().collect();
    assert_eq!(lights.len(), 2);
    assert!(
        lights
            .iter()
            .any(|l| !l.is_directional() && l.attenuation().linear > 0.0)
    );
    assert!(lights.iter().any(Light::is_directional));
    let camera = world.get::<Camera>(spawned.cameras[0]).unwrap();
    assert_eq!((camera.width(), camera.height()), (768, 320));
}

#[test]
fn children_are_spawned_under_their_parent() {
    let text = r#"Scene(nodes: [
        (camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0)),
        (transform: (translation: (1.0, 0.0, 0.0)), mesh: Cube, children: [
            (light: (position: (0.0, 1.0, 0.0, 1.0)), transform: (scale: (2.0, 2.0, 2.0))),
        ]),
    ])"#;
    let scene = SceneFile::parse(text, Path::new("inline.ron")).unwrap();
    let mut world = World::new();
    let spawned = scene.spawn(&mut world).unwrap();
    let light = spawned.entities[2];
    assert_eq!(
        world.get::<ChildOf>(light).map(|c| c.parent()),
        Some(spawned.entities[1])
    );
    assert_eq!(world.get::<Transform>(light).unwrap().scale, glam::DVec3::splat(2.0));
}

fn parse_error(text: &str) -> (usize, String) {
    match SceneFile::parse(text, Path::new("bad.ron")) {
        Err(SceneError::Parse {
            line, message, path, ..
        }) => {
            assert_eq!(path, Path::new("bad.ron"));
            (line, message)
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn unknown_field_is_reported_with_its_line_and_name() {
    let (line, message) = parse_error("Scene(\n  nodes: [\n    (shinyness: 3.0),\n  ],\n)");
    assert_eq!(line, 3);
    assert!(message.contains("shinyness"), "{message}");
}

#[test]
fn out_of_range_value_is_reported_with_its_line_and_field() {
    let text = "Scene(nodes: [\n (camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0)),\n (mesh: Cube, material: (ambient: (0.1,0.1,0.1,1.0), diffuse: (0.5,0.5,0.5,1.0), shininess: -4.0)),\n])";
    let (line, message) = parse_error(text);
    assert_eq!(line, 3);
    assert!(message.contains("shininess"), "{message}");
}

#[test]
fn degenerate_camera_and_bad_light_are_rejected() {
    let (_, m) = parse_error("Scene(nodes: [(camera: (fov_y_degrees: 45.0, near: 1.0, far: 1.0))])");
    assert!(m.contains("near"), "{m}");
    let (_, m) = parse_error(
        "Scene(nodes: [(camera: (fov_y_degrees: 45.0, near: 0.1, far: 9.0)), (light: (position: (0.0, 0.0, 0.0, 0.5)))])",
    );
    assert!(m.contains("w = 0.5"), "{m}");
    let (_, m) = parse_error("Scene(nodes: [(transform: (translation: (0.0, NaN, 0.0)))])");
    assert!(m.contains("translation"), "{m}");
}

#[test]
fn a_scene_without_camera_is_rejected() {
    assert!(matches!(
        SceneFile::parse("Scene(nodes: [(mesh: Cube)])", Path::new("x.ron")),
        Err(SceneError::NoCamera { .. })
    ));
}

#[test]
fn a_missing_gltf_mesh_names_the_node_and_spawns_nothing() {
    let text = r#"Scene(nodes: [(camera: (fov_y_degrees: 45.0, near: 0.1, far: 9.0)), (name: "teapot", mesh: Gltf(path: "missing.glb"))])"#;
    let scene = SceneFile::parse(text, Path::new("/nonexistent/scene.ron")).unwrap();
    let mut world = World::new();
    let err = scene.spawn(&mut world).unwrap_err().to_string();
    assert!(err.contains("teapot") && err.contains("missing.glb"), "{err}");
    assert_eq!(world.query::<&Transform>().iter(&world).count(), 0);
    assert!(world.get_resource::<Meshes>().is_none());
}

#[test]
fn material_emission_is_read_and_checked() {
    let text = "Scene(nodes: [(camera: (fov_y_degrees: 45.0, near: 0.1, far: 9.0)), (mesh: Cube, material: (ambient: (0.1, 0.1, 0.1, 1.0), diffuse: (0.5, 0.5, 0.5, 1.0), emission: (0.2, 0.1, 0.0, 1.0)))])";
    let scene = SceneFile::parse(text, Path::new("glow.ron")).unwrap();
    let mut world = World::new();
    scene.spawn(&mut world).unwrap();
    let emission: Vec<glam::DVec4> = world
        .query::<&crate::Material>()
        .iter(&world)
        .map(|m| m.emission())
        .collect();
    assert_eq!(emission, vec![glam::DVec4::new(0.2, 0.1, 0.0, 1.0)]);
    let (_, message) = parse_error(&text.replace("(0.2, 0.1, 0.0, 1.0)", "(-1.0, 0.0, 0.0, 1.0)"));
    assert!(message.contains("emission"), "{message}");
}

#[test]
fn textures_alpha_modes_and_light_ranges_are_read() {
    let text = r#"Scene(nodes: [
        (camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0)),
        (mesh: Plane(size: 1.0, subdivisions: 1),
         material: (ambient: (1.0, 1.0, 1.0, 1.0), diffuse: (1.0, 1.0, 1.0, 1.0), alpha_mode: Mask(cutoff: 0.25)),
         texture: (image: Checkerboard(size: 8, squares: 2, a: (255, 0, 0, 255), b: (0, 0, 0, 0)), mag_filter: Nearest,
                   wrap_v: ClampToEdge, mipmap_filter: None)),
        (mesh: Cube, texture: (image: Checkerboard(size: 8, squares: 2, a: (255, 0, 0, 255), b: (0, 0, 0, 0)))),
        (light: (position: (0.0, 1.0, 0.0, 1.0), range: 5.0)),
    ])"#;
    let scene = SceneFile::parse(text, Path::new("inline.ron")).unwrap();
    let mut world = World::new();
    let spawned = scene.spawn(&mut world).unwrap();
    let plane = spawned.entities[1];
    let binding = *world.get::<crate::BaseColourTexture>(plane).unwrap();
    assert_eq!(binding.sampler.mag_filter, crate::Filter::Nearest);
    assert_eq!(binding.sampler.min_filter, crate::Filter::Linear);
    assert_eq!(binding.sampler.mipmap_filter, None);
    assert_eq!(binding.sampler.wrap_v, crate::Wrap::ClampToEdge);
    assert_eq!(binding.sampler.wrap_u, crate::Wrap::Repeat);
    let cube = world.get::<crate::BaseColourTexture>(spawned.entities[2]).unwrap();
    assert_eq!(cube.texture, binding.texture, "one image, stored once");
    assert_eq!(world.resource::<crate::Textures>().len(), 1);
    assert_eq!(
        world.get::<crate::Material>(plane).unwrap().alpha_mode(),
        crate::AlphaMode::Mask { cutoff: 0.25 }
    );
    assert_eq!(world.get::<Light>(spawned.entities[3]).unwrap().range(), Some(5.0));
}

#[test]
fn a_texture_file_without_a_reader_or_a_bad_range_names_the_node() {
    let text = r#"Scene(nodes: [
        (camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0)),
        (name: "wall", mesh: Cube, texture: (image: File(path: "brick.png"))),
    ])"#;
    let scene = SceneFile::parse(text, Path::new("dir/inline.ron")).unwrap();
    let error = scene.spawn(&mut World::new()).unwrap_err().to_string();
    assert!(
        error.contains("nodes[1] (\"wall\")") && error.contains("brick.png"),
        "{error}"
    );
    let bad = r#"Scene(nodes: [
        (camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0)),
        (light: (position: (0.0, 1.0, 0.0, 1.0), range: -1.0)),
    ])"#;
    let error = SceneFile::parse(bad, Path::new("bad.ron")).unwrap_err().to_string();
    assert!(error.contains("bad.ron:3:") && error.contains("range"), "{error}");
}

/// A scene whose one camera sits under `depth` levels of nested nodes.
fn nested(depth: usize) -> String {
    let mut text = "(camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0))".to_string();
    for _ in 1..depth {
        text = format!("(children: [{text}])");
    }
    format!("Scene(nodes: [{text}])")
}

#[test]
fn nodes_nested_to_the_limit_parse_and_deeper_ones_are_refused_in_glints_words() {
    let at_limit = SceneFile::parse(&nested(budget::MAX_NODE_DEPTH), Path::new("deep.ron"));
    assert!(at_limit.is_ok(), "{:?}", at_limit.err());
    let mut world = World::new();
    assert!(at_limit.unwrap().spawn(&mut world).is_ok());
    // Just past the limit (the tree check) and far past it (RON's own recursion limit, reached while parsing).
    for depth in [budget::MAX_NODE_DEPTH + 1, 5_000] {
        let error = SceneFile::parse(&nested(depth), Path::new("deep.ron"))
            .unwrap_err()
            .to_string();
        println!("{depth}: {error}");
        assert!(error.starts_with("deep.ron: "), "{error}");
        assert!(error.contains("nest more than 64 levels deep"), "{error}");
        assert!(
            !error.contains("serde_stacker") && !error.contains("recursion_limit"),
            "{error}"
        );
    }
}

#[test]
fn more_nodes_than_the_limit_are_refused_with_the_count_and_the_limit() {
    let light = "(light: (position: (0.0, 1.0, 0.0, 1.0))),";
    let text = format!(
        "Scene(nodes: [(camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0)), {}])",
        light.repeat(budget::MAX_NODES)
    );
    let error = SceneFile::parse(&text, Path::new("many.ron")).unwrap_err().to_string();
    let count = (budget::MAX_NODES + 1).to_string();
    assert!(
        error.contains(&count) && error.contains(&budget::MAX_NODES.to_string()),
        "{error}"
    );
}

#[test]
fn primitives_over_the_vertex_budget_are_refused_before_any_is_built() {
    // Three distinct 4096×4096 spheres: 50.4 million vertices (one alone, 16.8 million, is within the budget).
    let spheres = (0..3)
        .map(|k| format!("(mesh: Sphere(sectors: 4096, stacks: {})),", 4094 + k))
        .collect::<String>();
    let text = format!("Scene(nodes: [(camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0)), {spheres}])");
    let scene = SceneFile::parse(&text, Path::new("big.ron")).unwrap();
    let mut world = World::new();
    let started = std::time::Instant::now();
    let error = scene.spawn(&mut world).unwrap_err().to_string();
    println!("{error} ({:?})", started.elapsed());
    assert!(
        error.contains("vertices") && error.contains(&budget::MAX_SCENE_VERTICES.to_string()),
        "{error}"
    );
    let meshes = world.get_resource::<crate::Meshes>();
    assert!(meshes.is_none_or(crate::Meshes::is_empty), "nothing was spawned");
}

#[test]
fn a_primitives_vertex_count_is_known_before_it_is_built() {
    let descs = [
        MeshDesc::Sphere { sectors: 7, stacks: 5 },
        MeshDesc::Torus {
            major: 1.0,
            minor: 0.3,
            major_segments: 9,
            minor_segments: 4,
        },
        MeshDesc::Cube,
        MeshDesc::Plane {
            size: 2.0,
            subdivisions: 3,
        },
    ];
    let scene = SceneFile::default_scene();
    for desc in descs {
        let built = scene.make_mesh(&desc, None).unwrap();
        assert_eq!(desc.vertex_count(), Some(built.positions().len() as u64), "{desc:?}");
    }
}

#[test]
fn a_file_over_the_size_cap_is_refused_before_it_is_read() {
    let error = budget::check_file_size(Path::new("huge.ron"), budget::MAX_SCENE_FILE_BYTES + 1)
        .unwrap_err()
        .to_string();
    assert!(error.contains(&budget::MAX_SCENE_FILE_BYTES.to_string()), "{error}");
}

#[test]
fn camera_detail_parses_round_trips_and_marks_the_analytic_primitives() {
    let text = r#"Scene(nodes: [
        (camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0, detail: MaxError(0.0039))),
        (mesh: Sphere(sectors: 16, stacks: 8)),
        (mesh: Torus(major: 1.0, minor: 0.3, major_segments: 24, minor_segments: 12)),
        (mesh: Plane(size: 2.0, subdivisions: 4)),
        (mesh: Cube),
    ])"#;
    let scene = SceneFile::parse(text, Path::new("detail.ron")).unwrap();
    let mut world = World::new();
    let spawned = scene.spawn(&mut world).unwrap();
    let camera = world.get::<Camera>(spawned.cameras[0]).unwrap();
    assert_eq!(camera.detail(), crate::Detail::MaxError(0.0039));
    let primitives: Vec<crate::AnalyticPrimitive> = world
        .query::<&crate::AnalyticPrimitive>()
        .iter(&world)
        .copied()
        .collect();
    assert_eq!(primitives.len(), 3, "sphere, torus and plane; not the cube");
    let torus = crate::AnalyticPrimitive::torus(1.0, 0.3, 24, 12).unwrap();
    assert!(primitives.contains(&torus));
    let written = scene.to_ron().unwrap();
    assert!(written.contains("detail: MaxError(0.0039)"), "{written}");
    let read_back = SceneFile::parse(&written, Path::new("detail.ron")).unwrap();
    assert_eq!(read_back.desc(), scene.desc());
    let fixed = SceneFile::parse(&text.replace(", detail: MaxError(0.0039)", ""), Path::new("f.ron")).unwrap();
    assert_ne!(fixed.desc(), scene.desc(), "the detail setting is part of the camera");
    assert!(
        !fixed.to_ron().unwrap().contains("detail"),
        "Fixed, the default, is left out"
    );
}

#[test]
fn a_bad_detail_bound_is_refused_with_its_line() {
    for bad in ["0.0", "-0.01", "NaN", "inf"] {
        let text = format!(
            "Scene(nodes: [\n (mesh: Cube),\n (camera: (fov_y_degrees: 45.0, near: 0.1, far: 10.0, detail: MaxError({bad}))),\n])"
        );
        let (line, message) = parse_error(&text);
        assert_eq!(line, 3, "{bad}: {message}");
        assert!(
            message.contains("MaxError") && message.contains("finite and > 0"),
            "{bad}: {message}"
        );
    }
}
