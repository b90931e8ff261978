//! The module's transcendental functions, taken from the browser's `Math`.
//!
//! Rust's `f64::sin` and friends compile, on `wasm32-unknown-unknown`, to a
//! copy of libm inside the module (about 9 KB, most of it the argument
//! reduction for large angles). The page already has the same functions, so
//! these definitions replace libm's weak symbols at link time and call them.
//! Native builds and tests keep the platform's libm.

#![allow(unsafe_code)] // `no_mangle` is an unsafe attribute: these names must be unique in the link.

use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = Math, js_name = sin)]
    fn math_sin(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = cos)]
    fn math_cos(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = atan)]
    fn math_atan(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = atan2)]
    fn math_atan2(y: f64, x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = acos)]
    fn math_acos(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = log10)]
    fn math_log10(x: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = pow)]
    fn math_pow(x: f64, y: f64) -> f64;
    #[wasm_bindgen(js_namespace = Math, js_name = hypot)]
    fn math_hypot(x: f64, y: f64) -> f64;
}

#[unsafe(no_mangle)]
extern "C" fn sin(x: f64) -> f64 {
    math_sin(x)
}

#[unsafe(no_mangle)]
extern "C" fn cos(x: f64) -> f64 {
    math_cos(x)
}

#[unsafe(no_mangle)]
extern "C" fn atan(x: f64) -> f64 {
    math_atan(x)
}

#[unsafe(no_mangle)]
extern "C" fn atan2(y: f64, x: f64) -> f64 {
    math_atan2(y, x)
}

#[unsafe(no_mangle)]
extern "C" fn acos(x: f64) -> f64 {
    math_acos(x)
}

#[unsafe(no_mangle)]
extern "C" fn log10(x: f64) -> f64 {
    math_log10(x)
}

#[unsafe(no_mangle)]
extern "C" fn pow(x: f64, y: f64) -> f64 {
    math_pow(x, y)
}

#[unsafe(no_mangle)]
extern "C" fn hypot(x: f64, y: f64) -> f64 {
    math_hypot(x, y)
}
