//! The composed, compacted WGSL of every pipeline variant, made readable, under insta: what each
//! scene runs is checked in and every change to it is reviewed. (Its own test binary: insta's
//! failure bookkeeping is process-wide.)

use candela::pipelines::PipelineShaders;
use candela::variant::{Pipeline, Variant};

#[test]
fn every_variant() {
    let mut shaders = PipelineShaders::new().unwrap();
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("snapshots/variants");
    settings.set_prepend_module_to_snapshot(false);
    settings.set_omit_expression(true);
    settings.bind(|| {
        for pipeline in Pipeline::ALL {
            for variant in Variant::all(pipeline) {
                let composed = shaders.get(pipeline, variant).unwrap();
                let defs: Vec<String> =
                    variant.defs(pipeline).into_iter().map(|(d, _)| d).collect();
                let text = format!(
                    "// defs: {}\n{}",
                    defs.join(" "),
                    candela::readable(&composed.wgsl)
                );
                insta::assert_snapshot!(variant.name(pipeline), text);
            }
        }
    });
}
