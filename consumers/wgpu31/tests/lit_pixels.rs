//! candela's composed WGSL text on this crate's wgpu: every lit pixel against the f64 twin.

#[test]
fn candelas_text_lights_the_sphere_on_another_wgpu_as_the_twin_does() {
    let report = candela_wgpu31::render_and_check().expect("the pipeline builds and draws");
    eprintln!("{report:?}");
    assert!(report.pixels > 150, "{} pixels", report.pixels);
    assert!(report.failures.is_empty(), "{:#?}", report.failures);
    // The sphere is lit: its centre faces the lamp's side and the camera.
    assert!(report.centre[0] > 100, "{:?}", report.centre);
}

#[test]
fn the_text_is_candelas_composition_not_naga_ir() {
    let text = candela_wgpu31::composed_text().unwrap();
    assert!(text.contains("fn shade("), "{text}");
    assert!(!text.contains("#import"));
}
