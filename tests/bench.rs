//! `candela::bench` on the test adapter, at a small size: every group and variant runs, is
//! compared with the twin, and lands in the table and the plot. The figures asserted are the
//! ones that follow from f32 arithmetic and the formulas themselves, not from how fast or how
//! accurate this adapter happens to be; no time is asserted.

mod common;

use std::sync::OnceLock;

use candela::bench::{self, Config, Report, Role};

fn report() -> &'static Report {
    static REPORT: OnceLock<Report> = OnceLock::new();
    REPORT.get_or_init(|| {
        let config = Config {
            elements: 16 << 10,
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
    assert_eq!(
        keys,
        ["specular", "specialisation", "ripple", "time", "normals"]
    );
    for group in &report.groups {
        let defaults = group
            .rows
            .iter()
            .filter(|r| r.role == Role::Default)
            .count();
        let floors = group.rows.iter().filter(|r| r.role == Role::Floor).count();
        assert_eq!((defaults, floors), (1, 1), "{}", group.key);
        assert!(group.reps >= 1);
        for row in &group.rows {
            let what = format!("{}/{}", group.key, row.key);
            assert!(
                row.time.median > 0.0 && row.time.median.is_finite(),
                "{what}"
            );
            assert!(row.time.low <= row.time.median && row.time.median <= row.time.high);
            match row.role {
                Role::Floor => assert!(row.errors.is_none(), "{what}"),
                _ => {
                    let e = row.errors.unwrap_or_else(|| panic!("{what} has no errors"));
                    assert!(e.median <= e.max, "{what}: {e:?}");
                    assert!(!row.per_setting.is_empty(), "{what}");
                }
            }
            assert_eq!(row.rounds.len(), report.config.rounds, "{what}");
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

#[test]
fn the_front_and_the_targets_are_judged_from_the_rows() {
    let report = report();
    for group in &report.groups {
        for row in &group.rows {
            let compared = group.front && row.role != Role::Floor;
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
    assert_eq!(report.targets.len(), 9);
    for t in &report.targets {
        assert_ne!(t.measured, "not measured", "{t:?}");
    }
}

#[test]
fn the_benchmark_uniform_matches_both_wgsl_structs() {
    use std::mem::{offset_of, size_of};
    let rust = [
        ("material", offset_of!(bench::Params, material)),
        ("light", offset_of!(bench::Params, light)),
        ("view_pos", offset_of!(bench::Params, view_pos)),
        ("time", offset_of!(bench::Params, time)),
        ("phase", offset_of!(bench::Params, phase)),
        ("step", offset_of!(bench::Params, step)),
        ("flags", offset_of!(bench::Params, flags)),
        ("count", offset_of!(bench::Params, count)),
        ("row", offset_of!(bench::Params, row)),
        ("reads", offset_of!(bench::Params, reads)),
        ("writes", offset_of!(bench::Params, writes)),
        ("model", offset_of!(bench::Params, model)),
        ("normal_matrix", offset_of!(bench::Params, normal_matrix)),
    ];
    // The tutorial declares its own copy, by hand, as a tutorial would.
    common::assert_layout(bench::TUTORIAL, "Params", size_of::<bench::Params>(), &rust);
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
    assert_eq!(layouter[handle].size as usize, size_of::<bench::Params>());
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
    assert_eq!(grids, [(8, 98), (16, 450)]);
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
    for group in &report.groups {
        assert!(md.contains(&format!("## {}", group.title)));
        for row in &group.rows {
            assert!(md.contains(&format!("| {} |", row.name)), "{}", row.name);
        }
    }
    let dir = std::env::temp_dir().join(format!("candela-bench-test-{}", std::process::id()));
    let [md_path, svg, png] = report.write(&dir.join("report.md")).unwrap();
    assert_eq!(svg, dir.join("report.svg"));
    let written = std::fs::read_to_string(&md_path).unwrap();
    assert!(written.starts_with(&md) && written.contains("](report.png)"));
    let svg_text = std::fs::read_to_string(&svg).unwrap();
    assert!(svg_text.contains("<svg") && svg_text.contains("Specular power"));
    let image = image::open(&png).unwrap();
    assert_eq!((image.width(), image.height()), (1500, 1000));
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
