/// The coefficients `S3, S5, S7, S9` of `candela::trig`, as the f32s the WGSL declares:
/// `P(y) = y + S3 y^3 + S5 y^5 + S7 y^7 + S9 y^9`, sin's f32 minimax polynomial on
/// [-pi/2, pi/2] for the absolute error, with the linear term fixed at 1.
pub const SIN_COEFFICIENTS: [f32; 4] = [
    -0.166_666_57,
    0.008_333_009,
    -0.000_198_060_5,
    2.598_921_8e-6,
];

/// `sin x`, of the f32 input exactly. Twin of `candela::trig::sine` on [-pi, pi].
pub fn sine(x: f64) -> f64 {
    x.sin()
}

/// `cos x`, of the f32 input exactly. Twin of `candela::trig::cosine` on [-pi, pi].
pub fn cosine(x: f64) -> f64 {
    x.cos()
}

/// `P(y) = y + y^3 (S3 + y^2 (S5 + y^2 (S7 + y^2 S9)))` with [`SIN_COEFFICIENTS`] in exact
/// (f64) arithmetic: what `candela::trig` evaluates after its fold, before any f32 rounding. The
/// bound model measures the polynomial's truncation `|P(y) - sin y|` with it.
pub fn sin_polynomial(y: f64) -> f64 {
    let [s3, s5, s7, s9] = SIN_COEFFICIENTS.map(f64::from);
    let z = y * y;
    y + y * z * (s3 + z * (s5 + z * (s7 + z * s9)))
}
