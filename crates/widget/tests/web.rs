//! Browser tests for the widget, run by `cargo xtask test` in headless Chromium:
//! the widget mounts in a real DOM and input events update what it shows.
#![cfg(target_arch = "wasm32")]

use wasm_bindgen::JsCast;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};
use web_sys::{Element, HtmlElement, HtmlInputElement, ShadowRoot};

wasm_bindgen_test_configure!(run_in_browser);

/// A host element in the page with an open shadow root, as the custom element makes.
fn host_with_shadow_root() -> (HtmlElement, ShadowRoot) {
    let document = web_sys::window()
        .and_then(|window| window.document())
        .expect("a document");
    let host: HtmlElement = document
        .create_element("div")
        .expect("a div")
        .unchecked_into();
    document
        .body()
        .expect("a body")
        .append_child(&host)
        .expect("append the host");
    let init = js_sys::Object::new();
    js_sys::Reflect::set(&init, &"mode".into(), &"open".into()).expect("set mode");
    let attach: js_sys::Function = js_sys::Reflect::get(&host, &"attachShadow".into())
        .expect("attachShadow")
        .unchecked_into();
    let root = attach
        .call1(&host, &init)
        .expect("attach a shadow root")
        .unchecked_into();
    (host, root)
}

fn text(root: &ShadowRoot, selector: &str) -> String {
    let element: Element = root
        .query_selector(selector)
        .expect("a selector")
        .expect(selector);
    element.text_content().unwrap_or_default()
}

#[wasm_bindgen_test]
fn mounts_with_the_worked_example() {
    let (host, root) = host_with_shadow_root();
    let _widget = widget::Widget::new(host, root.clone(), None).expect("the widget mounts");
    assert_eq!(text(&root, "span[data-readout=tip]"), "(1.000, 1.000)");
    assert_eq!(text(&root, "span[data-readout=velocity]"), "(0.000, 0.500)");
    assert_eq!(text(&root, "td[data-readout=j11]"), "-1.000");
    assert_eq!(text(&root, "span[data-readout=error]"), "0.004999");
}

#[wasm_bindgen_test]
fn an_input_event_on_a_slider_updates_the_readouts() {
    let (host, root) = host_with_shadow_root();
    let widget = widget::Widget::new(host, root.clone(), None).expect("the widget mounts");
    let slider: HtmlInputElement = root
        .query_selector("input[name=q2]")
        .expect("a selector")
        .expect("the elbow slider")
        .unchecked_into();
    slider.set_value("0");
    let event = web_sys::Event::new("input").expect("an input event");
    slider.dispatch_event(&event).expect("dispatch");
    widget.render_now();
    assert_eq!(text(&root, "span[data-readout=tip]"), "(2.000, 0.000)");
    assert_eq!(text(&root, "span[data-readout=rank]"), "1 of 2");
    assert_eq!(text(&root, "span[data-readout=determinant]"), "0.000");
}
