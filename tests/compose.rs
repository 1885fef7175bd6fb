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
                .compose("kernel.wgsl", &source, &case.call.defs)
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

const ENTRY: &str = "@compute @workgroup_size(1) fn main() {}\n";

fn unknown_import(source: &str) -> (usize, String, Vec<String>, String) {
    let e = Shaders::new()
        .unwrap()
        .compose("imports.wgsl", &format!("{source}{ENTRY}"), &[])
        .unwrap_err();
    let message = e.to_string();
    match e {
        Error::UnknownImport {
            file,
            line,
            path,
            known,
        } => {
            assert_eq!(file, "imports.wgsl");
            (line, path, known, message)
        }
        other => panic!("{source}: {other:?}"),
    }
}

#[test]
fn an_unused_import_of_no_module_is_refused_with_file_line_and_known_modules() {
    let (line, path, known, message) =
        unknown_import("// the lighting\n#import candela::phong::shade\n#import candela::phongg\n");
    assert_eq!((line, path.as_str()), (3, "candela::phongg"));
    assert_eq!(known.len(), MODULES.len());
    assert!(known.iter().any(|k| k == "candela::phong"), "{known:?}");
    assert!(message.starts_with("imports.wgsl:3: "), "{message}");
    assert!(
        message.contains("candela::phongg") && message.contains("candela::diffuse"),
        "{message}"
    );

    // Every form of import: an item, a braced list (over several lines), an alias.
    let (line, path, ..) = unknown_import("#import candela::phongg::shade\n");
    assert_eq!((line, path.as_str()), (1, "candela::phongg::shade"));
    let (line, path, ..) =
        unknown_import("\n#import candela::{\n    phong::shade,\n    speculr::phong,\n}\n");
    assert_eq!((line, path.as_str()), (2, "candela::speculr::phong"));
    let (line, path, ..) = unknown_import("#import candela::materal as m\n");
    assert_eq!((line, path.as_str()), (1, "candela::materal"));
    // An item of an item is no module either.
    let (_, path, ..) = unknown_import("#import candela::phong::shade::x\n");
    assert_eq!(path, "candela::phong::shade::x");
    // Under an #ifdef that is not set it still counts.
    let (line, ..) = unknown_import("#ifdef NEVER\n#import candela::nothing\n#endif\n");
    assert_eq!(line, 2);
}

#[test]
fn valid_imports_of_modules_items_and_prefixes_still_compose() {
    let mut shaders = Shaders::new().unwrap();
    for source in [
        "#import candela::phong::shade\n",
        "#import candela::material::{Material, Light}\n",
        "#import candela::phong as p\n",
        "#import candela::{\n    phong::shade,\n    diffuse::lambert,\n}\n",
        "#import candela\n",
        "// #import candela::commented_out\n/* #import candela::nor_this */\n",
    ] {
        shaders
            .compose("imports.wgsl", &format!("{source}{ENTRY}"), &[])
            .unwrap_or_else(|e| panic!("{source}: {e}"));
    }
    // An item import in use, and a prefix import used by its full path.
    let composed = shaders
        .compose(
            "imports.wgsl",
            "#import candela::diffuse::lambert\n#import candela\n\
             @compute @workgroup_size(1) fn main() {\n\
                 let a = lambert(vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(0.0, 0.0, 1.0));\n\
                 let b = candela::diffuse::lambert(vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(0.0, 0.0, 1.0));\n}\n",
            &[],
        )
        .unwrap();
    assert!(composed.wgsl.contains("fn lambert("), "{}", composed.wgsl);
}

struct UnknownItem {
    line: usize,
    module: String,
    item: String,
    items: Vec<String>,
    message: String,
}

fn unknown_item(source: &str, defs: &[(String, ShaderDefValue)]) -> UnknownItem {
    let e = Shaders::new()
        .unwrap()
        .compose("items.wgsl", &format!("{source}{ENTRY}"), defs)
        .unwrap_err();
    let message = e.to_string();
    match e {
        Error::UnknownImportItem {
            file,
            line,
            module,
            item,
            items,
        } => {
            assert_eq!(file, "items.wgsl");
            UnknownItem {
                line,
                module,
                item,
                items,
                message,
            }
        }
        other => panic!("{source}: {other:?}"),
    }
}

#[test]
fn an_unused_import_of_a_missing_item_is_refused_with_the_modules_items() {
    let e = unknown_item("// the lighting\n#import candela::phong::nope\n", &[]);
    assert_eq!(
        (e.line, e.module.as_str(), e.item.as_str()),
        (2, "candela::phong", "nope")
    );
    assert!(e.message.starts_with("items.wgsl:2: "), "{}", e.message);
    assert!(
        e.message.contains("`candela::phong` has no item `nope`") && e.message.contains("shade"),
        "{}",
        e.message
    );
    // The items listed are the module's own, sorted: every function and struct it declares
    // (`candela modules` lists them), none that it imports from another module.
    let phong = candela::find_module("phong").unwrap();
    for item in candela::items(phong) {
        assert!(
            e.items.contains(&item.name),
            "{} in {:?}",
            item.name,
            e.items
        );
    }
    assert!(e.items.is_sorted(), "{:?}", e.items);
    assert!(
        !e.items
            .iter()
            .any(|i| i == "Material" || i.contains("naga_oil")),
        "{:?}",
        e.items
    );

    // Every form of import: a braced list, one over several lines, an item renamed.
    let e = unknown_item("#import candela::phong::{shade, nope}\n", &[]);
    assert_eq!((e.line, e.item.as_str()), (1, "nope"));
    let e = unknown_item(
        "\n#import candela::{\n    phong::shade,\n    diffuse::lambret,\n}\n",
        &[],
    );
    assert_eq!(
        (e.line, e.module.as_str(), e.item.as_str()),
        (2, "candela::diffuse", "lambret")
    );
    assert!(e.items.iter().any(|i| i == "lambert"), "{:?}", e.items);
    let e = unknown_item("#import candela::material::Lihgt as L\n", &[]);
    assert_eq!(
        (e.module.as_str(), e.item.as_str()),
        ("candela::material", "Lihgt")
    );
    // Constants and module-scope variables are items too, so a typo in one is caught as well.
    let e = unknown_item(
        "#import candela::lights::{POINT_LIGHTS, lights, Ligths}\n",
        &[],
    );
    assert_eq!(e.item, "Ligths");
    assert!(e.items.iter().any(|i| i == "POINT_LIGHTS") && e.items.iter().any(|i| i == "lights"));
}

#[test]
fn a_missing_item_used_through_its_module_is_refused_with_the_modules_items() {
    // Through an alias, in the entry point or in a function nothing calls; through the full path.
    let e = unknown_item(
        "#import candela::phong as m\nfn f() -> f32 {\n    return m::nope();\n}\n",
        &[],
    );
    assert_eq!(
        (e.line, e.module.as_str(), e.item.as_str()),
        (3, "candela::phong", "nope")
    );
    assert!(e.items.iter().any(|i| i == "shade"), "{:?}", e.items);
    let e = unknown_item(
        "#import candela\n\nfn f() -> vec3<f32> { return candela::vector::normalise_or_zero(vec3<f32>(1.0)); }\n",
        &[],
    );
    assert_eq!(
        (e.line, e.module.as_str(), e.item.as_str()),
        (3, "candela::vector", "normalise_or_zero")
    );
    // An imported item in use: naga_oil's unknown identifier becomes the same error.
    let e = unknown_item(
        "#import candela::phong::nope\nfn f() -> f32 { return nope(); }\n",
        &[],
    );
    assert_eq!((e.line, e.item.as_str()), (1, "nope"));
    // The module alone, unused, is no error; nor is an alias whose items are all real.
    let mut shaders = Shaders::new().unwrap();
    for source in [
        "#import candela::phong as m\n",
        "#import candela::diffuse as d\nfn f() -> f32 { return d::lambert(vec3<f32>(0.0, 0.0, 1.0), vec3<f32>(0.0, 0.0, 1.0)); }\n",
        "#import candela::phong::shade as s\n#import candela::lights::{Lights, POINT_LIGHTS, lights}\n",
    ] {
        shaders
            .compose("items.wgsl", &format!("{source}{ENTRY}"), &[])
            .unwrap_or_else(|e| panic!("{source}: {e}"));
    }
}

#[test]
fn missing_items_are_checked_on_the_lines_the_defs_compose() {
    let source =
        "#ifdef MINE\n#import candela::phong::nope\n#else\n#import candela::phong::shade\n#endif\n";
    Shaders::new()
        .unwrap()
        .compose("items.wgsl", &format!("{source}{ENTRY}"), &[])
        .unwrap();
    let e = unknown_item(source, &[("MINE".into(), ShaderDefValue::Bool(true))]);
    assert_eq!((e.line, e.item.as_str()), (2, "nope"));
    // A module of the user's: its items, and an import of a missing one when it is added.
    let mut shaders = Shaders::new().unwrap();
    shaders
        .add_module(
            "mine.wgsl",
            "#define_import_path my::mine\nconst K: f32 = 2.0;\nfn twice(x: f32) -> f32 { return K * x; }\n",
        )
        .unwrap();
    shaders
        .compose(
            "uses.wgsl",
            &format!("#import my::mine::{{twice, K}}\n{ENTRY}"),
            &[],
        )
        .unwrap();
    let e = shaders
        .compose(
            "uses.wgsl",
            &format!("#import my::mine::thrice\n{ENTRY}"),
            &[],
        )
        .unwrap_err();
    assert!(
        matches!(&e, Error::UnknownImportItem { module, items, .. } if module == "my::mine" && items == &["K", "twice"]),
        "{e:?}"
    );
    let e = shaders
        .add_module(
            "other.wgsl",
            "#define_import_path my::other\n#import candela::diffuse::lamber\nfn one() -> f32 { return 1.0; }\n",
        )
        .unwrap_err();
    assert!(
        matches!(&e, Error::UnknownImportItem { file, line: 2, item, .. } if file == "other.wgsl" && item == "lamber"),
        "{e:?}"
    );
}

#[test]
fn an_added_module_with_an_unknown_import_is_refused() {
    let mut shaders = Shaders::new().unwrap();
    let e = shaders
        .add_module(
            "lights.wgsl",
            "#define_import_path my::lights\n#import candela::diffuse::lambert\n#import my::missing\n\
             fn one() -> f32 { return 1.0; }\n",
        )
        .unwrap_err();
    assert!(
        matches!(&e, Error::UnknownImport { file, line: 3, path, .. } if file == "lights.wgsl" && path == "my::missing"),
        "{e:?}"
    );
    // Not added, so a shader cannot import it; a module with good imports is.
    let e = shaders
        .compose("uses.wgsl", &format!("#import my::lights\n{ENTRY}"), &[])
        .unwrap_err();
    assert!(matches!(e, Error::UnknownImport { line: 1, .. }), "{e:?}");
    shaders
        .add_module(
            "lights.wgsl",
            "#define_import_path my::lights\n#import candela::diffuse::lambert\nfn one() -> f32 { return 1.0; }\n",
        )
        .unwrap();
    shaders
        .compose("uses.wgsl", &format!("#import my::lights\n{ENTRY}"), &[])
        .unwrap();
}

#[test]
fn candelas_own_modules_import_only_candela_modules() {
    // Registration would not notice an unused import, so check each module's imports here.
    let mut shaders = Shaders::new().unwrap();
    for module in MODULES {
        let imports: Vec<&str> = module
            .source
            .lines()
            .filter(|l| l.trim_start().starts_with("#import"))
            .collect();
        for line in imports {
            shaders
                .compose(module.file_name, &format!("{line}\n{ENTRY}"), &[])
                .unwrap_or_else(|e| panic!("{}: {e}", module.import_path));
        }
    }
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

const LIT: &str = "#import candela::phong::shade\n#import candela::material::{Material, Light}\n\
    @group(0) @binding(0) var<uniform> material: Material;\n\
    @group(0) @binding(1) var<uniform> light: Light;\n\
    @fragment fn fs(@location(0) p: vec3<f32>, @location(1) n: vec3<f32>) -> @location(0) vec4<f32> {\n\
        return vec4<f32>(shade(material, light, n, p, vec3<f32>(0.0, 0.0, 3.0)), 1.0);\n}\n";

#[test]
fn composed_wgsl_reparses_and_validates_in_both_forms() {
    let mut shaders = Shaders::new().unwrap();
    let composed = shaders.compose("lit.wgsl", LIT, &[]).unwrap();
    // The text form stands on its own: any wgpu version, or a browser, can take it.
    for text in [&composed.wgsl, &composed.wgsl_decorated] {
        let module = naga::front::wgsl::parse_str(text).unwrap();
        candela::validate("reparsed.wgsl", module).unwrap();
    }
    assert!(composed.module.entry_points.iter().any(|e| e.name == "fs"));
    // The readable form names items as the modules do; the module keeps naga_oil's names.
    assert!(!composed.wgsl.contains("naga_oil"), "{}", composed.wgsl);
    for item in [
        "fn shade(",
        "fn direct_light(",
        "struct Material {",
        "struct Light {",
    ] {
        assert!(composed.wgsl.contains(item), "{item} in {}", composed.wgsl);
    }
    assert!(composed.wgsl_decorated.contains("fn shadeX_naga_oil_mod_X"));
    assert_eq!(candela::undecorate(&composed.wgsl_decorated), composed.wgsl);
    let shade = naga_oil::compose::Composer::decorated_name(Some("candela::phong"), "shade");
    assert!(
        composed
            .module
            .functions
            .iter()
            .any(|(_, f)| f.name.as_deref() == Some(shade.as_str()))
    );
}

#[test]
fn clashing_names_read_as_module_paths_and_stay_valid() {
    let mut shaders = Shaders::new().unwrap();
    // A module of the user's with a `lambert` of its own, and a local called `direct_light`.
    shaders
        .add_module(
            "lights.wgsl",
            "#define_import_path my::lights\n\
             fn lambert(n: vec3<f32>, l: vec3<f32>) -> f32 { return abs(dot(n, l)); }\n",
        )
        .unwrap();
    let source = "#import candela::diffuse\n#import candela::phong::shade\n#import my::lights\n\
        #import candela::material::{Material, Light}\n\
        @group(0) @binding(0) var<uniform> material: Material;\n\
        @group(0) @binding(1) var<uniform> light: Light;\n\
        @fragment fn fs(@location(0) n: vec3<f32>) -> @location(0) vec4<f32> {\n\
            let direct_light = diffuse::lambert(n, n) + lights::lambert(n, n);\n\
            return vec4<f32>(direct_light * shade(material, light, n, n, n), 1.0);\n}\n";
    let composed = shaders.compose("clash.wgsl", source, &[]).unwrap();
    let wgsl = &composed.wgsl;
    assert!(wgsl.contains("fn candela_diffuse_lambert("), "{wgsl}");
    assert!(wgsl.contains("fn my_lights_lambert("), "{wgsl}");
    assert!(wgsl.contains("fn candela_phong_direct_light("), "{wgsl}");
    assert!(wgsl.contains("let direct_light"), "{wgsl}");
    assert!(
        !wgsl.contains("fn lambert(") && !wgsl.contains("fn direct_light("),
        "{wgsl}"
    );
    // Unclashed names stay plain.
    assert!(wgsl.contains("fn shade("), "{wgsl}");
    let module = naga::front::wgsl::parse_str(wgsl).unwrap();
    candela::validate("clash.wgsl", module).unwrap();
}

#[test]
fn an_override_of_a_virtual_function_reads_and_validates() {
    let mut shaders = Shaders::new().unwrap();
    shaders
        .add_module(
            "base.wgsl",
            "#define_import_path my::base\n\
             virtual fn tint() -> f32 { return 1.0; }\n\
             fn brightness() -> f32 { return tint() * 2.0; }\n",
        )
        .unwrap();
    let composed = shaders
        .compose(
            "override.wgsl",
            "#import my::base\n\
             override fn base::tint() -> f32 { return 0.5; }\n\
             @compute @workgroup_size(1) fn main() { let b = base::brightness(); }\n",
            &[],
        )
        .unwrap();
    assert!(
        composed.wgsl_decorated.contains("X_naga_oil_vrt_X"),
        "{}",
        composed.wgsl_decorated
    );
    let wgsl = &composed.wgsl;
    assert!(!wgsl.contains("naga_oil"), "{wgsl}");
    assert!(wgsl.contains("fn brightness("), "{wgsl}");
    // The virtual function and its override share the plain name `tint`, so both take the path.
    assert!(
        wgsl.contains("fn my_base_tint() -> f32 {\n    return 1f;"),
        "{wgsl}"
    );
    assert!(
        wgsl.contains("fn my_base_tint_override() -> f32 {\n    return 0.5f;"),
        "{wgsl}"
    );
    assert!(wgsl.contains("= my_base_tint_override();"), "{wgsl}");
    let module = naga::front::wgsl::parse_str(wgsl).unwrap();
    candela::validate("override.wgsl", module).unwrap();
}

#[test]
fn the_readable_form_means_the_same_as_the_decorated_one() {
    // A renaming that turned a call into a built-in's, or one function into another, would change
    // the IR each entry point reaches; the counts and the math built-ins would differ.
    use candela::pipelines::PipelineShaders;
    use candela::variant::{Pipeline, Variant};
    let mut shaders = PipelineShaders::new().unwrap();
    for pipeline in Pipeline::ALL {
        let composed = shaders.get(pipeline, Variant::COMPLETE).unwrap();
        let reparse = |text: &str| {
            candela::validate("x.wgsl", naga::front::wgsl::parse_str(text).unwrap()).unwrap()
        };
        let readable = reparse(&composed.wgsl);
        let decorated = reparse(&composed.wgsl_decorated);
        assert_eq!(
            readable.module.functions.len(),
            decorated.module.functions.len()
        );
        for entry in ["vs_main", "fs_main"] {
            let a = candela::cost::entry_point(&readable, entry).unwrap();
            let b = candela::cost::entry_point(&decorated, entry).unwrap();
            assert_eq!(
                (a.expressions, a.statements, &a.math, a.functions.len()),
                (b.expressions, b.statements, &b.math, b.functions.len()),
                "{pipeline:?} {entry}"
            );
        }
    }
}
