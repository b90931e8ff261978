//! Runs the lesson's Python check program and compares its output, to the
//! character, with the seven lines the lesson page prints as expected output.

use std::io::ErrorKind;
use std::path::Path;
use std::process::Command;

/// The expected output shown on the lesson page (lesson facts §8).
const EXPECTED: &str = "\
Initial tip: (1.000000, 1.000000)
Tip velocity: (0.000000, 0.500000)
dt=0.2: exact=(0.995004, 1.099833), error=0.004999
dt=0.1: exact=(0.998750, 1.049979), error=0.001250
dt=0.0: exact=(1.000000, 1.000000), error=0.000000
Null initial velocity: (0.000000, 0.000000)
Null finite-step tip: (1.990008, 0.000000)
";

#[test]
fn python_check_prints_the_lesson_numbers() {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/check.py");
    let output = match Command::new("python3").arg(&script).output() {
        Ok(output) => output,
        Err(e) if e.kind() == ErrorKind::NotFound => panic!(
            "python3 was not found on PATH; install python3 (e.g. `apt-get install python3`) \
             to run the lesson's Python check"
        ),
        Err(e) => panic!("could not run python3 {}: {e}", script.display()),
    };
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "check.py failed ({}):\n{stderr}",
        output.status
    );
    let stdout = String::from_utf8(output.stdout).expect("check.py prints UTF-8");
    // Normalise only line endings, so a Windows python3 still passes; every other
    // character, including a stray "-0.000000", must match.
    assert_eq!(stdout.replace("\r\n", "\n"), EXPECTED);
}
