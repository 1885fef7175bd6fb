#define_import_path baselines::naive

// The textbook formulas candela replaces, kept as measured baselines: the tests show each failing
// where candela's stable formulation does not (bench/tests/baselines.rs), and the benchmarks time them.

// The lecture's transpose(inverse(mat3(model))), with the inverse as cofactor / determinant (WGSL
// has no inverse()): det = s^3 under- or overflows for uniform scales outside about
// [2e-13, 7e12], and its f32 sign can come out wrong at high anisotropy.
fn inverse_transpose(model: mat3x3<f32>) -> mat3x3<f32> {
    let c0 = cross(model[1], model[2]);
    let c1 = cross(model[2], model[0]);
    let c2 = cross(model[0], model[1]);
    let det = dot(model[2], c2);
    return mat3x3<f32>(c0, c1, c2) * (1.0 / det);
}

// The lecture's ripple normal: derive_x = -2 x / r sin(2r + 2t), normalize(cross(t1, t2)):
// 0 / 0 at r = 0.
fn ripple_normal(p: vec2<f32>, t: f32) -> vec3<f32> {
    let r = sqrt(p.x * p.x + p.y * p.y);
    let s = sin(2.0 * r + 2.0 * t);
    let derive_x = -2.0 * p.x / r * s;
    let derive_y = -2.0 * p.y / r * s;
    let t1 = vec3<f32>(1.0, 0.0, derive_x);
    let t2 = vec3<f32>(0.0, 1.0, derive_y);
    return normalize(cross(t1, t2));
}

// The lecture's animated height with the time as an f32 uniform: cos(2r + 2t) loses the phase
// as t grows (ulp(1e5 s) = 8 ms).
fn ripple_height(p: vec2<f32>, t: f32) -> f32 {
    return cos(2.0 * sqrt(p.x * p.x + p.y * p.y) + 2.0 * t);
}

// The lecture's specular term as written: pow(max(dot(v, reflect(-l, n)), 0), s). pow(0, s) is
// undefined for s <= 0, and a negative exponent makes the highlight infinite at its edge.
fn phong(normal: vec3<f32>, light_dir: vec3<f32>, view_dir: vec3<f32>, shininess: f32) -> f32 {
    return pow(max(dot(view_dir, reflect(-light_dir, normal)), 0.0), shininess);
}

// WGSL's normalize: NaN for the zero vector, and dot() overflows beyond |v| ~ 1.8e19.
fn normalize3(v: vec3<f32>) -> vec3<f32> {
    return normalize(v);
}
