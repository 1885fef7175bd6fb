//! The composed, compacted WGSL of the light pipeline (`wgsl/pipelines/lights.wgsl`) for every
//! light layout `candela variants` lists, under insta, in its readable form: the specialised list
//! for no lights, one directional light, two point lights (with and without specular), one
//! spotlight, one of each, four point lights and two spotlights; the dynamic list in a storage
//! and a uniform buffer; one of each and the storage list on the full-range path; four point
//! lights and the storage list shaded physically. A change to a light module shows up as a diff
//! of these files. (Its own
//! test binary: insta's failure bookkeeping is process-wide.)

use std::collections::BTreeSet;

use candela::pipelines::PipelineShaders;
use candela::variant::Variant;

const SNAPSHOTS: &str = "snapshots/lights";

#[test]
fn light_pipeline_variants() {
    let variants = Variant::light_variants();
    let names: Vec<String> = variants
        .iter()
        .map(|v| v.canonical_lights().light_name())
        .collect();
    assert_eq!(names.len(), 14, "{names:#?}");
    for expected in [
        "lights.none.ambient+diffuse+phong.cofactor",
        "lights.2_point.ambient+diffuse+phong.cofactor",
        "lights.2_point.ambient+diffuse.cofactor",
        "lights.1_directional+1_point+1_spot.ambient+diffuse+phong.cofactor",
        "light_list.storage.ambient+diffuse+phong.cofactor",
        "light_list.uniform_512.ambient+diffuse+phong.cofactor",
        "light_list.storage.ambient+diffuse+phong.cofactor.full_range",
        "lights.4_point.ambient+burley+cook_torrance.cofactor",
        "light_list.storage.ambient+burley+cook_torrance.cofactor",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "{expected} not in {names:#?}"
        );
    }
    let mut shaders = PipelineShaders::new().unwrap();
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(SNAPSHOTS);
    settings.set_prepend_module_to_snapshot(false);
    settings.set_omit_expression(true);
    settings.bind(|| {
        for (variant, name) in variants.iter().zip(&names) {
            let composed = shaders.lights(*variant).unwrap();
            let module = naga::front::wgsl::parse_str(&composed.wgsl)
                .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&composed.wgsl)));
            candela::validate(name, module).unwrap_or_else(|e| panic!("{name}: {e}"));
            let defs: Vec<String> = variant
                .canonical_lights()
                .light_pipeline_defs()
                .into_iter()
                .map(|(d, value)| match value {
                    candela::ShaderDefValue::Bool(true) => d,
                    other => format!("{d}={other:?}"),
                })
                .collect();
            let text = format!("// defs: {}\n{}", defs.join(" "), composed.wgsl);
            insta::assert_snapshot!(name.as_str(), text);
        }
    });
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(SNAPSHOTS);
    let on_disk: BTreeSet<String> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let expected: BTreeSet<String> = names.iter().map(|n| format!("{n}.snap")).collect();
    assert_eq!(
        on_disk,
        expected,
        "stale or unexpected files in {}",
        folder.display()
    );
}
