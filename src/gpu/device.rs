use std::sync::{Mutex, OnceLock};

use crate::{Error, Shaders};

const NO_ADAPTER_HELP: &str = "\
no GPU adapter found. On a machine without a GPU, install a software one:
  Debian/Ubuntu: apt-get install mesa-vulkan-drivers libvulkan1   (lavapipe, Vulkan)
                 apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri   (llvmpipe, GL)
then choose it with WGPU_BACKEND=vulkan or WGPU_BACKEND=gl if several are present.";

/// An opened adapter, device and queue, with a shader composer for kernels.
pub struct Gpu {
    adapter: wgpu::Adapter,
    pub(crate) device: wgpu::Device,
    pub(crate) queue: wgpu::Queue,
    pub(crate) shaders: Mutex<Shaders>,
    /// A device loss: permanent.
    lost: std::sync::Arc<Mutex<Option<String>>>,
    /// The first error raised outside an error scope since the last check: reported once.
    uncaptured: std::sync::Arc<Mutex<Option<String>>>,
}

impl Gpu {
    /// Opens an adapter the way wgpu's own tools do: backends from `WGPU_BACKEND`
    /// (`vulkan`, `gl`, `metal`, `dx12`), the first adapter whose name contains
    /// `WGPU_ADAPTER_NAME` (case-insensitive) if it is set, otherwise the default one
    /// (`WGPU_POWER_PREF` honoured). With none, an error that says how to install a software one.
    pub fn new() -> Result<Self, Error> {
        pollster::block_on(Self::open())
    }

    /// One `Gpu` per process, opened on first use: tests and sweeps share it.
    pub fn shared() -> Result<&'static Gpu, Error> {
        static SHARED: OnceLock<Result<Gpu, String>> = OnceLock::new();
        SHARED
            .get_or_init(|| Gpu::new().map_err(|e| e.to_string()))
            .as_ref()
            .map_err(|e| Error::NoAdapter(e.clone()))
    }

    async fn open() -> Result<Self, Error> {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let adapter = choose_adapter(&instance).await?;
        let info = adapter.get_info();
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("candela"),
                // Timestamps where the adapter has them, for the benchmarks' GPU clock.
                required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
                required_limits: adapter.limits(),
                ..Default::default()
            })
            .await
            .map_err(|e| Error::NoAdapter(format!("cannot open a device on {}: {e}", info.name)))?;
        let lost = std::sync::Arc::new(Mutex::new(None));
        let flag = lost.clone();
        device.set_device_lost_callback(move |reason, message| {
            if let Ok(mut slot) = flag.lock() {
                *slot = Some(format!("device lost ({reason:?}): {message}"));
            }
        });
        // Errors outside an error scope (scopes are per thread) would panic by default; keep the
        // first one so the next call returns it.
        let uncaptured = std::sync::Arc::new(Mutex::new(None));
        let slot = uncaptured.clone();
        device.on_uncaptured_error(std::sync::Arc::new(move |error: wgpu::Error| {
            if let Ok(mut slot) = slot.lock() {
                slot.get_or_insert_with(|| format!("uncaptured GPU error: {error}"));
            }
        }));
        Ok(Self {
            adapter,
            device,
            queue,
            shaders: Mutex::new(Shaders::new()?),
            lost,
            uncaptured,
        })
    }

    /// The adapter's name, backend, driver and type.
    pub fn adapter_info(&self) -> wgpu::AdapterInfo {
        self.adapter.get_info()
    }

    /// `name (backend, driver driver_info)`, for labelling every figure with where it came from.
    pub fn describe(&self) -> String {
        let info = self.adapter_info();
        let driver = [info.driver.as_str(), info.driver_info.as_str()]
            .iter()
            .filter(|s| !s.is_empty())
            .copied()
            .collect::<Vec<_>>()
            .join(" ");
        format!("{} ({:?}, {})", info.name, info.backend, driver)
    }

    /// Whether the device can write GPU timestamps (`Features::TIMESTAMP_QUERY`).
    pub fn has_timestamps(&self) -> bool {
        self.device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY)
    }

    /// The device, for your own pipelines.
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// The queue.
    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// Adds a composable module of your own, so kernels can call its functions.
    pub fn add_module(&self, file_path: &str, source: &str) -> Result<(), Error> {
        self.shaders
            .lock()
            .map_err(|_| Error::Gpu("the shader composer was poisoned by a panic".into()))?
            .add_module(file_path, source)
    }

    /// Waits for the work submitted so far, then maps the first `bytes` of `buffer` (which must
    /// have `MAP_READ` usage and be unmapped) and returns them; the buffer is unmapped again.
    pub fn read_buffer(&self, buffer: &wgpu::Buffer, bytes: u64) -> Result<Vec<u8>, Error> {
        let slice = buffer.slice(..bytes);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| Error::Gpu(format!("waiting for the GPU: {e}")))?;
        self.check_lost()?;
        rx.recv()
            .map_err(|_| Error::Gpu("the readback was dropped".into()))?
            .map_err(|e| Error::Gpu(format!("mapping the results: {e}")))?;
        let data = slice
            .get_mapped_range()
            .map_err(|e| Error::Gpu(format!("reading the results: {e}")))?
            .to_vec();
        buffer.unmap();
        Ok(data)
    }

    /// A device loss (for good) or an uncaptured error since the last check (once), as an `Err`.
    pub(crate) fn check_lost(&self) -> Result<(), Error> {
        if let Some(message) = self.lost.lock().ok().and_then(|slot| slot.clone()) {
            return Err(Error::Gpu(message));
        }
        match self.uncaptured.lock().ok().and_then(|mut slot| slot.take()) {
            Some(message) => Err(Error::Gpu(message)),
            None => Ok(()),
        }
    }
}

async fn choose_adapter(instance: &wgpu::Instance) -> Result<wgpu::Adapter, Error> {
    let adapters = instance.enumerate_adapters(wgpu::Backends::all()).await;
    if let Ok(wanted) = std::env::var("WGPU_ADAPTER_NAME") {
        let wanted_lower = wanted.to_lowercase();
        let names: Vec<String> = adapters.iter().map(|a| a.get_info().name).collect();
        return adapters
            .into_iter()
            .find(|a| a.get_info().name.to_lowercase().contains(&wanted_lower))
            .ok_or_else(|| {
                Error::NoAdapter(format!(
                    "WGPU_ADAPTER_NAME={wanted} matches no adapter; found: {}",
                    if names.is_empty() {
                        "none".to_string()
                    } else {
                        names.join(", ")
                    }
                ))
            });
    }
    instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::from_env().unwrap_or_default(),
            ..Default::default()
        })
        .await
        .map_err(|e| Error::NoAdapter(format!("{NO_ADAPTER_HELP}\n(wgpu: {e})")))
}
