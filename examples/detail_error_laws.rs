//! The data behind error-bounded detail's error laws (`glint_motion::detail::laws`): a sphere and a torus at every
//! detail level, several distances, materials and each shading mode, rendered on the GPU and compared with the
//! exact reference by `glint report`'s metric. Prints one line per configuration: the measured largest error and
//! the law's prediction, both 1/255 units.
//!
//! `cargo run --example detail_error_laws [-- SIZE]` (default 128 pixels). A measurement, not a benchmark: no time
//! is taken. Its runs at 64, 128 and 192 pixels are `report/detail_error_laws.csv`.

use std::collections::HashMap;

use glam::DVec3;
use glint::detail_probe::{Probe, probe_material};
use glint::model_error::model_error;
use glint::prelude::*;
use glint::scene::detail::DETAIL_LEVELS;
use glint_motion::detail::{Gains, predicted_error, projected_radius_px};
use glint_scene::{AnalyticPrimitive, Detail};

fn main() -> anyhow::Result<()> {
    let size: u32 = std::env::args().nth(1).map(|s| s.parse()).transpose()?.unwrap_or(128);
    let mut renderer = glint::render::Renderer::new(glint::render::AdapterPreference::Cpu)?;
    let shapes = [
        AnalyticPrimitive::sphere(32, 16)?,
        AnalyticPrimitive::torus(1.0, 0.4, 32, 32)?,
    ];
    let distances = [2.6, 4.0, 8.0, 16.0, 40.0];
    let materials = [(0.0, 1.0), (0.7, 20.0), (0.7, 60.0), (0.7, 200.0)];
    println!("shape mode specular shininess level tessellation h radius_px max p99 missed predicted");
    for primitive in shapes {
        let shape = primitive.shape();
        let mut exact: HashMap<(usize, usize), glint_reference::ReferenceImage> = HashMap::new();
        for level in 0..DETAIL_LEVELS {
            let tessellation = shape.level_tessellation(level);
            let probe = Probe {
                primitive,
                material: probe_material(0.7, 60.0)?,
                mode: ShadingMode::Phong,
                distance: distances[0],
                size,
                detail: Detail::Fixed,
            };
            let mut scene = probe.build(Some(tessellation))?;
            for (di, &distance) in distances.iter().enumerate() {
                let eye = DVec3::new(0.0, 0.6, 3.6).normalize() * distance;
                let pose = Transform::looking_at(eye, DVec3::ZERO, DVec3::Y)?;
                scene.app.world_mut().entity_mut(scene.camera).insert(pose);
                let camera = Camera::perspective(0.8, 0.1, 4.0 * distance + 10.0, size, size)?;
                scene.app.world_mut().entity_mut(scene.camera).insert(camera);
                let radius_px = projected_radius_px(&camera, DVec3::new(0.0, 0.0, -distance), shape.bounding_radius());
                for (mi, &(specular, shininess)) in materials.iter().enumerate() {
                    let material = probe_material(specular, shininess)?;
                    let lights: Vec<Light> = {
                        let world = scene.app.world_mut();
                        world.query::<&Light>().iter(world).copied().collect()
                    };
                    let gains = Gains::of(&material, lights.iter());
                    scene.app.world_mut().entity_mut(scene.object).insert(material);
                    for mode in ShadingMode::ALL {
                        scene.app.world_mut().entity_mut(scene.object).insert(mode);
                        scene.app.update();
                        if let std::collections::hash_map::Entry::Vacant(slot) = exact.entry((di, mi)) {
                            slot.insert(glint_reference::render_exact(scene.app.world(), scene.camera)?);
                        }
                        let gpu = renderer.render(scene.app.world(), scene.camera)?;
                        let error = model_error(&gpu, &exact[&(di, mi)], [0, 0, 0])?;
                        let predicted =
                            predicted_error(shape, mode, &gains, tessellation, radius_px).unwrap_or(f64::NAN);
                        println!(
                            "{} {} {specular} {shininess} {level} {}x{} {:.5} {radius_px:.1} {} {} {} {predicted:.2}",
                            match shape {
                                glint_scene::PrimitiveShape::Torus { .. } => "torus",
                                _ => "sphere",
                            },
                            mode.name(),
                            tessellation.0,
                            tessellation.1,
                            shape.facet_angle(tessellation),
                            error.stats.max,
                            error.stats.p99,
                            error.missed,
                        );
                    }
                }
            }
        }
    }
    Ok(())
}
