//! `cargo xtask bench`: measures the built site against a hand-written JavaScript baseline in
//! headless Chromium, and the view model natively, then prints the figures with every budget
//! marked met or not met and writes them to `bench-results/`.
//!
//! Steps: set up like `test` does (Chromium, npm packages), build `dist/` in release, assemble a
//! bench site in `target/bench-site/` (a copy of `dist/` plus `bench/baseline/` as `baseline/`,
//! so the baseline is served by the same server with the same CSP and never ships), run the
//! native bench (`crates/experiment/benches/update.rs`), serve the bench site on a loopback
//! port and run the Node driver `bench/run.mjs`, which alternates ours and the baseline for
//! several rounds and reports medians and ratios. Beside them it loads a copy of our embed page
//! without its scripts, the same prerendered widget and stylesheets and nothing else: no script
//! design can paint sooner than it, so it shows how far the first-paint budget is in reach.
//! BENCHMARKS.md explains every figure.
//!
//! A budget that is not met is reported, not failed: the machine is noisy and figures are read,
//! never asserted by a timed test. The task fails only when something could not be measured.

use std::net::TcpListener;
use std::path::Path;
use std::process::{Command, Stdio};

use crate::dist::{self, BuildOptions};
use crate::server;
use crate::setup;
use crate::util::{self, Error, OrFail, Result, header, repo_root, target_dir};

/// Rounds when `--rounds` is not given: enough for a stable median, a few minutes on two cores.
pub(crate) const DEFAULT_ROUNDS: u32 = 5;

/// Runs the whole bench.
pub(crate) fn run(rounds: u32) -> Result<()> {
    let root = repo_root();
    header("checking Chromium, Node and the npm packages");
    setup::ensure_chromium()?;
    setup::ensure_node_modules()?;
    if util::probe("node", &["--version"]).is_none() {
        return Err(Error::new(
            "node is not installed",
            "install Node.js 20 or newer; the browser half of the bench is bench/run.mjs",
        ));
    }

    let dist = dist::build(BuildOptions { release: true })?;

    header("assembling the bench site (dist/ and bench/baseline/)");
    let site = target_dir().join("bench-site");
    assemble(&dist, &root.join("bench/baseline"), &site)?;
    write_baseline_markup(&dist, &site)?;
    write_page_without_scripts(&dist, &site)?;
    println!("    wrote {}", site.display());

    header("native view-model bench (the view model as the module builds it)");
    let native = native_bench()?;

    let listener = TcpListener::bind("127.0.0.1:0").or_fail(
        || "binding a loopback port for the bench server".into(),
        "check that the loopback interface is up",
    )?;
    let address = listener
        .local_addr()
        .or_fail(|| "reading the bench server's address".into(), "rerun")?;
    let served = site.clone();
    // The server lives until the xtask exits, which is right after the driver.
    std::thread::spawn(move || server::serve_dir(&served, listener));
    let base_url = format!("http://{address}");

    header(&format!(
        "measuring in headless Chromium at {base_url}: ours and the baseline, {rounds} rounds"
    ));
    let results = root.join("bench-results");
    util::run(
        Command::new("node")
            .arg(root.join("bench/run.mjs"))
            .arg("--base-url")
            .arg(&base_url)
            .arg("--site")
            .arg(&site)
            .arg("--rounds")
            .arg(rounds.to_string())
            .arg("--native")
            .arg(native.argument())
            .arg("--out")
            .arg(results.join("latest.json"))
            .arg("--md")
            .arg(results.join("latest.md"))
            .current_dir(&root),
        "read the driver's error above; to iterate on it, serve target/bench-site yourself and run \
         `node bench/run.mjs --base-url URL --site target/bench-site --rounds 1`",
    )
}

/// A fresh copy of `dist/` with the baseline page in `baseline/`.
fn assemble(dist: &Path, baseline: &Path, site: &Path) -> Result<()> {
    let fix = "check the permissions of target/ and that bench/baseline/ exists";
    if site.exists() {
        std::fs::remove_dir_all(site)
            .or_fail(|| format!("removing old {}", site.display()), fix)?;
    }
    for (from, into) in [
        (dist, site.to_path_buf()),
        (baseline, site.join("baseline")),
    ] {
        for source in util::walk(from)? {
            let relative = source.strip_prefix(from).unwrap_or(&source);
            let destination = into.join(relative);
            if let Some(parent) = destination.parent() {
                std::fs::create_dir_all(parent)
                    .or_fail(|| format!("creating {}", parent.display()), fix)?;
            }
            std::fs::copy(&source, &destination)
                .or_fail(|| format!("copying {}", source.display()), fix)?;
        }
    }
    Ok(())
}

/// Gives the baseline the markup our embed page's widget is rendered with, from the one
/// renderer, as a module it imports: the baseline builds its shadow root from it at run time,
/// as a hand-written widget with a template would, and then only updates values.
fn write_baseline_markup(dist: &Path, site: &Path) -> Result<()> {
    let fix = "keep one <jacobian-arm …> element in web/embed.html";
    let page = std::fs::read_to_string(dist.join("embed.html"))
        .or_fail(|| "reading dist/embed.html".into(), fix)?;
    let attributes = crate::site::first_widget_attributes(&page)
        .ok_or_else(|| Error::new("dist/embed.html has no <jacobian-arm> element", fix))?;
    let pairs: Vec<(&str, &str)> = attributes
        .iter()
        .map(|(name, value)| (name.as_str(), value.as_str()))
        .collect();
    let options = experiment::MarkupOptions {
        stylesheets: None,
        share: true,
        all_parts: false,
    };
    let markup = experiment::markup(&pairs, &options).map_err(|error| {
        Error::new(
            format!("the embed page's widget cannot be drawn: {error}"),
            fix,
        )
    })?;
    let module = format!(
        "// Written by `cargo xtask bench`: our embed page's widget markup, from the one renderer.\n\
         export default {};\n",
        crate::standalone::js_string(&markup)
    );
    let path = site.join("baseline/markup.js");
    std::fs::write(&path, module).or_fail(
        || format!("writing {}", path.display()),
        "check the permissions of target/",
    )
}

/// Where the bench site keeps the copy of the embed page without its scripts.
const PAGE_WITHOUT_SCRIPTS: &str = "embed-without-scripts.html";

/// Writes [`PAGE_WITHOUT_SCRIPTS`]: `dist/embed.html` without its scripts and the preloads of the
/// module and its glue, so that it paints the prerendered widget and never starts it.
fn write_page_without_scripts(dist: &Path, site: &Path) -> Result<()> {
    let fix = "keep web/embed.html's scripts as <script …></script> and its module preloads as \
               <link rel=\"modulepreload\"> and <link … href=\"pkg/….wasm\">";
    let page = std::fs::read_to_string(dist.join("embed.html"))
        .or_fail(|| "reading dist/embed.html".into(), fix)?;
    let still = without_scripts(&page);
    if still.contains("<script") || still.contains("pkg/") {
        return Err(Error::new(
            "dist/embed.html still names a script or the module once its scripts are taken out",
            fix,
        ));
    }
    let path = site.join(PAGE_WITHOUT_SCRIPTS);
    std::fs::write(&path, still).or_fail(
        || format!("writing {}", path.display()),
        "check the permissions of target/",
    )
}

/// A page without its `<script>` elements and without the links that fetch the module or its
/// glue ahead of them.
fn without_scripts(page: &str) -> String {
    let mut kept = String::with_capacity(page.len());
    let mut rest = page;
    while let Some(start) = rest.find('<') {
        kept.push_str(&rest[..start]);
        let tail = &rest[start..];
        let end = if tail.starts_with("<script") {
            tail.find("</script>").map(|end| end + "</script>".len())
        } else if tail.starts_with("<link") {
            tail.find('>')
                .map(|end| end + 1)
                .filter(|&end| fetches_the_module(&tail[..end]))
        } else {
            None
        };
        match end {
            Some(end) => {
                rest = &tail[end..];
                // The tag's own line goes with it.
                if kept.ends_with(' ') && rest.starts_with('\n') {
                    kept.truncate(kept.trim_end_matches(' ').len());
                    rest = &rest[1..];
                }
            }
            None => {
                kept.push('<');
                rest = &tail[1..];
            }
        }
    }
    kept.push_str(rest);
    kept
}

/// Whether a `<link …>` tag preloads the module or its glue.
fn fetches_the_module(tag: &str) -> bool {
    tag.contains("rel=\"modulepreload\"") || tag.contains(".wasm\"")
}

/// The native bench's figures, ns per update: wall-clock medians, and CPU time where known.
#[derive(Debug, PartialEq)]
struct Native {
    view: f64,
    analyse: f64,
    cpu: Option<(f64, f64)>,
}

impl Native {
    /// `view,analyse[,view_cpu,analyse_cpu]` for the driver's `--native`.
    fn argument(&self) -> String {
        match self.cpu {
            Some((view, analyse)) => format!("{},{},{view},{analyse}", self.view, self.analyse),
            None => format!("{},{}", self.view, self.analyse),
        }
    }
}

/// Runs the native bench, echoes its report and returns its figures.
fn native_bench() -> Result<Native> {
    let fix = "rerun the command above and fix what it reports";
    let mut command = util::cargo();
    // The view model as the module has it: with the interactions, without the markup's names.
    command
        .args(["bench", "-p", "experiment", "--bench", "update"])
        .args(["--no-default-features", "--features", "interactions"])
        .stderr(Stdio::inherit());
    println!("    $ {}", util::display_command(&command));
    let output = command
        .output()
        .or_fail(|| "running the native bench".into(), fix)?;
    let stdout = String::from_utf8_lossy(&output.stdout);
    for line in stdout.lines() {
        println!("    {line}");
    }
    if !output.status.success() {
        return Err(Error::new(
            format!("the native bench failed ({})", output.status),
            fix,
        ));
    }
    stdout.lines().rev().find_map(parse_native).ok_or_else(|| {
        Error::new(
            "the native bench printed no `bench-native view_ns=… analyse_ns=…` line",
            "keep that last line in crates/experiment/benches/update.rs; xtask reads it",
        )
    })
}

/// Reads `bench-native view_ns=5123.4 analyse_ns=98.1`, optionally followed by
/// `view_cpu_ns=… analyse_cpu_ns=…`.
fn parse_native(line: &str) -> Option<Native> {
    let rest = line.trim().strip_prefix("bench-native ")?;
    let [mut view, mut analyse, mut view_cpu, mut analyse_cpu] = [None; 4];
    for field in rest.split_whitespace() {
        let (key, value) = field.split_once('=')?;
        let value: f64 = value.parse().ok().filter(|value: &f64| value.is_finite())?;
        match key {
            "view_ns" => view = Some(value),
            "analyse_ns" => analyse = Some(value),
            "view_cpu_ns" => view_cpu = Some(value),
            "analyse_cpu_ns" => analyse_cpu = Some(value),
            _ => {}
        }
    }
    Some(Native {
        view: view?,
        analyse: analyse?,
        cpu: view_cpu.zip(analyse_cpu),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn native_line_is_read() {
        let native = |view, analyse, cpu| Some(Native { view, analyse, cpu });
        assert_eq!(
            parse_native("bench-native view_ns=5123.4 analyse_ns=98.1"),
            native(5123.4, 98.1, None)
        );
        assert_eq!(
            parse_native("  bench-native analyse_ns=2 view_ns=30 extra=1\n"),
            native(30.0, 2.0, None)
        );
        let with_cpu =
            parse_native("bench-native view_ns=9 analyse_ns=2 view_cpu_ns=8.5 analyse_cpu_ns=1.5");
        assert_eq!(with_cpu, native(9.0, 2.0, Some((8.5, 1.5))));
        assert_eq!(
            with_cpu.map(|native| native.argument()),
            Some("9,2,8.5,1.5".to_owned())
        );
        assert_eq!(parse_native("bench-native view_ns=5"), None);
        assert_eq!(parse_native("bench-native view_ns=NaN analyse_ns=1"), None);
        assert_eq!(parse_native("experiment::view, one update: 5 ns"), None);
    }

    #[test]
    fn the_page_without_scripts_keeps_the_widget_and_its_stylesheets() {
        let page = "<head>\n  <script src=\"js/pending.js\"></script>\n  \
                    <link rel=\"stylesheet\" href=\"css/embed.css\">\n  \
                    <link rel=\"modulepreload\" href=\"pkg/glue-1.js\">\n  \
                    <link rel=\"preload\" href=\"pkg/glue-1_bg.wasm\" as=\"fetch\" crossorigin>\n  \
                    <link rel=\"preload\" href=\"css/widget.css\" as=\"style\">\n  \
                    <script type=\"module\" async src=\"js/jacobian-arm.js\"></script>\n</head>\n\
                    <body><jacobian-arm><template shadowrootmode=\"open\">\
                    <link rel=\"stylesheet\" href=\"css/widget.css\"><p>1 &lt; 2</p>\
                    </template></jacobian-arm></body>";
        assert_eq!(
            without_scripts(page),
            "<head>\n  <link rel=\"stylesheet\" href=\"css/embed.css\">\n  \
             <link rel=\"preload\" href=\"css/widget.css\" as=\"style\">\n</head>\n\
             <body><jacobian-arm><template shadowrootmode=\"open\">\
             <link rel=\"stylesheet\" href=\"css/widget.css\"><p>1 &lt; 2</p>\
             </template></jacobian-arm></body>"
        );
    }

    #[test]
    fn the_sites_embed_page_loses_its_scripts_and_module_preloads_and_nothing_else() {
        // The page as written, whose head the build keeps (it fills the element's shadow root
        // and names the module's files by their hashes).
        let page = std::fs::read_to_string(repo_root().join("web/embed.html")).unwrap();
        let scratch = std::env::temp_dir().join(format!("bench-still-{}", std::process::id()));
        let (dist, site) = (scratch.join("dist"), scratch.join("site"));
        std::fs::create_dir_all(&dist).unwrap();
        std::fs::create_dir_all(&site).unwrap();
        std::fs::write(dist.join("embed.html"), &page).unwrap();
        write_page_without_scripts(&dist, &site).unwrap();
        let still = std::fs::read_to_string(site.join(PAGE_WITHOUT_SCRIPTS)).unwrap();
        std::fs::remove_dir_all(&scratch).unwrap();
        // Each of those is one line of the page's head; every other line stays as it is.
        let kept: String = page
            .split_inclusive('\n')
            .filter(|line| {
                !(line.contains("<script")
                    || line.contains("modulepreload")
                    || line.contains(".wasm\""))
            })
            .collect();
        assert_eq!(still, kept);
        assert_eq!(page.lines().count() - still.lines().count(), 4, "{still}");
        for stylesheet in ["css/embed.css", "css/marks.css", "css/widget.css"] {
            assert!(still.contains(stylesheet), "{stylesheet}");
        }
    }

    #[test]
    fn the_site_is_dist_plus_the_baseline() {
        let scratch = std::env::temp_dir().join(format!("xtask-bench-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&scratch);
        let (dist, baseline, site) = (
            scratch.join("dist"),
            scratch.join("baseline"),
            scratch.join("site"),
        );
        std::fs::create_dir_all(dist.join("pkg")).unwrap();
        std::fs::create_dir_all(&baseline).unwrap();
        std::fs::write(dist.join("embed.html"), "ours").unwrap();
        std::fs::write(dist.join("pkg/m.wasm"), "wasm").unwrap();
        std::fs::write(baseline.join("embed.html"), "baseline").unwrap();
        std::fs::create_dir_all(site.join("stale")).unwrap();
        assemble(&dist, &baseline, &site).unwrap();
        let read = |path: &str| std::fs::read_to_string(site.join(path)).unwrap();
        assert_eq!(read("embed.html"), "ours");
        assert_eq!(read("pkg/m.wasm"), "wasm");
        assert_eq!(read("baseline/embed.html"), "baseline");
        assert!(!site.join("stale").exists());
        std::fs::remove_dir_all(&scratch).unwrap();
    }
}
