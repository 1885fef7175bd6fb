//! `candela::lang`: candela's pipeline shaders and a user's shader in GLSL, SPIR-V, MSL and HLSL,
//! each read back or checked by a validator: SPIR-V through naga's reader and `spirv-val`, GLSL
//! through naga's reader and `glslangValidator`, MSL and HLSL (no validator on Linux) for their
//! entry points and candela's function names. A validator not on PATH is skipped with a note,
//! except under `CI`, where `.ci/run` installs them and a missing one fails the test.

use std::process::Command;

use candela::lang::{Lang, Options, Translated, parse_glsl_version, translate_composed};
use candela::{Composed, Shaders};
use naga::ShaderStage;

/// The README's user shader: candela's Phong `shade` with its uniforms, one fragment entry point.
const USER: &str = r#"
#import candela::phong::shade
#import candela::material::{Material, Light}

@group(0) @binding(0) var<uniform> material: Material;
@group(0) @binding(1) var<uniform> light: Light;
@group(0) @binding(2) var<uniform> view_pos: vec3<f32>;

@fragment
fn fs_main(@location(0) world_pos: vec3<f32>, @location(1) normal: vec3<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(shade(material, light, normal, world_pos, view_pos), 1.0);
}
"#;

/// The pipeline shaders of `wgsl/pipelines/`, with the defs that change their resources most:
/// the surface's wave uniform, per-vertex lighting, the light list as a storage buffer with a
/// runtime-sized array and as a uniform array.
fn pipeline_shaders(shaders: &mut Shaders) -> Vec<(String, Composed)> {
    use candela::pipelines::{LAMP, LIGHTS, LIT};
    let cases: [(&str, &str, &[&str]); 7] = [
        ("lit.wgsl", LIT, &[]),
        ("lit.wgsl", LIT, &["CANDELA_PER_VERTEX"]),
        ("lit.wgsl", LIT, &["CANDELA_SURFACE"]),
        ("lamp.wgsl", LAMP, &[]),
        ("lights.wgsl", LIGHTS, &[]),
        ("lights.wgsl", LIGHTS, &["CANDELA_LIGHT_LIST"]),
        (
            "lights.wgsl",
            LIGHTS,
            &["CANDELA_LIGHT_LIST", "CANDELA_LIGHT_LIST_UNIFORM"],
        ),
    ];
    cases
        .iter()
        .map(|(file, source, defs)| {
            let parsed: Vec<_> = defs
                .iter()
                .map(|d| candela::parse_def(d).unwrap())
                .collect();
            let composed = shaders
                .compose(file, source, &parsed)
                .unwrap_or_else(|e| panic!("{file} {defs:?}: {e}"));
            (format!("{file} {defs:?}"), composed)
        })
        .collect()
}

/// A validator by name if it runs; `None` with a note when it is not installed, and a failure
/// under `CI`, where it must be.
fn tool(name: &str) -> Option<&str> {
    if Command::new(name).arg("--version").output().is_ok() {
        return Some(name);
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "{name} is not on PATH, but CI must validate with it (.ci/run installs it)"
    );
    eprintln!("skipped: {name} is not on PATH; the output is only read back by naga");
    None
}

/// Writes `contents` to a scratch file, runs `tool` with `args` on it, and removes what it wrote.
fn check_file(tool: &str, args: &[&str], name: &str, contents: &[u8], what: &str) {
    let dir = std::env::temp_dir().join(format!("candela-lang-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name.replace([' ', '"', '[', ']', ','], "_"));
    let spv = file.with_extension("out.spv");
    std::fs::write(&file, contents).unwrap();
    // glslangValidator -V would otherwise write `<stage>.spv` into the working directory.
    let out = Command::new(tool)
        .args(args)
        .args(args.contains(&"-V").then_some("-o"))
        .args(args.contains(&"-V").then_some(&spv))
        .arg(&file)
        .output()
        .unwrap();
    let _ = std::fs::remove_file(&file);
    let _ = std::fs::remove_file(&spv);
    assert!(
        out.status.success(),
        "{tool} rejects {what}:\n{}{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
        String::from_utf8_lossy(contents)
    );
}

fn validate(module: &naga::Module, what: &str) {
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(module)
    .unwrap_or_else(|e| panic!("{what} read back does not validate: {e:?}"));
}

fn entry_points(composed: &Composed) -> Vec<(String, ShaderStage)> {
    composed
        .module
        .entry_points
        .iter()
        .map(|ep| (ep.name.clone(), ep.stage))
        .collect()
}

fn translated(name: &str, composed: &Composed, lang: Lang, options: &Options) -> Translated {
    translate_composed(name, composed, lang, options)
        .unwrap_or_else(|e| panic!("{name} as {lang}: {e}"))
}

fn check_spirv(name: &str, composed: &Composed, spirv_val: Option<&str>) -> naga::Module {
    let bytes = match translated(name, composed, Lang::Spirv, &Options::default()) {
        Translated::Binary(bytes) => bytes,
        _ => panic!("SPIR-V came back as text"),
    };
    assert_eq!(bytes[..4], 0x0723_0203u32.to_le_bytes(), "SPIR-V magic");
    let module = naga::front::spv::parse_u8_slice(&bytes, &Default::default())
        .unwrap_or_else(|e| panic!("{name}: naga cannot read its SPIR-V: {e}"));
    validate(&module, &format!("{name} SPIR-V"));
    let mut read: Vec<_> = module
        .entry_points
        .iter()
        .map(|ep| (ep.name.clone(), ep.stage))
        .collect();
    let mut expected = entry_points(composed);
    read.sort_by(|a, b| a.0.cmp(&b.0));
    expected.sort_by(|a, b| a.0.cmp(&b.0));
    assert_eq!(read, expected, "{name}: SPIR-V entry points");
    if let Some(tool) = spirv_val {
        let file = format!("{name}.spv");
        check_file(tool, &["--target-env", "vulkan1.0"], &file, &bytes, name);
    }
    module
}

/// The GLSL of one entry point in each version that a reader would use; a version that cannot
/// express the shader must say so, not write something broken.
fn check_glsl(name: &str, composed: &Composed, glslang: Option<&str>) -> Vec<String> {
    let mut texts = Vec::new();
    for (entry, stage) in entry_points(composed) {
        let ext = match stage {
            ShaderStage::Vertex => "vert",
            ShaderStage::Fragment => "frag",
            _ => "comp",
        };
        for version in ["450", "330", "300 es"] {
            let options = Options {
                entry_point: Some(entry.clone()),
                glsl_version: parse_glsl_version(version).unwrap(),
            };
            let what = format!("{name} {entry} GLSL {version}");
            let text = match translate_composed(name, composed, Lang::Glsl, &options) {
                Ok(t) => t.text().unwrap().to_string(),
                // A runtime-sized storage array has no GLSL before 4.30 / 3.10 es.
                Err(e) if version != "450" && name.contains("CANDELA_LIGHT_LIST\"]") => {
                    let message = e.to_string();
                    assert!(
                        message.contains(name.split(' ').next().unwrap())
                            && message.contains("as GLSL")
                            && message.contains(&format!("#version {}", options.glsl_version))
                            && message.contains("BUFFER_STORAGE"),
                        "{what}: {message}"
                    );
                    continue;
                }
                Err(e) => panic!("{what}: {e}"),
            };
            assert!(
                text.starts_with(&format!("#version {}", options.glsl_version)),
                "{what}"
            );
            assert!(text.contains("void main()"), "{what}");
            // naga's GLSL reader builds an invalid module for `.length()` of a runtime-sized
            // array in a named storage block (an `InvalidPointerType` on the block), though
            // glslangValidator accepts the text: that shader is left to glslangValidator.
            let naga_reads = !text.contains(".length()");
            if !naga_reads {
                eprintln!("{what}: not read back by naga (its GLSL reader mishandles .length())");
            }
            if version == "450" && naga_reads {
                let module = naga::front::glsl::Frontend::default()
                    .parse(&naga::front::glsl::Options::from(stage), &text)
                    .unwrap_or_else(|e| {
                        panic!("{what}: naga cannot read it: {}", e.emit_to_string(&text))
                    });
                validate(&module, &what);
            }
            if let Some(tool) = glslang {
                // 4.50 as Vulkan GLSL (to SPIR-V, the stricter rules); the older ones as OpenGL's.
                let args: &[&str] = if version == "450" { &["-V"] } else { &[] };
                check_file(tool, args, &format!("{what}.{ext}"), text.as_bytes(), &what);
            }
            texts.push(text);
        }
    }
    texts
}

fn check_text(name: &str, composed: &Composed, lang: Lang) -> String {
    let text = translated(name, composed, lang, &Options::default())
        .text()
        .unwrap()
        .to_string();
    for (entry, stage) in entry_points(composed) {
        let declared = match (lang, stage) {
            (Lang::Msl, ShaderStage::Vertex) => format!("vertex {entry}Output {entry}("),
            (Lang::Msl, _) => format!("fragment {entry}Output {entry}("),
            _ => format!(" {entry}("),
        };
        assert!(
            text.contains(&declared),
            "{name} {lang}: {declared}\n{text}"
        );
    }
    text
}

#[test]
fn pipeline_shaders_in_every_language_read_back_and_validate() {
    let (spirv_val, glslang) = (tool("spirv-val"), tool("glslangValidator"));
    let mut shaders = Shaders::new().unwrap();
    for (name, composed) in pipeline_shaders(&mut shaders) {
        check_spirv(&name, &composed, spirv_val);
        let glsl = check_glsl(&name, &composed, glslang);
        assert!(!glsl.is_empty(), "{name}");
        for lang in [Lang::Msl, Lang::Hlsl] {
            check_text(&name, &composed, lang);
        }
    }
}

#[test]
fn a_user_shader_keeps_candelas_names_in_every_language() {
    let (spirv_val, glslang) = (tool("spirv-val"), tool("glslangValidator"));
    let mut shaders = Shaders::new().unwrap();
    let composed = shaders.compose("user.wgsl", USER, &[]).unwrap();
    // One entry point: GLSL needs no choice.
    let glsl = translated("user.wgsl", &composed, Lang::Glsl, &Options::default());
    let glsl = glsl.text().unwrap();
    assert!(glsl.starts_with("#version 450 core\n"), "{glsl}");
    // Readable names, not naga_oil's decorated ones, in every language.
    let spirv = check_spirv("user.wgsl", &composed, spirv_val);
    assert!(
        spirv
            .functions
            .iter()
            .any(|(_, f)| f.name.as_deref() == Some("shade")),
        "SPIR-V names candela's `shade`"
    );
    let mut texts = check_glsl("user.wgsl", &composed, glslang);
    texts.push(check_text("user.wgsl", &composed, Lang::Msl));
    texts.push(check_text("user.wgsl", &composed, Lang::Hlsl));
    for text in &texts {
        assert!(
            text.contains("shade(") && text.contains("specular_power("),
            "{text}"
        );
        assert!(!text.contains("naga_oil"), "{text}");
    }
    // WGSL is the composed text itself.
    let wgsl = translated("user.wgsl", &composed, Lang::Wgsl, &Options::default());
    assert_eq!(wgsl.text(), Some(composed.wgsl.as_str()));
}

#[test]
fn what_a_back_end_cannot_do_is_an_error_naming_file_language_and_reason() {
    let mut shaders = Shaders::new().unwrap();
    let (file, source) = candela::pipelines::source(candela::variant::Pipeline::Lit);
    let composed = shaders.compose(file, source, &[]).unwrap();
    let e = translate_composed(file, &composed, Lang::Glsl, &Options::default()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "cannot write `lit.wgsl` as GLSL: GLSL holds one entry point; choose one (`--entry NAME`) \
         of: vs_main (vertex), fs_main (fragment)"
    );
    let missing = Options {
        entry_point: Some("main".into()),
        ..Default::default()
    };
    for lang in [Lang::Glsl, Lang::Spirv, Lang::Msl, Lang::Hlsl] {
        let e = translate_composed(file, &composed, lang, &missing).unwrap_err();
        assert!(
            e.to_string().contains(&format!(
                "as {}: no entry point `main` (entry points: vs_main (vertex), fs_main (fragment))",
                lang.title()
            )),
            "{e}"
        );
    }
    let e = translate_composed(file, &composed, Lang::Wgsl, &missing).unwrap_err();
    assert!(
        e.to_string().contains("WGSL keeps every entry point"),
        "{e}"
    );
    // One entry point kept alone: SPIR-V with only the fragment stage.
    let fragment = Options {
        entry_point: Some("fs_main".into()),
        ..Default::default()
    };
    let spirv = translate_composed(file, &composed, Lang::Spirv, &fragment).unwrap();
    let module = naga::front::spv::parse_u8_slice(spirv.bytes(), &Default::default()).unwrap();
    assert_eq!(module.entry_points.len(), 1);
    assert_eq!(module.entry_points[0].name, "fs_main");
}

#[test]
fn overrides_take_their_defaults_and_one_without_a_value_is_refused() {
    let mut shaders = Shaders::new().unwrap();
    let shader = |init: &str| {
        format!(
            "#import candela::diffuse::lambert\noverride GAIN: f32{init};\n@fragment fn fs(@location(0) n: vec3<f32>) -> @location(0) vec4<f32> {{\n    return vec4<f32>(GAIN * lambert(n, vec3<f32>(0.0, 0.0, 1.0)));\n}}\n"
        )
    };
    let composed = shaders
        .compose("gain.wgsl", &shader(" = 0.25"), &[])
        .unwrap();
    for lang in [Lang::Glsl, Lang::Msl, Lang::Hlsl] {
        let text = translated("gain.wgsl", &composed, lang, &Options::default());
        assert!(text.text().unwrap().contains("0.25"), "{lang}");
    }
    let composed = shaders.compose("gain.wgsl", &shader(""), &[]).unwrap();
    for lang in [Lang::Glsl, Lang::Spirv, Lang::Msl, Lang::Hlsl] {
        let e = translate_composed("gain.wgsl", &composed, lang, &Options::default()).unwrap_err();
        let message = e.to_string();
        assert!(
            message.starts_with(&format!("cannot write `gain.wgsl` as {}: ", lang.title()))
                && message.contains("GAIN"),
            "{message}"
        );
    }
}

#[test]
fn languages_and_glsl_versions_parse_by_name() {
    for lang in Lang::ALL {
        assert_eq!(lang.name().parse::<Lang>().unwrap(), lang);
        assert_eq!(lang.name().to_uppercase().parse::<Lang>().unwrap(), lang);
    }
    assert_eq!("spv".parse::<Lang>().unwrap(), Lang::Spirv);
    let e = "glsll".parse::<Lang>().unwrap_err().to_string();
    assert!(e.contains("`glsll`") && e.contains("spirv"), "{e}");
    use naga::back::glsl::Version;
    for (text, version) in [
        ("450", Version::Desktop(450)),
        ("450 core", Version::Desktop(450)),
        ("330", Version::Desktop(330)),
        ("300es", Version::new_gles(300)),
        ("300 es", Version::new_gles(300)),
        ("310 es", Version::new_gles(310)),
    ] {
        assert_eq!(parse_glsl_version(text).unwrap(), version, "{text}");
    }
    for bad in ["451", "es", "330 compat", ""] {
        let e = parse_glsl_version(bad).unwrap_err().to_string();
        assert!(
            e.contains("naga writes core") && e.contains("330"),
            "{bad}: {e}"
        );
    }
}
