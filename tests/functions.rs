//! Every public WGSL function, from its one declaration (`src/functions/<module>.rs`), as two
//! tests named after it (`cargo test --test functions -- lambert`):
//!
//! - `<function>::declaration`, on the CPU: the kernel that calls the function with the
//!   declared argument types composes and validates, and on every edge, stress and sampled input
//!   the bound's exact value agrees with the twin, so an argument-order or type mistake in a
//!   declaration fails here before any GPU runs.
//! - `<function>::gpu`, the accuracy contract: 1M random samples from its domain plus its edge
//!   and stress cases, on the GPU against the f64 twin, on each numeric path. Pass means no NaN
//!   or Inf for any finite input, the documented value at degenerate points and the bound from
//!   WGSL's accuracy rules everywhere else.

mod common;

use candela::variant::NumericRange;
use candela::verify::{self, Args, Case};
use libtest_mimic::{Arguments, Failed, Trial};
use rand::SeedableRng;

/// Random samples per function and numeric path on the GPU.
const SAMPLES: usize = 1_000_000;
/// Random samples per path whose twin and bound are compared on the CPU.
const CPU_SAMPLES: usize = 2_000;
/// The base seed, as `candela verify` takes it by default, so the tests and the recorded
/// contract in docs/accuracy.md see the same samples.
const SEED: u64 = 1;

fn main() {
    let arguments = Arguments::from_args();
    let mut trials = Vec::new();
    for case in verify::cases() {
        let name = case.name().to_string();
        trials.push(Trial::test(format!("{name}::declaration"), {
            let name = name.clone();
            move || declaration(&name)
        }));
        trials.push(Trial::test(format!("{name}::gpu"), move || gpu(&case)));
    }
    libtest_mimic::run(&arguments, trials).exit();
}

fn find(function: &str) -> Result<Case, Failed> {
    verify::cases()
        .into_iter()
        .find(|c| c.name() == function)
        .ok_or_else(|| format!("no case for {function}").into())
}

fn declaration(function: &str) -> Result<(), Failed> {
    let case = find(function)?;
    let mut shaders = candela::Shaders::new().map_err(|e| e.to_string())?;
    for range in NumericRange::ALL {
        let mut defs = case.call.defs.clone();
        defs.extend(range.defs());
        let source = case.call.kernel_source().map_err(|e| e.to_string())?;
        if let Err(e) = shaders.compose("kernel.wgsl", &source, &defs) {
            let signature = signature(function).unwrap_or_default();
            return Err(format!(
                "{function} declared with arguments {:?} and result {:?} does not compose \
                 against `{signature}`: {e}",
                case.call.args, case.call.ret
            )
            .into());
        }
        let mut rng = rand::rngs::StdRng::seed_from_u64(case.seed(SEED));
        let samples = (0..CPU_SAMPLES).map(|_| (case.sample)(&mut rng, range));
        let zeros = vec![0.0f32; case.call.ret.floats()];
        let inputs = (case.edges)()
            .into_iter()
            .chain((case.stress)())
            .chain(samples);
        for input in inputs {
            let mut args = Args::new(&case.call.args, &input);
            let measure = (case.check)(&mut args, &zeros, range);
            args.finish()
                .map_err(|e| format!("{function}: the check misreads {input:?}: {e}"))?;
            if measure.twin_mismatch {
                return Err(format!(
                    "{function} ({}): the bound's exact value and the twin disagree at {input:?}",
                    range.label()
                )
                .into());
            }
        }
    }
    Ok(())
}

/// The function's WGSL signature, as `candela modules` lists it.
fn signature(function: &str) -> Option<String> {
    let (module, name) = function.rsplit_once("::")?;
    let module = candela::find_module(module)?;
    candela::items(module)
        .into_iter()
        .find(|item| item.kind == "fn" && item.name == name)
        .map(|item| item.signature)
}

fn gpu(case: &Case) -> Result<(), Failed> {
    let gpu = common::gpu();
    let reports = verify::run_case(gpu, case, SAMPLES, case.seed(SEED))?;
    let mut failed = Vec::new();
    for report in &reports {
        eprintln!(
            "{} on {} (rule: {})",
            report.table_row(),
            gpu.describe(),
            case.rule
        );
        if report.samples != SAMPLES || report.edge_cases <= 10 {
            failed.push(format!(
                "{} samples and {} edge and stress cases, expected {SAMPLES} and more than 10",
                report.samples, report.edge_cases
            ));
        }
        if report.non_finite > 0 || !report.passed() {
            failed.push(format!(
                "{} ({}): {} failures, {} not finite, first: {:?}",
                report.function,
                report.range.map_or("both paths", |r| r.label()),
                report.failures,
                report.non_finite,
                report.first_failure
            ));
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(failed.join("\n").into())
    }
}
