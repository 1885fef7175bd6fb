//! The lecture's stages rebuilt from `shade`, against the lecture's own shader formulas written
//! out here in f64.

use candela::reference::{self, DMaterial};
use candela::stages::{self, CORAL, LIGHT_POS};
use glam::DVec3;
use rand::{Rng, SeedableRng};

struct Fragment {
    normal: DVec3,
    frag: DVec3,
    eye: DVec3,
}

/// Fragments on the lit side, with the viewer in front: where the lecture's shaders and `shade`
/// must agree (they differ by design only where the light is behind the surface).
fn fragments() -> Vec<Fragment> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(5);
    let mut out = Vec::new();
    while out.len() < 2000 {
        let normal = DVec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let frag = DVec3::new(
            rng.random_range(-0.5..0.5),
            rng.random_range(-0.5..0.5),
            rng.random_range(-0.5..0.5),
        );
        let eye = DVec3::new(
            rng.random_range(-4.0..4.0),
            rng.random_range(-4.0..4.0),
            rng.random_range(-4.0..4.0),
        );
        if normal.length() > 0.1 && normal.dot(LIGHT_POS - frag) > 0.0 {
            out.push(Fragment { normal, frag, eye });
        }
    }
    out
}

/// The lecture's Basic Lighting fragment shader, term by term.
fn lecture_basic(
    object: DVec3,
    light_color: DVec3,
    f: &Fragment,
    ambient_on: bool,
    diffuse_on: bool,
    specular_on: bool,
) -> DVec3 {
    let norm = f.normal.normalize();
    let light_dir = (LIGHT_POS - f.frag).normalize();
    let ambient = 0.1 * light_color;
    let diff = norm.dot(light_dir).max(0.0);
    let diffuse = diff * light_color;
    let view_dir = (f.eye - f.frag).normalize();
    let reflect_dir = -light_dir - 2.0 * norm.dot(-light_dir) * norm;
    let spec = view_dir.dot(reflect_dir).max(0.0).powf(32.0);
    let specular = 0.5 * spec * light_color;
    let on = |b: bool, v: DVec3| if b { v } else { DVec3::ZERO };
    (on(ambient_on, ambient) + on(diffuse_on, diffuse) + on(specular_on, specular)) * object
}

fn shade(stage: stages::Lighting, f: &Fragment) -> DVec3 {
    reference::shade(stage.material, stage.light, f.normal, f.frag, f.eye)
}

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).abs().max_element() < 1e-12
}

#[test]
fn colors_is_light_times_object() {
    let light = DVec3::new(0.33, 0.42, 0.18);
    for f in fragments().iter().take(50) {
        assert!(close(shade(stages::colors(CORAL, light), f), light * CORAL));
    }
}

#[test]
fn ambient_diffuse_and_basic_lighting_match_the_lectures_shaders() {
    let light = DVec3::new(1.0, 0.9, 0.8);
    for f in &fragments() {
        assert!(close(
            shade(stages::ambient_lighting(CORAL, light, LIGHT_POS), f),
            lecture_basic(CORAL, light, f, true, false, false)
        ));
        assert!(close(
            shade(stages::diffuse_lighting(CORAL, light, LIGHT_POS), f),
            lecture_basic(CORAL, light, f, true, true, false)
        ));
        assert!(close(
            shade(stages::basic_lighting(CORAL, light, LIGHT_POS), f),
            lecture_basic(CORAL, light, f, true, true, true)
        ));
    }
}

/// The lecture's Materials / Light Properties shader.
fn lecture_material(
    m: DMaterial,
    ambient: DVec3,
    diffuse: DVec3,
    specular: DVec3,
    f: &Fragment,
) -> DVec3 {
    let norm = f.normal.normalize();
    let light_dir = (LIGHT_POS - f.frag).normalize();
    let diff = norm.dot(light_dir).max(0.0);
    let view_dir = (f.eye - f.frag).normalize();
    let reflect_dir = -light_dir - 2.0 * norm.dot(-light_dir) * norm;
    let spec = view_dir.dot(reflect_dir).max(0.0).powf(m.shininess);
    ambient * m.ambient + diffuse * (diff * m.diffuse) + specular * (spec * m.specular)
}

#[test]
fn material_stages_match_the_lectures_shaders() {
    let gold = candela::material_table::by_name("gold").unwrap().material;
    let [a, d, s] = stages::LIGHT_INTENSITIES;
    for f in &fragments() {
        let full = shade(stages::materials_full_intensity(gold, LIGHT_POS), f);
        assert!(close(
            full,
            lecture_material(gold, DVec3::ONE, DVec3::ONE, DVec3::ONE, f)
        ));
        let props = shade(stages::light_properties(gold, LIGHT_POS), f);
        assert!(close(
            props,
            lecture_material(gold, DVec3::splat(a), DVec3::splat(d), DVec3::splat(s), f)
        ));
    }
}

#[test]
fn light_colors_follow_the_lectures_sines() {
    let m = candela::material_table::by_name("white plastic")
        .unwrap()
        .material;
    for t in [0.0, 0.5, 1.7, 12.3, 1e3] {
        let stage = stages::light_colors(m, LIGHT_POS, t);
        let c = DVec3::new((t * 2.0f64).sin(), (t * 0.7f64).sin(), (t * 1.3f64).sin());
        assert!(close(stage.light.diffuse, c * 0.5));
        assert!(close(stage.light.ambient, c * 0.5 * 0.2));
        for f in fragments().iter().take(100) {
            assert!(close(
                shade(stage, f),
                lecture_material(m, c * 0.1, c * 0.5, DVec3::ONE, f)
            ));
        }
    }
}

#[test]
fn phase_is_twice_the_time_reduced_in_f64() {
    use std::f64::consts::PI;
    for t in [0.0, 1.0, 1.5, 1e3, 1e5, 1e7, 1e12, -3.0] {
        let a = candela::phase_angle(t);
        assert!((-PI..=PI).contains(&a), "{t}: {a}");
        // The same angle as 2t: sin and cos agree to f64 rounding of 2t.
        let tolerance = 4.0 * f64::EPSILON * (2.0 * t).abs().max(1.0);
        assert!(((2.0 * t).sin() - a.sin()).abs() <= tolerance, "{t}");
        assert!(((2.0 * t).cos() - a.cos()).abs() <= tolerance, "{t}");
        assert_eq!(candela::phase(t), a as f32);
    }
    assert!((candela::phase_angle(PI / 2.0 + 1e-9) - (-PI + 2e-9)).abs() < 1e-12);
    // Near t = 1e5 s an f32 time is off by up to 4 ms (ulp/2), so 2t by 8e-3 rad; the f64 phase
    // is good to f32 rounding.
    let t = 100_000.123f64;
    let naive_phase_error = (2.0 * f64::from(t as f32) - 2.0 * t).abs();
    assert!(naive_phase_error > 1e-3, "{naive_phase_error}");
    let exact = candela::reference::wrap_angle(2.0 * t);
    let angle = f64::from(candela::phase(t));
    assert!((angle - exact).abs() < 1e-6, "{angle} vs {exact}");
}
