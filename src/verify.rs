//! The GPU-against-twin sweep: every public WGSL function run on the GPU over random inputs from
//! its domain and hand-picked edge cases, each result compared with the f64 twin
//! ([`crate::reference`]) within the bound that WGSL's accuracy rules give ([`crate::accuracy`]).
//!
//! Results are judged on the CPU from the bits read back: a NaN or an infinity fails whatever the
//! bound (a shader cannot test for NaN itself; lavapipe folds `x != x` to false).

mod args;
pub(crate) mod cases;
pub mod contract;
mod declare;
pub(crate) mod sample;

use rand::SeedableRng;
use rand::rngs::StdRng;

use crate::Error;
use crate::gpu::{Call, Gpu};
use crate::variant::NumericRange;

pub use args::Args;
pub use cases::cases;
pub use declare::{Arg, ArgList, Declaration};

/// How one element's GPU result compares with the twin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measure {
    /// The largest `|gpu - twin|` over the result's components.
    pub error: f64,
    /// The bound of the component with the largest `error / bound`.
    pub bound: f64,
    /// The largest `error / bound` over the components (<= 1 passes; NaN if not finite).
    pub ratio: f64,
    /// Whether the bound's exact value and the twin disagree (a bug in one of them).
    pub twin_mismatch: bool,
    /// Whether some component's bound is 1 or more (in the compared scale): WGSL's rules leave
    /// that result undetermined (a determinant whose sign f32 cannot resolve, a ripple phase
    /// beyond f32's reach), so passing says only that it is finite.
    pub unresolved: bool,
}

impl Measure {
    /// Componentwise comparison of `gpu` with `twin` under per-component `bounds`, where
    /// `exact` is the bound model's own exact value (checked against the twin).
    pub fn compare(gpu: &[f32], twin: &[f64], bounds: &[f64], exact: &[f64]) -> Self {
        Self::compare_scaled(gpu, twin, bounds, exact, 1.0)
    }

    /// [`Measure::compare`] with errors and bounds divided by `scale`: relative to the result's
    /// magnitude, for results whose scale varies over many orders (the normal matrix).
    pub fn compare_scaled(
        gpu: &[f32],
        twin: &[f64],
        bounds: &[f64],
        exact: &[f64],
        scale: f64,
    ) -> Self {
        let scale = if scale > 0.0 && scale.is_finite() {
            scale
        } else {
            1.0
        };
        let mut measure = Measure {
            error: 0.0,
            bound: 0.0,
            ratio: 0.0,
            twin_mismatch: false,
            unresolved: false,
        };
        for i in 0..twin.len() {
            let g = f64::from(gpu[i]);
            let error = (g - twin[i]).abs() / scale;
            // The twin's own f64 rounding, relative to its value.
            let bound = (bounds[i] + 4.0 * f64::EPSILON * twin[i].abs()) / scale;
            measure.unresolved |= bound >= 1.0;
            let ratio = match (gpu[i].is_finite(), error == 0.0) {
                (false, _) => f64::NAN,
                (true, true) => 0.0,
                (true, false) => error / bound,
            };
            if !measure.ratio.is_nan() && (ratio.is_nan() || ratio > measure.ratio) {
                measure.ratio = ratio;
                measure.bound = bound;
            }
            measure.error = measure.error.max(error);
            // Where the bound is 1 or more it promises nothing the values could disagree on.
            let scale = 1.0 + twin[i].abs();
            if bounds[i] < 1.0 && (exact[i] - twin[i]).abs() > 1e-9 * scale {
                measure.twin_mismatch = true;
            }
        }
        measure
    }

    /// Whether the result is finite, within its bound, and the bound model agrees with the twin.
    pub fn passes(&self) -> bool {
        self.ratio <= 1.0 && !self.twin_mismatch
    }
}

/// A random element's packed arguments, from the domain of the numeric path.
pub type Sampler = Box<dyn Fn(&mut StdRng, NumericRange) -> Vec<f32> + Send + Sync>;
/// A set of elements' packed arguments.
pub type Elements = Box<dyn Fn() -> Vec<Vec<f32>> + Send + Sync>;
/// Compares one element's GPU result with the twin (see [`Case::check`]).
pub type Check = Box<dyn Fn(&mut Args<'_>, &[f32], NumericRange) -> Measure + Send + Sync>;

/// One public WGSL function with its domain, edge cases, twin and bound, as the sweep runs it:
/// made from the function's typed [`Declaration`].
pub struct Case {
    /// The call: the function's path, argument and result types.
    pub call: Call,
    /// The domain the random inputs come from, on each numeric path where they differ.
    pub domain: &'static str,
    /// Which WGSL accuracy rules the bound is built from.
    pub rule: &'static str,
    /// One random element's packed arguments, from the domain of the numeric path.
    pub sample: Sampler,
    /// Hand-picked elements: degenerate, extreme and textbook inputs.
    pub edges: Elements,
    /// Stress elements: adversarial sets built from the degenerate cases of each argument.
    pub stress: Elements,
    /// Compares one element's result with the twin: (the element's arguments, read by the
    /// call's types, the GPU's result, and the numeric path it was composed for).
    pub check: Check,
}

impl Case {
    /// The function's full path.
    pub fn name(&self) -> &str {
        &self.call.function
    }

    /// The case with its call changed by `f` (shader defs, a bound buffer).
    pub fn with_call(mut self, f: impl FnOnce(Call) -> Call) -> Self {
        self.call = f(self.call);
        self
    }

    /// The seed of this function's random samples in a sweep seeded `seed`: mixed with the
    /// function's name (FNV-1a), so that a function's samples do not depend on where it is listed.
    pub fn seed(&self, seed: u64) -> u64 {
        let name = self.name().bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        });
        seed ^ name
    }
}

/// The outcome of one function's sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The function's full path.
    pub function: String,
    /// The numeric path it was composed for, or `None` where both paths compose to the same
    /// code (it was run once).
    pub range: Option<NumericRange>,
    /// Random samples checked.
    pub samples: usize,
    /// Hand-picked edge cases and stress inputs checked.
    pub edge_cases: usize,
    /// The largest `|gpu - twin|` over the random samples (edge cases include points where
    /// nothing is promised, such as ripple phases beyond f32's reach).
    pub max_error: f64,
    /// The largest finite bound over the random samples.
    pub max_bound: f64,
    /// The largest `error / bound` (<= 1 passes).
    pub worst_ratio: f64,
    /// The bound at the worst ratio.
    pub bound_at_worst: f64,
    /// Elements whose result was NaN or infinite.
    pub non_finite: usize,
    /// Random samples whose bound is 1 or more: WGSL leaves them undetermined, so they pass on
    /// finiteness alone (see [`Measure::unresolved`]).
    pub unresolved: usize,
    /// Elements that failed (outside the bound, not finite, or bound and twin disagreeing),
    /// edge cases included.
    pub failures: usize,
    /// The first failure: its arguments, the GPU's result and the measure.
    pub first_failure: Option<String>,
    /// The element with the worst ratio: its arguments, the GPU's result and the measure.
    pub worst: Option<String>,
}

impl Report {
    /// Whether every element passed.
    pub fn passed(&self) -> bool {
        self.failures == 0
    }
}

/// Runs `case` on the GPU over `samples` random elements (seeded) and its edge and stress cases,
/// on each numeric path: one report where both paths compose to the same code, else one per
/// path, the ordinary (default) one first.
pub fn run_case(gpu: &Gpu, case: &Case, samples: usize, seed: u64) -> Result<Vec<Report>, Error> {
    let calls: Vec<Call> = NumericRange::ALL
        .iter()
        .map(|&range| on_path(&case.call, range))
        .collect();
    let [ordinary, full] = [&calls[0], &calls[1]].map(|call| gpu.composed_wgsl(call));
    if ordinary? == full? {
        let mut report = run_with(gpu, case, NumericRange::Ordinary, samples, seed)?;
        report.range = None;
        return Ok(vec![report]);
    }
    NumericRange::ALL
        .iter()
        .map(|&range| run_with(gpu, case, range, samples, seed))
        .collect()
}

/// `call` with the defs of the numeric path `range` added to its own.
pub(crate) fn on_path(call: &Call, range: NumericRange) -> Call {
    let mut call = call.clone();
    call.defs.extend(range.defs());
    call
}

/// Runs `case` composed for `range`, its samples drawn from that path's domain.
pub fn run_with(
    gpu: &Gpu,
    case: &Case,
    range: NumericRange,
    samples: usize,
    seed: u64,
) -> Result<Report, Error> {
    let (inputs, edges) = inputs(case, range, samples, seed)?;
    let kernel = gpu.kernel(&on_path(&case.call, range))?;
    let outputs = kernel.run(gpu, &inputs)?;
    Ok(judge(case, range, &inputs, &outputs, edges))
}

/// The packed inputs of `case`'s sweep on `range`: its finite edge and stress elements first,
/// then `samples` random ones (seeded) from that path's domain; and how many edge elements
/// lead. What [`run_with`] runs, and the browser sweep sends to its page.
pub(crate) fn inputs(
    case: &Case,
    range: NumericRange,
    samples: usize,
    seed: u64,
) -> Result<(Vec<f32>, usize), Error> {
    let mut rng = StdRng::seed_from_u64(seed);
    let floats = case.call.input_floats();
    // The contract is about finite inputs: stress sets built by arithmetic may overflow. (A
    // `u32` argument travels as an f32's bits, which may read as anything.)
    let floats_of = float_positions(&case.call.args);
    let edges: Vec<Vec<f32>> = (case.edges)()
        .into_iter()
        .chain((case.stress)())
        .filter(|e| {
            e.iter()
                .zip(floats_of.iter().chain(std::iter::repeat(&true)))
                .all(|(x, &float)| !float || x.is_finite())
        })
        .collect();
    let mut inputs = Vec::with_capacity((samples + edges.len()) * floats);
    for edge in &edges {
        if edge.len() != floats {
            return Err(Error::Input(format!(
                "an edge case of {} has {} floats, not {floats}",
                case.name(),
                edge.len()
            )));
        }
        inputs.extend_from_slice(edge);
    }
    for _ in 0..samples {
        let sample = (case.sample)(&mut rng, range);
        if sample.len() != floats {
            return Err(Error::Input(format!(
                "a sample of {} has {} floats, not {floats}",
                case.name(),
                sample.len()
            )));
        }
        inputs.extend(sample);
    }
    Ok((inputs, edges.len()))
}

/// For each packed float of an element, whether it is an f32 (not the bits of a `u32`).
fn float_positions(args: &[crate::gpu::ArgType]) -> Vec<bool> {
    use crate::gpu::ArgType;
    fn walk(ty: &ArgType, out: &mut Vec<bool>) {
        match ty {
            ArgType::U32 => out.push(false),
            ArgType::Struct { fields, .. } => fields.iter().for_each(|f| walk(f, out)),
            ArgType::Array { element, len } => (0..*len).for_each(|_| walk(element, out)),
            other => out.extend(std::iter::repeat_n(true, other.floats())),
        }
    }
    let mut out = Vec::new();
    args.iter().for_each(|a| walk(a, &mut out));
    out
}

/// Compares every element's GPU result (composed for `range`) with the twin; the first
/// `edge_cases` elements are the case's edge cases.
pub fn judge(
    case: &Case,
    range: NumericRange,
    inputs: &[f32],
    outputs: &[f32],
    edge_cases: usize,
) -> Report {
    let floats = case.call.input_floats();
    let out_floats = case.call.ret.floats();
    let mut report = Report {
        function: case.name().to_string(),
        range: Some(range),
        samples: (inputs.len() / floats).saturating_sub(edge_cases),
        edge_cases,
        max_error: 0.0,
        max_bound: 0.0,
        worst_ratio: 0.0,
        bound_at_worst: 0.0,
        non_finite: 0,
        unresolved: 0,
        failures: 0,
        first_failure: None,
        worst: None,
    };
    let elements = inputs.chunks(floats).zip(outputs.chunks(out_floats));
    for (i, (args, result)) in elements.enumerate() {
        let mut reader = Args::new(&case.call.args, args);
        let mut measure = (case.check)(&mut reader, result, range);
        let misread = reader.finish().err();
        if misread.is_some() {
            // A check that misreads its arguments measured nothing: fail the element.
            measure.ratio = f64::NAN;
        }
        if result.iter().any(|x| !x.is_finite()) {
            report.non_finite += 1;
        }
        if i >= edge_cases {
            report.unresolved += usize::from(measure.unresolved);
            report.max_error = report.max_error.max(measure.error);
            if measure.bound.is_finite() {
                report.max_bound = report.max_bound.max(measure.bound);
            }
        }
        if !report.worst_ratio.is_nan()
            && (measure.ratio.is_nan() || measure.ratio > report.worst_ratio)
        {
            report.worst_ratio = measure.ratio;
            report.bound_at_worst = measure.bound;
            report.worst = Some(describe(args, result, &measure, misread.as_ref()));
        }
        if !measure.passes() {
            report.failures += 1;
            if report.first_failure.is_none() {
                report.first_failure = Some(describe(args, result, &measure, misread.as_ref()));
            }
        }
    }
    report
}

fn describe(args: &[f32], result: &[f32], measure: &Measure, misread: Option<&Error>) -> String {
    if let Some(e) = misread {
        return format!("args {args:?} -> gpu {result:?}: the check misread its arguments: {e}");
    }
    format!(
        "args {args:?} -> gpu {result:?}: error {:.3e}, bound {:.3e}{}",
        measure.error,
        measure.bound,
        if measure.twin_mismatch {
            " (the bound model disagrees with the twin)"
        } else {
            ""
        }
    )
}

/// Runs every case on each numeric path; `samples` random elements each, seeded by
/// [`Case::seed`].
pub fn sweep(gpu: &Gpu, samples: usize, seed: u64) -> Result<Vec<Report>, Error> {
    let mut reports = Vec::new();
    for case in &cases() {
        reports.extend(run_case(gpu, case, samples, case.seed(seed))?);
    }
    Ok(reports)
}
