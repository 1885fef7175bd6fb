//! The README says what the code does: its module table lists every module and function as
//! `candela modules` does, and CI runs the test command it gives.

const README: &str = include_str!("../README.md");

#[test]
fn the_module_table_lists_every_item_with_its_signature() {
    for module in candela::MODULES {
        assert!(
            README.contains(&format!("| `{}` |", module.import_path)),
            "{} missing",
            module.import_path
        );
        for item in candela::items(module) {
            assert!(
                README.contains(&format!("`{}`", item.signature)),
                "{} missing from the README",
                item.signature
            );
        }
    }
}

#[test]
fn ci_runs_the_readmes_commands() {
    let ci = include_str!("../.ci/run");
    assert!(
        README.lines().any(|l| l == "cargo test"),
        "the README's test command is not `cargo test`"
    );
    assert!(
        ci.lines().any(|l| l.trim() == "cargo test"),
        "CI does not run `cargo test`"
    );
    assert!(README.contains("cargo run --release -- verify"));
    // Both commands reach every crate of the workspace from its root: the program, and every
    // crate's tests.
    let manifest = include_str!("../Cargo.toml");
    let list = |key: &str| {
        manifest
            .lines()
            .find_map(|l| l.strip_prefix(key))
            .unwrap_or_else(|| panic!("Cargo.toml has no {key}"))
            .to_string()
    };
    let members = list("members = ");
    assert_eq!(list("default-members = "), members);
    assert!(members.contains("\"cli\""), "{members}");
}

#[test]
fn the_variant_costs_are_todays_and_the_readme_quotes_them() {
    use candela::variant::{Pipeline, Variant};
    let doc = include_str!("../docs/variants.md");
    let mut shaders = candela::pipelines::PipelineShaders::new().unwrap();
    for pipeline in Pipeline::ALL {
        for variant in Variant::all(pipeline) {
            let composed = shaders.get(pipeline, variant).unwrap();
            let row = candela::cost::table_row(&variant.name(pipeline), &composed);
            assert!(
                doc.lines().any(|l| l == row),
                "docs/variants.md is stale (`cargo run -- generate` writes it again): {row}"
            );
        }
    }
    for variant in Variant::light_variants() {
        let composed = shaders.lights(variant).unwrap();
        let name = variant.canonical_lights().light_name();
        let row = candela::cost::table_row(&name, &composed);
        assert!(
            doc.lines().any(|l| l == row),
            "docs/variants.md is stale (`cargo run -- generate` writes it again): {row}"
        );
    }
    let quoted: Vec<&str> = README
        .lines()
        .filter(|l| {
            [
                "| `lit",
                "| `surface",
                "| `lamp",
                "| `lights.",
                "| `light_list.",
            ]
            .iter()
            .any(|p| l.starts_with(p))
        })
        .collect();
    for row in quoted {
        assert!(
            doc.lines().any(|l| l == row),
            "the README's row is not in docs/variants.md: {row}"
        );
    }
}
