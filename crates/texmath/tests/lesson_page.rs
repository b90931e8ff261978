//! Renders the real lesson page, so a formula the converter cannot handle fails
//! the build here rather than at publish time, and checks what comes out.

use std::collections::BTreeSet;
use std::path::Path;

/// The MathML Core elements; anything else would need a polyfill somewhere.
const CORE: &[&str] = &[
    "math",
    "mi",
    "mn",
    "mo",
    "mtext",
    "mspace",
    "ms",
    "mrow",
    "mfrac",
    "msqrt",
    "mroot",
    "mstyle",
    "merror",
    "mpadded",
    "mphantom",
    "msub",
    "msup",
    "msubsup",
    "munder",
    "mover",
    "munderover",
    "mmultiscripts",
    "mprescripts",
    "mtable",
    "mtr",
    "mtd",
    "semantics",
    "annotation",
    "annotation-xml",
];

fn page() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../web/index.html");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn lesson_page_renders_to_balanced_mathml_core() {
    let html = page();
    let out = texmath::render_math(&html).unwrap_or_else(|e| panic!("web/index.html {e}"));

    // Every element name inside <math>…</math> is MathML Core, and every opened
    // element is closed in order.
    let mut names = BTreeSet::new();
    let mut formulas = 0;
    let mut rest = out.as_str();
    while let Some(start) = rest.find("<math") {
        let end = rest[start..].find("</math>").expect("closed <math>") + start + 7;
        let formula = &rest[start..end];
        formulas += 1;
        let mut stack: Vec<String> = Vec::new();
        let mut tags = formula.split('<').skip(1);
        for tag in tags.by_ref() {
            let body = &tag[..tag.find('>').expect("tag ends")];
            let closing = body.starts_with('/');
            let name: String = body
                .trim_start_matches('/')
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '-')
                .collect();
            names.insert(name.clone());
            if closing {
                assert_eq!(stack.pop().as_deref(), Some(name.as_str()), "in {formula}");
            } else {
                stack.push(name);
            }
        }
        assert!(stack.is_empty(), "unclosed elements in {formula}");
        rest = &rest[end..];
    }
    assert!(formulas > 100, "only {formulas} formulas found");
    for name in &names {
        assert!(CORE.contains(&name.as_str()), "<{name}> is not MathML Core");
    }

    // No delimiter is left behind in the prose (listings are included later).
    let prose = out.replace("<!-- include:", "");
    for delim in [r"\(", r"\)", r"\[", r"\]"] {
        assert!(!prose.contains(delim), "{delim} left in the rendered page");
    }
}

#[test]
fn lesson_page_shows_the_code_check_output_exactly() {
    let expected = "<samp>Initial tip: (1.000000, 1.000000)
Tip velocity: (0.000000, 0.500000)
dt=0.2: exact=(0.995004, 1.099833), error=0.004999
dt=0.1: exact=(0.998750, 1.049979), error=0.001250
dt=0.0: exact=(1.000000, 1.000000), error=0.000000
Null initial velocity: (0.000000, 0.000000)
Null finite-step tip: (1.990008, 0.000000)</samp>";
    assert!(page().contains(expected));
}

#[test]
fn lesson_page_keeps_to_the_content_security_policy() {
    // style-src 'self' and script-src 'self': no inline styles or scripts.
    let html = page();
    assert!(!html.contains(" style="), "inline style attribute");
    assert!(!html.contains("<style"), "inline <style> element");
    for (i, _) in html.match_indices("<script") {
        let tag = &html[i..i + html[i..].find('>').unwrap()];
        assert!(tag.contains(" src="), "inline script: {tag}");
    }
    for handler in [
        "onclick=",
        "onload=",
        "oninput=",
        "onchange=",
        "onsubmit=",
        "onerror=",
    ] {
        assert!(!html.contains(handler), "inline event handler {handler}");
    }
}
