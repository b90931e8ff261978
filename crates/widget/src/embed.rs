//! What the iframe embed page adds: state from the page's URL, and the
//! height posted to the parent page so its snippet can size the iframe.

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;
use web_sys::{HtmlElement, ResizeObserver};

/// The message type the parent page listens for.
pub(crate) const HEIGHT_MESSAGE: &str = "jacobian-arm:height";

/// The page URL's query without its `?`, when the host opts in with `url-state`.
pub(crate) fn url_query(host: &HtmlElement) -> Option<String> {
    if !host.has_attribute("url-state") {
        return None;
    }
    let search = web_sys::window()?.location().search().ok()?;
    Some(search.trim_start_matches('?').to_owned())
}

/// Posts the document's height to the parent window whenever the widget
/// resizes, when the host has `post-height` and the page is framed.
pub(crate) struct HeightReporter {
    observer: ResizeObserver,
    _callback: Closure<dyn FnMut(js_sys::Array, ResizeObserver)>,
}

impl HeightReporter {
    pub(crate) fn start(host: &HtmlElement) -> Result<Option<HeightReporter>, JsValue> {
        if !host.has_attribute("post-height") {
            return Ok(None);
        }
        let Some(window) = web_sys::window() else {
            return Ok(None);
        };
        let parent = match window.parent()? {
            Some(parent) if !js_sys::Object::is(&parent, &window) => parent,
            _ => return Ok(None),
        };
        let callback = Closure::<dyn FnMut(js_sys::Array, ResizeObserver)>::new(move |_, _| {
            // The root element's own height, not its scroll height: that never
            // drops below the frame's current height, so a frame once made tall
            // could never shrink again.
            let Some(root) = web_sys::window()
                .and_then(|window| window.document())
                .and_then(|document| document.document_element())
                .and_then(|root| root.dyn_into::<HtmlElement>().ok())
            else {
                return;
            };
            let document_height = root.offset_height();
            let message = js_sys::Object::new();
            let _ = js_sys::Reflect::set(&message, &"type".into(), &HEIGHT_MESSAGE.into());
            let _ =
                js_sys::Reflect::set(&message, &"height".into(), &JsValue::from(document_height));
            let _ = parent.post_message(&message, "*");
        });
        let observer = ResizeObserver::new(callback.as_ref().unchecked_ref())?;
        // Watching the whole document also catches changes outside the widget.
        match document_root() {
            Some(root) => observer.observe(&root),
            None => observer.observe(host),
        }
        Ok(Some(HeightReporter {
            observer,
            _callback: callback,
        }))
    }
}

impl Drop for HeightReporter {
    fn drop(&mut self) {
        self.observer.disconnect();
    }
}

fn document_root() -> Option<web_sys::Element> {
    web_sys::window()?.document()?.document_element()
}
