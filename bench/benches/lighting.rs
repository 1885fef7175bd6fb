//! `cargo bench -p candela-bench`: candela's time-against-error benchmarks on the current
//! adapter, the same code as `candela bench`. Writes `target/candela-bench/<adapter>-<backend>.md`
//! (in the target directory the bench was built in) with its plot (`.svg`, `.png`) and prints the
//! markdown. Without `--bench` (as `cargo test --benches` runs it) a quick run.

use std::path::PathBuf;
use std::process::ExitCode;

/// The target directory this bench was built in: `CARGO_TARGET_DIR` where set, else three folders
/// above the executable (`target/release/deps/lighting-...`). cargo runs a bench in its package's
/// folder, not the workspace's, so a relative `target/` would land in `bench/target/`.
fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .or_else(|| {
            let exe = std::env::current_exe().ok()?;
            exe.ancestors().nth(3).map(PathBuf::from)
        })
        .unwrap_or_else(|| PathBuf::from("target"))
}

fn main() -> ExitCode {
    let full = std::env::args().any(|a| a == "--bench");
    let config = if full {
        candela_bench::Config::full()
    } else {
        candela_bench::Config::quick()
    };
    let result = candela::gpu::Gpu::new().and_then(|gpu| {
        let report = candela_bench::run(&gpu, &config)?;
        let written = report.write(&candela_bench::path_under(&target_dir(), &report))?;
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
