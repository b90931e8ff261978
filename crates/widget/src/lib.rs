//! The Jacobian experiment in the browser: the thin adapter between the page and
//! [`experiment::Session`].
//!
//! The page's script finds the widget's elements in its shadow root by `data-slot`, forwards
//! each event as a slot number and a value, and applies the packed edits this module hands to
//! its bridge's one `apply` function. Every number, word and decision comes from the
//! `experiment` crate; this crate only converts at the boundary.

#[cfg(target_arch = "wasm32")]
mod allocator;
#[cfg(feature = "lesson-page")]
mod dom;
#[cfg(feature = "lesson-page")]
mod lesson;
#[cfg(target_arch = "wasm32")]
mod math;

use std::cell::RefCell;

use experiment::{Field, Session, StateError, StateErrorKind};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

#[cfg(target_arch = "wasm32")]
#[global_allocator]
static ALLOCATOR: allocator::PowerOfTwoBlocks = allocator::PowerOfTwoBlocks::new();

#[cfg(feature = "lesson-page")]
pub use lesson::wire_lesson_page;

#[wasm_bindgen]
extern "C" {
    /// The page's side of one widget: it applies packed edits to the elements it collected.
    #[derive(Clone)]
    pub type Bridge;

    /// Applies the edits of one update (see `experiment::view::writer`).
    #[wasm_bindgen(method)]
    fn apply(this: &Bridge, edits: &str);

    /// Shows the widget's fault note: the module has stopped.
    #[wasm_bindgen(method)]
    fn fault(this: &Bridge);

    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(message: &str);
}

/// One mounted experiment. Dropping it (or calling `free()` from JavaScript) releases its state.
#[wasm_bindgen]
pub struct Widget {
    session: RefCell<Session>,
    bridge: Bridge,
}

impl Drop for Widget {
    fn drop(&mut self) {
        let _ = BRIDGES.try_with(|bridges| {
            if let Ok(mut bridges) = bridges.try_borrow_mut() {
                bridges.retain(|kept| !js_sys::Object::is(kept, &self.bridge));
            }
        });
    }
}

impl std::fmt::Debug for Widget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Widget").finish_non_exhaustive()
    }
}

/// Splits `name\u{2}value\u{1}name\u{2}value…`, the packing the page uses for lists of pairs.
fn pairs(packed: &str) -> Vec<(&str, &str)> {
    packed
        .split('\u{1}')
        .filter(|pair| !pair.is_empty())
        .map(|pair| pair.split_once('\u{2}').unwrap_or((pair, "")))
        .collect()
}

thread_local! {
    /// The bridges of the widgets this instance runs, so that a panic can be shown in them. The
    /// hook cannot borrow a widget (the panic may have happened while it was borrowed), so these
    /// live apart.
    static BRIDGES: RefCell<Vec<JsValue>> = const { RefCell::new(Vec::new()) };
}

/// Logs a panic's message and shows the fault note in every widget of this instance before the
/// module stops; release builds then abort. Each element runs its own instance, so the other
/// widgets on the page keep working.
fn install_panic_hook() {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            console_error(&format!("jacobian-arm: {info}"));
            let _ = BRIDGES.try_with(|bridges| {
                if let Ok(bridges) = bridges.try_borrow() {
                    for bridge in bridges.iter() {
                        bridge.unchecked_ref::<Bridge>().fault();
                    }
                }
            });
        }));
    });
}

#[wasm_bindgen]
impl Widget {
    /// A widget for an element with `attributes` (packed pairs), the page's URL query, the
    /// site the script came from (where share links point), the attribute list its markup was
    /// rendered from (`data-rendered`, absent for none), and the values its fields hold now
    /// (packed pairs of slot and value), which a reader may have changed before the module
    /// started. Returns with nothing written: call `frame` for the first update.
    #[wasm_bindgen(constructor)]
    pub fn new(
        bridge: Bridge,
        attributes: &str,
        url_query: Option<String>,
        site: Option<String>,
        rendered: Option<String>,
    ) -> Widget {
        install_panic_hook();
        let session = Session::new(
            &pairs(attributes),
            url_query.as_deref(),
            site.as_deref(),
            rendered.as_deref(),
        );
        BRIDGES.with(|bridges| bridges.borrow_mut().push(bridge.clone().into()));
        Widget {
            session: RefCell::new(session),
            bridge,
        }
    }

    /// Takes the values the page's fields hold (packed pairs of slot and value).
    #[wasm_bindgen(js_name = adoptFields)]
    pub fn adopt_fields(&self, fields: &str) -> u32 {
        let fields: Vec<(u16, &str)> = pairs(fields)
            .into_iter()
            .filter_map(|(slot, value)| Some((slot.parse().ok()?, value)))
            .collect();
        self.session.borrow_mut().adopt_fields(&fields).bits()
    }

    /// An `input` event on the element with this slot.
    pub fn input(&self, slot: u16, value: &str) -> u32 {
        self.session.borrow_mut().input(slot, value).bits()
    }

    /// A `change` event: a number field's edit is committed.
    pub fn commit(&self, slot: u16, value: &str) -> u32 {
        self.session.borrow_mut().commit(slot, value).bits()
    }

    /// A click on the element with this slot.
    pub fn click(&self, slot: u16) -> u32 {
        self.session.borrow_mut().click(slot).bits()
    }

    /// One animation frame: renders the pending change and applies its edits through the bridge.
    pub fn frame(&self, time: f64) -> u32 {
        let effects = self.session.borrow_mut().frame(time);
        let session = self.session.borrow();
        if !session.edits().is_empty() {
            self.bridge.apply(session.edits());
        }
        effects.bits()
    }

    /// The settle timer fired: the plots' descriptions and the announcement catch up.
    pub fn announce(&self) {
        self.session.borrow_mut().announce();
        let session = self.session.borrow();
        if !session.edits().is_empty() {
            self.bridge.apply(session.edits());
        }
    }

    /// The clipboard's answer for the last copy.
    pub fn copied(&self, copied: bool) -> u32 {
        self.session.borrow_mut().copied(copied).bits()
    }

    /// How long a change must settle before the descriptions and the announcement follow, ms.
    #[wasm_bindgen(js_name = announceDelay)]
    pub fn announce_delay(&self) -> u32 {
        experiment::session::ANNOUNCE_DELAY_MS
    }

    /// The text to copy.
    #[wasm_bindgen(js_name = copyText)]
    pub fn copy_text(&self) -> String {
        self.session.borrow().copy_text().to_owned()
    }

    /// The share field to select, as a slot number.
    #[wasm_bindgen(js_name = selectedField)]
    pub fn selected_field(&self) -> u16 {
        self.session.borrow().selected_field()
    }

    /// The message to log.
    pub fn warning(&self) -> String {
        self.session.borrow().warning().to_owned()
    }

    /// Whether the system asks for reduced motion.
    #[wasm_bindgen(js_name = setReducedMotion)]
    pub fn set_reduced_motion(&self, reduced: bool) -> u32 {
        self.session.borrow_mut().set_reduced_motion(reduced).bits()
    }

    /// An attribute of the host changed; `None` when it was removed.
    #[wasm_bindgen(js_name = setAttribute)]
    pub fn set_attribute(&self, name: &str, value: Option<String>) -> u32 {
        self.session
            .borrow_mut()
            .set_attribute(name, value.as_deref())
            .bits()
    }

    /// The state as a plain object `{ q1, q2, rate1, rate2, dt, … }`, the object `change`
    /// events carry as `detail`.
    pub fn state(&self) -> JsValue {
        to_js(&self.session.borrow().record())
    }

    /// Every number the widget shows, unrounded: `{ jacobian, tip, velocity, … }`, or `null`
    /// when the state cannot be analysed.
    pub fn figures(&self) -> JsValue {
        self.session
            .borrow()
            .figures()
            .map_or(JsValue::NULL, |figures| to_js(&figures))
    }

    /// Sets the keys an object names, all or nothing. Throws a `TypeError` for a value that is
    /// not an object, a key that is not part of the state or a value that is not a number, and
    /// a `RangeError` for NaN or a number out of range; each names the key.
    #[wasm_bindgen(js_name = setState)]
    pub fn set_state(&self, value: JsValue) -> Result<u32, JsValue> {
        if !value.is_object() || js_sys::Array::is_array(&value) {
            return Err(thrown(StateError::not_an_object()));
        }
        // Read with js-sys rather than serde-wasm-bindgen's deserializer: its type errors format
        // floats, which would bring float formatting into the module (see BENCHMARKS.md).
        let object: &js_sys::Object = value.unchecked_ref();
        let fields: Vec<(String, Field)> = js_sys::Object::entries(object)
            .iter()
            .filter_map(|entry| {
                let pair: js_sys::Array = entry.unchecked_into();
                let name = pair.get(0).as_string()?;
                let given = pair.get(1);
                let field = if given.is_undefined() || given.is_null() {
                    return None;
                } else if let Some(number) = given.as_f64() {
                    Field::Number(number)
                } else if let Some(text) = given.as_string() {
                    Field::Text(text)
                } else if let Some(flag) = given.as_bool() {
                    Field::Bool(flag)
                } else {
                    Field::Structured
                };
                Some((name, field))
            })
            .collect();
        match self.session.borrow_mut().set_state(&fields) {
            Ok(effects) => Ok(effects.bits()),
            Err(error) => Err(thrown(error)),
        }
    }

    /// The size of this instance's linear memory in bytes, for tests that check long sessions
    /// do not leak.
    #[wasm_bindgen(js_name = memoryBytes)]
    pub fn memory_bytes(&self) -> f64 {
        let memory: js_sys::WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
        let buffer: js_sys::ArrayBuffer = memory.buffer().unchecked_into();
        f64::from(buffer.byte_length())
    }

    /// Panics on purpose, so tests can check that a fault is shown, not hidden.
    #[wasm_bindgen(js_name = simulatePanic)]
    pub fn simulate_panic(&self) {
        panic!("simulated fault requested by simulatePanic()");
    }
}

/// The handles' events. Only the interactions have handles, so the light module leaves these
/// out, and the page's script listens for them only where the module has them.
#[cfg(feature = "interactions")]
#[wasm_bindgen]
impl Widget {
    /// A pointer event on a handle: `phase` 0 down, 1 move, 2 up; the pointer in CSS pixels and
    /// the screen matrix `a`…`f` of the plot under the handle.
    #[allow(clippy::too_many_arguments)]
    pub fn pointer(
        &self,
        slot: u16,
        phase: u8,
        pointer: i32,
        x: f64,
        y: f64,
        a: f64,
        b: f64,
        c: f64,
        d: f64,
        e: f64,
        f: f64,
    ) -> u32 {
        let phase = match phase {
            0 => experiment::PointerPhase::Down,
            1 => experiment::PointerPhase::Move,
            _ => experiment::PointerPhase::Up,
        };
        let screen = experiment::input::ScreenMatrix { a, b, c, d, e, f };
        self.session
            .borrow_mut()
            .pointer(slot, phase, pointer, kinematics::DVec2::new(x, y), screen)
            .bits()
    }

    /// A key pressed on the element with this slot.
    pub fn key(&self, slot: u16, key: &str, shift: bool) -> u32 {
        self.session.borrow_mut().key(slot, key, shift).bits()
    }
}

/// A refused state as the JavaScript error the setter throws.
fn thrown(error: StateError) -> JsValue {
    match error.kind {
        StateErrorKind::Type => js_sys::TypeError::new(&error.message).into(),
        StateErrorKind::Range => js_sys::RangeError::new(&error.message).into(),
    }
}

/// A record as a plain JavaScript object; an absent optional figure is `null`, not `undefined`.
fn to_js<T: serde::Serialize>(value: &T) -> JsValue {
    let serializer = serde_wasm_bindgen::Serializer::new().serialize_missing_as_null(true);
    value.serialize(&serializer).unwrap_or(JsValue::NULL)
}
