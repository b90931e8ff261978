//! Renders the maths in one HTML file: `cargo run -p texmath --example render -- IN OUT`.
//!
//! For previewing a page without the full site build; errors name the line.

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [input, output] = args.as_slice() else {
        eprintln!("usage: render IN.html OUT.html");
        return ExitCode::FAILURE;
    };
    let html = match std::fs::read_to_string(input) {
        Ok(html) => html,
        Err(e) => {
            eprintln!("{input}: {e}");
            return ExitCode::FAILURE;
        }
    };
    match texmath::render_math(&html) {
        Ok(out) => match std::fs::write(output, out) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("{output}: {e}");
                ExitCode::FAILURE
            }
        },
        Err(e) => {
            eprintln!("{input}: {e}");
            ExitCode::FAILURE
        }
    }
}
