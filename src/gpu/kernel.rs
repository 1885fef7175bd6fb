use std::borrow::Cow;
use std::fmt::Write as _;

use naga_oil::compose::ShaderDefValue;

use super::{ArgType, Gpu, MAX_GROUPS_PER_DIM, WORKGROUP, dispatch_size};
use crate::Error;

/// Bytes per buffer per chunk: large enough to keep the GPU busy, small enough for any adapter.
const CHUNK_BYTES: u64 = 32 << 20;

/// Which composer turns a kernel and candela's modules into one shader: naga_oil, from the
/// modules in `wgsl/`, or wesl, from the package generated from them ([`crate::wesl`], which
/// needs the feature `wesl`). Both must give the same results: `candela verify --composer wesl`
/// checks the second against the same twins and bounds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum Composer {
    /// naga_oil, as [`crate::Shaders`] composes.
    #[default]
    NagaOil,
    /// wesl, as [`crate::wesl::compose`] compiles (an error without the feature `wesl`). It
    /// sees candela's package only, not modules added with [`Gpu::add_module`].
    Wesl,
}

impl Composer {
    /// The composer's name as `candela verify --composer` takes it: `naga_oil` or `wesl`.
    pub fn name(self) -> &'static str {
        match self {
            Composer::NagaOil => "naga_oil",
            Composer::Wesl => "wesl",
        }
    }
}

impl std::str::FromStr for Composer {
    type Err = String;

    /// `naga_oil` (or `naga-oil`) or `wesl`.
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "naga_oil" | "naga-oil" => Ok(Composer::NagaOil),
            "wesl" => Ok(Composer::Wesl),
            _ => Err(format!("unknown composer `{s}`: naga_oil or wesl")),
        }
    }
}

/// A WGSL function to call once per element: its full path, argument types and result type.
#[derive(Clone, Debug, PartialEq)]
pub struct Call {
    /// The function's full path, e.g. `candela::specular::phong`.
    pub function: String,
    /// Argument types, in order.
    pub args: Vec<ArgType>,
    /// The result's type.
    pub ret: ArgType,
    /// Shader defs for composing the kernel.
    pub defs: Vec<(String, ShaderDefValue)>,
    /// Buffers that the function reads as module-scope variables (`candela::light_list`'s
    /// list), the same for every element.
    pub bindings: Vec<Binding>,
    /// The composer that builds the kernel.
    pub composer: Composer,
}

/// A buffer bound for a whole run, read by the called function as a module-scope variable: its
/// group (not 0, which is the kernel's own), its binding, its address space and its bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Binding {
    /// The bind group, 1 to 3.
    pub group: u32,
    /// The binding in the group.
    pub binding: u32,
    /// A uniform buffer rather than a read-only storage buffer.
    pub uniform: bool,
    /// The buffer's contents.
    pub bytes: Vec<u8>,
}

impl Call {
    /// A call without shader defs.
    pub fn new(function: &str, args: impl IntoIterator<Item = ArgType>, ret: ArgType) -> Self {
        Self {
            function: function.to_string(),
            args: args.into_iter().collect(),
            ret,
            defs: Vec::new(),
            bindings: Vec::new(),
            composer: Composer::NagaOil,
        }
    }

    /// The same call with its kernel built by `composer`.
    pub fn with_composer(mut self, composer: Composer) -> Self {
        self.composer = composer;
        self
    }

    /// The same call with `binding` bound for the run (see [`Binding`]).
    pub fn with_binding(mut self, binding: Binding) -> Self {
        self.bindings.push(binding);
        self
    }

    /// The same call composed with these shader defs.
    pub fn with_defs(mut self, defs: Vec<(String, ShaderDefValue)>) -> Self {
        self.defs = defs;
        self
    }

    /// f32s per input element.
    pub fn input_floats(&self) -> usize {
        self.args.iter().map(ArgType::floats).sum()
    }

    /// The generated compute shader: each invocation reads one element's arguments, calls the
    /// function, and writes its result. It is WGSL with imports in the composer's form
    /// (naga_oil's `#import m as m0`, WESL's `import m as m0;`); the rest is the same text.
    pub fn kernel_source(&self) -> Result<String, Error> {
        let mut paths = vec![self.function.as_str()];
        for arg in &self.args {
            arg.paths(&mut paths)?;
        }
        if self.input_floats() == 0 {
            return Err(Error::Input(format!(
                "{} takes no arguments: a kernel runs once per input element, so it needs at least one",
                self.function
            )));
        }
        let aliases = Aliases::new(&paths)?;
        let mut src = String::new();
        for (module, alias) in &aliases.0 {
            let _ = match self.composer {
                Composer::NagaOil => writeln!(src, "#import {module} as {alias}"),
                Composer::Wesl => writeln!(src, "import {module} as {alias};"),
            };
        }
        let mut at = 0;
        let args: Vec<String> = self
            .args
            .iter()
            .map(|a| a.expr(&aliases, &mut at))
            .collect();
        let (inputs, outputs) = (self.input_floats(), self.ret.floats());
        let _ = write!(
            src,
            "
struct Chunk {{ count: u32, row: u32 }}
@group(0) @binding(0) var<storage, read> input: array<f32>;
@group(0) @binding(1) var<storage, read_write> output: array<f32>;
@group(0) @binding(2) var<uniform> chunk: Chunk;

@compute @workgroup_size({WORKGROUP})
fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
    let i = id.x + id.y * chunk.row;
    if i >= chunk.count {{ return; }}
    let base = i * {inputs}u;
    let result = {}({});
    let out = i * {outputs}u;
",
            aliases.item(&self.function),
            args.join(", ")
        );
        for (k, component) in self.ret.components()?.iter().enumerate() {
            let _ = writeln!(src, "    output[out + {k}u] = result{component};");
        }
        src.push_str("}\n");
        Ok(src)
    }
}

/// Module paths and the aliases they are imported under (`m0`, `m1`, ...).
pub(super) struct Aliases(Vec<(String, String)>);

impl Aliases {
    fn new(items: &[&str]) -> Result<Self, Error> {
        let mut modules: Vec<(String, String)> = Vec::new();
        for item in items {
            let Some((module, _)) = item.rsplit_once("::") else {
                return Err(Error::Input(format!(
                    "`{item}` is not a module path such as candela::diffuse::lambert"
                )));
            };
            if !modules.iter().any(|(m, _)| m == module) {
                let alias = format!("m{}", modules.len());
                modules.push((module.to_string(), alias));
            }
        }
        Ok(Self(modules))
    }

    pub(super) fn item(&self, path: &str) -> String {
        let (module, name) = path.rsplit_once("::").unwrap_or(("", path));
        let alias = self
            .0
            .iter()
            .find(|(m, _)| m == module)
            .map_or("", |(_, a)| a.as_str());
        format!("{alias}::{name}")
    }
}

/// A compiled kernel for one [`Call`], reusable for any number of runs.
pub struct Kernel {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
    /// The bind groups of the call's [`Binding`]s, by group index from 1 (empty groups where
    /// none is bound).
    extra: Vec<wgpu::BindGroup>,
    input_floats: usize,
    output_floats: usize,
    source: String,
    chunk_elements: Option<usize>,
}

impl Gpu {
    /// The kernel of `call` composed with its defs and compacted (only what it runs), as
    /// readable WGSL text.
    pub fn composed_wgsl(&self, call: &Call) -> Result<String, Error> {
        Ok(crate::compact("candela_kernel.wgsl", self.compose(call)?)?.wgsl)
    }

    fn compose(&self, call: &Call) -> Result<crate::Composed, Error> {
        let source = call.kernel_source()?;
        match call.composer {
            Composer::NagaOil => self
                .shaders
                .lock()
                .map_err(|_| Error::Gpu("the shader composer was poisoned by a panic".into()))?
                .compose("candela_kernel.wgsl", &source, &call.defs),
            #[cfg(feature = "wesl")]
            Composer::Wesl => crate::wesl::compose("candela_kernel.wesl", &source, &call.defs),
            #[cfg(not(feature = "wesl"))]
            Composer::Wesl => Err(Error::Input(format!(
                "{}: composing with wesl needs candela's feature `wesl`",
                call.function
            ))),
        }
    }

    /// Composes, validates and compiles the kernel for `call`.
    pub fn kernel(&self, call: &Call) -> Result<Kernel, Error> {
        let source = call.kernel_source()?;
        let composed = self.compose(call)?;
        let device = &self.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&call.function),
            source: wgpu::ShaderSource::Naga(Cow::Owned(composed.module)),
        });
        let storage = |binding, read_only| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("candela kernel"),
            entries: &[
                storage(0, true),
                storage(1, false),
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
            ],
        });
        let (extra_layouts, extra) = self.bindings(call)?;
        let mut layouts = vec![Some(&layout)];
        layouts.extend(extra_layouts.iter().map(Some));
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("candela kernel"),
            bind_group_layouts: &layouts,
            immediate_size: 0,
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(&call.function),
            layout: Some(&pipeline_layout),
            module: &module,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu(format!("kernel for {}: {e}", call.function)));
        }
        self.check_lost()?;
        Ok(Kernel {
            pipeline,
            layout,
            extra,
            input_floats: call.input_floats(),
            output_floats: call.ret.floats(),
            source,
            chunk_elements: None,
        })
    }
}

impl Gpu {
    /// The layouts and bind groups of groups 1 and up for `call`'s bindings, each buffer filled
    /// with its bytes.
    fn bindings(
        &self,
        call: &Call,
    ) -> Result<(Vec<wgpu::BindGroupLayout>, Vec<wgpu::BindGroup>), Error> {
        let groups = call.bindings.iter().map(|b| b.group).max().unwrap_or(0);
        if call.bindings.iter().any(|b| b.group == 0) {
            return Err(Error::Input(format!(
                "{}: group 0 is the kernel's own; bind buffers from group 1 on",
                call.function
            )));
        }
        let mut layouts = Vec::new();
        let mut groups_out = Vec::new();
        for group in 1..=groups {
            let mine: Vec<&Binding> = call.bindings.iter().filter(|b| b.group == group).collect();
            let entries: Vec<wgpu::BindGroupLayoutEntry> = mine
                .iter()
                .map(|b| wgpu::BindGroupLayoutEntry {
                    binding: b.binding,
                    visibility: wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::Buffer {
                        ty: if b.uniform {
                            wgpu::BufferBindingType::Uniform
                        } else {
                            wgpu::BufferBindingType::Storage { read_only: true }
                        },
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                })
                .collect();
            let layout = self
                .device
                .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("candela kernel bindings"),
                    entries: &entries,
                });
            let buffers: Vec<wgpu::Buffer> = mine
                .iter()
                .map(|b| {
                    let usage = if b.uniform {
                        wgpu::BufferUsages::UNIFORM
                    } else {
                        wgpu::BufferUsages::STORAGE
                    };
                    let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
                        label: Some("candela kernel binding"),
                        size: (b.bytes.len() as u64).next_multiple_of(16).max(16),
                        usage: usage | wgpu::BufferUsages::COPY_DST,
                        mapped_at_creation: false,
                    });
                    let mut bytes = b.bytes.clone();
                    bytes.resize(buffer.size() as usize, 0);
                    self.queue.write_buffer(&buffer, 0, &bytes);
                    buffer
                })
                .collect();
            let entries: Vec<wgpu::BindGroupEntry> = mine
                .iter()
                .zip(&buffers)
                .map(|(b, buffer)| wgpu::BindGroupEntry {
                    binding: b.binding,
                    resource: buffer.as_entire_binding(),
                })
                .collect();
            groups_out.push(self.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("candela kernel bindings"),
                layout: &layout,
                entries: &entries,
            }));
            layouts.push(layout);
        }
        Ok((layouts, groups_out))
    }
}

impl Kernel {
    /// The generated WGSL (before composition).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The same kernel, run in chunks of at most `elements` elements (at least 1). By default a
    /// chunk is as large as 32 MiB per buffer and the adapter's limits allow.
    pub fn with_chunk_elements(mut self, elements: usize) -> Self {
        self.chunk_elements = Some(elements.max(1));
        self
    }

    /// Runs the kernel over `inputs` (each element's arguments packed one after another) and
    /// returns the results packed the same way. Any element count works: the work is split into
    /// chunks that fit the adapter's buffer-binding and workgroup-count limits.
    pub fn run(&self, gpu: &Gpu, inputs: &[f32]) -> Result<Vec<f32>, Error> {
        if !inputs.len().is_multiple_of(self.input_floats) {
            return Err(Error::Input(format!(
                "{} floats is not a whole number of elements of {} floats",
                inputs.len(),
                self.input_floats
            )));
        }
        let count = inputs.len() / self.input_floats;
        let mut outputs = Vec::with_capacity(count * self.output_floats);
        if count == 0 {
            return Ok(outputs);
        }
        let limits = gpu.device.limits();
        let widest = 4 * self.input_floats.max(self.output_floats) as u64;
        let binding = limits
            .max_storage_buffer_binding_size
            .min(limits.max_buffer_size);
        let per_chunk = (binding.min(CHUNK_BYTES) / widest)
            .min(u64::from(MAX_GROUPS_PER_DIM) * u64::from(MAX_GROUPS_PER_DIM))
            .max(1) as usize;
        let chunk = per_chunk
            .min(self.chunk_elements.unwrap_or(usize::MAX))
            .min(count);
        let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let buffers = Buffers::new(gpu, chunk, self.input_floats, self.output_floats);
        let bind_group = super::bind_buffers(
            &gpu.device,
            &self.layout,
            "candela kernel",
            &[&buffers.input, &buffers.output, &buffers.uniform],
        );
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu(format!("preparing the buffers: {e}")));
        }
        for part in inputs.chunks(chunk * self.input_floats) {
            let n = part.len() / self.input_floats;
            let scope = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
            self.dispatch(gpu, &buffers, &bind_group, part, n as u32);
            let result = buffers.read(gpu, n * self.output_floats);
            if let Some(e) = pollster::block_on(scope.pop()) {
                return Err(Error::Gpu(e.to_string()));
            }
            outputs.extend_from_slice(&result?);
        }
        gpu.check_lost()?;
        Ok(outputs)
    }

    fn dispatch(
        &self,
        gpu: &Gpu,
        buffers: &Buffers,
        bind_group: &wgpu::BindGroup,
        part: &[f32],
        n: u32,
    ) {
        let (x, y) = dispatch_size(n);
        gpu.queue
            .write_buffer(&buffers.input, 0, bytemuck::cast_slice(part));
        gpu.queue.write_buffer(
            &buffers.uniform,
            0,
            bytemuck::cast_slice(&[n, x * WORKGROUP, 0, 0]),
        );
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, bind_group, &[]);
            for (group, extra) in (1..).zip(&self.extra) {
                pass.set_bind_group(group, extra, &[]);
            }
            pass.dispatch_workgroups(x, y, 1);
        }
        let bytes = u64::from(n) * 4 * self.output_floats as u64;
        encoder.copy_buffer_to_buffer(&buffers.output, 0, &buffers.readback, 0, bytes);
        gpu.queue.submit([encoder.finish()]);
    }
}

struct Buffers {
    input: wgpu::Buffer,
    output: wgpu::Buffer,
    readback: wgpu::Buffer,
    uniform: wgpu::Buffer,
}

impl Buffers {
    fn new(gpu: &Gpu, chunk: usize, input_floats: usize, output_floats: usize) -> Self {
        let buffer = |label, floats: usize, usage| {
            gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: (4 * floats as u64).max(16),
                usage,
                mapped_at_creation: false,
            })
        };
        use wgpu::BufferUsages as B;
        Self {
            input: buffer(
                "candela input",
                chunk * input_floats,
                B::STORAGE | B::COPY_DST,
            ),
            output: buffer(
                "candela output",
                chunk * output_floats,
                B::STORAGE | B::COPY_SRC,
            ),
            readback: buffer(
                "candela readback",
                chunk * output_floats,
                B::MAP_READ | B::COPY_DST,
            ),
            uniform: buffer("candela chunk", 4, B::UNIFORM | B::COPY_DST),
        }
    }

    fn read(&self, gpu: &Gpu, floats: usize) -> Result<Vec<f32>, Error> {
        let bytes = gpu.read_buffer(&self.readback, 4 * floats as u64)?;
        Ok(bytemuck::pod_collect_to_vec(&bytes))
    }
}
