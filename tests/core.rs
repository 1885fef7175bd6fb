//! The core is the shader library alone: without features, candela depends on naga, naga_oil,
//! glam, encase, bytemuck and thiserror, and nothing in its tree is wgpu, a window, a plot or a CLI
//! parser. With `gpu`, what a user adds for the harness, it gains wgpu and no more of the
//! workspace's programs than that: no window, panel, plot, progress bar or CLI parser. (CI also
//! checks the core on its own: `cargo check --lib -p candela`.)

use std::collections::BTreeSet;
use std::process::Command;

/// `(depth, crate name)` for every line of `cargo tree` of candela without features.
fn core_tree() -> Vec<(usize, String)> {
    tree(&[])
}

/// `(depth, crate name)` for every line of `cargo tree` of candela's normal dependencies with
/// `features` alone.
fn tree(features: &[&str]) -> Vec<(usize, String)> {
    let mut cargo = Command::new(env!("CARGO"));
    cargo
        .args(["tree", "--offline", "--manifest-path"])
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"))
        .args(["-p", "candela", "-e", "normal", "--no-default-features"])
        .args(["--prefix", "depth", "--charset", "ascii"]);
    if !features.is_empty() {
        cargo.args(["--features", &features.join(",")]);
    }
    let out = cargo.output().expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|line| {
            let digits: String = line.chars().take_while(char::is_ascii_digit).collect();
            let name = line[digits.len()..].split_whitespace().next()?;
            Some((digits.parse().ok()?, name.to_string()))
        })
        .collect()
}

#[test]
fn the_core_depends_on_the_shader_stack_only() {
    let tree = core_tree();
    let direct: BTreeSet<&str> = tree
        .iter()
        .filter(|(depth, _)| *depth == 1)
        .map(|(_, name)| name.as_str())
        .collect();
    assert_eq!(
        direct,
        BTreeSet::from([
            "bytemuck",
            "encase",
            "glam",
            "naga",
            "naga_oil",
            "thiserror"
        ]),
        "{tree:?}"
    );
    for (_, name) in &tree {
        assert!(
            ![
                "wgpu",
                "winit",
                "clap",
                "plotters",
                "indicatif",
                "rand",
                "pollster",
                "png"
            ]
            .contains(&name.as_str())
                && !name.starts_with("wgpu-")
                && !name.starts_with("egui"),
            "the core pulls in {name}"
        );
    }
}

#[test]
fn the_harness_adds_wgpu_and_none_of_the_programs_dependencies() {
    let tree = tree(&["gpu"]);
    let names: BTreeSet<&str> = tree.iter().map(|(_, name)| name.as_str()).collect();
    assert!(
        names.contains("wgpu") && names.contains("pollster"),
        "{tree:?}"
    );
    for name in &names {
        assert!(
            !["winit", "clap", "plotters", "indicatif", "png", "image"].contains(name)
                && !name.starts_with("egui")
                && !name.starts_with("epaint")
                && !name.starts_with("candela-"),
            "candela with `gpu` pulls in {name}"
        );
    }
}
