//! Turns the HTML sources in `web/` into the pages that ship in `dist/`.
//!
//! A page passes through unchanged except for three things:
//! - include directives, `<!-- include: relative/path/from/repo/root -->`, replaced by the named
//!   file's text, HTML-escaped, so a page shows real source code that cannot drift from the code
//!   that is compiled;
//! - `<!-- experiment: static -->`, replaced by a static picture of the experiment's default
//!   state, drawn by the same view model as the live widget;
//! - TeX between `\( \)` or `\[ \]`, turned into MathML by `texmath`.

use std::path::{Component, Path};

use crate::util::{Error, OrFail, Result, repo_root};

const COMMENT_OPEN: &str = "<!--";
const COMMENT_CLOSE: &str = "-->";
const INCLUDE: &str = "include:";

/// Renders one page. `path` names the page (relative to the repo root) for error messages.
pub(crate) fn render_page(path: &Path, html: &str) -> Result<String> {
    let html = texmath::render_math(html).map_err(|error| {
        Error::new(
            format!("{}: {error}", path.display()),
            "write maths as TeX between \\( \\) or \\[ \\] using only the commands texmath \
             supports (crates/texmath/src/symbols.rs, parser.rs); fix the formula on that line",
        )
    })?;
    expand_includes(&repo_root(), path, &html)
}

/// The directive replaced by a static picture of the experiment's default
/// state, for readers whose browser cannot run the widget.
const STATIC_EXPERIMENT: &str = "experiment: static";

/// The static picture, rendered by the same view model as the live widget.
fn static_experiment(page: &Path) -> Result<String> {
    experiment::render_static(&experiment::Controls::default()).map_err(|error| {
        Error::new(
            format!(
                "{}: the default state cannot be drawn: {error}",
                page.display()
            ),
            "the defaults in crates/experiment/src/controls.rs must describe a valid arm",
        )
    })
}

/// Replaces every include directive in `html` with the escaped content of the file it names,
/// resolved against `root`. Other comments are left as they are.
pub(crate) fn expand_includes(root: &Path, page: &Path, html: &str) -> Result<String> {
    let mut out = String::with_capacity(html.len());
    let mut rest = html;
    while let Some(start) = rest.find(COMMENT_OPEN) {
        out.push_str(&rest[..start]);
        let after_open = &rest[start + COMMENT_OPEN.len()..];
        let Some(end) = after_open.find(COMMENT_CLOSE) else {
            // An unterminated comment is the browser's business, not ours: pass it through.
            out.push_str(&rest[start..]);
            return Ok(out);
        };
        let body = after_open[..end].trim();
        match body.strip_prefix(INCLUDE) {
            Some(target) => out.push_str(&escape_html(&read_include(root, page, target.trim())?)),
            None if body == STATIC_EXPERIMENT => out.push_str(&static_experiment(page)?),
            None => {
                out.push_str(&rest[start..start + COMMENT_OPEN.len() + end + COMMENT_CLOSE.len()])
            }
        }
        rest = &after_open[end + COMMENT_CLOSE.len()..];
    }
    out.push_str(rest);
    Ok(out)
}

fn read_include(root: &Path, page: &Path, target: &str) -> Result<String> {
    let fix = "include paths are relative to the repository root, e.g. \
               `<!-- include: crates/kinematics/src/arm.rs -->`; fix the path in the page";
    let relative = Path::new(target);
    // Only plain relative paths inside the repository: a page must not be able to pull in
    // arbitrary files from the build machine.
    let inside = !target.is_empty()
        && relative
            .components()
            .all(|component| matches!(component, Component::Normal(_)));
    if !inside {
        return Err(Error::new(
            format!(
                "{}: include `{target}` is not a relative path inside the repo",
                page.display()
            ),
            fix,
        ));
    }
    std::fs::read_to_string(root.join(relative)).or_fail(
        || format!("{}: cannot include `{target}`", page.display()),
        fix,
    )
}

/// Escapes text for use in HTML element content and in quoted attribute values.
pub(crate) fn escape_html(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + text.len() / 8);
    for ch in text.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(ch),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// A scratch directory unique to one test, removed when dropped.
    struct Scratch(PathBuf);

    impl Scratch {
        fn new(name: &str) -> Self {
            let dir =
                std::env::temp_dir().join(format!("xtask-site-{name}-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(dir.join("src")).unwrap();
            Self(dir)
        }
    }

    impl Drop for Scratch {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn pages_without_directives_pass_through_unchanged() {
        let html = "<!doctype html><p>a &amp; b</p><!-- a comment --><!-- unterminated";
        let out = expand_includes(Path::new("/nonexistent"), Path::new("web/a.html"), html);
        assert_eq!(out.unwrap(), html);
    }

    #[test]
    fn include_is_replaced_by_escaped_content() {
        let scratch = Scratch::new("escape");
        std::fs::write(
            scratch.0.join("src/x.rs"),
            "if a < b && c > \"d\" { 'e' }\n",
        )
        .unwrap();
        let html = "<pre><code><!--   include: src/x.rs   --></code></pre>";
        let out = expand_includes(&scratch.0, Path::new("web/a.html"), html).unwrap();
        assert_eq!(
            out,
            "<pre><code>if a &lt; b &amp;&amp; c &gt; &quot;d&quot; { &#39;e&#39; }\n</code></pre>"
        );
    }

    #[test]
    fn included_directives_are_not_expanded_again() {
        let scratch = Scratch::new("nested");
        std::fs::write(
            scratch.0.join("src/page.html"),
            "<!-- include: src/page.html -->",
        )
        .unwrap();
        let html = "<!--include:src/page.html-->";
        let out = expand_includes(&scratch.0, Path::new("web/a.html"), html).unwrap();
        assert_eq!(out, "&lt;!-- include: src/page.html --&gt;");
    }

    #[test]
    fn several_includes_and_surrounding_text_are_kept_in_order() {
        let scratch = Scratch::new("order");
        std::fs::write(scratch.0.join("src/a"), "A").unwrap();
        std::fs::write(scratch.0.join("src/b"), "B").unwrap();
        let html = "1<!-- include: src/a -->2<!-- other -->3<!-- include: src/b -->4";
        let out = expand_includes(&scratch.0, Path::new("web/a.html"), html).unwrap();
        assert_eq!(out, "1A2<!-- other -->3B4");
    }

    #[test]
    fn include_outside_the_repo_is_rejected() {
        for target in ["../secret", "/etc/passwd", "src/../../secret", ""] {
            let html = format!("<!-- include: {target} -->");
            let error = expand_includes(Path::new("/tmp"), Path::new("web/a.html"), &html)
                .expect_err(target);
            assert!(error.what.contains("web/a.html"), "{error}");
        }
    }

    #[test]
    fn missing_include_names_the_page_and_the_file() {
        let html = "<!-- include: src/missing.rs -->";
        let error = expand_includes(Path::new("/nonexistent"), Path::new("web/a.html"), html)
            .expect_err("missing file");
        assert!(error.what.contains("web/a.html"), "{error}");
        assert!(error.what.contains("src/missing.rs"), "{error}");
    }

    #[test]
    fn escape_covers_all_special_characters() {
        assert_eq!(
            escape_html(r#"<a href="x">'&'</a>"#),
            "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;"
        );
        assert_eq!(escape_html("plain ü"), "plain ü");
    }
}
