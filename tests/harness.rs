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
