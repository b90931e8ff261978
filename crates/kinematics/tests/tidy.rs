//! Workspace tidiness: the maths core stays free of web dependencies, and
//! every Rust source file under `crates/` opens with a `//!` doc line.

use std::fs;
use std::path::{Path, PathBuf};

const WEB_CRATES: [&str; 4] = ["wasm-bindgen", "web-sys", "js-sys", "serde-wasm-bindgen"];

fn crate_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn core_has_no_web_dependency() {
    let manifest = fs::read_to_string(crate_dir().join("Cargo.toml")).expect("Cargo.toml reads");
    for name in WEB_CRATES {
        // Cargo treats `-` and `_` in crate names alike.
        for spelling in [name.to_owned(), name.replace('-', "_")] {
            assert!(
                !manifest.contains(&spelling),
                "kinematics/Cargo.toml mentions {spelling}"
            );
        }
    }
}

/// Every `.rs` file under `dir`, skipping build output and hidden directories.
fn rust_files(dir: &Path, found: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .map(|entry| entry.expect("directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default();
        if path.is_dir() {
            if name != "target" && !name.starts_with('.') {
                rust_files(&path, found);
            }
        } else if name.ends_with(".rs") {
            found.push(path);
        }
    }
}

#[test]
fn every_rust_file_opens_with_a_module_doc_line() {
    let crates = crate_dir().join("../..").join("crates");
    let mut files = Vec::new();
    rust_files(&crates, &mut files);
    assert!(
        files.iter().any(|f| f.ends_with("kinematics/src/lib.rs")),
        "walked the wrong directory: {}",
        crates.display()
    );
    let offenders: Vec<String> = files
        .iter()
        .filter(|file| {
            let text = fs::read_to_string(file).unwrap_or_default();
            !text
                .lines()
                .next()
                .is_some_and(|line| line.starts_with("//!"))
        })
        .map(|file| {
            file.strip_prefix(&crates)
                .unwrap_or(file)
                .display()
                .to_string()
        })
        .collect();
    assert!(
        offenders.is_empty(),
        "files without a leading `//!` line: {offenders:?}"
    );
}
