//! Random inputs from each function's domain, rounded to the f32s the GPU receives.

use glam::{DMat3, DVec3, Mat3, Vec3};
use rand::Rng;
use rand::rngs::StdRng;

/// Uniform in [lo, hi).
pub fn uniform(rng: &mut StdRng, lo: f64, hi: f64) -> f32 {
    rng.random_range(lo..hi) as f32
}

/// Log-uniform in [lo, hi).
pub fn log_uniform(rng: &mut StdRng, lo: f64, hi: f64) -> f64 {
    (rng.random_range(lo.ln()..hi.ln())).exp()
}

/// A uniformly distributed unit vector, rounded to f32 (so within a few ULP of unit length).
pub fn unit(rng: &mut StdRng) -> Vec3 {
    loop {
        let v = DVec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let len = v.length();
        if len > 1e-3 && len <= 1.0 {
            return (v / len).as_vec3();
        }
    }
}

/// A point in the box [-half, half)^3.
pub fn point(rng: &mut StdRng, half: f64) -> Vec3 {
    Vec3::new(
        uniform(rng, -half, half),
        uniform(rng, -half, half),
        uniform(rng, -half, half),
    )
}

/// A colour with channels in [lo, hi).
pub fn color(rng: &mut StdRng, lo: f64, hi: f64) -> Vec3 {
    Vec3::new(
        uniform(rng, lo, hi),
        uniform(rng, lo, hi),
        uniform(rng, lo, hi),
    )
}

/// A shininess: mostly the lecture's range [1, 256], and the extremes 1e-3 to 1e4.
pub fn shininess(rng: &mut StdRng) -> f32 {
    if rng.random_bool(0.75) {
        uniform(rng, 1.0, 256.0)
    } else {
        log_uniform(rng, 1e-3, 1e4) as f32
    }
}

/// A random rotation.
pub fn rotation(rng: &mut StdRng) -> DMat3 {
    let axis = unit(rng).as_dvec3();
    DMat3::from_axis_angle(
        axis.normalize(),
        rng.random_range(0.0..std::f64::consts::TAU),
    )
}

/// A model matrix `R1 diag(s) R2` with scales log-uniform in [1e-3, 1e3] and a random mirror.
pub fn model_matrix(rng: &mut StdRng) -> Mat3 {
    let mut scale = DVec3::new(
        log_uniform(rng, 1e-3, 1e3),
        log_uniform(rng, 1e-3, 1e3),
        log_uniform(rng, 1e-3, 1e3),
    );
    if rng.random_bool(0.5) {
        scale.x = -scale.x;
    }
    (rotation(rng) * DMat3::from_diagonal(scale) * rotation(rng)).as_mat3()
}

/// Magnitudes of the stress inputs: zero, subnormal, the smallest normal, and 1e-20 to 1e20.
pub const STRESS_SCALES: [f32; 11] = [
    0.0,
    1e-40,
    f32::MIN_POSITIVE,
    1e-20,
    1e-10,
    1e-5,
    1.0,
    1e5,
    1e10,
    1e20,
    3e38,
];

/// The shininess values of the stress inputs: 0, tiny, the lecture's and huge, and below 0.
pub const STRESS_SHININESS: [f32; 8] = [0.0, 1e-4, 1.0, 10.0, 32.0, 128.0, 1e4, -1.0];

/// Directions for stress inputs: the axes both ways, a diagonal, and two unit vectors.
pub fn stress_directions() -> Vec<Vec3> {
    let mut out = vec![
        Vec3::X,
        -Vec3::X,
        Vec3::Y,
        -Vec3::Y,
        Vec3::Z,
        -Vec3::Z,
        Vec3::ONE.normalize(),
    ];
    out.push(Vec3::new(0.0, 0.6, 0.8));
    out.push(Vec3::new(-0.48, 0.6, -0.64));
    out
}

/// Vectors of every stress scale in every stress direction, plus mixed magnitudes.
pub fn stress_vectors() -> Vec<Vec3> {
    let mut out = Vec::new();
    for d in stress_directions() {
        for s in STRESS_SCALES {
            out.push(d * s);
        }
    }
    out.push(Vec3::new(1e20, 1e-20, 1.0));
    out.push(Vec3::new(-3e38, 1e-40, 0.0));
    out.push(Vec3::new(1e-40, -1e-40, 1e-40));
    // The ordinary path's domain edges, a step inside and a step outside: lengths 2^-50 and
    // 2^-63 (where dot(v, v) stops being a normal f32), components 2^60 and the clamp 2^63.
    for edge in ORDINARY_EDGES {
        for d in [
            Vec3::X,
            Vec3::new(-0.6, 0.0, 0.8),
            Vec3::splat(3f32.sqrt().recip()),
        ] {
            out.push(d * edge);
        }
    }
    out
}

/// Lengths and magnitudes at the ordinary path's edges, a binade inside and outside each:
/// 2^-50 (the domain's shortest vector), 2^-63 (dot(v, v) leaves the normal range), 2^60 (its
/// largest coordinate), 2^63 (the clamp).
pub const ORDINARY_EDGES: [f32; 8] = [
    8.881_784e-16,   // 2^-50
    4.440_892e-16,   // 2^-51
    1.084_202_2e-19, // 2^-63
    5.421_011e-20,   // 2^-64
    1.152_921_5e18,  // 2^60
    2.305_843e18,    // 2^61
    9.223_372e18,    // 2^63
    1.844_674_4e19,  // 2^64
];

/// Pairs (n, l) that are parallel, antiparallel, perpendicular, grazing from either side (by
/// 1e-3 and 1e-7 rad) and behind.
pub fn stress_pairs() -> Vec<(Vec3, Vec3)> {
    let mut out = Vec::new();
    for n in stress_directions() {
        let t = n.any_orthonormal_vector();
        out.push((n, n));
        out.push((n, -n));
        out.push((n, t));
        for eps in [1e-3f32, 1e-7, -1e-3, -1e-7] {
            out.push((n, (t + eps * n).normalize()));
        }
        out.push((n, (-n + 0.3 * t).normalize()));
    }
    out
}

/// Model matrices: singular (a zero scale on each axis, rank 1, zero), mirrored, anisotropy up to
/// 1e6, and uniform scales from 1e-19 to 1e19, each under two rotations.
pub fn stress_matrices() -> Vec<Mat3> {
    let rotations = [
        DMat3::IDENTITY,
        DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.9),
    ];
    let mut diagonals = vec![
        DVec3::new(0.0, 1.0, 1.0),
        DVec3::new(1.0, 0.0, 1.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::ZERO,
        DVec3::new(-1.0, 1.0, 1.0),
        DVec3::new(-1.0, -1.0, -1.0),
        DVec3::new(1.0, 1e-2, 1e-4),
        DVec3::new(1.0, 1e-3, 1e-6),
        DVec3::new(-1.0, 1e-3, 1e-6),
        DVec3::new(1e3, 1.0, 1e-3),
    ];
    for e in [-19, -15, -13, -10, -5, 0, 5, 10, 12, 13, 15, 19] {
        diagonals.push(DVec3::splat(10f64.powi(e)));
        diagonals.push(DVec3::new(-1.0, 1.0, 1.0) * 10f64.powi(e));
    }
    // The ordinary path's scales, 2^-20 to 2^20, a binade inside and outside each end, and its
    // clamp of the entries, 2^40.
    for e in [-21, -20, 20, 21, 40, 41] {
        diagonals.push(DVec3::splat(2f64.powi(e)));
        diagonals.push(DVec3::new(-1.0, 1.0, 1.0) * 2f64.powi(e));
    }
    let mut out = Vec::new();
    for r in rotations {
        for d in &diagonals {
            out.push((r * DMat3::from_diagonal(*d) * r.transpose()).as_mat3());
        }
    }
    out
}

/// Grid points at radii 0, 1e-40, 1e-30, 1e-20, 1e-10, either side of 0.1, on the lecture's
/// grid, and far out, in two directions.
pub fn stress_ripple_points() -> Vec<glam::Vec2> {
    let radii = [
        0.0f32, 1e-40, 1e-30, 1e-20, 1e-10, 1e-3, 0.099_999, 0.1, 0.100_001, 1.0, 3.3, 5.0, 1e3,
        1e6, 1e20,
    ];
    let mut out = Vec::new();
    for r in radii {
        out.push(glam::Vec2::new(r, 0.0));
        out.push(glam::Vec2::new(-0.6 * r, 0.8 * r));
    }
    out
}

/// Times for the ripple's phase, out to 1e7 s.
pub const STRESS_TIMES: [f64; 7] = [0.0, 0.3, 1.0, 1e3, 1e5, 1e6, 1e7];

/// LearnOpenGL's attenuation table: (distance covered, Kc, Kl, Kq).
pub const LEARNOPENGL_FALLOFF: [(f32, f32, f32, f32); 12] = [
    (7.0, 1.0, 0.7, 1.8),
    (13.0, 1.0, 0.35, 0.44),
    (20.0, 1.0, 0.22, 0.20),
    (32.0, 1.0, 0.14, 0.07),
    (50.0, 1.0, 0.09, 0.032),
    (65.0, 1.0, 0.07, 0.017),
    (100.0, 1.0, 0.045, 0.0075),
    (160.0, 1.0, 0.027, 0.0028),
    (200.0, 1.0, 0.022, 0.0019),
    (325.0, 1.0, 0.014, 0.0007),
    (600.0, 1.0, 0.007, 0.0002),
    (3250.0, 1.0, 0.0014, 0.000_007),
];

/// A falloff `((Kc, Kl, Kq), range)`: a row of LearnOpenGL's table, the inverse square with a
/// range of 1 to 50, or coefficients log-uniform in [1e-6, 1e2] (some 0) with or without a range.
pub fn falloff(rng: &mut StdRng) -> ([f32; 3], f32) {
    match rng.random_range(0..3) {
        0 => {
            let (_, kc, kl, kq) = LEARNOPENGL_FALLOFF[rng.random_range(0..12)];
            ([kc, kl, kq], 0.0)
        }
        1 => ([0.0, 0.0, 1.0], uniform(rng, 1.0, 50.0)),
        _ => {
            let mut k = || {
                if rng.random_bool(0.2) {
                    0.0
                } else {
                    log_uniform(rng, 1e-6, 1e2) as f32
                }
            };
            let mut k = [k(), k(), k()];
            if k == [0.0; 3] {
                k[0] = 1.0;
            }
            let range = if rng.random_bool(0.5) {
                uniform(rng, 0.5, 30.0)
            } else {
                0.0
            };
            (k, range)
        }
    }
}

/// Falloffs of the stress inputs: the table's ends, the inverse square with and without a range,
/// all coefficients 0, negative ones, a negative and a subnormal range, coefficients beyond
/// 2^40, a constant term alone, and tiny ones.
pub fn stress_falloffs() -> Vec<([f32; 3], f32)> {
    vec![
        ([1.0, 0.7, 1.8], 0.0),
        ([1.0, 0.0014, 0.000_007], 0.0),
        ([0.0, 0.0, 1.0], 0.0),
        ([0.0, 0.0, 1.0], 10.0),
        ([0.0, 0.0, 0.0], 0.0),
        ([0.0, 0.0, 0.0], 5.0),
        ([-1.0, -0.5, -2.0], 0.0),
        ([1.0, -0.5, 0.1], -3.0),
        ([1.0, 0.1, 0.01], 1e-40),
        ([3e38, 1e20, 1e30], 0.0),
        ([2.0, 0.0, 0.0], 1e20),
        ([1e-30, 0.0, 0.0], 0.0),
        ([0.0, 1e-20, 0.0], 1.0),
    ]
}

/// Cone cosines `(cos_inner, cos_outer)` of the stress inputs: the lecture's 12.5 and 17.5
/// degrees, equal cones, an inner cone wider than the outer, angles 0 and pi and pi / 2, cones
/// a rounding apart.
pub fn stress_cones() -> Vec<(f32, f32)> {
    let c = |deg: f64| deg.to_radians().cos() as f32;
    vec![
        (c(12.5), c(17.5)),
        (c(10.0), c(10.0)),
        (c(30.0), c(10.0)),
        (1.0, 1.0),
        (1.0, -1.0),
        (-1.0, -1.0),
        (c(90.0), c(90.0)),
        (c(0.0), c(90.0)),
        (0.9, f32::from_bits(0.9f32.to_bits() + 1)),
        (f32::from_bits(0.9f32.to_bits() + 1), 0.9),
    ]
}

/// The intensities (ambient, diffuse, specular) of a random light: ambient in [-0.2, 0.2),
/// diffuse in [-1, 1) (the lecture's colours may be negative), specular in [0, 1).
pub fn intensities(rng: &mut StdRng) -> [Vec3; 3] {
    [
        color(rng, -0.2, 0.2),
        color(rng, -1.0, 1.0),
        color(rng, 0.0, 1.0),
    ]
}

/// A random material: colours in [0, 1), the lecture's shininess range and its extremes.
pub fn material(rng: &mut StdRng) -> crate::Material {
    crate::Material::new(
        color(rng, 0.0, 1.0),
        color(rng, 0.0, 1.0),
        color(rng, 0.0, 1.0),
        shininess(rng),
    )
}

/// A directional light shining in a random direction of length 0.1 to 10.
pub fn directional_light(rng: &mut StdRng) -> crate::layout::DirectionalLight {
    let direction = unit(rng) * uniform(rng, 0.1, 10.0);
    let [ambient, diffuse, specular] = intensities(rng);
    crate::layout::DirectionalLight {
        direction,
        ambient,
        diffuse,
        specular,
    }
}

/// A point light in [-10, 10)^3 with a random [`falloff`].
pub fn point_light(rng: &mut StdRng) -> crate::layout::PointLight {
    let position = point(rng, 10.0);
    let (attenuation, range) = falloff(rng);
    let [ambient, diffuse, specular] = intensities(rng);
    crate::layout::PointLight {
        position,
        range,
        attenuation: attenuation.into(),
        ambient,
        diffuse,
        specular,
    }
}

/// A spotlight in [-10, 10)^3 aimed near `target`, with an inner half-angle of 0 to 35 degrees
/// and an outer one up to 25 degrees wider (sometimes equal), and a random [`falloff`].
pub fn spot_light(rng: &mut StdRng, target: Vec3) -> crate::layout::SpotLight {
    let point = point_light(rng);
    let aim = target - point.position + unit(rng) * uniform(rng, 0.0, 3.0);
    let direction = if aim.length() > 1e-3 { aim } else { unit(rng) };
    let inner = uniform(rng, 0.0, 0.6);
    let outer = if rng.random_bool(0.1) {
        inner
    } else {
        inner + uniform(rng, 0.0, 0.45)
    };
    crate::layout::SpotLight {
        position: point.position,
        range: point.range,
        direction,
        cos_inner: f64::from(inner).cos() as f32,
        attenuation: point.attenuation,
        cos_outer: f64::from(outer).cos() as f32,
        ambient: point.ambient,
        diffuse: point.diffuse,
        specular: point.specular,
    }
}

/// Cosines of the stress inputs: 0, subnormal, tiny, grazing, half, one ulp below 1, 1, and
/// outside [0, 1] (a back face, a vector longer than 1, huge).
pub const STRESS_COSINES: [f32; 11] = [
    0.0, 1e-40, 1e-20, 1e-7, 0.01, 0.5, 0.99999994, 1.0, -0.5, 2.0, 1e20,
];

/// GGX roughnesses of the stress inputs: 0 (a mirror), subnormal, tiny, the clamp's
/// smallest, smooth, half, 1, and outside [0, 1].
pub const STRESS_ROUGHNESS: [f32; 9] = [0.0, 1e-40, 1e-20, 0.002025, 0.01, 0.5, 1.0, -1.0, 2.0];

/// A cosine in [0, 1]: uniform, or within 1e-3 of either end (grazing and head-on).
pub fn cosine(rng: &mut StdRng) -> f32 {
    match rng.random_range(0..4) {
        0 => uniform(rng, 0.0, 1e-3),
        1 => uniform(rng, 0.999, 1.0),
        _ => uniform(rng, 0.0, 1.0),
    }
}

/// A GGX roughness as materials give it: a perceptual roughness uniform in [0.045, 1],
/// squared in f64 and rounded.
pub fn roughness(rng: &mut StdRng) -> f32 {
    let p = f64::from(uniform(rng, 0.045, 1.0));
    (p * p) as f32
}
