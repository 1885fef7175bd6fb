//! The benchmark in a headless Chromium's WebGPU (Tint compiles the kernels' text, Dawn runs
//! them): every group and variant runs there, its results are read back and compared with the
//! twin, and the report names the browser's adapter. As in `bench.rs`, the figures asserted are
//! the ones that follow from the formulas, not from this adapter's speed; no time is asserted.
//!
//! Under CI (`CI` set) a missing browser fails; elsewhere the test prints SKIPPED. The browser's
//! WebGPU does not depend on `WGPU_BACKEND`, so the GL run of the suite leaves it out.

#[path = "../../tests/common/chromium.rs"]
mod chromium;

use std::time::Duration;

use candela_bench::{self as bench, Config};

#[test]
fn every_group_runs_in_the_browser_and_is_compared_with_the_twin() {
    let Some(browser) = chromium::browser_once() else {
        return;
    };
    let config = Config {
        elements: 16 << 10,
        gpu_elements: 16 << 10,
        rounds: 1,
        grids: vec![8],
        compose: false,
        progress: false,
        ..Config::quick()
    };
    let report = bench::run_in_browser(&browser.with_timeout(Duration::from_secs(600)), &config)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        report.adapter.contains("(WebGPU in Chrome "),
        "{}",
        report.adapter
    );
    assert_eq!(report.backend, "WebGPU");
    // The waves' frame times are wgpu's renderer: left out, not faked.
    assert!(report.frames.is_empty());
    let keys: Vec<&str> = report.groups.iter().map(|g| g.key.as_str()).collect();
    assert_eq!(keys, bench::group_keys());
    for group in &report.groups {
        for row in &group.rows {
            assert!(
                row.time.median > 0.0 && row.time.median.is_finite(),
                "{}/{}: {:?}",
                group.key,
                row.key,
                row.time
            );
            if row.role.has_errors() {
                assert!(
                    row.errors.is_some(),
                    "{}/{} has no errors",
                    group.key,
                    row.key
                );
            }
        }
        let default = group.default_row().unwrap();
        let e = default.errors.unwrap();
        assert_eq!(e.non_finite, 0, "{}: {e:?}", group.key);
    }
    // The same formulas give the same results there: candela's kernels against those written
    // by hand, within twice each other's error (or both at f32 rounding).
    let max = |group: &str, row: &str| {
        report
            .group(group)
            .and_then(|g| g.row(row))
            .and_then(|r| r.errors)
            .unwrap_or_else(|| panic!("no errors for {group}/{row}"))
            .max
    };
    let floor = bench::pareto::ERROR_FLOOR;
    for (group, a, b) in [
        ("shade", "shade", "hand"),
        ("specialisation", "full", "hand-full"),
        ("specialisation", "no-specular", "hand-no-specular"),
    ] {
        let (ea, eb) = (max(group, a), max(group, b));
        assert!(
            ea <= 2.0 * eb.max(floor) && eb <= 2.0 * ea.max(floor),
            "{group}: {a} {ea:e} against {b} {eb:e}"
        );
    }
    // Schlick's lobe is not pow, in any browser: about 0.19 apart near x = 0.97 at s = 64, times
    // the specular colour 0.6.
    assert!(max("specular", "schlick") > 0.02);
    // Every form of the light sum against the same twin at every count, to f32 rounding of
    // colours below 1: the dynamic list's run-time kinds give what the specialised sum does.
    let lights = report.group("lights").unwrap();
    for n in bench::LIGHT_COUNTS {
        for key in ["specialised", "dynamic", "per-vertex"] {
            let e = max("lights", &format!("{key}-{n}"));
            assert!(e < 1e-4, "{key}-{n}: {e:e}");
        }
    }
    for n in bench::LIGHT_MIX_COUNTS {
        for key in ["mix-specialised", "mix-dynamic"] {
            let e = max("lights", &format!("{key}-{n}"));
            assert!(e < 1e-4, "{key}-{n}: {e:e}");
        }
    }
    // candela's own rows (not the formulas by hand, which have no guards) are finite.
    for row in lights
        .rows
        .iter()
        .filter(|r| !r.key.contains("hand") && !r.key.starts_with("lecture"))
    {
        if let Some(e) = row.errors {
            assert_eq!(e.non_finite, 0, "{}: {e:?}", row.key);
        }
    }
    assert!(report.markdown().contains(&report.adapter));
}
