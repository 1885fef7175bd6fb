//! `candela::surface` (`wgsl/surface.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use std::f64::consts::{PI, TAU};

    use glam::{DVec2, DVec3, DVec4};

    use crate::reference::{MIN_NORMAL, frexp_scale, normalize_or, normalize_or_zero};

    /// `x - 2 pi k`, `k = round(x / 2 pi)`: the same angle in [-pi, pi].
    /// Twin of `candela::surface::wrap_angle` (which also clamps to the f32 just below pi).
    pub fn wrap_angle(x: f64) -> f64 {
        (x - TAU * (x / TAU).round()).clamp(-PI, PI)
    }

    /// `(p / |p|, |p|)`, the unit direction and the radius of the grid point; the direction is 0 at
    /// the origin (`max(|x|, |y|) < 2^-126`, where it is not reliably available in f32).
    /// Twin of `candela::surface::polar`.
    pub fn polar(p: DVec2) -> DVec3 {
        let r = p.length();
        if p.abs().max_element() < MIN_NORMAL {
            return DVec3::new(0.0, 0.0, r);
        }
        (p / r).extend(r)
    }

    /// `(x, y, cos(2r + phase))` with `r = |p|` and `phase` the angle 2t: the lecture's
    /// `(x, y, cos(2r + 2t))`. Twin of `candela::surface::ripple`.
    pub fn ripple(p: DVec2, phase: f64) -> DVec3 {
        p.extend((2.0 * p.length() + phase).cos())
    }

    /// `(-dz/dx, -dz/dy, 1) = (2 sin(2r + 2t) p / r, 1)`, the normal of [`ripple`] before
    /// normalization; (0, 0, 1) at the origin (`max(|x|, |y|) < 2^-126`), where the gradient has no
    /// limit. Twin of `candela::surface::ripple_normal_unnormalized`.
    pub fn ripple_normal_unnormalized(p: DVec2, phase: f64) -> DVec3 {
        if p.abs().max_element() < MIN_NORMAL {
            return DVec3::Z;
        }
        let r = p.length();
        (2.0 * (2.0 * r + phase).sin() * (p / r)).extend(1.0)
    }

    /// `(m, z)`: [`ripple_normal_unnormalized`] and the height of [`ripple`] at `p`, as one
    /// vector. Twin of `candela::surface::ripple_surface`.
    pub fn ripple_surface(p: DVec2, phase: f64) -> DVec4 {
        ripple_normal_unnormalized(p, phase).extend(ripple(p, phase).z)
    }

    /// The unit normal of [`ripple`], `normalize(-dz/dx, -dz/dy, 1)`; (0, 0, 1) at the origin.
    /// Twin of `candela::surface::ripple_normal`.
    pub fn ripple_normal(p: DVec2, phase: f64) -> DVec3 {
        ripple_normal_unnormalized(p, phase).normalize()
    }

    /// `normalize(-dz_dx, -dz_dy, 1)`. Twin of `candela::surface::height_field_normal`.
    pub fn height_field_normal(dz_dx: f64, dz_dy: f64) -> DVec3 {
        normalize_or(DVec3::new(-dz_dx, -dz_dy, 1.0), DVec3::Z)
    }

    /// `normalize(du x dv)`, or zero where the tangents are parallel or zero.
    /// Twin of `candela::surface::parametric_normal`.
    pub fn parametric_normal(du: DVec3, dv: DVec3) -> DVec3 {
        normalize_or_zero(frexp_scale(du).cross(frexp_scale(dv)))
    }
}

pub mod bound {
    use std::f64::consts::PI;

    use glam::{Vec2, Vec3};

    use crate::accuracy::{BVec3, Bounded, Trig, U};
    use crate::defs::NumericRange;
    use crate::functions::vector::bound::{
        normalize_bounded, normalize_zero_bounded, scaled_bounded,
    };
    use crate::reference::{self, MIN_NORMAL};

    /// The f32 just below pi, the clamp of `wrap_angle`.
    const PI_BELOW: f64 = 3.141_592_502_593_994;
    /// `|f32(2 pi) - 2 pi|`: what each multiple of 2 pi can cost if the implementation folds the
    /// Cody-Waite pair `TWO_PI_HI + TWO_PI_LO` back into one f32 (WGSL allows reassociation).
    const TWO_PI_ERROR: f64 = 1.75e-7;
    /// `RADIUS_CLAMP` of `candela::surface`.
    const RADIUS_CLAMP: f64 = 1_099_511_627_776.0;
    /// `TANGENT_CLAMP` of `candela::surface`, 2^62.
    const TANGENT_CLAMP: f64 = 4_611_686_018_427_387_904.0;
    /// 2^-63: below it, on the ordinary path, `dot(q, q)` is no normal f32.
    const TINY_RADIUS: f64 = 1.0 / 9_223_372_036_854_775_808.0;

    /// `wrap_angle(x)` of a computed angle, as an angle: `value` is `x` wrapped exactly, and the bound
    /// holds modulo 2 pi. The products `k * TWO_PI_*` and the two subtractions are each within
    /// `u |x|`, the constant within `|k| TWO_PI_ERROR`; the clamp can move a result near +-pi by its
    /// distance to `PI_BELOW`.
    pub fn wrap_angle(x: f32) -> Bounded {
        wrap_bounded(Bounded::input(x))
    }

    pub(crate) fn wrap_bounded(x: Bounded) -> Bounded {
        let value = reference::wrap_angle(x.value);
        let magnitude = x.value.abs() + x.error;
        let k = (magnitude / (2.0 * PI)).round() + 1.0;
        let error = x.error + 3.0 * U * magnitude + k * TWO_PI_ERROR + U * PI;
        let clamp_shift = (value.abs() + error - PI_BELOW).max(0.0);
        Bounded::exact(value).with_error(error + clamp_shift)
    }

    /// `sin` and `cos` of a wrapped angle: the angle's error (each is 1-Lipschitz; no two values are
    /// further apart than 2) and the absolute error of `trig`'s sine and cosine on [-pi, pi].
    fn sin_cos(angle: Bounded, trig: Trig) -> (Bounded, Bounded) {
        let propagated = angle.error.min(2.0);
        let at = |v: f64| Bounded::exact(v).with_error(propagated + trig.error());
        (at(angle.value.sin()), at(angle.value.cos()))
    }

    /// The polar form's direction `(p / r, 0)` and radius `r` on the numeric path `range`:
    /// - full range: `dir = normalize_or_zero(q)`, `r = dot(q, dir)`;
    /// - ordinary: `d = dot(q, q)` (γ(1) and a flush per square), `s = inverseSqrt(max(d, 2^-126))`,
    ///   `dir = q s`, `r = d s` (each product rounded). Where `d` may be below 2^-126 the direction
    ///   may be shorter than 1 (within 1 of the unit one) and `r` is within 2^-62 of `|q|`.
    ///
    /// Past 2^40 in a coordinate (the ordinary path's radius is then 2^40 and its direction 0,
    /// the full range's from the coordinates clamped there) the radius is not the true one and
    /// nothing is promised but finiteness.
    fn radius(p: Vec2, range: NumericRange) -> (BVec3, Bounded) {
        let q = BVec3::input2(p, 0.0);
        let (dir, mut r) = match range {
            NumericRange::Full => {
                let dir = normalize_zero_bounded(q, range);
                (dir, q.dot(dir))
            }
            NumericRange::Ordinary => {
                let d = q.dot(q);
                let exact = reference::polar(p.as_dvec2());
                if d.lo() < MIN_NORMAL {
                    let dir = BVec3(std::array::from_fn(|i| {
                        Bounded::exact(if i < 2 { exact[i] } else { 0.0 }).with_error(1.0)
                    }));
                    (dir, Bounded::exact(exact.z).with_error(2.0 * TINY_RADIUS))
                } else {
                    let s = d.inverse_sqrt();
                    (q.scale(s), d * s)
                }
            }
        };
        if f64::from(p.abs().max_element()) > RADIUS_CLAMP {
            r = r.with_error(f64::INFINITY);
            return (dir.map(|c| c.with_error(f64::INFINITY)), r);
        }
        (dir, r)
    }

    /// `polar(p) = (p / r, r)`: `radius`'s direction and radius.
    pub fn polar(p: Vec2, range: NumericRange) -> BVec3 {
        let (dir, r) = radius(p, range);
        BVec3([dir.0[0], dir.0[1], r])
    }

    /// `wrap_angle(2 r + phase)`: 2r exact, the sum rounded, then the reduction.
    fn angle(r: Bounded, phase: f32) -> Bounded {
        wrap_bounded(r * 2.0 + Bounded::input(phase))
    }

    /// `ripple(p, phase)`: x and y are exact; `z = cos(wrap_angle(2 r + phase))`.
    pub fn ripple(p: Vec2, phase: f32, range: NumericRange) -> BVec3 {
        ripple_with(p, phase, range, Trig::Builtin)
    }

    /// [`ripple`] with sine and cosine from `trig` ([`Trig::Accurate`] under
    /// `CANDELA_ACCURATE_TRIG`).
    pub fn ripple_with(p: Vec2, phase: f32, range: NumericRange, trig: Trig) -> BVec3 {
        let (_, r) = radius(p, range);
        let (_, cos) = sin_cos(angle(r, phase), trig);
        BVec3([Bounded::input(p.x), Bounded::input(p.y), cos])
    }

    /// `ripple_normal_unnormalized(p, phase) = (2 s dir, 1)`: the slope `s = sin(wrap_angle(2r +
    /// phase))` (sin's own error and the angle's), each product rounded, dir as `radius` has it.
    pub fn ripple_normal_unnormalized(p: Vec2, phase: f32, range: NumericRange) -> BVec3 {
        ripple_normal_unnormalized_with(p, phase, range, Trig::Builtin)
    }

    /// [`ripple_normal_unnormalized`] with sine and cosine from `trig`.
    pub fn ripple_normal_unnormalized_with(
        p: Vec2,
        phase: f32,
        range: NumericRange,
        trig: Trig,
    ) -> BVec3 {
        let (dir, r) = radius(p, range);
        let (sin, _) = sin_cos(angle(r, phase), trig);
        let twice = sin * 2.0;
        // At the origin dir = 0: m = (0, 0, 1) exactly.
        BVec3([twice * dir.0[0], twice * dir.0[1], Bounded::exact(1.0)])
    }

    /// `ripple_surface(p, phase) = (m, z)`: the same polar form and angle as
    /// [`ripple_normal_unnormalized`] (`m`) and [`ripple`] (`z`), so each component has the bound
    /// of its function.
    pub fn ripple_surface(p: Vec2, phase: f32, range: NumericRange) -> [Bounded; 4] {
        ripple_surface_with(p, phase, range, Trig::Builtin)
    }

    /// [`ripple_surface`] with sine and cosine from `trig`.
    pub fn ripple_surface_with(
        p: Vec2,
        phase: f32,
        range: NumericRange,
        trig: Trig,
    ) -> [Bounded; 4] {
        let m = ripple_normal_unnormalized_with(p, phase, range, trig);
        let z = ripple_with(p, phase, range, trig).0[2];
        [m.0[0], m.0[1], m.0[2], z]
    }

    /// `ripple_normal(p, phase) = m * inverseSqrt(dot(m, m))` for `m` of
    /// [`ripple_normal_unnormalized`]: normalize's ordinary rule, whose clamp and floor cannot act
    /// here (`1 <= |m| <= 2.3`).
    pub fn ripple_normal(p: Vec2, phase: f32, range: NumericRange) -> BVec3 {
        ripple_normal_with(p, phase, range, Trig::Builtin)
    }

    /// [`ripple_normal`] with sine and cosine from `trig`.
    pub fn ripple_normal_with(p: Vec2, phase: f32, range: NumericRange, trig: Trig) -> BVec3 {
        normalize_bounded(
            ripple_normal_unnormalized_with(p, phase, range, trig),
            glam::DVec3::Z,
            NumericRange::Ordinary,
        )
    }

    fn slope_normal(dz_dx: Bounded, dz_dy: Bounded, range: NumericRange) -> BVec3 {
        normalize_bounded(
            BVec3([-dz_dx, -dz_dy, Bounded::exact(1.0)]),
            glam::DVec3::Z,
            range,
        )
    }

    /// `height_field_normal(dz_dx, dz_dy) = normalize_or((-dz_dx, -dz_dy, 1), (0, 0, 1))`.
    pub fn height_field_normal(dz_dx: f32, dz_dy: f32, range: NumericRange) -> BVec3 {
        slope_normal(Bounded::input(dz_dx), Bounded::input(dz_dy), range)
    }

    /// `parametric_normal(du, dv)`: on the full-range path
    /// `normalize_or_zero(cross(frexp_scale(du), frexp_scale(dv)))`; on the ordinary path the
    /// cross product of the tangents clamped to 2^62 (nothing promised but finiteness beyond).
    pub fn parametric_normal(du: Vec3, dv: Vec3, range: NumericRange) -> BVec3 {
        let (a, b) = match range {
            NumericRange::Full => (
                scaled_bounded(BVec3::input(du)),
                scaled_bounded(BVec3::input(dv)),
            ),
            NumericRange::Ordinary => (BVec3::input(du), BVec3::input(dv)),
        };
        let n = normalize_zero_bounded(a.cross(b), range);
        let largest = f64::from(du.abs().max_element().max(dv.abs().max_element()));
        if range == NumericRange::Ordinary && largest > TANGENT_CLAMP {
            return n.map(|c| c.with_error(f64::INFINITY));
        }
        let twin = reference::parametric_normal(du.as_dvec3(), dv.as_dvec3());
        if (n.value() - twin).length() > 1e-9 {
            // The twin calls tangents parallel where the full-range path's scaled cross product is
            // below 2^-126; the ordinary path may still find a direction there, or none.
            return BVec3(std::array::from_fn(|i| {
                Bounded::exact(twin[i]).with_error(2.0)
            }));
        }
        n
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::surface`: wrap_angle, polar, ripple, ripple_normal_unnormalized, ripple_surface,
    //! ripple_normal,
    //! height_field_normal, parametric_normal.

    use glam::{Vec2, Vec3, Vec4, vec3};
    use rand::Rng;
    use rand::rngs::StdRng;

    use crate::defs::NumericRange;
    use crate::verify::cases::{NORMALIZE, three, wide_vector, wide_vector_between};
    use crate::verify::sample::{
        STRESS_SCALES, STRESS_TIMES, log_uniform, stress_ripple_points, stress_vectors, uniform,
    };
    use crate::verify::{Case, Declaration, Measure};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::surface::wrap_angle",
            domain: "x in [-100, 100) and |x| log-uniform up to 1e4; compared modulo 2 pi",
            rule: "Cody-Waite: products and differences u|x|, 2 pi's f32 rounding per multiple",
            sample: |rng, _| {
                let x = if rng.random_bool(0.5) {
                    uniform(rng, -100.0, 100.0)
                } else {
                    log_uniform(rng, 1e-3, 1e4) as f32
                };
                (if rng.random_bool(0.5) { x } else { -x },)
            },
            edges: || {
                use std::f32::consts::PI;
                vec![(0.0,), (PI,), (-PI,), (3.0 * PI,), (1e4,), (-2.5e4,)]
            },
            stress: stress_wrap_angle,
            check: |(x,), g: f32, _| {
                let bound = accuracy::wrap_angle(x);
                let twin = reference::wrap_angle(f64::from(x));
                // The same angle can come out as +pi or -pi: compare modulo 2 pi.
                let diff = reference::wrap_angle(f64::from(g) - twin).abs();
                let near = (twin + diff.copysign(f64::from(g) - twin)) as f32;
                Measure::compare(
                    &[if g.is_finite() { near } else { g }],
                    &[twin],
                    &[bound.error],
                    &[bound.value],
                )
            },
        }.case(),
        Declaration {
            function: "candela::surface::polar",
            domain: "p in [-5, 5)^2 (the lecture's grid) and [-100, 100)^2",
            rule: "ordinary: d = dot(q, q), inverseSqrt(max(d, 2^-126)) 2 ULP, q s and d s rounded; full range: normalize's rule, r = dot(q, dir)",
            sample: |rng, _| (grid_point(rng),),
            edges: || ripple_points().into_iter().map(|p| (p,)).collect(),
            stress: || stress_ripple_points().into_iter().map(|p| (p,)).collect(),
            check: |(p,), g, range| {
                three(g, reference::polar(p.as_dvec2()), accuracy::polar(p, range))
            },
        }.case(),
        Declaration {
            function: "candela::surface::ripple",
            domain: "p in [-5, 5)^2 (the lecture's grid) and [-100, 100)^2, phase of t in [0, 1e4) s",
            rule: "polar's r, 2r + phase rounded, wrap_angle, cos 2^-11 absolute on [-pi, pi]",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |(p, phase), g, range| {
                three(
                    g,
                    reference::ripple(p.as_dvec2(), f64::from(phase)),
                    accuracy::ripple(p, phase, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::surface::ripple_normal_unnormalized",
            domain: "as for ripple",
            rule: "polar's r and direction, sin 2^-11, (2 s dir, 1) rounded",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |(p, phase), g, range| {
                three(
                    g,
                    reference::ripple_normal_unnormalized(p.as_dvec2(), f64::from(phase)),
                    accuracy::ripple_normal_unnormalized(p, phase, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::surface::ripple_surface",
            domain: "as for ripple",
            rule: "ripple_normal_unnormalized's rule for x, y, z, ripple's for w",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |(p, phase), g: Vec4, range| {
                let twin = reference::ripple_surface(p.as_dvec2(), f64::from(phase));
                let bound = accuracy::ripple_surface(p, phase, range);
                Measure::compare(
                    &g.to_array(),
                    &twin.to_array(),
                    &bound.map(|b| b.error),
                    &bound.map(|b| b.value),
                )
            },
        }.case(),
        Declaration {
            function: "candela::surface::ripple_normal",
            domain: "as for ripple",
            rule: "ripple_normal_unnormalized's rule, then normalize's (no clamp or floor acts)",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |(p, phase), g, range| {
                three(
                    g,
                    reference::ripple_normal(p.as_dvec2(), f64::from(phase)),
                    accuracy::ripple_normal(p, phase, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::surface::height_field_normal",
            domain: "slopes of magnitude 1e-30..1e18 (ordinary), 1e-30..1e30 (full range), either sign",
            rule: NORMALIZE,
            sample: |rng, range| {
                let hi = match range {
                    NumericRange::Ordinary => 1e18,
                    NumericRange::Full => 1e30,
                };
                let mut slope = || {
                    let m = log_uniform(rng, 1e-30, hi) as f32;
                    if rng.random_bool(0.5) { m } else { -m }
                };
                (slope(), slope())
            },
            edges: || {
                vec![(0.0, 0.0), (1e30, -1e30), (3e38, 0.0), (1.0, 0.0)]
            },
            stress: stress_slopes,
            check: |(dx, dy), g, range| {
                three(
                    g,
                    reference::height_field_normal(f64::from(dx), f64::from(dy)),
                    accuracy::height_field_normal(dx, dy, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::surface::parametric_normal",
            domain: "tangents of length 1e-7..1e9 (ordinary), 1e-30..1e30 (full range)",
            rule: "cross by its formula (full range: after an exact scaling), then normalize's rule",
            sample: |rng, range| {
                let mut tangent = || match range {
                    NumericRange::Ordinary => wide_vector_between(rng, 1e-7, 1e9),
                    NumericRange::Full => wide_vector(rng),
                };
                (tangent(), tangent())
            },
            edges: || {
                vec![
                    (Vec3::X, Vec3::Y),
                    (vec3(1.0, 2.0, 3.0), vec3(2.0, 4.0, 6.0)),
                    (Vec3::ZERO, Vec3::Y),
                    (Vec3::X * 1e30, Vec3::Y * 1e30),
                    (Vec3::X * 1e-30, Vec3::Y * 1e-30),
                ]
            },
            stress: stress_tangents,
            check: |(du, dv), g, range| {
                three(
                    g,
                    reference::parametric_normal(du.as_dvec3(), dv.as_dvec3()),
                    accuracy::parametric_normal(du, dv, range),
                )
            },
        }.case(),
    ]
    }

    /// A point of the lecture's grid [-5, 5)^2, or one time in five of [-100, 100)^2.
    fn grid_point(rng: &mut StdRng) -> Vec2 {
        let half = if rng.random_bool(0.8) { 5.0 } else { 100.0 };
        Vec2::new(uniform(rng, -half, half), uniform(rng, -half, half))
    }

    fn ripple_sample(rng: &mut StdRng, _: NumericRange) -> (Vec2, f32) {
        let p = grid_point(rng);
        (p, crate::phase(rng.random_range(0.0..1e4)))
    }

    /// The origin, points near it on both sides of where `dot(q, q)` stops being a normal f32
    /// (|q| = 2^-63) and of 2^-126, the grid's corner, the radius clamp (2^40) and beyond.
    fn ripple_points() -> Vec<Vec2> {
        let below = 2f32.powi(-63);
        vec![
            Vec2::ZERO,
            Vec2::new(1e-20, 0.0),
            Vec2::new(1e-20, -1e-20),
            Vec2::new(1e-40, 0.0),
            Vec2::new(below, 0.0),
            Vec2::new(below * 0.75, 0.0),
            Vec2::new(below * 1.5, -below),
            Vec2::new(f32::MIN_POSITIVE, 0.0),
            Vec2::new(0.1, 0.0),
            Vec2::new(0.099_999_99, 0.0),
            Vec2::new(5.0, 5.0),
            Vec2::new(1_099_511_627_776.0, 0.0),
            Vec2::new(1_099_511_627_776.0 * 1.5, 0.0),
            Vec2::new(1e20, -1e20),
            Vec2::new(3e38, 3e38),
        ]
    }

    fn ripple_edges() -> Vec<(Vec2, f32)> {
        let phase = crate::phase(0.3);
        ripple_points().into_iter().map(|p| (p, phase)).collect()
    }

    fn stress_wrap_angle() -> Vec<(f32,)> {
        use std::f32::consts::PI;
        let xs = [
            0.0f32,
            1e-30,
            PI,
            2.0 * PI,
            3.0 * PI,
            1e3,
            1e5,
            1e7,
            1e10,
            3e38,
        ];
        xs.iter().flat_map(|&x| [(x,), (-x,)]).collect()
    }

    fn stress_ripple() -> Vec<(Vec2, f32)> {
        let mut out = Vec::new();
        for p in stress_ripple_points() {
            for t in STRESS_TIMES {
                out.push((p, crate::phase(t)));
            }
        }
        out
    }

    fn stress_slopes() -> Vec<(f32, f32)> {
        let mut out = Vec::new();
        for &a in &STRESS_SCALES {
            for &b in &STRESS_SCALES {
                out.push((a, -b));
            }
        }
        out
    }

    fn stress_tangents() -> Vec<(Vec3, Vec3)> {
        let mut out = Vec::new();
        let vectors = stress_vectors();
        for (i, du) in vectors.iter().enumerate() {
            // Perpendicular, parallel and nearly parallel partners at other scales.
            let other = vectors[(i * 7 + 3) % vectors.len()];
            for dv in [
                du.any_orthonormal_vector() * other.length().max(1e-30),
                *du * 3.0,
                *du + du.any_orthonormal_vector() * du.length() * 1e-6,
                other,
            ] {
                out.push((*du, dv));
            }
        }
        out
    }
}
