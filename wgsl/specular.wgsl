#define_import_path candela::specular

#import candela::vector::normalize_or_zero

// The specular lobe: a cosine raised to the shininess,
//   spec = pow(saturate(cos_angle), shininess)
//   cos_angle: cosine of the angle between the mirror direction and the viewer (or N.H)
//   shininess: the exponent itself (32 in "Basic Lighting", 128 * the table's value for materials)
// Defined everywhere, never NaN:
//   - cos_angle <= 0 gives 0: pow(0, s) is undefined in WGSL for s <= 0, and drivers differ;
//   - shininess <= 0 counts as 0: a flat lobe, 1 wherever cos_angle > 0 (a negative exponent
//     would make the highlight infinite at the lobe's edge);
//   - the result is clamped to 1: WGSL lets pow(1, 1e4) come out as exp2(1e4 2^-21) = 1.0033.
// The clamps are comparisons and selects (see candela::vector): min(x, 1), max(shininess, 0) and
// min(p, 1) each as the select of a comparison.
fn specular_power(cos_angle: f32, shininess: f32) -> f32 {
    let x = select(cos_angle, 1.0, cos_angle > 1.0);
    let p = pow(x, select(shininess, 0.0, 0.0 > shininess));
    return select(0.0, select(p, 1.0, p > 1.0), cos_angle > 0.0);
}

// Phong's specular term: the light mirrored about the normal, compared with the view direction:
//   reflectDir = reflect(-lightDir, norm)
//   spec = pow(max(dot(viewDir, reflectDir), 0), shininess)
//   normal:    unit surface normal (norm)
//   light_dir: unit vector from the fragment towards the light (lightDir)
//   view_dir:  unit vector from the fragment towards the viewer (viewDir)
//   shininess: the exponent (see specular_power for shininess <= 0)
// In [0, 1].
fn phong(normal: vec3<f32>, light_dir: vec3<f32>, view_dir: vec3<f32>, shininess: f32) -> f32 {
    let reflect_dir = reflect(-light_dir, normal);
    return specular_power(dot(view_dir, reflect_dir), shininess);
}

// Blinn-Phong's specular term: the normal compared with the half vector between light and viewer:
//   halfway = normalize(lightDir + viewDir)
//   spec = pow(max(dot(norm, halfway), 0), shininess)
// Arguments as for phong. Where lightDir = -viewDir the half vector does not exist; spec is 0 there.
// In [0, 1]. About 4x Phong's exponent gives a highlight of similar size near normal incidence.
fn blinn_phong(normal: vec3<f32>, light_dir: vec3<f32>, view_dir: vec3<f32>, shininess: f32) -> f32 {
    let halfway = normalize_or_zero(light_dir + view_dir);
    return specular_power(dot(normal, halfway), shininess);
}

// The specular term a scene uses: Blinn-Phong's where CANDELA_BLINN_PHONG is defined, Phong's
// (the lecture's) otherwise. Arguments as for phong.
fn specular(normal: vec3<f32>, light_dir: vec3<f32>, view_dir: vec3<f32>, shininess: f32) -> f32 {
#ifdef CANDELA_BLINN_PHONG
    return blinn_phong(normal, light_dir, view_dir, shininess);
#else
    return phong(normal, light_dir, view_dir, shininess);
#endif // CANDELA_BLINN_PHONG
}
