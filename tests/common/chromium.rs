//! The browser of the browser tests, for the test binaries that open one (with candela's
//! feature `browser`): `#[path = ".../tests/common/chromium.rs"] mod chromium;`. Each binary
//! takes the function it needs.
#![allow(dead_code)]

/// The browser of the browser tests (Chromium's WebGPU), or `None` where there is none: then
/// the test prints SKIPPED, except under CI (`CI` set), which installs one and fails without it.
pub fn browser() -> Option<candela::browser::Browser> {
    let found = candela::browser::Browser::find();
    if found.is_none() {
        assert!(
            std::env::var_os("CI").is_none(),
            "CI needs a browser for this test: install Debian's chromium (or set CANDELA_BROWSER)"
        );
        eprintln!("SKIPPED: no chromium on the PATH (set CANDELA_BROWSER to run it)");
    }
    found
}

/// [`browser`], except on the GL run of a suite (`WGPU_BACKEND=gl`): a browser's WebGPU is the
/// same whatever wgpu's backend, so its tests run once, with the Vulkan run.
pub fn browser_once() -> Option<candela::browser::Browser> {
    if std::env::var("WGPU_BACKEND").is_ok_and(|b| b.eq_ignore_ascii_case("gl")) {
        eprintln!("SKIPPED: the browser's WebGPU is the same on every WGPU_BACKEND");
        return None;
    }
    browser()
}
