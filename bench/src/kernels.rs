//! The benchmark kernels' harness: one bind-group layout for every kernel in `bench/wgsl/`
//! (inputs, results, [`Params`]; the material pass adds its table and its classification
//! buffers), pipelines built from composed modules, programs of one or more dispatches, and a
//! clock that times them with GPU timestamps where the adapter has them and the wall clock
//! otherwise.

use std::borrow::Cow;
use std::time::{Duration, Instant};

use glam::{Mat3, Vec3};

use candela::ShaderDefValue;

use candela::gpu::{Gpu, MAX_GROUPS_PER_DIM, WORKGROUP, dispatch_size};
use candela::{Error, Light, Material, Shaders};

/// `bench/wgsl/layout.wgsl` (`bench::layout`): the bindings and the uniform of every kernel.
pub const LAYOUT: &str = include_str!("../wgsl/layout.wgsl");

/// The WGSL `bench::layout::Params`, the uniform every benchmark kernel reads: the scene, the
/// time both ways (f32 seconds for the baselines, the f64-computed phase for candela), the
/// finite-difference step, the uber-shader's flags, the dispatch's shape, the model's
/// matrices and a physically based material. 304 bytes; encase places every member as WGSL
/// does (`model` at 160 and `normal_matrix` at 208, columns on 16 bytes; `pbr` at 256).
#[derive(Clone, Copy, Debug, Default, PartialEq, encase::ShaderType)]
pub struct Params {
    /// The material.
    pub material: Material,
    /// The light.
    pub light: Light,
    /// The viewer's position.
    pub view_pos: Vec3,
    /// Seconds, as an f32 (the lecture's `timer`).
    pub time: f32,
    /// The angle 2t reduced to [-pi, pi], computed in f64 ([`candela::phase`]).
    pub phase: f32,
    /// The finite-difference step.
    pub step: f32,
    /// `candela::uber` term flags.
    pub flags: u32,
    /// Elements in the dispatch (set by the harness).
    pub count: u32,
    /// Invocations per row of the dispatch (set by the harness).
    pub row: u32,
    /// vec4s the floor kernel reads (set by the harness).
    pub reads: u32,
    /// vec4s the floor kernel writes (set by the harness).
    pub writes: u32,
    /// The model matrix's upper 3 x 3.
    pub model: Mat3,
    /// Its normal matrix computed in f64 on the CPU.
    pub normal_matrix: Mat3,
    /// The physically based material of the light groups' PBR rows.
    pub pbr: candela::layout::PbrMaterial,
}

impl Params {
    /// The uniform's bytes as the kernels read them, padding zero.
    pub fn to_bytes(&self) -> Vec<u8> {
        candela::layout::to_bytes(self)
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
    /// The wall clock from submit to the GPU being idle.
    Wall,
}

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

/// A compiled benchmark kernel.
pub(crate) struct Kernel {
    pipeline: wgpu::ComputePipeline,
    bindings: Bindings,
    /// The time `create_compute_pipeline` took.
    pub build: Duration,
}

/// The material pass's table and classification buffers.
struct ClassBuffers {
    table: wgpu::Buffer,
    classes: wgpu::Buffer,
    args: wgpu::Buffer,
    lists: wgpu::Buffer,
    /// Bound in place of `args` where a dispatch reads `args` as its indirect sizes: one buffer
    /// cannot be both in one dispatch.
    no_args: wgpu::Buffer,
    /// Entries in the table.
    count: u32,
}

/// What a kernel built for [`Bindings::Lights`] reads beyond a group's buffers: the lights
/// (binding 3) and the vertex colours (binding 4).
struct LightBuffers {
    lights: wgpu::Buffer,
    colors: wgpu::Buffer,
}

/// Inputs and results of one group's elements, on the GPU.
pub(crate) struct Buffers {
    input: wgpu::Buffer,
    output: wgpu::Buffer,
    readback: wgpu::Buffer,
    elements: u32,
    input_floats: usize,
    output_floats: usize,
    classes: Option<ClassBuffers>,
}

/// How one step of a program is dispatched.
enum Dispatch {
    /// Enough workgroups for this many invocations (a 2-D dispatch past 65535 workgroups).
    Direct(u32),
    /// The sizes at this byte offset of the classification's `args` buffer.
    Indirect(u64),
}

/// One dispatch: a pipeline, its bind group (over a group's buffers, with its own copy of the
/// parameters) and its size.
struct Step {
    pipeline: wgpu::ComputePipeline,
    group: wgpu::BindGroup,
    dispatch: Dispatch,
}

/// What one sample runs, once per repetition: one dispatch, or the material pass's
/// classification and per-material dispatches, in order in one compute pass.
pub(crate) struct Bound {
    steps: Vec<Step>,
    /// The classification's indirect sizes, for the steps that read them.
    args: Option<wgpu::Buffer>,
}

/// The kernels of the material pass specialised per material.
pub(crate) struct Classified {
    pub count: Kernel,
    pub offsets: Kernel,
    pub scatter: Kernel,
    /// The distinct specialised pipelines, and for each class (material) the one it uses.
    pub shade: Vec<Kernel>,
    pub class_kernel: Vec<usize>,
}

struct Timestamps {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
}

/// The shared layouts, the composer with the bench modules, and the clock.
pub(crate) struct Harness<'g> {
    pub gpu: &'g Gpu,
    shaders: Shaders,
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    class_layout: wgpu::BindGroupLayout,
    class_pipeline_layout: wgpu::PipelineLayout,
    /// [`Bindings::Lights`] with a uniform, then with a storage buffer at binding 3.
    light_layouts: [(wgpu::BindGroupLayout, wgpu::PipelineLayout); 2],
    pub clock: Clock,
    timestamps: Option<Timestamps>,
    fallbacks: std::cell::Cell<usize>,
}

impl<'g> Harness<'g> {
    pub fn new(gpu: &'g Gpu) -> Result<Self, Error> {
        let mut shaders = Shaders::new()?;
        crate::baselines::register(&mut shaders)?;
        shaders.add_module("layout.wgsl", LAYOUT)?;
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
        let layouts = |label, entries: &[wgpu::BindGroupLayoutEntry]| {
            let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(label),
                entries,
            });
            let pipeline = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(label),
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            });
            (layout, pipeline)
        };
        let plain = [
            entry(0, T::Storage { read_only: true }),
            entry(1, T::Storage { read_only: false }),
            entry(2, T::Uniform),
        ];
        let (layout, pipeline_layout) = layouts("candela bench", &plain);
        let classes = [
            entry(3, T::Storage { read_only: true }),
            entry(4, T::Storage { read_only: false }),
            entry(5, T::Storage { read_only: false }),
            entry(6, T::Storage { read_only: false }),
        ];
        let (class_layout, class_pipeline_layout) =
            layouts("candela bench classes", &[&plain[..], &classes].concat());
        let light_layouts = [T::Uniform, T::Storage { read_only: true }].map(|lights| {
            let extra = [entry(3, lights), entry(4, T::Storage { read_only: false })];
            layouts("candela bench lights", &[&plain[..], &extra].concat())
        });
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
        Ok(Self {
            gpu,
            shaders,
            layout,
            pipeline_layout,
            class_layout,
            class_pipeline_layout,
            light_layouts,
            clock,
            timestamps,
            fallbacks: std::cell::Cell::new(0),
        })
    }

    /// Samples the wall clock timed because the timestamps were not usable.
    pub fn fallbacks(&self) -> usize {
        self.fallbacks.get()
    }

    /// Composes `source` with `defs` and builds its compute pipeline (entry point `main`) for
    /// `bindings` from the composed naga module, or with `as_text` from the composed WGSL text,
    /// compiled as one file the way a project that copies candela's output would.
    pub fn kernel(
        &mut self,
        file: &str,
        source: &str,
        defs: &[&str],
        as_text: bool,
        bindings: Bindings,
    ) -> Result<Kernel, Error> {
        let defs: Vec<(String, ShaderDefValue)> = defs
            .iter()
            .map(|d| (d.to_string(), ShaderDefValue::Bool(true)))
            .collect();
        self.kernel_with(file, source, &defs, as_text, bindings)
    }

    /// [`Harness::kernel`] with defs of any value (a light count).
    pub fn kernel_with(
        &mut self,
        file: &str,
        source: &str,
        defs: &[(String, ShaderDefValue)],
        as_text: bool,
        bindings: Bindings,
    ) -> Result<Kernel, Error> {
        let composed = self.shaders.compose(file, source, defs)?;
        let device = self.gpu.device();
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let start = Instant::now();
        let source = if as_text {
            wgpu::ShaderSource::Wgsl(Cow::Owned(composed.wgsl))
        } else {
            wgpu::ShaderSource::Naga(Cow::Owned(composed.module))
        };
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(file),
            source,
        });
        let layout = match bindings {
            Bindings::Plain => &self.pipeline_layout,
            Bindings::Classes => &self.class_pipeline_layout,
            Bindings::Lights { storage } => &self.light_layouts[usize::from(storage)].1,
        };
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(file),
            layout: Some(layout),
            module: &module,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        let build = start.elapsed();
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu(format!("benchmark kernel {file} {defs:?}: {e}")));
        }
        Ok(Kernel {
            pipeline,
            bindings,
            build,
        })
    }

    /// The largest buffer one binding of this adapter can hold, in bytes.
    pub fn binding_limit(&self) -> u64 {
        let limits = self.gpu.device().limits();
        limits
            .max_storage_buffer_binding_size
            .min(limits.max_buffer_size)
    }

    /// Refuses `elements` elements of `floats` f32s each where their buffer would not bind or
    /// their dispatch would be too large, naming the limit and the count that would fit.
    pub fn check_size(&self, elements: usize, floats: usize) -> Result<(), Error> {
        let limit = self.binding_limit();
        let largest = 4 * (elements as u64) * floats as u64;
        if largest > limit {
            let fits = limit / (4 * floats as u64);
            return Err(Error::Input(format!(
                "{elements} elements of {floats} floats need a {largest}-byte buffer; this \
                 adapter binds at most {limit} bytes: ask for {fits} elements or fewer"
            )));
        }
        let groups = u32::try_from(elements)
            .map_err(|_| Error::Input(format!("{elements} elements is too many")))?
            .div_ceil(WORKGROUP);
        if groups.div_ceil(MAX_GROUPS_PER_DIM) > MAX_GROUPS_PER_DIM {
            return Err(Error::Input(format!("{elements} elements is too many")));
        }
        Ok(())
    }

    /// Uploads `inputs` (`input_floats` per element) and makes room for the results; with a
    /// `table` (the material pass's entries, 64 bytes each), also its classification buffers.
    pub fn buffers(
        &self,
        inputs: &[f32],
        input_floats: usize,
        output_floats: usize,
        table: Option<&[u8]>,
    ) -> Result<Buffers, Error> {
        let elements = inputs.len() / input_floats.max(1);
        self.check_size(elements, input_floats.max(output_floats))?;
        let device = self.gpu.device();
        // Whole vec4s, for the floor kernel's 16-byte accesses.
        let buffer = |label, bytes: u64, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: bytes.next_multiple_of(16).max(16),
                usage,
                mapped_at_creation: false,
            })
        };
        use wgpu::BufferUsages as B;
        let out_bytes = 4 * (elements * output_floats) as u64;
        let input = buffer(
            "candela bench input",
            4 * inputs.len() as u64,
            B::STORAGE | B::COPY_DST,
        );
        self.gpu
            .queue()
            .write_buffer(&input, 0, bytemuck::cast_slice(inputs));
        let classes = table.map(|table| {
            let count = (table.len() / 64) as u32;
            let table_buffer = buffer(
                "candela bench table",
                table.len() as u64,
                B::STORAGE | B::COPY_DST,
            );
            self.gpu.queue().write_buffer(&table_buffer, 0, table);
            let words = |n: u64| 4 * n;
            ClassBuffers {
                table: table_buffer,
                classes: buffer(
                    "candela bench classes",
                    words(5 * u64::from(count)),
                    B::STORAGE,
                ),
                args: buffer(
                    "candela bench indirect sizes",
                    words(3 * u64::from(count)),
                    B::STORAGE | B::INDIRECT,
                ),
                lists: buffer("candela bench lists", words(elements as u64), B::STORAGE),
                no_args: buffer("candela bench no sizes", 16, B::STORAGE),
                count,
            }
        });
        Ok(Buffers {
            input,
            classes,
            output: buffer(
                "candela bench output",
                out_bytes,
                B::STORAGE | B::COPY_SRC | B::COPY_DST,
            ),
            readback: buffer(
                "candela bench readback",
                out_bytes,
                B::MAP_READ | B::COPY_DST,
            ),
            elements: elements as u32,
            input_floats,
            output_floats,
        })
    }

    /// `kernel` over every element of `buffers`, with `params` (its count and row set to cover
    /// them).
    pub fn bind(&self, kernel: &Kernel, buffers: &Buffers, params: Params) -> Bound {
        self.single(kernel, buffers, params, buffers.elements)
    }

    /// The floor kernel (`bench/wgsl/floor.wgsl`) over `buffers`: one invocation per vec4 of the
    /// larger of the inputs and the results.
    pub fn bind_floor(&self, kernel: &Kernel, buffers: &Buffers, mut params: Params) -> Bound {
        let vec4s = |floats: usize| (buffers.elements as usize * floats).div_ceil(4) as u32;
        params.reads = vec4s(buffers.input_floats);
        params.writes = vec4s(buffers.output_floats);
        self.single(kernel, buffers, params, params.reads.max(params.writes))
    }

    fn single(
        &self,
        kernel: &Kernel,
        buffers: &Buffers,
        params: Params,
        invocations: u32,
    ) -> Bound {
        let step = self.step(
            kernel,
            buffers,
            params,
            Dispatch::Direct(invocations),
            false,
        );
        Bound {
            steps: vec![step],
            args: None,
        }
    }

    /// A buffer of `bytes` at binding 3 (a storage buffer where `storage`), and room for
    /// `vertices` vertex colours at binding 4.
    fn light_buffers(&self, bytes: &[u8], storage: bool, vertices: u32) -> LightBuffers {
        use wgpu::BufferUsages as B;
        let device = self.gpu.device();
        let usage = if storage { B::STORAGE } else { B::UNIFORM };
        let lights = wgpu::util::DeviceExt::create_buffer_init(
            device,
            &wgpu::util::BufferInitDescriptor {
                label: Some("candela bench lights"),
                contents: bytes,
                usage,
            },
        );
        let colors = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("candela bench vertex colours"),
            size: (12 * u64::from(vertices)).max(16),
            usage: B::STORAGE,
            mapped_at_creation: false,
        });
        LightBuffers { lights, colors }
    }

    /// `kernel` (built for [`Bindings::Lights`]) over every element, with `lights` at binding 3.
    pub fn bind_lights(
        &self,
        kernel: &Kernel,
        buffers: &Buffers,
        params: Params,
        lights: &[u8],
    ) -> Bound {
        let storage = matches!(kernel.bindings, Bindings::Lights { storage: true });
        let extra = self.light_buffers(lights, storage, 0);
        let step = self.step_with(
            kernel,
            buffers,
            params,
            Dispatch::Direct(buffers.elements),
            false,
            Some(&extra),
        );
        Bound {
            steps: vec![step],
            args: None,
        }
    }

    /// The per-vertex program: `light` over `vertices` invocations (each lights one vertex into
    /// binding 4), then `interpolate` over every element; `lights` at binding 3.
    pub fn bind_per_vertex(
        &self,
        light: &Kernel,
        interpolate: &Kernel,
        buffers: &Buffers,
        params: Params,
        lights: &[u8],
        vertices: u32,
    ) -> Bound {
        let storage = matches!(light.bindings, Bindings::Lights { storage: true });
        let extra = self.light_buffers(lights, storage, vertices);
        let steps = vec![
            self.step_with(
                light,
                buffers,
                params,
                Dispatch::Direct(vertices),
                false,
                Some(&extra),
            ),
            self.step_with(
                interpolate,
                buffers,
                params,
                Dispatch::Direct(buffers.elements),
                false,
                Some(&extra),
            ),
        ];
        Bound { steps, args: None }
    }

    /// The material pass specialised per material: count, offsets and scatter over every
    /// element, then (unless `classify_only`) for each class its pipeline over its list, with
    /// `class_params[c]` (its material, and `c` in `flags`). `None` without a table.
    pub fn bind_classified(
        &self,
        kernels: &Classified,
        buffers: &Buffers,
        params: Params,
        class_params: &[Params],
        classify_only: bool,
    ) -> Option<Bound> {
        let classes = buffers.classes.as_ref()?;
        let all = buffers.elements;
        let mut steps = vec![
            self.step(
                &kernels.count,
                buffers,
                params,
                Dispatch::Direct(all),
                false,
            ),
            self.step(
                &kernels.offsets,
                buffers,
                params,
                Dispatch::Direct(1),
                false,
            ),
            self.step(
                &kernels.scatter,
                buffers,
                params,
                Dispatch::Direct(all),
                false,
            ),
        ];
        if !classify_only {
            for (c, p) in class_params.iter().enumerate().take(classes.count as usize) {
                let kernel = &kernels.shade[kernels.class_kernel[c]];
                let mut p = *p;
                p.count = all;
                let at = Dispatch::Indirect(12 * c as u64);
                steps.push(self.step(kernel, buffers, p, at, true));
            }
        }
        Some(Bound {
            steps,
            args: Some(classes.args.clone()),
        })
    }

    fn step(
        &self,
        kernel: &Kernel,
        buffers: &Buffers,
        params: Params,
        dispatch: Dispatch,
        reads_args: bool,
    ) -> Step {
        self.step_with(kernel, buffers, params, dispatch, reads_args, None)
    }

    fn step_with(
        &self,
        kernel: &Kernel,
        buffers: &Buffers,
        mut params: Params,
        dispatch: Dispatch,
        reads_args: bool,
        lights: Option<&LightBuffers>,
    ) -> Step {
        if let Dispatch::Direct(invocations) = dispatch {
            let (x, _) = dispatch_size(invocations);
            params.count = invocations;
            params.row = x * WORKGROUP;
        }
        let uniform = wgpu::util::DeviceExt::create_buffer_init(
            self.gpu.device(),
            &wgpu::util::BufferInitDescriptor {
                label: Some("candela bench params"),
                contents: &params.to_bytes(),
                usage: wgpu::BufferUsages::UNIFORM,
            },
        );
        let mut bound = vec![&buffers.input, &buffers.output, &uniform];
        let layout = match (kernel.bindings, &buffers.classes, lights) {
            (Bindings::Classes, Some(c), _) => {
                let args = if reads_args { &c.no_args } else { &c.args };
                bound.extend([&c.table, &c.classes, args, &c.lists]);
                &self.class_layout
            }
            (Bindings::Lights { storage }, _, Some(l)) => {
                bound.extend([&l.lights, &l.colors]);
                &self.light_layouts[usize::from(storage)].0
            }
            _ => &self.layout,
        };
        let group = candela::gpu::bind_buffers(self.gpu.device(), layout, "candela bench", &bound);
        Step {
            pipeline: kernel.pipeline.clone(),
            group,
            dispatch,
        }
    }

    /// Seconds for `reps` runs of `bound`'s dispatches, one after another in one compute pass.
    pub fn time(&self, bound: &Bound, reps: u32) -> Result<f64, Error> {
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
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("candela bench"),
                timestamp_writes: writes,
            });
            for _ in 0..reps.max(1) {
                for step in &bound.steps {
                    pass.set_pipeline(&step.pipeline);
                    pass.set_bind_group(0, &step.group, &[]);
                    match (&step.dispatch, &bound.args) {
                        (Dispatch::Direct(invocations), _) => {
                            let (x, y) = dispatch_size(*invocations);
                            pass.dispatch_workgroups(x, y, 1);
                        }
                        (Dispatch::Indirect(offset), Some(args)) => {
                            pass.dispatch_workgroups_indirect(args, *offset);
                        }
                        (Dispatch::Indirect(_), None) => {}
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
            Some(t) => Some(read_u64s(self.gpu, &t.readback)?),
            None => {
                wait(self.gpu)?;
                None
            }
        };
        let wall = start.elapsed().as_secs_f64();
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu(format!("timing a benchmark kernel: {e}")));
        }
        Ok(match (self.clock, ticks) {
            (Clock::Timestamps { period_ns }, Some([begin, end])) if end > begin => {
                (end - begin) as f64 * f64::from(period_ns) * 1e-9
            }
            // A driver that writes no usable timestamps: the wall clock is still a bound, and
            // the report counts how often it served.
            (Clock::Timestamps { .. }, _) => {
                self.fallbacks.set(self.fallbacks.get() + 1);
                wall
            }
            (Clock::Wall, _) => wall,
        })
    }

    /// Clears the results, runs `bound` once and reads the results back: an element the
    /// program leaves out reads as zero, not as another variant's result.
    pub fn results(&self, bound: &Bound, buffers: &Buffers) -> Result<Vec<f32>, Error> {
        let mut encoder = self
            .gpu
            .device()
            .create_command_encoder(&Default::default());
        encoder.clear_buffer(&buffers.output, 0, None);
        self.gpu.queue().submit([encoder.finish()]);
        self.time(bound, 1)?;
        let bytes = 4 * (buffers.elements as usize * buffers.output_floats) as u64;
        let mut encoder = self
            .gpu
            .device()
            .create_command_encoder(&Default::default());
        encoder.copy_buffer_to_buffer(&buffers.output, 0, &buffers.readback, 0, bytes);
        self.gpu.queue().submit([encoder.finish()]);
        read_f32s(self.gpu, &buffers.readback, bytes)
    }
}

impl Buffers {
    /// Elements in the group.
    pub fn elements(&self) -> u32 {
        self.elements
    }
}

fn wait(gpu: &Gpu) -> Result<(), Error> {
    gpu.device()
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| Error::Gpu(format!("waiting for the GPU: {e}")))?;
    Ok(())
}

fn read_u64s(gpu: &Gpu, buffer: &wgpu::Buffer) -> Result<[u64; 2], Error> {
    let ticks: Vec<u64> = bytemuck::pod_collect_to_vec(&gpu.read_buffer(buffer, 16)?);
    Ok([ticks[0], ticks[1]])
}

fn read_f32s(gpu: &Gpu, buffer: &wgpu::Buffer, bytes: u64) -> Result<Vec<f32>, Error> {
    Ok(bytemuck::pod_collect_to_vec(
        &gpu.read_buffer(buffer, bytes.max(4))?,
    ))
}
