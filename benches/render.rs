//! The renderer at scale on lavapipe (or whatever adapter the CPU preference finds): 1280×720, 1,000 and 10,000
//! objects, 1, 8 and 64 point lights, each shading mode, a static scene and a fully animated one (every object
//! spinning). Criterion times whole frames (update + render + read-back); after each case the CPU breakdown of
//! the renderer's frames (extraction, upload, encoding) and the GPU-and-read-back time are printed as a table,
//! all in one run.
//!
//! `cargo bench --bench render` (add `-- --quick` style filters as criterion allows, e.g. `-- 1000/`).
//! `GLINT_BENCH_TABLE=static` (or `animated`) prints only those rows of the table and skips criterion's cases: the
//! quick before-and-after comparison of a change. `GLINT_BENCH_EXTRA_MODELS=1` registers the two example
//! reflection models first (as the CLI does), so the shaders switch over five models instead of three.

use std::time::{Duration, Instant};

use bevy_app::App;
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::render::FrameStats;
use glint::scene::mesh::primitives;

const WIDTH: u32 = 1280;
const HEIGHT: u32 = 720;

fn scene(objects: usize, lights: usize, mode: ShadingMode, animated: bool) -> (App, bevy_ecs::entity::Entity) {
    let mut app = headless_app();
    app.world_mut()
        .resource_mut::<SceneTime>()
        .set_step(TimeStep::Fixed(1.0 / 60.0));
    let side = (objects as f64).sqrt().ceil();
    let camera = Camera::perspective(0.9, 0.5, 4.0 * side, WIDTH, HEIGHT).unwrap();
    let eye = DVec3::new(0.0, side * 0.8, side * 1.1);
    let cam = app
        .world_mut()
        .spawn((camera, Transform::looking_at(eye, DVec3::ZERO, DVec3::Y).unwrap()))
        .id();
    let mesh = app
        .world_mut()
        .resource_mut::<Meshes>()
        .add(primitives::uv_sphere(16, 8).unwrap());
    let material = Material::new(
        DVec4::splat(0.1),
        DVec4::new(0.7, 0.5, 0.3, 1.0),
        DVec4::splat(0.5),
        30.0,
        SpecularModel::Phong,
    )
    .unwrap();
    for i in 0..objects {
        let (x, z) = ((i as f64 % side) - side / 2.0, (i as f64 / side).floor() - side / 2.0);
        let pose = Transform::from_xyz(x, 0.0, z).with_scale(DVec3::splat(0.4));
        let entity = app.world_mut().spawn((mesh, pose, material, mode)).id();
        if animated {
            app.world_mut()
                .entity_mut(entity)
                .insert(Spin::new(DVec3::new(0.3, 1.0, 0.1), 1.0 + i as f64 * 1e-3).unwrap());
        }
    }
    for k in 0..lights {
        let angle = k as f64 / lights as f64 * std::f64::consts::TAU;
        let light = Light::point()
            .with_colours(
                DVec4::ZERO,
                DVec4::splat(2.0 / lights as f64),
                DVec4::splat(1.0 / lights as f64),
            )
            .unwrap()
            .with_attenuation(Attenuation::new(1.0, 0.05, 0.0).unwrap());
        app.world_mut().spawn((
            light,
            Transform::from_xyz(angle.cos() * side * 0.6, 3.0, angle.sin() * side * 0.6),
        ));
    }
    app.update();
    (app, cam)
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// Median of `frames` timed frames after one warm-up: the frame's wall time and the mean breakdown.
fn table_row(renderer: &mut Renderer, objects: usize, lights: usize, mode: ShadingMode, animated: bool, frames: usize) {
    let (mut app, cam) = scene(objects, lights, mode, animated);
    app.update();
    renderer.render(app.world(), cam).expect("frame renders");
    let (mut walls, mut updates, mut stats) = (Vec::new(), Vec::new(), Vec::<FrameStats>::new());
    for _ in 0..frames {
        let start = Instant::now();
        app.update();
        updates.push(start.elapsed());
        renderer.render(app.world(), cam).expect("frame renders");
        walls.push(start.elapsed());
        stats.push(renderer.last_stats());
    }
    walls.sort();
    updates.sort();
    let n = stats.len() as u32;
    let mean = |f: fn(&FrameStats) -> Duration| stats.iter().map(f).sum::<Duration>() / n;
    eprintln!(
        "| {objects} | {lights} | {} | {} | {:.1} | {:.2} | {:.3} | {:.3} | {:.3} | {:.1} | {} |",
        mode.name(),
        if animated { "animated" } else { "static" },
        ms(walls[walls.len() / 2]),
        ms(updates[updates.len() / 2]),
        ms(mean(|s| s.extract)),
        ms(mean(|s| s.upload)),
        ms(mean(|s| s.encode)),
        ms(mean(|s| s.gpu_and_readback)),
        stats.last().map_or(0, |s| s.records_uploaded),
    );
}

fn frames(c: &mut Criterion) {
    if std::env::var("GLINT_BENCH_EXTRA_MODELS").is_ok_and(|v| v == "1") {
        glint::models::register_example_models().expect("the example models register");
        eprintln!(
            "reflection models registered: {}",
            glint::scene::reflection::registered_count()
        );
    }
    let mut renderer =
        Renderer::new(AdapterPreference::Cpu).expect("a GPU adapter (lavapipe: apt-get install mesa-vulkan-drivers)");
    eprintln!("adapter: {}", renderer.context().describe());
    // The whole table first: medians of 3 frames each (a 10,000-object, 64-light flat frame takes seconds on
    // lavapipe, too long for criterion's ten samples per case).
    eprintln!(
        "| objects | lights | mode | scene | frame ms | update ms | extract ms | upload ms | encode ms | GPU+read-back ms | records |"
    );
    eprintln!("|---|---|---|---|---|---|---|---|---|---|---|");
    let only = std::env::var("GLINT_BENCH_TABLE").ok();
    let scenes: &[bool] = match only.as_deref() {
        Some("static") => &[false],
        Some("animated") => &[true],
        _ => &[false, true],
    };
    for objects in [1_000, 10_000] {
        for lights in [1, 8, 64] {
            for mode in ShadingMode::ALL {
                for &animated in scenes {
                    table_row(&mut renderer, objects, lights, mode, animated, 3);
                }
            }
        }
    }
    if only.is_some() {
        return;
    }
    // Then criterion's statistics on the one-light cases.
    let mut group = c.benchmark_group("frame");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for objects in [1_000, 10_000] {
        for mode in ShadingMode::ALL {
            for animated in [false, true] {
                let (mut app, cam) = scene(objects, 1, mode, animated);
                let label = format!(
                    "{objects}/1/{}/{}",
                    mode.name(),
                    if animated { "animated" } else { "static" }
                );
                group.bench_function(BenchmarkId::from_parameter(&label), |b| {
                    b.iter(|| {
                        app.update();
                        renderer.render(app.world(), cam).expect("frame renders")
                    })
                });
            }
        }
    }
    group.finish();
}

criterion_group!(benches, frames);
criterion_main!(benches);
