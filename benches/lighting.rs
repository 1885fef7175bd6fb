//! `cargo bench`: candela's time-against-error benchmarks on the current adapter, the same code
//! as `candela bench`. Writes `target/candela-bench/<adapter>-<backend>.md` (under `CARGO_TARGET_DIR` if set) with its plot (`.svg`, `.png`)
//! and prints the markdown. Without `--bench` (as `cargo test --benches` runs it) a quick run.

use std::process::ExitCode;

fn main() -> ExitCode {
    let full = std::env::args().any(|a| a == "--bench");
    let config = if full {
        candela::bench::Config::full()
    } else {
        candela::bench::Config::quick()
    };
    let result = candela::gpu::Gpu::new().and_then(|gpu| {
        let report = candela::bench::run(&gpu, &config)?;
        let target = std::env::var_os("CARGO_TARGET_DIR")
            .map(std::path::PathBuf::from)
            .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
        let dir = target.join("candela-bench");
        let written = report.write(
            &dir.join(candela::bench::file_stem(&report))
                .with_extension("md"),
        )?;
        Ok((report, written))
    });
    match result {
        Ok((report, written)) => {
            println!("{}", report.markdown());
            for path in written {
                eprintln!("wrote {}", path.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("candela bench: {e}");
            ExitCode::FAILURE
        }
    }
}
