//! Builds the widget's elements once, from the view model's fixed parts:
//! the control specs, the presets, the plot specs and the readout keys.

use experiment::plot::{PLOTS, Swatch};
use experiment::{CONTROLS, Preset, READOUT_KEYS, Readout, Scene};
use wasm_bindgen::prelude::*;
use web_sys::{Document, Element, HtmlInputElement};

use wasm_bindgen::JsCast;

use crate::dom::{append_text, html, set_attrs, svg};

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
}

/// Which parts of the widget an embedder asked for.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Parts {
    pub(crate) controls: bool,
    pub(crate) presets: bool,
    pub(crate) readouts: bool,
    pub(crate) plots: Vec<&'static str>,
}

impl Default for Parts {
    fn default() -> Parts {
        Parts {
            controls: true,
            presets: true,
            readouts: true,
            plots: PLOTS.map(|spec| spec.key).to_vec(),
        }
    }
}

/// Builds the widget inside `container` for the first `scene`.
pub(crate) fn build(
    document: &Document,
    container: &Element,
    scene: &Scene,
    parts: &Parts,
) -> Result<Elements, JsValue> {
    let notice = html(document, "p", "notice")?;
    notice.set_attribute("role", "status")?;
    notice.set_attribute("hidden", "")?;
    container.append_child(&notice)?;

    let layout = html(document, "div", "layout")?;
    container.append_child(&layout)?;

    let panel = html(document, "div", "panel")?;
    layout.append_child(&panel)?;
    let (sliders, numbers) = build_controls(document, &panel, parts.controls)?;
    let (preset_buttons, reset_button) = build_presets(document, &panel, parts.presets)?;
    if !parts.controls && !parts.presets {
        panel.set_attribute("hidden", "")?;
    }

    let figures = html(document, "div", "plots")?;
    layout.append_child(&figures)?;
    let mut plots = Vec::new();
    for (spec, plot_scene) in PLOTS.iter().zip(&scene.plots) {
        let figure = html(document, "figure", "plot-figure")?;
        figure.set_attribute("data-plot", spec.key)?;
        if !parts.plots.contains(&spec.key) {
            figure.set_attribute("hidden", "")?;
        }
        let caption_id = format!("caption-{}", spec.key);
        let description_id = format!("description-{}", spec.key);
        let caption = append_text(document, &figure, "figcaption", "plot-title", spec.title)?;
        caption.set_attribute("id", &caption_id)?;
        let canvas = svg(document, "svg", &format!("plot plot-{}", spec.key))?;
        set_attrs(
            &canvas,
            &[
                ("viewBox", "0 0 320 320"),
                ("role", "img"),
                ("aria-labelledby", &caption_id),
                ("aria-describedby", &description_id),
            ],
        )?;
        let mut marks = Vec::with_capacity(plot_scene.marks.len());
        for mark in &plot_scene.marks {
            let element = svg(document, mark.tag.name(), mark.class)?;
            element.set_attribute("data-key", mark.key)?;
            canvas.append_child(&element)?;
            marks.push(element);
        }
        figure.append_child(&canvas)?;
        let legend = build_legend(document, spec.legend)?;
        figure.append_child(&legend)?;
        let description = append_text(document, &figure, "p", "visually-hidden", "")?;
        description.set_attribute("id", &description_id)?;
        figures.append_child(&figure)?;
        plots.push(PlotElements { description, marks });
    }

    let readout_panel = html(document, "div", "readouts")?;
    if !parts.readouts {
        readout_panel.set_attribute("hidden", "")?;
    }
    container.append_child(&readout_panel)?;
    let jacobian = build_jacobian_table(document, &readout_panel)?;
    let readouts = build_readout_list(document, &readout_panel, &scene.readouts)?;
    let status = append_text(document, container, "p", "status", "")?;
    if !parts.readouts {
        status.set_attribute("hidden", "")?;
    }
    let live = append_text(document, container, "div", "visually-hidden", "")?;
    live.set_attribute("aria-live", "polite")?;
    live.set_attribute("data-role", "announcement")?;

    Ok(Elements {
        notice,
        sliders,
        numbers,
        preset_buttons,
        reset_button,
        jacobian,
        readouts,
        status,
        live,
        plots,
    })
}

fn build_controls(
    document: &Document,
    panel: &Element,
    visible: bool,
) -> Result<(Vec<HtmlInputElement>, Vec<HtmlInputElement>), JsValue> {
    let fieldset = html(document, "fieldset", "controls")?;
    if !visible {
        fieldset.set_attribute("hidden", "")?;
    }
    append_text(
        document,
        &fieldset,
        "legend",
        "",
        "Joint angles, rates and step",
    )?;
    let mut sliders = Vec::new();
    let mut numbers = Vec::new();
    for spec in &CONTROLS {
        let row = html(document, "div", "control")?;
        let slider_id = format!("slider-{}", spec.key);
        let label = append_text(
            document,
            &row,
            "label",
            "",
            &format!("{} ({})", spec.label, spec.unit),
        )?;
        label.set_attribute("for", &slider_id)?;
        let inputs = html(document, "div", "control-inputs")?;
        let slider: HtmlInputElement = html(document, "input", "slider")?.unchecked_into();
        let min = kinematics::format::fixed(spec.min, spec.decimals);
        let max = kinematics::format::fixed(spec.max, spec.decimals);
        let step = kinematics::format::fixed(spec.step, spec.decimals);
        set_attrs(
            &slider,
            &[
                ("type", "range"),
                ("id", &slider_id),
                ("min", &min),
                ("max", &max),
                ("step", &step),
                ("data-control", spec.key),
            ],
        )?;
        let number: HtmlInputElement = html(document, "input", "number")?.unchecked_into();
        set_attrs(
            &number,
            &[
                ("type", "text"),
                ("inputmode", "decimal"),
                ("autocomplete", "off"),
                ("spellcheck", "false"),
                ("size", "6"),
                ("data-control", spec.key),
                (
                    "aria-label",
                    &format!("{}, exact value in {}", spec.label, spec.unit_spoken),
                ),
            ],
        )?;
        inputs.append_child(&slider)?;
        inputs.append_child(&number)?;
        let unit = append_text(document, &inputs, "span", "unit", spec.unit)?;
        unit.set_attribute("aria-hidden", "true")?;
        row.append_child(&inputs)?;
        fieldset.append_child(&row)?;
        sliders.push(slider);
        numbers.push(number);
    }
    panel.append_child(&fieldset)?;
    Ok((sliders, numbers))
}

fn build_presets(
    document: &Document,
    panel: &Element,
    visible: bool,
) -> Result<(Vec<(Preset, Element)>, Element), JsValue> {
    let group = html(document, "div", "presets")?;
    set_attrs(&group, &[("role", "group"), ("aria-label", "Presets")])?;
    if !visible {
        group.set_attribute("hidden", "")?;
    }
    let mut buttons = Vec::new();
    for preset in Preset::ALL {
        let button = append_text(document, &group, "button", "preset", preset.label())?;
        set_attrs(
            &button,
            &[
                ("type", "button"),
                ("data-preset", preset.key()),
                ("aria-pressed", "false"),
            ],
        )?;
        buttons.push((preset, button));
    }
    let reset = append_text(document, &group, "button", "preset reset", "Reset")?;
    set_attrs(&reset, &[("type", "button"), ("data-preset", "reset")])?;
    panel.append_child(&group)?;
    Ok((buttons, reset))
}

fn build_legend(
    document: &Document,
    entries: &[experiment::plot::LegendEntry],
) -> Result<Element, JsValue> {
    let list = html(document, "ul", "legend")?;
    for entry in entries {
        let item = html(document, "li", "")?;
        let swatch = svg(document, "svg", "swatch")?;
        set_attrs(
            &swatch,
            &[("viewBox", "0 0 24 12"), ("aria-hidden", "true")],
        )?;
        let (tag, attrs): (&str, &[(&str, &str)]) = match entry.swatch {
            Swatch::Dot => ("circle", &[("cx", "12"), ("cy", "6"), ("r", "4.5")]),
            Swatch::OpenSquare => (
                "rect",
                &[("x", "7"), ("y", "1"), ("width", "10"), ("height", "10")],
            ),
            Swatch::FilledSquare => (
                "rect",
                &[("x", "8"), ("y", "2"), ("width", "8"), ("height", "8")],
            ),
            Swatch::Line => (
                "line",
                &[("x1", "1"), ("y1", "6"), ("x2", "23"), ("y2", "6")],
            ),
        };
        let shape = svg(document, tag, entry.class)?;
        set_attrs(&shape, attrs)?;
        swatch.append_child(&shape)?;
        item.append_child(&swatch)?;
        append_text(document, &item, "span", "", entry.label)?;
        list.append_child(&item)?;
    }
    Ok(list)
}

fn build_jacobian_table(document: &Document, parent: &Element) -> Result<Vec<Element>, JsValue> {
    let table = html(document, "table", "jacobian")?;
    append_text(document, &table, "caption", "", "Jacobian J (m/rad)")?;
    let head = html(document, "thead", "")?;
    let head_row = html(document, "tr", "")?;
    append_text(document, &head_row, "td", "", "")?;
    for column in ["∂/∂q₁", "∂/∂q₂"] {
        append_text(document, &head_row, "th", "", column)?.set_attribute("scope", "col")?;
    }
    head.append_child(&head_row)?;
    table.append_child(&head)?;
    let body = html(document, "tbody", "")?;
    let mut cells = Vec::new();
    for (row_index, row_label) in ["x", "y"].into_iter().enumerate() {
        let row = html(document, "tr", "")?;
        append_text(document, &row, "th", "", row_label)?.set_attribute("scope", "row")?;
        for column_index in 0..2 {
            let cell = append_text(document, &row, "td", "", "")?;
            cell.set_attribute("data-cell", &format!("{row_index}{column_index}"))?;
            cells.push(cell);
        }
        body.append_child(&row)?;
    }
    table.append_child(&body)?;
    parent.append_child(&table)?;
    Ok(cells)
}

fn build_readout_list(
    document: &Document,
    parent: &Element,
    readouts: &[Readout],
) -> Result<Vec<Element>, JsValue> {
    let list = html(document, "dl", "values")?;
    let mut values = Vec::new();
    for (key, readout) in READOUT_KEYS.iter().zip(readouts) {
        let item = html(document, "div", "value-item")?;
        append_text(document, &item, "dt", "", readout.label)?;
        let definition = html(document, "dd", "")?;
        let value = append_text(document, &definition, "span", "value", "")?;
        value.set_attribute("data-readout", key)?;
        if !readout.unit.is_empty() {
            append_text(document, &definition, "span", "unit", readout.unit)?;
        }
        item.append_child(&definition)?;
        list.append_child(&item)?;
        values.push(value);
    }
    parent.append_child(&list)?;
    Ok(values)
}
