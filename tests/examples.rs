//! The example viewers as programs: each renders a headless screenshot of the right size, bad
//! arguments get a message and a non-zero exit, and under Xvfb each opens a real window, draws a
//! few frames and exits cleanly. (CI installs Xvfb; where it is missing the window test says so
//! and checks nothing.)

use std::path::PathBuf;
use std::process::Command;

const EXAMPLES: [&str; 7] = [
    "colors",
    "basic_lighting",
    "normal_matrix",
    "gouraud_vs_phong",
    "materials",
    "light_colors",
    "waves",
];

/// The example binaries cargo built next to this test.
fn example(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().join("examples");
    let path = dir.join(name);
    assert!(
        path.exists(),
        "{} was not built (cargo test builds the examples)",
        path.display()
    );
    path
}

#[test]
fn every_example_writes_a_screenshot_of_the_size_asked_for() {
    let dir = std::env::temp_dir().join(format!("candela-examples-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in EXAMPLES {
        let path = dir.join(format!("{name}.png"));
        let out = Command::new(example(name))
            .args([
                "--screenshot",
                path.to_str().unwrap(),
                "--size",
                "160x120",
                "--time",
                "0.5",
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let image = image::open(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((image.width(), image.height()), (160, 120), "{name}");
    }
}

#[test]
fn bad_arguments_are_explained_and_exit_non_zero() {
    for (args, message) in [
        (vec!["--size", "big"], "expected WIDTHxHEIGHT"),
        (vec!["--size", "0x10"], "each 1 to 8192"),
        (vec!["--time", "soon"], "expected seconds"),
        (vec!["--screenshot"], "--screenshot needs a value"),
        (vec!["--frobnicate"], "unknown argument `--frobnicate`"),
    ] {
        let out = Command::new(example("colors"))
            .args(&args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(message), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    let out = Command::new(example("colors"))
        .args(["--screenshot", "/nonexistent/dir/x.png"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("cannot write /nonexistent/dir/x.png"),
        "{err}"
    );
}

#[test]
fn every_example_opens_a_window_under_xvfb_and_exits_cleanly() {
    if Command::new("xvfb-run").arg("--help").output().is_err() {
        // CI installs Xvfb, so there a missing one is a failure, not a skip.
        assert!(
            std::env::var_os("CI").is_none(),
            "xvfb-run is not installed (apt-get install xvfb): the window test cannot run"
        );
        eprintln!(
            "SKIPPED: xvfb-run is not installed (apt-get install xvfb); the windows were not opened"
        );
        return;
    }
    for name in EXAMPLES {
        let out = Command::new("xvfb-run")
            .args(["-a", "-s", "-screen 0 1024x768x24"])
            .arg(example(name))
            .args(["--frames", "5", "--size", "640x480"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{name} under Xvfb: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
    }
}
