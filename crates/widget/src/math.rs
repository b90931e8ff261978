//! The module's transcendental functions, taken from the browser's `Math`.
//!
//! Rust's `f64::sin` and friends compile, on `wasm32-unknown-unknown`, to a
//! copy of libm inside the module (about 9 KB, most of it the argument
//! reduction for large angles). The page already has the same functions, so
//! these definitions replace libm's weak symbols at link time and call them.
//! Native builds and tests keep the platform's libm.

#![allow(unsafe_code)] // `no_mangle` is an unsafe attribute: these names must be unique in the link.

use wasm_bindgen::prelude::*;

/// Imports each function from `Math` and defines the libm symbol of the same name over it.
macro_rules! from_browser_math {
    ($($name:ident => $import:ident($($arg:ident),+);)+) => {
        #[wasm_bindgen]
        extern "C" {
            $(
                #[wasm_bindgen(js_namespace = Math, js_name = $name)]
                fn $import($($arg: f64),+) -> f64;
            )+
        }
        $(
            #[unsafe(no_mangle)]
            extern "C" fn $name($($arg: f64),+) -> f64 {
                $import($($arg),+)
            }
        )+
    };
}

from_browser_math! {
    sin => math_sin(x);
    cos => math_cos(x);
    atan => math_atan(x);
    atan2 => math_atan2(y, x);
    acos => math_acos(x);
    log => math_log(x);
    log10 => math_log10(x);
    pow => math_pow(x, y);
    hypot => math_hypot(x, y);
}
