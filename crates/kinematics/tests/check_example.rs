//! Runs the `check` example and compares its output, character for character,
//! with the expected output of lesson-facts §8, which is the specification.

use std::path::Path;
use std::process::Command;

/// lesson-facts §8, verbatim.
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
fn check_example_prints_the_lesson_figures() {
    let manifest_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let output = Command::new(env!("CARGO"))
        .args([
            "run",
            "--quiet",
            "--offline",
            "-p",
            "kinematics",
            "--example",
            "check",
        ])
        .current_dir(manifest_dir)
        .output()
        .expect("cargo can be started");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "the example failed: {}\n{stderr}",
        output.status
    );
    let stdout = String::from_utf8(output.stdout).expect("the output is UTF-8");
    assert_eq!(EXPECTED.lines().count(), 7);
    if stdout != EXPECTED {
        for (i, (got, want)) in stdout.lines().zip(EXPECTED.lines()).enumerate() {
            assert_eq!(got, want, "line {}", i + 1);
        }
        assert_eq!(stdout, EXPECTED, "line count or line endings differ");
    }
}
