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

/// The module's allocator (power-of-two free lists) keeps every block's bytes
/// apart and intact through growth, shrinking and reuse, at any alignment.
#[wasm_bindgen_test]
fn allocator_keeps_blocks_intact_through_reuse_and_growth() {
    let mut kept: Vec<Vec<u8>> = Vec::new();
    for round in 0..200usize {
        let size = (round * 37) % 5000 + 1;
        let mut block = vec![(round % 251) as u8; size];
        // Grow past several size classes and a page, one byte at a time at first.
        for _ in 0..(round % 7) * 300 {
            block.push((round % 251) as u8);
        }
        if round % 3 == 0 {
            block.shrink_to_fit();
        }
        kept.push(block);
        // Free every other block now and then, so later ones reuse their space.
        if round % 10 == 9 {
            let mut index = 0;
            kept.retain(|_| {
                index += 1;
                index % 2 == 0
            });
        }
    }
    for block in &kept {
        let first = block[0];
        assert!(
            block.iter().all(|&byte| byte == first),
            "a block was overwritten"
        );
    }
    // Alignments beyond a page are refused rather than served misaligned.
    let huge = std::alloc::Layout::from_size_align(16, 1 << 17).expect("a layout");
    // SAFETY: a valid, non-zero layout; the null result is only compared.
    #[allow(unsafe_code)]
    let refused = unsafe { std::alloc::alloc(huge) }.is_null();
    assert!(refused, "an alignment of 128 KiB is refused");
    let big = vec![7u64; 300_000];
    assert!(big.iter().all(|&value| value == 7));
    #[repr(align(4096))]
    struct PageAligned([u8; 64]);
    let aligned = Box::new(PageAligned([1; 64]));
    assert_eq!(std::ptr::from_ref(&*aligned) as usize % 4096, 0);
    assert_eq!(aligned.0[63], 1);
}

/// Trigonometry in the module comes from the browser's `Math`, and gives the
/// correctly rounded values libm gives.
#[wasm_bindgen_test]
fn transcendental_functions_match_known_values() {
    assert_eq!(std::hint::black_box(0.0f64).sin(), 0.0);
    assert!((std::hint::black_box(std::f64::consts::FRAC_PI_6).sin() - 0.5).abs() < 1e-15);
    assert!((std::hint::black_box(std::f64::consts::FRAC_PI_3).cos() - 0.5).abs() < 1e-15);
    assert_eq!(
        std::hint::black_box(1.0f64).atan2(1.0),
        std::f64::consts::FRAC_PI_4
    );
    assert_eq!(std::hint::black_box(-1.0f64).acos(), std::f64::consts::PI);
    assert_eq!(std::hint::black_box(1000.0f64).log10(), 3.0);
    assert_eq!(std::hint::black_box(1.0f64).ln(), 0.0);
    assert!((std::hint::black_box(std::f64::consts::E).ln() - 1.0).abs() < 1e-15);
    assert_eq!(std::hint::black_box(3.0f64).hypot(4.0), 5.0);
    assert_eq!(std::hint::black_box(10.0f64).powf(-3.0), 0.001);
    // A huge argument needs the careful reduction libm would have carried.
    assert!((std::hint::black_box(1e22f64).sin() - (-0.852_200_849_767_188_8)).abs() < 1e-15);
}
