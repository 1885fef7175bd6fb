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
        /// Also write the accuracy contract with this adapter's results to this markdown file
        /// (docs/accuracy.md), keeping other adapters' sections.
        #[arg(long, value_name = "FILE")]
        write: Option<std::path::PathBuf>,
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
        Command::Verify {
            samples,
            seed,
            write,
        } => verify(samples, seed, write.as_deref()),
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

fn verify(
    samples: usize,
    seed: u64,
    write: Option<&std::path::Path>,
) -> Result<bool, candela::Error> {
    use candela::verify::{self, contract};
    let gpu = candela::gpu::Gpu::new()?;
    let adapter = gpu.describe();
    out!("adapter: {adapter}");
    out!("samples per function: {samples} random + edge and stress cases, seed {seed}\n");
    out!("{}", contract::TABLE_HEADER);
    let start = Instant::now();
    let cases = verify::cases();
    let mut reports = Vec::new();
    for (i, case) in cases.iter().enumerate() {
        let report = verify::run_case(&gpu, case, samples, seed.wrapping_add(i as u64))?;
        out!("{}", report.table_row());
        if let Some(failure) = &report.first_failure {
            out!("|  first failure: {failure} ||||||||");
        }
        reports.push(report);
    }
    let all_passed = reports.iter().all(|r| r.passed());
    out!(
        "\n{} in {:.1} s on {adapter}",
        if all_passed { "all passed" } else { "FAILED" },
        start.elapsed().as_secs_f64()
    );
    if let Some(path) = write {
        let shown = path.display().to_string();
        let existing = match std::fs::read_to_string(path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
            Err(source) => {
                return Err(candela::Error::Io {
                    path: shown,
                    source,
                });
            }
        };
        let section = contract::section(&adapter, samples, seed, &reports);
        let document = contract::document(&cases, &existing, &adapter, &section);
        std::fs::write(path, document).map_err(|source| candela::Error::Io {
            path: shown.clone(),
            source,
        })?;
        out!("wrote {shown}");
    }
    Ok(all_passed)
}
