//! A scene with churn, shared by the soak benchmark (`benches/soak.rs`, thousands of frames) and the churn test
//! (`tests/churn.rs`, a few hundred in CI): a fixed base — a camera, a grid of spheres, a spinning torus, four
//! lights — and on top of it, every frame, objects spawned and despawned, a new mesh and a new texture every few
//! frames (and the oldest ones dropped), a light switched on or off, and a glTF model loaded and despawned every
//! hundred frames. Deterministic: frame `n` does the same thing on every run.

#![allow(dead_code)] // the test and the benchmark each use part of it

use std::collections::VecDeque;
use std::path::Path;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DVec3, DVec4};
use glint::prelude::*;
use glint::scene::mesh::primitives;
use glint::scene::{BaseColourTexture, Filter, Sampler, Wrap};

/// The glTF model loaded and dropped every hundred frames (shipped with the repository).
const MODEL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/gltf/textured_quad.gltf");
/// Objects of the shared mesh alive at once.
const SWARM: usize = 24;
/// Objects with their own mesh and texture alive at once.
const OWN: usize = 3;

/// The churning scene: the app, its camera, and what the churn has alive.
pub struct Churn {
    /// The app: glint's plugins and the scene.
    pub app: App,
    /// The camera every frame is rendered through.
    pub camera: Entity,
    shared_mesh: MeshHandle,
    swarm: VecDeque<Entity>,
    own: VecDeque<Entity>,
    lights: Vec<Entity>,
    model: Option<Vec<Entity>>,
    frame: u64,
}

/// How big the world's stores and entity table are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StoreSizes {
    /// Live meshes.
    pub meshes: usize,
    /// Live textures.
    pub textures: usize,
    /// Entities.
    pub entities: u32,
}

impl Churn {
    /// The base scene at `width`×`height`, its systems run once.
    pub fn new(width: u32, height: u32) -> Self {
        let mut app = glint::headless_app();
        app.world_mut()
            .resource_mut::<SceneTime>()
            .set_step(TimeStep::Fixed(1.0 / 60.0));
        let camera = Camera::perspective(0.9, 0.2, 40.0, width, height).unwrap();
        let pose = Transform::looking_at(DVec3::new(0.0, 4.0, 9.0), DVec3::ZERO, DVec3::Y).unwrap();
        let camera = app.world_mut().spawn((camera, pose)).id();
        let world = app.world_mut();
        let shared_mesh = world
            .resource_mut::<Meshes>()
            .add(primitives::uv_sphere(16, 8).unwrap());
        for i in 0..9 {
            let (x, z) = ((i % 3) as f64 * 2.0 - 2.0, (i / 3) as f64 * 2.0 - 2.0);
            let pose = Transform::from_xyz(x, 0.0, z).with_scale(DVec3::splat(0.5));
            world.spawn((shared_mesh, pose, material(i), ShadingMode::ALL[i % 3]));
        }
        let torus = world
            .resource_mut::<Meshes>()
            .add(primitives::torus(0.8, 0.3, 24, 12).unwrap());
        world.spawn((
            torus,
            Transform::from_xyz(0.0, 1.5, 0.0),
            material(7),
            ShadingMode::Phong,
            Spin::new(DVec3::Y, 1.0).unwrap(),
        ));
        let lights = (0..4)
            .map(|k| {
                let angle = k as f64 * std::f64::consts::FRAC_PI_2;
                let light = Light::point()
                    .with_colours(DVec4::splat(0.02), DVec4::splat(0.4), DVec4::splat(0.3))
                    .unwrap();
                world
                    .spawn((light, Transform::from_xyz(4.0 * angle.cos(), 3.0, 4.0 * angle.sin())))
                    .id()
            })
            .collect();
        app.update();
        Self {
            app,
            camera,
            shared_mesh,
            swarm: VecDeque::new(),
            own: VecDeque::new(),
            lights,
            model: None,
            frame: 0,
        }
    }

    /// One frame of churn, then the app's systems.
    pub fn step(&mut self) {
        let n = self.frame;
        self.frame += 1;
        let world = self.app.world_mut();
        // Three objects of the shared mesh in, the oldest out.
        for k in 0..3 {
            let i = (n * 3 + k) as usize;
            let pose = Transform::from_xyz((i % 7) as f64 - 3.0, -1.0, ((i / 7) % 5) as f64 - 2.0)
                .with_scale(DVec3::splat(0.3));
            let entity = world
                .spawn((self.shared_mesh, pose, material(i), ShadingMode::ALL[i % 3]))
                .id();
            self.swarm.push_back(entity);
        }
        while self.swarm.len() > SWARM {
            let oldest = self.swarm.pop_front().expect("over SWARM");
            world.despawn(oldest);
        }
        // Every fifth frame, a new mesh and texture on a new object; the oldest such object (and with it its mesh
        // and texture) goes.
        if n.is_multiple_of(5) {
            let sectors = 8 + (n / 5 % 8) as u32 * 2;
            let mesh = world
                .resource_mut::<Meshes>()
                .add(primitives::uv_sphere(sectors, sectors / 2).unwrap());
            let colour = [(n % 256) as u8, 90, 200, 255];
            let texture = world
                .resource_mut::<Textures>()
                .add(Texture::checkerboard(32, 4, colour, [250, 250, 250, 255]).unwrap());
            let sampler = Sampler::single_level(Wrap::Repeat, Wrap::Repeat, Filter::Linear);
            let pose = Transform::from_xyz((n % 3) as f64 * 2.0 - 2.0, 2.5, -2.0).with_scale(DVec3::splat(0.6));
            let entity = world
                .spawn((mesh, pose, material(n as usize), ShadingMode::Phong))
                .insert(BaseColourTexture { texture, sampler })
                .id();
            self.own.push_back(entity);
            while self.own.len() > OWN {
                let oldest = self.own.pop_front().expect("over OWN");
                world.despawn(oldest);
            }
        }
        // One light switched every frame, in turn.
        let light = self.lights[(n % self.lights.len() as u64) as usize];
        let switched = world.get::<Light>(light).map(|l| l.with_enabled(!l.is_enabled()));
        if let Some(switched) = switched {
            world.entity_mut(light).insert(switched);
        }
        // Every hundred frames, the glTF model in (loaded from its file) or out.
        if n.is_multiple_of(100) {
            match self.model.take() {
                Some(roots) => {
                    for root in roots {
                        world.despawn(root);
                    }
                }
                None => self.model = Some(spawn_model(world)),
            }
        }
        self.app.update();
    }

    /// Ends the churn: despawns every object, model and own mesh it made and switches every light on, then runs
    /// the systems twice (the stores free what nothing uses at the start of a frame).
    pub fn settle(&mut self) {
        let world = self.app.world_mut();
        for entity in self.swarm.drain(..).chain(self.own.drain(..)) {
            world.despawn(entity);
        }
        for root in self.model.take().into_iter().flatten() {
            world.despawn(root);
        }
        for &light in &self.lights {
            if let Some(on) = world.get::<Light>(light).map(|l| l.with_enabled(true)) {
                world.entity_mut(light).insert(on);
            }
        }
        self.app.update();
        self.app.update();
    }

    /// The world's stores and entity count now.
    pub fn sizes(&self) -> StoreSizes {
        let world = self.app.world();
        StoreSizes {
            meshes: world.resource::<Meshes>().len(),
            textures: world.resource::<Textures>().len(),
            entities: world.entities().count_spawned(),
        }
    }
}

fn material(i: usize) -> Material {
    let hue = (i % 5) as f64 / 5.0;
    Material::new(
        DVec4::new(0.1, 0.1, 0.1, 1.0),
        DVec4::new(0.3 + 0.5 * hue, 0.6 - 0.3 * hue, 0.4, 1.0),
        DVec4::splat(0.5),
        20.0 + i as f64 % 40.0,
        SpecularModel::BlinnPhong,
    )
    .unwrap()
}

fn spawn_model(world: &mut bevy_ecs::world::World) -> Vec<Entity> {
    let scene = glint::gltf::GltfScene::load(Path::new(MODEL)).expect("the shipped model loads");
    scene.spawn(world, None).expect("the shipped model spawns").roots
}

/// This process's resident memory, bytes (Linux: `/proc/self/statm`; 0 elsewhere).
pub fn resident_bytes() -> u64 {
    let pages = std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| s.split_whitespace().nth(1).and_then(|p| p.parse::<u64>().ok()));
    pages.map_or(0, |p| p * 4096)
}
