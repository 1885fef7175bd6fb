//! The GPU harness itself: any element count (chunks and 2-D dispatch), user modules, and errors
//! that come back as `Err`.

mod common;

use candela::Error;
use candela::gpu::{ArgType, Call};

const USER_MODULE: &str = "#define_import_path my_tests::affine\n\nfn affine(x: f32) -> f32 {\n    return 2.0 * x + 1.0;\n}\n";

fn affine_kernel() -> candela::gpu::Kernel {
    let gpu = common::gpu();
    // Adding the module twice would be an error in naga_oil; the first test to get here adds it.
    static ADDED: std::sync::Once = std::sync::Once::new();
    ADDED.call_once(|| gpu.add_module("affine.wgsl", USER_MODULE).unwrap());
    gpu.kernel(&Call::new(
        "my_tests::affine::affine",
        [ArgType::F32],
        ArgType::F32,
    ))
    .unwrap()
}

#[test]
fn more_elements_than_one_dispatch_dimension_holds() {
    // 5M elements of one float: 78k workgroups of 64, past the 65535 limit of one dimension.
    let n = 5_000_000usize;
    let inputs: Vec<f32> = (0..n).map(|i| (i % 4096) as f32).collect();
    let out = affine_kernel().run(common::gpu(), &inputs).unwrap();
    assert_eq!(out.len(), n);
    for (i, (x, y)) in inputs.iter().zip(&out).enumerate() {
        assert_eq!(*y, 2.0 * x + 1.0, "element {i}");
    }
}

#[test]
fn inputs_larger_than_a_chunk_are_split_and_reassembled_in_order() {
    let kernel = affine_kernel().with_chunk_elements(1000);
    let inputs: Vec<f32> = (0..2_500).map(|i| i as f32).collect();
    let out = kernel.run(common::gpu(), &inputs).unwrap();
    let expected: Vec<f32> = inputs.iter().map(|x| 2.0 * x + 1.0).collect();
    assert_eq!(out, expected);
}

#[test]
fn zero_elements_give_no_results() {
    assert!(affine_kernel().run(common::gpu(), &[]).unwrap().is_empty());
}

#[test]
fn a_partial_element_is_an_input_error() {
    let kernel = common::gpu()
        .kernel(&Call::new(
            "candela::diffuse::lambert",
            [ArgType::Vec3, ArgType::Vec3],
            ArgType::F32,
        ))
        .unwrap();
    let e = kernel.run(common::gpu(), &[1.0; 7]).unwrap_err();
    assert!(matches!(e, Error::Input(_)), "{e}");
}

#[test]
fn an_unknown_function_or_wrong_types_fail_to_compose_with_a_message() {
    let gpu = common::gpu();
    let e = gpu
        .kernel(&Call::new(
            "candela::diffuse::nope",
            [ArgType::F32],
            ArgType::F32,
        ))
        .err()
        .unwrap();
    assert!(e.to_string().contains("nope"), "{e}");
    let e = gpu
        .kernel(&Call::new(
            "candela::diffuse::lambert",
            [ArgType::F32],
            ArgType::F32,
        ))
        .err()
        .unwrap();
    assert!(matches!(e, Error::Compose { .. }), "{e}");
    let e = gpu
        .kernel(&Call::new("lambert", [ArgType::F32], ArgType::F32))
        .err()
        .unwrap();
    assert!(matches!(e, Error::Input(_)), "{e}");
}

#[test]
fn nan_is_seen_in_the_bits_read_back() {
    // lavapipe folds `x != x` to false, so a shader cannot report NaN itself; the host can.
    let module = "#define_import_path my_tests::nan\n\nfn make_nan(x: f32) -> f32 {\n    return bitcast<f32>(bitcast<u32>(x) | 0x7fc00000u);\n}\n";
    let gpu = common::gpu();
    gpu.add_module("nan.wgsl", module).unwrap();
    let out = gpu
        .kernel(&Call::new(
            "my_tests::nan::make_nan",
            [ArgType::F32],
            ArgType::F32,
        ))
        .unwrap()
        .run(gpu, &[1.0])
        .unwrap();
    assert!(!out[0].is_finite());
}

/// The struct argument types read from the composed WGSL are the Rust layouts' members in order:
/// WGSL's layout rules put each member where the Rust struct has it, and packing a value's bytes
/// gives its members' floats without the padding (and back).
#[test]
fn struct_arguments_derived_from_the_wgsl_match_the_rust_bytes() {
    use candela::layout::{Camera, WgslLayout};
    use candela::{Light, Material};
    use glam::{Mat4, Vec3};

    fn offsets((_, members): (usize, Vec<(&str, usize)>)) -> Vec<usize> {
        members.into_iter().map(|(_, offset)| offset).collect()
    }
    fn assert_bytes<T: WgslLayout>(ty: &ArgType, value: &T, offsets: &[usize], floats: &[f32]) {
        assert_eq!(ty.size(), T::SIZE, "{ty:?}");
        assert_eq!(ty.offsets(), offsets, "{ty:?}");
        assert_eq!(ty.floats(), floats.len(), "{ty:?}");
        assert_eq!(ty.pack(&value.to_bytes()).unwrap(), floats);
        assert_eq!(ty.unpack(floats).unwrap(), value.to_bytes());
    }
    let (v1, v2, v3) = (
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::new(4.0, 5.0, 6.0),
        Vec3::new(7.0, 8.0, 9.0),
    );
    let counting = |from: f32, n: usize| (0..n).map(move |i| from + i as f32);

    let material = ArgType::material();
    let fields = vec![ArgType::Vec3, ArgType::Vec3, ArgType::Vec3, ArgType::F32];
    let expected = ArgType::Struct {
        path: "candela::material::Material".into(),
        fields,
    };
    assert_eq!(material, expected);
    assert_bytes(
        &material,
        &Material::new(v1, v2, v3, 10.0),
        &offsets(encase_layout!(Material: ambient, diffuse, specular, shininess)),
        &counting(1.0, 10).collect::<Vec<_>>(),
    );

    let light = ArgType::light();
    let expected = ArgType::Struct {
        path: "candela::material::Light".into(),
        fields: vec![ArgType::Vec3; 4],
    };
    assert_eq!(light, expected);
    assert_bytes(
        &light,
        &Light::new(v1, v2, v3, Vec3::new(10.0, 11.0, 12.0)),
        &offsets(encase_layout!(Light: position, ambient, diffuse, specular)),
        &counting(1.0, 12).collect::<Vec<_>>(),
    );

    let camera = ArgType::camera();
    let expected = ArgType::Struct {
        path: "candela::scene::Camera".into(),
        fields: vec![ArgType::Mat4x4, ArgType::Mat4x4, ArgType::Vec3],
    };
    assert_eq!(camera, expected);
    let view_proj: Vec<f32> = counting(1.0, 16).collect();
    let view: Vec<f32> = counting(17.0, 16).collect();
    let value = Camera::new(Mat4::IDENTITY, Mat4::IDENTITY, Vec3::new(33.0, 34.0, 35.0))
        .with_matrices(
            Mat4::from_cols_slice(&view_proj),
            Mat4::from_cols_slice(&view),
        );
    assert_bytes(
        &camera,
        &value,
        &offsets(encase_layout!(Camera: view_proj, view, position)),
        &counting(1.0, 35).collect::<Vec<_>>(),
    );
}

#[test]
fn a_struct_outside_candela_or_unknown_is_an_error() {
    for path in [
        "candela::material::Nope",
        "my_tests::affine::Thing",
        "Material",
    ] {
        let e = ArgType::candela_struct(path).err().unwrap();
        assert!(matches!(e, Error::Input(_)), "{path}: {e}");
    }
}

/// A check that reads its arguments as other types than the call's fails its elements, with a
/// message, instead of reading the wrong floats.
#[test]
fn a_check_that_misreads_its_arguments_fails_with_a_message() {
    use candela::variant::NumericRange;
    use candela::verify::{Args, Case, Measure, judge};

    let case = Case {
        call: Call::new(
            "candela::diffuse::lambert",
            [ArgType::Vec3, ArgType::Vec3],
            ArgType::F32,
        ),
        domain: "",
        rule: "",
        sample: Box::new(|_, _| vec![0.0; 6]),
        edges: Box::new(Vec::new),
        stress: Box::new(Vec::new),
        check: Box::new(|a: &mut Args<'_>, g: &[f32], _| {
            let (n, l) = (a.vec3(), a.f32());
            let twin = f64::from(n.dot(glam::Vec3::splat(l)));
            Measure::compare(g, &[twin], &[1.0], &[twin])
        }),
    };
    let report = judge(&case, NumericRange::Ordinary, &[0.0; 6], &[0.0], 0);
    assert_eq!(report.failures, 1);
    let failure = report.first_failure.unwrap();
    assert!(failure.contains("misread"), "{failure}");
    assert!(failure.contains("Vec3"), "{failure}");

    let types = [ArgType::Vec3, ArgType::F32];
    let mut unread = Args::new(&types, &[1.0, 2.0, 3.0, 4.0]);
    assert_eq!(unread.vec3(), glam::Vec3::new(1.0, 2.0, 3.0));
    assert!(unread.finish().is_err());
    assert_eq!(unread.f32(), 4.0);
    assert!(unread.finish().is_ok());
    let _ = unread.f32();
    assert!(unread.finish().is_err());
}
