//! glint_report: speed against error, and the measurements it shares with glint's tests and benchmarks.
//!
//! [`run`] is `glint report`. For a shiny sphere and a torus under 1, 8 and 64 point or directional lights, every
//! shading mode × tessellation × specular model (Phong, Blinn-Phong, Blinn-Phong matched) is timed on the GPU and
//! compared with the exact reference; the results go to `speed_vs_error.md` (tables and findings), `.csv` and `.png`
//! (the plot). The costs of unused features and the precision far from the origin go to
//! `scene_costs_and_precision.md`, texture filtering's speed and error to `texture_filtering.md`, error-bounded
//! detail against fixed tessellations to `error_bounded_detail.md`.
//!
//! The measuring tools are public, for the tests, benchmarks and examples that measure the same way (the facade
//! re-exports them as `glint::model_error`, `glint::detail_probe` and `glint::naive_f32`): [`model_error`] (a GPU
//! image against the exact reference, by the report's metric), [`detail_probe`] (the scene error-bounded detail's
//! laws were measured on) and [`naive_f32`] (the f32 pipeline most engines use, for comparison); [`glyphs`] is
//! the small font its plots (and the soak benchmark's) are labelled with.
//!
//! The crate builds its apps with the scene and motion plugins alone ([`scene_app`]): it measures analytic
//! primitives and meshes it makes, so it needs no glTF reader, and it depends on the engine's crates, not on the
//! `glint` facade, whose command line calls it.

pub mod detail_probe;
pub mod glyphs;
pub mod model_error;
pub mod naive_f32;

mod analysis;
mod detail;
mod features;
mod measure;
mod plot;
mod precision;
mod scenes;
mod texturing;
mod write;

use std::path::PathBuf;
use std::time::Duration;

use anyhow::Context;
use glint_render::{AdapterPreference, Renderer};
use glint_scene::{ShadingMode, SpecularModel};
use indicatif::{ProgressBar, ProgressStyle};

use measure::{Timing, exact_reference, measure};
use scenes::{Config, Group, LightKind, Shape};
use write::Provenance;

/// What to measure and where to write it.
#[derive(Debug, Clone)]
pub struct ReportOptions {
    /// The folder the report's files go to (created if missing).
    pub out_dir: PathBuf,
    /// The short version: fewer scenes, tessellations and frames, smaller images.
    pub quick: bool,
    /// The command line, for the report's header.
    pub command: String,
    /// Only this reflection model (`--model NAME`): its speed-against-error tables and plot, into
    /// `speed_vs_error_NAME.md`, `.csv` and `.png`; the model-independent sections are left out.
    pub model: Option<SpecularModel>,
}

/// An app with the scene's resources and the motion systems (`ScenePlugin`, `MotionPlugin`) and nothing in it: what
/// every scene measured here is built in.
pub fn scene_app() -> bevy_app::App {
    let mut app = bevy_app::App::new();
    app.add_plugins((glint_scene::ScenePlugin, glint_motion::MotionPlugin));
    app
}

/// The measurement plan of a full or quick report.
struct Plan {
    groups: Vec<Group>,
    tessellations: Vec<(u32, u32)>,
    size: u32,
    timing: Timing,
}

impl Plan {
    fn new(quick: bool, model: Option<SpecularModel>) -> Self {
        let group = |shape, lights, kind, specular| Group {
            shape,
            lights,
            kind,
            specular,
        };
        if let Some(model) = model {
            let mut plan = Self::new(quick, None);
            let (lights, kinds): (&[u32], &[LightKind]) = if quick {
                (&[1], &[LightKind::Point])
            } else {
                (&[1, 8], &[LightKind::Point, LightKind::Directional])
            };
            plan.groups.clear();
            for shape in [Shape::Sphere, Shape::Torus] {
                for &count in lights {
                    for &kind in kinds {
                        plan.groups.push(group(shape, count, kind, model));
                    }
                }
            }
            return plan;
        }
        if quick {
            return Self {
                groups: vec![
                    group(Shape::Sphere, 1, LightKind::Point, SpecularModel::Phong),
                    group(Shape::Torus, 1, LightKind::Point, SpecularModel::Phong),
                ],
                tessellations: vec![(8, 4), (32, 16), (128, 64)],
                size: 128,
                timing: Timing {
                    warm_up: 1,
                    min_frames: 3,
                    max_frames: 3,
                    budget: Duration::ZERO,
                },
            };
        }
        let mut groups = Vec::new();
        for shape in [Shape::Sphere, Shape::Torus] {
            for lights in [1, 8, 64] {
                for kind in [LightKind::Point, LightKind::Directional] {
                    for specular in [
                        SpecularModel::Phong,
                        SpecularModel::BlinnPhong,
                        SpecularModel::BlinnPhongMatched,
                    ] {
                        groups.push(group(shape, lights, kind, specular));
                    }
                }
            }
        }
        Self {
            groups,
            tessellations: vec![(8, 4), (16, 8), (32, 16), (64, 32), (128, 64), (256, 128), (512, 256)],
            size: 256,
            timing: Timing {
                warm_up: 2,
                min_frames: 3,
                max_frames: 9,
                budget: Duration::from_millis(1500),
            },
        }
    }

    fn configs(&self, group: &Group) -> Vec<Config> {
        let mut out = Vec::new();
        for mode in ShadingMode::ALL {
            for &tessellation in &self.tessellations {
                out.push(Config {
                    group: *group,
                    mode,
                    tessellation,
                });
            }
        }
        out
    }
}

/// Logs a stage of the report (the progress bar is gone by then).
fn progress_note(stage: &str) {
    tracing::info!("measuring {stage}");
}

/// Runs the report and writes its files; returns the paths written.
pub fn run(options: &ReportOptions) -> anyhow::Result<Vec<PathBuf>> {
    let plan = Plan::new(options.quick, options.model);
    let headline_model = options.model.unwrap_or(SpecularModel::Phong);
    let mut renderer = Renderer::new(AdapterPreference::Cpu)?;
    let adapter = renderer.context().describe();
    tracing::info!("report on {adapter}");
    let total: usize = plan.groups.iter().map(|g| plan.configs(g).len()).sum();
    let progress = ProgressBar::new(total as u64);
    progress.set_style(
        ProgressStyle::with_template("{msg:40} [{bar:30}] {pos}/{len} {elapsed_precise} (eta {eta})")
            .context("progress bar template")?
            .progress_chars("=> "),
    );
    let mut measurements = Vec::with_capacity(total);
    for group in &plan.groups {
        let configs = plan.configs(group);
        progress.set_message(format!("{group} (exact)"));
        let exact = exact_reference(&configs[0], plan.size)?;
        for config in &configs {
            progress.set_message(format!(
                "{} {} {}",
                group.shape.name(),
                config.mode.name(),
                analysis::tessellation_text(config.tessellation)
            ));
            measurements.push(measure(&mut renderer, config, plan.size, plan.timing, &exact)?);
            progress.inc(1);
        }
        // Where no terminal shows the bar (CI, a log file), RUST_LOG=info still shows the progress.
        tracing::info!("{}/{} measured: {group}", measurements.len(), total);
    }
    progress.finish_and_clear();

    let pareto = analysis::pareto_front(&measurements);
    let headline: Vec<Group> = plan
        .groups
        .iter()
        .filter(|g| g.lights == 1 && g.kind == LightKind::Point && g.specular == headline_model)
        .copied()
        .collect();
    std::fs::create_dir_all(&options.out_dir)
        .with_context(|| format!("{}: cannot create the folder", options.out_dir.display()))?;
    let stem = match options.model {
        Some(model) => format!("speed_vs_error_{}", model.name()),
        None => "speed_vs_error".to_string(),
    };
    let provenance = Provenance {
        plot_file: format!("{stem}.png"),
        adapter,
        size: plan.size,
        command: options.command.clone(),
        profile: if cfg!(debug_assertions) { "debug" } else { "release" },
        gpu_timestamps: renderer.last_stats().gpu_pass.is_some(),
    };
    let md = options.out_dir.join(format!("{stem}.md"));
    let csv = options.out_dir.join(format!("{stem}.csv"));
    let png = options.out_dir.join(&provenance.plot_file);
    write::write_file(&csv, write::csv(&measurements, &pareto).as_bytes())?;
    plot::write_plot(&png, &measurements, &pareto, &headline)?;
    let text = write::markdown(&measurements, &pareto, &plan.groups, &headline, &provenance);
    write::write_file(&md, text.as_bytes())?;
    let print_bounds = || {
        for group in &headline {
            for sentence in analysis::bound_sentences(&measurements, group) {
                println!("{sentence}");
            }
        }
    };
    if options.model.is_some() {
        print_bounds();
        return Ok(vec![md, csv, png]);
    }
    progress_note("unused features and precision");
    let frames = if options.quick { 3 } else { 15 };
    let features = features::features_markdown(&mut renderer, plan.size, frames)?;
    let precision = precision::precision_markdown(&mut renderer, plan.size)?;
    let scene_md = options.out_dir.join("scene_costs_and_precision.md");
    write::write_file(&scene_md, format!("{features}\n{precision}").as_bytes())?;
    progress_note("texture filtering");
    let (size, samples) = if options.quick { (128, 4) } else { (256, 8) };
    let filtering = texturing::texturing_markdown(&mut renderer, size, frames, samples)?;
    let filtering_md = options.out_dir.join("texture_filtering.md");
    write::write_file(&filtering_md, filtering.as_bytes())?;
    progress_note("error-bounded detail");
    let detail = detail::detail_markdown(
        &mut renderer,
        if options.quick { 128 } else { 256 },
        frames,
        options.quick,
    )?;
    let detail_md = options.out_dir.join("error_bounded_detail.md");
    write::write_file(&detail_md, detail.as_bytes())?;
    print_bounds();
    Ok(vec![md, csv, png, scene_md, filtering_md, detail_md])
}
