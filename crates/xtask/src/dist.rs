//! `cargo xtask build`: compiles the widget to WebAssembly and assembles the static site in
//! `dist/`.
//!
//! Steps: make sure the wasm32 target is installed, build the widget, generate the JavaScript
//! glue with wasm-bindgen (as a library, so its version is the one pinned in Cargo.toml),
//! shrink the module with binaryen's wasm-opt from npm when it is there, copy `web/` through
//! [`crate::site::render_page`], subset the maths font to what the pages use
//! ([`crate::math_font`]), and report sizes.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::site;
use crate::util::{self, Error, OrFail, Result, header, repo_root, target_dir, walk};

pub(crate) const WASM_TARGET: &str = "wasm32-unknown-unknown";
/// File stem of the full module and its glue: `pkg/jacobian_arm.js`, `pkg/jacobian_arm_bg.wasm`.
pub(crate) const OUT_NAME: &str = "jacobian_arm";

/// One build of the widget, as the site serves it.
pub(crate) struct Module {
    /// What `cargo xtask size` calls it: `full` or `light`.
    pub(crate) short: &'static str,
    /// File stem in `pkg/`.
    pub(crate) out_name: &'static str,
    /// What `cargo build` is told about the widget's features.
    features: &'static [&'static str],
    /// What the build prints it as.
    pub(crate) title: &'static str,
}

/// The modules the site serves. `js/jacobian-arm.js` gives the light one to elements without
/// `interactions`, unless the page preloads the full one (the lesson page does).
pub(crate) const MODULES: [Module; 2] = [
    Module {
        short: "full",
        out_name: OUT_NAME,
        features: &[],
        title: "the full module",
    },
    Module {
        short: "light",
        out_name: "jacobian_arm_light",
        features: &["--no-default-features"],
        title: "the light module (no interactions, no lesson-page wiring)",
    },
];

/// How to build.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BuildOptions {
    /// Release profile and wasm-opt; otherwise a debug build with names and debug assertions,
    /// which is quicker to build and gives readable panics.
    pub(crate) release: bool,
}

/// Builds everything into `dist/` and returns that directory.
pub(crate) fn build(options: BuildOptions) -> Result<PathBuf> {
    let root = repo_root();
    let dist = root.join("dist");

    header("checking the wasm32 target");
    ensure_wasm_target()?;

    let mut built = Vec::new();
    for module in &MODULES {
        header(&format!("building {}", module.title));
        built.push(build_widget(options, module)?);
    }

    header("generating JavaScript bindings (wasm-bindgen)");
    // Start from an empty dist/ so files deleted from web/ do not linger in what we serve.
    if dist.exists() {
        std::fs::remove_dir_all(&dist).or_fail(
            || format!("removing old {}", dist.display()),
            "close anything holding files in dist/ open, or delete dist/ by hand",
        )?;
    }
    let pkg = dist.join("pkg");
    for (module, wasm) in MODULES.iter().zip(&built) {
        bindgen(wasm, &pkg, module.out_name, options)?;
    }

    if options.release {
        header("optimising the wasm modules (wasm-opt -Oz)");
        for (module, wasm) in MODULES.iter().zip(&built) {
            optimise(wasm, &pkg.join(format!("{}_bg.wasm", module.out_name)))?;
        }
    }

    header("copying web/ into dist/");
    copy_site(&root.join("web"), &dist, &root)?;

    header("writing the widget's template and the element's attribute lists");
    write_template(&dist)?;
    fill_key_lists(&dist)?;
    crate::types::write(&dist, &repo_root())?;

    header("subsetting the maths font to the lesson's formulas");
    crate::math_font::write(&dist)?;
    println!(
        "    wrote {}",
        dist.join(crate::math_font::FONT_FILE).display()
    );

    header("writing the standalone page (everything inlined)");
    crate::standalone::write(&dist, OUT_NAME, TEMPLATE)?;
    println!(
        "    wrote {}",
        dist.join("jacobian-arm-standalone.html").display()
    );

    if options.release {
        header("minifying the stylesheets and the modules' glue");
        minify_stylesheets(&dist)?;
        minify_scripts(&dist, &glue_scripts())?;
    }

    header("naming the modules by their content");
    for (module, stem) in fingerprint_modules(&dist)? {
        println!(
            "    {} is pkg/{stem}.js with pkg/{stem}_bg.wasm",
            module.short
        );
    }

    if options.release {
        header("minifying the element's script, the head script and the SCORM reporter");
        minify_scripts(
            &dist,
            &[
                LOADER.to_owned(),
                "js/pending.js".to_owned(),
                "js/scorm.js".to_owned(),
            ],
        )?;
    }

    header("sizes (raw / gzip at the best level)");
    print_sizes(&dist)?;
    Ok(dist)
}

/// Installs the wasm32 target through rustup if it is missing (a fresh CI machine lacks it).
pub(crate) fn ensure_wasm_target() -> Result<()> {
    let Some(installed) = util::probe("rustup", &["target", "list", "--installed"]) else {
        // No rustup: the toolchain came from elsewhere; let cargo report a missing target.
        println!("    rustup not found; assuming the {WASM_TARGET} target is available");
        return Ok(());
    };
    if installed.lines().any(|line| line.trim() == WASM_TARGET) {
        println!("    {WASM_TARGET} is installed");
        return Ok(());
    }
    util::run(
        Command::new("rustup").args(["target", "add", WASM_TARGET]),
        &format!("run `rustup target add {WASM_TARGET}` yourself and look at its error"),
    )
}

/// Builds one module and returns a copy of it named after it, which the next build leaves alone.
pub(crate) fn build_widget(options: BuildOptions, module: &Module) -> Result<PathBuf> {
    let mut command = util::cargo();
    command.args(["build", "-p", "widget", "--lib", "--target", WASM_TARGET]);
    command.args(module.features);
    if options.release {
        command.arg("--release");
        // The module's panic locations name the source files of the crates it uses; without
        // this they would hold the path of this machine's Cargo home. Only the release build,
        // which ships, so that debug builds share their dependencies with the wasm tests.
        let remaps = dependency_path_remaps(&cargo_home());
        match rustflags_from_environment() {
            // Flags from the environment override every config file's, so ours join them there.
            Some(given) => {
                println!(
                    "    adding {} --remap-path-prefix flags to the environment's rustc flags",
                    remaps.len()
                );
                let all: Vec<String> = given.into_iter().chain(remaps).collect();
                command.env("CARGO_ENCODED_RUSTFLAGS", all.join("\x1f"));
            }
            // Otherwise they join the target's `rustflags` from the config files (a config's
            // `build.rustflags`, which the target's take the place of, would be left out).
            None => {
                command.arg("--config").arg(format!(
                    "target.{WASM_TARGET}.rustflags = {}",
                    toml_string_array(&remaps)
                ));
            }
        }
    }
    util::run(
        &mut command,
        "fix the compile errors above in crates/widget (or the crates it uses), then rerun",
    )?;
    let profile = if options.release { "release" } else { "debug" };
    let wasm = target_dir()
        .join(WASM_TARGET)
        .join(profile)
        .join("widget.wasm");
    if !wasm.is_file() {
        return Err(Error::new(
            format!("cargo succeeded but {} is missing", wasm.display()),
            "make sure crates/widget has `crate-type = [\"cdylib\", \"rlib\"]` in [lib]",
        ));
    }
    let copy = wasm.with_file_name(format!("{}.wasm", module.out_name));
    std::fs::copy(&wasm, &copy).or_fail(
        || format!("copying {} to {}", wasm.display(), copy.display()),
        "check the permissions of the target directory",
    )?;
    Ok(copy)
}

/// Where Cargo keeps the crates it downloads: `CARGO_HOME`, or `.cargo` in the home directory,
/// made absolute, as rustc sees the paths under it.
fn cargo_home() -> PathBuf {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|home| Path::new(&home).join(".cargo")))
        .unwrap_or_default();
    std::path::absolute(&home).unwrap_or(home)
}

/// rustc flags that shorten each downloaded crate's source path to the crate's own folder
/// (`js-sys-0.3.107/src/…`): one for each registry and git checkout under `cargo_home`, after
/// one for the folders that hold them, which catches a registry or checkout that this very
/// build downloads (it keeps the registry's folder name, not the machine's path). rustc uses
/// the last flag that matches.
fn dependency_path_remaps(cargo_home: &Path) -> Vec<String> {
    let folders_in = |path: PathBuf| -> Vec<PathBuf> {
        let mut folders: Vec<PathBuf> = std::fs::read_dir(path)
            .into_iter()
            .flatten()
            .flatten()
            .map(|entry| entry.path())
            .filter(|path| path.is_dir())
            .collect();
        folders.sort();
        folders
    };
    let registries = cargo_home.join("registry").join("src");
    let checkouts = cargo_home.join("git").join("checkouts");
    let holders = [registries.clone(), checkouts.clone()];
    let sources = folders_in(registries).into_iter().chain(
        // A git dependency's sources sit one level deeper: checkouts/<repository>/<revision>.
        folders_in(checkouts).into_iter().flat_map(folders_in),
    );
    holders
        .into_iter()
        .chain(sources)
        .map(|folder| format!("--remap-path-prefix={}/=", folder.display()))
        .collect()
}

/// The rustc flags the caller's environment gives cargo, if it gives any: they take the place of
/// the config files' `rustflags`. An empty `CARGO_ENCODED_RUSTFLAGS` counts, as it does for cargo.
fn rustflags_from_environment() -> Option<Vec<String>> {
    if let Ok(encoded) = std::env::var("CARGO_ENCODED_RUSTFLAGS") {
        return Some(if encoded.is_empty() {
            Vec::new()
        } else {
            encoded.split('\x1f').map(str::to_owned).collect()
        });
    }
    let flags = std::env::var("RUSTFLAGS").ok()?;
    Some(flags.split_whitespace().map(str::to_owned).collect())
}

/// `items` as a TOML array of basic strings, for `cargo --config`.
fn toml_string_array(items: &[String]) -> String {
    let quoted: Vec<String> = items
        .iter()
        .map(|item| format!("\"{}\"", item.replace('\\', "\\\\").replace('"', "\\\"")))
        .collect();
    format!("[{}]", quoted.join(", "))
}

/// Fails when an optimised module still names a folder of this machine, such as its Cargo
/// home: a path the reader's browser downloads must not say where the site was built.
fn check_no_machine_paths(module: &Path, cargo_home: &Path) -> Result<()> {
    let bytes = std::fs::read(module).or_fail(
        || format!("reading {}", module.display()),
        "rerun the build",
    )?;
    let home = cargo_home.display().to_string();
    if !home.is_empty() && contains(&bytes, home.as_bytes()) {
        return Err(Error::new(
            format!(
                "{} names {home}, a folder of this machine",
                module.display()
            ),
            "see `dependency_path_remaps` in crates/xtask/src/dist.rs: a source folder under \
             the Cargo home is not remapped",
        ));
    }
    Ok(())
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    !needle.is_empty()
        && haystack
            .windows(needle.len())
            .any(|window| window == needle)
}

/// wasm-opt's flags that drop the custom sections no browser reads: the toolchain's name and
/// the target features (which wasm-opt itself needed on the way in). About 230 B.
pub(crate) const STRIP_UNREAD_SECTIONS: [&str; 2] =
    ["--strip-producers", "--strip-target-features"];

/// The glue and module of a release build with the function names kept, for reading sizes.
pub(crate) fn bindgen_with_names(wasm: &Path, out: &Path, out_name: &str) -> Result<()> {
    let fix = "the widget must be built with the same wasm-bindgen version as the xtask";
    let mut bindgen = wasm_bindgen_cli_support::Bindgen::new();
    bindgen
        .input_path(wasm)
        .out_name(out_name)
        .web(true)
        .or_fail(|| "configuring wasm-bindgen".into(), fix)?
        .typescript(false)
        .keep_debug(false)
        .remove_name_section(false)
        .generate(out)
        .or_fail(|| format!("wasm-bindgen on {}", wasm.display()), fix)
}

fn bindgen(wasm: &Path, pkg: &Path, out_name: &str, options: BuildOptions) -> Result<()> {
    let fix = "the widget must be built with the same wasm-bindgen version as the xtask \
               (both come from [workspace.dependencies]); run `cargo update -p wasm-bindgen` \
               if Cargo.lock disagrees";
    let mut bindgen = wasm_bindgen_cli_support::Bindgen::new();
    bindgen
        .input_path(wasm)
        .out_name(out_name)
        .web(true)
        .or_fail(|| "configuring wasm-bindgen".into(), fix)?
        .typescript(false)
        .debug(!options.release)
        .keep_debug(!options.release)
        .generate(pkg)
        .or_fail(|| format!("wasm-bindgen on {}", wasm.display()), fix)?;
    println!("    wrote {}", pkg.join(format!("{out_name}.js")).display());
    Ok(())
}

/// Runs wasm-opt from npm's binaryen over the generated module, in place.
///
/// Debian's binaryen is too old and silently produces a broken module, so only the pinned npm
/// one is used; without it the build goes on unoptimised rather than failing, because the site
/// still works, just bigger.
fn optimise(rustc_output: &Path, module: &Path) -> Result<()> {
    let root = repo_root();
    if let Err(error) = crate::setup::ensure_node_modules() {
        if is_ci() {
            return Err(error);
        }
        println!("    skipping wasm-opt: {}", error.what);
        return Ok(());
    }
    let wasm_opt = root.join("node_modules/.bin/wasm-opt");
    if !wasm_opt.is_file() {
        if let Some(error) = required_in_ci("wasm-opt", &wasm_opt) {
            return Err(error);
        }
        println!(
            "    skipping wasm-opt: {} not found (run `npm ci`)",
            wasm_opt.display()
        );
        return Ok(());
    }
    // wasm-opt assumes the MVP feature set unless told otherwise, and the module would fail
    // validation with the newer instructions rustc emits; enable exactly what rustc used.
    let bytes = std::fs::read(rustc_output).or_fail(
        || format!("reading {}", rustc_output.display()),
        "rerun the build",
    )?;
    let mut command = Command::new(&wasm_opt);
    command.arg("-Oz");
    command.args(low_memory_flag(&bytes));
    command.args(feature_flags(&bytes));
    command.args(STRIP_UNREAD_SECTIONS);
    command.arg(module).arg("-o").arg(module);
    util::run(
        &mut command,
        "wasm-opt rejected the module; run `cargo xtask build --debug` to skip it, and report \
         the feature it names (see `node_modules/.bin/wasm-opt --help`)",
    )?;
    check_no_machine_paths(module, &cargo_home())
}

/// wasm-opt's flag for a module that never uses its lowest kilobyte of memory: it may then fold
/// constant offsets into loads and stores (about 340 B less gzip for the light module). See
/// [`low_memory_flag`].
const LOW_MEMORY_UNUSED: &str = "--low-memory-unused";

/// [`LOW_MEMORY_UNUSED`] when rustc laid the memory out with the stack first: the stack grows
/// down from where the data begins, at 1 MiB, so only a stack overflow reaches the lowest
/// kilobyte. A module whose data starts lower (another linker layout) gets no flag.
pub(crate) fn low_memory_flag(wasm: &[u8]) -> Option<&'static str> {
    let lowest = lowest_data_address(wasm)?;
    (lowest >= 1024).then_some(LOW_MEMORY_UNUSED)
}

/// The lowest address an active data segment of `wasm` starts at, if every segment's offset is
/// a constant; `None` when there is none or one is computed.
fn lowest_data_address(wasm: &[u8]) -> Option<u32> {
    let mut lowest: Option<u32> = None;
    for payload in wasmparser::Parser::new(0).parse_all(wasm) {
        let wasmparser::Payload::DataSection(reader) = payload.ok()? else {
            continue;
        };
        for data in reader {
            if let wasmparser::DataKind::Active { offset_expr, .. } = data.ok()?.kind {
                let mut operators = offset_expr.get_operators_reader();
                let wasmparser::Operator::I32Const { value } = operators.read().ok()? else {
                    return None;
                };
                let address = u32::try_from(value).ok()?;
                lowest = Some(lowest.map_or(address, |lowest| lowest.min(address)));
            }
        }
    }
    lowest
}

/// Where the template for elements a page adds itself goes, beside the element's script.
pub(crate) const TEMPLATE: &str = "js/widget-template.html";

/// Writes the widget's markup for an element whose attributes are not known in advance: every
/// part, the interactions' panels included, hidden until the module shows what the element asks
/// for. The script links the stylesheets itself.
fn write_template(dist: &Path) -> Result<()> {
    let options = experiment::MarkupOptions {
        stylesheets: None,
        share: true,
        all_parts: true,
    };
    let markup = experiment::markup(&[], &options).map_err(|error| {
        Error::new(
            format!("the widget's default state cannot be drawn: {error}"),
            "the defaults in crates/experiment/src/state/controls.rs must describe a valid arm",
        )
    })?;
    let path = dist.join(TEMPLATE);
    std::fs::write(&path, markup).or_fail(
        || format!("writing {}", path.display()),
        "check the permissions of dist/",
    )?;
    println!("    wrote {}", path.display());
    Ok(())
}

/// The scripts' placeholders and the lists the build writes into them, from the view model's
/// one registry of keys.
fn key_lists() -> [(&'static str, String); 2] {
    let list = |names: Vec<&str>| {
        let quoted: Vec<String> = names.iter().map(|name| format!("'{name}'")).collect();
        format!("[{}]", quoted.join(", "))
    };
    [
        (
            "/* observed-attributes */ []",
            list(experiment::observed_attributes().collect()),
        ),
        (
            "/* state-keys */ []",
            list(
                experiment::StateKey::ALL
                    .map(experiment::StateKey::name)
                    .to_vec(),
            ),
        ),
    ]
}

/// Writes the attribute lists into every script in `dist/js/` that has their placeholders.
fn fill_key_lists(dist: &Path) -> Result<()> {
    let mut filled = 0;
    for path in walk(&dist.join("js"))? {
        if path.extension().is_none_or(|extension| extension != "js") {
            continue;
        }
        let text = std::fs::read_to_string(&path)
            .or_fail(|| format!("reading {}", path.display()), "rerun the build")?;
        let mut out = text.clone();
        for (placeholder, list) in key_lists() {
            out = out.replace(placeholder, &list);
        }
        if out != text {
            filled += 1;
            std::fs::write(&path, out)
                .or_fail(|| format!("writing {}", path.display()), "rerun the build")?;
        }
    }
    if filled == 0 {
        return Err(Error::new(
            "no script in web/js/ has the `/* observed-attributes */ []` placeholder",
            "keep the placeholders in web/js/jacobian-arm.js, which the build fills in",
        ));
    }
    Ok(())
}

/// wasm-opt's flags for exactly the features rustc used in `rustc_output`'s bytes: wasm-opt
/// assumes the MVP feature set otherwise, and the module would fail validation.
pub(crate) fn feature_flags(rustc_output: &[u8]) -> Vec<&'static str> {
    let mut flags = Vec::new();
    for feature in used_features(rustc_output) {
        match binaryen_flag(&feature) {
            Some(flag) => flags.push(flag),
            None => println!("    note: wasm-opt has no flag for feature `{feature}`"),
        }
    }
    flags
}

/// Minifies every stylesheet in `dist/css/` in place with [`minify_css`].
fn minify_stylesheets(dist: &Path) -> Result<()> {
    for path in walk(&dist.join("css"))? {
        if path.extension().is_some_and(|extension| extension == "css") {
            let text = std::fs::read_to_string(&path)
                .or_fail(|| format!("reading {}", path.display()), "rerun the build")?;
            std::fs::write(&path, minify_css(&text))
                .or_fail(|| format!("writing {}", path.display()), "rerun the build")?;
        }
    }
    Ok(())
}

/// A stylesheet without its comments and without the whitespace that carries no meaning:
/// runs of whitespace become one space, and none is kept next to `{`, `}` or `;`. Quoted
/// strings are copied as they are. The comments stay in `web/css/`, where they are read.
pub(crate) fn minify_css(css: &str) -> String {
    let mut out = String::with_capacity(css.len());
    let mut chars = css.chars().peekable();
    let mut pending_space = false;
    while let Some(c) = chars.next() {
        match c {
            '/' if chars.peek() == Some(&'*') => {
                chars.next();
                let mut previous = ' ';
                for c in chars.by_ref() {
                    if previous == '*' && c == '/' {
                        break;
                    }
                    previous = c;
                }
                pending_space = true;
            }
            c if c.is_whitespace() => pending_space = true,
            '{' | '}' | ';' => {
                while out.ends_with(' ') {
                    out.pop();
                }
                out.push(c);
                pending_space = false;
            }
            quote @ ('"' | '\'') => {
                push_pending_space(&mut out, &mut pending_space);
                out.push(quote);
                let mut escaped = false;
                for c in chars.by_ref() {
                    out.push(c);
                    if c == quote && !escaped {
                        break;
                    }
                    escaped = c == '\\' && !escaped;
                }
            }
            c => {
                push_pending_space(&mut out, &mut pending_space);
                out.push(c);
            }
        }
    }
    out.push('\n');
    out
}

fn push_pending_space(out: &mut String, pending_space: &mut bool) {
    if *pending_space && !out.is_empty() && !out.ends_with(['{', '}', ';']) {
        out.push(' ');
    }
    *pending_space = false;
}

/// The element's script in `dist/`, which finds the modules from its own address.
pub(crate) const LOADER: &str = "js/jacobian-arm.js";

/// The modules' glue in `dist/`, under the names wasm-bindgen gives them.
fn glue_scripts() -> Vec<String> {
    MODULES
        .iter()
        .map(|module| format!("pkg/{}.js", module.out_name))
        .collect()
}

/// Whether this is a CI run (`CI=true`, as CI services set it), where a missing optimiser is a
/// failure: a developer may build without one, but what CI tests must be what ships.
pub(crate) fn is_ci() -> bool {
    std::env::var("CI").is_ok_and(|value| means_ci(&value))
}

/// Whether a value of `CI` says this is CI: anything but empty, `false` or `0`.
fn means_ci(value: &str) -> bool {
    !matches!(value.trim(), "" | "false" | "0")
}

/// In CI, the error for a missing tool; elsewhere `None`, and the build goes on without it.
fn required_in_ci(tool: &str, path: &Path) -> Option<Error> {
    is_ci().then(|| {
        Error::new(
            format!(
                "{tool} is missing ({} not found) and CI=true: CI must test the optimised site",
                path.display()
            ),
            "run `npm ci` in the repository root (package.json pins binaryen and terser), or \
             unset CI to build without it",
        )
    })
}

/// Renames each module's glue and wasm file to carry a hash of both files' contents, and points
/// the element's script and the pages at the new names; returns each module's new file stem.
///
/// A cached glue script can then never meet another build's module: wasm-bindgen's import
/// names change from build to build, and such a pair fails to instantiate.
fn fingerprint_modules(dist: &Path) -> Result<Vec<(&'static Module, String)>> {
    let pkg = dist.join("pkg");
    let fix = "rerun the whole build; it writes pkg/ afresh";
    let mut renamed = Vec::new();
    for module in &MODULES {
        let glue = pkg.join(format!("{}.js", module.out_name));
        let wasm = pkg.join(format!("{}_bg.wasm", module.out_name));
        let mut hasher = sha1_smol::Sha1::new();
        for file in [&glue, &wasm] {
            let bytes =
                std::fs::read(file).or_fail(|| format!("reading {}", file.display()), fix)?;
            hasher.update(&bytes);
        }
        let digest = hasher.digest().to_string();
        let stem = format!("{}-{}", module.out_name, &digest[..HASH_DIGITS]);
        for (from, to) in [
            (&glue, pkg.join(format!("{stem}.js"))),
            (&wasm, pkg.join(format!("{stem}_bg.wasm"))),
        ] {
            std::fs::rename(from, &to).or_fail(
                || format!("renaming {} to {}", from.display(), to.display()),
                fix,
            )?;
        }
        renamed.push((module, stem));
    }

    let loader = dist.join(LOADER);
    let text = std::fs::read_to_string(&loader)
        .or_fail(|| format!("reading {}", loader.display()), fix)?;
    let stems = |name: &dyn Fn(&Module, &str) -> String| {
        let entries: Vec<String> = renamed
            .iter()
            .map(|(module, stem)| format!("{}: '{}'", module.short, name(module, stem)))
            .collect();
        format!("{{ {} }}", entries.join(", "))
    };
    let placeholder = format!(
        "/* module-files */ {}",
        stems(&|module, _| module.out_name.to_owned())
    );
    if !text.contains(&placeholder) {
        return Err(Error::new(
            format!("{LOADER} has no `{placeholder}` for the build to fill in"),
            "keep that line in web/js/jacobian-arm.js, with the modules in the order of \
             dist::MODULES",
        ));
    }
    let filled = text.replace(&placeholder, &stems(&|_, stem| stem.to_owned()));
    std::fs::write(&loader, filled).or_fail(|| format!("writing {}", loader.display()), fix)?;

    // The pages preload the module they use by its address.
    for page in walk(dist)? {
        if page.extension().is_none_or(|extension| extension != "html") {
            continue;
        }
        let text = std::fs::read_to_string(&page)
            .or_fail(|| format!("reading {}", page.display()), fix)?;
        let mut out = text.clone();
        for (module, stem) in &renamed {
            out = out
                .replace(
                    &format!("pkg/{}.js\"", module.out_name),
                    &format!("pkg/{stem}.js\""),
                )
                .replace(
                    &format!("pkg/{}_bg.wasm\"", module.out_name),
                    &format!("pkg/{stem}_bg.wasm\""),
                );
        }
        if out != text {
            std::fs::write(&page, out).or_fail(|| format!("writing {}", page.display()), fix)?;
        }
    }
    Ok(renamed)
}

/// Hex digits of the content hash in a module's file names: enough that two builds never
/// share one.
const HASH_DIGITS: usize = 10;

/// Minifies `scripts` (paths in `dist/`) in place with npm's terser. The element's script is
/// minified last, after the standalone page has been made from the readable one (it needs the
/// script's markers) and the modules' names are written into it. Property names are left alone,
/// so the module's imports still match. Without terser the build goes on with readable scripts,
/// as it does without wasm-opt, except in CI.
fn minify_scripts(dist: &Path, scripts: &[String]) -> Result<()> {
    let terser = repo_root().join("node_modules/.bin/terser");
    if !terser.is_file() {
        if let Some(error) = required_in_ci("terser", &terser) {
            return Err(error);
        }
        println!(
            "    skipping minification: {} not found (run `npm ci`)",
            terser.display()
        );
        return Ok(());
    }
    for script in scripts {
        let path = dist.join(script);
        util::run(
            Command::new(&terser)
                .arg(&path)
                .args(["--module", "--compress", "--mangle", "--output"])
                .arg(&path),
            &format!(
                "terser could not minify dist/{script}; run `npm ci` to restore the pinned terser"
            ),
        )?;
    }
    Ok(())
}

/// The features listed as used (`+`) in a module's `target_features` custom section; none when
/// the module has no such section or it cannot be read.
pub(crate) fn used_features(wasm: &[u8]) -> Vec<String> {
    let section = wasmparser::Parser::new(0)
        .parse_all(wasm)
        .map_while(std::result::Result::ok)
        .find_map(|payload| match payload {
            wasmparser::Payload::CustomSection(section) if section.name() == "target_features" => {
                Some((section.data(), section.data_offset()))
            }
            _ => None,
        });
    let Some((data, offset)) = section else {
        return Vec::new();
    };
    // The section is a count, then each feature as a prefix byte and a name.
    let mut reader = wasmparser::BinaryReader::new(data, offset);
    let mut features = Vec::new();
    let Ok(count) = reader.read_var_u32() else {
        return features;
    };
    for _ in 0..count {
        let (Ok(prefix), Ok(name)) = (reader.read_u8(), reader.read_string()) else {
            break;
        };
        if prefix == b'+' {
            features.push(name.to_owned());
        }
    }
    features
}

/// LLVM's feature names (as in `target_features`) to wasm-opt's flags.
fn binaryen_flag(feature: &str) -> Option<&'static str> {
    Some(match feature {
        "atomics" => "--enable-threads",
        "bulk-memory" => "--enable-bulk-memory",
        "bulk-memory-opt" => "--enable-bulk-memory-opt",
        "call-indirect-overlong" => "--enable-call-indirect-overlong",
        "exception-handling" => "--enable-exception-handling",
        "extended-const" => "--enable-extended-const",
        "fp16" => "--enable-fp16",
        "gc" => "--enable-gc",
        "memory64" => "--enable-memory64",
        "multimemory" => "--enable-multimemory",
        "multivalue" => "--enable-multivalue",
        "mutable-globals" => "--enable-mutable-globals",
        "nontrapping-fptoint" => "--enable-nontrapping-float-to-int",
        "reference-types" => "--enable-reference-types",
        "relaxed-simd" => "--enable-relaxed-simd",
        "sign-ext" => "--enable-sign-ext",
        "simd128" => "--enable-simd",
        "tail-call" => "--enable-tail-call",
        _ => return None,
    })
}

/// Copies `web/` into `dist/`, rendering HTML pages on the way.
fn copy_site(web: &Path, dist: &Path, root: &Path) -> Result<()> {
    let fix = "check the permissions of web/ and dist/";
    if !web.is_dir() {
        println!(
            "    warning: {} does not exist; dist/ holds only pkg/",
            web.display()
        );
        return Ok(());
    }
    let mut pages = 0;
    let mut files = 0;
    for source in walk(web)? {
        let relative = source.strip_prefix(web).unwrap_or(&source);
        let destination = dist.join(relative);
        if let Some(parent) = destination.parent() {
            std::fs::create_dir_all(parent)
                .or_fail(|| format!("creating {}", parent.display()), fix)?;
        }
        if source
            .extension()
            .is_some_and(|extension| extension == "html")
        {
            let html = std::fs::read_to_string(&source).or_fail(
                || format!("reading {}", source.display()),
                "save the page as UTF-8",
            )?;
            let page = source.strip_prefix(root).unwrap_or(&source);
            let rendered = site::render_page(page, &html)?;
            std::fs::write(&destination, rendered)
                .or_fail(|| format!("writing {}", destination.display()), fix)?;
            pages += 1;
        } else {
            std::fs::copy(&source, &destination)
                .or_fail(|| format!("copying {}", source.display()), fix)?;
            files += 1;
        }
    }
    if !dist.join("index.html").is_file() {
        println!("    warning: web/index.html is missing, so `/` will answer 404");
    }
    println!("    {pages} pages rendered, {files} other files copied");
    Ok(())
}

fn print_sizes(dist: &Path) -> Result<()> {
    let files = walk(dist)?;
    let width = files
        .iter()
        .map(|file| {
            file.strip_prefix(dist)
                .unwrap_or(file)
                .display()
                .to_string()
                .len()
        })
        .max()
        .unwrap_or(0);
    let (mut raw_total, mut gzip_total) = (0u64, 0u64);
    for file in &files {
        let raw = std::fs::metadata(file).map(|meta| meta.len()).unwrap_or(0);
        let gzip = gzip_size(file);
        raw_total += raw;
        gzip_total += gzip.unwrap_or(0);
        let name = file
            .strip_prefix(dist)
            .unwrap_or(file)
            .display()
            .to_string();
        let gzip = gzip.map_or_else(|| "-".to_string(), |size| size.to_string());
        println!("    {name:<width$}  {raw:>9}  {gzip:>9}");
    }
    println!("    {:<width$}  {raw_total:>9}  {gzip_total:>9}", "total");
    Ok(())
}

/// Bytes of the file gzipped at the best level, the cheap estimate of what a server would send;
/// `None` if it cannot be read (the size report is informational only).
fn gzip_size(file: &Path) -> Option<u64> {
    use std::io::Write;
    let bytes = std::fs::read(file).ok()?;
    let mut encoder = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    encoder.write_all(&bytes).ok()?;
    Some(encoder.finish().ok()?.len() as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_registry_and_git_checkout_is_remapped_to_its_crates_folders() {
        let home = std::env::temp_dir().join(format!("xtask-cargo-home-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&home);
        for folder in [
            "registry/src/index.example-1234/js-sys-0.3.107",
            "registry/src/mirror-5678",
            "git/checkouts/glam-abcd/0123456",
        ] {
            std::fs::create_dir_all(home.join(folder)).unwrap();
        }
        // A stray file is not a source folder.
        std::fs::write(home.join("registry/src/notes.txt"), "").unwrap();
        let remaps = dependency_path_remaps(&home);
        let home_text = home.display();
        assert_eq!(
            remaps,
            [
                format!("--remap-path-prefix={home_text}/registry/src/="),
                format!("--remap-path-prefix={home_text}/git/checkouts/="),
                format!("--remap-path-prefix={home_text}/registry/src/index.example-1234/="),
                format!("--remap-path-prefix={home_text}/registry/src/mirror-5678/="),
                format!("--remap-path-prefix={home_text}/git/checkouts/glam-abcd/0123456/="),
            ]
        );
        std::fs::remove_dir_all(&home).unwrap();
        // No Cargo home yet: only the folders a build would download into, and no error.
        assert_eq!(dependency_path_remaps(&home).len(), 2);
        assert_eq!(
            toml_string_array(&[r#"a "b" \c"#.to_owned(), "d".to_owned()]),
            r#"["a \"b\" \\c", "d"]"#
        );
    }

    #[test]
    fn a_module_that_names_the_cargo_home_is_refused() {
        let dir = std::env::temp_dir().join(format!("xtask-machine-paths-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let module = dir.join("module.wasm");
        let home = Path::new("/home/builder/.cargo");
        std::fs::write(&module, b"\0asm...js-sys-0.3.107/src/lib.rs...").unwrap();
        assert!(check_no_machine_paths(&module, home).is_ok());
        std::fs::write(
            &module,
            b"\0asm.../home/builder/.cargo/registry/src/x/lib.rs",
        )
        .unwrap();
        let error = check_no_machine_paths(&module, home).unwrap_err();
        assert!(
            error.what.contains("/home/builder/.cargo"),
            "{}",
            error.what
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// A module with only a `target_features` section listing `+a-b`, `-c` and `+sign-ext`.
    fn module_with_features() -> Vec<u8> {
        let mut body = Vec::new();
        let name = b"target_features";
        body.push(name.len() as u8);
        body.extend_from_slice(name);
        body.push(3);
        for (prefix, feature) in [(b'+', "a-b"), (b'-', "c"), (b'+', "sign-ext")] {
            body.push(prefix);
            body.push(feature.len() as u8);
            body.extend_from_slice(feature.as_bytes());
        }
        let mut module = b"\0asm\x01\0\0\0".to_vec();
        module.push(0);
        module.push(body.len() as u8);
        module.extend(body);
        module
    }

    #[test]
    fn minified_css_keeps_selectors_values_and_strings() {
        let css = "/* The host. */\n:host {\n  --ja-font: system-ui, \"Segoe  UI\";\n}\n\
                   @media (scripting: enabled) {\n  a > b:hover ,c { margin: calc(1px + 2px) 0; }\n}\n\
                   .x::after { content: \"/* not a comment */\"; }\n";
        assert_eq!(
            minify_css(css),
            ":host{--ja-font: system-ui, \"Segoe  UI\";}@media (scripting: enabled){a > b:hover ,c{\
             margin: calc(1px + 2px) 0;}}.x::after{content: \"/* not a comment */\";}\n"
        );
    }

    #[test]
    fn used_features_reads_the_plus_entries() {
        assert_eq!(used_features(&module_with_features()), ["a-b", "sign-ext"]);
        assert!(used_features(b"\0asm\x01\0\0\0").is_empty());
        assert!(
            used_features(b"\0asm\x01\0\0\0\0\xff").is_empty(),
            "truncated input"
        );
    }

    #[test]
    fn low_memory_counts_as_unused_only_when_the_data_starts_above_it() {
        // A module of 17 pages of memory and one active data segment, "hi", at the address
        // that `offset` encodes as a signed LEB128 `i32.const`.
        let module = |offset: &[u8]| {
            let mut bytes = b"\0asm\x01\0\0\0".to_vec();
            bytes.extend([5, 3, 1, 0, 17]);
            let mut segment = vec![1, 0, 0x41];
            segment.extend(offset);
            segment.extend([0x0b, 2, b'h', b'i']);
            bytes.extend([11, segment.len() as u8]);
            bytes.extend(segment);
            bytes
        };
        assert_eq!(low_memory_flag(&module(&[8])), None, "data at 8");
        assert_eq!(
            low_memory_flag(&module(&[0xff, 0x07])),
            None,
            "data at 1023"
        );
        assert_eq!(
            low_memory_flag(&module(&[0x80, 0x08])),
            Some(LOW_MEMORY_UNUSED),
            "data at 1024"
        );
        assert_eq!(
            low_memory_flag(&module(&[0x80, 0x80, 0xc0, 0x00])),
            Some(LOW_MEMORY_UNUSED),
            "data at 1 MiB, as rustc lays it out"
        );
        assert_eq!(low_memory_flag(b"\0asm\x01\0\0\0"), None, "no data");
    }

    #[test]
    fn ci_is_any_value_of_ci_but_empty_false_or_zero() {
        for value in ["true", "1", "yes"] {
            assert!(means_ci(value), "{value}");
        }
        for value in ["", "false", "0", " "] {
            assert!(!means_ci(value), "{value:?}");
        }
    }

    #[test]
    fn feature_names_map_to_wasm_opt_flags() {
        assert_eq!(
            binaryen_flag("nontrapping-fptoint"),
            Some("--enable-nontrapping-float-to-int")
        );
        assert_eq!(binaryen_flag("simd128"), Some("--enable-simd"));
        assert_eq!(binaryen_flag("made-up"), None);
    }
}
