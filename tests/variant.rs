//! Specialised pipeline shaders (`src/variant.rs`, `wgsl/pipelines/`): every variant composes,
//! validates (and builds a render pipeline: `render/tests/render.rs`); naga's IR shows that dropped terms are gone; the
//! variants' colours and normals on the GPU agree with the f64 twin; the uber-shader gives the
//! same colours as the specialised variants; light counts whose uniform passes WebGPU's default
//! 64 KiB binding are refused when composed.

mod common;

use candela::cost::{self, Cost};
use candela::gpu::{ArgType, Call};
use candela::layout::{self, MAX_UNIFORM_BINDING_SIZE};
use candela::lights::{Falloff, Intensities, LightCounts, LightKind, LightSource, SceneLights};
use candela::pipelines::PipelineShaders;
use candela::variant::{
    LightLayout, ListBuffer, Lobe, NormalTransform, NumericRange, Pipeline, SceneData, Shading,
    Variant,
};
use candela::{Error, Light, Material, ShaderDefValue, Shaders, defs, reference};
use glam::{DMat3, DVec3, Mat3, Mat4, Vec3};
use rand::{Rng, SeedableRng};

fn costs(shaders: &mut PipelineShaders, pipeline: Pipeline, v: Variant) -> (Cost, Cost) {
    let composed = shaders.get(pipeline, v).unwrap();
    (
        cost::entry_point(&composed, "vs_main").unwrap(),
        cost::entry_point(&composed, "fs_main").unwrap(),
    )
}

fn all_variants() -> Vec<(Pipeline, Variant)> {
    Pipeline::ALL
        .iter()
        .flat_map(|&p| Variant::all(p).into_iter().map(move |v| (p, v)))
        .collect()
}

#[test]
fn the_enumeration_is_complete_and_canonical() {
    let all = all_variants();
    // Lit and view space: 10 lighting combinations with direct light x 2 shading rates x 4 normal
    // transforms x 2 numeric paths, plus ambient-only and unlit (which normalize nothing, so
    // have one path); the surface twice that (animated or not); one lamp.
    assert_eq!(Variant::all(Pipeline::Lit).len(), 10 * 2 * 4 * 2 + 2);
    assert_eq!(Variant::all(Pipeline::LitViewSpace).len(), 162);
    assert_eq!(Variant::all(Pipeline::Surface).len(), 324);
    assert_eq!(Variant::all(Pipeline::Lamp).len(), 1);
    let mut names: Vec<String> = all.iter().map(|(p, v)| v.name(*p)).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), all.len(), "variant names are unique");
    for (p, v) in &all {
        assert_eq!(v.canonical(*p), *v);
    }
}

#[test]
fn every_variants_readable_wgsl_stands_on_its_own() {
    let mut shaders = PipelineShaders::new().unwrap();
    for (pipeline, variant) in all_variants() {
        let name = variant.name(pipeline);
        let composed = shaders.get(pipeline, variant).unwrap();
        let module = naga::front::wgsl::parse_str(&composed.wgsl)
            .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&composed.wgsl)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::default(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {e:?}"));
        assert!(!composed.wgsl.contains("naga_oil"), "{name}");
    }
}

#[test]
fn the_complete_variant_is_the_shader_without_defs() {
    let mut shaders = PipelineShaders::new().unwrap();
    let complete = shaders.get(Pipeline::Lit, Variant::COMPLETE).unwrap();
    let plain = candela::Shaders::new()
        .unwrap()
        .compose("lit.wgsl", candela::pipelines::LIT, &[])
        .unwrap();
    let plain = candela::compact("lit.wgsl", plain).unwrap();
    assert_eq!(complete.wgsl, plain.wgsl);
}

#[test]
fn dropped_terms_leave_no_trace_in_the_ir() {
    let mut shaders = PipelineShaders::new().unwrap();
    for (pipeline, v) in all_variants().into_iter().filter(|(p, _)| p.is_lit()) {
        let name = v.name(pipeline);
        let (vs, fs) = costs(&mut shaders, pipeline, v);
        let both = [&vs, &fs];
        if v.specular.is_none() {
            for c in both {
                assert_eq!(c.math_count("Pow"), 0, "{name}: pow without specular");
                assert_eq!(
                    c.math_count("Reflect"),
                    0,
                    "{name}: reflect without specular"
                );
                assert!(!c.reaches("specular_power"), "{name}");
                assert_eq!(
                    c.reads("Material", "specular") + c.reads("Light", "specular"),
                    0,
                    "{name}"
                );
            }
        } else {
            let c = if v.shading == Shading::PerVertex {
                &vs
            } else {
                &fs
            };
            assert_eq!(c.math_count("Pow"), 1, "{name}");
            let blinn = v.specular == Some(Lobe::BlinnPhong);
            assert_eq!(c.reaches("::blinn_phong"), blinn, "{name}");
            assert_eq!(c.reaches("::specular::phong"), !blinn, "{name}");
            assert_eq!(c.math_count("Reflect"), usize::from(!blinn), "{name}");
        }
        if !v.diffuse {
            for c in both {
                assert_eq!(
                    c.reads("Material", "diffuse") + c.reads("Light", "diffuse"),
                    0,
                    "{name}: N.L term without diffuse"
                );
            }
        }
        if !v.ambient {
            for c in both {
                assert_eq!(
                    c.reads("Material", "ambient") + c.reads("Light", "ambient"),
                    0,
                    "{name}"
                );
            }
        }
        if !v.has_direct_light() {
            for c in both {
                assert!(
                    !c.reaches("lambert") && c.reads("Light", "position") == 0,
                    "{name}: direction code without direct light"
                );
                assert!(
                    !c.reaches("ripple_normal"),
                    "{name}: a normal nothing reads"
                );
            }
        }
        // The normal transform: only the cofactor builds a matrix in the shader (three cross
        // products and a determinant); only the CPU matrix reads one.
        let cofactor = v.has_direct_light() && v.normals == NormalTransform::Cofactor;
        assert_eq!(vs.reaches("normal_matrix"), cofactor, "{name}");
        assert_eq!(
            vs.math_count("Cross"),
            if cofactor { 3 } else { 0 },
            "{name}"
        );
        let uniform = v.has_direct_light() && v.normals == NormalTransform::CpuMatrix;
        assert_eq!(vs.reads("Model", "normal_matrix") > 0, uniform, "{name}");
        assert_eq!(fs.math_count("Cross"), 0, "{name}");
        // Where the lighting happens.
        if v.shading == Shading::PerVertex {
            assert!(
                !fs.reaches("shade") && fs.math_total() == 0,
                "{name}: lighting in the fragment stage: {:?}",
                fs.math
            );
            assert!(vs.reaches("shade"), "{name}");
        } else {
            assert!(fs.reaches("shade") && !vs.reaches("shade"), "{name}");
        }
        if pipeline == Pipeline::Surface {
            assert_eq!(
                vs.reads("Wave", "phase") > 0,
                v.animated,
                "{name}: phase uniform"
            );
            // The point and the normal from one polar form where a term reads the normal; the
            // point alone where none does.
            assert_eq!(vs.reaches("ripple_surface"), v.has_direct_light(), "{name}");
            assert_eq!(vs.reaches("ripple"), !v.has_direct_light(), "{name}");
        }
    }
}

#[test]
fn dropping_terms_costs_less() {
    let mut shaders = PipelineShaders::new().unwrap();
    let (_, complete) = costs(&mut shaders, Pipeline::Lit, Variant::COMPLETE);
    let no_specular = Variant {
        specular: None,
        ..Variant::COMPLETE
    };
    let (_, fs) = costs(&mut shaders, Pipeline::Lit, no_specular);
    assert!(fs.expressions < complete.expressions && fs.math_total() < complete.math_total());
    let (vs_rigid, _) = costs(
        &mut shaders,
        Pipeline::Lit,
        Variant {
            normals: NormalTransform::Rigid,
            ..Variant::COMPLETE
        },
    );
    let (vs_cofactor, _) = costs(&mut shaders, Pipeline::Lit, Variant::COMPLETE);
    assert!(vs_rigid.expressions < vs_cofactor.expressions);
}

#[test]
fn each_variant_is_composed_once() {
    let mut shaders = PipelineShaders::new().unwrap();
    let a = shaders.get(Pipeline::Lit, Variant::COMPLETE).unwrap();
    let b = shaders.get(Pipeline::Lit, Variant::COMPLETE).unwrap();
    assert!(std::sync::Arc::ptr_eq(&a, &b));
    // Without direct light the normal transform and shading rate cannot matter: one variant.
    let ambient_only = Variant {
        diffuse: false,
        specular: None,
        ..Variant::COMPLETE
    };
    shaders.get(Pipeline::Lit, ambient_only).unwrap();
    shaders
        .get(
            Pipeline::Lit,
            Variant {
                normals: NormalTransform::Rigid,
                shading: Shading::PerVertex,
                ..ambient_only
            },
        )
        .unwrap();
    // The lamp ignores everything.
    shaders.get(Pipeline::Lamp, Variant::COMPLETE).unwrap();
    shaders.get(Pipeline::Lamp, ambient_only).unwrap();
    assert_eq!(shaders.composed(), 3);
}

fn material(specular: [f32; 3]) -> Material {
    Material::new(
        Vec3::splat(0.2),
        Vec3::splat(0.5),
        Vec3::from(specular),
        32.0,
    )
}

fn light(specular: [f32; 3]) -> Light {
    Light::new(
        Vec3::new(1.2, 1.0, 2.0),
        Vec3::splat(0.2),
        Vec3::splat(0.5),
        Vec3::from(specular),
    )
}

#[test]
fn the_variant_follows_the_scene_data() {
    let rotation = Mat4::from_rotation_y(0.7) * Mat4::from_scale(Vec3::splat(2.0));
    let stretch = Mat4::from_scale(Vec3::new(1.0, 3.0, 1.0));
    let moved = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
    let shiny = [material([0.5; 3])];
    let matte = [material([0.0; 3])];
    let white = [light([1.0; 3])];
    let data = |materials: &'static [Material], models: &'static [Mat4], animated| SceneData {
        materials,
        lights: Box::leak(Box::new(white)),
        models,
        animated,
        ..SceneData::default()
    };
    let shiny: &'static [Material] = Box::leak(Box::new(shiny));
    let matte: &'static [Material] = Box::leak(Box::new(matte));
    let v = Variant::for_scene(
        Variant::COMPLETE,
        &data(shiny, Box::leak(Box::new([moved])), false),
    );
    assert_eq!(
        (v.specular, v.normals, v.animated),
        (Some(Lobe::Phong), NormalTransform::None, false)
    );
    let v = Variant::for_scene(
        Variant::COMPLETE,
        &data(matte, Box::leak(Box::new([rotation, moved])), true),
    );
    assert_eq!(
        (v.specular, v.normals, v.animated),
        (None, NormalTransform::Rigid, true)
    );
    // A general matrix: the CPU-computed normal matrix, whatever the base composes without data.
    for base in [
        Variant::COMPLETE,
        Variant {
            normals: NormalTransform::Rigid,
            ..Variant::COMPLETE
        },
    ] {
        let v = Variant::for_scene(
            base,
            &data(shiny, Box::leak(Box::new([rotation, stretch])), false),
        );
        assert_eq!(v.normals, NormalTransform::CpuMatrix);
    }
    // A light without specular also needs none; ambient and diffuse stay.
    let dark = SceneData {
        materials: shiny,
        lights: Box::leak(Box::new([light([0.0; 3])])),
        models: &[],
        animated: false,
        ..SceneData::default()
    };
    let v = Variant::for_scene(Variant::COMPLETE, &dark);
    assert_eq!((v.ambient, v.diffuse, v.specular), (true, true, None));
    // The hand-set base wins where it drops more.
    let v = Variant::for_scene(
        Variant {
            ambient: false,
            ..Variant::COMPLETE
        },
        &dark,
    );
    assert!(!v.ambient);
}

#[test]
fn a_physically_based_variant_follows_its_materials_and_sources() {
    let sun = |ambient: f32, radiance: f32| {
        LightSource::directional(
            Vec3::new(0.0, -1.0, 0.0),
            Intensities {
                ambient: Vec3::splat(ambient),
                diffuse: Vec3::splat(radiance),
                specular: Vec3::ONE,
            },
        )
        .expect("a valid light")
    };
    let lit = SceneLights::new(Vec3::ZERO, vec![sun(0.1, 3.0)]).expect("valid lights");
    let unlit = SceneLights::new(Vec3::ZERO, vec![sun(0.1, 0.0)]).expect("valid lights");
    let dark = SceneLights::new(Vec3::ZERO, vec![sun(0.0, 3.0)]).expect("valid lights");
    let material = |base: f32, metallic, roughness| {
        layout::PbrMaterial::new(Vec3::splat(base), metallic, roughness)
    };
    let pbr = Variant {
        pbr: true,
        multiscatter: true,
        ..Variant::COMPLETE
    };
    let derive = |base: Variant, materials: &[layout::PbrMaterial], sources: &SceneLights| {
        let v = Variant::for_scene(
            base,
            &SceneData {
                pbr_materials: materials,
                scene_lights: Some(sources),
                ..SceneData::default()
            },
        );
        (v.ambient, v.diffuse, v.specular.is_some(), v.multiscatter)
    };
    // A rough metal: no diffuse colour, the compensated lobe.
    let rough_metal = [material(0.9, 1.0, 0.8)];
    assert_eq!(derive(pbr, &rough_metal, &lit), (true, false, true, true));
    // Smooth dielectrics lose next to nothing and f0 = 0.04 scales that: no compensation.
    let smooth_plastic = [material(0.5, 0.0, 0.05)];
    assert_eq!(
        derive(pbr, &smooth_plastic, &lit),
        (true, true, true, false)
    );
    assert!(!candela::variant::compensation_matters(&smooth_plastic[0]));
    // One rough metal among them brings it back for the whole pipeline.
    let both = [smooth_plastic[0], rough_metal[0]];
    assert_eq!(derive(pbr, &both, &lit), (true, true, true, true));
    // No radiance: neither lobe, only the ambient term; no ambient light: no ambient term.
    assert_eq!(derive(pbr, &both, &unlit), (true, false, false, false));
    assert_eq!(derive(pbr, &both, &dark), (false, true, true, true));
    // A black base colour takes no ambient or diffuse light, but still reflects.
    let black = [material(0.0, 0.0, 0.5)];
    assert_eq!(derive(pbr, &black, &lit), (false, false, true, true));
    // The base decides what the data may keep: without compensation asked, none.
    let single = Variant {
        multiscatter: false,
        ..pbr
    };
    assert_eq!(
        derive(single, &rough_metal, &lit),
        (true, false, true, false)
    );
    // The compensation is in the variant's defs and its name.
    let v = Variant::for_scene(
        pbr,
        &SceneData {
            pbr_materials: &rough_metal,
            scene_lights: Some(&lit),
            ..SceneData::default()
        },
    );
    let names: Vec<String> = v.light_defs().into_iter().map(|(n, _)| n).collect();
    assert!(names.contains(&defs::MULTISCATTER.to_string()), "{names:?}");
    assert!(names.contains(&defs::NO_DIFFUSE.to_string()), "{names:?}");
    assert!(
        v.light_name()
            .contains("ambient+cook_torrance+multiscatter"),
        "{}",
        v.light_name()
    );
    // A Phong variant never compensates, whatever it says.
    let phong = Variant {
        multiscatter: true,
        ..Variant::COMPLETE
    };
    assert!(!phong.pbr_terms().multiscatter);
    assert!(
        !phong
            .light_defs()
            .iter()
            .any(|(n, _)| n == defs::MULTISCATTER)
    );
}

#[test]
fn the_numeric_path_follows_the_scene() {
    let shiny: &'static [Material] = Box::leak(Box::new([material([0.5; 3])]));
    let near: &'static [Light] = Box::leak(Box::new([light([1.0; 3])]));
    let far: &'static [Light] = Box::leak(Box::new([Light::new(
        Vec3::new(0.0, 2e18, 0.0),
        Vec3::ONE,
        Vec3::ONE,
        Vec3::ONE,
    )]));
    let scene = |lights, models: &'static [Mat4], cameras: &'static [Vec3], extent| SceneData {
        materials: shiny,
        lights,
        models,
        animated: false,
        cameras,
        extent,
        scene_lights: None,
        pbr_materials: &[],
    };
    let range = |data: &SceneData<'_>| Variant::for_scene(Variant::COMPLETE, data).range;
    let unit: &'static [Mat4] = Box::leak(Box::new([Mat4::IDENTITY]));
    let camera: &'static [Vec3] = Box::leak(Box::new([Vec3::new(0.0, 1.0, 5.0)]));
    assert_eq!(
        range(&scene(near, unit, camera, 10.0)),
        NumericRange::Ordinary
    );
    // A light, a camera or geometry at 2^60 or beyond, or a scale outside 2^-20..2^20.
    assert_eq!(range(&scene(far, unit, camera, 10.0)), NumericRange::Full);
    let distant: &'static [Vec3] = Box::leak(Box::new([Vec3::new(-3e18, 0.0, 0.0)]));
    assert_eq!(range(&scene(near, unit, distant, 10.0)), NumericRange::Full);
    assert_eq!(
        range(&scene(near, unit, camera, 1.2e18)),
        NumericRange::Full
    );
    for (scale, expected) in [
        (1e-5, NumericRange::Ordinary),
        (1e5, NumericRange::Ordinary),
        (1e-7, NumericRange::Full),
        (1e7, NumericRange::Full),
    ] {
        let m: &'static [Mat4] = Box::leak(Box::new([
            Mat4::from_rotation_z(0.3) * Mat4::from_scale(Vec3::new(1.0, scale, 1.0))
        ]));
        assert_eq!(range(&scene(near, m, camera, 10.0)), expected, "{scale}");
    }
    // A point or spot light source of candela::lights counts like a light; a directional one
    // has no position.
    let far_source = |position| {
        let light = LightSource::point(
            position,
            Falloff::NONE,
            Intensities::new(Vec3::ONE, Vec3::ONE, Vec3::ONE),
        )
        .unwrap();
        let sun = LightSource::directional(
            Vec3::splat(-1e30),
            Intensities::new(Vec3::ONE, Vec3::ONE, Vec3::ONE),
        )
        .unwrap();
        SceneLights::new(Vec3::ZERO, vec![sun, light]).unwrap()
    };
    for (position, expected) in [
        (Vec3::new(0.0, 3.0, 0.0), NumericRange::Ordinary),
        (Vec3::new(0.0, 2e18, 0.0), NumericRange::Full),
    ] {
        let sources = far_source(position);
        let data = SceneData {
            scene_lights: Some(&sources),
            ..scene(near, unit, camera, 10.0)
        };
        assert_eq!(range(&data), expected, "{position}");
    }
    // Asked for, it stays.
    let base = Variant {
        range: NumericRange::Full,
        ..Variant::COMPLETE
    };
    assert_eq!(
        Variant::for_scene(base, &scene(near, unit, camera, 10.0)).range,
        NumericRange::Full
    );
    // The full path's def, and the scaling it brings into the IR.
    let mut shaders = PipelineShaders::new().unwrap();
    let full = shaders.get(Pipeline::Lit, base).unwrap();
    let ordinary = shaders.get(Pipeline::Lit, Variant::COMPLETE).unwrap();
    assert!(
        base.defs(Pipeline::Lit)
            .iter()
            .any(|(d, _)| d == defs::FULL_RANGE)
    );
    assert!(full.wgsl.contains("bitcast") && !ordinary.wgsl.contains("bitcast"));
}

fn shade_inputs(count: usize, seed: u64) -> Vec<f32> {
    let cases = candela::verify::cases();
    let case = cases
        .iter()
        .find(|c| c.name() == "candela::phong::shade")
        .unwrap();
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    (0..count)
        .flat_map(|_| (case.sample)(&mut rng, NumericRange::Ordinary))
        .collect()
}

/// `shade`'s arguments of one element, read by its call's types.
fn shade_args(call: &Call, a: &[f32]) -> (Material, Light, Vec3, Vec3, Vec3) {
    let mut args = candela::verify::Args::new(&call.args, a);
    let read = (
        args.material(),
        args.light(),
        args.vec3(),
        args.vec3(),
        args.vec3(),
    );
    args.finish().unwrap();
    read
}

#[test]
fn each_term_combination_matches_the_twin_and_the_uber_shader() {
    let shade_call = |defs| common::call("candela::phong::shade").with_defs(defs);
    let uber_call = common::call("candela::uber::shade_uber");
    let count = 20_000;
    let inputs = shade_inputs(count, 17);
    let terms: Vec<Variant> = Variant::all(Pipeline::Lit)
        .into_iter()
        .filter(|v| v.shading == Shading::PerFragment || !v.has_direct_light())
        .filter(|v| v.normals == NormalTransform::Cofactor || !v.has_direct_light())
        .filter(|v| v.range == NumericRange::Ordinary)
        .collect();
    assert_eq!(terms.len(), 12);
    for v in terms {
        // One twin for both: shade as the variant composes it, which the uber-shader computes
        // under the variant's flags.
        let f = v.uber_flags();
        // Only the term defs: the pipeline defs are not tested by the modules.
        let defs = v
            .defs(Pipeline::Lit)
            .into_iter()
            .filter(|(d, _)| {
                d != defs::PER_VERTEX
                    && ![
                        defs::NORMALS_NONE,
                        defs::NORMALS_RIGID,
                        defs::NORMALS_CPU_MATRIX,
                    ]
                    .contains(&d.as_str())
            })
            .collect();
        let specialised = common::run(&shade_call(defs), &inputs);
        let floats = shade_call(Vec::new()).input_floats();
        let uber_inputs: Vec<f32> = inputs
            .chunks(floats)
            .flat_map(|c| c.iter().copied().chain([f32::from_bits(f)]))
            .collect();
        let uber = common::run(&uber_call, &uber_inputs);
        for (i, a) in inputs.chunks(floats).enumerate() {
            let (m, l, n, p, e) = shade_args(&shade_call(Vec::new()), a);
            let twin = reference::shade_with(
                v.terms(),
                m.into(),
                l.into(),
                n.as_dvec3(),
                p.as_dvec3(),
                e.as_dvec3(),
            );
            let bound =
                candela::accuracy::shade_uber(&m, &l, n, p, e, f, NumericRange::Ordinary).error();
            for c in 0..3 {
                let s = f64::from(specialised[3 * i + c]);
                let u = f64::from(uber[3 * i + c]);
                let slack = 1e-12;
                assert!(
                    (s - twin[c]).abs() <= bound[c] + slack,
                    "{}: specialised {s} vs twin {} (bound {})",
                    v.name(Pipeline::Lit),
                    twin[c],
                    bound[c]
                );
                assert!(
                    (u - twin[c]).abs() <= bound[c] + slack,
                    "{}: uber {u} vs twin {}",
                    v.name(Pipeline::Lit),
                    twin[c]
                );
                assert!(
                    (u - s).abs() <= 2.0 * bound[c] + slack,
                    "{}: uber {u} vs specialised {s}",
                    v.name(Pipeline::Lit)
                );
            }
        }
    }
}

#[test]
fn every_normal_transform_gives_the_cofactors_normals_for_the_matrices_it_is_meant_for() {
    let call = |defs: Vec<(String, candela::ShaderDefValue)>| {
        Call::new(
            "candela::normal::world_normal",
            [ArgType::Mat3x3, ArgType::Mat3x3, ArgType::Vec3],
            ArgType::Vec3,
        )
        .with_defs(defs)
    };
    let mut rng = rand::rngs::StdRng::seed_from_u64(23);
    let rotation = |rng: &mut rand::rngs::StdRng| {
        let axis = DVec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(0.1..1.0),
        )
        .normalize();
        DMat3::from_axis_angle(axis, rng.random_range(0.0..std::f64::consts::TAU))
    };
    for normals in [
        NormalTransform::None,
        NormalTransform::Rigid,
        NormalTransform::CpuMatrix,
        NormalTransform::Cofactor,
    ] {
        let defs = Variant {
            normals,
            ..Variant::COMPLETE
        }
        .defs(Pipeline::Lit)
        .into_iter()
        .filter(|(d, _)| {
            [
                defs::NORMALS_NONE,
                defs::NORMALS_RIGID,
                defs::NORMALS_CPU_MATRIX,
            ]
            .contains(&d.as_str())
        })
        .collect();
        let mut inputs = Vec::new();
        let mut cases = Vec::new();
        for _ in 0..20_000 {
            let m = match normals {
                NormalTransform::None => DMat3::IDENTITY,
                NormalTransform::Rigid => rotation(&mut rng) * rng.random_range(0.01..100.0),
                _ => {
                    rotation(&mut rng)
                        * DMat3::from_diagonal(DVec3::new(
                            rng.random_range(0.1..10.0),
                            rng.random_range(0.1..10.0),
                            -rng.random_range(0.1..10.0),
                        ))
                        * rotation(&mut rng)
                }
            };
            let m = m.as_mat3();
            let cpu_normal = candela::layout::Model::new(Mat4::from_mat3(m)).normal_matrix;
            let n = Vec3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            )
            .normalize();
            inputs.extend_from_slice(&m.to_cols_array());
            inputs.extend_from_slice(&cpu_normal.to_cols_array());
            inputs.extend_from_slice(&n.to_array());
            cases.push((m, n, cpu_normal));
        }
        let out = common::run(&call(defs), &inputs);
        let mut worst = 0.0f64;
        for (i, (m, n, cpu_normal)) in cases.iter().enumerate() {
            let got = Vec3::from_slice(&out[3 * i..3 * i + 3])
                .as_dvec3()
                .normalize();
            let exact =
                reference::transform_normal(reference::normal_matrix(m.as_dmat3()), n.as_dvec3());
            let angle = got.cross(exact).length().atan2(got.dot(exact));
            let bound = angle_bound(normals, *m, *cpu_normal, *n);
            worst = worst.max(angle / bound);
            assert!(
                angle <= bound,
                "{normals:?}: angle {angle:e} > {bound:e} for M = {m}, n = {n}"
            );
        }
        eprintln!("{normals:?}: worst angle / bound {worst:.3}");
    }
}

#[test]
fn view_space_lighting_gives_the_world_space_colours() {
    let cases = candela::verify::cases();
    let case = cases
        .iter()
        .find(|c| c.name() == "candela::scene::lit")
        .unwrap();
    let mut rng = rand::rngs::StdRng::seed_from_u64(29);
    let inputs: Vec<f32> = (0..20_000)
        .flat_map(|_| (case.sample)(&mut rng, NumericRange::Ordinary))
        .collect();
    let defs = vec![(
        defs::VIEW_SPACE.to_string(),
        candela::ShaderDefValue::Bool(true),
    )];
    let out = common::run(&case.call.clone().with_defs(defs), &inputs);
    let floats = case.call.input_floats();
    for (i, a) in inputs.chunks(floats).enumerate() {
        let mut args = candela::verify::Args::new(&case.call.args, a);
        let (m, l, camera) = (args.material(), args.light(), args.camera());
        let (world_pos, world_normal) = (args.vec3(), args.vec3());
        args.finish().unwrap();
        let bound = candela::accuracy::lit_view_space(
            &m,
            &l,
            &camera,
            world_pos,
            world_normal,
            NumericRange::Ordinary,
        );
        let world = reference::shade(
            m.into(),
            l.into(),
            world_normal.as_dvec3(),
            world_pos.as_dvec3(),
            camera.position.as_dvec3(),
        );
        for c in 0..3 {
            let got = f64::from(out[3 * i + c]);
            assert!(
                (got - world[c]).abs() <= bound.0[c].error,
                "view space {got} vs world {} (bound {})",
                world[c],
                bound.0[c].error
            );
        }
    }
}

/// The angle by which `world_normal`'s result may miss the exact normal of the f32 model matrix,
/// from WGSL's rules: each path's matrix-vector product (three 3-term dot products, γ(3) of
/// `|A| |n|` each) plus, for the CPU matrix, its entries' rounding to f32 (u each) and, for the
/// rigid path, how far an f32 rotation is from orthogonal: entries off by u |M_ij| make M n and
/// M^-T n differ by at most 2 |E|_F <= 2 sqrt(3) u of |M n|.
/// A componentwise error e turns a vector v by at most |e| / |v|.
fn angle_bound(normals: NormalTransform, m: Mat3, cpu_normal: Mat3, n: Vec3) -> f64 {
    use candela::accuracy::{BVec3, Bounded, U};
    // The rounding of each matrix entry, on top of the product's bound.
    let product = |a: Mat3, entry_error: f64| {
        let columns = [a.x_axis, a.y_axis, a.z_axis].map(|c| {
            BVec3(
                c.to_array()
                    .map(|x| Bounded::input(x).with_error(entry_error * f64::from(x.abs()))),
            )
        });
        let n = BVec3::input(n);
        BVec3(std::array::from_fn(|row| {
            let terms: [Bounded; 3] = std::array::from_fn(|j| columns[j].0[row] * n.0[j]);
            candela::accuracy::sum(&terms)
        }))
    };
    let v = match normals {
        NormalTransform::None => return 1e-12,
        NormalTransform::Rigid => product(m, 0.0),
        NormalTransform::CpuMatrix => product(cpu_normal, U),
        _ => candela::accuracy::world_normal(normals, m, cpu_normal, n, NumericRange::Ordinary),
    };
    let turn = v.error_norm() / v.value().length();
    turn + if normals == NormalTransform::Rigid {
        2.0 * 3f64.sqrt() * U
    } else {
        0.0
    } + 1e-12
}

// --- uniforms within WebGPU's default binding -----------------------------------------------

/// The light pipeline composed for `lights`: `Ok`, or the size and the counts of the uniform that
/// is too large.
fn light_pipeline(lights: LightLayout) -> Result<(), (u64, String)> {
    let variant = Variant {
        lights,
        ..Variant::COMPLETE
    };
    match PipelineShaders::new().unwrap().lights(variant) {
        Ok(_) => Ok(()),
        Err(Error::UniformTooLarge {
            size,
            limit,
            counts,
            ..
        }) => {
            assert_eq!(limit, MAX_UNIFORM_BINDING_SIZE);
            Err((size, counts))
        }
        Err(e) => panic!("{}: {e}", variant.light_name()),
    }
}

#[test]
fn specialised_counts_past_webgpus_default_uniform_binding_are_refused_when_composed() {
    let one_kind = |kind: LightKind, n: u32| LightCounts {
        directional: if kind == LightKind::Directional { n } else { 0 },
        point: if kind == LightKind::Point { n } else { 0 },
        spot: if kind == LightKind::Spot { n } else { 0 },
    };
    for (kind, each, def) in [
        (
            LightKind::Directional,
            layout::DirectionalLight::SIZE,
            defs::DIRECTIONAL_LIGHTS,
        ),
        (
            LightKind::Point,
            layout::PointLight::SIZE,
            defs::POINT_LIGHTS,
        ),
        (LightKind::Spot, layout::SpotLight::SIZE, defs::SPOT_LIGHTS),
    ] {
        // The most lights of this kind whose uniform fits, by the Rust layout.
        let fits = ((MAX_UNIFORM_BINDING_SIZE as usize - layout::LIGHTS_HEADER) / each) as u32;
        let (under, over) = (one_kind(kind, fits), one_kind(kind, fits + 1));
        assert!(layout::Lights::size(under) as u64 <= MAX_UNIFORM_BINDING_SIZE);
        assert!(layout::Lights::size(over) as u64 > MAX_UNIFORM_BINDING_SIZE);
        assert_eq!(
            light_pipeline(LightLayout::Specialised(under)),
            Ok(()),
            "{under}"
        );
        let (size, counts) = light_pipeline(LightLayout::Specialised(over)).unwrap_err();
        assert_eq!(size, layout::Lights::size(over) as u64, "{over}");
        assert_eq!(counts, format!("{def} = {}", fits + 1));
    }

    // The same through the defs by hand, with the message a user reads.
    let e = Shaders::new()
        .unwrap()
        .compose(
            "lights.wgsl",
            candela::pipelines::LIGHTS,
            &[candela::parse_def("CANDELA_POINT_LIGHTS=100000u").unwrap()],
        )
        .unwrap_err();
    let message = e.to_string();
    let counts = LightCounts {
        point: 100_000,
        ..LightCounts::ONE_EACH
    };
    for part in [
        "lights.wgsl: `candela::lights::lights`".to_string(),
        "CANDELA_POINT_LIGHTS = 100000".to_string(),
        format!("{} bytes", layout::Lights::size(counts)),
        "the 65536 of WebGPU's default maxUniformBufferBindingSize".to_string(),
        "the storage light list `candela::light_list`, which takes any number".to_string(),
    ] {
        assert!(message.contains(&part), "{part} in {message}");
    }

    // And through wesl, which names the uniform its own way.
    let root = "import candela::lights::shade_lights;
import candela::material::Material;
@group(0) @binding(0) var<uniform> material: Material;
@fragment fn fs(@location(0) p: vec3<f32>, @location(1) n: vec3<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(shade_lights(material, n, p, vec3<f32>(0.0)), 1.0);
}
";
    let others = layout::Lights::size(LightCounts {
        point: 0,
        ..LightCounts::ONE_EACH
    });
    let fits = (MAX_UNIFORM_BINDING_SIZE as usize - others) / layout::PointLight::SIZE;
    let point = |n: usize| {
        [(
            defs::POINT_LIGHTS.to_string(),
            ShaderDefValue::UInt(n as u32),
        )]
    };
    candela::wesl::compose("lights.wesl", root, &point(fits)).unwrap();
    let e = candela::wesl::compose("lights.wesl", root, &point(fits + 1)).unwrap_err();
    assert!(
        matches!(&e, Error::UniformTooLarge { uniform, .. } if uniform == "candela::lights::lights"),
        "{e:?}"
    );
}

#[test]
fn a_uniform_light_list_past_webgpus_default_binding_is_refused_when_composed() {
    let fits = ((MAX_UNIFORM_BINDING_SIZE as usize - layout::LightListHeader::SIZE)
        / layout::PackedLight::SIZE) as u32;
    let uniform = |capacity| LightLayout::Dynamic(ListBuffer::Uniform { capacity });
    assert_eq!(light_pipeline(uniform(fits)), Ok(()));
    let (size, counts) = light_pipeline(uniform(fits + 1)).unwrap_err();
    let bytes = layout::LightList::default()
        .uniform_bytes(fits + 1)
        .unwrap();
    assert_eq!(size, bytes.len() as u64);
    assert_eq!(
        counts,
        format!("{} = {}", defs::LIGHT_LIST_CAPACITY, fits + 1)
    );
    // The storage list has no such bound, and the default capacity fits.
    assert_eq!(
        light_pipeline(LightLayout::Dynamic(ListBuffer::Storage)),
        Ok(())
    );
    assert_eq!(
        light_pipeline(uniform(layout::DEFAULT_LIGHT_LIST_CAPACITY)),
        Ok(())
    );
}

/// A shader of one's own composed with the defs it and its imports read
/// ([`Variant::defs_for_source`]) is the shader composed with every module def of the variant:
/// the defs left out change nothing, so none that matters is missed. Each module's own text,
/// composed as a top-level shader, stands for a user's shader that uses all of it.
#[test]
fn a_users_shader_gets_the_defs_its_imports_read() {
    let variants = [
        Variant::COMPLETE,
        Variant {
            ambient: false,
            specular: Some(Lobe::BlinnPhong),
            normals: NormalTransform::Rigid,
            range: NumericRange::Full,
            lights: LightLayout::Specialised(LightCounts {
                directional: 2,
                point: 0,
                spot: 3,
            }),
            ..Variant::COMPLETE
        },
        Variant {
            diffuse: false,
            specular: None,
            normals: NormalTransform::CpuMatrix,
            lights: LightLayout::Dynamic(ListBuffer::Uniform { capacity: 7 }),
            ..Variant::COMPLETE
        },
    ];
    let mut shaders = Shaders::new().unwrap();
    for module in candela::MODULES {
        let source: String = module
            .source
            .lines()
            .filter(|l| !l.starts_with("#define_import_path"))
            .map(|l| format!("{l}\n"))
            .collect();
        for variant in variants {
            let some = variant.defs_for_source(&source);
            let read = module.defs();
            assert!(some.iter().all(|(name, _)| read.contains(name)));
            let all = shaders.compose("mine.wgsl", &source, &variant.module_defs());
            let ours = shaders.compose("mine.wgsl", &source, &some);
            match (all, ours) {
                (Ok(all), Ok(ours)) => assert_eq!(ours.wgsl, all.wgsl, "{}", module.import_path),
                (all, ours) => panic!(
                    "{} {variant:?}: {:?} against {:?}",
                    module.import_path,
                    all.err(),
                    ours.err()
                ),
            }
        }
    }
}
