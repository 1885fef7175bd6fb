//! The targets the benchmarks are held to, as ratios measured in one run on one adapter.

use super::Report;
use super::markdown::sci;
use super::stats::Spread;

/// Specialised pipelines at least this much faster than the uber-shader.
pub const UBER_OVER_SPECIALISED: f64 = 1.8;
/// candela's composed shader at most this much slower than the hand-written tutorial shader.
pub const COMPOSED_OVER_HAND_WRITTEN: f64 = 1.03;
/// The full Phong kernel at most this much slower than the bandwidth floor.
pub const FULL_OVER_FLOOR: f64 = 2.5;

/// One target and how the run did.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// What is held to what.
    pub name: String,
    /// The goal, e.g. `>= 1.8x`.
    pub goal: String,
    /// The measured value, e.g. `2.02x`, or `not measured`.
    pub measured: String,
    /// Whether it was met (`false` where it could not be measured).
    pub met: bool,
    /// Why not, where it was missed.
    pub why: Option<String>,
}

/// Every target, evaluated on `report`.
pub(crate) fn evaluate(report: &Report) -> Vec<Target> {
    let mut targets = Vec::new();
    // a's time over b's, round by round.
    let ratio = |group: &str, a: &str, b: &str| -> Option<Spread> {
        let g = report.group(group)?;
        Some(g.row(a)?.ratio_to(g.row(b)?))
    };
    for (uber, specialised, label) in [
        ("uber-full", "full", "every term"),
        ("uber-no-specular", "no-specular", "no specular"),
        ("uber-blinn", "blinn", "Blinn-Phong"),
    ] {
        let r = ratio("specialisation", uber, specialised);
        targets.push(target(
            format!("specialised ({label}) faster than the uber-shader"),
            format!(">= {UBER_OVER_SPECIALISED}x"),
            r.map(|r| measured(r, |x| x >= UBER_OVER_SPECIALISED)),
            || {
                "the uber-shader's flags are uniforms, so every lane takes the same side of each \
                 branch and the switched-off terms are not evaluated; what it pays over the \
                 specialised kernel is its flag tests, the work before them (it normalizes the \
                 view direction even with the specular term off) and code its compiler could \
                 not specialise"
                    .to_string()
            },
        ));
    }
    let r = ratio("specular", "pow", "tutorial");
    targets.push(target(
        "candela's composed shader against the hand-written tutorial".into(),
        format!("<= {COMPOSED_OVER_HAND_WRITTEN}x"),
        r.map(|r| measured(r, |x| x <= COMPOSED_OVER_HAND_WRITTEN)),
        || {
            let part = |group: &str, a: &str, b: &str, what: &str| {
                ratio(group, a, b).map(|r| format!("{what} {:.2}x", r.median))
            };
            let parts: Vec<String> = [
                part(
                    "ripple",
                    "analytic",
                    "lecture",
                    "the stable ripple normal alone takes, over the lecture's,",
                ),
                part("time", "phase", "f32-time", "the phase over the f32 time"),
            ]
            .into_iter()
            .flatten()
            .collect();
            let tutorial = report
                .group("specular")
                .and_then(|g| g.row("tutorial"))
                .and_then(|r| r.errors)
                .map_or("-".into(), |e| sci(e.max));
            let one_file = ratio("specular", "one-file", "pow").map_or(String::new(), |r| {
                format!(
                    " (the same kernel compiled from its composed WGSL text as one file takes \
                     {:.2}x the composed module's time)",
                    r.median
                )
            });
            format!(
                "composition is not the cost{one_file}; the difference is what candela \
                 computes and the tutorial does not: the scaling before each normalize, the \
                 halved position differences, the angle reduction and the guards of pow ({}). The tutorial pays in error: {tutorial} at most, from \
                 the 0/0 of its normal at the origin and its f32 time",
                parts.join("; ")
            )
        },
    ));
    for group in report.groups.iter().filter(|g| g.front) {
        let Some(row) = group.default_row() else {
            continue;
        };
        let measured = match (&row.dominated_by, row.on_front) {
            (_, Some(true)) => Some(("on the front".to_string(), true)),
            (Some(by), _) => Some((format!("dominated by {by}"), false)),
            _ => None,
        };
        targets.push(target(
            format!("{}: {} on the front", group.title, row.name),
            "on the front".into(),
            measured,
            || {
                let by = row.dominated_by.clone().unwrap_or_default();
                let Some(other) = group.rows.iter().find(|r| r.name == by) else {
                    return format!("{by} beats it");
                };
                let time = other.ratio_to(row).median;
                let (mine, theirs) = (
                    row.errors.map_or(f64::NAN, |e| e.max),
                    other.errors.map_or(f64::NAN, |e| e.max),
                );
                let speed = if time < 1.0 {
                    format!("{:.0}% faster", 100.0 * (1.0 - time))
                } else {
                    "as fast".to_string()
                };
                let accuracy = if theirs * super::pareto::ERROR_RESOLUTION < mine {
                    format!("more accurate ({} against {})", sci(theirs), sci(mine))
                } else {
                    "as accurate".to_string()
                };
                let remedy = if group.key == "normals" {
                    "; where the CPU has each object's model matrix (candela's renderer does), \
                     `NormalTransform::CpuMatrix` is the better choice on this adapter, and the \
                     cofactor remains for when it has not"
                } else {
                    ""
                };
                format!("{by} is {accuracy} and {speed} on this adapter{remedy}")
            },
        ));
    }
    let floor = report.group("specular").and_then(|g| {
        let row = g.row("pow")?;
        let floor = g.rows.iter().find(|r| r.role == super::Role::Floor)?;
        Some((row.ratio_to(floor), floor.time.median))
    });
    targets.push(target(
        "full Phong kernel against the bandwidth floor".into(),
        format!("<= {FULL_OVER_FLOOR}x"),
        floor.map(|(r, _)| measured(r, |x| x <= FULL_OVER_FLOOR)),
        || {
            let seconds = floor.map_or(f64::NAN, |(_, s)| s);
            format!(
                "the floor moves an element's 20 bytes in {:.1} ns ({:.1} GB/s), so the rest of \
                 the kernel's time is its arithmetic and latency, not its memory traffic: a sin \
                 and a cos, a pow and five normalizes per element",
                seconds * 1e9,
                20.0 / (seconds * 1e9)
            )
        },
    ));
    targets
}

/// `1.23x (IQR 1.18-1.30)`, whether the median meets the goal, and a warning where the
/// interquartile range straddles the goal.
fn measured(r: Spread, meets: impl Fn(f64) -> bool) -> (String, bool) {
    let mut text = format!("{:.2}x (IQR {:.2}-{:.2})", r.median, r.low, r.high);
    if meets(r.low) != meets(r.high) {
        text.push_str(", inconclusive: the rounds straddle the goal");
    }
    (text, meets(r.median))
}

/// A target from its measurement (`None`: not measured), with `why` asked only if it was missed.
fn target(
    name: String,
    goal: String,
    measured: Option<(String, bool)>,
    why: impl FnOnce() -> String,
) -> Target {
    match measured {
        Some((measured, met)) => Target {
            name,
            goal,
            measured,
            met,
            why: (!met).then(why),
        },
        None => Target {
            name,
            goal,
            measured: "not measured".into(),
            met: false,
            why: None,
        },
    }
}
