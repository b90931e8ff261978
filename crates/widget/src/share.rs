//! The share and embed controls at the foot of the widget: copy a link to the lesson in the
//! current state, or open a panel of iframe and custom-element snippets for it.
//!
//! The texts come from `experiment::Share`; this module only shows them and copies them. Where
//! the clipboard is not available (an insecure page, a refused permission) the text is selected
//! in its field instead, with a note saying how to copy it by hand.

use std::cell::RefCell;
use std::rc::Rc;

use experiment::{Controls, Share};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{Element, HtmlTextAreaElement};

use crate::Inner;
use crate::dom::Listener;

/// Fixed text only: the snippets are written into the fields as values, never as markup.
const MARKUP: &str = "<div class=\"share-tools\" role=\"group\" aria-label=\"Share this state\">\
<button type=\"button\" class=\"share-button share-copy-link\">Copy link to this state</button>\
<button type=\"button\" class=\"share-button share-toggle\" aria-expanded=\"false\" \
aria-controls=\"share-panel\">Embed this state</button>\
<span class=\"share-status\" role=\"status\"></span></div>\
<div class=\"share-panel\" id=\"share-panel\" hidden>\
<div class=\"share-item\"><label for=\"share-link\">Link to the lesson, opened in this state</label>\
<textarea id=\"share-link\" class=\"share-text\" rows=\"2\" readonly spellcheck=\"false\"></textarea>\
<button type=\"button\" class=\"share-button share-copy\" data-field=\"0\">Copy link</button></div>\
<div class=\"share-item\"><label for=\"share-iframe\">Iframe, for an LMS or any editor that \
removes scripts</label>\
<textarea id=\"share-iframe\" class=\"share-text\" rows=\"4\" readonly spellcheck=\"false\"></textarea>\
<button type=\"button\" class=\"share-button share-copy\" data-field=\"1\">Copy iframe</button></div>\
<div class=\"share-item\"><label for=\"share-element\">Script and element, for a page that \
allows scripts</label>\
<textarea id=\"share-element\" class=\"share-text\" rows=\"4\" readonly spellcheck=\"false\"></textarea>\
<button type=\"button\" class=\"share-button share-copy\" data-field=\"2\">Copy element</button></div>\
</div>";

const COPIED: [&str; 3] = [
    "Link copied.",
    "Iframe snippet copied.",
    "Element snippet copied.",
];

const COPY_BY_HAND: &str = "This page does not allow copying from a button. The text is selected \
below: press Ctrl+C (⌘C on a Mac) to copy it.";

/// The mounted controls.
pub(crate) struct ShareControls {
    site: String,
    panel: Element,
    toggle: Element,
    status: Element,
    /// The link, the iframe snippet and the element snippet.
    fields: [HtmlTextAreaElement; 3],
    /// The state the fields were last written for.
    shown_for: Option<Controls>,
    _listeners: Vec<Listener>,
}

/// Adds the controls at the end of `container`, with links into the site at `site`.
pub(crate) fn attach(
    inner: &Rc<RefCell<Inner>>,
    container: &Element,
    site: String,
) -> Result<(), JsValue> {
    container.insert_adjacent_html("beforeend", MARKUP)?;
    let one = |selector: &str| -> Result<Element, JsValue> {
        container
            .query_selector(selector)?
            .ok_or_else(|| JsValue::from_str("the share controls' markup is missing"))
    };
    let field = |id: &str| -> Result<HtmlTextAreaElement, JsValue> {
        Ok(one(&format!("#{id}"))?.unchecked_into())
    };
    let toggle = one(".share-toggle")?;
    let mut listeners = Vec::new();
    let copy_link = one(".share-copy-link")?;
    let weak = Rc::downgrade(inner);
    listeners.push(Listener::new(&copy_link, "click", move |_| {
        if let Some(inner) = weak.upgrade() {
            copy(&inner, 0);
        }
    })?);
    let weak = Rc::downgrade(inner);
    listeners.push(Listener::new(&toggle, "click", move |_| {
        let Some(inner) = weak.upgrade() else { return };
        let mut state = inner.borrow_mut();
        let controls = state.controls;
        if let Some(share) = state.share.as_mut() {
            let open = share.panel.has_attribute("hidden");
            share.set_open(open, &controls);
        }
    })?);
    let buttons = container.query_selector_all(".share-copy")?;
    for index in 0..buttons.length() {
        let Some(button) = buttons.item(index) else {
            continue;
        };
        let weak = Rc::downgrade(inner);
        let which = index as usize;
        listeners.push(Listener::new(&button, "click", move |_| {
            if let Some(inner) = weak.upgrade() {
                copy(&inner, which);
            }
        })?);
    }
    let share = ShareControls {
        site,
        panel: one(".share-panel")?,
        toggle,
        status: one(".share-status")?,
        fields: [
            field("share-link")?,
            field("share-iframe")?,
            field("share-element")?,
        ],
        shown_for: None,
        _listeners: listeners,
    };
    inner.borrow_mut().share = Some(share);
    Ok(())
}

impl ShareControls {
    /// Keeps the open panel's snippets in step with the state, and clears a "copied" note
    /// once the state it was about has changed.
    pub(crate) fn follow(&mut self, controls: &Controls) {
        if self.shown_for.is_some_and(|shown| shown != *controls) {
            self.status.set_text_content(None);
            if self.panel.has_attribute("hidden") {
                self.shown_for = None;
            } else {
                self.write(controls);
            }
        }
    }

    fn set_open(&mut self, open: bool, controls: &Controls) {
        if open {
            self.write(controls);
            let _ = self.panel.remove_attribute("hidden");
        } else {
            let _ = self.panel.set_attribute("hidden", "");
        }
        let _ = self
            .toggle
            .set_attribute("aria-expanded", if open { "true" } else { "false" });
    }

    fn write(&mut self, controls: &Controls) {
        let share = Share::new(&self.site, controls);
        for (field, text) in
            self.fields
                .iter()
                .zip([share.lesson_link, share.iframe, share.element])
        {
            field.set_value(&text);
        }
        self.shown_for = Some(*controls);
    }
}

/// Copies field `which` (0 link, 1 iframe, 2 element) for the current state.
///
/// No borrow of the widget's state is held while page code can run (the clipboard getter and
/// `writeText` may be the page's own, and focus events reach page listeners), so a listener
/// that reads `state` meanwhile cannot find it borrowed.
fn copy(inner: &Rc<RefCell<Inner>>, which: usize) {
    let (text, status) = {
        let mut state = inner.borrow_mut();
        let controls = state.controls;
        let Some(share) = state.share.as_mut() else {
            return;
        };
        share.write(&controls);
        share.status.set_text_content(None);
        (share.fields[which].value(), share.status.clone())
    };
    // Called through `Function`, whose calls report a throw as an `Err`: `navigator.clipboard`
    // is missing outside secure contexts and a page may replace it.
    let write = web_sys::window()
        .map(|window| window.navigator())
        .and_then(|navigator| js_sys::Reflect::get(&navigator, &"clipboard".into()).ok())
        .filter(JsValue::is_object)
        .and_then(|clipboard| {
            let write_text = js_sys::Reflect::get(&clipboard, &"writeText".into()).ok()?;
            let write_text = write_text.dyn_into::<js_sys::Function>().ok()?;
            write_text.call1(&clipboard, &text.into()).ok()
        })
        .and_then(|promise| promise.dyn_into::<js_sys::Promise>().ok());
    let Some(promise) = write else {
        copy_by_hand(inner, which);
        return;
    };
    // One pair of callbacks per copy, each freed once called; they hold the widget weakly,
    // so a widget removed before the clipboard answers is simply not updated.
    let copied = Closure::once_into_js(move |_: JsValue| {
        status.set_text_content(Some(COPIED[which]));
    });
    let weak = Rc::downgrade(inner);
    let refused = Closure::once_into_js(move |_: JsValue| {
        if let Some(inner) = weak.upgrade() {
            copy_by_hand(&inner, which);
        }
    });
    if let Ok(then) = js_sys::Reflect::get(&promise, &"then".into())
        .and_then(|then| then.dyn_into::<js_sys::Function>())
    {
        let _ = then.call2(&promise, &copied, &refused);
    }
}

/// Opens the panel with field `which` selected, and says how to copy it.
fn copy_by_hand(inner: &Rc<RefCell<Inner>>, which: usize) {
    let field = {
        let mut state = inner.borrow_mut();
        let controls = state.controls;
        let Some(share) = state.share.as_mut() else {
            return;
        };
        share.set_open(true, &controls);
        share.status.set_text_content(Some(COPY_BY_HAND));
        share.fields[which].clone()
    };
    let _ = field.focus();
    field.select();
}
