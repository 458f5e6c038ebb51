//! Getting a device without a window: for the command line and the tests.

use crate::render::error::RenderError;

/// Features the renderer uses when the adapter has them; none is required.
pub fn optional_features() -> wgpu::Features {
    wgpu::Features::TIMESTAMP_QUERY
        | wgpu::Features::TIMESTAMP_QUERY_INSIDE_ENCODERS
        | wgpu::Features::PIPELINE_STATISTICS_QUERY
        | wgpu::Features::POLYGON_MODE_LINE
}

/// A device and queue with the adapter they came from.
pub struct GpuContext {
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
}

impl GpuContext {
    /// Picks the adapter the usual wgpu variables select (`WGPU_BACKEND`, `WGPU_ADAPTER_NAME`,
    /// `WGPU_POWER_PREF`), else the default one.
    pub fn headless() -> Result<Self, RenderError> {
        pollster::block_on(Self::headless_async())
    }

    async fn headless_async() -> Result<Self, RenderError> {
        let descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        let backends = descriptor.backends;
        let instance = wgpu::Instance::new(descriptor);
        let no_adapter = || RenderError::NoAdapter {
            backends: backend_names(backends),
        };
        let adapter = match std::env::var("WGPU_ADAPTER_NAME") {
            Ok(wanted) => {
                let wanted = wanted.to_lowercase();
                instance
                    .enumerate_adapters(backends)
                    .await
                    .into_iter()
                    .find(|a| a.get_info().name.to_lowercase().contains(&wanted))
                    .ok_or_else(no_adapter)?
            }
            Err(_) => instance
                .request_adapter(&wgpu::RequestAdapterOptions {
                    power_preference: wgpu::PowerPreference::from_env().unwrap_or_default(),
                    compatible_surface: None,
                    ..Default::default()
                })
                .await
                .map_err(|_| no_adapter())?,
        };
        let info = adapter.get_info();
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("shadelab::headless_device"),
                required_features: adapter.features() & optional_features(),
                required_limits: adapter.limits(),
                ..Default::default()
            })
            .await
            .map_err(|source| RenderError::RequestDevice {
                adapter: describe_adapter(&info),
                source,
            })?;
        Ok(Self {
            adapter,
            device,
            queue,
        })
    }

    /// Checks that the backends the environment allows have at least one adapter, without
    /// making a device: the window calls this before opening, so it can fail with one sentence.
    pub fn probe() -> Result<(), RenderError> {
        let descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        let backends = descriptor.backends;
        let instance = wgpu::Instance::new(descriptor);
        if pollster::block_on(instance.enumerate_adapters(backends)).is_empty() {
            return Err(RenderError::NoAdapter {
                backends: backend_names(backends),
            });
        }
        Ok(())
    }

    /// "llvmpipe (LLVM 15.0.6, 256 bits) (Vulkan)"
    pub fn adapter_description(&self) -> String {
        describe_adapter(&self.adapter.get_info())
    }

    /// The adapter with its driver and version ([`super::driver::driver_line`]).
    pub fn driver_line(&self) -> String {
        super::driver::driver_line(&self.adapter.get_info())
    }

    /// What the user should know about this driver, if it has a known problem.
    pub fn driver_warning(&self) -> Option<String> {
        super::driver::driver_warning(&self.adapter.get_info())
    }
}

/// The graphics API behind `info`, as a user names it ("WebGPU", "WebGL2", "Vulkan").
pub fn backend_label(info: &wgpu::AdapterInfo) -> &'static str {
    match info.backend {
        wgpu::Backend::BrowserWebGpu => "WebGPU",
        wgpu::Backend::Gl => crate::platform::host::GL_BACKEND,
        wgpu::Backend::Vulkan => "Vulkan",
        wgpu::Backend::Metal => "Metal",
        wgpu::Backend::Dx12 => "Direct3D 12",
        wgpu::Backend::Noop => "no GPU",
    }
}

pub fn describe_adapter(info: &wgpu::AdapterInfo) -> String {
    // A browser's WebGPU may keep the adapter's name from the page.
    let name = if info.name.is_empty() {
        "an unnamed adapter"
    } else {
        &info.name
    };
    format!("{name} ({:?})", info.backend)
}

fn backend_names(backends: wgpu::Backends) -> String {
    let names: Vec<String> = backends
        .iter_names()
        .map(|(name, _)| name.to_lowercase())
        .collect();
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}
