//! glint's transform propagation against bevy_transform 0.20's, on the same hierarchies in the same run.
//!
//! Hierarchies: wide (1,000 roots × 100 children), tree (branching 4, depth 8: 87,381 nodes), deep (100 chains ×
//! 1,000). Each frame 100%, 1% (the same random 1% every frame, drawn with a fixed seed) or 0% of the local
//! transforms change; only the propagation systems are timed (each
//! engine's own systems in its own order, in a bare schedule), not the changes. bevy_transform runs with its
//! multi-threaded propagation on the compute task pool; glint's is single-threaded.
//!
//! `cargo bench -p glint_motion --bench propagation`

use std::time::{Duration, Instant};

use bevy_ecs::prelude::*;
use bevy_ecs::schedule::{Schedule, SingleThreadedExecutor};
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};

/// Parent index of every node (parents come before their children).
fn shape(name: &str) -> Vec<Option<usize>> {
    let mut parents = Vec::new();
    match name {
        "wide" => {
            for _ in 0..1000 {
                let root = parents.len();
                parents.push(None);
                parents.extend((0..100).map(|_| Some(root)));
            }
        }
        "tree" => {
            parents.push(None);
            let mut level = vec![0];
            for _ in 0..8 {
                let mut next = Vec::new();
                for &p in &level {
                    for _ in 0..4 {
                        next.push(parents.len());
                        parents.push(Some(p));
                    }
                }
                level = next;
            }
        }
        "deep" => {
            for _ in 0..100 {
                parents.push(None);
                for _ in 1..1000 {
                    parents.push(Some(parents.len() - 1));
                }
            }
        }
        _ => unreachable!(),
    }
    parents
}

/// One engine's world and propagation schedule, and how to change a local transform.
struct Bench {
    world: World,
    schedule: Schedule,
    nodes: Vec<Entity>,
    touch: fn(&mut World, Entity, f64),
}

impl Bench {
    fn new(
        parents: &[Option<usize>],
        spawn: fn(&mut World, Option<Entity>, usize) -> Entity,
        schedule: Schedule,
        touch: fn(&mut World, Entity, f64),
    ) -> Self {
        let mut world = World::new();
        let mut nodes: Vec<Entity> = Vec::with_capacity(parents.len());
        for (i, parent) in parents.iter().enumerate() {
            let parent = parent.map(|p| nodes[p]);
            nodes.push(spawn(&mut world, parent, i));
        }
        let mut bench = Self {
            world,
            schedule,
            nodes,
            touch,
        };
        bench.schedule.run(&mut bench.world);
        bench
    }

    /// Changes the local transforms of the nodes at `selected`, then times one propagation.
    fn frame(&mut self, selected: &[usize], sign: f64) -> Duration {
        for &i in selected {
            (self.touch)(&mut self.world, self.nodes[i], sign * 1e-3);
        }
        let start = Instant::now();
        self.schedule.run(&mut self.world);
        start.elapsed()
    }
}

fn schedule() -> Schedule {
    let mut s = Schedule::default();
    s.set_executor(SingleThreadedExecutor::new());
    s
}

fn glint(parents: &[Option<usize>]) -> Bench {
    use glint_scene::Transform;
    let mut s = schedule();
    s.add_systems((glint_motion::mark_dirty_trees, glint_motion::propagate_transforms).chain());
    let spawn = |world: &mut World, parent: Option<Entity>, i: usize| {
        let t = (
            Transform::from_xyz(i as f64 * 1e-3, 1.0, 0.0),
            glint_motion::TransformTreeState::default(),
        );
        match parent {
            Some(p) => world.spawn((t, ChildOf(p))).id(),
            None => world.spawn(t).id(),
        }
    };
    let touch = |world: &mut World, e: Entity, dx: f64| world.get_mut::<Transform>(e).unwrap().translation.x += dx;
    Bench::new(parents, spawn, s, touch)
}

fn bevy(parents: &[Option<usize>]) -> Bench {
    use bevy_transform::prelude::Transform;
    use bevy_transform::systems::{
        StaticTransformOptimizations, mark_dirty_trees, propagate_parent_transforms, sync_simple_transforms,
    };
    bevy_tasks::ComputeTaskPool::get_or_init(bevy_tasks::TaskPool::default);
    let mut s = schedule();
    s.add_systems((mark_dirty_trees, propagate_parent_transforms, sync_simple_transforms).chain());
    let spawn = |world: &mut World, parent: Option<Entity>, i: usize| {
        world.init_resource::<StaticTransformOptimizations>();
        let t = Transform::from_xyz(i as f32 * 1e-3, 1.0, 0.0);
        match parent {
            Some(p) => world.spawn((t, ChildOf(p))).id(),
            None => world.spawn(t).id(),
        }
    };
    let touch =
        |world: &mut World, e: Entity, dx: f64| world.get_mut::<Transform>(e).unwrap().translation.x += dx as f32;
    Bench::new(parents, spawn, s, touch)
}

/// `count` distinct node indices out of `0..nodes`, drawn uniformly with a fixed seed (splitmix64 driving a partial
/// Fisher–Yates shuffle), so both engines and every run change the same nodes. Every hundredth node counted from 0
/// would include the tree's root, and so recompute the whole tree: a random 1% is what "1% changed" means.
fn random_selection(nodes: usize, count: usize, seed: u64) -> Vec<usize> {
    let mut state = seed;
    let mut next = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let mut order: Vec<usize> = (0..nodes).collect();
    for k in 0..count.min(nodes) {
        let pick = k + (next() % (nodes - k) as u64) as usize;
        order.swap(k, pick);
    }
    order.truncate(count.min(nodes));
    order.sort_unstable();
    order
}

fn propagation(c: &mut Criterion) {
    for name in ["wide", "tree", "deep"] {
        let parents = shape(name);
        let mut group = c.benchmark_group(format!("propagate/{name}"));
        group
            .sample_size(20)
            .measurement_time(Duration::from_secs(3))
            .warm_up_time(Duration::from_secs(1));
        let n = parents.len();
        let selections = [
            ("100%", (0..n).collect::<Vec<_>>()),
            ("1%", random_selection(n, n / 100, 0x6c69_6e74)),
            ("0%", Vec::new()),
        ];
        for (changed, selected) in &selections {
            for (engine, make) in [
                ("glint", glint as fn(&[Option<usize>]) -> Bench),
                ("bevy_transform", bevy),
            ] {
                let mut bench = make(&parents);
                group.bench_function(BenchmarkId::new(engine, changed), |b| {
                    b.iter_custom(|iterations| {
                        (0..iterations)
                            .map(|i| bench.frame(selected, if i % 2 == 0 { 1.0 } else { -1.0 }))
                            .sum()
                    })
                });
            }
        }
        group.finish();
    }
}

criterion_group!(benches, propagation);
criterion_main!(benches);
