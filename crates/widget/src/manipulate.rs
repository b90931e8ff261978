//! The interactions in the browser: buttons laid over the plots that a reader
//! drags with a mouse, a pen or a finger, or moves with the arrow keys, and a
//! panel per interaction with its settings, buttons, readouts and note.
//!
//! Every update goes through `experiment::manipulation`: a pointer position is
//! turned into SVG user units by the plot's screen matrix and into data units
//! by the plot's [`Frame`], both in Rust, and the pure update functions return
//! the next state. The frame is taken when a drag starts and kept until it
//! ends, so a plot that rescales under the pointer does not run away with it.

use std::cell::RefCell;
use std::rc::Rc;

use experiment::manipulation::{
    self, NUDGE, drag_elbow, drag_request, drag_target, drag_tip, mirror_elbow, nudge_elbow,
    nudge_tip, step_down_gradient,
};
use experiment::plot::Swatch;
use experiment::plot::axes::Frame;
use experiment::plot::svg::{escape, swatch_markup};
use experiment::{
    HANDLES, HandleView, Interaction, Interactions, MANIPULATION_READOUTS, Manipulation,
    ManipulationScene, Notice, SETTINGS, SettingId, analyse_with, query_pairs,
};
use kinematics::DVec2;
use kinematics::format::fixed;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{Element, HtmlElement, HtmlInputElement, KeyboardEvent, PointerEvent};

use crate::dom::Listener;
use crate::{Inner, schedule_frame};

/// The keys of the state the interactions add, read from attributes, URLs
/// and `setState` like the controls' keys.
pub(crate) const STATE_KEYS: [&str; 7] = ["l1", "l2", "damping", "tx", "ty", "vx", "vy"];

/// The panels' titles, in [`Interaction::ALL`] order.
const TITLES: [&str; 4] = [
    "Drag the arm",
    "Ask for a tip velocity",
    "Loss target and gradient",
    "Link lengths",
];

/// The interactions' elements and the drag in progress.
pub(crate) struct Hands {
    /// The state to return to on Reset.
    initial: Manipulation,
    readouts: Vec<Option<Element>>,
    /// The unit beside each readout's value.
    units: Vec<Option<Element>>,
    notes: Vec<Option<Element>>,
    request_panel: Option<Element>,
    handles: Vec<Option<HtmlElement>>,
    settings: Vec<(SettingId, HtmlInputElement, HtmlInputElement)>,
    drag: Option<Drag>,
    written: Vec<String>,
    written_settings: Vec<String>,
    written_handles: Vec<Option<HandleView>>,
    written_scaled: Option<bool>,
    /// Set when an edit was committed: the next render writes the value used
    /// into its field even though the field still has focus.
    committed: bool,
}

/// A drag from pointer down to pointer up.
struct Drag {
    handle: usize,
    pointer: i32,
    /// The plot's picture, whose screen matrix maps the pointer.
    svg: Element,
    /// The plot's frame when the drag began.
    frame: Frame,
    /// The handle's centre less the pointer, in data units, so grabbing a
    /// handle off-centre does not make it jump.
    offset: DVec2,
}

/// The interactions this host asks for with `interactions="…"`, and their
/// starting state from the attributes and `query` (attributes first, then the
/// URL, as for the controls).
pub(crate) fn initial_state(host: &HtmlElement, query: &str) -> (Manipulation, Vec<Notice>) {
    let interactions = host
        .get_attribute("interactions")
        .map_or(Interactions::NONE, |list| Interactions::from_list(&list));
    let pairs: Vec<(String, String)> = query_pairs(query).collect();
    Manipulation::from_pairs(
        interactions,
        pairs
            .iter()
            .map(|(key, value)| (key.as_str(), value.as_str())),
    )
}

/// Builds the panels after the status line and the handles over the plots,
/// and wires them to `inner`. Does nothing when no interaction is on.
pub(crate) fn attach(inner: &Rc<RefCell<Inner>>, container: &Element) -> Result<(), JsValue> {
    let (interactions, initial) = {
        let state = inner.borrow();
        let manipulation = state.view_options.manipulation;
        (manipulation.interactions, manipulation)
    };
    if Interaction::ALL
        .iter()
        .all(|&interaction| !interactions.contains(interaction))
    {
        return Ok(());
    }
    let Some(status) = container.query_selector(".status")? else {
        return Ok(());
    };
    status.insert_adjacent_html("afterend", &panels_markup(interactions))?;
    let handles = lay_handles(container, interactions)?;
    let find = |selector: String| container.query_selector(&selector).ok().flatten();
    let readouts: Vec<Option<Element>> = MANIPULATION_READOUTS
        .iter()
        .map(|(key, _)| find(format!(".interactions [data-readout=\"{key}\"]")))
        .collect();
    let units = MANIPULATION_READOUTS
        .iter()
        .map(|(key, _)| find(format!(".interactions [data-unit=\"{key}\"]")))
        .collect();
    let notes = Interaction::ALL
        .iter()
        .map(|interaction| find(format!("[data-note=\"{}\"]", interaction.key())))
        .collect();
    let mut settings = Vec::new();
    for spec in &SETTINGS {
        let slider = find(format!("input.slider[data-setting=\"{}\"]", spec.key));
        let number = find(format!("input.number[data-setting=\"{}\"]", spec.key));
        if let (Some(slider), Some(number)) = (slider, number) {
            settings.push((spec.id, slider.unchecked_into(), number.unchecked_into()));
        }
    }
    let hands = Hands {
        initial,
        readouts,
        units,
        notes,
        request_panel: find("[data-interaction=\"request-velocity\"]".to_owned()),
        handles,
        settings,
        drag: None,
        written: Vec::new(),
        written_settings: Vec::new(),
        written_handles: Vec::new(),
        written_scaled: None,
        committed: false,
    };

    let mut listeners = Vec::new();
    for (index, handle) in hands.handles.iter().enumerate() {
        if let Some(handle) = handle {
            listeners.extend(handle_listeners(inner, index, handle)?);
        }
    }
    for (id, slider, number) in &hands.settings {
        listeners.extend(setting_listeners(inner, *id, slider, number)?);
    }
    for (action, run) in [
        ("mirror-elbow", mirror as fn(&Rc<RefCell<Inner>>)),
        ("clear-request", clear_request),
        ("descend", descend),
    ] {
        if let Some(button) = find(format!("button[data-action=\"{action}\"]")) {
            let weak = Rc::downgrade(inner);
            listeners.push(Listener::new(&button, "click", move |_| {
                if let Some(inner) = weak.upgrade() {
                    run(&inner);
                }
            })?);
        }
    }
    // Presets and Reset set the controls (lib.rs); here they also end a
    // request and, for Reset, bring back the starting lengths and target.
    if let Ok(buttons) = container.query_selector_all("button[data-preset]") {
        for index in 0..buttons.length() {
            let Some(button) = buttons
                .item(index)
                .and_then(|node| node.dyn_into::<Element>().ok())
            else {
                continue;
            };
            let reset = button.get_attribute("data-preset").as_deref() == Some("reset");
            let weak = Rc::downgrade(inner);
            listeners.push(Listener::new(&button, "click", move |_| {
                let Some(inner) = weak.upgrade() else { return };
                {
                    let mut state = inner.borrow_mut();
                    let next = match (&state.hands, reset) {
                        (Some(hands), true) => hands.initial,
                        _ => state.view_options.manipulation.without_request(),
                    };
                    state.view_options.manipulation = next;
                }
                schedule_frame(&inner);
            })?);
        }
    }
    let mut state = inner.borrow_mut();
    state.listeners.extend(listeners);
    state.hands = Some(hands);
    Ok(())
}

/// The markup of every panel that is on. Fixed text only.
fn panels_markup(interactions: Interactions) -> String {
    let mut out = String::from("<div class=\"interactions\">");
    for (index, interaction) in Interaction::ALL.into_iter().enumerate() {
        if !interactions.contains(interaction) {
            continue;
        }
        let key = interaction.key();
        out.push_str(&format!(
            "<fieldset class=\"interaction\" data-interaction=\"{key}\"><legend>{}</legend>\
             <p class=\"interaction-note\" data-note=\"{key}\"></p>",
            escape(TITLES[index])
        ));
        for spec in SETTINGS
            .iter()
            .filter(|spec| spec.interaction == interaction)
        {
            out.push_str(&format!(
                "<div class=\"control\"><label for=\"setting-{key}\">{label} ({unit})</label>\
                 <div class=\"control-inputs\"><input class=\"slider\" type=\"range\" \
                 id=\"setting-{key}\" min=\"{min}\" max=\"{max}\" step=\"{step}\" \
                 data-setting=\"{key}\"><input class=\"number\" type=\"text\" \
                 inputmode=\"decimal\" autocomplete=\"off\" spellcheck=\"false\" size=\"6\" \
                 data-setting=\"{key}\" data-control=\"{key}\" \
                 aria-label=\"{label}, exact value in {spoken}\">\
                 <span class=\"unit\" aria-hidden=\"true\">{unit}</span></div></div>",
                key = spec.key,
                label = escape(spec.label),
                unit = escape(spec.unit),
                spoken = escape(spec.unit_spoken),
                min = fixed(spec.min, spec.decimals),
                max = fixed(spec.max, spec.decimals),
                step = fixed(spec.step, spec.decimals),
            ));
        }
        let buttons: &[(&str, &str)] = match interaction {
            Interaction::DragArm => &[("mirror-elbow", "Mirror the elbow")],
            Interaction::RequestVelocity => &[("clear-request", "Clear the request")],
            Interaction::Gradient => &[("descend", "Step down the gradient")],
            Interaction::LinkLengths => &[],
        };
        if !buttons.is_empty() {
            out.push_str("<div class=\"interaction-actions\">");
            for (action, label) in buttons {
                out.push_str(&format!(
                    "<button type=\"button\" class=\"preset action\" data-action=\"{action}\">{label}</button>"
                ));
            }
            out.push_str("</div>");
        }
        let legend: &[(Swatch, &str, &str)] = match interaction {
            Interaction::RequestVelocity => &[
                (Swatch::Line, "mark-request", "Requested velocity (dashed)"),
                (
                    Swatch::Line,
                    "mark-shortfall",
                    "What the rates cannot deliver",
                ),
            ],
            Interaction::Gradient => &[
                (Swatch::Dot, "mark-target", "Target"),
                (Swatch::Line, "mark-gradient", "∇ₚℓ at the tip"),
            ],
            _ => &[],
        };
        if !legend.is_empty() {
            out.push_str("<ul class=\"legend\">");
            for (swatch, class, label) in legend {
                out.push_str(&format!(
                    "<li><svg class=\"swatch\" viewBox=\"0 0 24 12\" aria-hidden=\"true\">{}</svg><span>{}</span></li>",
                    swatch_markup(*swatch, class),
                    escape(label)
                ));
            }
            out.push_str("</ul>");
        }
        out.push_str("<dl class=\"values\">");
        for (readout, _) in MANIPULATION_READOUTS
            .iter()
            .filter(|(_, owner)| *owner == interaction)
        {
            out.push_str(&format!(
                "<div class=\"value-item\"><dt data-label=\"{readout}\"></dt><dd>\
                 <span class=\"value\" data-readout=\"{readout}\"></span>\
                 <span class=\"unit\" data-unit=\"{readout}\"></span></dd></div>"
            ));
        }
        out.push_str("</dl></fieldset>");
    }
    out.push_str(
        "<p class=\"visually-hidden\" id=\"handle-help\">Drag it, or press the arrow keys to \
         move it; with Shift the tip moves in 1 cm steps.</p>\
         <p class=\"visually-hidden\" id=\"elbow-help\">Drag it, or press the arrow keys to \
         turn the shoulder by 1 degree.</p></div>",
    );
    out
}

/// Wraps each plot picture that has handles in a stage and lays a button per
/// handle over it, hidden until its interaction is on.
fn lay_handles(
    container: &Element,
    interactions: Interactions,
) -> Result<Vec<Option<HtmlElement>>, JsValue> {
    let document = crate::dom::document()?;
    let mut handles = Vec::new();
    for (key, plot, interaction) in HANDLES {
        if !interactions.contains(interaction) {
            handles.push(None);
            continue;
        }
        let Some(svg) = container.query_selector(&format!("svg.plot-{plot}"))? else {
            handles.push(None);
            continue;
        };
        let stage = match svg.parent_element() {
            Some(parent) if parent.class_list().contains("plot-stage") => parent,
            Some(parent) => {
                let stage = crate::dom::html(&document, "div", "plot-stage")?;
                parent.insert_before(&stage, Some(&svg))?;
                stage.append_child(&svg)?;
                stage
            }
            None => {
                handles.push(None);
                continue;
            }
        };
        let button: HtmlElement = crate::dom::html(&document, "button", "handle")?.unchecked_into();
        button.set_attribute("type", "button")?;
        button.set_attribute("data-handle", key)?;
        button.set_attribute("aria-roledescription", "draggable point")?;
        let help = if key == "elbow" {
            "elbow-help"
        } else {
            "handle-help"
        };
        button.set_attribute("aria-describedby", help)?;
        stage.append_child(&button)?;
        handles.push(Some(button));
    }
    Ok(handles)
}

/// Pointer and key listeners for one handle.
fn handle_listeners(
    inner: &Rc<RefCell<Inner>>,
    index: usize,
    handle: &HtmlElement,
) -> Result<Vec<Listener>, JsValue> {
    let mut listeners = Vec::new();
    let weak = Rc::downgrade(inner);
    let button = handle.clone();
    listeners.push(Listener::new(handle, "pointerdown", move |event| {
        let Some(inner) = weak.upgrade() else { return };
        let Some(event) = event.dyn_ref::<PointerEvent>() else {
            return;
        };
        if event.button() != 0 {
            return;
        }
        // Keeps the browser from starting a text selection or a scroll, and
        // focuses the handle so the arrow keys carry on from here.
        event.prevent_default();
        let _ = button.focus();
        let _ = button.set_pointer_capture(event.pointer_id());
        start_drag(&inner, index, event);
    })?);
    let weak = Rc::downgrade(inner);
    listeners.push(Listener::new(handle, "pointermove", move |event| {
        let Some(inner) = weak.upgrade() else { return };
        if let Some(event) = event.dyn_ref::<PointerEvent>() {
            move_drag(&inner, event);
        }
    })?);
    for name in ["pointerup", "pointercancel", "lostpointercapture"] {
        let weak = Rc::downgrade(inner);
        listeners.push(Listener::new(handle, name, move |event| {
            let Some(inner) = weak.upgrade() else { return };
            let pointer = event
                .dyn_ref::<PointerEvent>()
                .map(PointerEvent::pointer_id);
            let mut state = inner.borrow_mut();
            if let Some(hands) = state.hands.as_mut() {
                if hands.drag.as_ref().map(|drag| drag.pointer) == pointer {
                    hands.drag = None;
                }
            }
        })?);
    }
    let weak = Rc::downgrade(inner);
    listeners.push(Listener::new(handle, "keydown", move |event| {
        let Some(inner) = weak.upgrade() else { return };
        let Some(event) = event.dyn_ref::<KeyboardEvent>() else {
            return;
        };
        let direction = match event.key().as_str() {
            "ArrowRight" => DVec2::X,
            "ArrowLeft" => -DVec2::X,
            "ArrowUp" => DVec2::Y,
            "ArrowDown" => -DVec2::Y,
            _ => return,
        };
        event.prevent_default();
        nudge(&inner, index, direction, event.shift_key());
    })?);
    Ok(listeners)
}

/// The pointer's position in the picture's user units (0 … 320), from the
/// picture's current screen matrix.
fn pointer_in_picture(svg: &Element, event: &PointerEvent) -> Option<DVec2> {
    let graphics: &web_sys::SvgGraphicsElement = svg.dyn_ref()?;
    let matrix = graphics.get_screen_ctm()?;
    let (a, b, c, d, e, f) = (
        f64::from(matrix.a()),
        f64::from(matrix.b()),
        f64::from(matrix.c()),
        f64::from(matrix.d()),
        f64::from(matrix.e()),
        f64::from(matrix.f()),
    );
    let determinant = a * d - b * c;
    if determinant == 0.0 || !determinant.is_finite() {
        return None;
    }
    // Screen = M · user + (e, f), so user = M⁻¹ · (screen − (e, f)). The
    // coordinates are read as the fractional numbers pointer events carry;
    // `client_x()` would round them to whole pixels, about 2 cm on the plot.
    let coordinate = |name: &str, whole: i32| {
        js_sys::Reflect::get(event, &JsValue::from_str(name))
            .ok()
            .and_then(|value| value.as_f64())
            .unwrap_or(f64::from(whole))
    };
    let x = coordinate("clientX", event.client_x()) - e;
    let y = coordinate("clientY", event.client_y()) - f;
    let user = DVec2::new(d * x - c * y, -b * x + a * y) / determinant;
    user.is_finite().then_some(user)
}

fn start_drag(inner: &Rc<RefCell<Inner>>, index: usize, event: &PointerEvent) {
    let mut state = inner.borrow_mut();
    let Ok(analysis) = analyse_with(&state.controls, &state.view_options) else {
        return;
    };
    let (key, plot, _) = HANDLES[index];
    let frame = if plot == "velocity" {
        experiment::plot::velocity::frame(&analysis)
    } else {
        experiment::plot::arm::frame(&analysis)
    };
    let manipulation = &analysis.manipulation;
    let centre = match key {
        "target" => manipulation.state.target(),
        "elbow" => analysis.elbow,
        "tip" => analysis.tip,
        _ => manipulation
            .request
            .map_or(analysis.velocity, |(asked, _)| asked),
    };
    let Some(hands) = state.hands.as_mut() else {
        return;
    };
    let Some(svg) = hands.handles[index]
        .as_ref()
        .and_then(|button| button.parent_element())
        .and_then(|stage| stage.query_selector("svg").ok().flatten())
    else {
        return;
    };
    let Some(pointer) = pointer_in_picture(&svg, event) else {
        return;
    };
    let grabbed = frame.to_data(pointer);
    // Within the handle's reach the grab keeps its offset; a press farther off
    // (a fast flick) jumps to the pointer.
    let offset = if (centre - grabbed).length() * frame.scale() <= 20.0 {
        centre - grabbed
    } else {
        DVec2::ZERO
    };
    hands.drag = Some(Drag {
        handle: index,
        pointer: event.pointer_id(),
        svg,
        frame,
        offset,
    });
}

fn move_drag(inner: &Rc<RefCell<Inner>>, event: &PointerEvent) {
    let point = {
        let state = inner.borrow();
        let Some(drag) = state
            .hands
            .as_ref()
            .and_then(|hands| hands.drag.as_ref())
            .filter(|drag| drag.pointer == event.pointer_id())
        else {
            return;
        };
        let Some(pointer) = pointer_in_picture(&drag.svg, event) else {
            return;
        };
        (drag.handle, drag.frame.to_data(pointer) + drag.offset)
    };
    move_handle(inner, point.0, point.1);
}

/// Puts handle `index` at `point` (data units) and renders.
fn move_handle(inner: &Rc<RefCell<Inner>>, index: usize, point: DVec2) {
    {
        let mut state = inner.borrow_mut();
        let controls = state.controls;
        let manipulation = state.view_options.manipulation;
        match HANDLES[index].0 {
            "target" => state.view_options.manipulation = drag_target(&manipulation, point),
            "elbow" => state.controls = drag_elbow(&controls, point),
            "tip" => {
                if let Ok(moved) = drag_tip(&controls, &manipulation, point) {
                    state.controls = moved.controls;
                    state.view_options.manipulation = moved.manipulation;
                }
            }
            _ => state.view_options.manipulation = drag_request(&manipulation, point),
        }
        state.user_change = true;
        state.sync_inputs();
    }
    schedule_frame(inner);
}

/// An arrow key on handle `index`.
fn nudge(inner: &Rc<RefCell<Inner>>, index: usize, direction: DVec2, fine: bool) {
    let key = HANDLES[index].0;
    {
        let mut state = inner.borrow_mut();
        let controls = state.controls;
        let manipulation = state.view_options.manipulation;
        match key {
            "tip" => {
                let step = if fine { 0.2 } else { 1.0 };
                if let Ok(moved) = nudge_tip(&controls, &manipulation, direction * step) {
                    state.controls = moved.controls;
                    state.view_options.manipulation = moved.manipulation;
                }
            }
            // Right and up turn the shoulder counter-clockwise, as on its slider.
            "elbow" => state.controls = nudge_elbow(&controls, direction.x + direction.y),
            "target" => {
                let to = manipulation.target() + direction * NUDGE;
                state.view_options.manipulation = drag_target(&manipulation, to);
            }
            _ => {
                let Ok(analysis) = analyse_with(&controls, &state.view_options) else {
                    return;
                };
                let from = manipulation.request().unwrap_or(analysis.velocity);
                state.view_options.manipulation =
                    drag_request(&manipulation, from + direction * NUDGE);
            }
        }
        state.user_change = true;
        state.sync_inputs();
    }
    schedule_frame(inner);
}

fn mirror(inner: &Rc<RefCell<Inner>>) {
    {
        let mut state = inner.borrow_mut();
        let Ok(moved) = mirror_elbow(&state.controls, &state.view_options.manipulation) else {
            return;
        };
        state.controls = moved.controls;
        state.view_options.manipulation = moved.manipulation;
        state.user_change = true;
        state.sync_inputs();
    }
    schedule_frame(inner);
}

fn clear_request(inner: &Rc<RefCell<Inner>>) {
    {
        let mut state = inner.borrow_mut();
        state.view_options.manipulation = state.view_options.manipulation.without_request();
        state.user_change = true;
    }
    schedule_frame(inner);
}

fn descend(inner: &Rc<RefCell<Inner>>) {
    {
        let mut state = inner.borrow_mut();
        let Ok(controls) = step_down_gradient(&state.controls, &state.view_options.manipulation)
        else {
            return;
        };
        state.controls = controls;
        state.user_change = true;
        state.sync_inputs();
    }
    schedule_frame(inner);
}

/// The slider and number field of one setting, with the controls' behaviour:
/// the slider sets at once, typing sets complete numbers, and leaving the
/// field clamps and explains.
fn setting_listeners(
    inner: &Rc<RefCell<Inner>>,
    id: SettingId,
    slider: &HtmlInputElement,
    number: &HtmlInputElement,
) -> Result<Vec<Listener>, JsValue> {
    let mut listeners = Vec::new();
    let weak = Rc::downgrade(inner);
    let source = slider.clone();
    listeners.push(Listener::new(slider, "input", move |_| {
        let Some(inner) = weak.upgrade() else { return };
        set_setting(
            &inner,
            |state| state.with(id, source.value_as_number()),
            false,
        );
    })?);
    let weak = Rc::downgrade(inner);
    let source = number.clone();
    listeners.push(Listener::new(number, "input", move |_| {
        let Some(inner) = weak.upgrade() else { return };
        let text = source.value();
        let complete = experiment::parse_number(&text).is_ok();
        if complete {
            set_setting(&inner, |state| state.with_text(id, &text), false);
        }
    })?);
    let weak = Rc::downgrade(inner);
    let source = number.clone();
    listeners.push(Listener::new(number, "change", move |_| {
        let Some(inner) = weak.upgrade() else { return };
        let text = source.value();
        set_setting(&inner, |state| state.with_text(id, &text), true);
    })?);
    Ok(listeners)
}

fn set_setting(
    inner: &Rc<RefCell<Inner>>,
    update: impl FnOnce(Manipulation) -> (Manipulation, Option<Notice>),
    committed: bool,
) {
    {
        let mut state = inner.borrow_mut();
        let (next, notice) = update(state.view_options.manipulation);
        state.view_options.manipulation = next;
        state.user_change = true;
        if committed {
            // A committed edit shows the value used, clamped or kept.
            if let Some(hands) = state.hands.as_mut() {
                hands.written_settings.clear();
                hands.committed = true;
            }
            state.show_notices(notice.as_slice());
        }
    }
    schedule_frame(inner);
}

/// Brings the rates in line with a requested velocity before a render, and
/// moves the rate sliders when they changed.
pub(crate) fn settle(state: &mut Inner) {
    let (controls, manipulation) =
        manipulation::settle(&state.controls, &state.view_options.manipulation);
    state.view_options.manipulation = manipulation;
    if controls != state.controls {
        state.controls = controls;
        state.sync_inputs();
    }
}

impl Hands {
    /// Writes the interactions' part of a scene, skipping unchanged values.
    pub(crate) fn apply(&mut self, scene: &ManipulationScene, manipulation: &Manipulation) {
        // Values, their units ("none yet" has none) and the notes, each written
        // only when it changed.
        let mut texts: Vec<(&Element, &str)> = Vec::new();
        for ((readout, value), unit) in scene.readouts.iter().zip(&self.readouts).zip(&self.units) {
            if let (Some(value), Some(unit)) = (value, unit) {
                texts.push((value, &readout.value));
                texts.push((unit, readout.unit));
            }
        }
        for (note, element) in scene.notes.iter().zip(&self.notes) {
            if let Some(element) = element {
                texts.push((element, note));
            }
        }
        if self.written.len() != texts.len() {
            self.written = vec![String::from("\u{0}"); texts.len()];
            // Labels never change: written with the first values.
            for (readout, element) in scene.readouts.iter().zip(&self.readouts) {
                let label = element
                    .as_ref()
                    .and_then(|element| element.closest(".value-item").ok().flatten())
                    .and_then(|item| item.query_selector("dt").ok().flatten());
                if let Some(label) = label {
                    label.set_text_content(Some(readout.label));
                }
            }
        }
        for ((element, text), written) in texts.into_iter().zip(self.written.iter_mut()) {
            if written != text {
                element.set_text_content(Some(text));
                written.clear();
                written.push_str(text);
            }
        }
        if let Some(panel) = &self.request_panel {
            if self.written_scaled != Some(scene.rates_scaled) {
                let _ = if scene.rates_scaled {
                    panel.set_attribute("data-scaled", "")
                } else {
                    panel.remove_attribute("data-scaled")
                };
                self.written_scaled = Some(scene.rates_scaled);
            }
        }
        if self.written_handles.len() != scene.handles.len() {
            self.written_handles = vec![None; scene.handles.len()];
        }
        for ((view, handle), written) in scene
            .handles
            .iter()
            .zip(&self.handles)
            .zip(self.written_handles.iter_mut())
        {
            let Some(handle) = handle else { continue };
            if written.as_ref() == Some(view) {
                continue;
            }
            let last = written.take();
            let changed = |pick: fn(&HandleView) -> &str| {
                last.as_ref().is_none_or(|last| pick(last) != pick(view))
            };
            // Set through the style object, which the page's policy allows;
            // a `style` attribute would be refused.
            let style = handle.style();
            if changed(|view| &view.left) {
                let _ = style.set_property("left", &view.left);
            }
            if changed(|view| &view.top) {
                let _ = style.set_property("top", &view.top);
            }
            if changed(|view| &view.label) {
                let _ = handle.set_attribute("aria-label", &view.label);
            }
            if last.as_ref().is_none_or(|last| last.shown != view.shown) {
                handle.set_hidden(!view.shown);
            }
            *written = Some(view.clone());
        }
        self.write_settings(manipulation);
    }

    /// Moves each setting's slider and number field to its value, when it changed.
    fn write_settings(&mut self, manipulation: &Manipulation) {
        if self.written_settings.len() != self.settings.len() {
            self.written_settings = vec![String::new(); self.settings.len()];
        }
        for ((id, slider, number), written) in
            self.settings.iter().zip(self.written_settings.iter_mut())
        {
            let spec = id.spec();
            let text = spec.format(manipulation.get(*id));
            if *written == text {
                continue;
            }
            slider.set_value(&fixed(manipulation.get(*id), 6));
            let _ = slider.set_attribute("aria-valuetext", &format!("{text} {}", spec.unit_spoken));
            // A field being typed into keeps what the reader typed.
            let typing = web_sys::window()
                .and_then(|window| window.document())
                .and_then(|document| document.active_element())
                .is_some_and(|active| {
                    active
                        .shadow_root()
                        .and_then(|root| root.active_element())
                        .is_some_and(|focused| focused.is_same_node(Some(number)))
                });
            if !typing || self.committed {
                number.set_value(&text);
            }
            *written = text;
        }
        self.committed = false;
    }
}

/// Adds the interactions' keys to a state object: lengths while their
/// sliders are shown, the damping and any request while requests are, the
/// target while the gradient view is.
pub(crate) fn extend_state_object(object: &JsValue, manipulation: &Manipulation) {
    let interactions = manipulation.interactions;
    let set = |key: &str, value: f64| {
        let _ = js_sys::Reflect::set(object, &JsValue::from_str(key), &JsValue::from_f64(value));
    };
    if interactions.contains(Interaction::LinkLengths) {
        set("l1", manipulation.get(SettingId::UpperLength));
        set("l2", manipulation.get(SettingId::ForeLength));
    }
    if interactions.contains(Interaction::RequestVelocity) {
        set("damping", manipulation.get(SettingId::Damping));
        if let Some(request) = manipulation.request() {
            set("vx", request.x);
            set("vy", request.y);
        }
    }
    if interactions.contains(Interaction::Gradient) {
        set("tx", manipulation.target().x);
        set("ty", manipulation.target().y);
    }
}

/// Reads the interactions' keys from a `setState` object; missing keys keep
/// their values. A `vx` or `vy` starts a request (the other component from the
/// current one, else zero).
pub(crate) fn read_state_object(
    value: &JsValue,
    manipulation: Manipulation,
    notices: &mut Vec<Notice>,
) -> Manipulation {
    let mut next = manipulation;
    let field = |key: &str| -> Option<String> {
        let field = js_sys::Reflect::get(value, &JsValue::from_str(key)).ok()?;
        if field.is_undefined() {
            return None;
        }
        Some(match (field.as_f64(), field.as_string()) {
            (Some(number), _) => fixed(number, 9),
            (None, Some(text)) => text,
            (None, None) => "(not a number)".to_owned(),
        })
    };
    for spec in &SETTINGS {
        if let Some(text) = field(spec.key) {
            let (updated, notice) = next.with_text(spec.id, &text);
            next = updated;
            notices.extend(notice);
        }
    }
    let number = |key: &str, notices: &mut Vec<Notice>| -> Option<f64> {
        let text = field(key)?;
        match experiment::parse_number(&text) {
            Ok(number) => Some(number),
            Err(_) => {
                notices.push(Notice {
                    control: None,
                    message: format!(
                        "{key}: “{}” is not a number; ignored.",
                        text.chars().take(24).collect::<String>()
                    ),
                });
                None
            }
        }
    };
    let (tx, ty) = (number("tx", notices), number("ty", notices));
    if tx.is_some() || ty.is_some() {
        let target = next.target();
        next = next.with_target(DVec2::new(tx.unwrap_or(target.x), ty.unwrap_or(target.y)));
    }
    let (vx, vy) = (number("vx", notices), number("vy", notices));
    if vx.is_some() || vy.is_some() {
        let current = next.request().unwrap_or(DVec2::ZERO);
        next = next.with_request(DVec2::new(vx.unwrap_or(current.x), vy.unwrap_or(current.y)));
    }
    next
}

/// Copies the interactions' keys of a lesson button's query (`l1`, `tx`, …)
/// into the state object it sets, as the text given; the widget parses them.
#[cfg(feature = "lesson-page")]
pub(crate) fn copy_query_keys(object: &JsValue, query: &str) {
    for (key, value) in query_pairs(query) {
        if STATE_KEYS.contains(&key.as_str()) {
            let _ =
                js_sys::Reflect::set(object, &JsValue::from_str(&key), &JsValue::from_str(&value));
        }
    }
}

/// Asks the widget on `host` for the tip velocity written as "vx,vy" (m/s),
/// through its `state` property like every lesson button.
#[cfg(feature = "lesson-page")]
pub(crate) fn request_on_host(host: &Element, request: &str) {
    let mut parts = request.split(',');
    let object = js_sys::Object::new();
    for key in ["vx", "vy"] {
        let text = parts.next().unwrap_or("0").trim();
        let _ = js_sys::Reflect::set(&object, &JsValue::from_str(key), &JsValue::from_str(text));
    }
    let _ = js_sys::Reflect::set(host, &JsValue::from_str("state"), &object);
}
