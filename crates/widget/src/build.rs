//! Builds the widget's elements once, from the view model's fixed parts (the
//! control specs, the presets, the plot specs and the readout keys), then
//! collects handles to the elements that change.
//!
//! The structure is written as one markup string and parsed by the browser in
//! a single call: far less code in the module than one DOM call per element.
//! Only compile-time text goes into it (specs, labels, keys, all escaped);
//! values from attributes, URLs or typing are only ever set as text later.

use std::rc::Rc;

use experiment::plot::svg::{escape, swatch_markup};
use experiment::plot::{PLOTS, PlotScene};
use experiment::{CONTROLS, Overlays, Preset, READOUT_KEYS, Readout};
use kinematics::format::fixed;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{Element, HtmlInputElement};

/// Handles to every element that changes after the first render.
pub(crate) struct Elements {
    pub(crate) notice: Element,
    pub(crate) sliders: Vec<HtmlInputElement>,
    pub(crate) numbers: Vec<HtmlInputElement>,
    pub(crate) preset_buttons: Vec<(Preset, Element)>,
    pub(crate) reset_button: Element,
    pub(crate) jacobian: Vec<Element>,
    pub(crate) readouts: Vec<Element>,
    pub(crate) status: Element,
    pub(crate) live: Element,
    pub(crate) plots: Vec<PlotElements>,
}

/// One plot's elements: its description and its marks in scene order.
pub(crate) struct PlotElements {
    pub(crate) description: Element,
    pub(crate) marks: Vec<Element>,
    /// The data table's cells, row by row, in scene order.
    pub(crate) table_cells: Vec<Element>,
}

/// Which parts of the widget an embedder asked for.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Parts {
    pub(crate) controls: bool,
    pub(crate) presets: bool,
    pub(crate) readouts: bool,
    /// The share and embed controls (built by `share.rs`, not here).
    pub(crate) share: bool,
    pub(crate) plots: Vec<&'static str>,
    pub(crate) overlays: Overlays,
}

impl Default for Parts {
    fn default() -> Parts {
        Parts {
            controls: true,
            presets: true,
            readouts: true,
            share: true,
            plots: PLOTS.map(|spec| spec.key).to_vec(),
            overlays: Overlays::ALL,
        }
    }
}

/// Builds the widget inside `container`, shaped like the first scene's plots
/// and readouts, and returns handles to what changes.
pub(crate) fn build(
    container: &Element,
    plots: &[Rc<PlotScene>],
    readouts: &[Readout],
    parts: &Parts,
) -> Result<Elements, JsValue> {
    container.set_inner_html(&markup(plots, readouts, parts));
    let all = |selector: &str| -> Result<Vec<Element>, JsValue> {
        let list = container.query_selector_all(selector)?;
        Ok((0..list.length())
            .filter_map(|index| list.item(index)?.dyn_into::<Element>().ok())
            .collect())
    };
    let one = |selector: &str| -> Result<Element, JsValue> {
        container
            .query_selector(selector)?
            .ok_or_else(|| JsValue::from_str("the widget's markup is missing an element"))
    };
    let inputs = |selector: &str| -> Result<Vec<HtmlInputElement>, JsValue> {
        Ok(all(selector)?
            .into_iter()
            .map(JsCast::unchecked_into)
            .collect())
    };
    let mut preset_buttons = Vec::new();
    for preset in Preset::ALL {
        preset_buttons.push((
            preset,
            one(&format!("button[data-preset=\"{}\"]", preset.key()))?,
        ));
    }
    let mut plot_elements = Vec::new();
    for spec in &PLOTS {
        plot_elements.push(PlotElements {
            description: one(&format!("#description-{}", spec.key))?,
            marks: all(&format!("svg.plot-{} [data-key]", spec.key))?,
            table_cells: all(&format!(
                "table.plot-data-{} tbody [data-plot-cell]",
                spec.key
            ))?,
        });
    }
    Ok(Elements {
        notice: one(".notice")?,
        sliders: inputs("input.slider")?,
        numbers: inputs("input.number")?,
        preset_buttons,
        reset_button: one("button[data-preset=\"reset\"]")?,
        jacobian: all("table.jacobian td[data-cell]")?,
        readouts: all("span[data-readout]")?,
        status: one(".status")?,
        live: one("[data-role=\"announcement\"]")?,
        plots: plot_elements,
    })
}

/// The widget's static structure as markup.
fn markup(plots: &[Rc<PlotScene>], readouts: &[Readout], parts: &Parts) -> String {
    let hidden = |shown: bool| if shown { "" } else { " hidden" };
    let mut out = String::with_capacity(16 * 1024);
    out.push_str("<p class=\"notice\" role=\"status\" hidden></p><div class=\"layout\">");
    out.push_str(&format!(
        "<div class=\"panel\"{}>",
        hidden(parts.controls || parts.presets)
    ));
    out.push_str(&format!(
        "<fieldset class=\"controls\"{}><legend>Joint angles, rates and step</legend>",
        hidden(parts.controls)
    ));
    for spec in &CONTROLS {
        let key = spec.key;
        out.push_str(&format!(
            "<div class=\"control\"><label for=\"slider-{key}\">{label} ({unit})</label>\
             <div class=\"control-inputs\"><input class=\"slider\" type=\"range\" \
             id=\"slider-{key}\" name=\"{key}\" min=\"{min}\" max=\"{max}\" step=\"{step}\" data-control=\"{key}\">\
             <input class=\"number\" type=\"text\" inputmode=\"decimal\" autocomplete=\"off\" \
             spellcheck=\"false\" size=\"6\" data-control=\"{key}\" aria-label=\"{label}, exact \
             value in {spoken}\"><span class=\"unit\" aria-hidden=\"true\">{unit}</span></div></div>",
            label = escape(spec.label),
            unit = escape(spec.unit),
            spoken = escape(spec.unit_spoken),
            min = fixed(spec.min, spec.decimals),
            max = fixed(spec.max, spec.decimals),
            step = fixed(spec.step, spec.decimals),
        ));
    }
    out.push_str("</fieldset>");
    out.push_str(&format!(
        "<div class=\"presets\" role=\"group\" aria-label=\"Presets\"{}>",
        hidden(parts.presets)
    ));
    for preset in Preset::ALL {
        out.push_str(&format!(
            "<button type=\"button\" class=\"preset\" data-preset=\"{}\" aria-pressed=\"false\">{}</button>",
            preset.key(),
            escape(preset.label())
        ));
    }
    out.push_str(
        "<button type=\"button\" class=\"preset reset\" data-preset=\"reset\">Reset</button></div></div>",
    );

    out.push_str("<div class=\"plots\">");
    for (spec, plot) in PLOTS.iter().zip(plots) {
        let key = spec.key;
        out.push_str(&format!(
            "<figure class=\"plot-figure\" data-figure=\"{key}\"{}>\
             <figcaption class=\"plot-title\" id=\"caption-{key}\">{}</figcaption>\
             <svg class=\"plot plot-{key}\" data-plot=\"{key}\" viewBox=\"0 0 320 320\" role=\"img\" \
             aria-labelledby=\"caption-{key}\" aria-describedby=\"description-{key}\">",
            hidden(parts.plots.contains(&key)),
            escape(spec.title)
        ));
        for mark in plot.all_marks() {
            let tag = mark.tag.name();
            out.push_str(&format!(
                "<{tag} class=\"{}\" data-key=\"{}\"></{tag}>",
                mark.class, mark.key
            ));
        }
        out.push_str("</svg><ul class=\"legend\">");
        for entry in spec.legend {
            // An overlay switched off takes its legend entry with it.
            let shown = entry
                .overlay
                .is_none_or(|overlay| parts.overlays.contains(overlay));
            out.push_str(&format!(
                "<li{}><svg class=\"swatch\" viewBox=\"0 0 24 12\" aria-hidden=\"true\">{}</svg><span>{}</span></li>",
                hidden(shown),
                swatch_markup(entry.swatch, entry.class),
                escape(entry.label)
            ));
        }
        // The same values as a table, for readers who would rather read than look.
        out.push_str(&format!(
            "</ul><details class=\"plot-data\"><summary>Values as a table</summary>\
             <table class=\"plot-data-{key}\"><caption>{}: plotted values</caption><thead><tr>",
            escape(spec.title)
        ));
        for column in spec.table_columns {
            out.push_str(&format!("<th scope=\"col\">{}</th>", escape(column)));
        }
        out.push_str("</tr></thead><tbody>");
        for row in &plot.table {
            out.push_str("<tr>");
            for index in 0..row.len() {
                let tag = if index == 0 { "th scope=\"row\"" } else { "td" };
                let close = if index == 0 { "th" } else { "td" };
                out.push_str(&format!("<{tag} data-plot-cell></{close}>"));
            }
            out.push_str("</tr>");
        }
        out.push_str(&format!(
            "</tbody></table></details><p class=\"visually-hidden\" id=\"description-{key}\"></p></figure>"
        ));
    }
    out.push_str("</div></div>");

    out.push_str(&format!(
        "<div class=\"readouts\"{}><table class=\"jacobian\"><caption>Jacobian J (m/rad)</caption>\
         <thead><tr><td></td><th scope=\"col\">∂/∂q₁</th><th scope=\"col\">∂/∂q₂</th></tr></thead><tbody>",
        hidden(parts.readouts)
    ));
    for (row, label) in ["x", "y"].iter().enumerate() {
        let r = row + 1;
        out.push_str(&format!(
            "<tr><th scope=\"row\">{label}</th><td data-cell=\"{row}0\" data-readout=\"j{r}1\"></td><td data-cell=\"{row}1\" data-readout=\"j{r}2\"></td></tr>"
        ));
    }
    out.push_str("</tbody></table><dl class=\"values\">");
    for (key, readout) in READOUT_KEYS.iter().zip(readouts) {
        out.push_str(&format!(
            "<div class=\"value-item\"><dt>{}</dt><dd><span class=\"value\" data-readout=\"{key}\"></span>",
            escape(readout.label)
        ));
        if !readout.unit.is_empty() {
            out.push_str(&format!(
                "<span class=\"unit\">{}</span>",
                escape(readout.unit)
            ));
        }
        out.push_str("</dd></div>");
    }
    out.push_str(&format!(
        "</dl></div><p class=\"status\" data-readout=\"status\"{}></p>\
         <div class=\"visually-hidden\" aria-live=\"polite\" data-role=\"announcement\"></div>",
        hidden(parts.readouts)
    ));
    out
}
