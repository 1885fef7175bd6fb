//! The targets the benchmarks are held to, as medians of per-round ratios measured in one run on
//! one adapter. Each has a limit it must meet and, where one is set, a goal beyond it.

use super::markdown::sci;
use super::stats::Spread;
use super::{Limit, Report, Role};

/// candela's default complete kernel (ripple, normal, Phong) at most this much slower than the
/// tutorial's hand-written shader.
pub const COMPLETE_OVER_TUTORIAL: f64 = 1.10;
/// The goal for the same ratio.
pub const COMPLETE_OVER_TUTORIAL_GOAL: f64 = 1.03;
/// `shade` alone at most this much slower than the lecture's Phong written by hand.
pub const SHADE_OVER_HAND_WRITTEN: f64 = 1.05;
/// The goal for the same ratio.
pub const SHADE_OVER_HAND_WRITTEN_GOAL: f64 = 1.03;
/// The full-range path (`CANDELA_FULL_RANGE`) at most this much slower than the tutorial.
pub const FULL_RANGE_OVER_TUTORIAL: f64 = 1.25;
/// Every specialised variant at most this much slower than the kernel written by hand for its
/// scene.
pub const SPECIALISED_OVER_HAND_WRITTEN: f64 = 1.03;
/// candela's physically based shade (`candela::pbr_lights`) at most this much slower than the
/// same formulas written by hand in one file.
pub const PBR_OVER_HAND_WRITTEN: f64 = 1.05;
/// The dynamic light list (`candela::light_list`, a storage buffer) at most this much slower
/// than the specialised sum of the same point lights (`candela::lights`).
pub const DYNAMIC_OVER_SPECIALISED: f64 = 1.5;

/// One target and how the run did.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// What is held to what.
    pub name: String,
    /// The limit, and the goal where there is one, e.g. `<= 1.10x (goal 1.03x)`.
    pub goal: String,
    /// The measured value, e.g. `1.08x (IQR 1.05-1.12)`, or `not measured`.
    pub measured: String,
    /// Whether the limit was met (`false` where it could not be measured).
    pub met: bool,
    /// Whether the goal beyond the limit was met too (`None` where there is no such goal).
    pub goal_met: Option<bool>,
    /// Why not, where the limit (or the goal) was missed.
    pub why: Option<String>,
}

/// A target on one ratio of a run: `a`'s time over `b`'s in `group`, round by round, at most
/// `limit`, with `goal` beyond it where one is set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RatioTarget {
    /// What is held to what, as the table names it.
    pub name: &'static str,
    /// The group's key.
    pub group: &'static str,
    /// The row held to the limit.
    pub a: &'static str,
    /// The row it is measured against.
    pub b: &'static str,
    /// The most `a` may take, in multiples of `b`'s time.
    pub limit: f64,
    /// The ratio aimed for beyond the limit, where there is one.
    pub goal: Option<f64>,
    /// Which figures explain a miss.
    why: Why,
}

/// What a ratio target's reason quotes when it is missed.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Why {
    /// Composition, the formulas and the tutorial's error.
    Complete,
    /// The guards `shade` adds to the lecture's Phong.
    Shade,
    /// The power-of-two scaling of the full-range path.
    FullRange,
    /// The specialised kernel against its scene's kernel by hand.
    Specialised,
    /// The physically based shade against its formulas by hand.
    Pbr,
    /// The dynamic light list against the specialised sum.
    LightList,
}

/// Every ratio target, in the order of the table: the complete kernel and shade alone against
/// the hand-written lighting, the full range in both, three specialised kernels against their
/// hand-written ones, the physically based shade against its formulas by hand, the dynamic light
/// list against the specialised sum at 16 and 256 lights. After them [`crate::run`]'s report holds one target per group whose
/// variants share a time-error plane: candela's default on its front.
pub const RATIO_TARGETS: [RatioTarget; 10] = [
    RatioTarget {
        name: "candela's complete kernel (ripple, normal, Phong) against the hand-written tutorial",
        group: "specular",
        a: "pow",
        b: "tutorial",
        limit: COMPLETE_OVER_TUTORIAL,
        goal: Some(COMPLETE_OVER_TUTORIAL_GOAL),
        why: Why::Complete,
    },
    RatioTarget {
        name: "shade alone against the lecture's Phong by hand",
        group: "shade",
        a: "shade",
        b: "lecture",
        limit: SHADE_OVER_HAND_WRITTEN,
        goal: Some(SHADE_OVER_HAND_WRITTEN_GOAL),
        why: Why::Shade,
    },
    RatioTarget {
        name: "the full-range path (CANDELA_FULL_RANGE): complete kernel against the tutorial",
        group: "specular",
        a: "full-range",
        b: "tutorial",
        limit: FULL_RANGE_OVER_TUTORIAL,
        goal: None,
        why: Why::FullRange,
    },
    RatioTarget {
        name: "the full-range path (CANDELA_FULL_RANGE): shade alone against the lecture's Phong \
               by hand",
        group: "shade",
        a: "full-range",
        b: "lecture",
        limit: FULL_RANGE_OVER_TUTORIAL,
        goal: None,
        why: Why::FullRange,
    },
    RatioTarget {
        name: "specialised (every term) against the kernel written by hand for its scene",
        group: "specialisation",
        a: "full",
        b: "hand-full",
        limit: SPECIALISED_OVER_HAND_WRITTEN,
        goal: None,
        why: Why::Specialised,
    },
    RatioTarget {
        name: "specialised (no specular) against the kernel written by hand for its scene",
        group: "specialisation",
        a: "no-specular",
        b: "hand-no-specular",
        limit: SPECIALISED_OVER_HAND_WRITTEN,
        goal: None,
        why: Why::Specialised,
    },
    RatioTarget {
        name: "specialised (Blinn-Phong) against the kernel written by hand for its scene",
        group: "specialisation",
        a: "blinn",
        b: "hand-blinn",
        limit: SPECIALISED_OVER_HAND_WRITTEN,
        goal: None,
        why: Why::Specialised,
    },
    RatioTarget {
        name: "the physically based shade (16 point lights) against its formulas by hand",
        group: "lights",
        a: "pbr-16",
        b: "pbr-hand-16",
        limit: PBR_OVER_HAND_WRITTEN,
        goal: None,
        why: Why::Pbr,
    },
    RatioTarget {
        name: "the dynamic light list (storage) against the specialised sum, 16 point lights",
        group: "lights",
        a: "dynamic-16",
        b: "specialised-16",
        limit: DYNAMIC_OVER_SPECIALISED,
        goal: None,
        why: Why::LightList,
    },
    RatioTarget {
        name: "the dynamic light list (storage) against the specialised sum, 256 point lights",
        group: "lights",
        a: "dynamic-256",
        b: "specialised-256",
        limit: DYNAMIC_OVER_SPECIALISED,
        goal: None,
        why: Why::LightList,
    },
];

/// `a`'s time over `b`'s in `group`, round by round; `None` where the run lacks either.
fn ratio(report: &Report, group: &str, a: &str, b: &str) -> Option<Spread> {
    let g = report.group(group)?;
    Some(g.row(a)?.ratio_to(g.row(b)?))
}

/// Why `t` was missed, with the run's figures.
fn why_missed(report: &Report, t: &RatioTarget) -> String {
    let x = |group: &str, a: &str, b: &str| ratio(report, group, a, b).map(|r| r.median);
    let fig = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.2}x"));
    let limit_note = |group: &str| match report.group(group).and_then(|g| g.limit()) {
        Some(Limit::Arithmetic { over_bandwidth }) => format!(
            "this adapter is bound by arithmetic (the lecture's formulas take {over_bandwidth:.1}x \
             the bandwidth floor), so every added operation shows"
        ),
        Some(Limit::Memory { over_bandwidth }) => format!(
            "this adapter is bound by memory (the lecture's formulas take {over_bandwidth:.1}x the \
             bandwidth floor), so the added operations should hide under the loads; what shows is \
             latency"
        ),
        None => String::new(),
    };
    let by_hand = " (the same formulas: what composition costs)";
    match t.why {
        Why::Complete => {
            let tutorial = report
                .group("specular")
                .and_then(|g| g.row("tutorial"))
                .and_then(|r| r.errors)
                .map_or("-".into(), |e| sci(e.max));
            format!(
                "the composed kernel takes {} its own composed text compiled as one file, so \
                 naga_oil's module is not the cost; it takes {} candela's formulas for the scene \
                 inlined by hand{by_hand}. The formulas themselves: inlined by hand they take {} \
                 the tutorial; the stable ripple normal alone takes {} the lecture's, the phase {} \
                 the f32 time, shade alone {} the lecture's Phong by hand; {}. The tutorial pays \
                 in error: {tutorial} at most, from the 0/0 of its normal at the origin and its \
                 f32 time",
                fig(x("specular", "one-file", "pow").map(|v| 1.0 / v)),
                fig(x("specialisation", "full", "hand-full")),
                fig(x("specialisation", "hand-full", "tutorial")),
                fig(x("ripple", "analytic", "lecture")),
                fig(x("time", "phase", "f32-time")),
                fig(x("shade", "shade", "lecture")),
                limit_note("specular"),
            )
        }
        Why::Shade => format!(
            "shade takes {} candela's formulas inlined by hand{by_hand}; those take {} the \
             lecture's Phong by hand, for their guards: before each of three inverseSqrts a \
             comparison of three components with 2^63 and a select for max(d, 2^-126), pow's \
             three comparisons and selects, and the select of the specular term where diff = 0; \
             {}",
            fig(x("shade", "shade", "hand")),
            fig(x("shade", "hand", "lecture")),
            limit_note("shade"),
        ),
        Why::FullRange => {
            let default = report
                .group(t.group)
                .and_then(|g| g.default_row())
                .map_or("", |r| r.key.as_str());
            format!(
                "the full-range path takes {} the default: it scales each vector by a power of \
                 two read off its largest component's exponent bits before it normalizes (a max \
                 of three absolute values, integer operations and a select each); the default \
                 takes {} the same floor; {}",
                fig(x(t.group, t.a, default)),
                fig(x(t.group, default, t.b)),
                limit_note(t.group),
            )
        }
        Why::Pbr => format!(
            "candela's physically based shade takes {} the same formulas by hand (at 1 light {}, \
             at 256 {}), for its guards: clamps of every cosine and of the roughness, the \
             floored denominators, the square roots' floored arguments, GGX from |n x h|^2 (a \
             cross product more than 1 - (n.h)^2) and the guarded light direction and distance; \
             {}",
            fig(x(t.group, t.a, t.b)),
            fig(x(t.group, "pbr-1", "pbr-hand-1")),
            fig(x(t.group, "pbr-256", "pbr-hand-256")),
            limit_note(t.group),
        ),
        Why::LightList => format!(
            "the dynamic list takes {} the specialised sum, and the uniform form of the same \
             list {}: each light is read from the buffer at run time (96 bytes; the specialised \
             sum reads a uniform of fixed layout) and its kind chosen by a switch; {}; with \
             mixed kinds the list takes {} the specialised sum",
            fig(x(t.group, t.a, t.b)),
            fig(x(t.group, &t.a.replace("dynamic", "uniform"), t.b)),
            if report.predicated {
                "this adapter predicates branches, so the cases a light does not take may run too"
            } else {
                "on this adapter a switch that every fragment takes the same way is a jump"
            },
            fig(x(
                t.group,
                &t.a.replace("dynamic", "mix-dynamic"),
                &t.b.replace("specialised", "mix-specialised"),
            )),
        ),
        Why::Specialised => format!(
            "the specialised kernel takes {} the kernel by hand for its scene{by_hand}; the \
             complete kernel compiled from its composed text as one file takes {} the composed \
             module",
            fig(x(t.group, t.a, t.b)),
            fig(x("specular", "one-file", "pow")),
        ),
    }
}

/// Every target, evaluated on `report`: [`RATIO_TARGETS`], then each front's.
pub(crate) fn evaluate(report: &Report) -> Vec<Target> {
    let mut targets: Vec<Target> = RATIO_TARGETS
        .iter()
        .map(|t| {
            let r = ratio(report, t.group, t.a, t.b);
            target(t.name.into(), t.limit, t.goal, r, || why_missed(report, t))
        })
        .collect();

    for group in report.groups.iter().filter(|g| g.front) {
        let Some(row) = group.default_row() else {
            continue;
        };
        let measured = match (&row.dominated_by, row.on_front) {
            (_, Some(true)) => Some(("on the front".to_string(), true)),
            (Some(by), _) => Some((format!("dominated by {by}"), false)),
            _ => None,
        };
        targets.push(judged(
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
                let trig = by.contains("accurate sin/cos");
                let remedy = if trig && report.predicated {
                    "; this adapter is a CPU, whose sin and cos are software routines longer than \
                     candela::trig's polynomial, while a GPU has them as hardware instructions: \
                     the built-ins stay the default, and CANDELA_ACCURATE_TRIG is the choice on \
                     software adapters"
                } else if trig {
                    "; CANDELA_ACCURATE_TRIG is the better choice on this adapter"
                } else if by.contains("on length()") {
                    "; length() is sqrt(dot), which WGSL inherits from 1 / inverseSqrt and so \
                     leaves undetermined where the light is at the fragment (d = 0: the setting \
                     with Kc = 0, where this adapter's sqrt happens to give 0), and its dot \
                     overflows for a light 2^64 away: the guarded distance stays the default, as \
                     accurate as WGSL promises on any adapter"
                } else {
                    ""
                };
                let floor = if other.role == Role::ArithmeticFloor {
                    " (it is the group's arithmetic floor: the same formulas without guards, \
                     which these inputs do not need)"
                } else {
                    ""
                };
                format!("{by} is {accuracy} and {speed} on this adapter{floor}{remedy}")
            },
        ));
    }
    targets
}

/// A ratio target: at most `limit`, with `goal` beyond it where given; `why` is asked where
/// either is missed.
fn target(
    name: String,
    limit: f64,
    goal: Option<f64>,
    ratio: Option<Spread>,
    why: impl FnOnce() -> String,
) -> Target {
    let text = match goal {
        Some(g) => format!("<= {limit:.2}x (goal {g:.2}x)"),
        None => format!("<= {limit:.2}x"),
    };
    let Some(r) = ratio else {
        return judged(name, text, None, why);
    };
    let (measured, met) = measured(r, |x| x <= limit);
    let goal_met = goal.map(|g| r.median <= g);
    let why = match (met, goal) {
        (false, _) => Some(why()),
        (true, Some(g)) if goal_met == Some(false) => Some(format!(
            "within the limit, not yet the {g:.2}x goal: {}",
            why()
        )),
        _ => None,
    };
    Target {
        name,
        goal: text,
        measured,
        met,
        goal_met,
        why,
    }
}

/// `1.23x (IQR 1.18-1.30)`, whether the median meets the goal, and a warning where the
/// interquartile range straddles the goal.
fn measured(r: Spread, meets: impl Fn(f64) -> bool) -> (String, bool) {
    let mut text = format!("{:.2}x (IQR {:.2}-{:.2})", r.median, r.low, r.high);
    if meets(r.low) != meets(r.high) {
        text.push_str(", inconclusive: the rounds straddle the limit");
    }
    (text, meets(r.median))
}

/// A target from its measurement (`None`: not measured), with `why` asked only if it was missed.
fn judged(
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
            goal_met: None,
            why: (!met).then(why),
        },
        None => Target {
            name,
            goal,
            measured: "not measured".into(),
            met: false,
            goal_met: None,
            why: None,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::{Errors, Unit};
    use crate::{Clock, Config, Group, Row};

    fn spread(x: f64) -> Spread {
        Spread {
            median: x,
            low: x,
            high: x,
        }
    }

    fn row(key: &str, role: Role, seconds: f64) -> Row {
        Row {
            key: key.into(),
            name: key.into(),
            role,
            about: String::new(),
            time: spread(seconds),
            rounds: vec![seconds; 5],
            ratio: spread(f64::NAN),
            floor_ratio: spread(f64::NAN),
            arithmetic_ratio: spread(f64::NAN),
            errors: role.has_errors().then_some(Errors {
                max: 1e-6,
                median: 1e-7,
                non_finite: 0,
            }),
            per_setting: Vec::new(),
            step: None,
            on_front: None,
            dominated_by: None,
            build: 0.0,
            light_count: None,
        }
    }

    fn group(key: &str, rows: &[(&str, Role, f64)]) -> Group {
        Group {
            key: key.into(),
            title: key.into(),
            about: String::new(),
            unit: Unit::Color,
            front: false,
            reps: 1,
            elements: 1,
            rows: rows.iter().map(|&(k, r, t)| row(k, r, t)).collect(),
            comparisons: Vec::new(),
        }
    }

    /// A report where every ratio target is met with room, `times` overriding rows' times by
    /// `(group, row)`.
    fn report(times: &[(&str, &str, f64)]) -> Report {
        use Role::{Alternative as A, ArithmeticFloor as F, Default as D, Floor as B};
        let mut groups = vec![
            group(
                "specular",
                &[
                    ("pow", D, 10.0),
                    ("full-range", A, 11.0),
                    ("one-file", A, 10.0),
                    ("tutorial", F, 10.0),
                    ("floor", B, 2.0),
                ],
            ),
            group(
                "specialisation",
                &[
                    ("full", D, 10.0),
                    ("hand-full", A, 10.0),
                    ("no-specular", A, 8.0),
                    ("hand-no-specular", A, 8.0),
                    ("blinn", A, 10.0),
                    ("hand-blinn", A, 10.0),
                    ("tutorial", F, 10.0),
                    ("floor", B, 2.0),
                ],
            ),
            group(
                "shade",
                &[
                    ("shade", D, 5.0),
                    ("full-range", A, 5.5),
                    ("hand", A, 5.0),
                    ("lecture", F, 5.0),
                    ("floor", B, 2.0),
                ],
            ),
            group(
                "ripple",
                &[("analytic", D, 4.0), ("lecture", F, 3.0), ("floor", B, 1.0)],
            ),
            group(
                "time",
                &[("phase", D, 4.0), ("f32-time", F, 3.0), ("floor", B, 1.0)],
            ),
            group(
                "lights",
                &[
                    ("specialised-1", D, 10.0),
                    ("pbr-1", A, 10.0),
                    ("pbr-hand-1", A, 10.0),
                    ("pbr-16", A, 100.0),
                    ("pbr-hand-16", A, 100.0),
                    ("pbr-256", A, 1000.0),
                    ("pbr-hand-256", A, 1000.0),
                    ("specialised-16", A, 100.0),
                    ("dynamic-16", A, 120.0),
                    ("uniform-16", A, 110.0),
                    ("mix-specialised-16", A, 100.0),
                    ("mix-dynamic-16", A, 120.0),
                    ("specialised-256", A, 1000.0),
                    ("dynamic-256", A, 1200.0),
                    ("floor", B, 2.0),
                ],
            ),
        ];
        for &(g, r, t) in times {
            let row = groups
                .iter_mut()
                .find(|x| x.key == g)
                .and_then(|x| x.rows.iter_mut().find(|x| x.key == r))
                .unwrap();
            row.rounds = vec![t; 5];
            row.time = spread(t);
        }
        Report {
            adapter: "test".into(),
            name: "test".into(),
            backend: "Vulkan".into(),
            device_type: "Cpu".into(),
            predicated: true,
            elements: 1,
            full_size: false,
            clock: Clock::Wall,
            clock_fallbacks: 0,
            config: Config::quick(),
            groups,
            compose: None,
            frames: Vec::new(),
            targets: Vec::new(),
        }
    }

    fn find<'a>(targets: &'a [Target], name: &str) -> &'a Target {
        targets
            .iter()
            .find(|t| t.name.contains(name))
            .unwrap_or_else(|| panic!("no target {name}"))
    }

    #[test]
    fn targets_met_with_room_give_no_reasons() {
        let targets = evaluate(&report(&[]));
        assert_eq!(targets.len(), RATIO_TARGETS.len());
        for t in &targets {
            assert!(
                t.met && t.goal_met != Some(false) && t.why.is_none(),
                "{t:?}"
            );
        }
    }

    #[test]
    fn each_ratio_target_can_fail_and_says_why_with_the_run_s_figures() {
        let cases = [
            (
                ("specular", "pow", 12.0),
                "complete kernel (ripple",
                "1.20x",
            ),
            (("shade", "shade", 6.0), "shade alone against", "1.20x"),
            (
                ("specular", "full-range", 13.0),
                "CANDELA_FULL_RANGE): complete",
                "1.30x",
            ),
            (
                ("shade", "full-range", 7.0),
                "CANDELA_FULL_RANGE): shade",
                "1.40x",
            ),
            (
                ("specialisation", "full", 10.5),
                "specialised (every term)",
                "1.05x",
            ),
            (
                ("specialisation", "no-specular", 8.4),
                "specialised (no specular)",
                "1.05x",
            ),
            (
                ("specialisation", "blinn", 11.0),
                "specialised (Blinn",
                "1.10x",
            ),
            (
                ("lights", "pbr-16", 110.0),
                "physically based shade",
                "1.10x",
            ),
            (
                ("lights", "dynamic-16", 160.0),
                "light list (storage) against the specialised sum, 16",
                "1.60x",
            ),
            (
                ("lights", "dynamic-256", 2000.0),
                "light list (storage) against the specialised sum, 256",
                "2.00x",
            ),
        ];
        for ((group, key, time), name, figure) in cases {
            let targets = evaluate(&report(&[(group, key, time)]));
            let t = find(&targets, name);
            assert!(!t.met, "{t:?}");
            assert!(t.measured.starts_with(figure), "{t:?}");
            let why = t.why.as_deref().unwrap_or_default();
            // Computed from the run: it quotes a ratio, not canned text alone.
            let quotes = why
                .as_bytes()
                .windows(2)
                .any(|w| w[0].is_ascii_digit() && w[1] == b'x');
            assert!(quotes, "{why}");
            // Only this target fails.
            let failed = targets.iter().filter(|t| !t.met).count();
            assert_eq!(failed, 1, "{group}/{key}: {targets:?}");
        }
    }

    #[test]
    fn a_target_within_its_limit_but_short_of_its_goal_says_so() {
        let targets = evaluate(&report(&[("specular", "pow", 10.6)]));
        let t = find(&targets, "complete kernel (ripple");
        assert!(t.met && t.goal_met == Some(false), "{t:?}");
        let why = t.why.as_deref().unwrap();
        assert!(
            why.starts_with("within the limit, not yet the 1.03x goal"),
            "{why}"
        );
    }

    #[test]
    fn a_missing_group_is_not_measured_and_not_met() {
        let mut r = report(&[]);
        r.groups.retain(|g| g.key != "shade");
        let targets = evaluate(&r);
        let t = find(&targets, "shade alone against");
        assert_eq!((t.measured.as_str(), t.met), ("not measured", false));
    }
}
