//! The sphere grid of `../shared/bench-scenes.md`, rendered exactly as Bevy 0.20.1 was measured on it there, so
//! glint's frame times can be put next to Bevy's: the same mesh (a radius-0.4 UV sphere of 32 sectors and 16
//! stacks, 561 vertices, 960 triangles — the poles' zero-area triangles dropped), grid, lights, camera, motion and
//! image sizes, each frame the app update + render + read-back, wall clock, the median of 30 after 10 warm-up
//! frames (5 timed frames after 1 warm-up where the case would take over 60 s).
//!
//! `cargo bench --bench sphere_grid` runs every case (hours on lavapipe: the slow ones are what the issue is
//! about). `GLINT_GRID` picks cases: space-separated `key=v1,v2` filters over `n` (1000, 10000), `m` (1, 8, 64),
//! `size` (1280x720, 64x64), `motion` (static, rotate) and `mode` (flat, gouraud, phong), e.g.
//! `GLINT_GRID="n=1000 size=64x64 mode=phong,gouraud"`. Prints one Markdown row per case, with Bevy's figure (the
//! lower of the page's range) and the ratio. `GLINT_GRID_CULLING=off|still|every` sets the triangle culling policy
//! (`glint::render::CullPolicy`; the device's default otherwise), and `GLINT_GRID_DEFERRED=off` draws Phong and lit flat draws forward
//! instead of deferred (`glint::render::deferred`). `GLINT_GRID_ROTATING=K` makes only every K-th sphere rotate
//! in the `rotate` cases, the rest holding still (a scene the page has no Bevy figure for: the row says `rotate 1/K`
//! and leaves Bevy's columns empty); it prints how many objects the triangle culling tested in the last frame.
//!
//! `GLINT_GRID_DETAIL=E` draws the spheres as analytic primitives (glint's unit 32×16 UV sphere scaled by 0.4, the
//! zero-area pole triangles kept) under `Detail::MaxError(E / 255)`, or `GLINT_GRID_DETAIL=fixed` at their authored
//! tessellation, and prints per case the triangles drawn and the last frame's error against the exact reference
//! (`glint::model_error`: largest RGB difference over the pixels both cover, one pixel inside the exact
//! silhouette; at 64×64 the page's 10,000 spheres are under a pixel, and no pixel qualifies).
//!
//! Like the glint CLI, the benchmark keeps the memory lavapipe frees at the end of each frame mapped for the next
//! (`glint::render::host_memory`). `GLINT_GRID_ALLOCATOR=default` leaves glibc's allocator as it comes, as it was in
//! the process Bevy's figures were measured in (`retain`, the default, sets it).

use std::time::{Duration, Instant};

use bevy_app::App;
use glam::{DVec3, DVec4, Vec3};
use glint::prelude::*;
use glint::render::CullPolicy;
use glint::scene::mesh::primitives;

/// Bevy 0.20.1's median ms per frame from `../shared/bench-scenes.md` (the lower figure of each range):
/// (n, m, [1280×720 static, 1280×720 rotate, 64×64 static, 64×64 rotate]).
const BEVY_MS: [(usize, usize, [f64; 4]); 6] = [
    (1_000, 1, [615.0, 596.0, 82.0, 86.0]),
    (1_000, 8, [1_250.0, 1_226.0, 74.0, 76.0]),
    (1_000, 64, [6_500.0, 6_467.0, 148.0, 143.0]),
    (10_000, 1, [1_160.0, 1_243.0, 582.0, 594.0]),
    (10_000, 8, [1_992.0, 1_999.0, 575.0, 613.0]),
    (10_000, 64, [9_106.0, 8_621.0, 646.0, 620.0]),
];

/// One case of the grid.
#[derive(Debug, Clone, Copy)]
struct Case {
    n: usize,
    m: usize,
    size: (u32, u32),
    rotate: bool,
    /// In a rotating case, every `rotating`-th sphere rotates (1: all).
    rotating: usize,
    mode: ShadingMode,
    /// Analytic spheres under this detail setting (`GLINT_GRID_DETAIL`), or the benchmark's own mesh.
    detail: Option<Detail>,
}

impl Case {
    fn bevy_ms(&self) -> f64 {
        let column = match (self.size.0 == 64, self.rotate) {
            (false, false) => 0,
            (false, true) => 1,
            (true, false) => 2,
            (true, true) => 3,
        };
        BEVY_MS
            .iter()
            .find(|(n, m, _)| *n == self.n && *m == self.m)
            .map_or(f64::NAN, |(_, _, ms)| ms[column])
    }
}

/// The shared sphere: glint's UV sphere of radius 0.4 with its zero-area pole triangles dropped, as Bevy's mesh has.
fn sphere() -> Mesh {
    let uv = primitives::uv_sphere(32, 16).expect("valid segments");
    let positions: Vec<Vec3> = uv.positions().iter().map(|p| *p * 0.4).collect();
    let indices: Vec<u32> = uv
        .triangles()
        .filter(|t| {
            let [a, b, c] = t.map(|i| positions[i as usize]);
            // The poles repeat per sector, up to rounding (sin π ≈ 1e-16): their triangles have no area.
            (b - a).cross(c - a).length_squared() > 1e-12
        })
        .flatten()
        .collect();
    let mesh = Mesh::new(positions, uv.normals().to_vec(), indices).expect("a valid mesh");
    assert_eq!((mesh.positions().len(), mesh.triangle_count()), (561, 960));
    mesh
}

/// The scene of one case and its camera.
fn scene(case: &Case) -> (App, Entity) {
    let mut app = headless_app();
    app.world_mut()
        .resource_mut::<SceneTime>()
        .set_step(TimeStep::Fixed(1.0 / 60.0));
    let cols = ((case.n as f64 * 16.0 / 9.0).sqrt()).ceil() as usize;
    let rows = case.n.div_ceil(cols);
    let (w, h) = (cols as f64, rows as f64);
    let aspect = f64::from(case.size.0) / f64::from(case.size.1);
    let t = 22.5f64.to_radians().tan();
    let d = 1.05 * ((h / 2.0) / t).max((w / 2.0) / (t * aspect)) + 0.4;
    let camera = Camera::perspective(45f64.to_radians(), 0.1, 2.0 * d, case.size.0, case.size.1)
        .expect("a valid camera")
        .with_detail(case.detail.unwrap_or(Detail::Fixed))
        .expect("a valid detail setting")
        .with_encoding(OutputEncoding::Srgb)
        .with_background(DVec4::new(0.0, 0.0, 0.0, 1.0))
        .expect("a valid background");
    let pose = Transform::looking_at(DVec3::new(0.0, 0.0, d), DVec3::ZERO, DVec3::Y).expect("a valid pose");
    let cam = app.world_mut().spawn((camera, pose)).id();
    let (mesh, scale) = match case.detail {
        None => (sphere(), 1.0),
        Some(_) => (primitives::uv_sphere(32, 16).expect("valid segments"), 0.4),
    };
    let mesh = app.world_mut().resource_mut::<Meshes>().add(mesh);
    let material = Material::new(
        DVec4::new(0.08, 0.055, 0.03, 1.0),
        DVec4::new(0.8, 0.55, 0.3, 1.0),
        DVec4::new(0.3, 0.3, 0.3, 1.0),
        32.0,
        SpecularModel::BlinnPhong,
    )
    .expect("a valid material");
    for i in 0..case.n {
        let x = (i % cols) as f64 - (w - 1.0) / 2.0;
        let y = (h - 1.0) / 2.0 - (i / cols) as f64;
        let at = Transform::from_xyz(x, y, 0.0).with_scale(DVec3::splat(scale));
        let entity = app.world_mut().spawn((mesh, at, material, case.mode)).id();
        if case.detail.is_some() {
            app.world_mut().entity_mut(entity).insert((
                AnalyticPrimitive::sphere(32, 16).expect("valid segments"),
                glint::reference::ExactSurface::Sphere { radius: 1.0 },
            ));
        }
        if case.rotate && i % case.rotating == 0 {
            // 0.02 rad a frame at 60 frames a second.
            app.world_mut()
                .entity_mut(entity)
                .insert(Spin::new(DVec3::Y, 0.02 * 60.0).expect("a valid spin"));
        }
    }
    let m = case.m as f64;
    let lc = ((m * w / h).sqrt().round()).clamp(1.0, m) as usize;
    let lr = case.m.div_ceil(lc);
    for k in 0..case.m {
        let x = (((k % lc) as f64 + 0.5) / lc as f64 - 0.5) * w;
        let y = (0.5 - ((k / lc) as f64 + 0.5) / lr as f64) * h;
        let share = DVec4::new(1.0 / m, 1.0 / m, 1.0 / m, 1.0);
        let light = Light::point()
            .with_colours(DVec4::ZERO, share, share)
            .expect("valid colours");
        app.world_mut()
            .spawn((light, Transform::from_xyz(x, y, 0.3 * w.max(h))));
    }
    (app, cam)
}

fn frame(app: &mut App, renderer: &mut Renderer, cam: Entity, culling: &mut Culling) -> Duration {
    let start = Instant::now();
    app.update();
    let image = renderer.render(app.world(), cam).expect("the frame renders");
    let elapsed = start.elapsed();
    culling.image = Some(image);
    let stats = renderer.last_stats();
    if stats.cull_lists_made > 0 {
        culling.making = culling.making.max(stats.upload);
    }
    culling.last = stats;
    elapsed
}

/// What triangle culling did in a case: the longest upload step of a frame that made lists (where the lists are
/// made), and the last frame's stats.
#[derive(Default)]
struct Culling {
    making: Duration,
    last: glint::render::FrameStats,
    /// The last frame's image.
    image: Option<image::RgbaImage>,
}

/// The median frame time of `case` in ms, and the number of frames it was taken over.
fn measure(renderer: &mut Renderer, case: &Case) -> (f64, usize) {
    let (mut app, cam) = scene(case);
    let mut culling = Culling::default();
    let first = frame(&mut app, renderer, cam, &mut culling);
    let (warm_up, timed) = if first * 40 > Duration::from_secs(60) {
        (0, 5)
    } else {
        (9, 30)
    };
    for _ in 0..warm_up {
        frame(&mut app, renderer, cam, &mut culling);
    }
    let mut times: Vec<Duration> = (0..timed)
        .map(|_| frame(&mut app, renderer, cam, &mut culling))
        .collect();
    times.sort();
    eprintln!(
        "  culling: {} of {} draws culled in the last frame, {} triangles left out, {} objects tested, {} vertices of moved Gouraud objects and {} triangles of moved flat ones lit at what the lists keep; upload of a list-making frame {:.1} ms",
        culling.last.culled_draws,
        culling.last.draws,
        culling.last.triangles_culled,
        culling.last.cull_objects_tested,
        culling.last.listed_vertices_lit,
        culling.last.listed_triangles_lit,
        culling.making.as_secs_f64() * 1e3
    );
    let last = &culling.last;
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    eprintln!(
        "  last frame: extract {:.1} ms, upload {:.1}, encode {:.1}, GPU and read-back {:.1} (the pass alone {})",
        ms(last.extract),
        ms(last.upload),
        ms(last.encode),
        ms(last.gpu_and_readback),
        last.gpu_pass
            .map_or("not timed".to_string(), |d| format!("{:.1}", ms(d)))
    );
    eprintln!(
        "  deferred: {} draws in the last frame, resolve unrolled: {}",
        last.deferred_draws, last.resolve_unrolled
    );
    if let Some(detail) = case.detail {
        let triangles = app.world().resource::<DetailStats>().triangles;
        let started = Instant::now();
        let exact = glint::reference::render_exact(app.world(), cam).expect("the exact reference renders");
        let image = culling.image.as_ref().expect("a frame was drawn");
        let e = glint::model_error::model_error(image, &exact, [0, 0, 0]).expect("same size");
        let error = if e.interior == 0 {
            "no pixel lies a pixel inside an exact silhouette: the spheres are too small to measure".to_string()
        } else {
            format!(
                "max {:.0}/255, p99 {:.0}/255 over {} px, {} of {} interior px uncovered (exact reference {:.1} s)",
                e.stats.max,
                e.stats.p99,
                e.stats.pixels,
                e.missed,
                e.interior,
                started.elapsed().as_secs_f64()
            )
        };
        eprintln!("  detail {detail:?}: {triangles} triangles; {error}");
    }
    (times[times.len() / 2].as_secs_f64() * 1e3, timed)
}

/// Whether `value` passes the `key=…` filter of `GLINT_GRID` (no filter for the key: yes).
fn wanted(filters: &str, key: &str, value: &str) -> bool {
    filters
        .split_whitespace()
        .filter_map(|f| f.split_once('='))
        .filter(|(k, _)| *k == key)
        .all(|(_, values)| values.split(',').any(|v| v.eq_ignore_ascii_case(value)))
}

fn main() {
    // As the glint CLI does; `GLINT_GRID_ALLOCATOR=default` leaves glibc's settings as Bevy's process had them.
    let retained = match std::env::var("GLINT_GRID_ALLOCATOR").as_deref() {
        Ok("default") => false,
        Ok("retain") | Err(_) => glint::render::host_memory::retain_freed_memory(),
        Ok(other) => panic!("GLINT_GRID_ALLOCATOR={other}: expected retain or default"),
    };
    let filters = std::env::var("GLINT_GRID").unwrap_or_default();
    let detail = match std::env::var("GLINT_GRID_DETAIL").as_deref() {
        Err(_) => None,
        Ok("fixed") => Some(Detail::Fixed),
        Ok(e) => Some(Detail::MaxError(
            e.parse::<f64>()
                .unwrap_or_else(|_| panic!("GLINT_GRID_DETAIL={e}: expected fixed or a number of 1/255"))
                / 255.0,
        )),
    };
    let rotating = match std::env::var("GLINT_GRID_ROTATING") {
        Err(_) => 1,
        Ok(k) => k
            .parse::<usize>()
            .ok()
            .filter(|&k| k > 0)
            .unwrap_or_else(|| panic!("GLINT_GRID_ROTATING={k}: expected a whole number from 1")),
    };
    let mut renderer =
        Renderer::new(AdapterPreference::Cpu).expect("a GPU adapter (lavapipe: apt-get install mesa-vulkan-drivers)");
    match std::env::var("GLINT_GRID_CULLING").as_deref() {
        Ok("off") => renderer.set_triangle_culling(CullPolicy::Off),
        Ok("still") => renderer.set_triangle_culling(CullPolicy::WhenStill),
        Ok("every") => renderer.set_triangle_culling(CullPolicy::EveryFrame),
        Ok(other) => panic!("GLINT_GRID_CULLING={other}: expected off, still or every"),
        Err(_) => {}
    }
    match std::env::var("GLINT_GRID_DEFERRED").as_deref() {
        Ok("off") => renderer.set_deferred_lighting(false),
        Ok("on") | Err(_) => {}
        Ok(other) => panic!("GLINT_GRID_DEFERRED={other}: expected on or off"),
    }
    eprintln!(
        "triangle culling: {:?}, margin {} pixel",
        renderer.triangle_culling(),
        renderer.triangle_culling_margin()
    );
    eprintln!("deferred lighting: {}", renderer.deferred_lighting());
    eprintln!("freed memory kept mapped for the next frame: {retained}");
    eprintln!("adapter: {}", renderer.context().describe());
    println!("| N × M | image | motion | mode | glint ms | frames | Bevy ms | glint / Bevy |");
    println!("|---|---|---|---|---|---|---|---|");
    for size in [(1280, 720), (64, 64)] {
        for n in [1_000, 10_000] {
            for m in [1, 8, 64] {
                for rotate in [false, true] {
                    for mode in ShadingMode::ALL {
                        let case = Case {
                            n,
                            m,
                            size,
                            rotate,
                            rotating,
                            mode,
                            detail,
                        };
                        let motion = if rotate { "rotate" } else { "static" };
                        let shown = match (rotate, rotating) {
                            (true, k) if k > 1 => format!("rotate 1/{k}"),
                            _ => motion.to_string(),
                        };
                        let size_name = format!("{}x{}", size.0, size.1);
                        if !(wanted(&filters, "n", &n.to_string())
                            && wanted(&filters, "m", &m.to_string())
                            && wanted(&filters, "size", &size_name)
                            && wanted(&filters, "motion", motion)
                            && wanted(&filters, "mode", mode.name()))
                        {
                            continue;
                        }
                        let (ms, frames) = measure(&mut renderer, &case);
                        let bevy = match (rotate, rotating) {
                            (true, k) if k > 1 => " | ".to_string(),
                            _ => format!("{:.0} | {:.2}", case.bevy_ms(), ms / case.bevy_ms()),
                        };
                        println!(
                            "| {n} × {m} | {}×{} | {shown} | {} | {ms:.0} | {frames} | {bevy} |",
                            size.0,
                            size.1,
                            mode.name(),
                        );
                    }
                }
            }
        }
    }
}
