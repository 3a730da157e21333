//! glint's transform propagation against bevy_transform 0.20's, on the same hierarchies in the same run.
//!
//! Hierarchies: wide (1,000 roots × 100 children), tree (branching 4, depth 8: 87,381 nodes), deep (100 chains ×
//! 1,000). Each frame 100%, 1% or 0% of the local transforms change; only the propagation systems are timed (each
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

    /// Changes every `stride`-th local transform (none for stride 0), then times one propagation.
    fn frame(&mut self, stride: usize, sign: f64) -> Duration {
        if stride > 0 {
            for &e in self.nodes.iter().step_by(stride) {
                (self.touch)(&mut self.world, e, sign * 1e-3);
            }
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

fn propagation(c: &mut Criterion) {
    for name in ["wide", "tree", "deep"] {
        let parents = shape(name);
        let mut group = c.benchmark_group(format!("propagate/{name}"));
        group
            .sample_size(20)
            .measurement_time(Duration::from_secs(3))
            .warm_up_time(Duration::from_secs(1));
        for (changed, stride) in [("100%", 1), ("1%", 100), ("0%", 0)] {
            for (engine, make) in [
                ("glint", glint as fn(&[Option<usize>]) -> Bench),
                ("bevy_transform", bevy),
            ] {
                let mut bench = make(&parents);
                group.bench_function(BenchmarkId::new(engine, changed), |b| {
                    b.iter_custom(|iterations| {
                        (0..iterations)
                            .map(|i| bench.frame(stride, if i % 2 == 0 { 1.0 } else { -1.0 }))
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
