//! `candela::spot` on the GPU against its twins, and the cone's shape: full inside the inner
//! cone, none outside the outer, smooth and monotone between, a hard edge where the cones meet.

mod common;

use candela::reference::{self, DPointLight, DSpotLight};
use glam::DVec3;

fn cos(deg: f64) -> f64 {
    deg.to_radians().cos()
}

#[test]
fn the_cone_is_full_inside_none_outside_and_smooth_between() {
    let (phi, gamma) = (cos(12.5), cos(17.5));
    assert_eq!(reference::spot_cone(1.0, phi, gamma), 1.0);
    assert_eq!(reference::spot_cone(phi, phi, gamma), 1.0);
    assert_eq!(reference::spot_cone(gamma, phi, gamma), 0.0);
    assert_eq!(reference::spot_cone(cos(40.0), phi, gamma), 0.0);
    let mut last = 1.0;
    for i in 0..=100 {
        let deg = 12.5 + 5.0 * f64::from(i) / 100.0;
        let c = reference::spot_cone(cos(deg), phi, gamma);
        assert!(c <= last && (0.0..=1.0).contains(&c), "{deg}: {c}");
        last = c;
    }
    // smoothstep: zero slope at both cones, so a step h in theta moves it by about
    // 3 (h / epsilon)^2, second order (LearnOpenGL's linear t would move it by h / epsilon).
    let (h, epsilon) = (1e-6, phi - gamma);
    let second_order = 3.0 * (h / epsilon).powi(2) * 1.001;
    assert!(reference::spot_cone(gamma + h, phi, gamma) <= second_order);
    assert!(1.0 - reference::spot_cone(phi - h, phi, gamma) <= second_order);
}

#[test]
fn equal_or_crossed_cones_have_a_hard_edge_at_the_outer() {
    let c = cos(10.0);
    assert_eq!(reference::spot_cone(cos(9.0), c, c), 1.0);
    assert_eq!(reference::spot_cone(cos(11.0), c, c), 0.0);
    // An inner cone wider than the outer: still the outer's hard edge.
    assert_eq!(reference::spot_cone(cos(9.0), cos(20.0), cos(10.0)), 1.0);
    assert_eq!(reference::spot_cone(cos(11.0), cos(20.0), cos(10.0)), 0.0);
    // Angles pi and 0: every direction, and only the axis.
    assert_eq!(reference::spot_cone(-1.0, -1.0, -1.0), 1.0);
    assert_eq!(reference::spot_cone(1.0, 1.0, 1.0), 1.0);
    assert_eq!(reference::spot_cone(cos(0.1), 1.0, 1.0), 0.0);
    // The same on the GPU.
    let call = common::call("candela::spot::spot_cone");
    let f = |x: f64| x as f32;
    let inputs = [
        [f(cos(9.0)), f(cos(20.0)), f(cos(10.0))],
        [f(cos(11.0)), f(cos(20.0)), f(cos(10.0))],
        [-1.0, -1.0, -1.0],
        [1.0, 1.0, 1.0],
        [f(cos(0.1)), 1.0, 1.0],
        [0.0, f(cos(10.0)), f(cos(10.0))],
    ];
    let out = common::run(&call, &inputs.concat());
    assert_eq!(out, [1.0, 0.0, 1.0, 1.0, 0.0, 0.0]);
}

#[test]
fn a_spot_light_is_its_point_light_cut_by_the_cone() {
    let torch = DSpotLight {
        position: DVec3::new(0.0, 0.0, 3.0),
        range: 0.0,
        direction: DVec3::NEG_Z,
        cos_inner: cos(12.5),
        attenuation: DVec3::new(1.0, 0.09, 0.032),
        cos_outer: cos(17.5),
        ambient: DVec3::splat(0.1),
        diffuse: DVec3::splat(0.8),
        specular: DVec3::ONE,
    };
    let point: DPointLight = torch.point();
    for x in [0.0, 0.5, 0.8, 0.9, 2.0] {
        let frag = DVec3::new(x, 0.0, 0.0);
        let spot = reference::spot_incidence(torch, frag);
        let p = reference::point_incidence(point, frag);
        let theta = p.truncate().dot(DVec3::Z);
        let cone = reference::spot_cone(theta, torch.cos_inner, torch.cos_outer);
        assert_eq!(spot.truncate(), p.truncate());
        assert!((spot.w - p.w * cone).abs() < 1e-15);
    }
    // A zero axis: every fragment counts as 90 degrees off it.
    let blind = DSpotLight {
        direction: DVec3::ZERO,
        ..torch
    };
    assert_eq!(reference::spot_incidence(blind, DVec3::ZERO).w, 0.0);
    let wide = DSpotLight {
        cos_inner: -1.0,
        cos_outer: -1.0,
        ..blind
    };
    assert!(reference::spot_incidence(wide, DVec3::ZERO).w > 0.0);
}
