//! The Jacobian experiment in the browser: builds the widget's DOM once and,
//! on each input, copies the view model's values into it in place.
//!
//! JavaScript only loads this module and defines the `<jacobian-arm>`
//! element, which constructs a [`Widget`] in its shadow root. Every number and
//! sentence comes from the `experiment` crate. Input is coalesced to at most
//! one update per animation frame.

#[cfg(target_arch = "wasm32")]
mod allocator;
mod build;
mod dom;
mod embed;
#[cfg(feature = "lesson-page")]
mod lesson;
mod manipulate;
#[cfg(target_arch = "wasm32")]
mod math;
mod motion;
mod share;

use std::cell::RefCell;
use std::rc::Rc;

use experiment::{
    CONTROLS, ControlId, Controls, Notice, Overlay, Overlays, PlotScene, Preset, Scene,
    ViewOptions, view_with,
};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{Element, HtmlElement, HtmlInputElement, ShadowRoot};

use crate::build::{Elements, Parts, build};
use crate::dom::{Listener, document, html};

#[cfg(target_arch = "wasm32")]
#[global_allocator]
static ALLOCATOR: allocator::PowerOfTwoBlocks = allocator::PowerOfTwoBlocks::new();

#[cfg(feature = "lesson-page")]
pub use lesson::wire_lesson_page;

/// How long a change must settle before the live region announces it.
const ANNOUNCE_DELAY_MS: i32 = 700;

/// One mounted experiment. Dropping it (or calling `free()` from JavaScript)
/// removes its listeners.
#[wasm_bindgen]
pub struct Widget {
    inner: Rc<RefCell<Inner>>,
    container: Element,
}

impl Drop for Widget {
    fn drop(&mut self) {
        let container = &self.container;
        let _ = CONTAINERS.try_with(|containers| {
            containers
                .borrow_mut()
                .retain(|kept| !kept.is_same_node(Some(container)));
        });
        container.remove();
    }
}

impl std::fmt::Debug for Widget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Widget")
            .field("query", &self.query())
            .finish()
    }
}

struct Inner {
    host: HtmlElement,
    controls: Controls,
    initial: Controls,
    elements: Elements,
    cache: Cache,
    frame_pending: bool,
    /// Whether the next render came from the reader and should fire `change`.
    user_change: bool,
    announce_timer: Option<i32>,
    /// Each number field's value when the current edit began, restored if the
    /// edit ends in text that is not a number.
    edit_origin: [Option<f64>; 5],
    /// Sliders moved since the last render, whose number field and spoken
    /// value still need writing.
    dragged: [bool; 5],
    announced: String,
    pending_announcement: String,
    listeners: Vec<Listener>,
    _height_reporter: Option<embed::HeightReporter>,
    /// The overlays shown and how far through the step the arm is drawn.
    view_options: ViewOptions,
    /// The motion control under the arm plot, when the motion overlay is on.
    motion: Option<motion::MotionControl>,
    /// The interactions' panels and handles, when an embedder turned any on.
    hands: Option<manipulate::Hands>,
    /// The share and embed controls, unless the embedder hid them or there is no site to link to.
    share: Option<share::ShareControls>,
    frame_callback: Option<Closure<dyn FnMut()>>,
    announce_callback: Option<Closure<dyn FnMut()>>,
}

/// The last text and attribute values written, so unchanged ones are skipped.
#[derive(Default)]
struct Cache {
    texts: Vec<String>,
    marks: Vec<Vec<MarkCache>>,
    /// Each plot's scene as last written, its axes with it.
    plots: Vec<Rc<PlotScene>>,
}

#[derive(Default, Clone)]
struct MarkCache {
    attrs: Vec<String>,
    text: String,
    visible: Option<bool>,
}

thread_local! {
    /// The containers of the widgets this instance runs, so a panic can be
    /// shown in them. The panic hook cannot borrow a widget's state (the panic
    /// may have happened while it was borrowed), so these live apart.
    static CONTAINERS: RefCell<Vec<Element>> = const { RefCell::new(Vec::new()) };
}

/// Shows a visible error in every widget of this instance and logs the panic.
///
/// Release builds abort on panic, so the instance cannot continue; since each
/// element runs its own instance, the other widgets on the page keep working.
fn install_panic_hook() {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            let message = info.to_string();
            web_sys::console::error_1(&JsValue::from_str(&format!("jacobian-arm: {message}")));
            let _ = CONTAINERS.try_with(|containers| {
                let Ok(containers) = containers.try_borrow() else {
                    return;
                };
                for container in containers.iter() {
                    show_fault(container, &message);
                }
            });
        }));
    });
}

fn show_fault(container: &Element, message: &str) {
    let Ok(document) = document() else { return };
    let Ok(fault) = html(&document, "p", "fault") else {
        return;
    };
    let _ = fault.set_attribute("role", "alert");
    fault.set_text_content(Some(&format!(
        "The experiment stopped after an internal error and no longer responds; reload the \
         page to start it again. Details: {message}"
    )));
    let _ = container.insert_before(&fault, container.first_child().as_ref());
    let _ = container.set_attribute("data-stopped", "");
}

#[wasm_bindgen]
impl Widget {
    /// Builds the experiment inside `root` (the host's shadow root), taking its
    /// initial state from the host's `preset`, `q1`, `q2`, `rate1`, `rate2` and
    /// `dt` attributes and what to show from `controls`, `presets`, `readouts`,
    /// `plots` and `overlays`. `site` is the address of the site the script came from, where
    /// the share controls' links point (the host's `share-site` attribute overrides it); without
    /// either, as in the standalone file, there are no share controls.
    #[wasm_bindgen(constructor)]
    pub fn new(
        host: HtmlElement,
        root: ShadowRoot,
        site: Option<String>,
    ) -> Result<Widget, JsValue> {
        install_panic_hook();
        let document = document()?;
        let mut query = attribute_query(&host);
        if let Some(url_query) = embed::url_query(&host) {
            query.push('&');
            query.push_str(&url_query);
        }
        let (controls, mut notices) = Controls::from_query(&query);
        let parts = parts_from_attributes(&host);
        let mut view_options = ViewOptions::with_overlays(parts.overlays);
        let (manipulation, manipulation_notices) = manipulate::initial_state(&host, &query);
        notices.extend(manipulation_notices);
        // A requested velocity from the attributes sets the rates from the start.
        let (controls, manipulation) = experiment::manipulation::settle(&controls, &manipulation);
        view_options.manipulation = manipulation;
        let scene = view_with(&controls, &view_options)
            .map_err(|error| JsValue::from_str(&error.to_string()))?;
        let container = html(&document, "div", "widget")?;
        container.set_attribute("part", "widget")?;
        root.append_child(&container)?;
        let elements = build(&container, &scene.plots, &scene.readouts, &parts)?;
        let inner = Rc::new(RefCell::new(Inner {
            host: host.clone(),
            controls,
            initial: controls,
            elements,
            cache: Cache::default(),
            frame_pending: false,
            user_change: false,
            announce_timer: None,
            edit_origin: [None; 5],
            dragged: [false; 5],
            announced: String::new(),
            pending_announcement: String::new(),
            listeners: Vec::new(),
            _height_reporter: embed::HeightReporter::start(&host)?,
            view_options,
            motion: None,
            hands: None,
            share: None,
            frame_callback: None,
            announce_callback: None,
        }));
        attach_listeners(&inner)?;
        if parts.overlays.contains(Overlay::Motion) && parts.plots.contains(&"arm") {
            motion::attach(&inner, &container)?;
        }
        manipulate::attach(&inner, &container)?;
        let site = host.get_attribute("share-site").or(site);
        if let Some(site) = site.filter(|site| !site.trim().is_empty() && parts.share) {
            share::attach(&inner, &container, site)?;
        }
        {
            let mut state = inner.borrow_mut();
            state.sync_inputs();
            state.apply(&scene);
            state.show_notices(&notices);
        }
        CONTAINERS.with(|containers| containers.borrow_mut().push(container.clone()));
        Ok(Widget { inner, container })
    }

    /// The state as a URL query: `q1=0&q2=90&rate1=0.50&rate2=-0.50&dt=0.20`.
    pub fn query(&self) -> String {
        self.inner.borrow().controls.to_query()
    }

    /// Sets the state from a URL query (missing keys take their defaults).
    /// Bad values are reported in the widget's notice.
    #[wasm_bindgen(js_name = setQuery)]
    pub fn set_query(&self, query: &str) {
        let (controls, mut notices) = Controls::from_query(query);
        let interactions = self.inner.borrow().view_options.manipulation.interactions;
        let pairs: Vec<(String, String)> = experiment::query_pairs(query).collect();
        let (manipulation, manipulation_notices) = experiment::Manipulation::from_pairs(
            interactions,
            pairs
                .iter()
                .map(|(key, value)| (key.as_str(), value.as_str())),
        );
        notices.extend(manipulation_notices);
        self.inner.borrow_mut().view_options.manipulation = manipulation;
        set_controls(&self.inner, controls, false);
        self.inner.borrow_mut().show_notices(&notices);
    }

    /// The state as a plain object `{ q1, q2, rate1, rate2, dt }` (degrees,
    /// rad/s, s), the same object `change` events carry as `detail`.
    pub fn state(&self) -> JsValue {
        let state = self.inner.borrow();
        let object = state_object(&state.controls);
        manipulate::extend_state_object(&object, &state.view_options.manipulation);
        object
    }

    /// Sets any of `q1`, `q2`, `rate1`, `rate2`, `dt` from an object; missing
    /// keys keep their values, bad ones are reported in the notice.
    #[wasm_bindgen(js_name = setState)]
    pub fn set_state(&self, value: JsValue) {
        let mut controls = self.inner.borrow().controls;
        let mut notices = Vec::new();
        if !value.is_object() {
            notices.push(Notice {
                control: None,
                message: "The state must be an object such as { q1: 0, q2: 90 }; nothing changed."
                    .to_owned(),
            });
        }
        for spec in CONTROLS.iter().filter(|_| value.is_object()) {
            let Ok(field) = js_sys::Reflect::get(&value, &JsValue::from_str(spec.key)) else {
                continue;
            };
            if field.is_undefined() {
                continue;
            }
            let (next, notice) = match (field.as_f64(), field.as_string()) {
                (Some(number), _) => controls.with(spec.id, number),
                (None, Some(text)) => controls.with_text(spec.id, &text),
                (None, None) => controls.with_text(spec.id, "(not a number)"),
            };
            controls = next;
            notices.extend(notice);
        }
        if value.is_object() {
            let mut state = self.inner.borrow_mut();
            let manipulation = state.view_options.manipulation;
            state.view_options.manipulation =
                manipulate::read_state_object(&value, manipulation, &mut notices);
        }
        set_controls(&self.inner, controls, false);
        self.inner.borrow_mut().show_notices(&notices);
    }

    /// The size of this instance's linear memory in bytes, for tests that
    /// check long sessions do not leak.
    #[wasm_bindgen(js_name = memoryBytes)]
    pub fn memory_bytes(&self) -> f64 {
        let memory: js_sys::WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
        let buffer: js_sys::ArrayBuffer = memory.buffer().unchecked_into();
        f64::from(buffer.byte_length())
    }

    /// Renders pending input now instead of on the next animation frame, for
    /// tests and for hosts that must read the result at once.
    #[wasm_bindgen(js_name = renderNow)]
    pub fn render_now(&self) {
        render(&self.inner);
    }

    /// Panics on purpose, so tests can check that a fault is shown, not hidden.
    #[wasm_bindgen(js_name = simulatePanic)]
    pub fn simulate_panic(&self) {
        panic!("simulated fault requested by simulatePanic()");
    }

    /// Re-reads the host's state attributes after one of them changed.
    #[wasm_bindgen(js_name = attributesChanged)]
    pub fn attributes_changed(&self) {
        let query = attribute_query(&self.inner.borrow().host);
        self.set_query(&query);
    }
}

/// `{ q1, q2, rate1, rate2, dt }` as a JavaScript object. Built with
/// `Reflect` rather than serde: five numbers do not need a serializer.
fn state_object(controls: &Controls) -> JsValue {
    let object = js_sys::Object::new();
    for spec in &CONTROLS {
        let value = JsValue::from_f64(controls.get(spec.id));
        let _ = js_sys::Reflect::set(&object, &JsValue::from_str(spec.key), &value);
    }
    object.into()
}

/// The host's state attributes as a query, preset first.
fn attribute_query(host: &HtmlElement) -> String {
    let mut query = String::new();
    let keys = std::iter::once("preset")
        .chain(CONTROLS.iter().map(|spec| spec.key))
        .chain(manipulate::STATE_KEYS);
    for key in keys {
        if let Some(value) = host.get_attribute(key) {
            if !query.is_empty() {
                query.push('&');
            }
            query.push_str(key);
            query.push('=');
            // The value is matched, parsed and echoed as text; never as markup.
            query.push_str(&value.replace('%', "%25").replace('&', "%26"));
        }
    }
    query
}

/// `controls="false"`, `presets="false"`, `readouts="false"`, `share="false"` hide those parts;
/// `plots="arm"` lists the plots to show (all by default, `none` for none);
/// `overlays="ellipse motion"` lists the overlays (all by default, `none`).
fn parts_from_attributes(host: &HtmlElement) -> Parts {
    let shown = |name: &str| {
        host.get_attribute(name)
            .is_none_or(|value| value.trim() != "false")
    };
    let mut parts = Parts {
        controls: shown("controls"),
        presets: shown("presets"),
        readouts: shown("readouts"),
        share: shown("share"),
        ..Parts::default()
    };
    if let Some(list) = host.get_attribute("plots") {
        parts
            .plots
            .retain(|key| list.split([' ', ',']).any(|wanted| wanted.trim() == *key));
    }
    if let Some(list) = host.get_attribute("overlays") {
        parts.overlays = Overlays::from_list(&list);
    }
    parts
}

/// Puts new control values in place and schedules a render.
fn set_controls(inner: &Rc<RefCell<Inner>>, controls: Controls, from_reader: bool) {
    {
        let mut state = inner.borrow_mut();
        state.controls = controls;
        state.user_change |= from_reader;
        state.sync_inputs();
    }
    schedule_frame(inner);
}

fn attach_listeners(inner: &Rc<RefCell<Inner>>) -> Result<(), JsValue> {
    let mut listeners = Vec::new();
    let state = inner.borrow();
    for (index, id) in ControlId::ALL.into_iter().enumerate() {
        let weak = Rc::downgrade(inner);
        let slider = state.elements.sliders[index].clone();
        listeners.push(Listener::new(&slider.clone(), "input", move |_| {
            let Some(inner) = weak.upgrade() else { return };
            let (controls, _) = inner.borrow().controls.with(id, slider.value_as_number());
            {
                let mut state = inner.borrow_mut();
                state.controls = controls;
                state.user_change = true;
                // Written with the next render, so a burst of input events
                // costs one write per frame, not one per event.
                state.dragged[id.index()] = true;
            }
            schedule_frame(&inner);
        })?);

        // While typing, accept only complete, in-range numbers; on commit
        // (Enter or leaving the field), clamp and explain.
        let weak = Rc::downgrade(inner);
        let number = state.elements.numbers[index].clone();
        listeners.push(Listener::new(&number.clone(), "input", move |_| {
            let Some(inner) = weak.upgrade() else { return };
            let text = number.value();
            let (controls, notice) = inner.borrow().controls.with_text(id, &text);
            {
                let mut state = inner.borrow_mut();
                let current = state.controls.get(id);
                state.edit_origin[id.index()].get_or_insert(current);
            }
            if notice.is_none() {
                {
                    let mut state = inner.borrow_mut();
                    state.controls = controls;
                    state.user_change = true;
                    state.write_slider(id);
                }
                schedule_frame(&inner);
            }
        })?);
        let weak = Rc::downgrade(inner);
        let number = state.elements.numbers[index].clone();
        listeners.push(Listener::new(&number.clone(), "change", move |_| {
            let Some(inner) = weak.upgrade() else { return };
            let text = number.value();
            let origin = inner.borrow_mut().edit_origin[id.index()].take();
            let current = inner.borrow().controls;
            let base = origin.map_or(current, |value| current.with(id, value).0);
            let (controls, notice) = base.with_text(id, &text);
            {
                let mut state = inner.borrow_mut();
                state.user_change |= controls != state.controls;
                state.controls = controls;
                state.write_slider(id);
                state.write_number(id);
                state.show_notices(notice.as_slice());
            }
            schedule_frame(&inner);
        })?);
    }
    for (preset, button) in &state.elements.preset_buttons {
        let weak = Rc::downgrade(inner);
        let preset = *preset;
        listeners.push(Listener::new(button, "click", move |_| {
            if let Some(inner) = weak.upgrade() {
                inner.borrow_mut().show_notices(&[]);
                set_controls(&inner, preset.controls(), true);
            }
        })?);
    }
    let weak = Rc::downgrade(inner);
    listeners.push(Listener::new(
        &state.elements.reset_button,
        "click",
        move |_| {
            if let Some(inner) = weak.upgrade() {
                let initial = inner.borrow().initial;
                inner.borrow_mut().show_notices(&[]);
                set_controls(&inner, initial, true);
            }
        },
    )?);
    drop(state);
    inner.borrow_mut().listeners = listeners;
    Ok(())
}

/// Requests one animation frame for all input since the last render.
fn schedule_frame(inner: &Rc<RefCell<Inner>>) {
    let mut state = inner.borrow_mut();
    if state.frame_pending {
        return;
    }
    if state.frame_callback.is_none() {
        let weak = Rc::downgrade(inner);
        state.frame_callback = Some(Closure::new(move || {
            if let Some(inner) = weak.upgrade() {
                render(&inner);
            }
        }));
    }
    let requested =
        web_sys::window()
            .zip(state.frame_callback.as_ref())
            .map(|(window, callback)| {
                window.request_animation_frame(callback.as_ref().unchecked_ref())
            });
    state.frame_pending = matches!(requested, Some(Ok(_)));
}

/// Renders the current controls, then tells the page about a reader's change.
fn render(inner: &Rc<RefCell<Inner>>) {
    let fire_change = {
        let mut state = inner.borrow_mut();
        state.frame_pending = false;
        for id in ControlId::ALL {
            if std::mem::take(&mut state.dragged[id.index()]) {
                state.write_number(id);
                state.write_value_text(id);
            }
        }
        manipulate::settle(&mut state);
        match view_with(&state.controls, &state.view_options) {
            Ok(scene) => state.apply(&scene),
            Err(error) => state.show_error(&error.to_string()),
        }
        std::mem::take(&mut state.user_change)
    };
    schedule_announcement(inner);
    if fire_change {
        let (host, detail) = {
            let state = inner.borrow();
            let detail = state_object(&state.controls);
            manipulate::extend_state_object(&detail, &state.view_options.manipulation);
            (state.host.clone(), detail)
        };
        let init = web_sys::CustomEventInit::new();
        init.set_bubbles(true);
        init.set_composed(true);
        init.set_detail(&detail);
        if let Ok(event) = web_sys::CustomEvent::new_with_event_init_dict("change", &init) {
            let _ = host.dispatch_event(&event);
        }
    }
}

/// Announces velocity and rank once input has paused, not on every step.
fn schedule_announcement(inner: &Rc<RefCell<Inner>>) {
    let mut state = inner.borrow_mut();
    let Some(window) = web_sys::window() else {
        return;
    };
    if let Some(timer) = state.announce_timer.take() {
        window.clear_timeout_with_handle(timer);
    }
    if state.announce_callback.is_none() {
        let weak = Rc::downgrade(inner);
        state.announce_callback = Some(Closure::new(move || {
            if let Some(inner) = weak.upgrade() {
                let mut state = inner.borrow_mut();
                state.announce_timer = None;
                if state.pending_announcement != state.announced {
                    let text = state.pending_announcement.clone();
                    state.elements.live.set_text_content(Some(&text));
                    state.announced = text;
                }
            }
        }));
    }
    if let Some(callback) = state.announce_callback.as_ref() {
        state.announce_timer = window
            .set_timeout_with_callback_and_timeout_and_arguments_0(
                callback.as_ref().unchecked_ref(),
                ANNOUNCE_DELAY_MS,
            )
            .ok();
    }
}

impl Inner {
    /// Writes a scene into the elements, skipping values that did not change.
    fn apply(&mut self, scene: &Scene) {
        let elements = &self.elements;
        let texts =
            scene
                .jacobian
                .iter()
                .flatten()
                .zip(&elements.jacobian)
                .chain(
                    scene
                        .readouts
                        .iter()
                        .map(|readout| &readout.value)
                        .zip(&elements.readouts),
                )
                .chain(std::iter::once((&scene.status, &elements.status)))
                .chain(
                    scene
                        .plots
                        .iter()
                        .map(|plot| &plot.description)
                        .zip(elements.plots.iter().map(|plot| &plot.description)),
                )
                .chain(scene.plots.iter().zip(&elements.plots).flat_map(
                    |(plot, plot_elements)| {
                        plot.table.iter().flatten().zip(&plot_elements.table_cells)
                    },
                ));
        for (index, (text, element)) in texts.enumerate() {
            if self.cache.texts.len() <= index {
                self.cache.texts.push(String::from("\u{0}"));
            }
            if self.cache.texts[index] != *text {
                element.set_text_content(Some(text));
                self.cache.texts[index].clone_from(text);
            }
        }
        self.cache.marks.resize(scene.plots.len(), Vec::new());
        let written_plots = &self.cache.plots;
        for (index, ((plot, plot_elements), cache)) in scene
            .plots
            .iter()
            .zip(&elements.plots)
            .zip(&mut self.cache.marks)
            .enumerate()
        {
            // The view model hands back the very same scene (the step-error plot while only
            // q₁ moves) or the very same axes (while the range holds): nothing of them can
            // have changed, so they are not even compared.
            let written = written_plots.get(index);
            if written.is_some_and(|written| Rc::ptr_eq(written, plot)) {
                continue;
            }
            cache.resize(plot.axes.len() + plot.marks.len(), MarkCache::default());
            let axes_written = written.is_some_and(|written| Rc::ptr_eq(&written.axes, &plot.axes));
            let skip = if axes_written { plot.axes.len() } else { 0 };
            for ((mark, element), cached) in plot
                .all_marks()
                .zip(&plot_elements.marks)
                .zip(cache.iter_mut())
                .skip(skip)
            {
                apply_mark(element, mark, cached);
            }
        }
        self.cache.plots.clone_from(&scene.plots);
        for (preset, button) in &elements.preset_buttons {
            let pressed = Preset::matching(&self.controls) == Some(*preset);
            let _ = button.set_attribute("aria-pressed", if pressed { "true" } else { "false" });
        }
        self.pending_announcement.clone_from(&scene.announcement);
        if let Some(hands) = self.hands.as_mut() {
            hands.apply(&scene.manipulation, &self.view_options.manipulation);
        }
        let fraction = self.view_options.motion_fraction();
        if let Some(motion) = self.motion.as_mut() {
            motion.show_time(&self.controls, fraction);
        }
        if let Some(share) = self.share.as_mut() {
            share.follow(&self.controls);
        }
    }

    /// Moves every slider and number field to the current values.
    fn sync_inputs(&self) {
        for id in ControlId::ALL {
            self.write_slider(id);
            self.write_number(id);
        }
    }

    fn write_slider(&self, id: ControlId) {
        let slider = &self.elements.sliders[id.index()];
        slider.set_value(&kinematics::format::fixed(self.controls.get(id), 6));
        self.write_value_text(id);
    }

    /// What a screen reader says for the slider: the exact value and its unit.
    fn write_value_text(&self, id: ControlId) {
        let spec = id.spec();
        let text = format!(
            "{} {}",
            spec.format(self.controls.get(id)),
            spec.unit_spoken
        );
        let _ = self.elements.sliders[id.index()].set_attribute("aria-valuetext", &text);
    }

    fn write_number(&self, id: ControlId) {
        let number: &HtmlInputElement = &self.elements.numbers[id.index()];
        number.set_value(&id.spec().format(self.controls.get(id)));
    }

    /// Shows the notices (or hides the notice line when there are none) and
    /// logs each once.
    fn show_notices(&mut self, notices: &[Notice]) {
        let notice: &Element = &self.elements.notice;
        if notices.is_empty() {
            let _ = notice.set_attribute("hidden", "");
            return;
        }
        let text = notices
            .iter()
            .map(|notice| notice.message.as_str())
            .collect::<Vec<_>>()
            .join(" ");
        web_sys::console::warn_1(&JsValue::from_str(&format!("jacobian-arm: {text}")));
        notice.set_text_content(Some(&text));
        let _ = notice.remove_attribute("hidden");
    }

    fn show_error(&mut self, message: &str) {
        self.show_notices(&[Notice {
            control: None,
            message: message.to_owned(),
        }]);
    }
}

fn apply_mark(element: &Element, mark: &experiment::plot::Mark, cached: &mut MarkCache) {
    cached.attrs.resize(mark.attrs.len(), String::new());
    for ((name, value), last) in mark.attrs.iter().zip(cached.attrs.iter_mut()) {
        if last.as_str() != value.as_ref() {
            let _ = element.set_attribute(name, value);
            last.clear();
            last.push_str(value);
        }
    }
    if cached.text != mark.text {
        element.set_text_content(Some(&mark.text));
        cached.text.clone_from(&mark.text);
    }
    if cached.visible != Some(mark.visible) {
        let _ = if mark.visible {
            element.remove_attribute("visibility")
        } else {
            element.set_attribute("visibility", "hidden")
        };
        cached.visible = Some(mark.visible);
    }
}
