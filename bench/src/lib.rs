//! Run time against error, on the current adapter, for every choice candela makes: the specular
//! power, the ripple's normal, how time enters, the normal transform, specialised pipelines
//! against the uber-shader and against kernels written by hand for their scene, the lighting
//! alone, the vertex stage, a material pass with the materials mixed per pixel, candela's
//! composed shader against a tutorial's hand-written one, how a fragment's cost grows with the
//! number of lights (specialised, dynamic, per vertex) and the attenuation forms. `cargo bench -p
//! candela-bench` and `candela bench` both run [`run`]; [`run_in_browser`] (`candela bench
//! --browser`) runs the same groups and kernels in a headless Chromium's WebGPU, through a page
//! that builds and times them on the browser's device.
//!
//! Two limits beside every group: the bandwidth floor (a kernel that moves the same bytes in
//! 16-byte accesses and computes nothing) and the arithmetic floor (the group's result by the
//! lecture's formulas without guards, with the same loads and stores, one invocation an
//! element). Each group reports which one binds on the adapter ([`Group::limit`]): on lavapipe
//! the arithmetic does (its loads and stores are loops over lanes, its branches predicated). So
//! that a GPU's bandwidth floor is its memory's and not a cache's, adapters that are not CPUs run
//! [`Config::gpu_elements`] elements.
//!
//! Method:
//! - every kernel reads its inputs from a buffer and writes every result, so nothing is dead
//!   code; the results are read back and compared with the f64 twin on the same inputs (max and
//!   median error; the angle for normals);
//! - every pipeline is built and run once before timing (the first dispatch JIT-compiles on
//!   software adapters);
//! - a sample is `reps` dispatches of all the elements in one compute pass, timed by GPU
//!   timestamps where the adapter has them and by the wall clock otherwise; `reps` is chosen so
//!   a sample of the group's default takes at least 2 ms (timestamps) or 20 ms (wall clock);
//! - variants are interleaved, forwards in even rounds and backwards in odd ones, and each
//!   variant's time is the median over rounds with its interquartile range; ratios are medians
//!   of per-round ratios to the default (and to the floor) measured in the same round.
//!
//! ```no_run
//! let gpu = candela::gpu::Gpu::new()?;
//! let report = candela_bench::run(&gpu, &candela_bench::Config::quick())?;
//! println!("{}", report.markdown());
//! # Ok::<(), candela::Error>(())
//! ```

#![warn(missing_docs)]

pub mod baselines;
mod composition;
mod device;
mod frames;
mod groups;
mod kernels;
mod lights;
mod markdown;
mod microfacet;
pub mod pareto;
mod plot;
pub mod stats;
mod targets;

use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};

pub use composition::ComposeTimes;
pub use frames::FrameTime;
pub use groups::Role;
pub use groups::{FLOOR, HAND, MATERIAL, NORMALS, RIPPLE, SHADE, SHADING, TIME, TUTORIAL, VERTEX};
pub use kernels::{Clock, LAYOUT, Params};
pub use lights::{
    ATTENUATION, COUNTS as LIGHT_COUNTS, LIGHTS, MIX_COUNTS as LIGHT_MIX_COUNTS,
    UNIFORM_COUNTS as LIGHT_UNIFORM_COUNTS,
};
pub use plot::SIZE as PLOT_SIZE;
pub use targets::{RATIO_TARGETS, RatioTarget, Target};

use candela::Error;
use candela::gpu::Gpu;
use groups::{GroupSpec, Input, Program, Truth};
use kernels::{Bindings, Harness};
use stats::{Errors, Spread, Unit};

/// How much to measure.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Elements per dispatch on a CPU adapter (device type `Cpu`; at least 4 Mi for figures worth
    /// reporting).
    pub elements: usize,
    /// Elements per dispatch on every other adapter (at least 16 Mi for figures worth
    /// reporting): 16 Mi elements of the narrowest group move 192 MiB a dispatch, more than any
    /// GPU's cache holds, so its bandwidth floor is its memory's.
    pub gpu_elements: usize,
    /// Interleaved rounds (at least 9 for figures worth reporting).
    pub rounds: usize,
    /// Seed of the inputs.
    pub seed: u64,
    /// Grid sizes (n for n x n vertices) of the waves frame-time sweep; empty to skip it.
    pub grids: Vec<u32>,
    /// Side of the square frame the sweep renders, in pixels.
    pub frame_size: u32,
    /// Whether to compose every pipeline variant and time it.
    pub compose: bool,
    /// Whether to draw a progress bar on the terminal.
    pub progress: bool,
    /// The keys of the groups to run (`lights`, `attenuation`, ...); empty for every group.
    pub groups: Vec<String>,
}

impl Config {
    /// The full benchmark: 4 Mi elements on a CPU adapter and 32 Mi on others, 11 rounds, grids
    /// from 100 x 100 to 1000 x 1000.
    pub fn full() -> Self {
        Self {
            elements: 4 << 20,
            gpu_elements: 32 << 20,
            rounds: 11,
            seed: 1,
            grids: vec![100, 200, 500, 1000],
            frame_size: 512,
            compose: true,
            progress: true,
            groups: Vec::new(),
        }
    }

    /// A quick run that checks the benchmark works (64 Ki elements on every adapter, 3 rounds,
    /// small grids): its times say little.
    pub fn quick() -> Self {
        Self {
            elements: 64 << 10,
            gpu_elements: 64 << 10,
            rounds: 3,
            grids: vec![20, 50],
            frame_size: 128,
            ..Self::full()
        }
    }

    /// Elements per dispatch on an adapter of this device type.
    pub fn elements_for(&self, device_type: wgpu::DeviceType) -> usize {
        if device_type == wgpu::DeviceType::Cpu {
            self.elements
        } else {
            self.gpu_elements
        }
    }

    /// Whether a run on an adapter of this device type is big enough for its figures to be
    /// reported: 4 Mi elements on a CPU, 16 Mi on others, and at least 9 rounds, the sizes at which
    /// the method's ratios are stable (and a GPU's data does not fit in its cache).
    pub fn is_full_size(&self, device_type: wgpu::DeviceType) -> bool {
        let least = if device_type == wgpu::DeviceType::Cpu {
            4 << 20
        } else {
            16 << 20
        };
        self.elements_for(device_type) >= least && self.rounds >= 9
    }
}

/// One variant's row.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Short name (`pow`, `uber-full`, ...).
    pub key: String,
    /// The name the table shows.
    pub name: String,
    /// candela's default, another way, or the floor.
    pub role: Role,
    /// What the table says about it.
    pub about: String,
    /// Seconds per element: the median over rounds (of the worst setting in each round).
    pub time: Spread,
    /// Seconds per element in each round (the worst setting's).
    pub rounds: Vec<f64>,
    /// Time over the group's default's, per round.
    pub ratio: Spread,
    /// Time over the group's bandwidth floor's, per round.
    pub floor_ratio: Spread,
    /// Time over the group's arithmetic floor's, per round.
    pub arithmetic_ratio: Spread,
    /// Errors against the twin, worst over the settings (`None` for the bandwidth floor and the
    /// parts).
    pub errors: Option<Errors>,
    /// Errors in each setting: `(label, errors)`.
    pub per_setting: Vec<(String, Errors)>,
    /// The finite-difference step chosen, if one was searched for.
    pub step: Option<f32>,
    /// Whether no other variant beats it on both time and error (`None` where not compared).
    pub on_front: Option<bool>,
    /// The name of a variant that beats it, if one does.
    pub dominated_by: Option<String>,
    /// Seconds `create_compute_pipeline` took.
    pub build: f64,
    /// Where the group varies the number of lights: this row's series and count.
    pub light_count: Option<LightCount>,
}

/// A row's place in a group that varies the number of lights.
#[derive(Clone, Debug, PartialEq)]
pub struct LightCount {
    /// The series (the table's column): `specialised`, `dynamic (storage)`, ...
    pub series: String,
    /// Lights in its scene.
    pub lights: u32,
}

/// One group of variants that compute the same thing.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// Short name (`specular`, `ripple`, ...).
    pub key: String,
    /// Its title.
    pub title: String,
    /// What is computed and how the variants differ.
    pub about: String,
    /// The unit of its errors.
    pub unit: Unit,
    /// Whether its variants share one time-error plane (and a front).
    pub front: bool,
    /// Dispatches (runs of a program) per sample.
    pub reps: u32,
    /// Elements a dispatch (fewer than the run's in the light-count group).
    pub elements: usize,
    /// The rows, in the group's order.
    pub rows: Vec<Row>,
    /// Ratios between rows shown on their own lines, with their ceilings.
    pub comparisons: Vec<Comparison>,
}

/// One row's time over another's, with the most it could be.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// What is compared.
    pub name: String,
    /// The slower side's row key, and the other's: `ratio` is `a`'s time over `b`'s.
    pub a: String,
    /// See `a`.
    pub b: String,
    /// Medians of per-round ratios.
    pub ratio: Spread,
    /// The ceiling (Amdahl's law): `a`'s time over that of the part of it that `b` shares, the
    /// ratio if everything `a` does beyond the part were free in `b`.
    pub ceiling: Option<Spread>,
    /// The part's row key.
    pub part: Option<String>,
}

/// Which limit binds a group on this adapter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Limit {
    /// The lecture's arithmetic takes [`ARITHMETIC_BOUND`] times the bandwidth floor or more.
    Arithmetic {
        /// The arithmetic floor's time over the bandwidth floor's.
        over_bandwidth: f64,
    },
    /// The lecture's arithmetic runs within [`ARITHMETIC_BOUND`] times the bandwidth floor: memory
    /// sets the time.
    Memory {
        /// The arithmetic floor's time over the bandwidth floor's.
        over_bandwidth: f64,
    },
}

/// The arithmetic floor's time over the bandwidth floor's at and above which a group counts as
/// bound by arithmetic: below it, the difference could be the arithmetic floor's scalar loads and
/// stores, one invocation an element, against the bandwidth floor's 16-byte accesses.
pub const ARITHMETIC_BOUND: f64 = 1.5;

impl Row {
    /// This row's time over `other`'s, round by round (both ran in the same rounds).
    pub fn ratio_to(&self, other: &Row) -> Spread {
        let ratios: Vec<f64> = self
            .rounds
            .iter()
            .zip(&other.rounds)
            .map(|(a, b)| a / b)
            .collect();
        Spread::of(&ratios)
    }
}

impl Group {
    /// The row with this key.
    pub fn row(&self, key: &str) -> Option<&Row> {
        self.rows.iter().find(|r| r.key == key)
    }

    /// The group's default (candela's choice).
    pub fn default_row(&self) -> Option<&Row> {
        self.rows.iter().find(|r| r.role == Role::Default)
    }

    /// The group's row with this role (the first).
    pub fn role(&self, role: Role) -> Option<&Row> {
        self.rows.iter().find(|r| r.role == role)
    }

    /// The comparison of these two rows.
    pub fn comparison(&self, a: &str, b: &str) -> Option<&Comparison> {
        self.comparisons.iter().find(|c| c.a == a && c.b == b)
    }

    /// Which of its two floors binds the group on this adapter, from their per-round ratio.
    pub fn limit(&self) -> Option<Limit> {
        let over_bandwidth = self
            .role(Role::ArithmeticFloor)?
            .ratio_to(self.role(Role::Floor)?)
            .median;
        Some(if over_bandwidth >= ARITHMETIC_BOUND {
            Limit::Arithmetic { over_bandwidth }
        } else {
            Limit::Memory { over_bandwidth }
        })
    }
}

/// Everything one run measured, on one adapter.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// [`Gpu::describe`]: the adapter's name, backend and driver.
    pub adapter: String,
    /// The adapter's name alone.
    pub name: String,
    /// The backend (`Vulkan`, `Gl`, `Metal`, `Dx12`).
    pub backend: String,
    /// The adapter's type (`Cpu`, `DiscreteGpu`, ...).
    pub device_type: String,
    /// Whether the adapter predicates branches: a CPU adapter runs both sides of every `if`
    /// under a mask, so a uniform flag saves nothing of the side it switches off.
    pub predicated: bool,
    /// Elements per dispatch on this adapter ([`Config::elements_for`]).
    pub elements: usize,
    /// Whether the run is big enough for its figures to be reported
    /// ([`Config::is_full_size`]).
    pub full_size: bool,
    /// How samples were timed.
    pub clock: Clock,
    /// Samples timed by the wall clock because the adapter's timestamps were not usable
    /// (0 on the wall clock itself, where every sample is).
    pub clock_fallbacks: usize,
    /// The configuration.
    pub config: Config,
    /// The groups.
    pub groups: Vec<Group>,
    /// Composition times, if measured.
    pub compose: Option<ComposeTimes>,
    /// The waves frame-time sweep.
    pub frames: Vec<FrameTime>,
    /// The targets, met or not.
    pub targets: Vec<Target>,
}

impl Report {
    /// The group with this key.
    pub fn group(&self, key: &str) -> Option<&Group> {
        self.groups.iter().find(|g| g.key == key)
    }

    /// The report as markdown: the adapter, the targets, a table per group, composition and
    /// frame times.
    pub fn markdown(&self) -> String {
        markdown::document(self)
    }

    /// The adapter, the targets and one row per variant: the short form the README shows.
    pub fn summary(&self) -> String {
        markdown::summary(self)
    }

    /// Writes the markdown to `path` and the plot beside it (`path` with the extensions `svg`
    /// and `png`); returns the three paths.
    pub fn write(&self, path: &Path) -> Result<[PathBuf; 3], Error> {
        let write_err = |p: &Path| {
            let shown = p.display().to_string();
            move |source| Error::Write {
                path: shown,
                source,
            }
        };
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(write_err(dir))?;
        }
        let svg = path.with_extension("svg");
        let png = path.with_extension("png");
        let mut text = self.markdown();
        let name = |p: &Path| {
            p.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default()
        };
        text.push_str(&format!("\n![time against error]({})\n", name(&png)));
        std::fs::write(path, text).map_err(write_err(path))?;
        plot::svg(self, &svg)?;
        plot::png(self, &png)?;
        Ok([path.to_path_buf(), svg, png])
    }
}

/// The line before the block that `candela bench --readme` rewrites.
pub const README_BEGIN: &str = "<!-- candela bench: begin -->";
/// The line after it.
pub const README_END: &str = "<!-- candela bench: end -->";

/// `document` with the lines between [`README_BEGIN`] and [`README_END`] replaced by `block`.
/// Without both markers, in that order, an error that says which is missing.
pub fn replace_readme_block(document: &str, block: &str) -> Result<String, Error> {
    let begin = document.find(README_BEGIN).ok_or_else(|| {
        Error::Input(format!("no `{README_BEGIN}` line to write the table after"))
    })?;
    let after = begin + README_BEGIN.len();
    let end = document[after..]
        .find(README_END)
        .map(|i| after + i)
        .ok_or_else(|| Error::Input(format!("no `{README_END}` line after `{README_BEGIN}`")))?;
    Ok(format!(
        "{}\n{}\n{}",
        &document[..after],
        block.trim_end(),
        &document[end..]
    ))
}

/// Where a report is written unless told otherwise:
/// `$CARGO_TARGET_DIR/candela-bench/<file_stem>.md`, or under `target/` in the working directory.
pub fn default_path(report: &Report) -> PathBuf {
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| PathBuf::from("target"), PathBuf::from);
    path_under(&target, report)
}

/// `<target>/candela-bench/<file_stem>.md`: where a report goes in the target directory `target`.
pub fn path_under(target: &Path, report: &Report) -> PathBuf {
    target
        .join("candela-bench")
        .join(file_stem(report))
        .with_extension("md")
}

/// A file name for `report` from its adapter and backend, e.g. `llvmpipe-vulkan`: lower case,
/// letters and digits, words joined by `-`.
pub fn file_stem(report: &Report) -> String {
    let name = report.name.split(" (").next().unwrap_or(&report.name);
    let words: Vec<String> = format!("{name} {}", report.backend)
        .to_lowercase()
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .map(String::from)
        .collect();
    words.join("-")
}

/// The key of every benchmark group, in the order [`run`] runs them and the report lists them
/// (`specular`, ..., `lights`, `attenuation`): what [`Config::groups`] picks from.
pub fn group_keys() -> Vec<&'static str> {
    groups::groups().iter().map(|g| g.key).collect()
}

/// Runs every group, then the composition and frame-time measurements, on `gpu`.
pub fn run(gpu: &Gpu, config: &Config) -> Result<Report, Error> {
    run_on(device::Device::wgpu(gpu), Some(gpu), config)
}

/// Runs every group and the composition measurement in `browser`'s WebGPU (Tint compiles the
/// kernels' WGSL text, Dawn runs them, on the adapter the page is given), through the
/// benchmark's page. The waves frame-time sweep is wgpu's renderer and is left out.
pub fn run_in_browser(
    browser: &candela::browser::Browser,
    config: &Config,
) -> Result<Report, Error> {
    let mut config = config.clone();
    config.grids.clear();
    run_on(device::Device::browser(browser)?, None, &config)
}

fn run_on(device: device::Device<'_>, gpu: Option<&Gpu>, config: &Config) -> Result<Report, Error> {
    let adapter = device.adapter.clone();
    let elements = config.elements_for(adapter.device_type);
    if elements == 0 || config.rounds == 0 {
        return Err(Error::Input(
            "a benchmark needs at least one element and one round".into(),
        ));
    }
    let mut specs = groups::groups();
    if !config.groups.is_empty() {
        let known: Vec<&str> = specs.iter().map(|g| g.key).collect();
        if let Some(unknown) = config.groups.iter().find(|k| !known.contains(&k.as_str())) {
            return Err(Error::Input(format!(
                "no benchmark group `{unknown}`: the groups are {}",
                known.join(", ")
            )));
        }
        specs.retain(|g| config.groups.iter().any(|k| k == g.key));
    }
    let mut harness = Harness::new(device)?;
    // Refused before anything runs: the widest group's buffers must bind on this adapter.
    let widest = specs
        .iter()
        .map(|g| g.input.floats().max(g.unit.floats()))
        .max()
        .unwrap_or(1);
    harness.check_size(elements, widest)?;
    let samples: usize = specs
        .iter()
        .map(|g| g.variants.len() * g.settings.len() * config.rounds)
        .sum();
    let extra = config.grids.len() * 2 * config.rounds + usize::from(config.compose);
    let progress = if config.progress {
        ProgressBar::new((samples + extra) as u64)
    } else {
        ProgressBar::hidden()
    };
    progress.set_style(
        ProgressStyle::with_template("{msg:>28} [{bar:40}] {pos}/{len} {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    let mut groups = Vec::new();
    for spec in &specs {
        progress.set_message(spec.title.to_string());
        let elements = (spec.elements)(elements);
        groups.push(run_group(&mut harness, spec, config, elements, &progress)?);
    }
    let compose = if config.compose {
        progress.set_message("composition");
        let times = composition::measure()?;
        progress.inc(1);
        Some(times)
    } else {
        None
    };
    progress.set_message("waves frame time");
    let frames = match gpu {
        Some(gpu) => frames::measure(gpu, config, &progress)?,
        None => Vec::new(),
    };
    progress.finish_and_clear();
    let (clock, clock_fallbacks) = (harness.clock, harness.fallbacks());
    harness.device.close()?;
    let mut report = Report {
        adapter: adapter.described,
        name: adapter.name,
        backend: adapter.backend,
        device_type: format!("{:?}", adapter.device_type),
        predicated: adapter.device_type == wgpu::DeviceType::Cpu,
        elements,
        full_size: config.is_full_size(adapter.device_type),
        clock,
        clock_fallbacks,
        config: config.clone(),
        groups,
        compose,
        frames,
        targets: Vec::new(),
    };
    report.targets = targets::evaluate(&report);
    Ok(report)
}

/// One program of a group in one setting, ready to time.
struct Case {
    variant: usize,
    setting: usize,
    bound: kernels::Bound,
}

/// A variant's kernels, compiled.
enum Built {
    One(kernels::Kernel),
    Classified(kernels::Classified),
    /// The per-vertex program's two kernels: lighting the vertices, interpolating.
    PerVertex(kernels::Kernel, kernels::Kernel),
}

impl Built {
    fn build_seconds(&self) -> f64 {
        match self {
            Built::One(k) => k.build.as_secs_f64(),
            Built::PerVertex(a, b) => (a.build + b.build).as_secs_f64(),
            Built::Classified(c) => [&c.count, &c.offsets, &c.scatter]
                .into_iter()
                .chain(&c.shade)
                .map(|k| k.build.as_secs_f64())
                .sum(),
        }
    }
}

fn build(
    harness: &mut Harness<'_>,
    spec: &GroupSpec,
    v: &groups::VariantSpec,
) -> Result<Built, Error> {
    let falloff = spec.settings.iter().any(|s| s.falloff.is_some());
    let bindings = match (spec.input, v.lights) {
        (Input::Materials, _) => Bindings::Classes,
        (_, Some(l)) => Bindings::Lights {
            storage: l.storage(),
        },
        _ if falloff && v.role != Role::Floor => Bindings::Lights { storage: false },
        _ => Bindings::Plain,
    };
    let (file, source) = v.source.unwrap_or((spec.file, spec.source));
    let mut defs: Vec<(String, candela::ShaderDefValue)> = v
        .defs
        .iter()
        .map(|d| (d.to_string(), candela::ShaderDefValue::Bool(true)))
        .collect();
    defs.extend(v.lights.map(|l| l.defs()).unwrap_or_default());
    match v.program {
        Program::Kernel => {
            return Ok(Built::One(
                harness.kernel_with(file, source, &defs, v.as_text, bindings)?,
            ));
        }
        Program::PerVertex => {
            let mut with = |def: &str| {
                let mut defs = defs.clone();
                defs.push((def.into(), candela::ShaderDefValue::Bool(true)));
                harness.kernel_with(file, source, &defs, false, bindings)
            };
            let light = with("BENCH_VERTICES")?;
            return Ok(Built::PerVertex(light, with("BENCH_INTERPOLATE")?));
        }
        Program::Classified | Program::Classify => {}
    }
    let mut one = |defs: &[&str]| harness.kernel(file, source, defs, false, bindings);
    let count = one(&["BENCH_CLASSIFY_COUNT"])?;
    let offsets = one(&["BENCH_CLASSIFY_OFFSETS"])?;
    let scatter = one(&["BENCH_CLASSIFY_SCATTER"])?;
    let mut variants: Vec<candela::variant::Variant> = Vec::new();
    let mut shade = Vec::new();
    let mut class_kernel = Vec::new();
    for index in 0..candela::material_table::TABLE.len() {
        let variant = groups::material_variant(index);
        let k = match variants.iter().position(|&w| w == variant) {
            Some(k) => k,
            None => {
                let mut defs = vec!["BENCH_CLASSIFIED"];
                defs.extend(groups::term_defs(variant));
                shade.push(one(&defs)?);
                variants.push(variant);
                variants.len() - 1
            }
        };
        class_kernel.push(k);
    }
    Ok(Built::Classified(kernels::Classified {
        count,
        offsets,
        scatter,
        shade,
        class_kernel,
    }))
}

fn bind(
    harness: &Harness<'_>,
    built: &Built,
    v: &groups::VariantSpec,
    setting: &groups::Setting,
    buffers: &kernels::Buffers,
    params: Params,
) -> Result<kernels::Bound, Error> {
    let elements = buffers.elements() as usize;
    match built {
        Built::One(k) if v.role == Role::Floor => harness.bind_floor(k, buffers, params),
        Built::One(k) => match (v.lights, setting.falloff) {
            (Some(l), _) => harness.bind_lights(k, buffers, params, &l.bytes()?),
            (None, Some(light)) => harness.bind_lights(k, buffers, params, &light.to_bytes()),
            (None, None) => harness.bind(k, buffers, params),
        },
        Built::PerVertex(light, interpolate) => {
            let setup = v.lights.ok_or_else(|| {
                Error::Input(format!("{}: a per-vertex program needs lights", v.key))
            })?;
            let side = lights::grid_side(elements);
            if side * side != elements {
                return Err(Error::Input(format!(
                    "{}: {elements} elements are no square grid for the per-vertex program",
                    v.key
                )));
            }
            let params = Params {
                flags: side as u32,
                ..params
            };
            let vertices = lights::vertices(elements) as u32;
            harness.bind_per_vertex(
                light,
                interpolate,
                buffers,
                params,
                &setup.bytes()?,
                vertices,
            )
        }
        Built::Classified(c) => {
            let class_params: Vec<Params> = candela::material_table::TABLE
                .iter()
                .zip(0..)
                .map(|(m, index)| Params {
                    material: m.gpu(),
                    flags: index,
                    ..params
                })
                .collect();
            let only = v.program == Program::Classify;
            harness
                .bind_classified(c, buffers, params, &class_params, only)?
                .ok_or_else(|| Error::Input(format!("{}: a material pass needs its table", v.key)))
        }
    }
}

fn run_group(
    harness: &mut Harness<'_>,
    spec: &GroupSpec,
    config: &Config,
    elements: usize,
    progress: &ProgressBar,
) -> Result<Group, Error> {
    let inputs = spec.input.generate(elements, config.seed);
    let (in_floats, out_floats) = (spec.input.floats(), spec.unit.floats());
    let table = (spec.input == Input::Materials).then(groups::material_table);
    let buffers = harness.buffers(&inputs, in_floats, out_floats, table.as_deref())?;
    let mut built = Vec::new();
    for v in &spec.variants {
        built.push(build(harness, spec, v)?);
    }
    let steps: Vec<Option<f32>> = spec
        .variants
        .iter()
        .zip(&built)
        .map(|(v, b)| match b {
            Built::One(k) if v.step_search => {
                best_step(harness, k, spec, v.truth, &inputs).map(Some)
            }
            _ => Ok(None),
        })
        .collect::<Result<_, _>>()?;
    let mut cases = Vec::new();
    for (vi, v) in spec.variants.iter().enumerate() {
        for (si, s) in spec.settings.iter().enumerate() {
            let mut params = s.params;
            params.flags = v.flags;
            params.step = steps[vi].unwrap_or(0.0);
            cases.push(Case {
                variant: vi,
                setting: si,
                bound: bind(harness, &built[vi], v, s, &buffers, params)?,
            });
        }
    }
    // Results first (which also warms every pipeline up), against the twin: one twin at a time,
    // each dropped once every case that needs it has been compared.
    let mut errors: Vec<Vec<(String, Errors)>> = vec![Vec::new(); spec.variants.len()];
    let mut keys: Vec<(Truth, usize)> = Vec::new();
    for case in &cases {
        let key = (spec.variants[case.variant].truth, case.setting);
        if !keys.contains(&key) {
            keys.push(key);
        }
    }
    for key in keys {
        let (truth, si) = key;
        let mut exact = None;
        for case in cases
            .iter()
            .filter(|c| (spec.variants[c.variant].truth, c.setting) == key)
        {
            let results = harness.results(&case.bound, &buffers)?;
            if truth == Truth::None {
                continue;
            }
            let setting = &spec.settings[si];
            let exact =
                exact.get_or_insert_with(|| groups::exact(truth, setting, spec.input, &inputs));
            errors[case.variant].push((
                setting.label.clone(),
                Errors::of(spec.unit, &results, exact),
            ));
        }
    }
    let position = |role: Role| spec.variants.iter().position(|v| v.role == role);
    let default = position(Role::Default).unwrap_or(0);
    let floor = position(Role::Floor);
    // A row's arithmetic floor: the group's, or where the group varies the lights, the one lit
    // by the same scene (none for the mix of kinds, which the lecture's shader has no form of).
    let arithmetic_of = |vi: usize| -> Option<usize> {
        match spec.variants[vi].lights {
            None => position(Role::ArithmeticFloor),
            Some(l) => spec.variants.iter().position(|w| {
                w.role == Role::ArithmeticFloor && w.lights.is_some_and(|m| m.scene == l.scene)
            }),
        }
    };
    let reps = calibrate(harness, &cases, default)?;
    // times[case][round], seconds per element.
    let mut times = vec![Vec::with_capacity(config.rounds); cases.len()];
    let per_element = f64::from(reps) * elements as f64;
    for round in 0..config.rounds {
        let order: Vec<usize> = if round % 2 == 0 {
            (0..cases.len()).collect()
        } else {
            (0..cases.len()).rev().collect()
        };
        for i in order {
            let t = harness.time(&cases[i].bound, reps)?;
            times[i].push(t / per_element);
            progress.inc(1);
        }
    }
    if std::env::var("CANDELA_BENCH_DEBUG").is_ok() {
        for (case, t) in cases.iter().zip(&times) {
            let v: Vec<String> = t.iter().map(|x| format!("{:.1}", x * 1e9)).collect();
            eprintln!(
                "{} {} s{}: {}",
                spec.key,
                spec.variants[case.variant].row_key(),
                case.setting,
                v.join(" ")
            );
        }
    }
    // Per variant and round, the worst setting's time.
    let worst: Vec<Vec<f64>> = (0..spec.variants.len())
        .map(|vi| {
            (0..config.rounds)
                .map(|r| {
                    cases
                        .iter()
                        .zip(&times)
                        .filter(|(c, _)| c.variant == vi)
                        .map(|(_, t)| t[r])
                        .fold(0.0, f64::max)
                })
                .collect()
        })
        .collect();
    let ratio_to = |vi: usize, base: Option<usize>| {
        let Some(base) = base else {
            return Spread {
                median: f64::NAN,
                low: f64::NAN,
                high: f64::NAN,
            };
        };
        let ratios: Vec<f64> = worst[vi]
            .iter()
            .zip(&worst[base])
            .map(|(a, b)| a / b)
            .collect();
        Spread::of(&ratios)
    };
    let mut rows: Vec<Row> = spec
        .variants
        .iter()
        .enumerate()
        .map(|(vi, v)| {
            let per_setting = std::mem::take(&mut errors[vi]);
            let errors = per_setting.iter().map(|(_, e)| *e).reduce(Errors::worst);
            Row {
                key: v.row_key(),
                name: v.row_name(),
                role: v.role,
                about: v.about.to_string(),
                time: Spread::of(&worst[vi]),
                rounds: worst[vi].clone(),
                ratio: ratio_to(vi, Some(default)),
                floor_ratio: ratio_to(vi, floor),
                arithmetic_ratio: ratio_to(vi, arithmetic_of(vi)),
                errors,
                per_setting,
                step: steps[vi],
                on_front: None,
                dominated_by: None,
                build: built[vi].build_seconds(),
                light_count: v.lights.map(|l| LightCount {
                    series: v.name.to_string(),
                    lights: l.scene.count,
                }),
            }
        })
        .collect();
    if spec.front {
        mark_front(&mut rows);
    }
    let row = |key: &str| {
        rows.iter()
            .find(|r| r.key == key)
            .ok_or_else(|| Error::Input(format!("{}: no row {key} to compare", spec.key)))
    };
    let comparisons = spec
        .comparisons
        .iter()
        .map(|c| {
            let a = row(c.a)?;
            let ceiling = c.part.map(|p| row(p).map(|p| a.ratio_to(p))).transpose()?;
            Ok(Comparison {
                name: c.name.to_string(),
                a: c.a.to_string(),
                b: c.b.to_string(),
                ratio: a.ratio_to(row(c.b)?),
                ceiling,
                part: c.part.map(str::to_string),
            })
        })
        .collect::<Result<Vec<_>, Error>>()?;
    Ok(Group {
        key: spec.key.to_string(),
        title: spec.title.to_string(),
        about: spec.about.to_string(),
        unit: spec.unit,
        front: spec.front,
        reps,
        elements,
        rows,
        comparisons,
    })
}

/// Sets `on_front` and `dominated_by` for every row with errors (not the bandwidth floor's nor
/// the parts').
fn mark_front(rows: &mut [Row]) {
    let compared: Vec<usize> = (0..rows.len())
        .filter(|&i| rows[i].role.has_errors() && rows[i].errors.is_some())
        .collect();
    let points: Vec<pareto::Point> = compared
        .iter()
        .map(|&i| pareto::Point {
            rounds: rows[i].rounds.clone(),
            error: rows[i].errors.map_or(f64::INFINITY, |e| e.max),
        })
        .collect();
    let by = pareto::dominated_by(&points);
    for (k, &i) in compared.iter().enumerate() {
        rows[i].on_front = Some(by[k].is_none());
        rows[i].dominated_by = by[k].map(|j| rows[compared[j]].name.clone());
    }
}

/// Dispatches per sample: enough that the default's sample lasts 2 ms on GPU timestamps or
/// 20 ms on the wall clock, at most 1000.
fn calibrate(harness: &Harness<'_>, cases: &[Case], default: usize) -> Result<u32, Error> {
    let Some(case) = cases.iter().find(|c| c.variant == default) else {
        return Ok(1);
    };
    let target = match harness.clock {
        Clock::Timestamps { .. } => 2e-3,
        Clock::Wall => 20e-3,
    };
    let once = (0..3)
        .map(|_| harness.time(&case.bound, 1))
        .collect::<Result<Vec<f64>, Error>>()?;
    let once = Spread::of(&once).median.max(1e-9);
    Ok((target / once).ceil().clamp(1.0, 1000.0) as u32)
}

/// The finite-difference step 2^-k, k = 2..=20, with the smallest max error in the group's
/// first setting over 64 Ki elements spread evenly through the inputs, leaving out the points
/// within 0.5 of the origin: the moving ripple has a cone tip there, which no step resolves
/// (every step's normal is off by about 1.2 rad at the tip itself; the table's max error shows it).
fn best_step(
    harness: &Harness<'_>,
    kernel: &kernels::Kernel,
    spec: &GroupSpec,
    truth: Truth,
    inputs: &[f32],
) -> Result<f32, Error> {
    let floats = spec.input.floats();
    let elements = inputs.len() / floats;
    let stride = (elements / (64 << 10)).max(1);
    let subset: Vec<f32> = inputs
        .chunks_exact(floats)
        .step_by(stride)
        .filter(|c| spec.input != groups::Input::Points || c[0].hypot(c[1]) > 0.5)
        .flatten()
        .copied()
        .collect();
    if subset.is_empty() {
        return Ok(0.25);
    }
    let buffers = harness.buffers(&subset, floats, spec.unit.floats(), None)?;
    let setting = &spec.settings[0];
    let exact = groups::exact(truth, setting, spec.input, &subset);
    let mut best = (f64::INFINITY, 0.25f32);
    for k in 2..=20 {
        let h = (0.5f32).powi(k);
        let mut params = setting.params;
        params.step = h;
        let bound = harness.bind(kernel, &buffers, params)?;
        let results = harness.results(&bound, &buffers)?;
        let error = Errors::of(spec.unit, &results, &exact).max;
        if error < best.0 {
            best = (error, h);
        }
    }
    Ok(best.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_readme_block_is_replaced_between_its_markers_only() {
        let doc = format!("# x\n{README_BEGIN}\nold\ntable\n{README_END}\nafter\n");
        let new = replace_readme_block(&doc, "new\n").unwrap();
        assert_eq!(
            new,
            format!("# x\n{README_BEGIN}\nnew\n{README_END}\nafter\n")
        );
        assert_eq!(replace_readme_block(&new, "new").unwrap(), new);
        let e = replace_readme_block("no markers", "x")
            .unwrap_err()
            .to_string();
        assert!(e.contains(README_BEGIN), "{e}");
        let e = replace_readme_block(&format!("{README_END}\n{README_BEGIN}"), "x").unwrap_err();
        assert!(e.to_string().contains(README_END), "{e}");
    }

    #[test]
    fn the_floor_kernel_moves_every_input_and_writes_every_result() {
        let gpu = Gpu::shared().expect("a GPU adapter");
        let mut harness = Harness::new(device::Device::wgpu(gpu)).unwrap();
        let kernel = harness
            .kernel("floor.wgsl", groups::FLOOR, &[], false, Bindings::Plain)
            .unwrap();
        // 8 points in (16 floats, 4 vec4s), 8 colours out (24 floats, 6 vec4s).
        let inputs: Vec<f32> = (0..16).map(|i| i as f32 + 0.5).collect();
        let buffers = harness.buffers(&inputs, 2, 3, None).unwrap();
        let bound = harness
            .bind_floor(&kernel, &buffers, Params::default())
            .unwrap();
        let out = harness.results(&bound, &buffers).unwrap();
        assert_eq!(&out[..16], &inputs[..]);
        // Past the inputs, each vec4 holds its own index.
        assert_eq!(&out[16..24], &[4.0, 4.0, 4.0, 4.0, 5.0, 5.0, 5.0, 5.0]);
    }
}
