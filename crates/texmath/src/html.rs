//! Finds the TeX spans in an HTML page and splices in their MathML.
//!
//! This is not an HTML parser: it only needs to know where text is, so it skips
//! tags (quoted attribute values included), comments and the contents of elements
//! whose text is not prose. That keeps backslashes in code listings and in
//! attribute values out of the converter's way.

use crate::{MathError, convert};

/// Elements whose contents are copied through untouched.
const RAW_ELEMENTS: &[&str] = &["pre", "code", "script", "style", "textarea", "math"];

pub(crate) fn render(html: &str) -> Result<String, MathError> {
    let mut out = String::with_capacity(html.len() * 2);
    let bytes = html.as_bytes();
    let mut i = 0;
    // Start of the stretch of input not yet copied to `out`.
    let mut copied = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'<' if html[i..].starts_with("<!--") => {
                i = match html[i..].find("-->") {
                    Some(end) => i + end + 3,
                    None => return Err(page_error(html, i, "unclosed HTML comment")),
                };
            }
            b'<' if bytes
                .get(i + 1)
                .is_some_and(|b| b.is_ascii_alphabetic() || *b == b'/') =>
            {
                let tag_end =
                    end_of_tag(html, i).ok_or_else(|| page_error(html, i, "unclosed HTML tag"))?;
                let name = tag_name(&html[i + 1..tag_end]);
                let opening = bytes[i + 1] != b'/' && !html[..tag_end].ends_with("/>");
                i = tag_end;
                if opening && RAW_ELEMENTS.contains(&name.as_str()) {
                    i = end_of_raw(html, i, &name).ok_or_else(|| {
                        page_error(html, i, &format!("unclosed <{name}> element"))
                    })?;
                }
            }
            b'\\' if matches!(bytes.get(i + 1), Some(b'(' | b'[')) => {
                let display = bytes[i + 1] == b'[';
                let body_start = i + 2;
                let close = if display { b']' } else { b')' };
                let body_end = find_close(bytes, body_start, close).ok_or_else(|| {
                    let opener = if display { r"\[" } else { r"\(" };
                    page_error(
                        html,
                        i,
                        &format!("`{opener}` is not closed before the next tag or the end"),
                    )
                })?;
                let tex = &html[body_start..body_end];
                let error = |message: String| MathError {
                    line: line_of(html, i),
                    message,
                    tex: tex.to_owned(),
                };
                let decoded = decode_entities(tex);
                let mathml = convert(&decoded, display).map_err(error)?;
                out.push_str(&html[copied..i]);
                i = body_end + 2;
                // Browsers may wrap between an inline <math> and the punctuation
                // after it, stranding a full stop at the start of a line; a
                // no-wrap span keeps them together (styled by the page's CSS).
                let punct = if display {
                    0
                } else {
                    trailing_punctuation(&html[i..])
                };
                if punct > 0 {
                    out.push_str(r#"<span class="tex-nowrap">"#);
                    out.push_str(&mathml);
                    out.push_str(&html[i..i + punct]);
                    out.push_str("</span>");
                    i += punct;
                } else {
                    out.push_str(&mathml);
                }
                copied = i;
            }
            b'\\' if matches!(bytes.get(i + 1), Some(b')' | b']')) => {
                let which = &html[i..i + 2];
                return Err(page_error(
                    html,
                    i,
                    &format!("`{which}` without an opening delimiter"),
                ));
            }
            _ => i += 1,
        }
    }
    out.push_str(&html[copied..]);
    Ok(out)
}

/// Index just after the `>` that ends the tag starting at `start`.
fn end_of_tag(html: &str, start: usize) -> Option<usize> {
    let mut quote = None;
    for (offset, b) in html.as_bytes()[start..].iter().enumerate() {
        match (quote, b) {
            (None, b'"' | b'\'') => quote = Some(*b),
            (Some(q), _) if *b == q => quote = None,
            (None, b'>') => return Some(start + offset + 1),
            _ => {}
        }
    }
    None
}

/// The lower-cased element name at the start of a tag's text (after the `<`).
fn tag_name(tag: &str) -> String {
    tag.trim_start_matches('/')
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '-')
        .map(|c| c.to_ascii_lowercase())
        .collect()
}

/// Index just after the `</name>` that closes a raw element's contents from `from`.
fn end_of_raw(html: &str, from: usize, name: &str) -> Option<usize> {
    let lower = html[from..].to_ascii_lowercase();
    let close = format!("</{name}");
    let mut search = 0;
    while let Some(found) = lower[search..].find(&close) {
        let at = search + found;
        let after = lower.as_bytes().get(at + close.len());
        // "</code>" closes <code>; "</codex>" would not.
        if after.is_none_or(|b| !b.is_ascii_alphanumeric() && *b != b'-') {
            return end_of_tag(html, from + at);
        }
        search = at + close.len();
    }
    None
}

/// Index of the backslash of the `\)` or `\]` ending a formula body. A backslash
/// always takes the next character with it, so `\\` (a table row break) is
/// never mistaken for the start of a closing delimiter. A formula never contains
/// `<` (less-than is `\lt`), so meeting one means the delimiter was left open.
fn find_close(bytes: &[u8], mut i: usize, close: u8) -> Option<usize> {
    while i < bytes.len() {
        if bytes[i] == b'<' {
            return None;
        }
        if bytes[i] == b'\\' {
            if bytes.get(i + 1) == Some(&close) {
                return Some(i);
            }
            i += 2;
        } else {
            i += 1;
        }
    }
    None
}

/// Length of the run of closing punctuation at the start of `text`.
fn trailing_punctuation(text: &str) -> usize {
    text.len()
        - text
            .trim_start_matches(['.', ',', ';', ':', '!', '?', ')', ']', '’', '”'])
            .len()
}

/// Formulas sit in HTML source, where `&`, `<` and `>` may be escaped.
fn decode_entities(tex: &str) -> String {
    tex.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

fn line_of(html: &str, at: usize) -> usize {
    html.as_bytes()[..at]
        .iter()
        .filter(|b| **b == b'\n')
        .count()
        + 1
}

fn page_error(html: &str, at: usize, message: &str) -> MathError {
    MathError {
        line: line_of(html, at),
        message: message.to_owned(),
        tex: String::new(),
    }
}
