//! The benchmarks (`candela_bench`) on the test adapter, at a small size: every group and variant runs, is
//! compared with the twin, and lands in the table and the plot. The figures asserted are the
//! ones that follow from f32 arithmetic and the formulas themselves, not from how fast or how
//! accurate this adapter happens to be; no time is asserted.

// The workspace's test helpers, shared with the library's tests.
#[path = "../../tests/common/mod.rs"]
mod common;

use std::sync::OnceLock;

use candela_bench::{self as bench, Config, Report, Role};

fn report() -> &'static Report {
    static REPORT: OnceLock<Report> = OnceLock::new();
    REPORT.get_or_init(|| {
        let config = Config {
            elements: 16 << 10,
            gpu_elements: 16 << 10,
            rounds: 3,
            grids: vec![8, 16],
            frame_size: 64,
            progress: false,
            ..Config::quick()
        };
        bench::run(common::gpu(), &config).expect("the benchmark runs")
    })
}

fn max_error(group: &str, row: &str) -> f64 {
    let g = report()
        .group(group)
        .unwrap_or_else(|| panic!("no group {group}"));
    let r = g
        .row(row)
        .unwrap_or_else(|| panic!("no row {row} in {group}"));
    r.errors
        .unwrap_or_else(|| panic!("{group}/{row} has no errors"))
        .max
}

fn setting_error(group: &str, row: &str, label: &str) -> f64 {
    let r = report().group(group).unwrap().row(row).unwrap();
    r.per_setting
        .iter()
        .find(|(l, _)| l == label)
        .unwrap_or_else(|| panic!("{group}/{row} has no setting {label}: {:?}", r.per_setting))
        .1
        .max
}

#[test]
fn every_variant_is_timed_and_every_lighting_result_compared_with_the_twin() {
    let report = report();
    let keys: Vec<&str> = report.groups.iter().map(|g| g.key.as_str()).collect();
    assert_eq!(keys, bench::group_keys());
    for group in &report.groups {
        let count = |role: Role| group.rows.iter().filter(|r| r.role == role).count();
        // The light-count group has an arithmetic floor at each count.
        let arithmetic = if group.key == "lights" {
            bench::LIGHT_COUNTS.len()
        } else {
            1
        };
        assert_eq!(
            (
                count(Role::Default),
                count(Role::Floor),
                count(Role::ArithmeticFloor)
            ),
            (1, 1, arithmetic),
            "{}",
            group.key
        );
        assert!(group.reps >= 1);
        for row in &group.rows {
            let what = format!("{}/{}", group.key, row.key);
            assert!(
                row.time.median > 0.0 && row.time.median.is_finite(),
                "{what}"
            );
            assert!(row.time.low <= row.time.median && row.time.median <= row.time.high);
            if row.role.has_errors() {
                let e = row.errors.unwrap_or_else(|| panic!("{what} has no errors"));
                assert!(e.median <= e.max, "{what}: {e:?}");
                assert!(!row.per_setting.is_empty(), "{what}");
            } else {
                assert!(row.errors.is_none(), "{what}");
            }
            assert_eq!(row.rounds.len(), report.config.rounds, "{what}");
            // Both floors are in every group, so every row has both ratios; but the lecture's
            // shader has no form for a mix of kinds of light.
            assert!(row.floor_ratio.median > 0.0, "{what}");
            if row.key.starts_with("mix-") {
                assert!(row.arithmetic_ratio.median.is_nan(), "{what}");
            } else {
                assert!(row.arithmetic_ratio.median > 0.0, "{what}");
            }
        }
    }
}

#[test]
fn candela_defaults_are_finite_everywhere_and_the_baselines_fail_where_the_maths_says() {
    let report = report();
    for group in &report.groups {
        let row = group.default_row().unwrap();
        let e = row.errors.unwrap();
        assert_eq!(e.non_finite, 0, "{}: {e:?}", group.key);
    }
    // An f32 time of 1e5 s rounds 2r + 2t to 2^-6: heights off by up to 7.8e-3, whatever the GPU.
    let f32_late = setting_error("time", "f32-time", "t = 1e5 s");
    assert!(f32_late > 1e-3, "{f32_late}");
    assert!(setting_error("time", "phase", "t = 1e5 s") < f32_late / 4.0);
    // Schlick's lobe is not pow: about 0.19 apart near x = 0.97 at s = 64, times the specular
    // colour 0.6.
    assert!(max_error("specular", "schlick") > 0.02);
    // Without the normal matrix, a (3, 1, 1/4) scale turns normals by up to about 1.4 rad.
    let exact = max_error("normals", "cpu_matrix").max(max_error("normals", "cofactor"));
    for wrong in ["none", "rigid"] {
        assert!(max_error("normals", wrong) > 0.5, "{wrong}");
        assert!(
            max_error("normals", wrong) > 1e4 * exact,
            "{wrong} against {exact}"
        );
    }
    // A step is searched for the difference quotients only.
    let ripple = report.group("ripple").unwrap();
    let searched: Vec<&str> = ripple
        .rows
        .iter()
        .filter(|r| r.step.is_some())
        .map(|r| r.key.as_str())
        .collect();
    assert_eq!(searched, ["forward", "central"]);
}

/// `a`'s max error is within the group's usual error of `b`'s: no more than twice it, or both
/// at f32 rounding (2^-21).
fn as_accurate(group: &str, a: &str, b: &str) {
    let (ea, eb) = (max_error(group, a), max_error(group, b));
    let floor = bench::pareto::ERROR_FLOOR;
    assert!(
        ea <= 2.0 * eb.max(floor) && eb <= 2.0 * ea.max(floor),
        "{group}: {a} {ea:e} against {b} {eb:e}"
    );
}

#[test]
fn the_kernels_written_by_hand_compute_what_candela_does() {
    // The twin of each is its scene's, shade_with(variant.terms()): a missing term or guard shows as an
    // error far beyond the specialised kernel's.
    for (specialised, hand) in [
        ("full", "hand-full"),
        ("no-specular", "hand-no-specular"),
        ("blinn", "hand-blinn"),
    ] {
        as_accurate("specialisation", hand, specialised);
        as_accurate("specialisation", hand, &format!("uber-{specialised}"));
    }
    as_accurate("shade", "hand", "shade");
    as_accurate("shade", "full-range", "shade");
    as_accurate("specular", "full-range", "pow");
    // The lecture's Phong needs no guard on the waves' own inputs.
    as_accurate("shade", "lecture", "shade");
    // Leaving the specular term out is not the same lighting: a different twin, and against the
    // complete one it would be off by the highlight.
    assert!(max_error("specialisation", "hand-no-specular") < 1e-4);
}

#[test]
fn the_material_pass_shades_every_element_with_its_own_material_either_way() {
    // The results are cleared before each variant runs, so an element that the classification
    // lost would read as black, far from its twin.
    as_accurate("materials", "specialised", "uber");
    assert!(max_error("materials", "uber") < 1e-4);
    // The lecture's shader computes the same lighting, but for the 0/0 of its normal at the
    // origin (as in the tutorial): how far off it is there depends on the material drawn there.
    let g = report().group("materials").unwrap();
    let lecture = g.row("lecture").unwrap().errors.unwrap();
    assert!(lecture.median < 1e-4, "{lecture:?}");
    assert!(
        lecture.max > 10.0 * max_error("materials", "uber"),
        "{lecture:?}"
    );
    let g = report().group("materials").unwrap();
    assert!(g.row("classify").unwrap().errors.is_none());
    assert!(g.comparison("classify", "specialised").is_some());
}

#[test]
fn the_vertex_stage_without_a_normal_hands_on_the_constant_one() {
    // Both within f32 rounding of their twins (the normal before normalization is up to 2.3
    // long, so its error is larger than the position's alone).
    assert!(max_error("vertex", "no-normal") < 1e-4);
    assert!(max_error("vertex", "normal") < 1e-4);
    // The lecture's chain-rule normal is 0/0 at the origin.
    assert!(max_error("vertex", "lecture") > 1e-2);
}

#[test]
fn each_ratio_of_leaving_terms_out_has_its_ceiling() {
    let g = report().group("specialisation").unwrap();
    for (a, b) in [
        ("uber-full", "full"),
        ("uber-no-specular", "no-specular"),
        ("uber-blinn", "blinn"),
        ("full", "no-specular"),
    ] {
        let c = g
            .comparison(a, b)
            .unwrap_or_else(|| panic!("no comparison {a} / {b}"));
        let ceiling = c
            .ceiling
            .unwrap_or_else(|| panic!("{a} / {b} has no ceiling"));
        let part = g.row(c.part.as_deref().unwrap()).unwrap();
        assert_eq!(part.role, Role::Part);
        // The ceiling is a's time over the shared part's, round by round.
        let expected = g.row(a).unwrap().ratio_to(part);
        assert_eq!(ceiling, expected);
    }
    for (a, b) in [
        ("full", "hand-full"),
        ("no-specular", "hand-no-specular"),
        ("blinn", "hand-blinn"),
    ] {
        assert!(g.comparison(a, b).is_some_and(|c| c.ceiling.is_none()));
    }
}

#[test]
fn the_front_and_the_targets_are_judged_from_the_rows() {
    let report = report();
    for group in &report.groups {
        for row in &group.rows {
            let compared = group.front && row.role.has_errors();
            assert_eq!(
                row.on_front.is_some(),
                compared,
                "{}/{}",
                group.key,
                row.key
            );
            if let Some(by) = &row.dominated_by {
                assert_eq!(row.on_front, Some(false));
                assert!(group.rows.iter().any(|r| &r.name == by), "{by}");
            }
        }
    }
    // Results that are not finite are never on the front.
    for group in report.groups.iter().filter(|g| g.front) {
        for row in &group.rows {
            if row.errors.is_some_and(|e| e.non_finite > 0) {
                assert_eq!(row.on_front, Some(false), "{}/{}", group.key, row.key);
            }
        }
    }
    // The ratio targets, then one for each group whose variants share a front.
    let fronts = report.groups.iter().filter(|g| g.front).count();
    assert!(fronts > 0);
    assert_eq!(report.targets.len(), bench::RATIO_TARGETS.len() + fronts);
    for (t, ratio) in report.targets.iter().zip(&bench::RATIO_TARGETS) {
        assert_eq!(t.name, ratio.name);
    }
    for t in &report.targets {
        assert_ne!(t.measured, "not measured", "{t:?}");
        assert_eq!(
            t.why.is_some(),
            !t.met || t.goal_met == Some(false),
            "{t:?}"
        );
    }
    let goals: Vec<bool> = report
        .targets
        .iter()
        .map(|t| t.goal_met.is_some())
        .collect();
    let with_goals = bench::RATIO_TARGETS.iter().filter(|t| t.goal.is_some());
    assert_eq!(goals.iter().filter(|&&g| g).count(), with_goals.count());
}

#[test]
fn the_benchmark_uniform_matches_both_wgsl_structs() {
    let rust = || encase_layout!(bench::Params: material, light, view_pos, time, phase, step, flags, count, row, reads, writes, model, normal_matrix, pbr);
    // The tutorial and the kernels written by hand declare their own copies, as they would,
    // without the PBR rows' material: every member before it, at the same offsets, and the
    // uniform's size where it begins.
    for source in [bench::TUTORIAL, bench::HAND] {
        let (_, mut members) = rust();
        let (name, pbr) = members.pop().expect("Params has members");
        assert_eq!(name, "pbr");
        common::assert_layout(source, "Params", (pbr, members));
    }
    // bench::layout's, as the composed kernels see it.
    let mut shaders = candela::Shaders::new().unwrap();
    shaders.add_module("layout.wgsl", bench::LAYOUT).unwrap();
    let user = "#import bench::layout::Params\n\
                @group(0) @binding(2) var<uniform> params: Params;\n\
                @compute @workgroup_size(1) fn main() { let n = params.count; }\n";
    let module = shaders.compose("user.wgsl", user, &[]).unwrap().module;
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).unwrap();
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref().is_some_and(|n| n.starts_with("Params")))
        .unwrap();
    let naga::TypeInner::Struct { members, .. } = &ty.inner else {
        panic!("Params is not a struct")
    };
    let (size, rust) = rust();
    assert_eq!(layouter[handle].size as usize, size);
    let offsets: Vec<(String, usize)> = members
        .iter()
        .map(|m| (m.name.clone().unwrap_or_default(), m.offset as usize))
        .collect();
    let expected: Vec<(String, usize)> = rust.iter().map(|(n, o)| (n.to_string(), *o)).collect();
    assert_eq!(offsets, expected);
}

#[test]
fn frame_times_and_composition_times_are_reported() {
    let report = report();
    let grids: Vec<(u32, u64)> = report
        .frames
        .iter()
        .map(|f| (f.grid, f.triangles))
        .collect();
    // The triangles of the grid the renderer draws, at each of the run's sizes.
    let drawn: Vec<(u32, u64)> = report
        .config
        .grids
        .iter()
        .map(|&n| (n, candela_render::mesh::grid(n).triangles().len() as u64))
        .collect();
    assert!(!drawn.is_empty());
    assert_eq!(grids, drawn);
    for f in &report.frames {
        assert!(f.per_fragment.median > 0.0 && f.per_vertex.median > 0.0);
    }
    let compose = report.compose.as_ref().unwrap();
    let all: usize = candela::variant::Pipeline::ALL
        .iter()
        .map(|&p| candela::variant::Variant::all(p).len())
        .sum();
    assert_eq!(compose.variants, all);
    assert!(compose.first.median > 0.0 && compose.total >= compose.first.median);
}

#[test]
fn the_table_and_the_plot_name_the_adapter_and_show_every_row() {
    let report = report();
    let md = report.markdown();
    assert!(md.contains(&report.adapter), "{md}");
    assert!(md.contains("**A quick run**"));
    assert_eq!(
        md.contains("Branches: **predicated**"),
        report.device_type == "Cpu"
    );
    for group in &report.groups {
        assert!(md.contains(&format!("## {}", group.title)));
        for row in &group.rows {
            assert!(md.contains(&format!("| {} |", row.name)), "{}", row.name);
        }
        for c in &group.comparisons {
            assert!(md.contains(&format!("| {} |", c.name)), "{}", c.name);
        }
    }
    assert!(md.contains("| x arithmetic floor | x bandwidth floor |"));
    assert_eq!(
        md.matches("Limit that binds here: ").count(),
        report.groups.len()
    );
    assert!(md.contains("| comparison | ratio (IQR) | ceiling (Amdahl) | notes |"));
    let summary = report.summary();
    assert!(
        summary.contains("x arithmetic floor") && !summary.contains("| classification alone |")
    );
    let dir = std::env::temp_dir().join(format!("candela-bench-test-{}", std::process::id()));
    let [md_path, svg, png] = report.write(&dir.join("report.md")).unwrap();
    assert_eq!(svg, dir.join("report.svg"));
    let written = std::fs::read_to_string(&md_path).unwrap();
    assert!(written.starts_with(&md) && written.contains("](report.png)"));
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    assert!(svg_text.contains("<svg") && svg_text.contains("Specular power"));
    let image = image::open(&png).unwrap();
    assert_eq!((image.width(), image.height()), bench::PLOT_SIZE);
    // Drawn on, not blank: the plot has dark text and coloured points on white.
    let rgb = image.to_rgb8();
    let dark = rgb
        .pixels()
        .filter(|p| p.0.iter().all(|&c| c < 100))
        .count();
    assert!(dark > 1000, "{dark} dark pixels");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn file_names_come_from_the_adapter_and_backend() {
    let stem = bench::file_stem(report());
    assert!(!stem.is_empty());
    assert!(
        stem.chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-'),
        "{stem}"
    );
    assert!(stem.ends_with(&report().backend.to_lowercase()), "{stem}");
}

#[test]
fn an_empty_benchmark_is_refused_with_a_reason() {
    let config = Config {
        elements: 0,
        ..Config::quick()
    };
    let e = bench::run(common::gpu(), &config).unwrap_err().to_string();
    assert!(e.contains("at least one element"), "{e}");
}

#[test]
fn a_benchmark_larger_than_the_adapter_binds_is_refused_before_it_runs() {
    // 2^31 elements of six floats: 48 GiB, past any adapter's storage binding.
    let config = Config {
        elements: 1 << 31,
        gpu_elements: 1 << 31,
        ..Config::quick()
    };
    // Refused before any input is generated: 2^31 elements would not fit in this machine's
    // memory either.
    let e = bench::run(common::gpu(), &config).unwrap_err().to_string();
    assert!(
        e.contains("binds at most") && e.contains("elements or fewer"),
        "{e}"
    );
}

fn row<'a>(group: &'a bench::Group, key: &str) -> &'a bench::Row {
    group
        .row(key)
        .unwrap_or_else(|| panic!("no row {key} in {}", group.key))
}

#[test]
fn the_light_count_group_has_every_count_and_form_each_against_its_twin() {
    let g = report().group("lights").unwrap();
    let rows_at = |series: &str| -> Vec<u32> {
        g.rows
            .iter()
            .filter_map(|r| r.light_count.as_ref())
            .filter(|l| l.series == series)
            .map(|l| l.lights)
            .collect()
    };
    for series in [
        "specialised",
        "dynamic (storage)",
        "per vertex (specialised)",
        "lecture by hand",
    ] {
        assert_eq!(rows_at(series), bench::LIGHT_COUNTS, "{series}");
    }
    assert_eq!(rows_at("dynamic (uniform)"), bench::LIGHT_UNIFORM_COUNTS);
    assert_eq!(rows_at("specialised, mixed kinds"), bench::LIGHT_MIX_COUNTS);
    assert_eq!(
        rows_at("dynamic (storage), mixed kinds"),
        bench::LIGHT_MIX_COUNTS
    );
    assert_eq!(g.default_row().unwrap().key, "specialised-1");
    for &n in &bench::LIGHT_COUNTS {
        // candela's forms compute the same sum as their twins, to f32 rounding of colours
        // below 1, whatever the count; and the per-vertex program interpolates as its twin.
        for key in ["specialised", "dynamic", "per-vertex"] {
            let e = row(g, &format!("{key}-{n}")).errors.unwrap();
            assert_eq!(e.non_finite, 0, "{key}-{n}");
            assert!(e.max < 1e-4, "{key}-{n}: {e:?}");
        }
        as_accurate(
            "lights",
            &format!("dynamic-{n}"),
            &format!("specialised-{n}"),
        );
        // Each point-light row's arithmetic floor is the lecture's shader at the same count.
        let lecture = row(g, &format!("lecture-{n}"));
        let specialised = row(g, &format!("specialised-{n}"));
        assert_eq!(specialised.arithmetic_ratio, specialised.ratio_to(lecture));
    }
    for n in bench::LIGHT_UNIFORM_COUNTS {
        as_accurate("lights", &format!("uniform-{n}"), &format!("dynamic-{n}"));
    }
    for n in bench::LIGHT_MIX_COUNTS {
        as_accurate(
            "lights",
            &format!("mix-dynamic-{n}"),
            &format!("mix-specialised-{n}"),
        );
        assert!(max_error("lights", &format!("mix-specialised-{n}")) < 1e-4);
    }
    assert!(!g.front && g.rows.iter().all(|r| r.on_front.is_none()));
}

#[test]
fn the_light_tables_have_a_row_per_count_and_the_summary_shows_them_instead_of_every_row() {
    let report = report();
    let g = report.group("lights").unwrap();
    let all = report.markdown();
    let start = all.find(&format!("## {}", g.title)).unwrap();
    let md = &all[start..];
    let md = &md[..md[3..].find("\n## ").map_or(md.len(), |i| i + 3)];
    let header = "| lights | specialised | dynamic (storage) | dynamic (uniform) | PBR, \
                  specialised | PBR compensated, specialised | PBR, dynamic (storage) | PBR by \
                  hand | per vertex (specialised) | lecture by hand | specialised, mixed kinds | \
                  dynamic (storage), mixed kinds |";
    assert!(md.contains(header), "{md}");
    assert!(md.contains("| dynamic (storage) / specialised |"), "{md}");
    for n in bench::LIGHT_COUNTS {
        // Once in the times, once in the ratios.
        assert_eq!(md.matches(&format!("\n| {n} | ")).count(), 2, "{n}: {md}");
    }
    // The uniform form and the mixes are timed at fewer counts: a dash at the others.
    let two = md
        .lines()
        .find(|l| l.starts_with("| 2 | "))
        .unwrap()
        .to_string();
    // The uniform form and the four PBR forms at the uniform's counts.
    let untimed = [
        &bench::LIGHT_UNIFORM_COUNTS[..],
        &bench::LIGHT_UNIFORM_COUNTS,
        &bench::LIGHT_UNIFORM_COUNTS,
        &bench::LIGHT_UNIFORM_COUNTS,
        &bench::LIGHT_UNIFORM_COUNTS,
        &bench::LIGHT_MIX_COUNTS,
        &bench::LIGHT_MIX_COUNTS,
    ]
    .iter()
    .filter(|counts| !counts.contains(&2))
    .count();
    assert!(untimed > 0);
    assert_eq!(two.matches(" - |").count(), untimed, "{two}");
    let summary = report.summary();
    assert!(summary.contains(header), "{summary}");
    assert!(!summary.contains("| specialised, 256 lights |"));
    assert!(report.markdown().contains("| specialised, 256 lights |"));
}

#[test]
fn the_attenuation_forms_share_a_front_and_the_unguarded_ones_fail_where_the_maths_says() {
    let g = report().group("attenuation").unwrap();
    assert!(g.front);
    for key in ["lecture", "inverse-square"] {
        let e = row(g, key).errors.unwrap();
        assert_eq!(e.non_finite, 0, "{key}: {e:?}");
    }
    // With Kc = 0 and the light at a fragment, 1 / (Kc + Kl d + Kq d^2) is 1 / 0 there, and so
    // is the inverse square (infinite in IEEE arithmetic; WGSL promises nothing): off the front.
    for key in ["lecture-hand", "inverse-square-hand"] {
        let r = row(g, key);
        let e = setting_error("attenuation", key, "at a fragment, (0, 0.09, 0.032)");
        assert!(e > 1.0, "{key}: {e}");
        assert_eq!(r.on_front, Some(false), "{key}");
    }
    // Without a range (stored as 0), d / range is infinite and the unguarded window puts the
    // light out: the falloff is 0 where it is 1 / d^2, an error of 1.
    let e = setting_error("attenuation", "inverse-square-hand", "no range (0)");
    assert!(e > 0.5, "{e}");
    let e = setting_error("attenuation", "inverse-square", "no range (0)");
    assert!(e < 1e-3, "{e}");
    // The lecture's own coefficients (Kc = 1) need no guard.
    let e = setting_error("attenuation", "lecture-hand", "(1, 0.09, 0.032), range 20");
    assert!(e < 1e-3, "{e}");
}

#[test]
fn groups_can_be_run_alone_and_an_unknown_one_is_refused() {
    let config = Config {
        elements: 4 << 10,
        gpu_elements: 4 << 10,
        rounds: 1,
        grids: vec![],
        compose: false,
        progress: false,
        groups: vec!["attenuation".into()],
        ..Config::quick()
    };
    let report = bench::run(common::gpu(), &config).expect("the attenuation group runs");
    let keys: Vec<&str> = report.groups.iter().map(|g| g.key.as_str()).collect();
    assert_eq!(keys, ["attenuation"]);
    assert!(report.compose.is_none() && report.frames.is_empty());
    let config = Config {
        groups: vec!["lihgts".into()],
        ..config
    };
    let e = bench::run(common::gpu(), &config).unwrap_err().to_string();
    assert!(
        e.contains("no benchmark group `lihgts`") && e.contains("lights"),
        "{e}"
    );
}
