//! The wgpu instance, adapter, device and queue: which backend and adapter to open, what every adapter offers, and
//! noticing a lost device.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::RenderError;

/// Which adapter to prefer when several exist.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AdapterPreference {
    /// A CPU adapter (lavapipe) first, for reproducible results; tests use this.
    #[default]
    Cpu,
    /// A discrete, then integrated GPU first; a CPU adapter only if nothing else exists.
    HighPerformance,
}

/// Which wgpu backend to open: one by name, or the best one present.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BackendChoice {
    /// The backends `WGPU_BACKEND` names where it is set; else Vulkan where it has an adapter, else OpenGL. Only
    /// the backend chosen is initialised, so a Vulkan machine never probes EGL.
    #[default]
    Auto,
    /// Vulkan only (lavapipe on a machine without a GPU).
    Vulkan,
    /// OpenGL / OpenGL ES only, through EGL (llvmpipe on a machine without a GPU).
    Gl,
}

impl BackendChoice {
    /// The named GPU backends glint is built with, in the order `Auto` tries them.
    pub const NAMED: [BackendChoice; 2] = [BackendChoice::Vulkan, BackendChoice::Gl];

    /// The lower-case name used on the command line and in test names: "auto", "vulkan", "gl".
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Vulkan => "vulkan",
            Self::Gl => "gl",
        }
    }

    /// The wgpu backends this choice opens, in the order they are tried.
    fn candidates(self) -> Vec<wgpu::Backends> {
        match self {
            Self::Vulkan => vec![wgpu::Backends::VULKAN],
            Self::Gl => vec![wgpu::Backends::GL],
            Self::Auto => match wgpu::Backends::from_env() {
                Some(from_env) => vec![from_env],
                None => vec![wgpu::Backends::VULKAN, wgpu::Backends::GL],
            },
        }
    }
}

/// How to open a GPU context.
#[derive(Debug, Clone, Default)]
pub struct ContextOptions {
    /// Which backend.
    pub backend: BackendChoice,
    /// Which adapter among that backend's.
    pub preference: AdapterPreference,
    /// The device limits to ask for instead of everything the adapter offers: lower limits make a device that
    /// behaves like a smaller GPU (tests use this to exercise the splitting of meshes over the storage-binding
    /// limit). Each must be within the adapter's.
    pub limits: Option<wgpu::Limits>,
}

/// What an adapter is and offers, as far as glint relies on it.
#[derive(Debug, Clone)]
pub struct AdapterSummary {
    /// wgpu's description: name, backend, device type, driver.
    pub info: wgpu::AdapterInfo,
    /// The backend, as glint names it.
    pub backend: BackendChoice,
    /// The largest storage-buffer binding, bytes: a mesh's vertex arrays above it are split into chunks.
    pub max_storage_buffer_binding_size: u64,
    /// The largest buffer, bytes.
    pub max_buffer_size: u64,
    /// The largest texture side, texels: textures and images above it are refused.
    pub max_texture_dimension_2d: u32,
    /// Whether the adapter has timestamp queries (the GPU pass time in `FrameStats`).
    pub timestamp_queries: bool,
}

impl AdapterSummary {
    fn of(adapter: &wgpu::Adapter) -> Self {
        let limits = adapter.limits();
        let info = adapter.get_info();
        Self {
            backend: if info.backend == wgpu::Backend::Vulkan {
                BackendChoice::Vulkan
            } else {
                BackendChoice::Gl
            },
            info,
            max_storage_buffer_binding_size: limits.max_storage_buffer_binding_size,
            max_buffer_size: limits.max_buffer_size,
            max_texture_dimension_2d: limits.max_texture_dimension_2d,
            timestamp_queries: adapter.features().contains(wgpu::Features::TIMESTAMP_QUERY),
        }
    }
}

/// Every adapter `choice` can open, in no particular order (`Auto`: those of every backend it would try).
pub fn adapters(choice: BackendChoice) -> Vec<AdapterSummary> {
    choice
        .candidates()
        .into_iter()
        .flat_map(|backends| {
            let instance = instance(backends, None);
            pollster::block_on(instance.enumerate_adapters(backends))
                .iter()
                .map(AdapterSummary::of)
                .collect::<Vec<_>>()
        })
        .collect()
}

/// Why [`GpuContext::open`] picks the adapter it picks, in one sentence.
pub fn choice_rule(options: &ContextOptions) -> String {
    let backends = match options.backend {
        BackendChoice::Auto if wgpu::Backends::from_env().is_some() => "the backends WGPU_BACKEND names".to_string(),
        BackendChoice::Auto => "Vulkan where it has an adapter (the best-tested backend), else OpenGL".to_string(),
        named => format!("{} only, as asked", named.name()),
    };
    let kind = match options.preference {
        AdapterPreference::Cpu => "a CPU adapter first (reproducible results)",
        AdapterPreference::HighPerformance => "a discrete GPU first, then integrated, virtual and CPU ones",
    };
    format!("{backends}; among its adapters, {kind}")
}

/// A window system's display connection (winit's `OwnedDisplayHandle`), handed to every instance a context is
/// selected from: wgpu's OpenGL backend can present to a window only from an instance made with it.
type Display<'a> = &'a dyn Fn() -> Box<dyn wgpu::wgt::WgpuHasDisplayHandle>;

fn instance(backends: wgpu::Backends, display: Option<Display>) -> wgpu::Instance {
    let descriptor = match display {
        Some(display) => wgpu::InstanceDescriptor::new_with_display_handle(display()),
        None => wgpu::InstanceDescriptor::new_without_display_handle(),
    };
    wgpu::Instance::new(wgpu::InstanceDescriptor { backends, ..descriptor })
}

/// An open GPU device: what every renderer and target is created from.
pub struct GpuContext {
    /// The instance, which window surfaces are created from (`instance.create_surface(window)`).
    pub instance: wgpu::Instance,
    /// The adapter in use.
    pub adapter: wgpu::Adapter,
    /// The logical device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// Set by the device's lost callback.
    lost: Arc<AtomicBool>,
    limits: Option<wgpu::Limits>,
}

impl std::fmt::Debug for GpuContext {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let info = self.adapter.get_info();
        write!(
            f,
            "GpuContext({} on {:?}, {:?})",
            info.name, info.backend, info.device_type
        )
    }
}

impl GpuContext {
    /// Opens a device on the preferred adapter of the best backend present ([`BackendChoice::Auto`]). Fails with
    /// an installation hint where none exists.
    pub fn new(preference: AdapterPreference) -> Result<Self, RenderError> {
        Self::open(&ContextOptions {
            preference,
            ..ContextOptions::default()
        })
    }

    /// Opens a device as `options` say. wgpu's uncaptured errors are logged, not panicked on; operations check
    /// error scopes.
    pub fn open(options: &ContextOptions) -> Result<Self, RenderError> {
        Self::open_inner(options, None)
    }

    /// Opens a device as `options` say, on an instance connected to `display` (winit's
    /// `event_loop.owned_display_handle()`), for drawing into windows of that display: what the OpenGL backend
    /// needs to present (Vulkan presents either way).
    pub fn open_for_display<D>(options: &ContextOptions, display: D) -> Result<Self, RenderError>
    where
        D: wgpu::wgt::WgpuHasDisplayHandle + Clone,
    {
        let boxed = move || Box::new(display.clone()) as Box<dyn wgpu::wgt::WgpuHasDisplayHandle>;
        Self::open_inner(options, Some(&boxed))
    }

    fn open_inner(options: &ContextOptions, display: Option<Display>) -> Result<Self, RenderError> {
        let (instance, adapter) = select(options, display)?;
        let info = adapter.get_info();
        tracing::info!(adapter = %info.name, backend = ?info.backend, kind = ?info.device_type, "GPU adapter");
        let (device, queue, lost) = request_device(&adapter, options.limits.as_ref())?;
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
            lost,
            limits: options.limits.clone(),
        })
    }

    /// A new device on the same adapter and instance (so window surfaces made from the instance stay valid),
    /// with the same limits: what a renderer rebuilds on after its device was lost.
    pub fn reopen(&self) -> Result<Self, RenderError> {
        let (device, queue, lost) = request_device(&self.adapter, self.limits.as_ref())?;
        Ok(Self {
            instance: self.instance.clone(),
            adapter: self.adapter.clone(),
            device,
            queue,
            lost,
            limits: self.limits.clone(),
        })
    }

    /// True once the device is lost (destroyed, reset by the driver, or removed): nothing drawn on it shows any more.
    /// Polls the device first, which is where wgpu reports a loss.
    pub fn is_lost(&self) -> bool {
        let _ = self.device.poll(wgpu::PollType::Poll);
        self.lost.load(Ordering::Acquire)
    }

    /// The adapter's name, backend and kind, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), Vulkan, Cpu".
    pub fn describe(&self) -> String {
        let info = self.adapter.get_info();
        format!("{}, {:?}, {:?}", info.name, info.backend, info.device_type)
    }

    /// True when the adapter is a CPU implementation such as lavapipe. An application that renders on one does well
    /// to call [`crate::host_memory::retain_freed_memory`] at start-up, as the glint CLI does.
    pub fn is_cpu(&self) -> bool {
        self.adapter.get_info().device_type == wgpu::DeviceType::Cpu
    }
}

/// The instance and adapter `options` choose: the first backend in the choice's order that has an adapter, and
/// its best-ranked adapter.
fn select(options: &ContextOptions, display: Option<Display>) -> Result<(wgpu::Instance, wgpu::Adapter), RenderError> {
    for backends in options.backend.candidates() {
        let instance = instance(backends, display);
        let best = pollster::block_on(instance.enumerate_adapters(backends))
            .into_iter()
            .min_by_key(|a| rank(&a.get_info(), options.preference));
        if let Some(adapter) = best {
            return Ok((instance, adapter));
        }
    }
    Err(match options.backend {
        BackendChoice::Auto => RenderError::NoAdapter,
        named => RenderError::NoAdapterOn { backend: named.name() },
    })
}

/// The adapter [`GpuContext::open`] would open with `options`, without opening a device on it.
pub fn chosen_adapter(options: &ContextOptions) -> Result<AdapterSummary, RenderError> {
    select(options, None).map(|(_, adapter)| AdapterSummary::of(&adapter))
}

/// A device and queue on `adapter` with `limits` (else all the adapter offers), and the flag its lost callback sets.
fn request_device(
    adapter: &wgpu::Adapter,
    limits: Option<&wgpu::Limits>,
) -> Result<(wgpu::Device, wgpu::Queue, Arc<AtomicBool>), RenderError> {
    let descriptor = wgpu::DeviceDescriptor {
        label: Some("glint"),
        // Five storage buffers per vertex stage exceed the downlevel defaults; take what the adapter offers.
        required_limits: limits.cloned().unwrap_or_else(|| adapter.limits()),
        // GPU pass times where the adapter can measure them (lavapipe can).
        required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
        ..Default::default()
    };
    let (device, queue) = pollster::block_on(adapter.request_device(&descriptor)).map_err(|e| RenderError::Device {
        adapter: adapter.get_info().name,
        reason: e.to_string(),
    })?;
    device.on_uncaptured_error(Arc::new(|error| tracing::error!(%error, "uncaptured wgpu error")));
    let lost = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&lost);
    device.set_device_lost_callback(move |_reason, _message| flag.store(true, Ordering::Release));
    Ok((device, queue, lost))
}

/// Lower is better: Vulkan before other backends (where `WGPU_BACKEND` opened several at once), then the device
/// kind in the preferred order.
fn rank(info: &wgpu::AdapterInfo, preference: AdapterPreference) -> (u8, u8) {
    use wgpu::DeviceType::*;
    let backend = u8::from(info.backend != wgpu::Backend::Vulkan);
    let kind = match (preference, info.device_type) {
        (AdapterPreference::Cpu, Cpu) => 0,
        (AdapterPreference::Cpu, _) => 1,
        (AdapterPreference::HighPerformance, DiscreteGpu) => 0,
        (AdapterPreference::HighPerformance, IntegratedGpu) => 1,
        (AdapterPreference::HighPerformance, VirtualGpu | Other) => 2,
        (AdapterPreference::HighPerformance, Cpu) => 3,
    };
    (backend, kind)
}
