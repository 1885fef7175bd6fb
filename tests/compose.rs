//! Registration and composition: every module composes, errors name their file and line, and
//! unknown shader defs are refused by name.

use candela::{Error, MODULES, ShaderDefValue, Shaders};

#[test]
fn register_adds_every_module_and_is_idempotent() {
    let mut composer = naga_oil::compose::Composer::default();
    candela::register(&mut composer).unwrap();
    candela::register(&mut composer).unwrap();
    for module in MODULES {
        assert!(
            composer.contains_module(module.import_path),
            "{}",
            module.import_path
        );
        assert!(
            module
                .source
                .starts_with(&format!("#define_import_path {}", module.import_path))
        );
        assert_eq!(
            module.file_name,
            format!(
                "{}.wgsl",
                module.import_path.trim_start_matches("candela::")
            )
        );
    }
}

#[test]
fn every_listed_function_composes_and_validates() {
    let mut shaders = Shaders::new().unwrap();
    // Each public function is exercised by a verify case (composed, validated and run there).
    let cases = candela::verify::cases();
    for module in MODULES {
        for item in candela::items(module).iter().filter(|i| i.kind == "fn") {
            let path = format!("{}::{}", module.import_path, item.name);
            let case = cases.iter().find(|c| c.name() == path);
            let case =
                case.unwrap_or_else(|| panic!("{path} has no verify case (twin, bound, GPU test)"));
            let source = case.call.kernel_source().unwrap();
            shaders
                .compose("kernel.wgsl", &source, &[])
                .unwrap_or_else(|e| panic!("{path}: {e}"));
        }
    }
}

#[test]
fn invalid_wgsl_names_the_file_and_line() {
    let mut shaders = Shaders::new().unwrap();
    let source = "#import candela::diffuse::lambert\n\nfn f() -> f32 {\n    return lambert(vec3<f32>(1.0), 2.0);\n}\n";
    let e = shaders.compose("my_shader.wgsl", source, &[]).unwrap_err();
    let message = e.to_string();
    assert!(matches!(e, Error::Compose { .. }), "{e:?}");
    assert!(message.contains("my_shader.wgsl"), "{message}");
    assert!(message.contains(":4:"), "no line 4 in: {message}");
}

#[test]
fn a_missing_import_is_an_error_that_names_it() {
    let mut shaders = Shaders::new().unwrap();
    let source = "#import candela::nonexistent::thing\nfn f() -> f32 { return thing(); }\n";
    let message = shaders
        .compose("x.wgsl", source, &[])
        .unwrap_err()
        .to_string();
    assert!(message.contains("candela::nonexistent"), "{message}");
}

#[test]
fn an_unknown_shader_def_is_refused_by_name() {
    let mut shaders = Shaders::new().unwrap();
    let source = "#ifdef FAST\nconst X: f32 = 1.0;\n#else\nconst X: f32 = 2.0;\n#endif\n@compute @workgroup_size(1) fn main() { let y = X; }\n";
    shaders
        .compose(
            "defs.wgsl",
            source,
            &[("FAST".into(), ShaderDefValue::Bool(true))],
        )
        .unwrap();
    let e = shaders
        .compose(
            "defs.wgsl",
            source,
            &[("FSAT".into(), ShaderDefValue::Bool(true))],
        )
        .unwrap_err();
    let message = e.to_string();
    assert!(message.contains("unknown shader def `FSAT`"), "{message}");
    assert!(message.contains("FAST"), "{message}");
}

#[test]
fn def_strings_parse_or_say_what_is_wrong() {
    assert_eq!(
        candela::parse_def("N=3u").unwrap(),
        ("N".to_string(), ShaderDefValue::UInt(3))
    );
    assert_eq!(
        candela::parse_def("N=-3").unwrap(),
        ("N".to_string(), ShaderDefValue::Int(-3))
    );
    assert_eq!(
        candela::parse_def("N=false").unwrap(),
        ("N".to_string(), ShaderDefValue::Bool(false))
    );
    for bad in ["", "=1", "1N", "N=x", "N=1.5", "A B"] {
        let message = candela::parse_def(bad).unwrap_err().to_string();
        assert!(message.contains("invalid shader def"), "{bad}: {message}");
    }
}

#[test]
fn composed_wgsl_reparses_and_validates() {
    let mut shaders = Shaders::new().unwrap();
    let composed = shaders
        .compose(
            "lit.wgsl",
            "#import candela::phong::shade\n#import candela::material::{Material, Light}\n\
             @group(0) @binding(0) var<uniform> material: Material;\n\
             @group(0) @binding(1) var<uniform> light: Light;\n\
             @fragment fn fs(@location(0) p: vec3<f32>, @location(1) n: vec3<f32>) -> @location(0) vec4<f32> {\n\
                 return vec4<f32>(shade(material, light, n, p, vec3<f32>(0.0, 0.0, 3.0)), 1.0);\n}\n",
            &[],
        )
        .unwrap();
    // The text form stands on its own: any wgpu version, or a browser, can take it.
    let module = naga::front::wgsl::parse_str(&composed.wgsl).unwrap();
    candela::validate("reparsed.wgsl", module).unwrap();
    assert!(composed.module.entry_points.iter().any(|e| e.name == "fs"));
}
