//! Every sample model in ../shared/gltf-samples loads and spawns; the entities, meshes, cameras, lights and
//! animated nodes spawned match what the file's JSON says, counted here straight from the JSON.

mod support;

use std::collections::BTreeSet;

use bevy_ecs::world::World;
use glint_gltf::{GltfScene, SpawnOptions, WarningKind};
use glint_scene::{Camera, Light, MeshHandle, Meshes};
use gltf::json::Value;

/// What a scene of a file should spawn, counted from its JSON.
#[derive(Debug, PartialEq, Eq, Default)]
struct Expected {
    nodes: usize,
    drawables: usize,
    meshes: usize,
    cameras: usize,
    lights: usize,
    animated: usize,
}

fn count(json: &Value, scene: usize) -> Expected {
    let nodes = json["nodes"].as_array().cloned().unwrap_or_default();
    let mut order = Vec::new();
    let mut stack: Vec<usize> = json["scenes"][scene]["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_u64().unwrap() as usize)
        .collect();
    while let Some(n) = stack.pop() {
        order.push(n);
        for c in nodes[n]["children"].as_array().into_iter().flatten() {
            stack.push(c.as_u64().unwrap() as usize);
        }
    }
    let triangles = |mesh: usize| {
        json["meshes"][mesh]["primitives"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|p| matches!(p["mode"].as_u64().unwrap_or(4), 4..=6))
            .count()
    };
    let mut e = Expected {
        nodes: order.len(),
        ..Expected::default()
    };
    let mut meshes = BTreeSet::new();
    for &n in &order {
        if let Some(m) = nodes[n]["mesh"].as_u64() {
            e.drawables += triangles(m as usize);
            meshes.insert(m as usize);
        }
        e.cameras += usize::from(nodes[n].get("camera").is_some());
        e.lights += usize::from(nodes[n].pointer("/extensions/KHR_lights_punctual").is_some());
    }
    e.meshes = meshes.iter().map(|&m| triangles(m)).sum();
    let animated: BTreeSet<u64> = json["animations"]
        .as_array()
        .into_iter()
        .flatten()
        .flat_map(|a| a["channels"].as_array().unwrap().iter())
        .filter_map(|c| c["target"]["node"].as_u64())
        .filter(|n| order.contains(&(*n as usize)))
        .collect();
    e.animated = animated.len();
    e
}

#[test]
fn every_sample_spawns_the_nodes_meshes_cameras_lights_and_animations_its_file_declares() {
    let Some(dir) = support::samples() else { return };
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    names.sort();
    let mut tested = 0;
    for name in names {
        let name = name.to_string_lossy().to_string();
        let file = dir.join(&name).join(format!("{name}.gltf"));
        if !file.exists() {
            continue;
        }
        let json: Value = gltf::json::deserialize::from_slice(&std::fs::read(&file).unwrap()).unwrap();
        let scene = GltfScene::load(&file).unwrap_or_else(|e| panic!("{e}"));
        for w in scene.warnings() {
            println!("{name}: warning: {w}");
        }
        let scenes = json["scenes"].as_array().map_or(0, Vec::len);
        let default = json["scene"].as_u64().unwrap_or(0) as usize;
        assert_eq!(scene.default_scene(), Some(default), "{name}");
        for s in 0..scenes {
            let mut world = World::new();
            let options = SpawnOptions {
                scene: Some(s),
                ..SpawnOptions::default()
            };
            let spawned = scene.spawn_with(&mut world, &options).unwrap();
            let got = Expected {
                nodes: spawned.nodes.len(),
                drawables: spawned.drawables.len(),
                meshes: world.resource::<Meshes>().len(),
                cameras: spawned.cameras.len(),
                lights: spawned.lights.len(),
                animated: spawned.animated.len(),
            };
            assert_eq!(got, count(&json, s), "{name} scene {s}");
            // And the world holds what the record says.
            assert_eq!(
                world.query::<&MeshHandle>().iter(&world).count(),
                got.drawables,
                "{name}"
            );
            assert_eq!(world.query::<&Camera>().iter(&world).count(), got.cameras, "{name}");
            assert_eq!(world.query::<&Light>().iter(&world).count(), got.lights, "{name}");
            println!("{name} scene {s}: {got:?}");
        }
        tested += 1;
    }
    assert_eq!(tested, 13, "every sample model was tested");
}

#[test]
fn multiple_scenes_spawns_its_default_scene_one_unless_asked() {
    let Some(file) = support::sample("MultipleScenes") else {
        return;
    };
    let scene = GltfScene::load(file).unwrap();
    let mut world = World::new();
    assert_eq!(scene.spawn(&mut world, None).unwrap().scene, 1);
    assert_eq!(scene.spawn(&mut world, Some(0)).unwrap().scene, 0);
}

#[test]
fn points_and_lines_are_skipped_with_a_warning_and_strips_and_fans_become_triangles() {
    let Some(file) = support::sample("MeshPrimitiveModes") else {
        return;
    };
    let scene = GltfScene::load(file).unwrap();
    let unsupported: Vec<_> = scene
        .warnings()
        .iter()
        .filter(|w| w.kind == WarningKind::Unsupported)
        .collect();
    assert_eq!(
        unsupported.len(),
        4,
        "POINTS, LINES, LINE_LOOP, LINE_STRIP: {unsupported:?}"
    );
    let triangles: Vec<usize> = (0..scene.mesh_count())
        .flat_map(|m| scene.mesh_primitives(m).map(|(mesh, _)| mesh.triangle_count()))
        .collect();
    println!("triangles per drawn primitive: {triangles:?}");
    // A list of 18 indices, a strip of 6 and a fan of 8: 18/3, 6 − 2 and 8 − 2 triangles.
    assert_eq!(triangles, vec![6, 4, 6]);
    // Strips alternate their vertex order so that every triangle keeps the winding: all face the same way.
    for m in 0..scene.mesh_count() {
        for (mesh, _) in scene.mesh_primitives(m) {
            let z: Vec<f32> = mesh
                .triangles()
                .map(|t| {
                    let [a, b, c] = t.map(|v| mesh.positions()[v as usize]);
                    (b - a).cross(c - a).z
                })
                .collect();
            assert!(z.iter().all(|&z| z > 0.0), "mesh {m}: {z:?}");
        }
    }
}

#[test]
fn samples_without_normals_get_flat_normals() {
    let Some(dir) = support::samples() else { return };
    for name in ["Triangle", "TriangleWithoutIndices", "MeshPrimitiveModes"] {
        let scene = GltfScene::load(dir.join(name).join(format!("{name}.gltf"))).unwrap();
        for m in 0..scene.mesh_count() {
            for (mesh, _) in scene.mesh_primitives(m) {
                for tri in mesh.triangles() {
                    let [a, b, c] = tri.map(|v| mesh.positions()[v as usize]);
                    let face = (b - a).cross(c - a).normalize();
                    for v in tri {
                        assert!((mesh.normals()[v as usize] - face).length() < 1e-6, "{name}");
                    }
                }
            }
        }
    }
}

#[test]
fn cameras_sample_has_a_perspective_and_an_orthographic_camera_as_the_file_gives_them() {
    let Some(file) = support::sample("Cameras") else { return };
    let scene = GltfScene::load(file).unwrap();
    let cams: Vec<_> = scene
        .cameras()
        .iter()
        .map(|c| c.unwrap().camera(128, 128).unwrap())
        .collect();
    assert_eq!(cams[0].fov_y(), Some(f64::from(0.7f32)));
    assert_eq!((cams[0].near(), cams[0].far()), (f64::from(0.01f32), 100.0));
    assert_eq!(
        cams[1].kind(),
        glint_scene::Projection::Orthographic { xmag: 1.0, ymag: 1.0 }
    );
    assert_eq!(cams[1].viewer(), glint_scene::Viewer::Infinite);
}
