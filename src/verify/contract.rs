//! `docs/accuracy.md`: the accuracy contract, written by `candela verify --write`. The bounds
//! table comes from the cases; each adapter's measured table is a section of its own, replaced
//! when that adapter runs again and kept when another one does.

use std::fmt::Write as _;

use super::{Case, Report};

const BEGIN: &str = "<!-- candela verify: ";
const END: &str = "<!-- end candela verify -->";

/// The header of [`Report::table_row`]'s markdown table.
pub const TABLE_HEADER: &str = "| function | path | samples | edge and stress cases | max error | max bound | worst error/bound | unresolved | result |\n|---|---|---:|---:|---:|---:|---:|---:|---|";

impl Report {
    /// One markdown row of the verify table.
    pub fn table_row(&self) -> String {
        format!(
            "| `{}` | {} | {} | {} | {:.2e} | {:.2e} | {:.3} | {} | {} |",
            self.function,
            self.range.map_or("both (same code)", |r| r.label()),
            self.samples,
            self.edge_cases,
            self.max_error,
            self.max_bound,
            self.worst_ratio,
            self.unresolved,
            if self.passed() {
                "pass".to_string()
            } else {
                format!("FAIL ({} of them)", self.failures)
            }
        )
    }
}

/// The measured section of one adapter: a heading, the run's parameters and the table.
pub fn section(adapter: &str, samples: usize, seed: u64, reports: &[Report]) -> String {
    let mut text = format!("{BEGIN}{adapter} -->\n### {adapter}\n\n");
    let _ = writeln!(
        text,
        "{samples} random samples per function (seed {seed}, mixed with the function's name) plus its edge and stress cases.\n"
    );
    text.push_str(TABLE_HEADER);
    text.push('\n');
    for report in reports {
        text.push_str(&report.table_row());
        text.push('\n');
    }
    text.push_str(END);
    text.push('\n');
    text
}

/// The whole document: the contract (one row per function with its domain and how its bound
/// follows from WGSL's rules), then every adapter's section from `existing` with this adapter's
/// replaced by `current`.
pub fn document(cases: &[Case], existing: &str, adapter: &str, current: &str) -> String {
    let mut sections: Vec<(String, String)> = sections(existing)
        .into_iter()
        .filter(|(name, _)| name != adapter)
        .collect();
    sections.push((adapter.to_string(), current.to_string()));
    sections.sort();
    let mut doc = String::from(
        "# candela's accuracy contract\n\n\
Every public WGSL function, its domain, and its error bound, derived from the accuracy WGSL\n\
promises for each operation it performs (each function's `bound` in `src/functions/<module>.rs`).\n\
The bound is checked per input, on the GPU, against the f64 twin (its `twin`); a NaN or an\n\
infinity fails whatever the bound. *Unresolved* counts random inputs whose bound is 1 or more: WGSL's rules leave those\n\
results undetermined (a determinant whose sign f32 cannot resolve, a half vector that does not\n\
exist), so they pass on being finite. Errors of `normal_matrix` and `world_normal` are relative\n\
to the result's size, and so are those of the light functions where their result exceeds 1 (a\n\
falloff reaches 2^40, and the colours it scales with it).\n\n\
This file is written by `cargo run --release -- verify --write docs/accuracy.md`: the table\n\
below from the declarations, and one section per adapter it has been run on (with `--browser`,\n\
a browser's WebGPU: Tint's translation, Dawn, the browser's adapter).\n\n\
## The contract\n\n\
| function | domain | bound, from WGSL's rules |\n|---|---|---|\n",
    );
    for case in cases {
        let cell = |text: &str| text.replace('|', "\\|");
        let _ = writeln!(
            doc,
            "| `{}` | {} | {} |",
            case.name(),
            cell(case.domain),
            cell(case.rule)
        );
    }
    doc.push_str("\n## Measured\n\n");
    for (_, text) in sections {
        doc.push_str(&text);
        doc.push('\n');
    }
    doc
}

/// `existing` with its contract table written again from `cases` and every adapter's section
/// kept as it is: what `docs/accuracy.md` should be when no adapter has run since the cases
/// changed. A test compares it with the file, so a stale contract table fails.
pub fn refresh(cases: &[Case], existing: &str) -> String {
    let (adapter, current) = sections(existing).pop().unwrap_or_default();
    document(cases, existing, &adapter, &current)
}

/// The rows an adapter's section must have for `cases`: each function with the path it runs on,
/// in the sweep's order (`paths` gives, for each case, the paths its report rows name).
pub fn expected_rows(cases: &[Case], mut paths: impl FnMut(&Case) -> Vec<String>) -> Vec<String> {
    let mut rows = Vec::new();
    for case in cases {
        for path in paths(case) {
            rows.push(format!("| `{}` | {path} |", case.name()));
        }
    }
    rows
}

/// The start of every measured row of `section` (`| `function` | path |`).
pub fn measured_rows(section: &str) -> Vec<String> {
    section
        .lines()
        .filter(|l| l.starts_with("| `candela::"))
        .map(|l| {
            let cells: Vec<&str> = l.split(" | ").collect();
            format!("{} | {} |", cells[0], cells.get(1).copied().unwrap_or(""))
        })
        .collect()
}

/// Every adapter section of `text`, by adapter name.
pub fn adapter_sections(text: &str) -> Vec<(String, String)> {
    sections(text)
}

/// The adapter sections of a document, by adapter name.
fn sections(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(start) = rest.find(BEGIN) {
        let after = &rest[start..];
        let Some(end) = after.find(END) else { break };
        let section = &after[..end + END.len()];
        let name = section[BEGIN.len()..]
            .split(" -->")
            .next()
            .unwrap_or_default()
            .to_string();
        out.push((name, format!("{section}\n")));
        rest = &after[end + END.len()..];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_of_other_adapters_are_kept_and_this_one_replaced() {
        let cases = crate::verify::cases();
        let first = document(&cases, "", "gpu A", &section("gpu A", 10, 1, &[]));
        let second = document(&cases, &first, "gpu B", &section("gpu B", 20, 1, &[]));
        let third = document(&cases, &second, "gpu A", &section("gpu A", 30, 1, &[]));
        assert!(third.contains("### gpu A") && third.contains("### gpu B"));
        assert!(third.contains("30 random samples") && third.contains("20 random samples"));
        assert!(!third.contains("10 random samples"));
        assert_eq!(third.matches("## The contract").count(), 1);
        assert!(third.contains("| `candela::phong::shade` |"));
    }
}
