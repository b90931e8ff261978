//! Browser tests for the widget, run by `cargo xtask test` in headless Chromium.
//!
//! Placeholder from the build tooling: it proves the wasm-bindgen test runner, ChromeDriver and
//! Chromium work together. The widget's own DOM tests replace or extend it.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn runs_in_a_browser_with_a_document() {
    // `web-sys` is a dependency of the widget, but this placeholder only needs js-sys: the
    // global object of a browser page has a `document`.
    let global = js_sys::global();
    let document = js_sys::Reflect::get(&global, &"document".into()).expect("read document");
    assert!(
        document.is_object(),
        "no document: not running in a browser page"
    );
}
