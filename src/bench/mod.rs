//! Run time against error, on the current adapter, for every choice candela makes: the specular
//! power, the ripple's normal, how time enters, the normal transform, specialised pipelines
//! against the uber-shader, candela's composed shader against a tutorial's hand-written one, and
//! the memory-bandwidth floor. `cargo bench` and `candela bench` both run [`run`].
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
//! let report = candela::bench::run(&gpu, &candela::bench::Config::quick())?;
//! println!("{}", report.markdown());
//! # Ok::<(), candela::Error>(())
//! ```

mod composition;
mod frames;
mod groups;
mod kernels;
mod markdown;
pub mod pareto;
mod plot;
pub mod stats;
mod targets;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};

pub use composition::ComposeTimes;
pub use frames::FrameTime;
pub use groups::Role;
pub use groups::{FLOOR, NORMALS, RIPPLE, SHADING, TIME, TUTORIAL};
pub use kernels::{Clock, LAYOUT, Params};
pub use targets::Target;

use crate::Error;
use crate::gpu::Gpu;
use groups::{GroupSpec, Truth};
use kernels::Harness;
use stats::{Errors, Spread, Unit};

/// How much to measure.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// Elements per dispatch (at least 4 Mi for figures worth reporting).
    pub elements: usize,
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
}

impl Config {
    /// The full benchmark: 4 Mi elements, 11 rounds, grids from 100 x 100 to 1000 x 1000.
    pub fn full() -> Self {
        Self {
            elements: 4 << 20,
            rounds: 11,
            seed: 1,
            grids: vec![100, 200, 500, 1000],
            frame_size: 512,
            compose: true,
            progress: true,
        }
    }

    /// A quick run that checks the benchmark works (64 Ki elements, 3 rounds, small grids): its
    /// times say little.
    pub fn quick() -> Self {
        Self {
            elements: 64 << 10,
            rounds: 3,
            grids: vec![20, 50],
            frame_size: 128,
            ..Self::full()
        }
    }

    /// Whether the run is big enough for its figures to be reported: 4 Mi elements and at least
    /// 9 rounds, the sizes at which the method's ratios are stable.
    pub fn is_full_size(&self) -> bool {
        self.elements >= 4 << 20 && self.rounds >= 9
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
    /// Time over the group's floor's, per round.
    pub floor_ratio: Spread,
    /// Errors against the twin, worst over the settings (`None` for the floor).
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
    /// Dispatches per sample.
    pub reps: u32,
    /// The rows, in the group's order.
    pub rows: Vec<Row>,
}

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
pub fn default_path(report: &Report) -> std::path::PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR").map_or_else(
        || std::path::PathBuf::from("target"),
        std::path::PathBuf::from,
    );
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

/// Runs every group, then the composition and frame-time measurements, on `gpu`.
pub fn run(gpu: &Gpu, config: &Config) -> Result<Report, Error> {
    if config.elements == 0 || config.rounds == 0 {
        return Err(Error::Input(
            "a benchmark needs at least one element and one round".into(),
        ));
    }
    let specs = groups::groups();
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
    let mut harness = Harness::new(gpu)?;
    let mut groups = Vec::new();
    for spec in &specs {
        progress.set_message(spec.title.to_string());
        groups.push(run_group(&mut harness, spec, config, &progress)?);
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
    let frames = frames::measure(gpu, config, &progress)?;
    progress.finish_and_clear();
    let info = gpu.adapter_info();
    let mut report = Report {
        adapter: gpu.describe(),
        name: info.name.clone(),
        backend: format!("{:?}", info.backend),
        device_type: format!("{:?}", info.device_type),
        clock: harness.clock,
        clock_fallbacks: harness.fallbacks(),
        config: config.clone(),
        groups,
        compose,
        frames,
        targets: Vec::new(),
    };
    report.targets = targets::evaluate(&report);
    Ok(report)
}

/// One kernel of a group in one setting, ready to time.
struct Case {
    variant: usize,
    setting: usize,
    bound: kernels::Bound,
}

fn run_group(
    harness: &mut Harness<'_>,
    spec: &GroupSpec,
    config: &Config,
    progress: &ProgressBar,
) -> Result<Group, Error> {
    let inputs = spec.input.generate(config.elements, config.seed);
    let (in_floats, out_floats) = (spec.input.floats(), spec.unit.floats());
    let buffers = harness.buffers(&inputs, in_floats, out_floats)?;
    let mut kernels = Vec::new();
    for v in &spec.variants {
        let (file, source) = v.source.unwrap_or((spec.file, spec.source));
        kernels.push(harness.kernel(file, source, v.defs, v.as_text)?);
    }
    let steps: Vec<Option<f32>> = spec
        .variants
        .iter()
        .zip(&kernels)
        .map(|(v, k)| {
            v.step_search
                .then(|| best_step(harness, k, spec, v.truth, &inputs))
                .transpose()
        })
        .collect::<Result<_, _>>()?;
    let mut cases = Vec::new();
    for (vi, v) in spec.variants.iter().enumerate() {
        for (si, s) in spec.settings.iter().enumerate() {
            let mut params = s.params;
            params.flags = v.flags;
            params.step = steps[vi].unwrap_or(0.0);
            let bound = if v.role == Role::Floor {
                harness.bind_floor(&buffers, params)
            } else {
                harness.bind(&buffers, params)
            };
            cases.push(Case {
                variant: vi,
                setting: si,
                bound,
            });
        }
    }
    // Results first (which also warms every pipeline up), against the twin.
    let mut truths: HashMap<(Truth, usize), Vec<f64>> = HashMap::new();
    let mut errors: Vec<Vec<(String, Errors)>> = vec![Vec::new(); spec.variants.len()];
    for case in &cases {
        let v = &spec.variants[case.variant];
        let results = harness.results(&kernels[case.variant], &case.bound, &buffers)?;
        if v.truth == Truth::None {
            continue;
        }
        let setting = &spec.settings[case.setting];
        let exact = truths
            .entry((v.truth, case.setting))
            .or_insert_with(|| groups::exact(v.truth, setting, spec.input, &inputs));
        errors[case.variant].push((
            setting.label.clone(),
            Errors::of(spec.unit, &results, exact),
        ));
    }
    drop(truths);
    let default = spec
        .variants
        .iter()
        .position(|v| v.role == Role::Default)
        .unwrap_or(0);
    let floor = spec.variants.iter().position(|v| v.role == Role::Floor);
    let reps = calibrate(harness, &kernels[default], &cases, default)?;
    // times[case][round], seconds per element.
    let mut times = vec![Vec::with_capacity(config.rounds); cases.len()];
    let per_element = f64::from(reps) * config.elements as f64;
    for round in 0..config.rounds {
        let order: Vec<usize> = if round % 2 == 0 {
            (0..cases.len()).collect()
        } else {
            (0..cases.len()).rev().collect()
        };
        for i in order {
            let case = &cases[i];
            let t = harness.time(&kernels[case.variant], &case.bound, reps)?;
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
                spec.variants[case.variant].key,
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
    let ratio_to = |vi: usize, base: usize| {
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
                key: v.key.to_string(),
                name: v.name.to_string(),
                role: v.role,
                about: v.about.to_string(),
                time: Spread::of(&worst[vi]),
                rounds: worst[vi].clone(),
                ratio: ratio_to(vi, default),
                floor_ratio: floor.map_or(
                    Spread {
                        median: f64::NAN,
                        low: f64::NAN,
                        high: f64::NAN,
                    },
                    |f| ratio_to(vi, f),
                ),
                errors,
                per_setting,
                step: steps[vi],
                on_front: None,
                dominated_by: None,
                build: kernels[vi].build.as_secs_f64(),
            }
        })
        .collect();
    if spec.front {
        mark_front(&mut rows);
    }
    Ok(Group {
        key: spec.key.to_string(),
        title: spec.title.to_string(),
        about: spec.about.to_string(),
        unit: spec.unit,
        front: spec.front,
        reps,
        rows,
    })
}

/// Sets `on_front` and `dominated_by` for every row but the floor's.
fn mark_front(rows: &mut [Row]) {
    let compared: Vec<usize> = (0..rows.len())
        .filter(|&i| rows[i].role != Role::Floor && rows[i].errors.is_some())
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
fn calibrate(
    harness: &Harness<'_>,
    kernel: &kernels::Kernel,
    cases: &[Case],
    default: usize,
) -> Result<u32, Error> {
    let Some(case) = cases.iter().find(|c| c.variant == default) else {
        return Ok(1);
    };
    let target = match harness.clock {
        Clock::Timestamps { .. } => 2e-3,
        Clock::Wall => 20e-3,
    };
    let once = (0..3)
        .map(|_| harness.time(kernel, &case.bound, 1))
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
    let buffers = harness.buffers(&subset, floats, spec.unit.floats())?;
    let setting = &spec.settings[0];
    let exact = groups::exact(truth, setting, spec.input, &subset);
    let mut best = (f64::INFINITY, 0.25f32);
    for k in 2..=20 {
        let h = (0.5f32).powi(k);
        let mut params = setting.params;
        params.step = h;
        let bound = harness.bind(&buffers, params);
        let results = harness.results(kernel, &bound, &buffers)?;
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
        let mut harness = Harness::new(gpu).unwrap();
        let kernel = harness
            .kernel("floor.wgsl", groups::FLOOR, &[], false)
            .unwrap();
        // 8 points in (16 floats, 4 vec4s), 8 colours out (24 floats, 6 vec4s).
        let inputs: Vec<f32> = (0..16).map(|i| i as f32 + 0.5).collect();
        let buffers = harness.buffers(&inputs, 2, 3).unwrap();
        let bound = harness.bind_floor(&buffers, Params::default());
        let out = harness.results(&kernel, &bound, &buffers).unwrap();
        assert_eq!(&out[..16], &inputs[..]);
        // Past the inputs, each vec4 holds its own index.
        assert_eq!(&out[16..24], &[4.0, 4.0, 4.0, 4.0, 5.0, 5.0, 5.0, 5.0]);
    }
}
