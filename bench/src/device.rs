//! Where the benchmark's kernels run: a wgpu adapter, or a browser's WebGPU through a page of
//! the benchmark's own (`device/page.html`) that creates the same buffers, pipelines and bind
//! groups on the browser's device when this process asks, and times the same passes there.
//!
//! The harness speaks to both through [`Device`]: buffers, pipelines and bind groups are
//! handles, and a handle of the page's is freed there once its last clone is dropped here.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::{Duration, Instant};

use candela::Error;
use candela::gpu::Gpu;

/// The page that runs the kernels in the browser.
const PAGE: &str = include_str!("device/page.html");

/// Which bind-group layout a kernel is built for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Bindings {
    /// Inputs, results and the uniform (bindings 0-2).
    Plain,
    /// Those, the material table (3) and the classification's counts and offsets (4), indirect
    /// dispatch sizes (5) and lists (6): `bench/wgsl/material.wgsl`.
    Classes,
    /// Inputs, results and the uniform, the lights (3: a uniform, or with `storage` a
    /// read-only storage buffer) and the per-vertex program's vertex colours (4):
    /// `bench/wgsl/lights.wgsl`, `bench/wgsl/attenuation.wgsl`.
    Lights { storage: bool },
}

impl Bindings {
    /// The page's name for the layout.
    fn name(self) -> &'static str {
        match self {
            Bindings::Plain => "plain",
            Bindings::Classes => "classes",
            Bindings::Lights { storage: false } => "lights-uniform",
            Bindings::Lights { storage: true } => "lights-storage",
        }
    }
}

/// How a sample's time is read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Clock {
    /// GPU timestamps at the start and end of the compute pass; `period_ns` per tick.
    Timestamps {
        /// Nanoseconds per timestamp tick (`Queue::get_timestamp_period`).
        period_ns: f32,
    },
    /// The wall clock from submit to the GPU being idle (in a browser, until
    /// `onSubmittedWorkDone` resolves).
    Wall,
}

/// What the harness needs to know of the adapter.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Adapter {
    /// The adapter's name, backend and driver.
    pub described: String,
    /// Its name alone.
    pub name: String,
    /// `Vulkan`, `Gl`, ..., or `WebGPU`.
    pub backend: String,
    /// `Cpu`, `DiscreteGpu`, ...
    pub device_type: wgpu::DeviceType,
}

/// An id of the page's, freed there when the last clone is dropped.
pub(crate) struct PageId {
    id: u32,
    freed: Rc<RefCell<Vec<u32>>>,
}

impl Drop for PageId {
    fn drop(&mut self) {
        self.freed.borrow_mut().push(self.id);
    }
}

/// A buffer.
#[derive(Clone)]
pub(crate) enum Buffer {
    Wgpu(wgpu::Buffer),
    Page(Rc<PageId>),
}

/// A compute pipeline and the layout it was built for.
#[derive(Clone)]
pub(crate) enum Pipeline {
    Wgpu(wgpu::ComputePipeline),
    Page(Rc<PageId>),
}

/// A bind group. The page's holds its buffers, so that they are destroyed there only after
/// the group is gone, as wgpu keeps them alive.
pub(crate) enum Group {
    Wgpu(wgpu::BindGroup),
    Page {
        id: Rc<PageId>,
        /// Held, never read: dropping the group releases them.
        _buffers: Vec<Buffer>,
    },
}

/// How one dispatch is sized.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Size {
    /// Workgroups in x and y.
    Groups(u32, u32),
    /// The sizes at this byte offset of the program's indirect buffer.
    Indirect(u64),
}

/// One dispatch of a timed pass.
pub(crate) struct Pass<'a> {
    pub pipeline: &'a Pipeline,
    pub group: &'a Group,
    pub size: Size,
}

struct Timestamps {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
}

struct WgpuDevice<'g> {
    gpu: &'g Gpu,
    layouts: Vec<(Bindings, wgpu::BindGroupLayout, wgpu::PipelineLayout)>,
    timestamps: Option<Timestamps>,
}

struct PageDevice {
    driver: candela::browser::Driver,
    next: u32,
    freed: Rc<RefCell<Vec<u32>>>,
    binding_limit: u64,
}

enum Inner<'g> {
    Wgpu(WgpuDevice<'g>),
    Page(RefCell<PageDevice>),
}

/// A wgpu adapter or a browser's device, with the benchmark's bind-group layouts and its clock.
pub(crate) struct Device<'g> {
    inner: Inner<'g>,
    pub adapter: Adapter,
    pub clock: Clock,
}

const LAYOUTS: [Bindings; 4] = [
    Bindings::Plain,
    Bindings::Classes,
    Bindings::Lights { storage: false },
    Bindings::Lights { storage: true },
];

impl<'g> Device<'g> {
    /// The wgpu adapter `gpu`, timed by its timestamps where it has them.
    pub fn wgpu(gpu: &'g Gpu) -> Device<'g> {
        let device = gpu.device();
        let entry = |binding, ty| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        use wgpu::BufferBindingType as T;
        let layouts = LAYOUTS
            .iter()
            .map(|&bindings| {
                let mut entries = vec![
                    entry(0, T::Storage { read_only: true }),
                    entry(1, T::Storage { read_only: false }),
                    entry(2, T::Uniform),
                ];
                match bindings {
                    Bindings::Plain => {}
                    Bindings::Classes => entries.extend([
                        entry(3, T::Storage { read_only: true }),
                        entry(4, T::Storage { read_only: false }),
                        entry(5, T::Storage { read_only: false }),
                        entry(6, T::Storage { read_only: false }),
                    ]),
                    Bindings::Lights { storage } => entries.extend([
                        entry(
                            3,
                            if storage {
                                T::Storage { read_only: true }
                            } else {
                                T::Uniform
                            },
                        ),
                        entry(4, T::Storage { read_only: false }),
                    ]),
                }
                let label = Some(bindings.name());
                let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label,
                    entries: &entries,
                });
                let pipeline = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label,
                    bind_group_layouts: &[Some(&layout)],
                    immediate_size: 0,
                });
                (bindings, layout, pipeline)
            })
            .collect();
        let (clock, timestamps) = if gpu.has_timestamps() {
            let buffer = |label, usage| {
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some(label),
                    size: 16,
                    usage,
                    mapped_at_creation: false,
                })
            };
            use wgpu::BufferUsages as B;
            let timestamps = Timestamps {
                set: device.create_query_set(&wgpu::QuerySetDescriptor {
                    label: Some("candela bench"),
                    ty: wgpu::QueryType::Timestamp,
                    count: 2,
                }),
                resolve: buffer("candela timestamps", B::QUERY_RESOLVE | B::COPY_SRC),
                readback: buffer("candela timestamps readback", B::MAP_READ | B::COPY_DST),
            };
            let period_ns = gpu.queue().get_timestamp_period();
            (Clock::Timestamps { period_ns }, Some(timestamps))
        } else {
            (Clock::Wall, None)
        };
        let info = gpu.adapter_info();
        Device {
            inner: Inner::Wgpu(WgpuDevice {
                gpu,
                layouts,
                timestamps,
            }),
            adapter: Adapter {
                described: gpu.describe(),
                name: info.name.clone(),
                backend: format!("{:?}", info.backend),
                device_type: info.device_type,
            },
            clock,
        }
    }

    /// The WebGPU of `browser`, through the benchmark's page: the adapter it is given, its
    /// timestamps where it offers `timestamp-query`, else the wall clock around
    /// `onSubmittedWorkDone`.
    pub fn browser(browser: &candela::browser::Browser) -> Result<Device<'static>, Error> {
        let mut driver = browser.drive(candela::browser::with_adapter_js(PAGE))?;
        let reply = driver.call(r#"{"op":"init"}"#, &[])?;
        let info: serde_json::Value = serde_json::from_slice(&reply).map_err(|e| {
            Error::Browser(format!(
                "the page's init reply is no JSON ({e}): {}",
                String::from_utf8_lossy(&reply)
            ))
        })?;
        let missing =
            |name: &str| Error::Browser(format!("the page's init reply has no `{name}`: {info}"));
        let text = |name: &str| {
            info[name]
                .as_str()
                .map(str::to_string)
                .ok_or_else(|| missing(name))
        };
        let flag = |name: &str| info[name].as_bool().ok_or_else(|| missing(name));
        let described = text("adapter")?;
        let name = text("name")?;
        let cpu = flag("cpu")?;
        let timestamps = flag("timestamps")?;
        let binding_limit = info["bindingLimit"]
            .as_u64()
            .ok_or_else(|| missing("bindingLimit"))?;
        Ok(Device {
            inner: Inner::Page(RefCell::new(PageDevice {
                driver,
                next: 0,
                freed: Rc::new(RefCell::new(Vec::new())),
                binding_limit,
            })),
            adapter: Adapter {
                described,
                name,
                backend: "WebGPU".into(),
                device_type: if cpu {
                    wgpu::DeviceType::Cpu
                } else {
                    wgpu::DeviceType::Other
                },
            },
            clock: if timestamps {
                Clock::Timestamps { period_ns: 1.0 }
            } else {
                Clock::Wall
            },
        })
    }

    /// The largest buffer one binding of this adapter can hold, in bytes.
    pub fn binding_limit(&self) -> u64 {
        match &self.inner {
            Inner::Wgpu(w) => {
                let limits = w.gpu.device().limits();
                limits
                    .max_storage_buffer_binding_size
                    .min(limits.max_buffer_size)
            }
            Inner::Page(p) => p.borrow().binding_limit,
        }
    }

    /// Builds the compute pipeline (entry point `main`) of `composed` for `bindings`: from its
    /// naga module, or with `as_text` (and always in a browser) from its WGSL text. The time
    /// pipeline creation took.
    pub fn pipeline(
        &self,
        label: &str,
        composed: candela::Composed,
        as_text: bool,
        bindings: Bindings,
    ) -> Result<(Pipeline, Duration), Error> {
        match &self.inner {
            Inner::Wgpu(w) => {
                let device = w.gpu.device();
                let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
                let start = Instant::now();
                let source = if as_text {
                    wgpu::ShaderSource::Wgsl(composed.wgsl.into())
                } else {
                    wgpu::ShaderSource::Naga(std::borrow::Cow::Owned(composed.module))
                };
                let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(label),
                    source,
                });
                let layout = w.layout(bindings);
                let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(label),
                    layout: Some(&layout.2),
                    module: &module,
                    entry_point: Some("main"),
                    compilation_options: Default::default(),
                    cache: None,
                });
                let build = start.elapsed();
                if let Some(e) = pollster::block_on(scope.pop()) {
                    return Err(Error::Gpu(format!("benchmark kernel {label}: {e}")));
                }
                Ok((Pipeline::Wgpu(pipeline), build))
            }
            Inner::Page(p) => {
                let mut p = p.borrow_mut();
                let id = p.id();
                let message = format!(
                    r#"{{"op":"pipeline","id":{},"label":{},"layout":"{}"}}"#,
                    id.id,
                    json_string(label),
                    bindings.name()
                );
                let reply = p
                    .call(&message, composed.wgsl.as_bytes())
                    .map_err(|e| Error::Gpu(format!("benchmark kernel {label}: {e}")))?;
                let ms: f64 = String::from_utf8_lossy(&reply)
                    .trim()
                    .parse()
                    .unwrap_or(0.0);
                Ok((
                    Pipeline::Page(Rc::new(id)),
                    Duration::from_secs_f64(ms.max(0.0) * 1e-3),
                ))
            }
        }
    }

    /// A buffer of at least `size` bytes (whole vec4s) for `usage`, holding `contents` where
    /// given.
    pub fn buffer(
        &self,
        label: &str,
        size: u64,
        usage: wgpu::BufferUsages,
        contents: Option<&[u8]>,
    ) -> Result<Buffer, Error> {
        let size = size
            .max(contents.map_or(0, |c| c.len() as u64))
            .next_multiple_of(16)
            .max(16);
        match &self.inner {
            Inner::Wgpu(w) => {
                let device = w.gpu.device();
                Ok(Buffer::Wgpu(match contents {
                    Some(bytes) => {
                        let mut padded = bytes.to_vec();
                        padded.resize(size as usize, 0);
                        wgpu::util::DeviceExt::create_buffer_init(
                            device,
                            &wgpu::util::BufferInitDescriptor {
                                label: Some(label),
                                contents: &padded,
                                usage,
                            },
                        )
                    }
                    None => device.create_buffer(&wgpu::BufferDescriptor {
                        label: Some(label),
                        size,
                        usage,
                        mapped_at_creation: false,
                    }),
                }))
            }
            Inner::Page(p) => {
                let mut p = p.borrow_mut();
                let id = p.id();
                let message = format!(
                    r#"{{"op":"buffer","id":{},"size":{size},"usage":{},"filled":{}}}"#,
                    id.id,
                    usage.bits(),
                    contents.is_some()
                );
                p.call(&message, contents.unwrap_or(&[]))?;
                Ok(Buffer::Page(Rc::new(id)))
            }
        }
    }

    /// A bind group of `buffers` at bindings 0, 1, ... of the layout for `bindings`.
    pub fn group(&self, bindings: Bindings, buffers: &[&Buffer]) -> Result<Group, Error> {
        match &self.inner {
            Inner::Wgpu(w) => {
                let buffers: Vec<&wgpu::Buffer> = buffers
                    .iter()
                    .map(|b| match b {
                        Buffer::Wgpu(b) => Ok(b),
                        Buffer::Page(_) => Err(mixed()),
                    })
                    .collect::<Result<_, _>>()?;
                let layout = &w.layout(bindings).1;
                Ok(Group::Wgpu(candela::gpu::bind_buffers(
                    w.gpu.device(),
                    layout,
                    "candela bench",
                    &buffers,
                )))
            }
            Inner::Page(p) => {
                let ids: Vec<String> = buffers
                    .iter()
                    .map(|b| match b {
                        Buffer::Page(id) => Ok(id.id.to_string()),
                        Buffer::Wgpu(_) => Err(mixed()),
                    })
                    .collect::<Result<_, _>>()?;
                let mut p = p.borrow_mut();
                let id = p.id();
                let message = format!(
                    r#"{{"op":"group","id":{},"layout":"{}","buffers":[{}]}}"#,
                    id.id,
                    bindings.name(),
                    ids.join(",")
                );
                p.call(&message, &[])?;
                Ok(Group::Page {
                    id: Rc::new(id),
                    _buffers: buffers.iter().map(|&b| b.clone()).collect(),
                })
            }
        }
    }

    /// Seconds for `reps` runs of `passes`, one after another in one compute pass (`indirect`
    /// holds the sizes of the indirect ones), and whether the wall clock stood in for
    /// timestamps that were not usable.
    pub fn time(
        &self,
        passes: &[Pass<'_>],
        indirect: Option<&Buffer>,
        reps: u32,
    ) -> Result<(f64, bool), Error> {
        match &self.inner {
            Inner::Wgpu(w) => w.time(passes, indirect, reps, self.clock),
            Inner::Page(p) => {
                let ids = |h: &Rc<PageId>| h.id;
                let steps: Vec<String> = passes
                    .iter()
                    .map(|pass| {
                        let (Pipeline::Page(pipeline), Group::Page { id: group, .. }) =
                            (pass.pipeline, pass.group)
                        else {
                            return Err(mixed());
                        };
                        let size = match pass.size {
                            Size::Groups(x, y) => format!(r#""x":{x},"y":{y}"#),
                            Size::Indirect(offset) => format!(r#""offset":{offset}"#),
                        };
                        Ok(format!(
                            r#"{{"pipeline":{},"group":{},{size}}}"#,
                            ids(pipeline),
                            ids(group)
                        ))
                    })
                    .collect::<Result<_, _>>()?;
                let indirect = match indirect {
                    Some(Buffer::Page(id)) => id.id.to_string(),
                    Some(Buffer::Wgpu(_)) => return Err(mixed()),
                    None => "null".into(),
                };
                let message = format!(
                    r#"{{"op":"time","reps":{},"indirect":{indirect},"steps":[{}]}}"#,
                    reps.max(1),
                    steps.join(",")
                );
                let reply = p.borrow_mut().call(&message, &[])?;
                let text = String::from_utf8_lossy(&reply);
                let (seconds, fallback) = text.trim().split_once(' ').unwrap_or((text.trim(), "0"));
                let seconds: f64 = seconds
                    .parse()
                    .map_err(|_| Error::Browser(format!("the page timed a pass as `{text}`")))?;
                Ok((seconds, fallback == "1"))
            }
        }
    }

    /// Zeroes `buffer`.
    pub fn clear(&self, buffer: &Buffer) -> Result<(), Error> {
        match (&self.inner, buffer) {
            (Inner::Wgpu(w), Buffer::Wgpu(b)) => {
                let mut encoder = w.gpu.device().create_command_encoder(&Default::default());
                encoder.clear_buffer(b, 0, None);
                w.gpu.queue().submit([encoder.finish()]);
                Ok(())
            }
            (Inner::Page(p), Buffer::Page(id)) => {
                p.borrow_mut()
                    .call(&format!(r#"{{"op":"clear","id":{}}}"#, id.id), &[])?;
                Ok(())
            }
            _ => Err(mixed()),
        }
    }

    /// The first `bytes` bytes of `buffer` (a storage buffer that can be copied from).
    pub fn read(&self, buffer: &Buffer, staging: &Buffer, bytes: u64) -> Result<Vec<u8>, Error> {
        match (&self.inner, buffer, staging) {
            (Inner::Wgpu(w), Buffer::Wgpu(b), Buffer::Wgpu(s)) => {
                let mut encoder = w.gpu.device().create_command_encoder(&Default::default());
                encoder.copy_buffer_to_buffer(b, 0, s, 0, bytes);
                w.gpu.queue().submit([encoder.finish()]);
                w.gpu.read_buffer(s, bytes.max(4))
            }
            (Inner::Page(p), Buffer::Page(b), Buffer::Page(s)) => p.borrow_mut().call(
                &format!(
                    r#"{{"op":"read","id":{},"staging":{},"bytes":{bytes}}}"#,
                    b.id, s.id
                ),
                &[],
            ),
            _ => Err(mixed()),
        }
    }

    /// Ends a browser's session (a wgpu adapter has none): its error, if it had one.
    pub fn close(self) -> Result<(), Error> {
        match self.inner {
            Inner::Wgpu(_) => Ok(()),
            Inner::Page(p) => p.into_inner().driver.close(),
        }
    }
}

impl WgpuDevice<'_> {
    fn layout(
        &self,
        bindings: Bindings,
    ) -> &(Bindings, wgpu::BindGroupLayout, wgpu::PipelineLayout) {
        self.layouts
            .iter()
            .find(|l| l.0 == bindings)
            .unwrap_or(&self.layouts[0])
    }

    fn time(
        &self,
        passes: &[Pass<'_>],
        indirect: Option<&Buffer>,
        reps: u32,
        clock: Clock,
    ) -> Result<(f64, bool), Error> {
        let device = self.gpu.device();
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut encoder = device.create_command_encoder(&Default::default());
        let writes = self
            .timestamps
            .as_ref()
            .map(|t| wgpu::ComputePassTimestampWrites {
                query_set: &t.set,
                beginning_of_pass_write_index: Some(0),
                end_of_pass_write_index: Some(1),
            });
        let indirect = match indirect {
            Some(Buffer::Wgpu(b)) => Some(b),
            Some(Buffer::Page(_)) => return Err(mixed()),
            None => None,
        };
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("candela bench"),
                timestamp_writes: writes,
            });
            for _ in 0..reps.max(1) {
                for step in passes {
                    let (Pipeline::Wgpu(pipeline), Group::Wgpu(group)) =
                        (step.pipeline, step.group)
                    else {
                        return Err(mixed());
                    };
                    pass.set_pipeline(pipeline);
                    pass.set_bind_group(0, group, &[]);
                    match (step.size, indirect) {
                        (Size::Groups(x, y), _) => pass.dispatch_workgroups(x, y, 1),
                        (Size::Indirect(offset), Some(args)) => {
                            pass.dispatch_workgroups_indirect(args, offset);
                        }
                        (Size::Indirect(_), None) => {}
                    }
                }
            }
        }
        if let Some(t) = &self.timestamps {
            encoder.resolve_query_set(&t.set, 0..2, &t.resolve, 0);
            encoder.copy_buffer_to_buffer(&t.resolve, 0, &t.readback, 0, 16);
        }
        let start = Instant::now();
        self.gpu.queue().submit([encoder.finish()]);
        let ticks = match &self.timestamps {
            Some(t) => {
                let ticks: Vec<u64> =
                    bytemuck::pod_collect_to_vec(&self.gpu.read_buffer(&t.readback, 16)?);
                Some([ticks[0], ticks[1]])
            }
            None => {
                device
                    .poll(wgpu::PollType::wait_indefinitely())
                    .map_err(|e| Error::Gpu(format!("waiting for the GPU: {e}")))?;
                None
            }
        };
        let wall = start.elapsed().as_secs_f64();
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu(format!("timing a benchmark kernel: {e}")));
        }
        Ok(match (clock, ticks) {
            (Clock::Timestamps { period_ns }, Some([begin, end])) if end > begin => {
                ((end - begin) as f64 * f64::from(period_ns) * 1e-9, false)
            }
            // A driver that writes no usable timestamps: the wall clock is still a bound, and
            // the report counts how often it served.
            (Clock::Timestamps { .. }, _) => (wall, true),
            (Clock::Wall, _) => (wall, false),
        })
    }
}

impl PageDevice {
    /// The next id, for a handle made by the next call.
    fn id(&mut self) -> PageId {
        self.next += 1;
        PageId {
            id: self.next,
            freed: self.freed.clone(),
        }
    }

    /// `message` with the ids dropped since the last call, so the page frees them first.
    fn call(&mut self, message: &str, payload: &[u8]) -> Result<Vec<u8>, Error> {
        let freed: Vec<String> = self
            .freed
            .borrow_mut()
            .drain(..)
            .map(|id| id.to_string())
            .collect();
        let message = match message.strip_suffix('}') {
            Some(open) if !freed.is_empty() => format!(r#"{open},"free":[{}]}}"#, freed.join(",")),
            _ => message.to_string(),
        };
        self.driver.call(&message, payload)
    }
}

/// A handle of one device given to the other.
fn mixed() -> Error {
    Error::Input("a benchmark handle of one device was given to another".into())
}

/// `text` as a JSON string.
fn json_string(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
