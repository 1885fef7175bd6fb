//! The dynamic light list (`candela::light_list`): its functions on the GPU against their twins;
//! an empty list and a list of 1024 lights; the uniform-buffer form giving the storage form's
//! colours; the list's bind group and binding set by defs; a light of each kind giving its own
//! function's colour.

mod common;

use candela::gpu::{ArgType, Binding, Call};
use candela::layout::{self, LightList, PackedLight};
use candela::lights::{Falloff, Intensities, LightSource, SceneLights};
use candela::variant::NumericRange;
use candela::verify::Measure;
use candela::{Material, ShaderDefValue, accuracy, defs, reference};
use glam::Vec3;
use rand::{Rng, SeedableRng};

fn coral() -> Material {
    Material::new(
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::splat(0.5),
        32.0,
    )
}

/// `count` lights of random kinds around the origin, from a checked scene.
fn scene(count: usize, seed: u64) -> SceneLights {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut v = |lo: f32, hi: f32| {
        Vec3::new(
            rng.random_range(lo..hi),
            rng.random_range(lo..hi),
            rng.random_range(lo..hi),
        )
    };
    let lights = (0..count)
        .map(|i| {
            let intensities = Intensities::new(v(0.0, 0.02), v(0.0, 0.3), v(0.0, 0.3));
            let position = v(-10.0, 10.0);
            match i % 3 {
                0 => {
                    LightSource::directional(v(-1.0, 1.0) + Vec3::new(0.0, -2.0, 0.0), intensities)
                }
                1 => LightSource::point(
                    position,
                    Falloff::inverse_square(Some(15.0)).unwrap(),
                    intensities,
                ),
                _ => LightSource::spot(
                    position,
                    -position,
                    0.2,
                    0.5,
                    Falloff::lecture(1.0, 0.09, 0.032).unwrap(),
                    intensities,
                ),
            }
            .unwrap()
        })
        .collect();
    SceneLights::new(Vec3::splat(0.03), lights).unwrap()
}

/// `shade_light_list` with `bytes` bound as the list (storage, or uniform under `uniform`), and
/// the defs given, at `points`.
fn run_list(
    bytes: Vec<u8>,
    uniform: bool,
    defs: Vec<(String, ShaderDefValue)>,
    group: u32,
    binding: u32,
    points: &[(Vec3, Vec3, Vec3)],
) -> Vec<f32> {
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
    .with_defs(defs)
    .with_binding(Binding {
        group,
        binding,
        uniform,
        bytes,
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
    (0..48)
        .map(|i| {
            let t = i as f32 * 0.37;
            (
                Vec3::new(t.sin(), 1.0, t.cos()),
                Vec3::new(t.cos(), 0.1 * t, -t.sin()),
                Vec3::new(0.0, 2.0, 6.0),
            )
        })
        .collect()
}

/// Every point's GPU colour within its bound of the twin, for `list`.
fn assert_within_bounds(out: &[f32], list: &LightList, points: &[(Vec3, Vec3, Vec3)]) {
    for (i, (n, frag, eye)) in points.iter().enumerate() {
        let twin = reference::shade_light_list(
            coral().into(),
            n.as_dvec3(),
            frag.as_dvec3(),
            eye.as_dvec3(),
            &list.into(),
        );
        let bound =
            accuracy::shade_light_list(&coral(), *n, *frag, *eye, list, NumericRange::Ordinary);
        let m = Measure::compare(
            &out[3 * i..3 * i + 3],
            &twin.to_array(),
            &bound.error().to_array(),
            &bound.value().to_array(),
        );
        assert!(m.passes(), "{i} of {} lights: {m:?}", list.lights.len());
    }
}

#[test]
fn an_empty_list_and_1024_lights_are_within_their_bounds() {
    let points = points();
    for count in [0, 1, 1024] {
        let list = scene(count, count as u64).list();
        let out = run_list(list.storage_bytes(), false, vec![], 2, 0, &points);
        assert!(out.iter().all(|x| x.is_finite()));
        assert_within_bounds(&out, &list, &points);
        if count == 0 {
            let ambient = (Vec3::splat(0.03) * coral().ambient).to_array();
            assert!(out.chunks(3).all(|c| c == ambient), "{out:?}");
        }
    }
}

#[test]
fn the_count_cuts_the_buffer_and_an_unknown_kind_gives_nothing() {
    let points = points();
    let mut list = scene(6, 1).list();
    let mut bytes = list.storage_bytes();
    // The header says 4: the last two lights are not read.
    bytes[12..16].copy_from_slice(&4u32.to_ne_bytes());
    let out = run_list(bytes, false, vec![], 2, 0, &points);
    list.lights.truncate(4);
    assert_within_bounds(&out, &list, &points);
    // A count beyond the buffer reads what the buffer holds.
    let mut bytes = list.storage_bytes();
    bytes[12..16].copy_from_slice(&1000u32.to_ne_bytes());
    let out = run_list(bytes, false, vec![], 2, 0, &points);
    assert_within_bounds(&out, &list, &points);
    // Unknown kinds: only the ambient light remains.
    let unknown = LightList {
        ambient: [0.03; 3].into(),
        lights: list
            .lights
            .iter()
            .map(|l| PackedLight { kind: 9, ..*l })
            .collect(),
    };
    let out = run_list(unknown.storage_bytes(), false, vec![], 2, 0, &points);
    let ambient = (Vec3::splat(0.03) * coral().ambient).to_array();
    assert!(out.chunks(3).all(|c| c == ambient));
}

#[test]
fn the_uniform_form_gives_the_storage_forms_colours() {
    let points = points();
    let list = scene(300, 7).list();
    let storage = run_list(list.storage_bytes(), false, vec![], 2, 0, &points);
    let uniform_defs = vec![(
        defs::LIGHT_LIST_UNIFORM.to_string(),
        ShaderDefValue::Bool(true),
    )];
    let bytes = list
        .uniform_bytes(layout::DEFAULT_LIGHT_LIST_CAPACITY)
        .unwrap();
    assert_eq!(bytes.len(), 16 + 96 * 512);
    let uniform = run_list(bytes, true, uniform_defs.clone(), 2, 0, &points);
    assert_within_bounds(&uniform, &list, &points);
    assert_within_bounds(&storage, &list, &points);
    // Another capacity, set by its def.
    let mut with_capacity = uniform_defs.clone();
    with_capacity.push((
        defs::LIGHT_LIST_CAPACITY.to_string(),
        ShaderDefValue::UInt(600),
    ));
    let bytes = list.uniform_bytes(600).unwrap();
    let out = run_list(bytes, true, with_capacity, 2, 0, &points);
    assert_within_bounds(&out, &list, &points);
    // More lights than the capacity is an error that says so, not a list cut short.
    let e = scene(513, 8).list().uniform_bytes(512).unwrap_err();
    assert!(
        e.to_string()
            .contains("513 lights do not fit a uniform light list of 512"),
        "{e}"
    );
}

#[test]
fn the_lists_group_and_binding_come_from_defs() {
    let points = points();
    let list = scene(5, 3).list();
    let place = vec![
        (defs::LIGHT_LIST_GROUP.to_string(), ShaderDefValue::UInt(1)),
        (
            defs::LIGHT_LIST_BINDING.to_string(),
            ShaderDefValue::UInt(3),
        ),
    ];
    let out = run_list(list.storage_bytes(), false, place.clone(), 1, 3, &points);
    assert_within_bounds(&out, &list, &points);
    let source = "#import candela::light_list::shade_light_list\n#import candela::material::Material\n\
        @group(0) @binding(0) var<uniform> m: Material;\n\
        @fragment fn fs(@location(0) p: vec3<f32>) -> @location(0) vec4<f32> { return vec4<f32>(shade_light_list(m, p, p, p), 1.0); }";
    let composed = candela::Shaders::new()
        .unwrap()
        .compose("mine.wgsl", source, &place)
        .unwrap();
    let bound: Vec<(u32, u32)> = composed
        .module
        .global_variables
        .iter()
        .filter_map(|(_, g)| g.binding.as_ref().map(|b| (b.group, b.binding)))
        .collect();
    assert!(
        bound.contains(&(1, 3)) && bound.contains(&(0, 0)),
        "{bound:?}"
    );
}

#[test]
fn a_packed_light_gives_its_kinds_colour() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    let scene = scene(30, 12);
    for source in scene.lights() {
        let packed = reference::DPackedLight::from(source.packed());
        let n = Vec3::new(rng.random_range(-1.0..1.0), 1.0, 0.3)
            .normalize()
            .as_dvec3();
        let frag = glam::DVec3::new(rng.random_range(-1.0..1.0), 0.0, 0.5);
        let view = glam::DVec3::new(0.0, 0.6, 0.8);
        let m = coral().into();
        let own = match packed.kind {
            reference::LIGHT_DIRECTIONAL => {
                reference::directional_light(m, packed.directional(), n, view)
            }
            reference::LIGHT_POINT => reference::point_light(m, packed.point(), n, frag, view),
            _ => reference::spot_light(m, packed.spot(), n, frag, view),
        };
        assert_eq!(reference::packed_light(m, packed, n, frag, view), own);
    }
}
