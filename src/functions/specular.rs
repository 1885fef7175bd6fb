//! `candela::specular` (`wgsl/specular.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    use crate::reference::normalize_or_zero;

    /// `pow(saturate(cos_angle), max(shininess, 0))`, and 0 where `cos_angle <= 0`.
    /// Twin of `candela::specular::specular_power`.
    pub fn specular_power(cos_angle: f64, shininess: f64) -> f64 {
        let x = cos_angle.clamp(0.0, 1.0);
        if x > 0.0 {
            x.powf(shininess.max(0.0))
        } else {
            0.0
        }
    }

    /// Phong's term, `pow(max(dot(v, reflect(-l, n)), 0), shininess)`, with
    /// `reflect(i, n) = i - 2 dot(n, i) n`. Twin of `candela::specular::phong`.
    pub fn phong(normal: DVec3, light_dir: DVec3, view_dir: DVec3, shininess: f64) -> f64 {
        let incident = -light_dir;
        let reflect_dir = incident - 2.0 * normal.dot(incident) * normal;
        specular_power(view_dir.dot(reflect_dir), shininess)
    }

    /// Blinn-Phong's term, `pow(max(dot(n, normalize(l + v)), 0), shininess)`; 0 where `l + v = 0`.
    /// Twin of `candela::specular::blinn_phong`.
    pub fn blinn_phong(normal: DVec3, light_dir: DVec3, view_dir: DVec3, shininess: f64) -> f64 {
        let halfway = normalize_or_zero(light_dir + view_dir);
        specular_power(normal.dot(halfway), shininess)
    }

    /// The specular term without defs: [`phong`]. Twin of `candela::specular::specular` (which is
    /// [`blinn_phong`] under `CANDELA_BLINN_PHONG`).
    pub fn specular(normal: DVec3, light_dir: DVec3, view_dir: DVec3, shininess: f64) -> f64 {
        phong(normal, light_dir, view_dir, shininess)
    }

    impl crate::defs::Lobe {
        /// The lobe's twin: [`phong`] or [`blinn_phong`] of `(n, l, v, shininess)`.
        pub fn twin(self, normal: DVec3, light_dir: DVec3, view_dir: DVec3, shininess: f64) -> f64 {
            match self {
                crate::defs::Lobe::Phong => phong(normal, light_dir, view_dir, shininess),
                crate::defs::Lobe::BlinnPhong => {
                    blinn_phong(normal, light_dir, view_dir, shininess)
                }
            }
        }
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::{BVec3, Bounded, U, ULP};
    use crate::defs::NumericRange;
    use crate::functions::vector::bound::normalize_zero_bounded;
    use crate::reference;

    /// `specular_power(cos_angle, shininess) = min(pow(saturate(x), max(s, 0)), 1)`, 0 where x <= 0.
    ///
    /// The base's error goes through exactly (x^s is monotone on [0, 1]). pow's own error, from
    /// `exp2(s log2 x)` with P = s log2 x <= 0 and r = 2^P:
    ///   r [ln 2 (s 2^-21 + 3 ULP |P| + u |P|) + (3 + 2 |P|) ULP]
    /// = r (ln 2 s 2^-21 + 3 ULP) + r |P| (ln 2 (u + 3 ULP) + 2 ULP),
    /// with `r |P| <= 1 / (e ln 2)` and at most `hi^s |P(lo)|` over the base's range.
    pub fn specular_power(cos_angle: f32, shininess: f32) -> Bounded {
        specular_power_bounded(Bounded::input(cos_angle), shininess)
    }

    pub(crate) fn specular_power_bounded(cos_angle: Bounded, shininess: f32) -> Bounded {
        let s = f64::from(shininess).max(0.0);
        let f = |x: f64| reference::specular_power(x, s);
        let x = cos_angle.value.clamp(0.0, 1.0);
        let lo = cos_angle.lo().clamp(0.0, 1.0);
        let hi = cos_angle.hi().clamp(0.0, 1.0);
        let value = f(x);
        let propagated = (f(hi) - value).max(value - f(lo));
        let own = if hi == 0.0 {
            0.0
        } else {
            let r_hi = f(hi);
            let p_lo = if s == 0.0 { 0.0 } else { s * lo.log2().abs() };
            let r_p = (r_hi * p_lo).min(1.0 / (std::f64::consts::E * std::f64::consts::LN_2));
            let ln2 = std::f64::consts::LN_2;
            let first = r_hi * (ln2 * s * 2f64.powi(-21) + 3.0 * ULP);
            let second = r_p * (ln2 * (U + 3.0 * ULP) + 2.0 * ULP);
            // Second-order terms of 2^(P + dP) = 2^P (1 + ln 2 dP + ...).
            1.01 * (first + second)
        };
        // The final min(., 1) is 1-Lipschitz and the exact value is at most 1: no further error.
        Bounded::exact(value).with_error(propagated + own + crate::accuracy::FLUSH)
    }

    /// `phong(n, l, v, s)`: `reflect(-l, n) = -l - 2 dot(n, -l) n` and `dot(v, r)`, rounded step by
    /// step, then [`specular_power`].
    pub fn phong(normal: Vec3, light_dir: Vec3, view_dir: Vec3, shininess: f32) -> Bounded {
        phong_bounded(
            BVec3::input(normal),
            BVec3::input(light_dir),
            BVec3::input(view_dir),
            shininess,
        )
    }

    pub(crate) fn phong_bounded(n: BVec3, l: BVec3, v: BVec3, shininess: f32) -> Bounded {
        let incident = -l;
        let twice = n.dot(incident) * 2.0;
        let reflect_dir = incident - n.scale(twice);
        specular_power_bounded(v.dot(reflect_dir), shininess)
    }

    /// `blinn_phong(n, l, v, s)`: the half vector `normalize_or_zero(l + v)`, `dot(n, h)`, then
    /// [`specular_power`].
    pub fn blinn_phong(
        normal: Vec3,
        light_dir: Vec3,
        view_dir: Vec3,
        shininess: f32,
        range: NumericRange,
    ) -> Bounded {
        blinn_phong_bounded(
            BVec3::input(normal),
            BVec3::input(light_dir),
            BVec3::input(view_dir),
            shininess,
            range,
        )
    }

    pub(crate) fn blinn_phong_bounded(
        n: BVec3,
        l: BVec3,
        v: BVec3,
        shininess: f32,
        range: NumericRange,
    ) -> Bounded {
        let halfway = normalize_zero_bounded(l + v, range);
        specular_power_bounded(n.dot(halfway), shininess)
    }

    /// `specular(n, l, v, s)` without defs: [`phong`].
    pub fn specular(normal: Vec3, light_dir: Vec3, view_dir: Vec3, shininess: f32) -> Bounded {
        phong(normal, light_dir, view_dir, shininess)
    }

    impl crate::defs::Lobe {
        /// The lobe's bound: [`phong`] or [`blinn_phong`] of `(n, l, v, shininess)` on `range`'s
        /// path.
        pub fn bound(
            self,
            normal: Vec3,
            light_dir: Vec3,
            view_dir: Vec3,
            shininess: f32,
            range: NumericRange,
        ) -> Bounded {
            let input = BVec3::input;
            self.bounded(
                input(normal),
                input(light_dir),
                input(view_dir),
                shininess,
                range,
            )
        }

        /// [`Lobe::bound`](crate::defs::Lobe::bound) of directions that carry their own bounds.
        pub(crate) fn bounded(
            self,
            n: BVec3,
            l: BVec3,
            v: BVec3,
            shininess: f32,
            range: NumericRange,
        ) -> Bounded {
            match self {
                crate::defs::Lobe::Phong => phong_bounded(n, l, v, shininess),
                crate::defs::Lobe::BlinnPhong => blinn_phong_bounded(n, l, v, shininess, range),
            }
        }
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::specular`: specular_power, phong, blinn_phong, specular.

    use rand::Rng;
    use rand::rngs::StdRng;

    use glam::{DVec3, Vec3, vec3};

    use crate::verify::cases::one;
    use crate::verify::sample::{
        STRESS_SHININESS, log_uniform, shininess, stress_pairs, uniform, unit,
    };
    use crate::verify::{Case, Declaration, Measure};

    /// A specular term's arguments: n, l, v and the shininess.
    type Lobe = (Vec3, Vec3, Vec3, f32);
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::specular::specular_power",
            domain: "cos in [-0.2, 1], shininess 1..256 and 1e-3..1e4",
            rule: "pow = exp2(s log2 x): log2 2^-21 abs on [0.5, 2] else 3 ULP, exp2 3 + 2|x| ULP",
            sample: |rng, _| {
                let x = if rng.random_bool(0.5) {
                    uniform(rng, -0.2, 1.0)
                } else {
                    1.0 - log_uniform(rng, 1e-7, 1.0) as f32
                };
                (x, shininess(rng))
            },
            edges: || {
                vec![
                    (0.0, 0.0),
                    (1.0, 0.0),
                    (0.5, 0.0),
                    (-1.0, 5.0),
                    (1.5, 2.0),
                    (0.5, -3.0),
                    (1e-30, 128.0),
                    (0.9, 1e4),
                    (0.999, 1e-4),
                ]
            },
            stress: stress_specular_power,
            check: |(x, s), g, _| {
                one(
                    g,
                    reference::specular_power(f64::from(x), f64::from(s)),
                    accuracy::specular_power(x, s),
                )
            },
        }.case(),
        Declaration {
            function: "candela::specular::phong",
            domain: "unit n, l, v (half of the v near the mirror direction), shininess 1e-3..1e4",
            rule: "reflect and dot by their formulas (γ(3)), then pow's rule",
            sample: |rng, _| phong_sample(rng, false),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g, _| check_specular(a, g, reference::phong, accuracy::phong),
        }.case(),
        Declaration {
            function: "candela::specular::blinn_phong",
            domain: "unit n, l, v (half of the v near the mirror direction), shininess 1e-3..1e4",
            rule: "half vector by normalize's rule, dot γ(3), then pow's rule",
            sample: |rng, _| phong_sample(rng, true),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g, range| {
                check_specular(a, g, reference::blinn_phong, |n, l, v, s| {
                    accuracy::blinn_phong(n, l, v, s, range)
                })
            },
        }.case(),
        Declaration {
            function: "candela::specular::specular",
            domain: "as for phong (no defs: specular is phong)",
            rule: "as for phong",
            sample: |rng, _| phong_sample(rng, false),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g, _| check_specular(a, g, reference::specular, accuracy::specular),
        }.case(),
    ]
    }

    /// A specular term's (n, l, v, shininess) against its twin and bound.
    fn check_specular(
        (n, l, v, s): Lobe,
        gpu: f32,
        twin: fn(DVec3, DVec3, DVec3, f64) -> f64,
        bound: impl Fn(Vec3, Vec3, Vec3, f32) -> accuracy::Bounded,
    ) -> Measure {
        one(
            gpu,
            twin(n.as_dvec3(), l.as_dvec3(), v.as_dvec3(), f64::from(s)),
            bound(n, l, v, s),
        )
    }

    fn phong_sample(rng: &mut StdRng, blinn: bool) -> Lobe {
        let n = unit(rng);
        let l = unit(rng);
        let v = if rng.random_bool(0.5) {
            let n64 = n.as_dvec3();
            let l64 = l.as_dvec3();
            let mirror = if blinn {
                2.0 * n64 * n64.dot(l64) - l64
            } else {
                -l64 + 2.0 * n64.dot(l64) * n64
            };
            let jitter = unit(rng).as_dvec3() * log_uniform(rng, 1e-4, 0.5);
            (mirror + jitter).normalize().as_vec3()
        } else {
            unit(rng)
        };
        (n, l, v, shininess(rng))
    }

    fn specular_edges() -> Vec<Lobe> {
        let z = Vec3::Z;
        let s = 0.6f32;
        let c = 0.8f32;
        vec![
            (z, z, z, 32.0),
            (z, z, z, 0.0),
            (z, z, Vec3::NEG_Z, 0.0),
            (z, vec3(0.0, s, c), vec3(0.0, -s, c), 128.0),
            (z, Vec3::NEG_Z, z, 32.0),
            (z, vec3(0.0, s, c), vec3(0.0, -s, -c), 32.0),
            (z, vec3(0.0, s, c), vec3(0.0, -s, c), 1e-4),
            (z, vec3(0.0, s, c), vec3(0.0, -s, c), 1e4),
            (z, Vec3::X, Vec3::NEG_X, 8.0),
        ]
    }

    fn stress_specular_power() -> Vec<(f32, f32)> {
        let bases = [
            -1.0f32,
            -1e-7,
            0.0,
            1e-30,
            1e-7,
            0.5,
            1.0 - 1e-7,
            1.0,
            1.000_001,
        ];
        bases
            .iter()
            .flat_map(|&b| STRESS_SHININESS.map(|s| (b, s)))
            .collect()
    }

    fn stress_specular() -> Vec<Lobe> {
        let mut out = Vec::new();
        for (n, l) in stress_pairs() {
            let n64 = n.as_dvec3();
            let l64 = l.as_dvec3();
            let mirror = (-l64 + 2.0 * n64.dot(l64) * n64).as_vec3();
            // The mirror direction, the normal, the light itself and its opposite (l = -v).
            for v in [mirror, n, l, -l] {
                for s in STRESS_SHININESS {
                    out.push((n, l, v, s));
                }
            }
        }
        out
    }
}
