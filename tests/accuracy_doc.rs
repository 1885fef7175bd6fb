//! `docs/accuracy.md` is current: its contract table is the one the declarations give (their
//! domains and rules, in the sweep's order), and every adapter's section has one row per
//! function and numeric path the sweep runs. Its figures come from `candela verify --write
//! docs/accuracy.md` on each adapter.

use candela::variant::NumericRange;
use candela::verify::{self, Case, contract};

const PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/accuracy.md");

/// The paths the sweep reports a case on: both at once where they compose to the same code.
fn paths(shaders: &mut candela::Shaders, case: &Case) -> Vec<String> {
    let composed: Vec<String> = NumericRange::ALL
        .iter()
        .map(|range| {
            let mut defs = case.call.defs.clone();
            defs.extend(range.defs());
            let source = case.call.kernel_source().unwrap();
            let composed = shaders
                .compose("candela_kernel.wgsl", &source, &defs)
                .unwrap();
            // As the sweep compares them: compacted to what the kernel runs.
            candela::compact("candela_kernel.wgsl", composed)
                .unwrap()
                .wgsl
        })
        .collect();
    if composed[0] == composed[1] {
        vec!["both (same code)".to_string()]
    } else {
        NumericRange::ALL
            .iter()
            .map(|r| r.label().to_string())
            .collect()
    }
}

#[test]
fn the_contract_table_is_the_declarations() {
    let file = std::fs::read_to_string(PATH).unwrap();
    let cases = verify::cases();
    let expected = contract::refresh(&cases, &file);
    if std::env::var_os("UPDATE_ACCURACY").is_some() {
        std::fs::write(PATH, &expected).unwrap();
        return;
    }
    assert!(
        file == expected,
        "docs/accuracy.md's contract table is stale: `cargo run -- generate` (or \
         UPDATE_ACCURACY=1 cargo test --test accuracy_doc) writes it again"
    );
}

#[test]
fn every_adapter_section_has_a_row_per_function_and_path() {
    let file = std::fs::read_to_string(PATH).unwrap();
    let cases = verify::cases();
    let mut shaders = candela::Shaders::new().unwrap();
    let expected = contract::expected_rows(&cases, |case| paths(&mut shaders, case));
    let sections = contract::adapter_sections(&file);
    assert!(!sections.is_empty(), "no adapter has been run");
    for (adapter, section) in sections {
        assert_eq!(
            contract::measured_rows(&section),
            expected,
            "{adapter}'s rows: `cargo run --release -- verify --write docs/accuracy.md` there"
        );
    }
}
