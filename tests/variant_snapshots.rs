//! The composed, compacted WGSL of a representative set of pipeline variants under insta, in its
//! readable form: what the scenes run is checked in, and a change to a shared module rewrites a
//! dozen reviewable files rather than every variant. The set is each pipeline's complete model,
//! each shader def on its own against the complete model, and the smallest variant; a def that no
//! variant sets (an accuracy option such as `CANDELA_ACCURATE_TRIG`) is added by hand to the
//! complete model of the first pipeline it changes. Every variant is still composed, validated and
//! checked in its IR by `tests/variant.rs`. (Its own test binary: insta's failure bookkeeping is
//! process-wide.)

use std::collections::BTreeSet;

use candela::pipelines::PipelineShaders;
use candela::variant::{Pipeline, Variant};
use candela::{Composed, ShaderDefValue, Shaders};

const SNAPSHOTS: &str = "snapshots/variants";

/// The representative set, in a stable order, without repeats.
fn representative() -> Vec<(Pipeline, Variant)> {
    let mut set: Vec<(Pipeline, Variant)> = Vec::new();
    let mut add = |p: Pipeline, v: Variant| {
        let v = v.canonical(p);
        if !set.contains(&(p, v)) {
            set.push((p, v));
        }
    };
    for p in Pipeline::ALL {
        add(p, Variant::COMPLETE);
    }
    let still = Variant {
        animated: false,
        ..Variant::COMPLETE
    };
    add(Pipeline::Surface, still);
    // Each def on its own: the variant with the fewest defs that include it, the first pipeline
    // in `Pipeline::ALL` order winning a tie (so `lit` unless the def is a pipeline's own).
    let all: Vec<(Pipeline, Variant)> = Pipeline::ALL
        .iter()
        .flat_map(|&p| Variant::all(p).into_iter().map(move |v| (p, v)))
        .collect();
    let names = |p: Pipeline, v: Variant| -> Vec<String> {
        v.defs(p).into_iter().map(|(name, _)| name).collect()
    };
    for def in candela::defs::ALL {
        let Some((p, v)) = all
            .iter()
            .filter(|(p, v)| names(*p, *v).iter().any(|d| d == def))
            .min_by_key(|(p, v)| names(*p, *v).len())
        else {
            // An option no variant sets: see `options`.
            continue;
        };
        // Besides the def, only what the pipeline's complete model sets (`CANDELA_SURFACE` under
        // `CANDELA_STATIC_SURFACE`).
        let complete = names(*p, Variant::COMPLETE);
        assert!(
            names(*p, *v)
                .iter()
                .all(|d| d == def || complete.contains(d)),
            "{def} is not on its own in {}",
            v.name(*p)
        );
        add(*p, *v);
    }
    let unlit = Variant {
        ambient: false,
        diffuse: false,
        specular: None,
        ..Variant::COMPLETE
    };
    add(Pipeline::Lit, unlit);
    set
}

/// The shader of `pipeline`'s complete model with `extra` defs on top, composed and compacted as
/// `PipelineShaders` does.
fn complete_with(pipeline: Pipeline, extra: &[&str]) -> Composed {
    let (file, source) = candela::pipelines::source(pipeline);
    let mut defs = Variant::COMPLETE.defs(pipeline);
    defs.extend(
        extra
            .iter()
            .map(|d| (d.to_string(), ShaderDefValue::Bool(true))),
    );
    let composed = Shaders::new()
        .unwrap()
        .compose(file, source, &defs)
        .unwrap();
    candela::compact(file, composed).unwrap()
}

/// Each def that no variant sets, on the complete model of the first pipeline (in
/// `Pipeline::ALL` order) whose shader it changes; a def that changes none is a mistake.
fn options() -> Vec<(Pipeline, &'static str)> {
    let set_by_variants: BTreeSet<String> = Pipeline::ALL
        .iter()
        .flat_map(|&p| Variant::all(p).into_iter().flat_map(move |v| v.defs(p)))
        .map(|(d, _)| d)
        .collect();
    candela::defs::ALL
        .iter()
        .filter(|d| !set_by_variants.contains(**d))
        .map(|&def| {
            let pipeline = Pipeline::ALL
                .into_iter()
                .find(|&p| complete_with(p, &[def]).wgsl != complete_with(p, &[]).wgsl)
                .unwrap_or_else(|| panic!("{def} changes no pipeline's shader"));
            (pipeline, def)
        })
        .collect()
}

/// `surface.ambient+...animated.accurate_trig` for `CANDELA_ACCURATE_TRIG` on the surface.
fn option_name(pipeline: Pipeline, def: &str) -> String {
    let short = def.trim_start_matches("CANDELA_").to_lowercase();
    format!("{}.{short}", Variant::COMPLETE.name(pipeline))
}

#[test]
fn representative_variants() {
    let set = representative();
    let names: Vec<String> = set.iter().map(|(p, v)| v.name(*p)).collect();
    // The set as the README describes it: 5 complete models, 9 defs that only `lit` needs to
    // show (view space, surface and static surface are pipelines' complete models), `lit.unlit`.
    assert_eq!(set.len(), 15, "{names:#?}");
    for expected in [
        "lamp",
        "lit.ambient+diffuse+phong.per_fragment.cofactor",
        "lit_view.ambient+diffuse+phong.per_fragment.cofactor",
        "surface.ambient+diffuse+phong.per_fragment.cofactor.animated",
        "surface.ambient+diffuse+phong.per_fragment.cofactor.static",
        "lit.diffuse+phong.per_fragment.cofactor",
        "lit.ambient+diffuse+blinn.per_fragment.cofactor",
        "lit.ambient+diffuse+phong.per_vertex.cofactor",
        "lit.ambient+diffuse+phong.per_fragment.cpu_matrix",
        "lit.ambient+diffuse+phong.per_fragment.cofactor.full_range",
        "lit.unlit",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "{expected} not in {names:#?}"
        );
    }

    // One option today: accurate sine and cosine, which only the surface computes.
    let options = options();
    assert_eq!(
        options,
        [(Pipeline::Surface, candela::defs::ACCURATE_TRIG)],
        "{options:?}"
    );

    let mut shaders = PipelineShaders::new().unwrap();
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(SNAPSHOTS);
    settings.set_prepend_module_to_snapshot(false);
    settings.set_omit_expression(true);
    settings.bind(|| {
        for (pipeline, variant) in &set {
            let composed = shaders.get(*pipeline, *variant).unwrap();
            let name = variant.name(*pipeline);
            // What is checked in must be what a user can paste: valid WGSL on its own.
            let module = naga::front::wgsl::parse_str(&composed.wgsl)
                .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&composed.wgsl)));
            candela::validate(&name, module).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(!composed.wgsl.contains("naga_oil"), "{name}");
            let defs: Vec<String> = variant
                .defs(*pipeline)
                .into_iter()
                .map(|(d, _)| d)
                .collect();
            let text = format!("// defs: {}\n{}", defs.join(" "), composed.wgsl);
            insta::assert_snapshot!(name, text);
        }
        for &(pipeline, def) in &options {
            let composed = complete_with(pipeline, &[def]);
            let name = option_name(pipeline, def);
            let module = naga::front::wgsl::parse_str(&composed.wgsl)
                .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&composed.wgsl)));
            candela::validate(&name, module).unwrap_or_else(|e| panic!("{name}: {e}"));
            let mut defs: Vec<String> = Variant::COMPLETE
                .defs(pipeline)
                .into_iter()
                .map(|(d, _)| d)
                .collect();
            defs.push(def.to_string());
            let text = format!("// defs: {}\n{}", defs.join(" "), composed.wgsl);
            insta::assert_snapshot!(name, text);
        }
    });

    // No file is left from a variant that is no longer in the set.
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(SNAPSHOTS);
    let on_disk: BTreeSet<String> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let expected: BTreeSet<String> = names
        .iter()
        .cloned()
        .chain(options.iter().map(|&(p, d)| option_name(p, d)))
        .map(|n| format!("{n}.snap"))
        .collect();
    assert_eq!(
        on_disk,
        expected,
        "stale or unexpected files in {}",
        folder.display()
    );
}
