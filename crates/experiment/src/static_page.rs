//! The experiment as static HTML: the picture and readouts of one state,
//! rendered at build time and shown where the interactive widget cannot run
//! (JavaScript off, or the module failing to load).

use crate::plot::svg::{escape, render_legend, render_svg};
use crate::{Controls, PLOTS, view};

/// Static HTML for `controls`, wrapped in `.jacobian-arm-static`, with a note
/// that the interactive part could not start.
pub fn render_static(controls: &Controls) -> Result<String, kinematics::InputError> {
    let scene = view(controls)?;
    let mut out = String::from("<div class=\"jacobian-arm-static\">\n");
    out.push_str(
        "<p class=\"static-note\">The interactive experiment could not start here, so this is a \
         still picture of its default state. It needs JavaScript and WebAssembly; a current \
         browser with scripts allowed shows the live version.</p>\n",
    );
    out.push_str("<div class=\"static-plots\">\n");
    for (spec, plot) in PLOTS.iter().zip(&scene.plots) {
        out.push_str(&format!(
            "<figure class=\"plot-figure\">\n<figcaption>{}</figcaption>\n",
            escape(spec.title)
        ));
        out.push_str(&render_svg(spec, plot));
        out.push_str(&render_legend(spec));
        out.push_str(&format!(
            "<p class=\"static-description\">{}</p>\n",
            escape(&plot.description)
        ));
        out.push_str(&format!(
            "<table class=\"static-data\">\n<caption>{}: plotted values</caption>\n<tr>",
            escape(spec.title)
        ));
        for column in spec.table_columns {
            out.push_str(&format!("<th scope=\"col\">{}</th>", escape(column)));
        }
        out.push_str("</tr>\n");
        for row in &plot.table {
            out.push_str("<tr>");
            for (index, cell) in row.iter().enumerate() {
                let tag = if index == 0 { "th" } else { "td" };
                let scope = if index == 0 { " scope=\"row\"" } else { "" };
                out.push_str(&format!("<{tag}{scope}>{}</{tag}>", escape(cell)));
            }
            out.push_str("</tr>\n");
        }
        out.push_str("</table>\n</figure>\n");
    }
    out.push_str(
        "</div>\n<table class=\"static-jacobian\">\n<caption>Jacobian J (m/rad)</caption>\n",
    );
    out.push_str("<tr><td></td><th scope=\"col\">∂/∂q₁</th><th scope=\"col\">∂/∂q₂</th></tr>\n");
    for (label, row) in ["x", "y"].iter().zip(&scene.jacobian) {
        out.push_str(&format!(
            "<tr><th scope=\"row\">{label}</th><td>{}</td><td>{}</td></tr>\n",
            escape(&row[0]),
            escape(&row[1])
        ));
    }
    out.push_str("</table>\n<dl class=\"static-readouts\">\n");
    for readout in &scene.readouts {
        let unit = if readout.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", readout.unit)
        };
        out.push_str(&format!(
            "<div><dt>{}</dt><dd data-readout=\"{}\">{}{}</dd></div>\n",
            escape(readout.label),
            readout.key,
            escape(&readout.value),
            escape(&unit)
        ));
    }
    out.push_str(&format!(
        "</dl>\n<p class=\"static-status\">{}</p>\n</div>\n",
        escape(&scene.status)
    ));
    Ok(out)
}
