//! `cargo xtask test`: every check the project has, in order, with one summary at the end.
//!
//! All steps run even after one fails, so one run shows everything that needs fixing. The last
//! line is `N passed, N failed` counting steps, which CI reads.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::Command;
use std::time::{Duration, Instant};

use crate::dist::{self, WASM_TARGET};
use crate::engines;
use crate::setup;
use crate::test_site::{playwright_bin, test_server};
use crate::util::{self, Error, OrFail, Result, repo_root, target_dir};

struct Step {
    name: &'static str,
    run: fn() -> Result<()>,
}

const STEPS: &[Step] = &[
    Step {
        name: "rustfmt",
        run: fmt,
    },
    Step {
        name: "clippy (native)",
        run: clippy_native,
    },
    Step {
        name: "clippy (widget, wasm32)",
        run: clippy_wasm,
    },
    Step {
        name: "unit and integration tests (native)",
        run: test_native,
    },
    Step {
        name: "kinematics builds for wasm32",
        run: check_kinematics_wasm,
    },
    Step {
        name: "widget tests in headless Chromium",
        run: test_wasm_in_browser,
    },
    Step {
        name: "end-to-end tests (Playwright)",
        run: e2e,
    },
    Step {
        name: "element type declarations (tsc)",
        run: check_types,
    },
    Step {
        name: "cross-engine (Firefox, WebKit)",
        run: engines::run,
    },
];

/// Runs every step and returns whether all passed.
pub(crate) fn run_all() -> bool {
    let started = Instant::now();
    util::header("browsers and drivers");
    setup::log_browser_versions();
    let mut outcomes = Vec::new();
    for (index, step) in STEPS.iter().enumerate() {
        util::header(&format!("[{}/{}] {}", index + 1, STEPS.len(), step.name));
        let step_started = Instant::now();
        let outcome = (step.run)();
        let elapsed = step_started.elapsed();
        match &outcome {
            Ok(()) => println!("    ok: {} ({})", step.name, seconds(elapsed)),
            Err(error) => println!(
                "    FAILED: {} ({})\n    {error}",
                step.name,
                seconds(elapsed)
            ),
        }
        outcomes.push((step.name, elapsed, outcome));
    }

    println!();
    util::header(&format!("summary ({})", seconds(started.elapsed())));
    for (name, elapsed, outcome) in &outcomes {
        match outcome {
            Ok(()) => println!("    ok      {name} ({})", seconds(*elapsed)),
            Err(error) => {
                println!("    FAILED  {name} ({})", seconds(*elapsed));
                println!("            {}", error.what);
                println!("            what to do: {}", error.fix);
            }
        }
    }
    let failed = outcomes
        .iter()
        .filter(|(_, _, outcome)| outcome.is_err())
        .count();
    println!("{} passed, {failed} failed", outcomes.len() - failed);
    failed == 0
}

fn seconds(duration: Duration) -> String {
    format!("{:.1}s", duration.as_secs_f64())
}

fn fmt() -> Result<()> {
    let mut command = util::cargo();
    command.args(["fmt", "--all", "--", "--check"]);
    // rustfmt colours its diff even into a log file; keep CI logs readable.
    if !std::io::stdout().is_terminal() {
        command.args(["--color", "never"]);
    }
    util::run(&mut command, "run `cargo fmt --all` and commit the result")
}

fn clippy_native() -> Result<()> {
    util::run(
        util::cargo().args([
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ]),
        "fix the clippy findings above (lints come from [workspace.lints] in Cargo.toml); \
         reproduce with `cargo clippy --workspace --all-targets -- -D warnings`",
    )?;
    // The view model and its tests without the interactions, as the light module builds it:
    // what only the interactions use is dead code there.
    util::run(
        light_view_model("clippy").args(["--all-targets", "--", "-D", "warnings"]),
        "fix the clippy findings above; reproduce with `cargo clippy -p experiment \
         --no-default-features --features markup --all-targets -- -D warnings`",
    )
}

/// `cargo SUBCOMMAND -p experiment` without the interactions, as the light module builds the
/// view model, but with the markup's names, by which the integration tests find marks.
fn light_view_model(subcommand: &str) -> Command {
    let mut command = util::cargo();
    command.args([
        subcommand,
        "-p",
        "experiment",
        "--no-default-features",
        "--features",
        "markup",
    ]);
    command
}

fn clippy_wasm() -> Result<()> {
    dist::ensure_wasm_target()?;
    // The full module with its tests, then the light one: the same crate without its features,
    // where code that only the interactions or the lesson page use would be dead.
    for build in [["--all-targets"], ["--no-default-features"]] {
        let shown = format!(
            "cargo clippy -p widget --target {WASM_TARGET} {} -- -D warnings",
            build[0]
        );
        util::run(
            util::cargo()
                .args(["clippy", "-p", "widget", "--target", WASM_TARGET])
                .args(build)
                .args(["--", "-D", "warnings"]),
            &format!("fix the clippy findings above; reproduce with `{shown}`"),
        )?;
    }
    Ok(())
}

fn test_native() -> Result<()> {
    util::run(
        util::cargo().args(["test", "--workspace"]),
        "fix the failing tests above; rerun one crate with `cargo test -p CRATE`",
    )?;
    // The view model as the light module builds it: without the interactions, whose keys and
    // code must then be refused or left out. Its unit tests exactly so; the integration tests
    // with the markup's names as well, which they find marks by.
    util::run(
        util::cargo().args(["test", "-p", "experiment", "--no-default-features", "--lib"]),
        "fix the failing tests above; rerun with \
         `cargo test -p experiment --no-default-features --lib`",
    )?;
    util::run(
        light_view_model("test").args(["--tests"]),
        "fix the failing tests above; rerun with \
         `cargo test -p experiment --no-default-features --features markup --tests`",
    )
}

fn check_kinematics_wasm() -> Result<()> {
    dist::ensure_wasm_target()?;
    util::run(
        util::cargo().args(["check", "-p", "kinematics", "--target", WASM_TARGET]),
        "kinematics must stay pure Rust that compiles for the browser: remove the \
         platform-specific code or dependency named above",
    )
}

/// `cargo test -p widget --target wasm32-unknown-unknown`, with cargo running each test module
/// through our pinned wasm-bindgen test runner, which drives Debian's Chromium headless via
/// ChromeDriver.
fn test_wasm_in_browser() -> Result<()> {
    dist::ensure_wasm_target()?;
    setup::ensure_chromium()?;
    util::run(
        util::cargo().args(["build", "-p", "xtask", "--bin", "wasm-bindgen-test-runner"]),
        "fix the build of crates/xtask/src/bin/wasm-bindgen-test-runner.rs",
    )?;
    let runner = target_dir().join("debug/wasm-bindgen-test-runner");
    let webdriver_json = webdriver_json()?;
    util::run(
        util::cargo()
            .args(["test", "-p", "widget", "--target", WASM_TARGET])
            .env("CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER", &runner)
            .env("CHROMEDRIVER", setup::chromedriver())
            .env("WASM_BINDGEN_TEST_WEBDRIVER_JSON", &webdriver_json)
            // Test modules that do not call `wasm_bindgen_test_configure!` would otherwise run
            // in Node.js; the widget's tests are about the DOM, so run them all in the browser.
            .env("WASM_BINDGEN_USE_BROWSER", "1")
            // The defaults (5 s to start the driver, 20 s per module) are tight for a loaded
            // two-core CI machine starting Chromium cold.
            .env("WASM_BINDGEN_TEST_DRIVER_TIMEOUT", "30")
            .env("WASM_BINDGEN_TEST_TIMEOUT", "120"),
        "fix the failing wasm tests above; reproduce with `cargo xtask test` or by setting \
         CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=target/debug/wasm-bindgen-test-runner, \
         CHROMEDRIVER=/usr/bin/chromedriver and \
         WASM_BINDGEN_TEST_WEBDRIVER_JSON=tests/e2e/webdriver.json for \
         `cargo test -p widget --target wasm32-unknown-unknown`",
    )
}

/// `tests/e2e/webdriver.json` with the Chromium that [`setup::chromium`] names, written under
/// `target/` for the wasm test runner.
fn webdriver_json() -> Result<PathBuf> {
    let source = repo_root().join("tests/e2e/webdriver.json");
    let text = std::fs::read_to_string(&source).or_fail(
        || format!("reading {}", source.display()),
        "restore tests/e2e/webdriver.json from git",
    )?;
    let quoted = |path: &str| format!("\"binary\": \"{path}\"");
    if !text.contains(&quoted(setup::CHROMIUM)) {
        return Err(Error::new(
            format!("{} does not name {}", source.display(), setup::CHROMIUM),
            "keep `\"binary\": \"/usr/bin/chromium\"` in it; CHROMIUM=/path overrides it",
        ));
    }
    let chromium = setup::chromium()
        .display()
        .to_string()
        .replace('\\', "\\\\");
    let written = target_dir().join("webdriver.json");
    std::fs::write(
        &written,
        text.replace(&quoted(setup::CHROMIUM), &quoted(&chromium)),
    )
    .or_fail(
        || format!("writing {}", written.display()),
        "check the permissions of target/",
    )?;
    Ok(written)
}

/// Builds the site, serves it on an ephemeral loopback port and runs Playwright against it.
fn e2e() -> Result<()> {
    e2e_with(&[])
}

/// [`e2e`] with extra arguments for `playwright test`, for `cargo xtask e2e`.
pub(crate) fn e2e_with(playwright_args: &[String]) -> Result<()> {
    let root = repo_root();
    setup::ensure_chromium()?;
    setup::ensure_node_modules()?;
    setup::log_browser_versions();
    let server = test_server()?;
    util::header(&format!("running Playwright against {}", server.base_url));

    let playwright = playwright_bin()?;
    util::run(
        Command::new(&playwright)
            .arg("test")
            .args(playwright_args)
            .current_dir(&root)
            .env("BASE_URL", &server.base_url)
            .env("TEST_SITE", &server.site)
            .env("CHROMIUM", setup::chromium()),
        "fix the failing browser tests above (tests/e2e/*.spec.ts); screenshots and traces of \
         failures are in test-results/. To poke at the page yourself, run `cargo xtask serve` \
         and open http://127.0.0.1:8000",
    )
}

/// Type-checks a course author's script against the declarations the build wrote: what must
/// compile does, and each mistake it marks must fail to (see tests/types/consumer.ts).
fn check_types() -> Result<()> {
    let root = repo_root();
    setup::ensure_node_modules()?;
    // The declarations are part of the built site.
    test_server()?;
    let tsc = root.join("node_modules/.bin/tsc");
    if !tsc.is_file() {
        return Err(Error::new(
            format!("{} is missing after npm ci", tsc.display()),
            "check that package.json lists typescript, then run `npm ci`",
        ));
    }
    util::run(
        Command::new(&tsc)
            .args(["--project", "tests/types"])
            .current_dir(&root),
        "the element's declarations (written by crates/xtask/src/types.rs) and \
         tests/types/consumer.ts disagree: a line that must compile fails, or a marked mistake \
         compiles",
    )
}
