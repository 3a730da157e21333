//! Arguments and the `render` command.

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
    /// Render a scene file (or the embedded default scene) to a PNG and print the path written.
    Render(RenderArgs),
    /// Measure frame time against error for every shading mode, tessellation and specular model, and write
    /// speed_vs_error.md, .csv and .png.
    Report(ReportArgs),
}

#[derive(Debug, clap::Args)]
struct ReportArgs {
    /// The short version (two scenes, three tessellations, 128×128 pixels): seconds, not minutes.
    #[arg(long)]
    quick: bool,
    /// The folder to write the report into.
    #[arg(long, default_value = "report")]
    out: PathBuf,
}

#[derive(Debug, Default, clap::Args)]
struct RenderArgs {
    /// A RON scene file; the embedded default scene when absent.
    scene: Option<PathBuf>,
    /// The PNG to write (default: out/<scene name>.png).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Image size as WIDTHxHEIGHT, overriding the scene's.
    #[arg(long, value_parser = parse_size)]
    size: Option<ImageSize>,
    /// Shade every object in this mode, overriding the scene's.
    #[arg(long, value_enum)]
    shading: Option<Shading>,
    /// Which renderer to use.
    #[arg(long, value_enum, default_value_t = Backend::Auto)]
    backend: Backend,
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
    match cli.command {
        Some(Command::Render(args)) => render(args),
        Some(Command::Report(args)) => report(args),
        None => render(RenderArgs::default()),
    }
}

fn render(args: RenderArgs) -> anyhow::Result<()> {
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
    let out = args.out.unwrap_or_else(|| default_output(scene.path(), args.shading));
    let (app, spawned) = scene_app(&scene)?;
    let mut renderer = FrameRenderer::open(args.backend)?;
    tracing::info!("rendering with {}", renderer.describe());
    let camera = spawned.cameras[0];
    let image = renderer.render(app.world(), camera)?;
    write_png(&image, &out)?;
    println!("{}", out.display());
    Ok(())
}

fn report(args: ReportArgs) -> anyhow::Result<()> {
    let command = if args.quick {
        "glint report --quick"
    } else {
        "glint report"
    };
    let options = crate::report::ReportOptions {
        out_dir: args.out,
        quick: args.quick,
        command: command.to_string(),
    };
    for path in crate::report::run(&options)? {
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

/// Writes through a temporary file in the same folder and renames it into place, so a failure leaves any earlier
/// file untouched.
fn write_png(image: &image::RgbaImage, out: &Path) -> anyhow::Result<()> {
    let dir = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    let tmp = out.with_extension("png.partial");
    image
        .save_with_format(&tmp, image::ImageFormat::Png)
        .with_context(|| format!("{}: cannot write", tmp.display()))?;
    std::fs::rename(&tmp, out).with_context(|| format!("{}: cannot write", out.display()))?;
    Ok(())
}
