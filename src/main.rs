//! `candela`: list the modules, compose a shader, or verify the WGSL against the f64 twin on the
//! current adapter.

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

fn modules() {
    for module in candela::MODULES {
        println!("{}  ({})", module.import_path, module.file_name);
        for item in candela::items(module) {
            println!("    {}", item.signature);
        }
    }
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
    print!("{}", composed.wgsl);
    Ok(true)
}

fn verify(samples: usize, seed: u64) -> Result<bool, candela::Error> {
    let gpu = candela::gpu::Gpu::new()?;
    let adapter = gpu.describe();
    println!("adapter: {adapter}");
    println!("samples per function: {samples} random + edge cases, seed {seed}\n");
    println!(
        "| function | samples | edge cases | max error | max bound | worst error/bound | result |"
    );
    println!("|---|---:|---:|---:|---:|---:|---|");
    let start = Instant::now();
    let mut all_passed = true;
    for (i, case) in candela::verify::cases().iter().enumerate() {
        let report = candela::verify::run_case(&gpu, case, samples, seed.wrapping_add(i as u64))?;
        all_passed &= report.passed();
        println!(
            "| `{}` | {} | {} | {:.2e} | {:.2e} | {:.3} | {} |",
            report.function,
            report.samples,
            report.edge_cases,
            report.max_error,
            report.max_bound,
            report.worst_ratio,
            if report.passed() {
                "pass".to_string()
            } else {
                format!("FAIL ({} of them)", report.failures)
            }
        );
        if let Some(failure) = &report.first_failure {
            println!("|  first failure: {failure} |||||||");
        }
    }
    println!(
        "\n{} in {:.1} s on {adapter}",
        if all_passed { "all passed" } else { "FAILED" },
        start.elapsed().as_secs_f64()
    );
    Ok(all_passed)
}
