//! Every verify case in a headless Chromium's WebGPU (Tint, Dawn, SwiftShader where there is no
//! GPU), on both numeric paths, judged against the twins within the same bounds as on wgpu's
//! adapters; fewer samples than `candela verify --browser` runs, the same edge and stress cases.
//!
//! Under CI (`CI` set) a missing browser fails; elsewhere the test prints SKIPPED. The browser's
//! WebGPU does not depend on `WGPU_BACKEND`, so the GL run of the suite leaves it out.

#[path = "common/chromium.rs"]
mod chromium;

use std::time::Duration;

use candela::verify;

/// Random samples per function and path: with the edge and stress cases, a few minutes on two
/// cores.
const SAMPLES: usize = 2_000;

#[test]
fn every_case_in_the_browser_keeps_its_bound() {
    let Some(browser) = chromium::browser_once() else {
        return;
    };
    let cases = verify::cases();
    let run = browser
        .with_timeout(Duration::from_secs(15 * 60))
        .sweep(&cases, SAMPLES, 1, |_| {})
        .unwrap_or_else(|e| panic!("{e}"));
    eprintln!("adapter: {}", run.adapter);
    // Every case reported, on each path where the paths differ.
    let mut names: Vec<&str> = run.reports.iter().map(|r| r.function.as_str()).collect();
    names.dedup();
    assert_eq!(names.len(), cases.len(), "{names:?}");
    let failed: Vec<String> = run
        .reports
        .iter()
        .filter(|r| !r.passed())
        .map(|r| {
            format!(
                "{}\n    first failure: {}",
                r.table_row(),
                r.first_failure.as_deref().unwrap_or("-")
            )
        })
        .collect();
    assert!(
        failed.is_empty(),
        "on {}, outside their bounds:\n{}",
        run.adapter,
        failed.join("\n")
    );
    for report in &run.reports {
        assert!(
            report.samples == SAMPLES && report.edge_cases > 0,
            "{}",
            report.table_row()
        );
    }
}
