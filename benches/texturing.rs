//! What vertex colours and a base-colour texture cost, per shading mode: 400 spheres (32×16) filling a 960×540
//! image under two point lights, drawn plain, with vertex colours, with a 256×256 texture (linear filter), and with
//! both. Each case's GPU pass time (timestamp queries; wall time of GPU and read-back where the adapter has none)
//! is the median of 15 frames after 2 warm-up frames; the cases of a mode run one after the other, repeated
//! 3 times in rotation, so that their ratios come from one run on the same machine state.
//!
//! `cargo bench --bench texturing`

use std::time::Duration;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DVec3, DVec4, Vec3};
use glint::prelude::*;
use glint::scene::mesh::primitives;
use glint::scene::{BaseColourTexture, Sampler};

const WIDTH: u32 = 960;
const HEIGHT: u32 = 540;
const SIDE: usize = 20;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Variant {
    Plain,
    VertexColours,
    Textured,
    Both,
}

impl Variant {
    const ALL: [Self; 4] = [Self::Plain, Self::VertexColours, Self::Textured, Self::Both];

    fn name(self) -> &'static str {
        match self {
            Self::Plain => "plain",
            Self::VertexColours => "vertex colours",
            Self::Textured => "texture",
            Self::Both => "texture + vertex colours",
        }
    }
}

fn scene(mode: ShadingMode, variant: Variant) -> (App, Entity) {
    let mut app = headless_app();
    let camera = Camera::perspective(0.8, 0.5, 100.0, WIDTH, HEIGHT).unwrap();
    let eye = DVec3::new(0.0, 0.0, SIDE as f64 * 0.9);
    let cam = app
        .world_mut()
        .spawn((camera, Transform::looking_at(eye, DVec3::ZERO, DVec3::Y).unwrap()))
        .id();
    let mut mesh = primitives::uv_sphere(32, 16).unwrap();
    if matches!(variant, Variant::VertexColours | Variant::Both) {
        let colours = mesh
            .positions()
            .iter()
            .map(|p| ((*p + Vec3::ONE) * 0.5).extend(1.0))
            .collect();
        mesh = mesh.with_colours(colours).unwrap();
    }
    let mesh = app.world_mut().resource_mut::<Meshes>().add(mesh);
    let texture = matches!(variant, Variant::Textured | Variant::Both).then(|| {
        let checker = Texture::checkerboard(256, 16, [235, 235, 225, 255], [200, 60, 40, 255]).unwrap();
        BaseColourTexture {
            texture: app.world_mut().resource_mut::<Textures>().add(checker),
            sampler: Sampler::default(),
        }
    });
    let material = Material::new(
        DVec4::splat(0.2),
        DVec4::splat(0.8),
        DVec4::splat(0.5),
        30.0,
        SpecularModel::BlinnPhong,
    )
    .unwrap();
    for i in 0..SIDE * SIDE {
        let (x, y) = ((i % SIDE) as f64, (i / SIDE) as f64);
        let pose = Transform::from_xyz(1.6 * (x - SIDE as f64 / 2.0), 0.9 * (y - SIDE as f64 / 2.0), 0.0)
            .with_scale(DVec3::splat(0.75));
        let entity = app.world_mut().spawn((mesh, pose, material, mode)).id();
        if let Some(texture) = texture {
            app.world_mut().entity_mut(entity).insert(texture);
        }
    }
    for x in [-6.0, 6.0] {
        let light = Light::point().with_colours(DVec4::splat(0.05), DVec4::splat(0.6), DVec4::splat(0.6));
        app.world_mut()
            .spawn((light.unwrap(), Transform::from_xyz(x, 4.0, 12.0)));
    }
    app.update();
    (app, cam)
}

/// Median GPU pass time of `frames` frames after two warm-up frames.
fn median_pass(renderer: &mut Renderer, app: &App, camera: Entity, frames: usize) -> Duration {
    for _ in 0..2 {
        renderer.render(app.world(), camera).expect("frame renders");
    }
    let mut times: Vec<Duration> = (0..frames)
        .map(|_| {
            renderer.render(app.world(), camera).expect("frame renders");
            let stats = renderer.last_stats();
            stats.gpu_pass.unwrap_or(stats.gpu_and_readback)
        })
        .collect();
    times.sort();
    times[times.len() / 2]
}

fn main() {
    let mut renderer =
        Renderer::new(AdapterPreference::Cpu).expect("a GPU adapter (lavapipe: apt-get install mesa-vulkan-drivers)");
    println!(
        "adapter: {}, {WIDTH}×{HEIGHT}, {} spheres of 32×16",
        renderer.context().describe(),
        SIDE * SIDE
    );
    println!();
    println!("| mode | variant | GPU pass ms (median of 3 rounds) | relative to plain |");
    println!("|---|---|---|---|");
    for mode in ShadingMode::ALL {
        let scenes: Vec<(App, Entity)> = Variant::ALL.iter().map(|&v| scene(mode, v)).collect();
        let mut rounds: Vec<Vec<Duration>> = vec![Vec::new(); Variant::ALL.len()];
        for _ in 0..3 {
            for (k, (app, camera)) in scenes.iter().enumerate() {
                rounds[k].push(median_pass(&mut renderer, app, *camera, 15));
            }
        }
        let medians: Vec<f64> = rounds
            .iter_mut()
            .map(|r| {
                r.sort();
                r[r.len() / 2].as_secs_f64() * 1e3
            })
            .collect();
        for (k, variant) in Variant::ALL.iter().enumerate() {
            println!(
                "| {} | {} | {:.2} | {:.2} |",
                mode.name(),
                variant.name(),
                medians[k],
                medians[k] / medians[0]
            );
        }
    }
}
