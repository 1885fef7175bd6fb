//! `candela::microfacet`'s and `candela::diffuse::burley`'s twins against the forms Filament
//! publishes ("Physically Based Rendering in Filament", section 4: D_GGX, V_SmithGGXCorrelated,
//! F_Schlick, Fd_Burley), written out here from the document's equations, to f64 rounding; and
//! the textbook landmarks.

use std::f64::consts::PI;

use candela::reference;
use rand::{Rng, SeedableRng};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-13 * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn the_twins_are_filaments_published_forms() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    for _ in 0..100_000 {
        let (nh, nv, nl, lh): (f64, f64, f64, f64) = (
            rng.random_range(0.0..1.0),
            rng.random_range(0.0..1.0),
            rng.random_range(0.0..1.0),
            rng.random_range(0.0..1.0),
        );
        let alpha = reference::roughness_from_perceptual(rng.random_range(0.045..1.0));
        // D_GGX: a = NoH roughness, k = roughness / (1 - NoH^2 + a^2), D = k^2 / pi (with
        // 1 - NoH^2 as (1 - NoH)(1 + NoH), exact enough in f64 to compare to 1e-13).
        let a = nh * alpha;
        let k = alpha / ((1.0 - nh) * (1.0 + nh) + a * a);
        let d = k * k / PI;
        assert!(
            close(reference::distribution_ggx(nh, alpha), d),
            "D({nh}, {alpha})"
        );
        // And the textbook arrangement, alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2), away from
        // the peak, where its own cancellation in f64 stays below the comparison.
        if nh <= 0.9 {
            let a2 = alpha * alpha;
            let textbook = a2 / (PI * (nh * nh * (a2 - 1.0) + 1.0).powi(2));
            assert!(
                close(reference::distribution_ggx(nh, alpha), textbook),
                "textbook D({nh}, {alpha})"
            );
        }
        // V_SmithGGXCorrelated: 0.5 / (NoL sqrt(NoV^2 (1 - a2) + a2) + NoV sqrt(NoL^2 (1 - a2) + a2)).
        let a2 = alpha * alpha;
        let v = 0.5
            / (nl * (nv * nv * (1.0 - a2) + a2).sqrt() + nv * (nl * nl * (1.0 - a2) + a2).sqrt());
        if nv > 1e-3 || nl > 1e-3 {
            assert!(
                close(reference::visibility_smith_ggx(nv, nl, alpha), v),
                "V({nv}, {nl}, {alpha})"
            );
        }
        // Fd_Burley: f90 = 0.5 + 2 roughness LoH^2, F_Schlick(1, f90, NoL) F_Schlick(1, f90, NoV) / pi.
        let f90 = 0.5 + 2.0 * alpha * lh * lh;
        let schlick = |u: f64| 1.0 + (f90 - 1.0) * (1.0 - u).powi(5);
        let fd = schlick(nl) * schlick(nv) / PI;
        assert!(
            close(reference::burley(nv, nl, lh, alpha), fd),
            "Fd({nv}, {nl}, {lh}, {alpha})"
        );
    }
}

#[test]
fn the_terms_meet_their_landmarks() {
    // D peaks at n.h = 1 with 1 / (pi alpha^2), and is 1 / pi everywhere for alpha = 1.
    for alpha in [0.002025, 0.01, 0.25, 1.0] {
        let peak = reference::distribution_ggx(1.0, alpha);
        assert!(close(peak, 1.0 / (PI * alpha * alpha)), "{alpha}");
    }
    for nh in [0.0, 0.3, 1.0] {
        assert!(close(reference::distribution_ggx(nh, 1.0), 1.0 / PI));
    }
    // Head-on (n.v = n.l = 1) Smith's G is 1 for every roughness, so V = G / (4 n.v n.l) = 1/4.
    for alpha in [0.002025, 0.25, 1.0] {
        assert!(close(
            reference::visibility_smith_ggx(1.0, 1.0, alpha),
            0.25
        ));
    }
    // The perceptual roughness is clamped and squared once.
    assert_eq!(
        reference::roughness_from_perceptual(0.0),
        reference::MIN_PERCEPTUAL_ROUGHNESS.powi(2)
    );
    assert_eq!(reference::roughness_from_perceptual(0.5), 0.25);
    assert_eq!(reference::roughness_from_perceptual(2.0), 1.0);
    // Burley is Lambert's 1 / pi head-on for a smooth surface, and stays in [0.25, 6.25] / pi.
    assert!(close(reference::burley(1.0, 1.0, 1.0, 0.25), 1.0 / PI));
    assert!(close(reference::burley(0.0, 0.0, 0.0, 1.0), 0.25 / PI));
    assert!(close(reference::burley(0.0, 0.0, 1.0, 1.0), 6.25 / PI));
}

/// The cheaper visibility forms against the height-correlated one: the separable form never
/// exceeds it and meets it head-on; Hammon's meets it at alpha = 0 and 1, and is Filament's
/// fast form (written out here from Filament's listing). Their largest relative departures over
/// the domain are printed.
#[test]
fn the_visibility_forms_meet_the_height_correlated_one_where_they_should() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(12);
    let mut worst = [0.0f64; 2];
    for _ in 0..100_000 {
        let (nv, nl): (f64, f64) = (rng.random_range(0.01..1.0), rng.random_range(0.01..1.0));
        let alpha = reference::roughness_from_perceptual(rng.random_range(0.045..1.0));
        let correlated = reference::visibility_smith_ggx(nv, nl, alpha);
        let separable = reference::visibility_smith_ggx_separable(nv, nl, alpha);
        let hammon = reference::visibility_hammon(nv, nl, alpha);
        // V_SmithGGXCorrelated_Fast.
        let a = alpha;
        let fast = 0.5 / (nl * (nv * (1.0 - a) + a) + nv * (nl * (1.0 - a) + a));
        assert!(
            close(hammon, fast),
            "{nv} {nl} {alpha}: {hammon} against {fast}"
        );
        assert!(separable <= correlated * (1.0 + 1e-15), "{nv} {nl} {alpha}");
        for (w, form) in worst.iter_mut().zip([separable, hammon]) {
            *w = w.max((form / correlated - 1.0).abs());
        }
    }
    println!(
        "largest relative departure from the height-correlated form: separable {:.3}, Hammon {:.3}",
        worst[0], worst[1]
    );
    for (nv, nl) in [(0.3, 0.7), (0.05, 0.9), (1.0, 0.2)] {
        for alpha in [0.0, 1.0] {
            let correlated = reference::visibility_smith_ggx(nv, nl, alpha);
            let form = reference::visibility_hammon(nv, nl, alpha);
            assert!(
                close(form, correlated),
                "{nv} {nl} {alpha}: {form} against {correlated}"
            );
        }
        let head_on = reference::visibility_smith_ggx_separable(1.0, nl, 0.3);
        assert!(close(
            head_on,
            reference::visibility_smith_ggx(1.0, nl, 0.3)
        ));
    }
}
