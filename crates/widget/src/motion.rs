//! The motion control under the arm plot: a slider for the time within the
//! step and a Play/Pause button that sweeps it, so the arm moves along the
//! exact constant-rate motion while the linear prediction runs straight.
//!
//! The animation loop is a `requestAnimationFrame` callback owned here; it
//! stops when paused, at the end of the step, and when the widget is
//! unmounted. Under `prefers-reduced-motion: reduce` Play is disabled and
//! only the slider moves the arm.

use std::cell::RefCell;
use std::rc::Rc;

use experiment::{Controls, motion_time_spoken, motion_time_text};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{Element, HtmlInputElement, MediaQueryList};

use crate::dom::Listener;
use crate::{Inner, schedule_frame};

/// How long Play takes to sweep the whole step: slow enough to follow the
/// arc whatever Δt is.
const SWEEP_MS: f64 = 2000.0;

const REDUCED_MOTION: &str = "(prefers-reduced-motion: reduce)";

/// The control's markup: fixed text only, nothing from the page or the reader.
const MARKUP: &str = "<div class=\"motion\" role=\"group\" aria-labelledby=\"motion-label\">\
<label id=\"motion-label\" for=\"motion-scrub\">Time within the step (s)</label>\
<div class=\"motion-inputs\"><button type=\"button\" class=\"motion-play\">Play</button>\
<input class=\"motion-scrub\" id=\"motion-scrub\" type=\"range\" min=\"0\" max=\"1\" step=\"0.01\" value=\"0\">\
<span class=\"motion-time\" aria-hidden=\"true\"></span></div>\
<p class=\"motion-note\" hidden>Play is off because your system asks for reduced motion; \
drag the slider to move through the step.</p></div>";

/// The mounted control and its animation state.
pub(crate) struct MotionControl {
    scrub: HtmlInputElement,
    play: Element,
    time: Element,
    note: Element,
    media: Option<MediaQueryList>,
    reduced_motion: bool,
    /// While playing: the fraction Play started from and the frame time it
    /// started at (known from the first frame).
    playing: Option<(f64, Option<f64>)>,
    frame_request: Option<i32>,
    tick: Option<Closure<dyn FnMut(f64)>>,
    shown_time: String,
    listeners: Vec<Listener>,
}

impl Drop for MotionControl {
    fn drop(&mut self) {
        // A frame requested with a dropped callback would throw when it fires.
        if let (Some(request), Some(window)) = (self.frame_request.take(), web_sys::window()) {
            let _ = window.cancel_animation_frame(request);
        }
    }
}

/// Adds the control under the arm plot in `container` and wires it to `inner`.
pub(crate) fn attach(inner: &Rc<RefCell<Inner>>, container: &Element) -> Result<(), JsValue> {
    let Some(plot) = container.query_selector("svg.plot[data-plot=\"arm\"]")? else {
        return Ok(());
    };
    plot.insert_adjacent_html("afterend", MARKUP)?;
    let one = |selector: &str| -> Result<Element, JsValue> {
        container
            .query_selector(selector)?
            .ok_or_else(|| JsValue::from_str("the motion control's markup is missing"))
    };
    let scrub: HtmlInputElement = one(".motion-scrub")?.unchecked_into();
    let play = one(".motion-play")?;
    let media =
        web_sys::window().and_then(|window| window.match_media(REDUCED_MOTION).ok().flatten());
    let mut control = MotionControl {
        scrub: scrub.clone(),
        play: play.clone(),
        time: one(".motion-time")?,
        note: one(".motion-note")?,
        reduced_motion: media.as_ref().is_some_and(MediaQueryList::matches),
        media,
        playing: None,
        frame_request: None,
        tick: None,
        shown_time: String::new(),
        listeners: Vec::new(),
    };
    control.show_reduced_motion();

    let weak = Rc::downgrade(inner);
    control
        .listeners
        .push(Listener::new(&scrub.clone(), "input", move |_| {
            let Some(inner) = weak.upgrade() else { return };
            pause(&inner);
            set_fraction(&inner, scrub.value_as_number());
        })?);
    let weak = Rc::downgrade(inner);
    control
        .listeners
        .push(Listener::new(&play, "click", move |_| {
            let Some(inner) = weak.upgrade() else { return };
            let playing = inner
                .borrow()
                .motion
                .as_ref()
                .is_some_and(|motion| motion.playing.is_some());
            if playing {
                pause(&inner);
            } else {
                start(&inner);
            }
        })?);
    if let Some(media) = control.media.clone() {
        let weak = Rc::downgrade(inner);
        control
            .listeners
            .push(Listener::new(&media.clone(), "change", move |_| {
                let Some(inner) = weak.upgrade() else { return };
                if media.matches() {
                    pause(&inner);
                }
                if let Some(motion) = inner.borrow_mut().motion.as_mut() {
                    motion.reduced_motion = media.matches();
                    motion.show_reduced_motion();
                }
            })?);
    }
    inner.borrow_mut().motion = Some(control);
    Ok(())
}

impl MotionControl {
    /// Writes "0.10 s of 0.20 s" beside the slider and "0.10 seconds of 0.20
    /// seconds" as its spoken value, when they changed.
    pub(crate) fn show_time(&mut self, controls: &Controls, fraction: f64) {
        let text = motion_time_text(controls, fraction);
        if text != self.shown_time {
            self.time.set_text_content(Some(&text));
            let spoken = motion_time_spoken(controls, fraction);
            let _ = self.scrub.set_attribute("aria-valuetext", &spoken);
            self.shown_time = text;
        }
    }

    fn show_reduced_motion(&self) {
        let _ = if self.reduced_motion {
            self.play.set_attribute("disabled", "")
        } else {
            self.play.remove_attribute("disabled")
        };
        let _ = if self.reduced_motion {
            self.note.remove_attribute("hidden")
        } else {
            self.note.set_attribute("hidden", "")
        };
    }

    fn show_playing(&self, playing: bool) {
        self.play
            .set_text_content(Some(if playing { "Pause" } else { "Play" }));
    }
}

/// Moves the arm to `fraction` of the step and schedules a render.
fn set_fraction(inner: &Rc<RefCell<Inner>>, fraction: f64) {
    {
        let mut state = inner.borrow_mut();
        state.view_options = state.view_options.with_motion_fraction(fraction);
        let fraction = state.view_options.motion_fraction();
        if let Some(motion) = state.motion.as_ref() {
            motion
                .scrub
                .set_value(&kinematics::format::fixed(fraction, 4));
        }
    }
    schedule_frame(inner);
}

/// Starts sweeping from where the slider is (from the start if it is at the end).
fn start(inner: &Rc<RefCell<Inner>>) {
    let from = {
        let state = inner.borrow();
        let fraction = state.view_options.motion_fraction();
        if fraction >= 1.0 { 0.0 } else { fraction }
    };
    {
        let mut state = inner.borrow_mut();
        let Some(motion) = state.motion.as_mut() else {
            return;
        };
        if motion.reduced_motion || motion.playing.is_some() {
            return;
        }
        motion.playing = Some((from, None));
        motion.show_playing(true);
        if motion.tick.is_none() {
            let weak = Rc::downgrade(inner);
            motion.tick = Some(Closure::new(move |timestamp: f64| {
                if let Some(inner) = weak.upgrade() {
                    tick(&inner, timestamp);
                }
            }));
        }
    }
    set_fraction(inner, from);
    request_tick(inner);
}

/// Stops the sweep where it is.
fn pause(inner: &Rc<RefCell<Inner>>) {
    let mut state = inner.borrow_mut();
    let Some(motion) = state.motion.as_mut() else {
        return;
    };
    if motion.playing.take().is_some() {
        motion.show_playing(false);
    }
    if let (Some(request), Some(window)) = (motion.frame_request.take(), web_sys::window()) {
        let _ = window.cancel_animation_frame(request);
    }
}

fn request_tick(inner: &Rc<RefCell<Inner>>) {
    let mut state = inner.borrow_mut();
    let Some(motion) = state.motion.as_mut() else {
        return;
    };
    motion.frame_request =
        web_sys::window()
            .zip(motion.tick.as_ref())
            .and_then(|(window, tick)| {
                window
                    .request_animation_frame(tick.as_ref().unchecked_ref())
                    .ok()
            });
}

/// One animation frame: advance by the time since Play, stop at the end.
fn tick(inner: &Rc<RefCell<Inner>>, timestamp: f64) {
    let fraction = {
        let mut state = inner.borrow_mut();
        let Some(motion) = state.motion.as_mut() else {
            return;
        };
        motion.frame_request = None;
        let Some((from, started)) = motion.playing else {
            return;
        };
        let started = started.unwrap_or(timestamp);
        motion.playing = Some((from, Some(started)));
        from + (timestamp - started) / SWEEP_MS
    };
    set_fraction(inner, fraction);
    if fraction >= 1.0 {
        pause(inner);
    } else {
        request_tick(inner);
    }
}
