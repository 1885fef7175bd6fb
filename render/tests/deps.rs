//! The renderer opens no window: the window and panel crates are the example viewers'
//! dev-dependencies, so neither this library nor the benchmarks built on it compile them.

use std::process::Command;

/// Every crate in `cargo tree` of `package`'s normal dependencies.
fn tree(package: &str) -> Vec<String> {
    let out = Command::new(env!("CARGO"))
        .args(["tree", "--offline", "--manifest-path"])
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"))
        .args(["-p", package, "-e", "normal", "--prefix", "none"])
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|line| Some(line.split_whitespace().next()?.to_string()))
        .collect()
}

#[test]
fn the_renderer_and_the_benchmarks_compile_no_window_or_panel() {
    for package in ["candela-render", "candela-bench"] {
        let tree = tree(package);
        assert!(tree.iter().any(|n| n == "wgpu"), "{package}: {tree:?}");
        for name in &tree {
            assert!(
                !["winit", "image"].contains(&name.as_str()) && !name.starts_with("egui"),
                "{package} pulls in {name}"
            );
        }
    }
}
