//! `candela::trig` on the GPU against its twins, within its own bound (2.6e-7, where WGSL
//! allows its built-ins 2^-11); the WGSL's constants are the twin's; and `CANDELA_ACCURATE_TRIG`
//! puts them into the ripple and its normal, which then keep the tighter bound.

mod common;

use candela::accuracy::{self, Trig};
use candela::cost;
use candela::variant::NumericRange;
use candela::verify::{self, Case, Measure};
use candela::{ShaderDefValue, Shaders, defs, reference};

/// The f32 value of each `const` of a WGSL module, by name.
fn constants(source: &str) -> Vec<(String, f32)> {
    let source = source.replace("#define_import_path candela::trig", "");
    let module = naga::front::wgsl::parse_str(&source).unwrap();
    module
        .constants
        .iter()
        .map(|(_, c)| {
            let value = match module.global_expressions[c.init] {
                naga::Expression::Literal(naga::Literal::F32(v)) => v,
                ref other => panic!("{:?} is {other:?}", c.name),
            };
            (c.name.clone().unwrap_or_default(), value)
        })
        .collect()
}

#[test]
fn the_wgsl_constants_are_the_twins_and_the_cody_waite_splits() {
    use std::f64::consts::{FRAC_PI_2, PI};
    let source = candela::find_module("trig").unwrap().source;
    let found = constants(source);
    let get = |name: &str| {
        found
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("no const {name}"))
            .1
    };
    let [s3, s5, s7, s9] = reference::SIN_COEFFICIENTS;
    assert_eq!(
        [get("S3"), get("S5"), get("S7"), get("S9")],
        [s3, s5, s7, s9]
    );
    // The high parts are the nearest f32s, the low parts what they miss, rounded.
    assert_eq!(get("PI"), PI as f32);
    assert_eq!(get("HALF_PI"), FRAC_PI_2 as f32);
    assert_eq!(get("PI_LO"), (PI - f64::from(get("PI"))) as f32);
    assert_eq!(
        get("HALF_PI_LO"),
        (FRAC_PI_2 - f64::from(get("HALF_PI"))) as f32
    );
    // The folds rely on PI = 2 HALF_PI exactly (sine folds where |x| > HALF_PI = PI / 2, and
    // PI - |x| is exact there).
    assert_eq!(get("PI"), 2.0 * get("HALF_PI"));
    assert_eq!(found.len(), 8);
}

fn accurate_trig() -> Vec<(String, ShaderDefValue)> {
    vec![(defs::ACCURATE_TRIG.to_string(), ShaderDefValue::Bool(true))]
}

/// `function`'s verify case composed with `CANDELA_ACCURATE_TRIG` and checked with `check`.
fn under_accurate_trig(
    function: &str,
    check: fn(&mut verify::Args<'_>, &[f32], NumericRange) -> Measure,
) -> Case {
    let case = verify::cases()
        .into_iter()
        .find(|c| c.name() == function)
        .unwrap();
    Case {
        call: case.call.with_defs(accurate_trig()),
        check: Box::new(check),
        ..case
    }
}

fn compare(gpu: &[f32], twin: glam::DVec3, bound: accuracy::BVec3) -> Measure {
    Measure::compare(
        gpu,
        &twin.to_array(),
        &bound.error().to_array(),
        &bound.value().to_array(),
    )
}

fn sweep_tight(case: &Case) {
    let reports = verify::run_case(common::gpu(), case, common::SAMPLES, 7).unwrap();
    for report in reports {
        eprintln!(
            "{} ({:?}) under {} on {}: max error {:.3e}, max bound {:.3e}, worst error/bound {:.3}",
            case.name(),
            report.range,
            defs::ACCURATE_TRIG,
            common::gpu().describe(),
            report.max_error,
            report.max_bound,
            report.worst_ratio
        );
        assert_eq!(report.non_finite, 0, "{:?}", report.first_failure);
        assert!(report.passed(), "{:?}", report.first_failure);
    }
}

/// The largest component bound at a point on the lecture's grid.
fn bound_at(bound: fn(glam::Vec2, f32, NumericRange, Trig) -> accuracy::BVec3, trig: Trig) -> f64 {
    let (p, phase) = (glam::Vec2::new(1.3, -2.1), candela::phase(0.7));
    bound(p, phase, NumericRange::Ordinary, trig)
        .error()
        .max_element()
}

#[test]
fn the_ripple_under_accurate_trig_keeps_the_tighter_bound() {
    let case = under_accurate_trig("candela::surface::ripple", |a, g, range| {
        let (p, phase) = (a.vec2(), a.f32());
        compare(
            g,
            reference::ripple(p.as_dvec2(), f64::from(phase)),
            accuracy::ripple_with(p, phase, range, Trig::Accurate),
        )
    });
    sweep_tight(&case);
    let (builtin, accurate) = (Trig::Builtin, Trig::Accurate);
    let ripple = accuracy::ripple_with;
    // On the grid the accurate bound is the angle's own rounding (the radius, 2r + phase and
    // the reduction, about 5e-6 at r = 2.5), not sin's: still 90 times below the built-in one.
    assert!(bound_at(ripple, accurate) < bound_at(ripple, builtin) / 50.0);
}

#[test]
fn the_ripple_normal_under_accurate_trig_keeps_the_tighter_bound() {
    let case = under_accurate_trig("candela::surface::ripple_normal", |a, g, range| {
        let (p, phase) = (a.vec2(), a.f32());
        compare(
            g,
            reference::ripple_normal(p.as_dvec2(), f64::from(phase)),
            accuracy::ripple_normal_with(p, phase, range, Trig::Accurate),
        )
    });
    sweep_tight(&case);
    let (builtin, accurate) = (Trig::Builtin, Trig::Accurate);
    let normal = accuracy::ripple_normal_with;
    assert!(bound_at(normal, accurate) < bound_at(normal, builtin) / 50.0);
}

/// What the surface pipeline's vertex stage calls, composed with `extra` defs on top of its
/// complete model's.
fn surface_vertex_cost(extra: &[(String, ShaderDefValue)]) -> cost::Cost {
    use candela::variant::{Pipeline, Variant};
    let (file, source) = candela::pipelines::source(Pipeline::Surface);
    let mut all = Variant::COMPLETE.defs(Pipeline::Surface);
    all.extend_from_slice(extra);
    let composed = Shaders::new().unwrap().compose(file, source, &all).unwrap();
    let composed = candela::compact(file, composed).unwrap();
    cost::entry_point(&composed, "vs_main").unwrap()
}

#[test]
fn the_def_replaces_every_builtin_sin_and_cos_of_the_surface() {
    let builtin = surface_vertex_cost(&[]);
    assert_eq!(
        (builtin.math_count("Sin"), builtin.math_count("Cos")),
        (1, 1)
    );
    assert!(!builtin.reaches("trig::sine"));
    let accurate = surface_vertex_cost(&accurate_trig());
    assert_eq!(
        (accurate.math_count("Sin"), accurate.math_count("Cos")),
        (0, 0)
    );
    assert!(accurate.reaches("trig::sine") && accurate.reaches("trig::cosine"));
}
