//! `Material` and `Light` bytes against naga's layouter for the WGSL structs, and the material
//! table against the lecture's (`tests/data/material_table.tsv`, copied verbatim from it).

mod common;

use candela::material_table;

fn assert_layout(name: &str, rust: (usize, Vec<(&str, usize)>)) {
    common::assert_layout(LAYOUT_SHADER, name, rust);
}

const LAYOUT_SHADER: &str = "#import candela::material::{Material, Light}
@group(0) @binding(0) var<uniform> material: Material;
@group(0) @binding(1) var<uniform> light: Light;
@fragment fn fs() -> @location(0) vec4<f32> { return vec4<f32>(material.ambient + light.position, material.shininess); }";

#[test]
fn material_bytes_match_naga_layout() {
    assert_layout(
        "Material",
        encase_layout!(candela::Material: ambient, diffuse, specular, shininess),
    );
}

#[test]
fn light_bytes_match_naga_layout() {
    assert_layout(
        "Light",
        encase_layout!(candela::Light: position, ambient, diffuse, specular),
    );
}

#[test]
fn bytes_hold_the_values_at_the_offsets() {
    let m = candela::Material::new(
        glam::Vec3::ONE,
        glam::Vec3::splat(2.0),
        glam::Vec3::splat(3.0),
        32.0,
    );
    let bytes = m.to_bytes();
    let floats: &[f32] = bytemuck::cast_slice(&bytes);
    assert_eq!(
        floats,
        &[1.0, 1.0, 1.0, 0.0, 2.0, 2.0, 2.0, 0.0, 3.0, 3.0, 3.0, 32.0]
    );
}

#[test]
fn table_matches_the_lecture() {
    let text = include_str!("data/material_table.tsv");
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split('\t').collect())
        .collect();
    assert_eq!(rows.len(), 24);
    assert_eq!(material_table::TABLE.len(), 24);
    for (row, entry) in rows.iter().zip(material_table::TABLE.iter()) {
        let v: Vec<f64> = row[1..].iter().map(|x| x.parse().unwrap()).collect();
        assert_eq!(row[0], entry.name);
        let m = entry.material;
        assert_eq!(m.ambient.to_array(), [v[0], v[1], v[2]], "{}", entry.name);
        assert_eq!(m.diffuse.to_array(), [v[3], v[4], v[5]], "{}", entry.name);
        assert_eq!(m.specular.to_array(), [v[6], v[7], v[8]], "{}", entry.name);
        assert_eq!(entry.table_shininess, v[9], "{}", entry.name);
        // The exponent is the table's fraction of 128.
        assert_eq!(m.shininess, v[9] * 128.0, "{}", entry.name);
    }
}

#[test]
fn shininess_is_the_exponent() {
    let exponent = |name| material_table::by_name(name).unwrap().material.shininess;
    assert!((exponent("emerald") - 76.8).abs() < 1e-12);
    assert_eq!(exponent("black plastic"), 32.0);
    assert_eq!(exponent("red rubber"), 10.0);
    assert!((exponent("brass") - 27.897_436_16).abs() < 1e-6);
}

#[test]
fn lookup_ignores_case_spaces_and_separators() {
    for name in [
        "black plastic",
        "Black_Plastic",
        "black-plastic",
        "BLACKPLASTIC",
    ] {
        assert_eq!(material_table::by_name(name).unwrap().name, "black plastic");
    }
}

#[test]
fn an_unknown_material_is_an_error_that_names_it() {
    let e = material_table::by_name("unobtainium").unwrap_err();
    let message = e.to_string();
    assert!(
        message.contains("unknown material `unobtainium`"),
        "{message}"
    );
    assert!(
        message.contains("emerald") && message.contains("yellow rubber"),
        "{message}"
    );
}
