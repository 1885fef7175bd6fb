//! The browser of the browser tests, for the test binaries that open one (with candela's
//! feature `browser`): `#[path = ".../tests/common/chromium.rs"] mod chromium;`.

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
