//! The composed WGSL of every public function's GPU kernel, made readable, under insta: any
//! change to what candela generates shows up in review. (A test binary of its own: insta's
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
            let composed = shaders.compose("kernel.wgsl", &source, &[]).unwrap();
            let name = case.name().replace("::", "__");
            insta::assert_snapshot!(name, candela::readable(&composed.wgsl));
        }
    });
}
