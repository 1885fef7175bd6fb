//! `candela::color::reflected` on the GPU against its twin (products correctly rounded), and the
//! lecture's worked examples.

mod common;

use candela::gpu::{ArgType, Call};

#[test]
fn lecture_examples_coral_under_white_green_and_olive_light() {
    let coral = [1.0f32, 0.5, 0.31];
    let lights = [[1.0f32, 1.0, 1.0], [0.0, 1.0, 0.0], [0.33, 0.42, 0.18]];
    let expected = [[1.0f64, 0.5, 0.31], [0.0, 0.5, 0.0], [0.33, 0.21, 0.0558]];
    let inputs: Vec<f32> = lights
        .iter()
        .flat_map(|l| l.iter().chain(&coral).copied())
        .collect();
    let call = Call::new(
        "candela::color::reflected",
        [ArgType::Vec3, ArgType::Vec3],
        ArgType::Vec3,
    );
    let out = common::run(&call, &inputs);
    for (i, want) in expected.iter().enumerate() {
        for c in 0..3 {
            let got = f64::from(out[3 * i + c]);
            // The lecture's decimals are exact products; the f32 inputs and one rounded product
            // are within 2 ULP of them.
            assert!(
                (got - want[c]).abs() <= 2.0 * f64::from(f32::EPSILON) * want[c].abs(),
                "{i}/{c}: {got} vs {}",
                want[c]
            );
        }
        let twin = candela::reference::reflected(
            glam::Vec3::from(lights[i]).as_dvec3(),
            glam::Vec3::from(coral).as_dvec3(),
        );
        assert!((twin - glam::DVec3::from(*want)).abs().max_element() < 1e-7);
    }
}
