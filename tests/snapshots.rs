//! The composed WGSL of every public function's GPU kernel, in its readable form, under insta:
//! any change to what candela generates shows up in review. (A test binary of its own: insta's
//! `glob!`-style failure bookkeeping is process-wide.)

#[test]
fn composed_kernels() {
    let mut shaders = candela::Shaders::new().unwrap();
    let mut settings = insta::Settings::clone_current();
    settings.set_prepend_module_to_snapshot(false);
    settings.set_omit_expression(true);
    settings.bind(|| {
        for case in candela::verify::cases() {
            let source = case.call.kernel_source().unwrap();
            let composed = shaders
                .compose("kernel.wgsl", &source, &case.call.defs)
                .unwrap();
            let name = case.name().replace("::", "__");
            let module = naga::front::wgsl::parse_str(&composed.wgsl)
                .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&composed.wgsl)));
            candela::validate(&name, module).unwrap_or_else(|e| panic!("{name}: {e}"));
            insta::assert_snapshot!(name, composed.wgsl);
        }
    });
}
