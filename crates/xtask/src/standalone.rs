//! Writes `dist/jacobian-arm-standalone.html`: the embed page as one file, with
//! the module, its glue, the bootstrap and the styles inlined, so it opens from
//! `file://` and survives being uploaded into an LMS's file area.
//!
//! The file states its own Content-Security-Policy, allowing exactly its one
//! inline script and one inline style by their SHA-256 hashes.

use std::path::Path;

use crate::util::{Error, OrFail, Result};

const BEGIN: &str = "// standalone: begin";
const END: &str = "// standalone: end";

/// Builds the standalone page from the files already in `dist/`.
/// `module_name` is the file stem of the module in `pkg/`, `template` the widget template's path
/// in `dist/`.
pub(crate) fn write(dist: &Path, module_name: &str, template: &str) -> Result<()> {
    let read = |relative: &str| {
        std::fs::read_to_string(dist.join(relative)).or_fail(
            || format!("reading dist/{relative} for the standalone page"),
            "run the whole build; the standalone page is made from its output",
        )
    };
    // The full module: the file may hold any element, interactions and all.
    let glue = inline_glue(&read(&format!("pkg/{module_name}.js"))?)?;
    let module = format!("pkg/{module_name}_bg.wasm");
    let wasm = std::fs::read(dist.join(&module))
        .or_fail(|| format!("reading dist/{module}"), "run the whole build")?;
    let widget_css = format!("{}\n{}", read("css/marks.css")?, read("css/widget.css")?);
    let template = read(template)?;
    let element = swap_loader(
        &read("js/jacobian-arm.js")?,
        &base64(&wasm),
        &widget_css,
        &template,
    )?;
    let script = format!("{glue}\nconst init = __wbg_init;\n{element}");
    let style = read("css/embed.css")?;

    // The rendered shadow roots link the widget's stylesheets, which a lone file cannot load:
    // they get the sheets inline instead, allowed by the policy's hash like the page's own.
    let page = read("embed.html")?;
    let shadow_links = "<link rel=\"stylesheet\" href=\"css/marks.css\"><link rel=\"stylesheet\" \
                        href=\"css/widget.css\">";
    if !page.contains(shadow_links) {
        return Err(Error::new(
            "dist/embed.html has no rendered shadow root linking the widget's stylesheets"
                .to_owned(),
            "keep a <jacobian-arm> element in web/embed.html; the build renders it",
        ));
    }
    let page = page.replace(shadow_links, &format!("<style>{widget_css}</style>"));
    let policy = format!(
        "default-src 'none'; script-src 'sha256-{}' 'wasm-unsafe-eval'; style-src 'sha256-{}' \
         'sha256-{}'; img-src data:; object-src 'none'; base-uri 'none'; form-action 'none'",
        base64(&sha256(script.as_bytes())),
        base64(&sha256(style.as_bytes())),
        base64(&sha256(widget_css.as_bytes())),
    );
    let head = format!(
        "<meta http-equiv=\"Content-Security-Policy\" content=\"{policy}\">\n  \
         <style>{style}</style>\n  <script type=\"module\">{script}</script>"
    );
    let mut out = String::with_capacity(page.len() + script.len() + style.len());
    let mut replaced_head = false;
    for line in page.lines() {
        let trimmed = line.trim();
        if trimmed.starts_with("<link rel=\"stylesheet\"") || trimmed.starts_with("<script ") {
            if !replaced_head {
                out.push_str("  ");
                out.push_str(&head);
                out.push('\n');
                replaced_head = true;
            }
            continue;
        }
        // A link to the lesson points at a page that is not in the file, and the preloaded
        // module and glue are inlined.
        if line.contains("href=\"index.html\"")
            || trimmed.starts_with("<link rel=\"preload\"")
            || trimmed.starts_with("<link rel=\"modulepreload\"")
        {
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    if !replaced_head {
        return Err(Error::new(
            "web/embed.html has no stylesheet or script tag to replace".to_owned(),
            "keep the <link rel=\"stylesheet\"> and <script type=\"module\"> tags in web/embed.html",
        ));
    }
    let destination = dist.join("jacobian-arm-standalone.html");
    std::fs::write(&destination, out).or_fail(
        || format!("writing {}", destination.display()),
        "check the permissions of dist/",
    )
}

/// The wasm-bindgen glue as plain declarations in the same module script.
fn inline_glue(glue: &str) -> Result<String> {
    let mut out = String::with_capacity(glue.len());
    for line in glue.lines() {
        if line.starts_with("export {") {
            continue;
        }
        let line = line
            .strip_prefix("export ")
            .filter(|rest| rest.starts_with("class ") || rest.starts_with("function "))
            .unwrap_or(line);
        if line.starts_with("export ") || line.starts_with("import ") {
            return Err(Error::new(
                format!(
                    "the wasm-bindgen glue has a line the standalone page cannot inline: {line}"
                ),
                "update crates/xtask/src/standalone.rs for the new glue format",
            ));
        }
        out.push_str(line);
        out.push('\n');
    }
    Ok(out)
}

/// The bootstrap with its loader block replaced by inlined bytes, styles and template.
fn swap_loader(element: &str, wasm_base64: &str, css: &str, template: &str) -> Result<String> {
    let (Some(begin), Some(end)) = (element.find(BEGIN), element.find(END)) else {
        return Err(Error::new(
            "web/js/jacobian-arm.js lost its standalone markers".to_owned(),
            format!("keep the `{BEGIN}` and `{END}` lines around the loader"),
        ));
    };
    let css_literal = js_string(css);
    let template_literal = js_string(template);
    // One shared instance of the full module here: the glue is inlined once, so it cannot be
    // loaded again for a second instance. A lone file has no lesson or embed page
    // beside it to link to, so it has no share controls unless `share-site` says where.
    let inlined = format!(
        "const siteUrl = undefined;\n\
         const standaloneGlue = {{ default: init, Widget, wireLessonPage }};\n\
         const compileModule = () =>\n  \
         WebAssembly.compile(Uint8Array.from(atob('{wasm_base64}'), (c) => c.charCodeAt(0)));\n\
         const loadGlue = async () => standaloneGlue;\n\
         const preloadedModule = () => 'full';\n\
         const widgetSheet = new CSSStyleSheet();\n\
         widgetSheet.replaceSync({css_literal});\n\
         async function shadowRootStyles(root) {{\n  root.adoptedStyleSheets = [widgetSheet];\n  return [];\n}}\n\
         const templateMarkup = async () => {template_literal};\n"
    );
    Ok(format!(
        "{}{inlined}{}",
        &element[..begin],
        &element[end + END.len()..]
    ))
}

/// `text` as a JavaScript string literal.
pub(crate) fn js_string(text: &str) -> String {
    let mut out = String::from("'");
    for ch in text.chars() {
        match ch {
            '\\' => out.push_str("\\\\"),
            '\'' => out.push_str("\\'"),
            '\n' => out.push_str("\\n"),
            '\r' => {}
            '<' => out.push_str("\\x3c"),
            _ => out.push(ch),
        }
    }
    out.push('\'');
    out
}

/// Standard base64 with padding.
pub(crate) fn base64(bytes: &[u8]) -> String {
    use base64::Engine;
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// SHA-256 of `data` (FIPS 180-4), for the policy's script and style hashes.
pub(crate) fn sha256(data: &[u8]) -> [u8; 32] {
    const K: [u32; 64] = [
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
        0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
        0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
        0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
        0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
        0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
        0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
        0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
        0xc67178f2,
    ];
    let mut state: [u32; 8] = [
        0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab,
        0x5be0cd19,
    ];
    let mut message = data.to_vec();
    message.push(0x80);
    while message.len() % 64 != 56 {
        message.push(0);
    }
    message.extend_from_slice(&((data.len() as u64) * 8).to_be_bytes());
    for block in message.chunks(64) {
        let mut w = [0u32; 64];
        for (index, word) in block.chunks(4).enumerate() {
            w[index] = u32::from_be_bytes([word[0], word[1], word[2], word[3]]);
        }
        for index in 16..64 {
            let s0 = w[index - 15].rotate_right(7)
                ^ w[index - 15].rotate_right(18)
                ^ (w[index - 15] >> 3);
            let s1 = w[index - 2].rotate_right(17)
                ^ w[index - 2].rotate_right(19)
                ^ (w[index - 2] >> 10);
            w[index] = w[index - 16]
                .wrapping_add(s0)
                .wrapping_add(w[index - 7])
                .wrapping_add(s1);
        }
        let [mut a, mut b, mut c, mut d, mut e, mut f, mut g, mut h] = state;
        for index in 0..64 {
            let s1 = e.rotate_right(6) ^ e.rotate_right(11) ^ e.rotate_right(25);
            let choice = (e & f) ^ (!e & g);
            let t1 = h
                .wrapping_add(s1)
                .wrapping_add(choice)
                .wrapping_add(K[index])
                .wrapping_add(w[index]);
            let s0 = a.rotate_right(2) ^ a.rotate_right(13) ^ a.rotate_right(22);
            let majority = (a & b) ^ (a & c) ^ (b & c);
            let t2 = s0.wrapping_add(majority);
            (h, g, f, e, d, c, b, a) = (g, f, e, d.wrapping_add(t1), c, b, a, t1.wrapping_add(t2));
        }
        for (word, add) in state.iter_mut().zip([a, b, c, d, e, f, g, h]) {
            *word = word.wrapping_add(add);
        }
    }
    let mut digest = [0u8; 32];
    for (bytes, word) in digest.chunks_mut(4).zip(state) {
        bytes.copy_from_slice(&word.to_be_bytes());
    }
    digest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_matches_known_digests() {
        assert_eq!(
            base64(&sha256(b"")),
            "47DEQpj8HBSa+/TImW+5JCeuQeRkm5NMpJWZG3hSuFU="
        );
        assert_eq!(
            base64(&sha256(b"abc")),
            "ungWv48Bz+pBQUDeXa4iI7ADYaOWF3qctBD/YfIAFa0="
        );
        let long = vec![b'a'; 1000];
        assert_eq!(
            base64(&sha256(&long)),
            "Qe3s5C1j6Nm/UVqbppMuHCDLyfWl0TRkWttdsblzfqM="
        );
    }

    #[test]
    fn base64_pads() {
        assert_eq!(base64(b"f"), "Zg==");
        assert_eq!(base64(b"fo"), "Zm8=");
        assert_eq!(base64(b"foo"), "Zm9v");
    }

    #[test]
    fn glue_exports_become_declarations() {
        let glue = "export class Widget {}\nexport function wire() {}\nexport { initSync, __wbg_init as default };\n";
        assert_eq!(
            inline_glue(glue).unwrap(),
            "class Widget {}\nfunction wire() {}\n"
        );
        assert!(inline_glue("export const x = 1;\n").is_err());
    }

    #[test]
    fn css_in_a_script_cannot_close_it() {
        assert_eq!(
            js_string("a'b\\</style></script>"),
            "'a\\'b\\\\\\x3c/style>\\x3c/script>'"
        );
    }
}
