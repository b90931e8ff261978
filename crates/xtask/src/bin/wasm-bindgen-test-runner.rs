//! The wasm-bindgen test runner, as a binary of this workspace so its version is pinned with ours.
//!
//! `cargo test --target wasm32-unknown-unknown` hands it each test module; `cargo xtask test`
//! points `CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER` at it.

use std::process::ExitCode;

fn main() -> ExitCode {
    match wasm_bindgen_cli::wasm_bindgen_test_runner::run_cli_with_args(std::env::args_os()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            // `{:#}` prints the whole anyhow context chain on one line.
            eprintln!("error: {error:#}");
            ExitCode::FAILURE
        }
    }
}
