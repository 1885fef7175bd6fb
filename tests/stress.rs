//! The accuracy contract in full: 1M random samples per public WGSL function across its domain,
//! plus its edge and stress cases (degenerate, extreme and adversarial inputs), on the GPU against
//! the f64 twin. Pass means no NaN or Inf for any finite input, the documented value at degenerate
//! points and the WGSL-derived bound everywhere else.

mod common;

#[test]
fn one_million_samples_and_the_stress_cases_of_every_function() {
    let gpu = common::gpu();
    let mut failed = Vec::new();
    for (i, case) in candela::verify::cases().iter().enumerate() {
        let reports = candela::verify::run_case(gpu, case, 1_000_000, 1000 + i as u64)
            .expect("the kernel runs");
        for report in reports {
            eprintln!("{}", report.table_row());
            assert!(
                report.edge_cases > 10,
                "{}: too few stress cases",
                report.function
            );
            if !report.passed() {
                failed.push(format!(
                    "{} ({:?}): {:?}",
                    report.function, report.range, report.first_failure
                ));
            }
        }
    }
    assert!(failed.is_empty(), "{failed:#?}");
}
