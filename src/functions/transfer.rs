//! `candela::transfer` (`wgsl/transfer.wgsl`) on the Rust side: the f64 twin of each of its
//! functions ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    /// Where the sRGB curve turns from its toe to the power law (`SRGB_TOE`, 0.0031308 as the
    /// f32 the shader holds, so both pick the same branch for every input).
    pub const SRGB_TOE: f64 = 0.0031308f32 as f64;

    /// The brightest light the tone maps take, 2^60 (`MAX_RADIANCE`).
    pub const MAX_RADIANCE: f64 = 1_152_921_504_606_846_976.0;

    /// The sRGB curve, per channel clamped to [0, 1]: `12.92 c` up to the toe, else
    /// `1.055 c^(1 / 2.4) - 0.055`. Twin of `candela::transfer::linear_to_srgb`.
    pub fn linear_to_srgb(linear: DVec3) -> DVec3 {
        linear.clamp(DVec3::ZERO, DVec3::ONE).map(|c| {
            if c <= SRGB_TOE {
                12.92 * c
            } else {
                1.055 * c.powf(1.0 / 2.4) - 0.055
            }
        })
    }

    /// Where the inverse sRGB curve's toe ends (`SRGB_KNEE`, 0.04045 as the f32 the shader
    /// holds).
    pub const SRGB_KNEE: f64 = 0.04045f32 as f64;

    /// The inverse sRGB curve, per channel clamped to [0, 1]: `c / 12.92` up to the knee, else
    /// `((c + 0.055) / 1.055)^2.4`. Twin of `candela::transfer::srgb_to_linear`.
    pub fn srgb_to_linear(srgb: DVec3) -> DVec3 {
        srgb.clamp(DVec3::ZERO, DVec3::ONE).map(|c| {
            if c <= SRGB_KNEE {
                c / 12.92
            } else {
                ((c + 0.055) / 1.055).powf(2.4)
            }
        })
    }

    /// Reinhard's `c / (1 + c)`, per channel clamped to [0, 2^60]. Twin of
    /// `candela::transfer::tonemap_reinhard`.
    pub fn tonemap_reinhard(color: DVec3) -> DVec3 {
        color
            .clamp(DVec3::ZERO, DVec3::splat(MAX_RADIANCE))
            .map(|c| c / (1.0 + c))
    }

    /// Where Khronos PBR Neutral starts to compress (`NEUTRAL_START`, 0.76 as the f32 the
    /// shader holds, so both pick the same side for every input).
    pub const NEUTRAL_START: f64 = 0.76f32 as f64;

    /// Khronos PBR Neutral's desaturation (`NEUTRAL_DESATURATION`).
    pub const NEUTRAL_DESATURATION: f64 = 0.15;

    /// Khronos PBR Neutral, with the channels clamped to [0, 2^60]: the offset
    /// `x - 6.25 x^2` (x < 0.08) or 0.04 of the smallest channel x taken off; below a peak of
    /// 0.76 that is the result, above it the peak is compressed to
    /// `1 - d^2 / (peak + d - 0.76)`, `d = 1 - 0.76`, and the colour mixed towards white by
    /// `g = 1 - 1 / (0.15 (peak - new_peak) + 1)`. Twin of
    /// `candela::transfer::tonemap_pbr_neutral`.
    pub fn tonemap_pbr_neutral(color: DVec3) -> DVec3 {
        let c = color.clamp(DVec3::ZERO, DVec3::splat(MAX_RADIANCE));
        let x = c.min_element();
        let offset = if x < 0.08f32 as f64 {
            x - 6.25 * x * x
        } else {
            0.04
        };
        let s = c - offset;
        let peak = s.max_element();
        if peak < NEUTRAL_START {
            return s;
        }
        let d = 1.0 - NEUTRAL_START;
        let new_peak = 1.0 - d * d / (peak + d - NEUTRAL_START);
        let g = 1.0 - 1.0 / (NEUTRAL_DESATURATION * (peak - new_peak) + 1.0);
        (s * (new_peak / peak)).lerp(DVec3::splat(new_peak), g)
    }

    /// Narkowicz's ACES fit, `saturate(c (2.51 c + 0.03) / (c (2.43 c + 0.59) + 0.14))`, per
    /// channel clamped to [0, 2^60]. Twin of `candela::transfer::tonemap_aces`.
    pub fn tonemap_aces(color: DVec3) -> DVec3 {
        color
            .clamp(DVec3::ZERO, DVec3::splat(MAX_RADIANCE))
            .map(|c| (c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14)).clamp(0.0, 1.0))
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::order::{clamp, max, min, select};
    use crate::accuracy::{BVec3, Bounded, U, ULP};
    use crate::reference::{
        MAX_RADIANCE, NEUTRAL_DESATURATION, NEUTRAL_START, SRGB_KNEE, SRGB_TOE,
    };

    /// `pow(x, y)` for an exact x in [2^-126, 2] and an f32 constant's exact value `y` (the
    /// shader holds it rounded to f32): WGSL's `exp2(y log2 x)`, with `log2` 2^-21 absolute on
    /// [0.5, 2] and 3 ULP elsewhere, the product u, the constant's rounding, and `exp2`
    /// 3 + 2|p| ULP of its argument p.
    fn pow_exact_base(x: f64, y: f64) -> Bounded {
        let y32 = f64::from(y as f32);
        let log = x.log2();
        let log_error = if (0.5..=2.0).contains(&x) {
            2f64.powi(-21)
        } else {
            3.0 * ULP * log.abs()
        };
        let p = y * log;
        let p_error =
            (y32 - y).abs() * log.abs() + y32 * log_error + U * y32 * (log.abs() + log_error);
        let value = 2f64.powf(p);
        let spread = 2f64.powf(p_error);
        let propagated = value * (spread - 1.0);
        let own = (3.0 + 2.0 * (p.abs() + p_error)) * ULP * value * spread;
        Bounded::exact(value).with_error(propagated + own)
    }

    /// `linear_to_srgb(c)` per channel: the clamp exact; up to the toe `12.92 c`, one product
    /// and the constant's rounding; above it `pow(c, 1 / 2.4)` by pow's rule, then `1.055 p -
    /// 0.055` a product, a difference and both constants' rounding. The toe is compared as the
    /// same f32 in the shader and the twin, so the branch never differs.
    pub fn linear_to_srgb(linear: Vec3) -> BVec3 {
        BVec3::input(linear).map(|c| {
            let c = clamp(c, 0.0, 1.0);
            if c.value <= SRGB_TOE {
                Bounded::constant(12.92) * c
            } else {
                Bounded::constant(1.055) * pow_exact_base(c.value, 1.0 / 2.4)
                    - Bounded::constant(0.055)
            }
        })
    }

    /// `srgb_to_linear(c)` per channel: the clamp exact; up to the knee `c / 12.92`, 2.5 ULP and
    /// the constant's rounding; above it the base `(c + 0.055) / 1.055` (a sum u, a quotient
    /// 2.5 ULP, both constants' rounding), then pow's rule at every base the base's bound
    /// allows (pow rises with its base, so at the highest). The knee is compared as the same f32
    /// in the shader and the twin.
    pub fn srgb_to_linear(srgb: Vec3) -> BVec3 {
        BVec3::input(srgb).map(|c| {
            let c = clamp(c, 0.0, 1.0);
            if c.value <= SRGB_KNEE {
                c / Bounded::constant(12.92)
            } else {
                let base = (c + Bounded::constant(0.055)) / Bounded::constant(1.055);
                let (low, high) = (base.value - base.error, base.value + base.error);
                // pow's own error at the ends, where its log2 rule may differ.
                let own = pow_exact_base(high, 2.4)
                    .error
                    .max(pow_exact_base(low, 2.4).error);
                let spread = high.powf(2.4) - base.value.powf(2.4);
                Bounded::exact(base.value.powf(2.4)).with_error(spread + own)
            }
        })
    }

    /// `tonemap_reinhard(c)` per channel: the clamp exact, `1 + c` u, the quotient 2.5 ULP.
    pub fn tonemap_reinhard(color: Vec3) -> BVec3 {
        BVec3::input(color).map(|c| {
            let c = clamp(c, 0.0, MAX_RADIANCE);
            c / (Bounded::exact(1.0) + c)
        })
    }

    /// `tonemap_pbr_neutral(c)`: the clamp, min and max exact; the offset two products, a
    /// difference and 6.25 exact (u each), 0.04 rounded, a select that covers both sides where
    /// `x < 0.08` may go either way; the shifted channels u; the compressed side's `d`, its
    /// square, the sums and the quotients by WGSL's rules (u, 2.5 ULP), `mix` as
    /// `a (1 - g) + b g` (u each); the last select covering the other side where
    /// `peak < 0.76` may go either way (both sides meet there).
    pub fn tonemap_pbr_neutral(color: Vec3) -> BVec3 {
        let c = BVec3::input(color).map(|c| clamp(c, 0.0, MAX_RADIANCE));
        let [r, g, b] = c.0;
        let x = min(r, min(g, b));
        let threshold = f64::from(0.08f32);
        let curve = x - Bounded::exact(6.25) * x * x;
        let flat = Bounded::constant(0.04);
        let offset = if x.value < threshold {
            select(curve, flat, x.hi() >= threshold)
        } else {
            select(flat, curve, x.lo() < threshold)
        };
        let s = c.map(|channel| channel - offset);
        let [s0, s1, s2] = s.0;
        let peak = max(s0, max(s1, s2));
        let p = max(peak, Bounded::exact(NEUTRAL_START));
        let d = Bounded::exact(1.0) - Bounded::exact(NEUTRAL_START);
        let start = Bounded::exact(NEUTRAL_START);
        let new_peak = Bounded::exact(1.0) - d * d / (p + d - start);
        let one = Bounded::exact(1.0);
        let g = one - one / (Bounded::constant(NEUTRAL_DESATURATION) * (p - new_peak) + one);
        let ratio = new_peak / p;
        let compressed = s.map(|channel| channel * ratio * (one - g) + new_peak * g);
        let uncertain = peak.lo() < NEUTRAL_START && peak.hi() >= NEUTRAL_START;
        if peak.value < NEUTRAL_START {
            s.zip(compressed, |a, b| select(a, b, uncertain))
        } else {
            compressed.zip(s, |a, b| select(a, b, uncertain))
        }
    }

    /// `tonemap_aces(c)` per channel: the clamp exact; numerator and denominator two products
    /// and two sums each (u each) and the constants' rounding; the quotient 2.5 ULP; the
    /// saturate exact.
    pub fn tonemap_aces(color: Vec3) -> BVec3 {
        BVec3::input(color).map(|c| {
            let c = clamp(c, 0.0, MAX_RADIANCE);
            let numerator = c * (Bounded::constant(2.51) * c + Bounded::constant(0.03));
            let denominator = c * (Bounded::constant(2.43) * c + Bounded::constant(0.59))
                + Bounded::constant(0.14);
            clamp(numerator / denominator, 0.0, 1.0)
        })
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::transfer`: linear_to_srgb, tonemap_reinhard, tonemap_aces.

    use glam::Vec3;
    use rand::Rng;
    use rand::rngs::StdRng;

    use crate::verify::cases::three;
    use crate::verify::sample::{log_uniform, uniform};
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    /// A linear channel for the sRGB curve: uniform in [-0.25, 1.25), or log-uniform from 1e-6
    /// to 1 (the toe and the dark end of the power law).
    fn linear(rng: &mut StdRng) -> f32 {
        if rng.random_bool(0.5) {
            uniform(rng, -0.25, 1.25)
        } else {
            log_uniform(rng, 1e-6, 1.0) as f32
        }
    }

    /// A radiance for the tone maps: log-uniform from 1e-6 to 1e4, with some exact zeros.
    fn radiance(rng: &mut StdRng) -> f32 {
        if rng.random_bool(0.05) {
            0.0
        } else {
            log_uniform(rng, 1e-6, 1e4) as f32
        }
    }

    fn channels(rng: &mut StdRng, f: fn(&mut StdRng) -> f32) -> Vec3 {
        Vec3::new(f(rng), f(rng), f(rng))
    }

    /// Channels of the stress inputs: negative, subnormal, tiny, around the toe, 1, beyond 1,
    /// the clamp's largest, past it, the f32 maximum.
    const STRESS: [f32; 12] = [
        -1.0,
        1e-40,
        1e-20,
        0.0031308,
        0.003130801,
        0.5,
        1.0,
        1.0000001,
        7.2416573,
        1.1529215e18,
        1e20,
        3e38,
    ];

    fn stress() -> Vec<(Vec3,)> {
        STRESS
            .iter()
            .flat_map(|&a| STRESS.map(|b| (Vec3::new(a, b, 0.0),)))
            .collect()
    }

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::transfer::linear_to_srgb",
                domain: "channels uniform in [-0.25, 1.25) or log-uniform in [1e-6, 1)",
                rule: "toe: one product u; above: pow as exp2(y log2 x) (log2 2^-21 abs on [0.5, 2] else 3 ULP, exp2 3 + 2|p| ULP, the product u), then a product and a difference u; constants rounded",
                sample: |rng, _| (channels(rng, linear),),
                edges: || {
                    [0.0, 0.0031308, 0.04, 0.18, 0.5, 1.0]
                        .map(|c| (Vec3::splat(c),))
                        .to_vec()
                },
                stress,
                check: |(c,), g, _| {
                    three(
                        g,
                        reference::linear_to_srgb(c.as_dvec3()),
                        accuracy::linear_to_srgb(c),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::transfer::srgb_to_linear",
                domain: "channels uniform in [-0.25, 1.25) or log-uniform in [1e-6, 1)",
                rule: "toe: one quotient 2.5 ULP; above: a sum u and a quotient 2.5 ULP, then pow as exp2(y log2 x) over every base they allow; constants rounded",
                sample: |rng, _| (channels(rng, linear),),
                edges: || {
                    [0.0, 0.04045, 0.0405, 0.1, 0.5, 0.73536, 1.0]
                        .map(|c| (Vec3::splat(c),))
                        .to_vec()
                },
                stress,
                check: |(c,), g, _| {
                    three(
                        g,
                        reference::srgb_to_linear(c.as_dvec3()),
                        accuracy::srgb_to_linear(c),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::transfer::tonemap_reinhard",
                domain: "channels log-uniform in [1e-6, 1e4), 5% exactly 0",
                rule: "1 + c u, quotient 2.5 ULP; the clamp exact",
                sample: |rng, _| (channels(rng, radiance),),
                edges: || [0.0, 0.18, 1.0, 16.0].map(|c| (Vec3::splat(c),)).to_vec(),
                stress,
                check: |(c,), g, _| {
                    three(
                        g,
                        reference::tonemap_reinhard(c.as_dvec3()),
                        accuracy::tonemap_reinhard(c),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::transfer::tonemap_pbr_neutral",
                domain: "channels log-uniform in [1e-6, 1e4), 5% exactly 0",
                rule: "min, max, clamp exact; offset and compression products, sums u, quotients 2.5 ULP, constants rounded, mix as a (1 - g) + b g; selects covering both sides near the seams",
                sample: |rng, _| (channels(rng, radiance),),
                edges: || {
                    let seams = [0.0, 0.04, 0.08, 0.5, 0.8, 0.81, 1.0, 4.0, 1e3];
                    let mut out: Vec<_> = seams.map(|c| (Vec3::splat(c),)).to_vec();
                    out.push((Vec3::new(0.8, 0.08, 0.0),));
                    out.push((Vec3::new(1.0, 0.5, 0.25),));
                    out.push((Vec3::new(0.79999995, 0.04, 0.04),));
                    out
                },
                stress,
                check: |(c,), g, _| {
                    three(
                        g,
                        reference::tonemap_pbr_neutral(c.as_dvec3()),
                        accuracy::tonemap_pbr_neutral(c),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::transfer::tonemap_aces",
                domain: "channels log-uniform in [1e-6, 1e4), 5% exactly 0",
                rule: "two products and two sums each side u, constants rounded, quotient 2.5 ULP; clamp and saturate exact",
                sample: |rng, _| (channels(rng, radiance),),
                edges: || {
                    [0.0, 0.18, 1.0, 7.2416573, 16.0]
                        .map(|c| (Vec3::splat(c),))
                        .to_vec()
                },
                stress,
                check: |(c,), g, _| {
                    three(
                        g,
                        reference::tonemap_aces(c.as_dvec3()),
                        accuracy::tonemap_aces(c),
                    )
                },
            }
            .case(),
        ]
    }
}
