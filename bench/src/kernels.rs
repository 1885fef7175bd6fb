//! The benchmark kernels' harness: one bind-group layout for every kernel in `bench/wgsl/`
//! (inputs, results, [`Params`]; the material pass adds its table and its classification
//! buffers), pipelines built from composed modules, programs of one or more dispatches, and a
//! clock that times them, on a wgpu adapter or in a browser ([`crate::device`]).

use std::time::Duration;

use glam::{Mat3, Vec3};

use candela::ShaderDefValue;

use candela::gpu::{MAX_GROUPS_PER_DIM, WORKGROUP, dispatch_size};
use candela::{Error, Light, Material, Shaders};

pub(crate) use crate::device::Bindings;
pub use crate::device::Clock;
use crate::device::{Buffer, Device, Group, Pass, Pipeline, Size};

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

/// A compiled benchmark kernel.
pub(crate) struct Kernel {
    pipeline: Pipeline,
    bindings: Bindings,
    /// The time `create_compute_pipeline` took.
    pub build: Duration,
}

/// The material pass's table and classification buffers.
struct ClassBuffers {
    table: Buffer,
    classes: Buffer,
    args: Buffer,
    lists: Buffer,
    /// Bound in place of `args` where a dispatch reads `args` as its indirect sizes: one buffer
    /// cannot be both in one dispatch.
    no_args: Buffer,
    /// Entries in the table.
    count: u32,
}

/// What a kernel built for [`Bindings::Lights`] reads beyond a group's buffers: the lights
/// (binding 3) and the vertex colours (binding 4).
struct LightBuffers {
    lights: Buffer,
    colors: Buffer,
}

/// Inputs and results of one group's elements, on the GPU.
pub(crate) struct Buffers {
    input: Buffer,
    output: Buffer,
    readback: Buffer,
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
    pipeline: Pipeline,
    group: Group,
    dispatch: Dispatch,
}

/// What one sample runs, once per repetition: one dispatch, or the material pass's
/// classification and per-material dispatches, in order in one compute pass.
pub(crate) struct Bound {
    steps: Vec<Step>,
    /// The classification's indirect sizes, for the steps that read them.
    args: Option<Buffer>,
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

/// The device, and the composer with the bench modules.
pub(crate) struct Harness<'g> {
    pub device: Device<'g>,
    shaders: Shaders,
    pub clock: Clock,
    fallbacks: std::cell::Cell<usize>,
}

impl<'g> Harness<'g> {
    pub fn new(device: Device<'g>) -> Result<Self, Error> {
        let mut shaders = Shaders::new()?;
        crate::baselines::register(&mut shaders)?;
        shaders.add_module("layout.wgsl", LAYOUT)?;
        Ok(Self {
            clock: device.clock,
            device,
            shaders,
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
        let label = format!("{file} {defs:?}");
        let (pipeline, build) = self.device.pipeline(&label, composed, as_text, bindings)?;
        Ok(Kernel {
            pipeline,
            bindings,
            build,
        })
    }

    /// The largest buffer one binding of this adapter can hold, in bytes.
    pub fn binding_limit(&self) -> u64 {
        self.device.binding_limit()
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
        use wgpu::BufferUsages as B;
        let device = &self.device;
        let out_bytes = 4 * (elements * output_floats) as u64;
        let input = device.buffer(
            "candela bench input",
            0,
            B::STORAGE | B::COPY_DST,
            Some(bytemuck::cast_slice(inputs)),
        )?;
        let classes = match table {
            Some(table) => {
                let count = (table.len() / 64) as u32;
                let words = |n: u64| 4 * n;
                Some(ClassBuffers {
                    table: device.buffer("candela bench table", 0, B::STORAGE, Some(table))?,
                    classes: device.buffer(
                        "candela bench classes",
                        words(5 * u64::from(count)),
                        B::STORAGE,
                        None,
                    )?,
                    args: device.buffer(
                        "candela bench indirect sizes",
                        words(3 * u64::from(count)),
                        B::STORAGE | B::INDIRECT,
                        None,
                    )?,
                    lists: device.buffer(
                        "candela bench lists",
                        words(elements as u64),
                        B::STORAGE,
                        None,
                    )?,
                    no_args: device.buffer("candela bench no sizes", 16, B::STORAGE, None)?,
                    count,
                })
            }
            None => None,
        };
        Ok(Buffers {
            input,
            classes,
            output: device.buffer(
                "candela bench output",
                out_bytes,
                B::STORAGE | B::COPY_SRC | B::COPY_DST,
                None,
            )?,
            readback: device.buffer(
                "candela bench readback",
                out_bytes,
                B::MAP_READ | B::COPY_DST,
                None,
            )?,
            elements: elements as u32,
            input_floats,
            output_floats,
        })
    }

    /// `kernel` over every element of `buffers`, with `params` (its count and row set to cover
    /// them).
    pub fn bind(&self, kernel: &Kernel, buffers: &Buffers, params: Params) -> Result<Bound, Error> {
        self.single(kernel, buffers, params, buffers.elements)
    }

    /// The floor kernel (`bench/wgsl/floor.wgsl`) over `buffers`: one invocation per vec4 of the
    /// larger of the inputs and the results.
    pub fn bind_floor(
        &self,
        kernel: &Kernel,
        buffers: &Buffers,
        mut params: Params,
    ) -> Result<Bound, Error> {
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
    ) -> Result<Bound, Error> {
        let step = self.step(
            kernel,
            buffers,
            params,
            Dispatch::Direct(invocations),
            false,
        )?;
        Ok(Bound {
            steps: vec![step],
            args: None,
        })
    }

    /// A buffer of `bytes` at binding 3 (a storage buffer where `storage`), and room for
    /// `vertices` vertex colours at binding 4.
    fn light_buffers(
        &self,
        bytes: &[u8],
        storage: bool,
        vertices: u32,
    ) -> Result<LightBuffers, Error> {
        use wgpu::BufferUsages as B;
        let usage = if storage { B::STORAGE } else { B::UNIFORM };
        Ok(LightBuffers {
            lights: self
                .device
                .buffer("candela bench lights", 0, usage, Some(bytes))?,
            colors: self.device.buffer(
                "candela bench vertex colours",
                12 * u64::from(vertices),
                B::STORAGE,
                None,
            )?,
        })
    }

    /// `kernel` (built for [`Bindings::Lights`]) over every element, with `lights` at binding 3.
    pub fn bind_lights(
        &self,
        kernel: &Kernel,
        buffers: &Buffers,
        params: Params,
        lights: &[u8],
    ) -> Result<Bound, Error> {
        let storage = matches!(kernel.bindings, Bindings::Lights { storage: true });
        let extra = self.light_buffers(lights, storage, 0)?;
        let step = self.step_with(
            kernel,
            buffers,
            params,
            Dispatch::Direct(buffers.elements),
            false,
            Some(&extra),
        )?;
        Ok(Bound {
            steps: vec![step],
            args: None,
        })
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
    ) -> Result<Bound, Error> {
        let storage = matches!(light.bindings, Bindings::Lights { storage: true });
        let extra = self.light_buffers(lights, storage, vertices)?;
        let steps = vec![
            self.step_with(
                light,
                buffers,
                params,
                Dispatch::Direct(vertices),
                false,
                Some(&extra),
            )?,
            self.step_with(
                interpolate,
                buffers,
                params,
                Dispatch::Direct(buffers.elements),
                false,
                Some(&extra),
            )?,
        ];
        Ok(Bound { steps, args: None })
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
    ) -> Result<Option<Bound>, Error> {
        let Some(classes) = buffers.classes.as_ref() else {
            return Ok(None);
        };
        let all = buffers.elements;
        let mut steps = vec![
            self.step(
                &kernels.count,
                buffers,
                params,
                Dispatch::Direct(all),
                false,
            )?,
            self.step(
                &kernels.offsets,
                buffers,
                params,
                Dispatch::Direct(1),
                false,
            )?,
            self.step(
                &kernels.scatter,
                buffers,
                params,
                Dispatch::Direct(all),
                false,
            )?,
        ];
        if !classify_only {
            for (c, p) in class_params.iter().enumerate().take(classes.count as usize) {
                let kernel = &kernels.shade[kernels.class_kernel[c]];
                let mut p = *p;
                p.count = all;
                let at = Dispatch::Indirect(12 * c as u64);
                steps.push(self.step(kernel, buffers, p, at, true)?);
            }
        }
        Ok(Some(Bound {
            steps,
            args: Some(classes.args.clone()),
        }))
    }

    fn step(
        &self,
        kernel: &Kernel,
        buffers: &Buffers,
        params: Params,
        dispatch: Dispatch,
        reads_args: bool,
    ) -> Result<Step, Error> {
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
    ) -> Result<Step, Error> {
        if let Dispatch::Direct(invocations) = dispatch {
            let (x, _) = dispatch_size(invocations);
            params.count = invocations;
            params.row = x * WORKGROUP;
        }
        let uniform = self.device.buffer(
            "candela bench params",
            0,
            wgpu::BufferUsages::UNIFORM,
            Some(&params.to_bytes()),
        )?;
        let mut bound = vec![&buffers.input, &buffers.output, &uniform];
        let layout = match (kernel.bindings, &buffers.classes, lights) {
            (Bindings::Classes, Some(c), _) => {
                let args = if reads_args { &c.no_args } else { &c.args };
                bound.extend([&c.table, &c.classes, args, &c.lists]);
                Bindings::Classes
            }
            (Bindings::Lights { storage }, _, Some(l)) => {
                bound.extend([&l.lights, &l.colors]);
                Bindings::Lights { storage }
            }
            _ => Bindings::Plain,
        };
        let group = self.device.group(layout, &bound)?;
        Ok(Step {
            pipeline: kernel.pipeline.clone(),
            group,
            dispatch,
        })
    }

    /// Seconds for `reps` runs of `bound`'s dispatches, one after another in one compute pass.
    pub fn time(&self, bound: &Bound, reps: u32) -> Result<f64, Error> {
        let passes: Vec<Pass<'_>> = bound
            .steps
            .iter()
            .map(|step| Pass {
                pipeline: &step.pipeline,
                group: &step.group,
                size: match step.dispatch {
                    Dispatch::Direct(invocations) => {
                        let (x, y) = dispatch_size(invocations);
                        Size::Groups(x, y)
                    }
                    Dispatch::Indirect(offset) => Size::Indirect(offset),
                },
            })
            .collect();
        let (seconds, fallback) = self.device.time(&passes, bound.args.as_ref(), reps)?;
        if fallback {
            self.fallbacks.set(self.fallbacks.get() + 1);
        }
        Ok(seconds)
    }

    /// Clears the results, runs `bound` once and reads the results back: an element the
    /// program leaves out reads as zero, not as another variant's result.
    pub fn results(&self, bound: &Bound, buffers: &Buffers) -> Result<Vec<f32>, Error> {
        self.device.clear(&buffers.output)?;
        self.time(bound, 1)?;
        let bytes = 4 * (buffers.elements as usize * buffers.output_floats) as u64;
        Ok(bytemuck::pod_collect_to_vec(&self.device.read(
            &buffers.output,
            &buffers.readback,
            bytes,
        )?))
    }
}

impl Buffers {
    /// Elements in the group.
    pub fn elements(&self) -> u32 {
        self.elements
    }
}
