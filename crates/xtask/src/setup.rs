//! Installs what the browser checks need on a fresh machine: Debian's Chromium and
//! ChromeDriver, and the pinned npm packages (Playwright, axe, binaryen).
//!
//! CI runs on a clean machine where only package registries are reachable, so these come from
//! apt and npm by name; nothing may download a browser build of its own (`playwright install`
//! cannot work there).

use std::path::Path;
use std::process::Command;
use std::time::SystemTime;

use crate::util::{self, Error, Result, repo_root};

/// Debian's Chromium; the Playwright config and `tests/e2e/webdriver.json` name it too.
pub(crate) const CHROMIUM: &str = "/usr/bin/chromium";
/// Debian's ChromeDriver, matching [`CHROMIUM`]'s version, for the wasm-bindgen test runner.
pub(crate) const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// Installs Chromium and ChromeDriver with apt-get if either is missing.
pub(crate) fn ensure_chromium() -> Result<()> {
    if Path::new(CHROMIUM).is_file() && Path::new(CHROMEDRIVER).is_file() {
        println!("    chromium and chromedriver are installed");
        return Ok(());
    }
    let fix = "install them yourself: `apt-get update && apt-get install -y chromium \
               chromium-driver` (as root), so that /usr/bin/chromium and /usr/bin/chromedriver \
               exist";
    if !util::is_root() {
        return Err(Error::new(
            "chromium or chromedriver is missing and this is not root",
            fix,
        ));
    }
    // apt-get install with stale lists fails on a fresh machine, so update first.
    util::run(Command::new("apt-get").arg("update"), fix)?;
    util::run(
        Command::new("apt-get")
            .args(["install", "-y", "chromium", "chromium-driver"])
            .env("DEBIAN_FRONTEND", "noninteractive"),
        fix,
    )?;
    if Path::new(CHROMIUM).is_file() && Path::new(CHROMEDRIVER).is_file() {
        Ok(())
    } else {
        Err(Error::new(
            "apt-get succeeded but chromium or chromedriver is still missing",
            fix,
        ))
    }
}

/// Runs `npm ci` when `node_modules/` is missing or older than `package-lock.json`.
pub(crate) fn ensure_node_modules() -> Result<()> {
    let root = repo_root();
    let lock = root.join("package-lock.json");
    // npm writes this file on every install; its age is the age of the install.
    let installed = root.join("node_modules/.package-lock.json");
    if modified(&installed).is_some_and(|installed| modified(&lock) <= Some(installed)) {
        return Ok(());
    }
    let fix = "install Node.js 20 or newer with npm, then run `npm ci` in the repository root \
               and look at its error";
    if util::probe("npm", &["--version"]).is_none() {
        return Err(Error::new("npm is not installed", fix));
    }
    util::run(
        Command::new("npm")
            .args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&root)
            // Playwright must use Debian's Chromium; its own browser download cannot succeed.
            .env("PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD", "1"),
        fix,
    )
}

fn modified(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path)
        .and_then(|meta| meta.modified())
        .ok()
}
