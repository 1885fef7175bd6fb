//! The `candela` program: each command, and bad input giving a message and a non-zero exit.

use std::process::Command;

fn candela(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_candela"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("candela-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn modules_lists_every_module_and_its_functions() {
    let (ok, out, _) = candela(&["modules"]);
    assert!(ok);
    for module in candela::MODULES {
        assert!(out.contains(module.import_path), "{}", module.import_path);
    }
    assert!(out.contains("fn shade(material: Material, light: Light, normal: vec3<f32>, frag_pos: vec3<f32>, view_pos: vec3<f32>) -> vec3<f32>"), "{out}");
    assert!(out.contains("struct Material { ambient: vec3<f32>, diffuse: vec3<f32>, specular: vec3<f32>, shininess: f32 }"), "{out}");
}

const SHADER: &str = "#import candela::diffuse::lambert\n#ifdef HALF\nconst K: f32 = 0.5;\n#else\nconst K: f32 = 1.0;\n#endif\n@fragment fn fs(@location(0) n: vec3<f32>) -> @location(0) vec4<f32> {\n    return vec4<f32>(K * lambert(n, vec3<f32>(0.0, 0.0, 1.0)));\n}\n";

#[test]
fn compose_prints_validated_wgsl_and_honours_defs() {
    let path = temp_file("ok.wgsl", SHADER);
    let (ok, out, err) = candela(&["compose", path.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(out.contains("fn fs(") && out.contains("1f"), "{out}");
    // Readable and valid on its own: plain names, nothing of naga_oil's decoration.
    assert!(
        out.contains("fn lambert(") && !out.contains("naga_oil"),
        "{out}"
    );
    let module = naga::front::wgsl::parse_str(&out).unwrap_or_else(|e| panic!("{e}\n{out}"));
    candela::validate("printed.wgsl", module).unwrap();
    let (ok, decorated, err) = candela(&["compose", path.to_str().unwrap(), "--decorated"]);
    assert!(ok, "{err}");
    assert!(
        decorated.contains("fn lambertX_naga_oil_mod_X"),
        "{decorated}"
    );
    assert_eq!(candela::undecorate(&decorated), out);
    let (ok, out, err) = candela(&["compose", path.to_str().unwrap(), "--def", "HALF"]);
    assert!(ok, "{err}");
    assert!(out.contains("0.5f"), "{out}");
}

#[test]
fn compose_writes_glsl_spirv_msl_and_hlsl() {
    let path = temp_file("lang.wgsl", SHADER);
    let file = path.to_str().unwrap();
    let (ok, out, err) = candela(&["compose", file, "--lang", "glsl"]);
    assert!(ok, "{err}");
    assert!(
        out.starts_with("#version 450 core\n")
            && out.contains("float lambert(")
            && out.contains("void main()"),
        "{out}"
    );
    let (ok, out, err) = candela(&["compose", file, "--lang", "glsl", "--glsl-version", "330"]);
    assert!(ok && out.starts_with("#version 330 core\n"), "{err}{out}");
    for (lang, entry) in [("msl", "fragment fsOutput fs("), ("hlsl", " fs(")] {
        let (ok, out, err) = candela(&["compose", file, "--lang", lang, "--def", "HALF"]);
        assert!(
            ok && out.contains(entry) && out.contains("lambert("),
            "{lang}: {err}{out}"
        );
    }
    // SPIR-V goes to a pipe as it is, or to --out.
    let piped = Command::new(env!("CARGO_BIN_EXE_candela"))
        .args(["compose", file, "--lang", "spirv"])
        .output()
        .unwrap();
    assert!(
        piped.status.success(),
        "{}",
        String::from_utf8_lossy(&piped.stderr)
    );
    assert_eq!(piped.stdout[..4], 0x0723_0203u32.to_le_bytes());
    let spv = path.with_extension("spv");
    let (ok, out, err) = candela(&[
        "compose",
        file,
        "--lang",
        "spirv",
        "--out",
        spv.to_str().unwrap(),
    ]);
    assert!(ok && out.is_empty(), "{err}{out}");
    assert_eq!(std::fs::read(&spv).unwrap(), piped.stdout);
    let (ok, _, err) = candela(&["compose", file, "--lang", "msl", "--glsl-version", "330"]);
    assert!(
        !ok && err.contains("--glsl-version is for --lang glsl"),
        "{err}"
    );
    let (ok, _, err) = candela(&["compose", file, "--lang", "glsl", "--glsl-version", "331"]);
    assert!(
        !ok && err.contains("unsupported GLSL version `331`"),
        "{err}"
    );
    let (ok, _, err) = candela(&["compose", file, "--lang", "cuda"]);
    assert!(
        !ok && err.contains("unknown shading language `cuda`"),
        "{err}"
    );
    let (ok, _, err) = candela(&["compose", file, "--lang", "glsl", "--entry", "vs"]);
    assert!(
        !ok && err.contains("as GLSL: no entry point `vs` (entry points: fs (fragment))"),
        "{err}"
    );
}

#[test]
fn compose_reports_bad_wgsl_with_file_and_line() {
    let path = temp_file(
        "bad.wgsl",
        "#import candela::diffuse::lambert\n\nfn f() -> f32 {\n    return lambert(1.0);\n}\n",
    );
    let (ok, _, err) = candela(&["compose", path.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains("bad.wgsl") && err.contains(":4:"), "{err}");
}

#[test]
fn compose_refuses_unknown_defs_missing_files_and_malformed_defs() {
    let path = temp_file("defs.wgsl", SHADER);
    let (ok, _, err) = candela(&["compose", path.to_str().unwrap(), "--def", "HALFF"]);
    assert!(!ok && err.contains("unknown shader def `HALFF`"), "{err}");
    let (ok, _, err) = candela(&["compose", path.to_str().unwrap(), "--def", "=2"]);
    assert!(!ok && err.contains("invalid shader def"), "{err}");
    let unknown = temp_file(
        "unknown.wgsl",
        "#import candela::diffuse::lambert\n#import candela::difuse\n@fragment fn fs() {}\n",
    );
    let (ok, _, err) = candela(&["compose", unknown.to_str().unwrap()]);
    assert!(
        !ok && err.contains("unknown.wgsl:2:") && err.contains("candela::difuse"),
        "{err}"
    );
    let (ok, _, err) = candela(&["compose", "/nonexistent/shader.wgsl"]);
    assert!(
        !ok && err.contains("cannot read `/nonexistent/shader.wgsl`"),
        "{err}"
    );
}

#[test]
fn malformed_arguments_exit_non_zero_with_usage() {
    let (ok, _, err) = candela(&["verify", "--samples", "lots"]);
    assert!(!ok && err.contains("invalid value"), "{err}");
    let (ok, _, err) = candela(&["frobnicate"]);
    assert!(!ok && err.contains("unrecognized subcommand"), "{err}");
}

#[test]
fn an_adapter_name_that_matches_nothing_is_reported_not_panicked() {
    let out = Command::new(env!("CARGO_BIN_EXE_candela"))
        .args(["verify", "--samples", "10"])
        .env("WGPU_ADAPTER_NAME", "no-such-adapter-anywhere")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("WGPU_ADAPTER_NAME=no-such-adapter-anywhere matches no adapter"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn verify_prints_a_passing_row_per_function_and_numeric_path_with_the_adapter() {
    let (ok, out, err) = candela(&["verify", "--samples", "2000"]);
    assert!(ok, "{out}\n{err}");
    assert!(out.starts_with("adapter: "), "{out}");
    let rows: Vec<(&str, &str)> = out
        .lines()
        .filter(|l| l.starts_with("| `candela::"))
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            (cells[1], cells[2])
        })
        .collect();
    let functions: Vec<String> = candela::MODULES
        .iter()
        .flat_map(|m| {
            candela::items(m)
                .into_iter()
                .filter(|i| i.kind == "fn")
                .map(|i| format!("`{}::{}`", m.import_path, i.name))
        })
        .collect();
    // One row where both paths compose to the same code, else one per path.
    for function in &functions {
        let paths: Vec<&str> = rows
            .iter()
            .filter(|(f, _)| f == function)
            .map(|(_, p)| *p)
            .collect();
        assert!(
            paths == ["both (same code)"] || paths == ["ordinary", "full range"],
            "{function}: {paths:?}\n{out}"
        );
    }
    assert!(rows.len() > functions.len(), "{out}");
    assert!(
        out.lines()
            .filter(|l| l.starts_with("| `candela::"))
            .all(|l| l.ends_with("| pass |")),
        "{out}"
    );
}

#[test]
fn variants_lists_every_variant_with_its_cost() {
    let (ok, out, err) = candela(&["variants"]);
    assert!(ok, "{err}");
    let rows: Vec<&str> = out.lines().filter(|l| l.starts_with("| `")).collect();
    let expected: usize = candela::variant::Pipeline::ALL
        .iter()
        .map(|&p| candela::variant::Variant::all(p).len())
        .sum::<usize>()
        + candela::variant::Variant::light_variants().len();
    assert_eq!(rows.len(), expected);
    let complete = rows
        .iter()
        .find(|r| r.starts_with("| `lit.ambient+diffuse+phong.per_fragment.cofactor`"))
        .unwrap();
    assert!(
        complete.contains("Pow 1")
            && complete.contains("Reflect 1")
            && complete.contains("Cross 3"),
        "{complete}"
    );
    let (ok, out, _) = candela(&["variants", "--pipeline", "lamp"]);
    assert!(
        ok && out.contains("| `lamp` |") && out.contains("| none |"),
        "{out}"
    );
    let (ok, _, err) = candela(&["variants", "--pipeline", "teapot"]);
    assert!(!ok && err.contains("unknown pipeline `teapot`"), "{err}");
}

#[test]
fn bench_writes_the_table_and_the_plot_and_rewrites_the_readme_block() {
    let dir = std::env::temp_dir().join(format!("candela-cli-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let readme = dir.join("README.md");
    let (begin, end) = (candela_bench::README_BEGIN, candela_bench::README_END);
    std::fs::write(&readme, format!("# mine\n{begin}\nold\n{end}\nkept\n")).unwrap();
    let out_md = dir.join("bench/run.md");
    let (ok, out, err) = candela(&[
        "bench",
        "--quick",
        "--no-frames",
        "--elements",
        "4096",
        "--rounds",
        "2",
        "--out",
        out_md.to_str().unwrap(),
        "--readme",
        readme.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(
        out.contains("## Targets") && out.contains("## Normal transforms"),
        "{out}"
    );
    for ext in ["md", "svg", "png"] {
        assert!(
            out_md.with_extension(ext).is_file(),
            "{ext} not written: {err}"
        );
    }
    let text = std::fs::read_to_string(&readme).unwrap();
    assert!(text.starts_with("# mine\n") && text.ends_with(&format!("{end}\nkept\n")));
    assert!(
        text.contains("](bench/run.png)") && !text.contains("\nold\n"),
        "{text}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bench_refuses_an_empty_run_and_a_readme_without_its_markers() {
    let (ok, _, err) = candela(&["bench", "--elements", "0", "--no-frames"]);
    assert!(!ok && err.contains("at least one element"), "{err}");
    let readme = temp_file("no-markers.md", "# nothing to replace\n");
    let dir = std::env::temp_dir().join(format!("candela-cli-bench-x-{}", std::process::id()));
    let (ok, _, err) = candela(&[
        "bench",
        "--quick",
        "--no-frames",
        "--elements",
        "1024",
        "--rounds",
        "1",
        "--out",
        dir.join("x.md").to_str().unwrap(),
        "--readme",
        readme.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains(candela_bench::README_BEGIN), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every generated file is current: the WESL package, docs/variants.md, docs/accuracy.md's
/// contract table and the README's module table are what `candela generate` writes (the
/// snapshots have tests of their own).
#[test]
fn every_generated_file_is_current() {
    let (ok, out, err) = candela(&["generate", "--check"]);
    assert!(
        ok,
        "stale (`cargo run -- generate` writes them again):\n{out}{err}"
    );
    assert!(!out.contains("stale"), "{out}");
}
