//! Arguments and the `render` command (RON scenes here, glTF files in `gltf_commands`).

use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::{Parser, Subcommand, ValueEnum};
use glint::{Backend, FrameRenderer, scene_app};
use glint_scene::scene_file::desc::ImageSize;
use glint_scene::{SceneFile, ShadingMode};

/// glint: animated, lit 3D scenes on the classic lighting model, rendered headless.
#[derive(Debug, Parser)]
#[command(name = "glint", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Render a scene file (.ron), a glTF model (.gltf/.glb) or the embedded default scene to a PNG, or a frame
    /// range to numbered PNGs, and print each path written.
    Render(RenderArgs),
    /// Describe a glTF file: scenes, nodes, meshes, materials, cameras, lights, animations, bounds, and what glint
    /// does not support in it; or, for a scene file (.ron), what error-bounded detail chose for its primitives.
    Inspect(InspectArgs),
    /// Measure frame time against error for every shading mode, tessellation and specular model, and write
    /// speed_vs_error.md, .csv and .png; then what unused features cost and the precision far from the origin,
    /// into scene_costs_and_precision.md.
    Report(ReportArgs),
    /// Open a scene file (.ron), a glTF model (.gltf/.glb) or the embedded default scene in the interactive
    /// viewer: orbit, select, inspect and edit it live.
    View(ViewArgs),
    /// List every GPU adapter (Vulkan and OpenGL) with its driver, the limits and features glint relies on, and
    /// which one `--backend auto` picks and why.
    Info,
}

#[derive(Debug, clap::Args)]
struct ReportArgs {
    /// The short version (two scenes, three tessellations, 128×128 pixels): seconds, not minutes.
    #[arg(long)]
    quick: bool,
    /// The folder to write the report into.
    #[arg(long, default_value = "report")]
    out: PathBuf,
    /// Only this reflection model (a registered name: Phong, BlinnPhong, BlinnPhongMatched, Cel, OrenNayar or
    /// one a plugin added), into speed_vs_error_NAME.md, .csv and .png.
    #[arg(long, value_name = "NAME")]
    model: Option<String>,
}

#[derive(Debug, clap::Args)]
struct ViewArgs {
    /// A RON scene file, or a .gltf/.glb model (chosen by extension); the embedded default scene when absent.
    scene: Option<PathBuf>,
    /// The window's size as WIDTHxHEIGHT.
    #[arg(long, value_parser = parse_size, default_value = "1280x720")]
    size: ImageSize,
    /// Which GPU backend draws: the best present (auto), Vulkan or OpenGL.
    #[arg(long, value_enum, default_value_t = ViewBackend::Auto)]
    backend: ViewBackend,
}

#[derive(Debug, clap::Args)]
struct InspectArgs {
    /// The .gltf or .glb file, or a .ron scene file.
    model: PathBuf,
}

#[derive(Debug, Default, clap::Args)]
struct RenderArgs {
    /// A RON scene file, or a .gltf/.glb model (chosen by extension); the embedded default scene when absent.
    scene: Option<PathBuf>,
    /// The PNG to write (default: out/<scene name>.png); with --frames, an animated .png (APNG) or .gif, or else
    /// the folder of numbered PNGs (default: out/<scene name>/).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Render frames START..END (END not included) at scene time frame / fps: to OUT as one animation when it ends
    /// in .png or .gif, else to OUT/frame_NNNN.png.
    #[arg(long, value_parser = crate::frames::parse_frames)]
    frames: Option<crate::frames::FrameRange>,
    /// Frames per second of --frames.
    #[arg(long, default_value_t = 30.0)]
    fps: f64,
    /// glTF: render through the scene's camera N (in node order; default: the first; the scene's bounds are
    /// framed when the file has no camera).
    #[arg(long)]
    camera: Option<usize>,
    /// glTF: spawn scene N of the file instead of its default scene.
    #[arg(long)]
    gltf_scene: Option<usize>,
    /// glTF: do not add a headlight to a file that has no lights.
    #[arg(long)]
    no_headlight: bool,
    /// Image size as WIDTHxHEIGHT, overriding the scene's.
    #[arg(long, value_parser = parse_size)]
    size: Option<ImageSize>,
    /// Shade every object in this mode, overriding the scene's.
    #[arg(long, value_enum)]
    shading: Option<Shading>,
    /// Which renderer: the GPU on the best backend present, else the CPU (auto); the GPU on any backend (gpu), on
    /// Vulkan or on OpenGL only; or the CPU reference renderer. `glint info` lists the adapters.
    #[arg(long, value_enum, default_value_t = Backend::Auto)]
    backend: Backend,
}

/// The viewer's backends: a window needs a GPU driver (no CPU fallback).
#[derive(Debug, Clone, Copy, ValueEnum)]
enum ViewBackend {
    Auto,
    Vulkan,
    Gl,
}

impl From<ViewBackend> for glint_render::BackendChoice {
    fn from(b: ViewBackend) -> Self {
        match b {
            ViewBackend::Auto => Self::Auto,
            ViewBackend::Vulkan => Self::Vulkan,
            ViewBackend::Gl => Self::Gl,
        }
    }
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Shading {
    Flat,
    Gouraud,
    Phong,
}

impl From<Shading> for ShadingMode {
    fn from(s: Shading) -> Self {
        match s {
            Shading::Flat => Self::Flat,
            Shading::Gouraud => Self::Gouraud,
            Shading::Phong => Self::Phong,
        }
    }
}

fn parse_size(text: &str) -> Result<ImageSize, String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or("expected WIDTHxHEIGHT, e.g. 640x480")?;
    let side = |s: &str| {
        s.trim()
            .parse::<u32>()
            .map_err(|e| format!("{s:?} is not a pixel count: {e}"))
    };
    let (width, height) = (side(w)?, side(h)?);
    let max = glint_scene::camera::MAX_IMAGE_SIDE;
    if width == 0 || height == 0 || width > max || height > max {
        return Err(format!("each side must be in 1..={max}"));
    }
    Ok(ImageSize { width, height })
}

/// Runs the parsed command line; no subcommand renders the default scene into `out/`.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    // The example reflection models are the CLI's too: scene files and `report --model` can name them.
    glint::models::register_example_models().context("registering the example reflection models")?;
    match cli.command {
        Some(Command::Render(args)) => render(args),
        Some(Command::Inspect(args)) => crate::gltf_commands::inspect(&args.model),
        Some(Command::Report(args)) => report(args),
        Some(Command::Info) => crate::info::run(),
        Some(Command::View(args)) => glint::view::view_file(
            args.scene.as_deref(),
            (args.size.width, args.size.height),
            args.backend.into(),
        ),
        None => render(RenderArgs::default()),
    }
}

fn render(args: RenderArgs) -> anyhow::Result<()> {
    if let Some(path) = args.scene.as_deref().filter(|p| crate::gltf_commands::is_gltf(p)) {
        let mut renderer = FrameRenderer::open(args.backend)?;
        tracing::info!("rendering with {}", renderer.describe());
        let view = glint::GltfViewOptions {
            scene: args.gltf_scene,
            camera: args.camera,
            image_size: args.size.map(|s| (s.width, s.height)),
            shading: args.shading.map_or(ShadingMode::Phong, ShadingMode::from),
            headlight: !args.no_headlight,
            ..glint::GltfViewOptions::default()
        };
        return crate::gltf_commands::render(crate::gltf_commands::GltfRender {
            path,
            out: args.out,
            frames: args.frames,
            fps: args.fps,
            view,
            renderer: &mut renderer,
        });
    }
    anyhow::ensure!(
        args.camera.is_none() && args.gltf_scene.is_none(),
        "--camera and --gltf-scene are for .gltf/.glb models"
    );
    let mut scene = match &args.scene {
        Some(path) => SceneFile::load(path)?,
        None => SceneFile::default_scene(),
    };
    if let Some(size) = args.size {
        scene.desc_mut().image = size;
    }
    if let Some(shading) = args.shading {
        scene.desc_mut().override_shading(shading.into());
    }
    let (mut app, spawned) = scene_app(&scene)?;
    let mut renderer = FrameRenderer::open(args.backend)?;
    tracing::info!("rendering with {}", renderer.describe());
    let camera = spawned.cameras[0];
    if let Some(frames) = args.frames {
        let stem = scene
            .path()
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("scene")
            .to_string();
        let out = args.out.unwrap_or_else(|| Path::new("out").join(&stem));
        return crate::frames::render_frames(&mut app, camera, &mut renderer, (frames, args.fps), &out, &stem);
    }
    let out = args.out.unwrap_or_else(|| default_output(scene.path(), args.shading));
    let image = renderer.render(app.world(), camera)?;
    glint::write_png(&image, &out)?;
    println!("{}", out.display());
    Ok(())
}

fn report(args: ReportArgs) -> anyhow::Result<()> {
    let model = args
        .model
        .as_deref()
        .map(glint::scene::SpecularModel::named)
        .transpose()
        .context("--model")?;
    let mut command = String::from("glint report");
    if args.quick {
        command.push_str(" --quick");
    }
    if let Some(name) = &args.model {
        command.push_str(" --model ");
        command.push_str(name);
    }
    let options = glint::report::ReportOptions {
        out_dir: args.out,
        quick: args.quick,
        command,
        model,
    };
    for path in glint::report::run(&options)? {
        println!("{}", path.display());
    }
    Ok(())
}

fn default_output(scene: &Path, shading: Option<Shading>) -> PathBuf {
    let stem = scene.file_stem().and_then(|s| s.to_str()).unwrap_or("scene");
    let name = match shading {
        Some(s) => format!("{stem}-{}.png", ShadingMode::from(s).name()),
        None => format!("{stem}.png"),
    };
    Path::new("out").join(name)
}
