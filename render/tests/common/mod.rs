//! Shared by the test binaries: one device per process, the example viewers as built by cargo,
//! and whether a window can be opened.
// Each test binary compiles this module and uses part of it.
#![allow(dead_code)]

use candela::gpu::Gpu;

/// The process's GPU. Without an adapter the test fails with the message that says how to
/// install a software one: CI installs lavapipe, so a missing adapter is an error, not a skip.
pub fn gpu() -> &'static Gpu {
    match Gpu::shared() {
        Ok(gpu) => gpu,
        Err(e) => panic!("{e}"),
    }
}

/// The example binary `name` that cargo built next to this test, no older than its sources
/// (`cargo test` builds the examples; `cargo test --test NAME` alone does not).
pub fn example(name: &str) -> std::path::PathBuf {
    use std::path::Path;
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().join("examples");
    let path = dir.join(name);
    assert!(
        path.exists(),
        "{} was not built (cargo test builds the examples)",
        path.display()
    );
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let sources = [
        root.join(format!("{name}.rs")),
        root.join("common/mod.rs"),
        root.join("common/window.rs"),
    ];
    for source in sources {
        if let (Some(built), Some(edited)) = (modified(&path), modified(&source)) {
            assert!(
                built >= edited,
                "{} is older than {}: cargo build --examples",
                path.display(),
                source.display()
            );
        }
    }
    path
}

/// Whether the window tests can run: Xvfb is there, or (outside CI) it says why they are skipped.
pub fn have_xvfb() -> bool {
    if std::process::Command::new("xvfb-run")
        .arg("--help")
        .output()
        .is_err()
    {
        // CI installs Xvfb, so there a missing one is a failure, not a skip.
        assert!(
            std::env::var_os("CI").is_none(),
            "xvfb-run is not installed (apt-get install xvfb): the window test cannot run"
        );
        eprintln!(
            "SKIPPED: xvfb-run is not installed (apt-get install xvfb); the windows were not opened"
        );
        return false;
    }
    true
}
