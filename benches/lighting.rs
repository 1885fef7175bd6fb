//! `cargo bench`: candela's time-against-error benchmarks on the current adapter, the same code
//! as `candela bench`. Writes `target/candela-bench/<adapter>-<backend>.md` (under
//! `CARGO_TARGET_DIR` if set) with its plot (`.svg`, `.png`) and prints the markdown. Without `--bench` (as `cargo test --benches` runs it) a quick run.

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
        let written = report.write(&candela::bench::default_path(&report))?;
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
