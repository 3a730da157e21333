//! Errors of the renderer.

use bevy_ecs::entity::Entity;
use thiserror::Error;

/// The advice printed wherever no GPU adapter is found.
pub const INSTALL_HINT: &str = "install a Vulkan driver; with no GPU, lavapipe (Mesa's CPU Vulkan driver) works: \
     `sudo apt-get install mesa-vulkan-drivers` on Debian/Ubuntu";

/// What can go wrong while rendering.
#[derive(Debug, Error)]
pub enum RenderError {
    /// No Vulkan or GL adapter exists on this machine.
    #[error("no GPU adapter found: {INSTALL_HINT}")]
    NoAdapter,
    /// The backend asked for has no adapter on this machine.
    #[error("no {backend} adapter found (`glint info` lists the adapters this machine has)")]
    NoAdapterOn {
        /// The backend's name ("vulkan", "gl").
        backend: &'static str,
    },
    /// Something the frame needs is larger than the adapter allows (or than glint's documented budget), and
    /// cannot be split.
    #[error("{what} is {}, over {limit_name} of {}", quantity(*size, unit), quantity(*limit, unit))]
    OverLimit {
        /// What is too large, named so the user finds it ("texture 3 (20000×20000 texels)").
        what: String,
        /// Its size.
        size: u64,
        /// The limit's name ("this adapter's largest texture side").
        limit_name: &'static str,
        /// The limit.
        limit: u64,
        /// The unit of size and limit ("texels", "bytes").
        unit: &'static str,
    },
    /// The adapter refused to create a device.
    #[error("the GPU adapter {adapter} could not create a device: {reason}")]
    Device {
        /// The adapter's name.
        adapter: String,
        /// What it said.
        reason: String,
    },
    /// wgpu reported a validation or out-of-memory error.
    #[error("GPU error while {during}: {reason}")]
    Gpu {
        /// What the renderer was doing.
        during: &'static str,
        /// What wgpu said.
        reason: String,
    },
    /// The GPU did not finish within the bounded wait.
    #[error("the GPU did not finish the frame within {seconds} s")]
    Timeout {
        /// The bound that was exceeded.
        seconds: u64,
    },
    /// The entity is not a camera with derived view state.
    #[error("entity {entity} is not a camera ready to render: {missing} is missing (run the app's systems first)")]
    NotACamera {
        /// The entity.
        entity: Entity,
        /// The missing component.
        missing: &'static str,
    },
    /// A drawable lacks a component or its mesh is not in the store.
    #[error("drawable {entity}: {reason}")]
    Drawable {
        /// The entity.
        entity: Entity,
        /// What is missing.
        reason: &'static str,
    },
    /// A camera's view, a drawable's model-view or an eye-space light holds NaN or infinity: a transform upstream
    /// is not finite (or a camera's is singular).
    #[error("entity {entity}: {what} is not finite (a NaN, infinite or singular transform)")]
    NonFinite {
        /// The drawable, or the camera for its view and its lights.
        entity: Entity,
        /// What is not finite.
        what: &'static str,
    },
    /// A shader failed to compose.
    #[error("shader {name}: {reason}")]
    Shader {
        /// The shader file.
        name: String,
        /// What is wrong.
        reason: String,
    },
}

/// `size` in `unit`, with its size in GiB or MiB beside a byte count that large: "4294967296 bytes (4.0 GiB)".
fn quantity(size: u64, unit: &str) -> String {
    const MIB: u64 = 1 << 20;
    match unit {
        "bytes" if size >= 1 << 30 => format!("{size} bytes ({:.1} GiB)", size as f64 / (1u64 << 30) as f64),
        "bytes" if size >= MIB => format!("{size} bytes ({:.1} MiB)", size as f64 / MIB as f64),
        _ => format!("{size} {unit}"),
    }
}
