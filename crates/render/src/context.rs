//! The wgpu instance, adapter, device and queue.

use std::sync::Arc;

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
    /// Opens a device on the preferred adapter among Vulkan and GL ones (or the backends `WGPU_BACKEND` names). Fails with an installation hint where
    /// none exists. wgpu's uncaptured errors are logged, not panicked on; operations check error scopes.
    pub fn new(preference: AdapterPreference) -> Result<Self, RenderError> {
        // Vulkan and GL unless the standard WGPU_BACKEND variable says otherwise.
        let descriptor = wgpu::InstanceDescriptor {
            backends: wgpu::Backends::VULKAN | wgpu::Backends::GL,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        }
        .with_env();
        let instance = wgpu::Instance::new(descriptor);
        let adapters = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::all()));
        let adapter = adapters
            .into_iter()
            .min_by_key(|a| rank(&a.get_info(), preference))
            .ok_or(RenderError::NoAdapter)?;
        let info = adapter.get_info();
        tracing::info!(adapter = %info.name, backend = ?info.backend, kind = ?info.device_type, "GPU adapter");
        let descriptor = wgpu::DeviceDescriptor {
            label: Some("glint"),
            // Five storage buffers per vertex stage exceed the downlevel defaults; take what the adapter offers.
            required_limits: adapter.limits(),
            // GPU pass times where the adapter can measure them (lavapipe can).
            required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
            ..Default::default()
        };
        let (device, queue) =
            pollster::block_on(adapter.request_device(&descriptor)).map_err(|e| RenderError::Device {
                adapter: info.name.clone(),
                reason: e.to_string(),
            })?;
        device.on_uncaptured_error(Arc::new(|error| tracing::error!(%error, "uncaptured wgpu error")));
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
        })
    }

    /// The adapter's name, backend and kind, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), Vulkan, Cpu".
    pub fn describe(&self) -> String {
        let info = self.adapter.get_info();
        format!("{}, {:?}, {:?}", info.name, info.backend, info.device_type)
    }

    /// True when the adapter is a CPU implementation such as lavapipe.
    pub fn is_cpu(&self) -> bool {
        self.adapter.get_info().device_type == wgpu::DeviceType::Cpu
    }
}

/// Lower is better: Vulkan before GL, then by device kind in the preferred order.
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
