//! Renders candela's lit sphere on this crate's wgpu and prints what the check found; exits
//! with 1 where a pixel is not within its bound of the twin.

fn main() {
    match candela_wgpu31::render_and_check() {
        Ok(report) => {
            println!(
                "{} ({}): {} pixels, max error {:.2e}, centre {:?}, {} outside their bound",
                report.adapter,
                report.backend,
                report.pixels,
                report.max_error,
                report.centre,
                report.failures.len()
            );
            for f in report.failures.iter().take(10) {
                println!("  {f}");
            }
            if !report.failures.is_empty() {
                std::process::exit(1);
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
