//! Turns the HTML sources in `web/` into the pages that ship in `dist/`.
//!
//! A page passes through unchanged except for four things:
//! - include directives, `<!-- include: relative/path/from/repo/root -->`, replaced by the named
//!   file's text, HTML-escaped, so a page shows real source code that cannot drift from the code
//!   that is compiled;
//! - other comments, dropped: they are notes for whoever edits the page, which every reader
//!   would otherwise download;
//! - every `<jacobian-arm …>` element gets its widget already rendered, for its own attributes,
//!   inside a declarative shadow root, by the view model's one renderer;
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
    let html = expand_comments(&repo_root(), path, &html)?;
    prerender_widgets(path, &html, "css/")
}

const WIDGET_TAG: &str = "<jacobian-arm";

/// `html` with the widget rendered into every `<jacobian-arm>` element, inside a declarative
/// shadow root whose stylesheets are linked from `stylesheets` (relative to the page).
pub(crate) fn prerender_widgets(page: &Path, html: &str, stylesheets: &str) -> Result<String> {
    let mut out = String::with_capacity(html.len() + 64 * 1024);
    let mut rest = html;
    while let Some(start) = rest.find(WIDGET_TAG) {
        let after_name = &rest[start + WIDGET_TAG.len()..];
        // `<jacobian-arm-standalone…` or the like is another tag.
        if !after_name.starts_with([' ', '>', '\n', '\t', '/']) {
            out.push_str(&rest[..start + WIDGET_TAG.len()]);
            rest = after_name;
            continue;
        }
        let Some((attributes, tag_length)) = start_tag_attributes(after_name) else {
            return Err(Error::new(
                format!(
                    "{}: a <jacobian-arm> start tag is not closed",
                    page.display()
                ),
                "close the tag with `>`",
            ));
        };
        out.push_str(&rest[..start + WIDGET_TAG.len() + tag_length]);
        let pairs: Vec<(&str, &str)> = attributes
            .iter()
            .map(|(name, value)| (name.as_str(), value.as_str()))
            .collect();
        let options = experiment::MarkupOptions {
            stylesheets: Some(stylesheets),
            share: true,
            all_parts: false,
        };
        let markup = experiment::markup(&pairs, &options).map_err(|error| {
            Error::new(
                format!("{}: the widget cannot be drawn: {error}", page.display()),
                "give the <jacobian-arm> element values inside the controls' ranges",
            )
        })?;
        out.push_str("<template shadowrootmode=\"open\">");
        out.push_str(&markup);
        out.push_str("</template>");
        rest = &after_name[tag_length..];
    }
    out.push_str(rest);
    Ok(out)
}

/// The attributes of the first `<jacobian-arm>` element in `html`.
pub(crate) fn first_widget_attributes(html: &str) -> Option<Vec<(String, String)>> {
    let mut rest = html;
    while let Some(start) = rest.find(WIDGET_TAG) {
        let after_name = &rest[start + WIDGET_TAG.len()..];
        if after_name.starts_with([' ', '>', '\n', '\t', '/']) {
            return start_tag_attributes(after_name).map(|(attributes, _)| attributes);
        }
        rest = after_name;
    }
    None
}

/// The attributes of a start tag whose name has been read, and the length of the rest of the
/// tag up to and including its `>`; values are unquoted and their character references decoded.
fn start_tag_attributes(tag: &str) -> Option<(Vec<(String, String)>, usize)> {
    let bytes = tag.as_bytes();
    let mut at = 0;
    let mut attributes = Vec::new();
    loop {
        while at < bytes.len() && bytes[at].is_ascii_whitespace() {
            at += 1;
        }
        match bytes.get(at)? {
            b'>' => return Some((attributes, at + 1)),
            b'/' => {
                at += 1;
                continue;
            }
            _ => {}
        }
        let name_start = at;
        while at < bytes.len()
            && !bytes[at].is_ascii_whitespace()
            && !matches!(bytes[at], b'=' | b'>' | b'/')
        {
            at += 1;
        }
        let name = tag[name_start..at].to_ascii_lowercase();
        let mut value = String::new();
        if bytes.get(at) == Some(&b'=') {
            at += 1;
            match bytes.get(at)? {
                quote @ (b'"' | b'\'') => {
                    let end = at + 1 + tag[at + 1..].find(char::from(*quote))?;
                    value = decode_references(&tag[at + 1..end]);
                    at = end + 1;
                }
                _ => {
                    let value_start = at;
                    while at < bytes.len() && !bytes[at].is_ascii_whitespace() && bytes[at] != b'>'
                    {
                        at += 1;
                    }
                    value = decode_references(&tag[value_start..at]);
                }
            }
        }
        attributes.push((name, value));
    }
}

/// The few character references attribute values in our pages use.
fn decode_references(text: &str) -> String {
    text.replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// Replaces every include directive in `html` with the escaped content of the file it names,
/// resolved against `root`, and drops every other comment, with its line when it has one of its
/// own.
pub(crate) fn expand_comments(root: &Path, page: &Path, html: &str) -> Result<String> {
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
        rest = &after_open[end + COMMENT_CLOSE.len()..];
        let body = after_open[..end].trim();
        match body.strip_prefix(INCLUDE) {
            Some(target) => out.push_str(&escape_html(&read_include(root, page, target.trim())?)),
            None => {
                let indented = out.trim_end_matches([' ', '\t']).len();
                let own_line = (indented == 0 || out[..indented].ends_with('\n'))
                    && (rest.is_empty() || rest.starts_with('\n'));
                if own_line {
                    out.truncate(indented);
                    rest = rest.strip_prefix('\n').unwrap_or(rest);
                }
            }
        }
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
    fn pages_without_comments_pass_through_unchanged() {
        let html = "<!doctype html>\n<p>a &amp; b &lt;!-- not a comment --&gt;</p>\n";
        let out = expand_comments(Path::new("/nonexistent"), Path::new("web/a.html"), html);
        assert_eq!(out.unwrap(), html);
    }

    #[test]
    fn other_comments_are_dropped_with_their_own_lines() {
        let html = "<head>\n  <!-- a note\n       on two lines -->\n  <script src=\"a.js\"></script>\n\
                    <p>kept <!-- inline --> text</p>\n<!-- last -->";
        let out = expand_comments(Path::new("/nonexistent"), Path::new("web/a.html"), html);
        assert_eq!(
            out.unwrap(),
            "<head>\n  <script src=\"a.js\"></script>\n<p>kept  text</p>\n"
        );
    }

    #[test]
    fn an_unterminated_comment_is_left_to_the_browser() {
        let html = "<p>a</p><!-- unterminated";
        let out = expand_comments(Path::new("/nonexistent"), Path::new("web/a.html"), html);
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
        let out = expand_comments(&scratch.0, Path::new("web/a.html"), html).unwrap();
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
        let out = expand_comments(&scratch.0, Path::new("web/a.html"), html).unwrap();
        assert_eq!(out, "&lt;!-- include: src/page.html --&gt;");
    }

    #[test]
    fn several_includes_and_surrounding_text_are_kept_in_order() {
        let scratch = Scratch::new("order");
        std::fs::write(scratch.0.join("src/a"), "A").unwrap();
        std::fs::write(scratch.0.join("src/b"), "B").unwrap();
        let html = "1<!-- include: src/a -->2<!-- other -->3<!-- include: src/b -->4";
        let out = expand_comments(&scratch.0, Path::new("web/a.html"), html).unwrap();
        assert_eq!(out, "1A23B4");
    }

    #[test]
    fn include_outside_the_repo_is_rejected() {
        for target in ["../secret", "/etc/passwd", "src/../../secret", ""] {
            let html = format!("<!-- include: {target} -->");
            let error = expand_comments(Path::new("/tmp"), Path::new("web/a.html"), &html)
                .expect_err(target);
            assert!(error.what.contains("web/a.html"), "{error}");
        }
    }

    #[test]
    fn missing_include_names_the_page_and_the_file() {
        let html = "<!-- include: src/missing.rs -->";
        let error = expand_comments(Path::new("/nonexistent"), Path::new("web/a.html"), html)
            .expect_err("missing file");
        assert!(error.what.contains("web/a.html"), "{error}");
        assert!(error.what.contains("src/missing.rs"), "{error}");
    }

    #[test]
    fn every_widget_gets_a_shadow_root_rendered_for_its_attributes() {
        let html = "<p>x</p><jacobian-arm id=\"a\" q1='30' url-state></jacobian-arm>\
                    <jacobian-arm-other></jacobian-arm-other><jacobian-arm preset=straight-arm>";
        let out = prerender_widgets(Path::new("web/a.html"), html, "css/").unwrap();
        assert_eq!(out.matches("<template shadowrootmode=\"open\">").count(), 2);
        assert!(out.contains("<jacobian-arm id=\"a\" q1='30' url-state><template"));
        assert!(
            out.contains("data-rendered=\"q1=30&amp;url-state\""),
            "{out}"
        );
        assert!(out.contains("<jacobian-arm-other></jacobian-arm-other>"));
        assert!(out.contains("href=\"css/widget.css\""));
        assert!(out.contains("data-rendered=\"preset=straight-arm\""));
    }

    #[test]
    fn start_tags_are_read_like_a_browser_reads_them() {
        let (attributes, length) =
            start_tag_attributes(" A=\"1 &amp; 2\" b='x' c=d e>rest").unwrap();
        assert_eq!(length, " A=\"1 &amp; 2\" b='x' c=d e>".len());
        let expected: Vec<(String, String)> = [("a", "1 & 2"), ("b", "x"), ("c", "d"), ("e", "")]
            .iter()
            .map(|(name, value)| ((*name).to_owned(), (*value).to_owned()))
            .collect();
        assert_eq!(attributes, expected);
        assert_eq!(start_tag_attributes(" a=\"unclosed"), None);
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
