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
}
