//! `candela`: list the modules, compose a shader, or verify the WGSL against the f64 twin on the
//! current adapter.

use std::fmt::Display;
use std::io::Write;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "candela",
    version,
    about = "Composable WGSL lighting modules for wgpu"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the WGSL modules, their import paths and their items.
    Modules,
    /// Compose a shader that imports candela's modules and print the validated WGSL.
    Compose {
        /// The top-level WGSL file.
        file: std::path::PathBuf,
        /// A shader def, NAME or NAME=VALUE (true, false, an i32, or a u32 with a `u` suffix).
        #[arg(long = "def", value_name = "NAME[=VALUE]")]
        defs: Vec<String>,
    },
    /// List every pipeline variant with its cost in naga IR, as a markdown table.
    Variants {
        /// Only this pipeline: lit, lit_view, surface or lamp.
        #[arg(long)]
        pipeline: Option<String>,
    },
    /// Run every public WGSL function on the GPU against its f64 twin and print one row each.
    Verify {
        /// Random samples per function (edge cases come on top).
        #[arg(long, default_value_t = 1_000_000)]
        samples: usize,
        /// Seed of the random inputs.
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Modules => {
            modules();
            Ok(true)
        }
        Command::Compose { file, defs } => compose(&file, &defs),
        Command::Verify { samples, seed } => verify(samples, seed),
        Command::Variants { pipeline } => variants(pipeline.as_deref()),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

/// `println!` through [`emit`].
macro_rules! out {
    ($($t:tt)*) => {
        emit(format_args!($($t)*))
    };
}

/// Prints a line; a closed pipe (`candela variants | head`) ends the program quietly.
fn emit(line: impl Display) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{line}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(2);
    }
}

fn modules() {
    for module in candela::MODULES {
        out!("{}  ({})", module.import_path, module.file_name);
        for item in candela::items(module) {
            out!("    {}", item.signature);
        }
    }
}

fn variants(only: Option<&str>) -> Result<bool, candela::Error> {
    use candela::variant::{Pipeline, Variant};
    let pipelines: Vec<Pipeline> = match only {
        None => Pipeline::ALL.to_vec(),
        Some(name) => match Pipeline::ALL.iter().find(|p| p.name() == name) {
            Some(p) => vec![*p],
            None => {
                let known: Vec<&str> = Pipeline::ALL.iter().map(|p| p.name()).collect();
                return Err(candela::Error::Input(format!(
                    "unknown pipeline `{name}`; the pipelines are {}",
                    known.join(", ")
                )));
            }
        },
    };
    let mut shaders = candela::pipelines::PipelineShaders::new()?;
    emit(candela::cost::TABLE_HEADER);
    for pipeline in pipelines {
        for variant in Variant::all(pipeline) {
            let composed = shaders.get(pipeline, variant)?;
            emit(candela::cost::table_row(&variant.name(pipeline), &composed));
        }
    }
    Ok(true)
}

fn compose(file: &std::path::Path, defs: &[String]) -> Result<bool, candela::Error> {
    let path = file.display().to_string();
    let source = std::fs::read_to_string(file).map_err(|source| candela::Error::Io {
        path: path.clone(),
        source,
    })?;
    let defs = defs
        .iter()
        .map(|d| candela::parse_def(d))
        .collect::<Result<Vec<_>, _>>()?;
    let composed = candela::Shaders::new()?.compose(&path, &source, &defs)?;
    emit(composed.wgsl.trim_end());
    Ok(true)
}

fn verify(samples: usize, seed: u64) -> Result<bool, candela::Error> {
    let gpu = candela::gpu::Gpu::new()?;
    let adapter = gpu.describe();
    out!("adapter: {adapter}");
    out!("samples per function: {samples} random + edge cases, seed {seed}\n");
    out!(
        "| function | samples | edge cases | max error | max bound | worst error/bound | unresolved | result |"
    );
    out!("|---|---:|---:|---:|---:|---:|---:|---|");
    let start = Instant::now();
    let mut all_passed = true;
    for (i, case) in candela::verify::cases().iter().enumerate() {
        let report = candela::verify::run_case(&gpu, case, samples, seed.wrapping_add(i as u64))?;
        all_passed &= report.passed();
        out!(
            "| `{}` | {} | {} | {:.2e} | {:.2e} | {:.3} | {} | {} |",
            report.function,
            report.samples,
            report.edge_cases,
            report.max_error,
            report.max_bound,
            report.worst_ratio,
            report.unresolved,
            if report.passed() {
                "pass".to_string()
            } else {
                format!("FAIL ({} of them)", report.failures)
            }
        );
        if let Some(failure) = &report.first_failure {
            out!("|  first failure: {failure} ||||||||");
        }
    }
    out!(
        "\n{} in {:.1} s on {adapter}",
        if all_passed { "all passed" } else { "FAILED" },
        start.elapsed().as_secs_f64()
    );
    Ok(all_passed)
}
