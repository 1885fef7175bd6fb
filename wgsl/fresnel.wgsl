#define_import_path candela::fresnel

// How much light a surface reflects rather than refracts, by the angle it arrives at: the F of
// the physically based specular lobe (candela::microfacet).

// Schlick's approximation of Fresnel reflectance:
//   F = f0 + (f90 - f0) (1 - v.h)^5
//   f0:      the reflectance at normal incidence (0.04 for most dielectrics, the base colour
//            for metals)
//   f90:     the reflectance at grazing incidence (1 for every real material; less to dim
//            the rim of a material whose f0 is tiny)
//   v_dot_h: cosine between the view direction and the half vector, clamped to [0, 1]
// f0 at v.h = 1, f90 at v.h = 0; each channel between them. (1 - v.h)^5 is two squarings and
// a product, not pow: exact at 0 and 1, and cheaper.
fn fresnel_schlick(f0: vec3<f32>, f90: f32, v_dot_h: f32) -> vec3<f32> {
    let m = 1.0 - clamp(v_dot_h, 0.0, 1.0);
    let m2 = m * m;
    let m5 = m2 * m2 * m;
    return f0 + (vec3<f32>(f90) - f0) * m5;
}
