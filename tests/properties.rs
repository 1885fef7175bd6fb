//! Properties of the f64 twin (`candela::reference`), by proptest: the bounds of each term, unit
//! normals, invariance of `shade` under moving and turning the whole scene, and Blinn-Phong
//! meeting Phong where the geometry makes them coincide.

use candela::reference::{self, DLight, DMaterial};
use glam::{DMat3, DQuat, DVec2, DVec3};
use proptest::prelude::*;

fn unit() -> impl Strategy<Value = DVec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not too short", |(x, y, z)| {
            DVec3::new(*x, *y, *z).length() > 1e-3
        })
        .prop_map(|(x, y, z)| DVec3::new(x, y, z).normalize())
}

fn point(half: f64) -> impl Strategy<Value = DVec3> {
    (-half..half, -half..half, -half..half).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn color() -> impl Strategy<Value = DVec3> {
    (0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn scene() -> impl Strategy<Value = (DMaterial, DLight, DVec3, DVec3, DVec3)> {
    (
        (color(), color(), color(), 0.0..256.0f64),
        (point(10.0), color(), color(), color()),
        unit(),
        point(5.0),
        point(10.0),
    )
        .prop_map(
            |((a, d, s, shininess), (position, la, ld, ls), n, frag, eye)| {
                (
                    DMaterial {
                        ambient: a,
                        diffuse: d,
                        specular: s,
                        shininess,
                    },
                    DLight {
                        position,
                        ambient: la,
                        diffuse: ld,
                        specular: ls,
                    },
                    n,
                    frag,
                    eye,
                )
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn lambert_is_between_0_and_1(n in unit(), l in unit()) {
        let d = reference::lambert(n, l);
        prop_assert!((0.0..=1.0 + 1e-15).contains(&d), "{d}");
    }

    #[test]
    fn phong_and_blinn_phong_are_between_0_and_1(n in unit(), l in unit(), v in unit(), s in -10.0..1e4f64) {
        for spec in [reference::phong(n, l, v, s), reference::blinn_phong(n, l, v, s), reference::specular_power(n.dot(v) * 1.5, s)] {
            prop_assert!((0.0..=1.0).contains(&spec), "{spec}");
        }
    }

    #[test]
    fn normals_are_unit(p in (-50.0..50.0f64, -50.0..50.0f64), t in 0.0..1e4f64, du in unit(), dv in unit(), slope in (-1e6..1e6f64, -1e6..1e6f64)) {
        let phase = candela::phase_angle(t);
        let n = reference::ripple_normal(DVec2::new(p.0, p.1), phase);
        prop_assert!((n.length() - 1.0).abs() < 1e-12 && n.z > 0.0, "{n}");
        let h = reference::height_field_normal(slope.0, slope.1);
        prop_assert!((h.length() - 1.0).abs() < 1e-12 && h.z > 0.0, "{h}");
        let c = reference::parametric_normal(du * 1e10, dv * 1e-10);
        if du.cross(dv).length() > 1e-9 {
            prop_assert!((c.length() - 1.0).abs() < 1e-12, "{c}");
            prop_assert!(c.dot(du).abs() < 1e-9 && c.dot(dv).abs() < 1e-9);
        }
    }

    #[test]
    fn shade_is_unchanged_when_the_whole_scene_moves_or_turns(
        (m, l, n, frag, eye) in scene(),
        axis in unit(),
        angle in 0.0..std::f64::consts::TAU,
        offset in point(100.0),
    ) {
        let q = DQuat::from_axis_angle(axis, angle);
        let move_point = |p: DVec3| q * p + offset;
        let moved = DLight { position: move_point(l.position), ..l };
        let a = reference::shade(m, l, n, frag, eye);
        let b = reference::shade(m, moved, q * n, move_point(frag), move_point(eye));
        prop_assert!((a - b).abs().max_element() < 1e-9 * (1.0 + a.abs().max_element()), "{a} vs {b}");
    }

    #[test]
    fn blinn_phong_meets_phong_on_the_mirror_direction_and_at_the_light(n in unit(), l in unit(), s in 0.1..256.0f64) {
        // The light on the lit side.
        let l = if n.dot(l) < 0.0 { -l } else { l };
        prop_assume!(n.dot(l) > 1e-3);
        let mirror = -l + 2.0 * n.dot(l) * n;
        prop_assert!((reference::phong(n, l, mirror, s) - 1.0).abs() < 1e-9);
        prop_assert!((reference::blinn_phong(n, l, mirror, s) - 1.0).abs() < 1e-9);
        // The light along the normal, seen from there: both lobes at their peak.
        prop_assert!((reference::phong(n, n, n, s) - reference::blinn_phong(n, n, n, s)).abs() < 1e-12);
    }

    #[test]
    fn the_normal_matrix_is_a_positive_multiple_of_the_inverse_transpose(
        axis in unit(), angle in 0.0..std::f64::consts::TAU, scale in (0.01..100.0f64, 0.01..100.0f64, 0.01..100.0f64), mirror in any::<bool>()
    ) {
        let mut s = DVec3::new(scale.0, scale.1, scale.2);
        if mirror { s.x = -s.x; }
        let m = DMat3::from_axis_angle(axis, angle) * DMat3::from_diagonal(s);
        let n = reference::normal_matrix(m);
        let it = m.inverse().transpose();
        let ratio = n.x_axis.x / it.x_axis.x;
        prop_assert!(ratio > 0.0);
        prop_assert!((n - it * ratio).to_cols_array().iter().all(|x| x.abs() < 1e-9 * n.to_cols_array().iter().fold(0.0f64, |a, b| a.max(b.abs()))));
    }

    #[test]
    fn normalize_ignores_positive_scale(v in unit(), e in -120i32..120) {
        let s = 2f64.powi(e);
        let a = reference::normalize_or_zero(v);
        let b = reference::normalize_or_zero(v * s);
        prop_assert!((a - b).length() < 1e-15);
    }
}
