//! Shared by the test binaries of every crate in the workspace: one device per process, a
//! function's call and kernel, a struct's layout against naga's, the example binaries as cargo
//! built them (next to the test, no older than the sources of the crate that runs it), and
//! whether a window can be opened.
#![allow(dead_code)]

use candela::gpu::Gpu;
use candela::verify;

/// Random samples per function in the tests that sweep a variant of a case (edge cases come on
/// top).
pub const SAMPLES: usize = 100_000;

/// The process's GPU. Without an adapter the test fails with the message that says how to
/// install a software one: CI installs lavapipe, so a missing adapter is an error, not a skip.
pub fn gpu() -> &'static Gpu {
    match Gpu::shared() {
        Ok(gpu) => gpu,
        Err(e) => panic!("{e}"),
    }
}

/// The call of `function`'s verify case: its path and argument types, as the sweeps run it.
pub fn call(function: &str) -> candela::gpu::Call {
    verify::cases()
        .into_iter()
        .find(|c| c.name() == function)
        .unwrap_or_else(|| panic!("no verify case for {function}"))
        .call
}

/// Runs `function` once per element of `inputs` and returns the packed results.
pub fn run(call: &candela::gpu::Call, inputs: &[f32]) -> Vec<f32> {
    let kernel = gpu().kernel(call).expect("the kernel compiles");
    kernel.run(gpu(), inputs).expect("the kernel runs")
}

/// The size and member offsets of the struct whose name starts with `name` in the composed
/// `source`, from naga's layouter, equal the Rust ones.
pub fn assert_layout(source: &str, name: &str, rust_size: usize, rust: &[(&str, usize)]) {
    let composed = candela::Shaders::new()
        .unwrap()
        .compose("layout.wgsl", source, &[])
        .unwrap();
    let module = composed.module;
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).unwrap();
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref().is_some_and(|n| n.starts_with(name)))
        .unwrap_or_else(|| panic!("no struct {name}"));
    let naga::TypeInner::Struct { members, .. } = &ty.inner else {
        panic!("{name} is not a struct")
    };
    assert_eq!(layouter[handle].size as usize, rust_size, "size of {name}");
    assert_eq!(members.len(), rust.len(), "members of {name}");
    for (member, (rust_name, rust_offset)) in members.iter().zip(rust) {
        let member_name = member.name.clone().unwrap_or_default();
        assert_eq!(
            (member_name.as_str(), member.offset as usize),
            (*rust_name, *rust_offset),
            "{name}"
        );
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
