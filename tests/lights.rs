//! The specialised light list (`candela::lights`) and the scene description behind both forms
//! (`candela::lights` in Rust): `shade_lights` on the GPU against its twin; the uniform layouts of
//! every light struct against naga's layouter, for several counts; the variant derived from a
//! scene's lights and the code it leaves out; bad light parameters as errors that name the light
//! and the field; the specialised and the dynamic form giving the same colours.

mod common;

use candela::cost;
use candela::gpu::{ArgType, Binding, Call};
use candela::layout::{self, Lights};
use candela::lights::{Falloff, Intensities, LightCounts, LightSource, SceneLights};
use candela::pipelines::PipelineShaders;
use candela::variant::{LightLayout, ListBuffer, Lobe, NumericRange, SceneData, Variant};
use candela::verify::Measure;
use candela::{Error, Material, accuracy, reference};
use glam::{Mat4, Vec3};
// --- layouts -------------------------------------------------------------------------------

const LAYOUT_SHADER: &str = "#import candela::directional::DirectionalLight
#import candela::point::PointLight
#import candela::spot::SpotLight
#import candela::light_list::{PackedLight, LightList}
@group(0) @binding(0) var<uniform> d: DirectionalLight;
@group(0) @binding(1) var<uniform> p: PointLight;
@group(0) @binding(2) var<uniform> s: SpotLight;
@group(0) @binding(3) var<uniform> k: PackedLight;
@group(0) @binding(4) var<storage, read> list: LightList;
@fragment fn fs() -> @location(0) vec4<f32> {
    return vec4<f32>(d.direction + p.position + s.position + k.position + list.lights[0].ambient, f32(list.count));
}";

#[test]
fn every_light_struct_matches_nagas_layout() {
    use layout::{DirectionalLight, PackedLight, PointLight, SpotLight};
    common::assert_layout(
        LAYOUT_SHADER,
        "DirectionalLight",
        encase_layout!(DirectionalLight: direction, ambient, diffuse, specular),
    );
    common::assert_layout(
        LAYOUT_SHADER,
        "PointLight",
        encase_layout!(PointLight: position, range, attenuation, ambient, diffuse, specular),
    );
    common::assert_layout(
        LAYOUT_SHADER,
        "SpotLight",
        encase_layout!(SpotLight: position, range, direction, cos_inner, attenuation, cos_outer, ambient, diffuse, specular),
    );
    common::assert_layout(
        LAYOUT_SHADER,
        "PackedLight",
        encase_layout!(PackedLight: position, range, direction, cos_inner, attenuation, cos_outer, ambient, kind, diffuse, specular),
    );
}

/// naga's size and member offsets of `name` in `source` composed with `defs`.
fn naga_layout(
    source: &str,
    name: &str,
    defs: &[(String, candela::ShaderDefValue)],
) -> (usize, Vec<(String, usize)>) {
    let composed = candela::Shaders::new()
        .unwrap()
        .compose("layout.wgsl", source, defs)
        .unwrap();
    let module = composed.module;
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).unwrap();
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref().is_some_and(|n| n.starts_with(name)))
        .unwrap_or_else(|| panic!("no struct {name}"));
    let naga::TypeInner::Struct { members, .. } = &ty.inner else {
        panic!("{name} is not a struct")
    };
    let members = members
        .iter()
        .map(|m| (m.name.clone().unwrap_or_default(), m.offset as usize))
        .collect();
    (layouter[handle].size as usize, members)
}

#[test]
fn the_list_headers_match_nagas_layout() {
    let (size, members) = naga_layout(LAYOUT_SHADER, "LightList", &[]);
    assert_eq!(members[..2], [("ambient".into(), 0), ("count".into(), 12)]);
    assert_eq!(members[2], ("lights".into(), layout::LightListHeader::SIZE));
    // A runtime-sized array: the struct's size counts one element.
    assert_eq!(size, 16 + 96);
    let empty = layout::LightList::default().storage_bytes();
    assert_eq!(
        empty.len(),
        16 + 96,
        "an empty list still binds one element"
    );
    let defs = [(
        candela::defs::LIGHT_LIST_UNIFORM.to_string(),
        candela::ShaderDefValue::Bool(true),
    )];
    let uniform = "#import candela::light_list::LightList\n@group(0) @binding(0) var<uniform> list: LightList;\n@fragment fn fs() -> @location(0) vec4<f32> { return vec4<f32>(list.ambient, 1.0); }";
    let (size, _) = naga_layout(uniform, "LightList", &defs);
    let bytes = layout::LightList::default()
        .uniform_bytes(layout::DEFAULT_LIGHT_LIST_CAPACITY)
        .unwrap();
    assert_eq!(size, bytes.len());
    assert_eq!(size, 16 + 96 * 512);
}

#[test]
fn the_specialised_uniform_matches_nagas_layout_for_every_count() {
    let shader = "#import candela::lights::Lights\n@group(0) @binding(0) var<uniform> lights: Lights;\n@fragment fn fs() -> @location(0) vec4<f32> { return vec4<f32>(lights.ambient, 1.0); }";
    for (d, p, s) in [
        (0, 0, 0),
        (1, 0, 0),
        (0, 2, 0),
        (0, 0, 3),
        (1, 1, 1),
        (2, 4, 2),
        (0, 1024, 0),
    ] {
        let counts = LightCounts {
            directional: d,
            point: p,
            spot: s,
        };
        let variant = Variant {
            lights: LightLayout::Specialised(counts),
            ..Variant::COMPLETE
        };
        let (size, members) = naga_layout(shader, "Lights", &variant.light_defs());
        assert_eq!(size, Lights::size(counts), "{counts}");
        let mut expected = vec![("ambient".to_string(), 0)];
        let mut at = layout::LIGHTS_HEADER;
        for (name, n, each) in [("directional", d, 64), ("point", p, 80), ("spot", s, 96)] {
            if n > 0 {
                expected.push((name.to_string(), at));
                at += n as usize * each;
            }
        }
        assert_eq!(members, expected, "{counts}");
        let lights = Lights {
            ambient: [1.0, 2.0, 3.0].into(),
            directional: vec![layout::DirectionalLight::default(); d as usize],
            point: vec![layout::PointLight::default(); p as usize],
            spot: vec![layout::SpotLight::default(); s as usize],
        };
        let bytes = lights.to_bytes();
        assert_eq!(bytes.len(), size);
        assert_eq!(Lights::from_bytes(counts, &bytes).unwrap(), lights);
    }
    assert!(matches!(
        Lights::from_bytes(LightCounts::ONE_EACH, &[0; 16]),
        Err(Error::Input(_))
    ));
}

// --- the scene description -----------------------------------------------------------------

fn white() -> Intensities {
    Intensities::new(Vec3::splat(0.05), Vec3::splat(0.8), Vec3::ONE)
}

fn problem(result: Result<LightSource, Error>) -> (String, &'static str) {
    match result {
        Err(Error::InvalidLight { light, field, .. }) => (light, field),
        other => panic!("not an InvalidLight: {other:?}"),
    }
}

#[test]
fn bad_parameters_are_errors_that_name_the_light_and_the_field() {
    let lecture = Falloff::lecture(1.0, 0.09, 0.032).unwrap();
    let spot = |inner: f32, outer: f32| {
        LightSource::spot(Vec3::ZERO, Vec3::NEG_Z, inner, outer, lecture, white())
    };
    assert_eq!(problem(spot(0.5, 0.3)), ("spot light".into(), "inner"));
    assert_eq!(problem(spot(-0.1, 0.3)), ("spot light".into(), "inner"));
    assert_eq!(problem(spot(0.1, 3.5)), ("spot light".into(), "outer"));
    assert_eq!(problem(spot(f32::NAN, 0.3)), ("spot light".into(), "inner"));
    // Equal cones (a hard edge) and the extreme angles 0 and pi are fine.
    assert!(
        spot(0.3, 0.3).is_ok() && spot(0.0, 0.0).is_ok() && spot(0.0, std::f32::consts::PI).is_ok()
    );
    assert_eq!(
        problem(LightSource::spot(
            Vec3::ZERO,
            Vec3::ZERO,
            0.1,
            0.2,
            lecture,
            white()
        )),
        ("spot light".into(), "direction")
    );
    assert_eq!(
        problem(LightSource::directional(Vec3::ZERO, white())),
        ("directional light".into(), "direction")
    );
    assert_eq!(
        problem(LightSource::directional(
            Vec3::new(1e-40, 0.0, 0.0),
            white()
        )),
        ("directional light".into(), "direction")
    );
    assert_eq!(
        problem(LightSource::point(
            Vec3::new(f32::INFINITY, 0.0, 0.0),
            lecture,
            white()
        )),
        ("point light".into(), "position")
    );
    let bad_colour = Intensities::new(Vec3::ZERO, Vec3::splat(f32::NAN), Vec3::ONE);
    assert_eq!(
        problem(LightSource::point(Vec3::ZERO, lecture, bad_colour)),
        ("point light".into(), "intensities.diffuse")
    );
    // The falloff: negative coefficients, all of them 0, beyond 2^40, a range <= 0.
    let field = |r: Result<Falloff, Error>| match r {
        Err(Error::InvalidLight { field, .. }) => field,
        other => panic!("{other:?}"),
    };
    assert_eq!(field(Falloff::lecture(1.0, -0.1, 0.0)), "falloff.linear");
    assert_eq!(field(Falloff::lecture(0.0, 0.0, 0.0)), "falloff");
    assert_eq!(field(Falloff::lecture(1.0, 0.0, 1e13)), "falloff.quadratic");
    assert_eq!(field(Falloff::inverse_square(Some(0.0))), "falloff.range");
    assert_eq!(field(Falloff::inverse_square(Some(-3.0))), "falloff.range");
    assert_eq!(field(lecture.with_range(f32::INFINITY)), "falloff.range");
    assert!(Falloff::inverse_square(None).is_ok() && lecture.with_range(20.0).is_ok());
    // A light built by hand is checked when it joins the scene, named by its place in the list.
    let sun = LightSource::directional(Vec3::NEG_Y, white()).unwrap();
    let hand_made = LightSource::Spot {
        position: Vec3::ZERO,
        direction: Vec3::NEG_Z,
        inner: 0.6,
        outer: 0.4,
        falloff: lecture,
        intensities: white(),
    };
    match SceneLights::new(Vec3::ZERO, vec![sun, sun, hand_made]) {
        Err(e @ Error::InvalidLight { .. }) => {
            let message = e.to_string();
            assert!(message.starts_with("light 2 (spot): `inner`"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        SceneLights::new(Vec3::NAN, vec![]),
        Err(Error::InvalidLight {
            field: "ambient",
            ..
        })
    ));
    // No lights at all, and a thousand of them, are scenes too.
    assert!(SceneLights::new(Vec3::ZERO, vec![]).is_ok());
    assert_eq!(
        SceneLights::new(Vec3::ZERO, vec![sun; 1024])
            .unwrap()
            .counts()
            .directional,
        1024
    );
}

fn scene() -> SceneLights {
    let lecture = Falloff::lecture(1.0, 0.09, 0.032).unwrap();
    SceneLights::new(
        Vec3::splat(0.02),
        vec![
            LightSource::point(Vec3::new(0.7, 0.2, 2.0), lecture, white()).unwrap(),
            LightSource::directional(Vec3::new(-0.2, -1.0, -0.3), white()).unwrap(),
            LightSource::point(
                Vec3::new(-4.0, 2.0, -12.0),
                Falloff::inverse_square(Some(20.0)).unwrap(),
                white(),
            )
            .unwrap(),
            LightSource::spot(
                Vec3::new(0.0, 0.0, 3.0),
                Vec3::NEG_Z,
                12.5f32.to_radians(),
                17.5f32.to_radians(),
                lecture,
                white(),
            )
            .unwrap(),
        ],
    )
    .unwrap()
}

fn two_point_lights() -> SceneLights {
    let lecture = Falloff::lecture(1.0, 0.09, 0.032).unwrap();
    SceneLights::new(
        Vec3::ZERO,
        vec![
            LightSource::point(Vec3::new(0.7, 0.2, 2.0), lecture, white()).unwrap(),
            LightSource::point(Vec3::new(2.3, -3.3, -4.0), lecture, white()).unwrap(),
        ],
    )
    .unwrap()
}

fn coral() -> Material {
    Material::new(
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::splat(0.5),
        32.0,
    )
}

#[test]
fn the_variant_takes_the_scenes_counts_and_compiles_no_other_kind() {
    let lights = two_point_lights();
    let data = SceneData {
        materials: &[coral()],
        lights: &[],
        models: &[Mat4::IDENTITY],
        scene_lights: Some(&lights),
        ..SceneData::default()
    };
    let v = Variant::for_scene(Variant::COMPLETE, &data);
    assert_eq!(
        v.lights,
        LightLayout::Specialised(LightCounts {
            directional: 0,
            point: 2,
            spot: 0
        })
    );
    // Every term stays: the sources bring ambient, diffuse and specular light.
    assert!(v.ambient && v.diffuse && v.specular == Some(Lobe::Phong));
    let names: Vec<String> = v.light_defs().into_iter().map(|(n, _)| n).collect();
    assert_eq!(
        names,
        [
            "CANDELA_NO_DIRECTIONAL_LIGHTS",
            "CANDELA_POINT_LIGHTS",
            "CANDELA_NO_SPOT_LIGHTS"
        ]
    );
    let mut shaders = PipelineShaders::new().unwrap();
    let composed = shaders.lights(v).unwrap();
    let fs = cost::entry_point(&composed, "fs_main").unwrap();
    assert!(fs.reaches("point::point_light"));
    assert!(!fs.reaches("spot::spot_light") && !fs.reaches("spot::spot_cone"));
    assert!(!fs.reaches("directional::directional_light"));
    assert!(!composed.wgsl.contains("SpotLight") && !composed.wgsl.contains("DirectionalLight"));
    // One of each kind reaches all three; the dynamic list reaches all three behind its switch.
    let all = shaders.lights(Variant::COMPLETE).unwrap();
    let fs = cost::entry_point(&all, "fs_main").unwrap();
    assert!(fs.reaches("spot::spot_light") && fs.reaches("directional::directional_light"));
    // A matte scene drops the specular code from the light loop too.
    let matte = Material::new(Vec3::splat(0.3), Vec3::splat(0.6), Vec3::ZERO, 32.0);
    let v = Variant::for_scene(
        Variant::COMPLETE,
        &SceneData {
            materials: &[matte],
            ..data
        },
    );
    assert_eq!(v.specular, None);
    let composed = shaders.lights(v).unwrap();
    assert_eq!(
        cost::entry_point(&composed, "fs_main")
            .unwrap()
            .math_count("Pow"),
        0
    );
    // A dynamic base stays dynamic whatever the scene holds.
    let dynamic = Variant {
        lights: LightLayout::Dynamic(ListBuffer::Storage),
        ..Variant::COMPLETE
    };
    assert_eq!(Variant::for_scene(dynamic, &data).lights, dynamic.lights);
    // The scene's ambient light alone keeps the ambient term.
    let dark = SceneLights::new(Vec3::splat(0.1), vec![]).unwrap();
    let v = Variant::for_scene(
        Variant::COMPLETE,
        &SceneData {
            scene_lights: Some(&dark),
            ..data
        },
    );
    assert!(v.ambient && !v.diffuse && v.specular.is_none());
    assert_eq!(v.lights, LightLayout::Specialised(LightCounts::default()));
}

#[test]
fn every_light_variant_composes_validates_and_reads_as_valid_wgsl() {
    let mut shaders = PipelineShaders::new().unwrap();
    for v in Variant::light_variants() {
        let composed = shaders
            .lights(v)
            .unwrap_or_else(|e| panic!("{}: {e}", v.light_name()));
        let module = naga::front::wgsl::parse_str(&composed.wgsl).unwrap();
        candela::validate("lights.wgsl", module).unwrap();
        assert!(!composed.wgsl.contains("naga_oil"), "{}", v.light_name());
    }
    // 1024 specialised point lights are refused when composed: their uniform is 80 KiB, beyond
    // WebGPU's default 64 KiB binding, so such a scene takes the storage list.
    let many = Variant {
        lights: LightLayout::Specialised(LightCounts {
            directional: 0,
            point: 1024,
            spot: 0,
        }),
        ..Variant::COMPLETE
    };
    assert!(matches!(
        shaders.lights(many),
        Err(candela::Error::UniformTooLarge { .. })
    ));
    assert_eq!(
        Lights::size(LightCounts {
            directional: 0,
            point: 1024,
            spot: 0
        }),
        81_936
    );
}

// --- on the GPU ----------------------------------------------------------------------------

/// `shade_lights` composed for `variant`, over `scene`'s specialised uniform bound where the
/// module reads it without defs, at each point.
fn run_specialised(
    variant: &Variant,
    scene: &SceneLights,
    points: &[(Vec3, Vec3, Vec3)],
) -> (Call, Vec<f32>) {
    let call = Call::new(
        "candela::lights::shade_lights",
        [
            ArgType::material(),
            ArgType::Vec3,
            ArgType::Vec3,
            ArgType::Vec3,
        ],
        ArgType::Vec3,
    )
    .with_defs(variant.light_defs())
    .with_binding(Binding {
        group: 2,
        binding: 0,
        uniform: true,
        bytes: scene.specialised().to_bytes(),
    });
    let material = ArgType::material().pack(&coral().to_bytes()).unwrap();
    let mut inputs = Vec::new();
    for (n, frag, eye) in points {
        inputs.extend_from_slice(&material);
        for v in [n, frag, eye] {
            inputs.extend_from_slice(&v.to_array());
        }
    }
    let out = common::run(&call, &inputs);
    (call, out)
}

/// `shade_light_list` over `scene`'s list in a storage buffer, at each point.
fn run_dynamic(scene: &SceneLights, points: &[(Vec3, Vec3, Vec3)]) -> Vec<f32> {
    let call = Call::new(
        "candela::light_list::shade_light_list",
        [
            ArgType::material(),
            ArgType::Vec3,
            ArgType::Vec3,
            ArgType::Vec3,
        ],
        ArgType::Vec3,
    )
    .with_binding(Binding {
        group: 2,
        binding: 0,
        uniform: false,
        bytes: scene.list().storage_bytes(),
    });
    let material = ArgType::material().pack(&coral().to_bytes()).unwrap();
    let mut inputs = Vec::new();
    for (n, frag, eye) in points {
        inputs.extend_from_slice(&material);
        for v in [n, frag, eye] {
            inputs.extend_from_slice(&v.to_array());
        }
    }
    common::run(&call, &inputs)
}

fn points() -> Vec<(Vec3, Vec3, Vec3)> {
    let mut out = Vec::new();
    for i in 0..64 {
        let t = i as f32 / 64.0 * std::f32::consts::TAU;
        let n = Vec3::new(t.cos(), 0.4, t.sin());
        let frag = Vec3::new(0.5 * t.sin(), 0.25 * t.cos(), 0.5);
        out.push((n, frag, Vec3::new(0.0, 0.5, 4.0)));
    }
    out
}

#[test]
fn the_specialised_and_the_dynamic_form_give_the_same_colours() {
    let scene = scene();
    let data = SceneData {
        materials: &[coral()],
        scene_lights: Some(&scene),
        ..SceneData::default()
    };
    let variant = Variant::for_scene(Variant::COMPLETE, &data);
    assert_eq!(
        variant.lights,
        LightLayout::Specialised(LightCounts {
            directional: 1,
            point: 2,
            spot: 1
        })
    );
    let points = points();
    let (_, specialised) = run_specialised(&variant, &scene, &points);
    let dynamic = run_dynamic(&scene, &points);
    let list = scene.list();
    let lights = scene.specialised();
    for (i, (n, frag, eye)) in points.iter().enumerate() {
        let twin = reference::shade_light_list(
            coral().into(),
            n.as_dvec3(),
            frag.as_dvec3(),
            eye.as_dvec3(),
            &(&list).into(),
        );
        let twin_specialised = reference::shade_lights(
            coral().into(),
            n.as_dvec3(),
            frag.as_dvec3(),
            eye.as_dvec3(),
            &(&lights).into(),
        );
        assert!((twin - twin_specialised).abs().max_element() < 1e-12);
        let bound_dynamic =
            accuracy::shade_light_list(&coral(), *n, *frag, *eye, &list, NumericRange::Ordinary);
        let bound_specialised =
            accuracy::shade_lights(&coral(), *n, *frag, *eye, &lights, NumericRange::Ordinary);
        for (out, bound) in [(&specialised, bound_specialised), (&dynamic, bound_dynamic)] {
            let m = Measure::compare(
                &out[3 * i..3 * i + 3],
                &twin.to_array(),
                &bound.error().to_array(),
                &bound.value().to_array(),
            );
            assert!(m.passes(), "{i}: {m:?}");
        }
        let gap = (glam::Vec3::from_slice(&specialised[3 * i..3 * i + 3])
            - glam::Vec3::from_slice(&dynamic[3 * i..3 * i + 3]))
        .abs()
        .max_element();
        assert!(
            f64::from(gap)
                <= bound_dynamic.error().max_element() + bound_specialised.error().max_element()
        );
    }
}

#[test]
fn the_term_defs_reach_the_light_loops_on_the_gpu() {
    let scene = scene();
    let points = points();
    let counts = scene.counts();
    for (ambient, diffuse, specular) in [
        (true, true, Some(Lobe::BlinnPhong)),
        (true, true, None),
        (false, true, Some(Lobe::Phong)),
        (true, false, None),
    ] {
        let variant = Variant {
            ambient,
            diffuse,
            specular,
            lights: LightLayout::Specialised(counts),
            ..Variant::COMPLETE
        };
        let (_, out) = run_specialised(&variant, &scene, &points);
        let lights = scene.specialised();
        for (i, (n, frag, eye)) in points.iter().enumerate() {
            let twin = reference::shade_lights_with(
                variant.terms(),
                coral().into(),
                n.as_dvec3(),
                frag.as_dvec3(),
                eye.as_dvec3(),
                &(&lights).into(),
            );
            let bound = accuracy::shade_lights_with(
                variant.terms(),
                &coral(),
                *n,
                *frag,
                *eye,
                &lights,
                NumericRange::Ordinary,
            );
            let m = Measure::compare(
                &out[3 * i..3 * i + 3],
                &twin.to_array(),
                &bound.error().to_array(),
                &bound.value().to_array(),
            );
            assert!(m.passes(), "{}: {i}: {m:?}", variant.light_name());
        }
    }
}

#[test]
fn no_lights_leave_the_scenes_ambient_light() {
    let scene = SceneLights::new(Vec3::splat(0.2), vec![]).unwrap();
    let variant = Variant {
        lights: LightLayout::Specialised(scene.counts()),
        ..Variant::COMPLETE
    };
    let points = points();
    let (_, out) = run_specialised(&variant, &scene, &points);
    let dynamic = run_dynamic(&scene, &points);
    let expected = (Vec3::splat(0.2) * coral().ambient).to_array();
    for i in 0..points.len() {
        assert_eq!(out[3 * i..3 * i + 3], expected);
        assert_eq!(dynamic[3 * i..3 * i + 3], expected);
    }
}
