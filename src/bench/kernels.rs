//! The benchmark kernels' harness: one bind-group layout for every kernel in `wgsl/bench/`
//! (inputs, results, [`Params`]), pipelines built from composed modules, and a clock that times
//! dispatches with GPU timestamps where the adapter has them and the wall clock otherwise.

use std::borrow::Cow;
use std::time::{Duration, Instant};

use naga_oil::compose::ShaderDefValue;

use crate::gpu::{Gpu, MAX_GROUPS_PER_DIM, WORKGROUP, dispatch_size};
use crate::{Error, Light, Material, Shaders};

/// `wgsl/bench/layout.wgsl` (`bench::layout`): the bindings and the uniform of every kernel.
pub const LAYOUT: &str = include_str!("../../wgsl/bench/layout.wgsl");

/// The WGSL `bench::layout::Params`, the uniform every benchmark kernel reads: the scene, the
/// time both ways (f32 seconds for the baselines, the f64-computed phase for candela), the
/// finite-difference step, the uber-shader's flags, the dispatch's shape and the model's
/// matrices. 256 bytes; `model` at 160 and `normal_matrix` at 208, columns padded to 16 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Params {
    /// The material.
    pub material: Material,
    /// The light.
    pub light: Light,
    /// The viewer's position.
    pub view_pos: [f32; 3],
    /// Seconds, as an f32 (the lecture's `timer`).
    pub time: f32,
    /// The angle 2t reduced to [-pi, pi], computed in f64 ([`crate::phase`]).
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
    /// The matrices' 16-byte alignment.
    pub _pad: u32,
    /// The model matrix's upper 3 x 3, columns padded to 4 floats.
    pub model: [[f32; 4]; 3],
    /// Its normal matrix computed in f64 on the CPU, columns padded to 4 floats.
    pub normal_matrix: [[f32; 4]; 3],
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

/// A compiled benchmark kernel.
pub(crate) struct Kernel {
    pipeline: wgpu::ComputePipeline,
    /// The time `create_compute_pipeline` took.
    pub build: Duration,
}

/// Inputs and results of one group's elements, on the GPU.
pub(crate) struct Buffers {
    input: wgpu::Buffer,
    output: wgpu::Buffer,
    readback: wgpu::Buffer,
    elements: u32,
    input_floats: usize,
    output_floats: usize,
}

/// A kernel's bind group over a group's buffers with its own copy of the parameters, and the
/// invocations it dispatches.
pub(crate) struct Bound {
    group: wgpu::BindGroup,
    invocations: u32,
}

struct Timestamps {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
}

/// The shared layout, the composer with the bench modules, and the clock.
pub(crate) struct Harness<'g> {
    pub gpu: &'g Gpu,
    shaders: Shaders,
    layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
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
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("candela bench"),
            entries: &[
                entry(0, T::Storage { read_only: true }),
                entry(1, T::Storage { read_only: false }),
                entry(2, T::Uniform),
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("candela bench"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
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
            clock,
            timestamps,
            fallbacks: std::cell::Cell::new(0),
        })
    }

    /// Samples the wall clock timed because the timestamps were not usable.
    pub fn fallbacks(&self) -> usize {
        self.fallbacks.get()
    }

    /// Composes `source` with `defs` and builds its compute pipeline (entry point `main`) from
    /// the composed naga module, or with `as_text` from the composed WGSL text, compiled as one
    /// file the way a project that copies candela's output would.
    pub fn kernel(
        &mut self,
        file: &str,
        source: &str,
        defs: &[&str],
        as_text: bool,
    ) -> Result<Kernel, Error> {
        let defs: Vec<(String, ShaderDefValue)> = defs
            .iter()
            .map(|d| (d.to_string(), ShaderDefValue::Bool(true)))
            .collect();
        let composed = self.shaders.compose(file, source, &defs)?;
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
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(file),
            layout: Some(&self.pipeline_layout),
            module: &module,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        let build = start.elapsed();
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu(format!("benchmark kernel {file} {defs:?}: {e}")));
        }
        Ok(Kernel { pipeline, build })
    }

    /// Uploads `inputs` (`input_floats` per element) and makes room for the results.
    pub fn buffers(
        &self,
        inputs: &[f32],
        input_floats: usize,
        output_floats: usize,
    ) -> Result<Buffers, Error> {
        let elements = inputs.len() / input_floats.max(1);
        let limits = self.gpu.device().limits();
        let largest = 4 * (elements * input_floats.max(output_floats)) as u64;
        if largest
            > limits
                .max_storage_buffer_binding_size
                .min(limits.max_buffer_size)
        {
            return Err(Error::Input(format!(
                "{elements} elements need a {largest}-byte buffer; this adapter binds at most {}",
                limits.max_storage_buffer_binding_size
            )));
        }
        let groups = u32::try_from(elements)
            .map_err(|_| Error::Input(format!("{elements} elements is too many")))?
            .div_ceil(WORKGROUP);
        if groups.div_ceil(MAX_GROUPS_PER_DIM) > MAX_GROUPS_PER_DIM {
            return Err(Error::Input(format!("{elements} elements is too many")));
        }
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
        Ok(Buffers {
            input,
            output: buffer("candela bench output", out_bytes, B::STORAGE | B::COPY_SRC),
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

    /// Binds `buffers` with `params`, its count and row set to cover every element.
    pub fn bind(&self, buffers: &Buffers, params: Params) -> Bound {
        self.bind_invocations(buffers, params, buffers.elements)
    }

    /// Binds `buffers` for the floor kernel (`wgsl/bench/floor.wgsl`): one invocation per vec4
    /// of the larger of the inputs and the results.
    pub fn bind_floor(&self, buffers: &Buffers, mut params: Params) -> Bound {
        let vec4s = |floats: usize| (buffers.elements as usize * floats).div_ceil(4) as u32;
        params.reads = vec4s(buffers.input_floats);
        params.writes = vec4s(buffers.output_floats);
        self.bind_invocations(buffers, params, params.reads.max(params.writes))
    }

    fn bind_invocations(&self, buffers: &Buffers, mut params: Params, invocations: u32) -> Bound {
        let (x, _) = dispatch_size(invocations);
        params.count = invocations;
        params.row = x * WORKGROUP;
        let uniform = wgpu::util::DeviceExt::create_buffer_init(
            self.gpu.device(),
            &wgpu::util::BufferInitDescriptor {
                label: Some("candela bench params"),
                contents: bytemuck::bytes_of(&params),
                usage: wgpu::BufferUsages::UNIFORM,
            },
        );
        let group = crate::gpu::bind_buffers(
            self.gpu.device(),
            &self.layout,
            "candela bench",
            &[&buffers.input, &buffers.output, &uniform],
        );
        Bound { group, invocations }
    }

    /// Seconds for `reps` dispatches of `kernel` with `bound`, one after another in one compute
    /// pass.
    pub fn time(&self, kernel: &Kernel, bound: &Bound, reps: u32) -> Result<f64, Error> {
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
            pass.set_pipeline(&kernel.pipeline);
            pass.set_bind_group(0, &bound.group, &[]);
            let (x, y) = dispatch_size(bound.invocations);
            for _ in 0..reps.max(1) {
                pass.dispatch_workgroups(x, y, 1);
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

    /// Runs `kernel` once over every element and reads the results back.
    pub fn results(
        &self,
        kernel: &Kernel,
        bound: &Bound,
        buffers: &Buffers,
    ) -> Result<Vec<f32>, Error> {
        self.time(kernel, bound, 1)?;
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
