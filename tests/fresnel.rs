//! `candela::fresnel`'s twins against the Fresnel equations and the published forms: the exact
//! dielectric Fresnel from the s- and p-polarized reflectances, and Schlick's approximation
//! against it.

use candela::reference;

/// The s- and p-polarized reflectances of the Fresnel equations, from Snell's law (1 under total
/// internal reflection): an independent derivation of the unpolarized reflectance.
fn polarized(cos_i: f64, eta: f64) -> (f64, f64) {
    let sin_t2 = (1.0 - cos_i * cos_i) / (eta * eta);
    if sin_t2 >= 1.0 {
        return (1.0, 1.0);
    }
    let cos_t = (1.0 - sin_t2).sqrt();
    let rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    let rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    (rs * rs, rp * rp)
}

#[test]
fn the_exact_fresnel_is_the_mean_of_the_polarized_reflectances() {
    for eta in [1.0 / 1.5, 1.0 / 1.33, 1.2, 1.33, 1.5, 2.4] {
        for i in 0..=100 {
            let c = f64::from(i) / 100.0;
            let (rs, rp) = polarized(c, eta);
            let exact = reference::fresnel_dielectric(c, eta);
            assert!(
                (exact - 0.5 * (rs + rp)).abs() <= 1e-12,
                "eta {eta}, cos {c}: {exact} against {}",
                0.5 * (rs + rp)
            );
        }
    }
}

#[test]
fn the_exact_fresnel_meets_its_landmarks() {
    // Normal incidence: ((eta - 1) / (eta + 1))^2, 0.04 for glass.
    for eta in [1.33f64, 1.5, 2.4] {
        let f0 = ((eta - 1.0) / (eta + 1.0)).powi(2);
        assert!((reference::fresnel_dielectric(1.0, eta) - f0).abs() <= 1e-15);
    }
    // Grazing incidence reflects everything; an index of 1 reflects nothing; a back face (a
    // negative cosine) is the same angle.
    assert_eq!(reference::fresnel_dielectric(0.0, 1.5), 1.0);
    assert_eq!(reference::fresnel_dielectric(0.5, 1.0), 0.0);
    assert_eq!(
        reference::fresnel_dielectric(-0.3, 1.5),
        reference::fresnel_dielectric(0.3, 1.5)
    );
    // At Brewster's angle (tan theta = eta) the p-polarized part vanishes.
    let eta: f64 = 1.5;
    let brewster = 1.0 / (1.0 + eta * eta).sqrt();
    let (rs, rp) = polarized(brewster, eta);
    assert!(rp < 1e-30);
    assert!((reference::fresnel_dielectric(brewster, eta) - rs / 2.0).abs() <= 1e-15);
    // From inside glass, past the critical angle (sin theta = 1 / 1.5), all light is reflected.
    let critical = (1.0 - 1.0 / (eta * eta)).sqrt();
    assert_eq!(
        reference::fresnel_dielectric(critical * 0.99, 1.0 / eta),
        1.0
    );
    assert!(reference::fresnel_dielectric(critical * 1.01, 1.0 / eta) < 1.0);
}

/// Schlick's approximation with f0 from the index agrees with the exact Fresnel head-on and at
/// grazing incidence; between them, for glass, it is off by 0.036 at most, near grazing (the
/// figure Schlick's approximation is known for).
#[test]
fn schlick_is_within_four_percent_of_the_exact_fresnel_for_glass() {
    let eta: f64 = 1.5;
    let f0 = ((eta - 1.0) / (eta + 1.0)).powi(2);
    let schlick = |c: f64| reference::fresnel_schlick(glam::DVec3::splat(f0), 1.0, c).x;
    assert!((schlick(1.0) - reference::fresnel_dielectric(1.0, eta)).abs() <= 1e-15);
    assert_eq!(schlick(0.0), reference::fresnel_dielectric(0.0, eta));
    let (worst, at) = (0..=10_000)
        .map(|i| {
            let c = f64::from(i) / 10_000.0;
            (
                (schlick(c) - reference::fresnel_dielectric(c, eta)).abs(),
                c,
            )
        })
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    println!("Schlick against the exact Fresnel for glass: {worst:.4} at cos {at}");
    assert!(worst < 0.04 && at < 0.2, "{worst} at cos {at}");
}
