//! Texture filtering, speed against error: a checkerboard floor running to the horizon, drawn with each sampler
//! (level 0 nearest or linear, nearest mipmap, trilinear) and timed on the GPU; its error is measured against the
//! filtering's truth — the f64 reference at k×k samples per pixel reading level 0 linearly, averaged in linear
//! light — and against the f64 reference of the same sampler (how closely the GPU follows the sampling rule).

use std::fmt::Write as _;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use glam::{DVec3, DVec4};
use glint_reference::{Mask, ReferenceImage, compare};
use glint_render::Renderer;
use glint_scene::mesh::primitives;
use glint_scene::{
    BaseColourTexture, Camera, Filter, GlobalAmbient, Material, Sampler, ShadingMode, SpecularModel, Texture, Textures,
    Transform, Wrap,
};

use super::measure::median;

/// The samplers compared, with their names.
fn samplers() -> [(&'static str, Sampler); 4] {
    let level_zero = |filter| Sampler::single_level(Wrap::Repeat, Wrap::Repeat, filter);
    [
        ("level 0, nearest", level_zero(Filter::Nearest)),
        ("level 0, linear", level_zero(Filter::Linear)),
        (
            "nearest mipmap, linear",
            Sampler {
                mipmap_filter: Some(Filter::Nearest),
                ..Sampler::default()
            },
        ),
        ("trilinear", Sampler::default()),
    ]
}

/// The floor scene at `width`×`height` pixels with `sampler`: only the global ambient light, so a pixel's colour
/// is its texture sample.
fn floor(width: u32, height: u32, sampler: Sampler) -> anyhow::Result<(App, Entity)> {
    let mut app = crate::scene_app();
    let camera = Camera::perspective(0.7, 0.3, 100.0, width, height)?;
    let pose = Transform::looking_at(DVec3::new(0.0, 0.6, 4.0), DVec3::new(0.0, 0.0, -2.0), DVec3::Y)?;
    let camera = app.world_mut().spawn((camera, pose)).id();
    let texture = Texture::checkerboard(256, 8, [240, 240, 240, 255], [30, 60, 160, 255])?;
    let handle = app.world_mut().resource_mut::<Textures>().add(texture);
    let plane = primitives::plane(40.0, 1)?;
    let uvs = plane
        .texture_coordinates()
        .unwrap_or_default()
        .iter()
        .map(|t| *t * 10.0)
        .collect();
    let plane = plane.with_texture_coordinates(uvs)?;
    app.insert_resource(GlobalAmbient(DVec4::ONE));
    let black = DVec4::new(0.0, 0.0, 0.0, 1.0);
    let material = Material::new(DVec4::ONE, black, DVec4::ZERO, 1.0, SpecularModel::Phong)?;
    let entity = glint_scene::spawn_drawable(
        app.world_mut(),
        plane,
        Transform::from_xyz(0.0, 0.0, -18.0),
        material,
        ShadingMode::Phong,
    );
    app.world_mut().entity_mut(entity).insert(BaseColourTexture {
        texture: handle,
        sampler,
    });
    app.update();
    Ok((app, camera))
}

/// The truth at `size`×`size`: the level-0 linear reference at `k`×`k` samples per pixel, box-filtered in linear
/// light.
fn truth(size: u32, k: u32) -> anyhow::Result<ReferenceImage> {
    let level_zero = Sampler::single_level(Wrap::Repeat, Wrap::Repeat, Filter::Linear);
    let (app, camera) = floor(size * k, size * k, level_zero)?;
    let fine = glint_reference::render(app.world(), camera)?;
    let mut image = ReferenceImage::cleared(size, size, fine.encoding, fine.background);
    for y in 0..size {
        for x in 0..size {
            let mut sum = DVec4::ZERO;
            let mut covered = 0;
            for j in 0..k {
                for i in 0..k {
                    let index = ((y * k + j) * size * k + x * k + i) as usize;
                    sum += fine.colour[index];
                    covered += u32::from(fine.object[index].is_some());
                }
            }
            let at = (y * size + x) as usize;
            image.colour[at] = sum / f64::from(k * k);
            // A pixel counts as the floor's only where every sample is on it.
            image.object[at] = (covered == k * k).then_some(0);
        }
    }
    Ok(image)
}

/// Renders each sampler on the GPU, times it and compares it with the truth and with its own reference; returns
/// the Markdown section.
pub fn texturing_markdown(renderer: &mut Renderer, size: u32, frames: usize, k: u32) -> anyhow::Result<String> {
    let truth = truth(size, k)?;
    let truth_image = truth.to_rgba8();
    let mask = Mask::covered(&truth);
    let mut text = String::from("# Texture filtering: speed against error\n\n");
    writeln!(
        text,
        "A 256×256 checkerboard (8×8 squares) tiled 10 times across a 40×40 floor that runs to the horizon, lit by \
         the global ambient term only (a pixel's colour is its texture sample), {size}×{size} pixels, Phong \
         shading. *Error against the truth*: against the f64 reference at {k}×{k} samples per pixel reading level 0 \
         linearly, averaged in linear light, over the {} pixels wholly on the floor (in 1/255). *GPU against the \
         reference*: against the f64 reference with the same sampler (the same level-of-detail rule, from 2×2-quad \
         differences). GPU pass time: median of {frames} frames.\n",
        mask.count()
    )?;
    writeln!(
        text,
        "| sampler | GPU pass ms | RMSE vs truth | p99 vs truth | max vs truth | GPU vs reference: max, share > 1/255 |\n\
         |---|---|---|---|---|---|"
    )?;
    for (name, sampler) in samplers() {
        let (app, camera) = floor(size, size, sampler)?;
        for _ in 0..2 {
            renderer.render(app.world(), camera)?;
        }
        let mut times = Vec::with_capacity(frames);
        let mut image = renderer.render(app.world(), camera)?;
        for _ in 0..frames {
            let t = std::time::Instant::now();
            image = renderer.render(app.world(), camera)?;
            let stats = renderer.last_stats();
            times.push(stats.gpu_pass.unwrap_or(t.elapsed()).as_secs_f64() * 1e3);
        }
        let against_truth = compare(&image, &truth_image, &mask)?;
        let reference = glint_reference::render(app.world(), camera)?;
        let own = compare(&image, &reference.to_rgba8(), &Mask::object_interiors(&reference, 1))?;
        writeln!(
            text,
            "| {name} | {:.2} | {:.2} | {:.0} | {:.0} | {:.0}, {:.2}% |",
            median(&mut times),
            against_truth.rmse(),
            against_truth.percentile(0.99),
            against_truth.max,
            own.max,
            100.0 * own.share_over(1.0)
        )?;
    }
    Ok(text)
}
