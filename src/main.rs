//! The `glint` command line: renders scene files and glTF models headless to PNG (`render`), describes glTF
//! files (`inspect`), and measures speed against error (`report`).

mod cli;
mod frames;
mod gltf_commands;
mod info;

use clap::Parser;

fn main() -> std::process::ExitCode {
    keep_vulkan_from_probing_displays();
    // A CPU adapter frees tens of megabytes a frame; kept mapped, the next frame does not fault them in again.
    glint::render::host_memory::retain_freed_memory();
    tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "warn,wgpu_hal=off".into()),
        )
        .init();
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// Headless work should not probe windowing systems: Mesa's Vulkan device-selection layer (an implicit layer that
/// mesa-vulkan-drivers installs) connects to Wayland and X11 on every adapter enumeration, to find the display's GPU,
/// and on a headless machine libwayland prints "error: XDG_RUNTIME_DIR is invalid or not set" for each try — read
/// by a user as an error. glint ranks adapters itself (`glint info` says how), so the layer has nothing to do here:
/// it is switched off by its documented variable `NODEVICE_SELECT=1`, unless the user set that variable.
/// (wgpu-hal's own messages — EGL's probing of drivers it then does without — are off by default for the same
/// reason; `RUST_LOG=wgpu_hal=warn` shows them.)
fn keep_vulkan_from_probing_displays() {
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        // SAFETY: first thing in `main`, before any thread exists that could read the environment concurrently.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}
