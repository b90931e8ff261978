//! One widget's behaviour without a browser: a session started from attributes, a URL and the
//! markup it takes over, driven by events by slot, checked by the edits it hands the page.

use experiment::input::ScreenMatrix;
use experiment::{
    ControlId, Effects, Field, Handle, MarkupOptions, PointerPhase, Preset, ReadoutKey, Session,
    Slot, StateErrorKind, markup,
};
use kinematics::DVec2;

/// The last text written to `slot` in the session's latest edits.
fn text(session: &Session, slot: Slot) -> Option<String> {
    session
        .unpacked_edits()
        .into_iter()
        .filter(|(at, operation, _)| *at == slot.index() && *operation == "t")
        .map(|(_, _, value)| value.to_owned())
        .next_back()
}

fn readout(session: &Session, key: ReadoutKey) -> Option<String> {
    text(session, Slot::Readout(key))
}

/// A session over markup rendered from `attributes`, as the site's pages have it.
fn hydrated(attributes: &[(&str, &str)], url: Option<&str>) -> Session {
    let rendered: Vec<String> = attributes
        .iter()
        .map(|(name, value)| {
            if value.is_empty() {
                (*name).to_owned()
            } else {
                format!("{name}={value}")
            }
        })
        .collect();
    Session::new(
        attributes,
        url,
        Some("https://example.org/lesson/"),
        Some(&rendered.join("&")),
    )
}

#[test]
fn markup_already_showing_the_state_gets_no_edits() {
    let mut session = hydrated(&[("q1", "30")], None);
    session.frame(0.0);
    assert!(session.edits().is_empty(), "{:?}", session.unpacked_edits());
}

#[test]
fn a_linked_state_wins_over_the_rendered_one_and_untouched_fields_stay_untouched() {
    let mut session = hydrated(&[("url-state", "")], Some("?dt=0.1&q1=30"));
    // The fields still show what the markup rendered: that is not a reader's input.
    let fields = [
        (Slot::Slider(ControlId::ShoulderAngle).index(), "0"),
        (Slot::Number(ControlId::ShoulderAngle).index(), "0"),
        (Slot::Number(ControlId::Duration).index(), "0.20"),
    ];
    session.adopt_fields(&fields);
    session.frame(0.0);
    assert_eq!(
        session.query(),
        "q1=30&q2=90&rate1=0.50&rate2=-0.50&dt=0.10"
    );
    assert_eq!(
        readout(&session, ReadoutKey::Error).as_deref(),
        Some("0.001250")
    );
}

#[test]
fn a_slider_moved_before_the_module_started_is_taken_over() {
    let mut session = hydrated(&[], None);
    let effects = session.adopt_fields(&[(Slot::Slider(ControlId::ElbowAngle).index(), "0")]);
    assert!(effects.contains(Effects::RENDER));
    session.frame(0.0);
    assert_eq!(
        readout(&session, ReadoutKey::Tip).as_deref(),
        Some("(2.000, 0.000)")
    );
    assert_eq!(
        readout(&session, ReadoutKey::Rank).as_deref(),
        Some("1 of 2")
    );
}

#[test]
fn the_templates_hidden_settings_are_not_mistaken_for_a_readers_input() {
    // The template renders every panel hidden and without values: a range input without one
    // sits at its midpoint, 0.90 m for a link length.
    let mut session = Session::new(&[("interactions", "all")], None, None, Some(""));
    let slider = Slot::SettingSlider(experiment::SettingId::UpperLength).index();
    session.adopt_fields(&[(slider, "0.9")]);
    session.frame(0.0);
    if !cfg!(feature = "interactions") {
        // Without them the link lengths are not part of the state, and their field is left be.
        assert!(
            session.state().iter().all(|(name, _)| *name != "l1"),
            "{:?}",
            session.state()
        );
        assert!(
            session
                .unpacked_edits()
                .iter()
                .all(|(at, ..)| *at != slider),
            "{:?}",
            session.unpacked_edits()
        );
        return;
    }
    assert!(
        session.state().contains(&("l1", 1.0)),
        "{:?}",
        session.state()
    );
    assert!(
        session
            .unpacked_edits()
            .contains(&(slider, "v", "1.000000")),
        "the setting's field gets its value"
    );
}

#[test]
fn a_preset_asks_for_a_frame_and_fires_change_after_it() {
    let mut session = hydrated(&[], None);
    session.frame(0.0);
    let effects = session.click(Slot::Preset(Preset::Folded).index());
    assert!(effects.contains(Effects::RENDER), "{effects:?}");
    let effects = session.frame(16.0);
    assert!(effects.contains(Effects::CHANGE));
    assert_eq!(
        readout(&session, ReadoutKey::Tip).as_deref(),
        Some("(0.000, 0.000)")
    );
    let pressed: Vec<(u16, String)> = session
        .unpacked_edits()
        .into_iter()
        .filter(|(_, operation, _)| *operation == "aaria-pressed")
        .map(|(slot, _, value)| (slot, value.to_owned()))
        .collect();
    assert!(pressed.contains(&(Slot::Preset(Preset::Folded).index(), "true".to_owned())));
    assert!(pressed.contains(&(
        Slot::Preset(Preset::WorkedExample).index(),
        "false".to_owned()
    )));
}

#[test]
fn a_field_being_typed_in_is_left_alone_and_a_refused_entry_is_put_back() {
    let mut session = hydrated(&[], None);
    session.frame(0.0);
    let number = Slot::Number(ControlId::ShoulderRate).index();
    session.input(number, "0.2");
    session.frame(16.0);
    assert!(
        !session
            .unpacked_edits()
            .iter()
            .any(|(slot, operation, _)| *slot == number && *operation == "v"),
        "the field under the reader's fingers is not rewritten"
    );
    assert_eq!(
        readout(&session, ReadoutKey::Shoulder).as_deref(),
        Some("(-0.200, 0.200)")
    );
    let effects = session.commit(number, "fast");
    assert!(effects.contains(Effects::WARN));
    session.frame(32.0);
    let edits = session.unpacked_edits();
    assert!(
        edits.contains(&(number, "v", "0.50")),
        "the value from before the edit comes back: {edits:?}"
    );
    assert!(
        text(&session, Slot::Notice)
            .is_some_and(|notice| notice.contains("“fast” is not a number")),
        "{edits:?}"
    );
}

#[test]
fn the_live_region_speaks_once_a_change_settles_not_on_load() {
    let mut session = hydrated(&[], None);
    let effects = session.frame(0.0);
    assert!(!effects.contains(Effects::ANNOUNCE_LATER));
    session.input(Slot::Slider(ControlId::ElbowAngle).index(), "0");
    let effects = session.frame(16.0);
    assert!(effects.contains(Effects::ANNOUNCE_LATER));
    session.announce();
    assert_eq!(
        text(&session, Slot::Live).as_deref(),
        Some("Tip velocity (0.000, 0.500) metres per second, speed 0.500, rank 1 of 2.")
    );
    session.announce();
    assert!(session.edits().is_empty(), "said once");
}

#[test]
fn the_plots_descriptions_catch_up_once_a_change_settles() {
    let arm = Slot::Description(experiment::PlotKey::Arm);
    let mut session = hydrated(&[], None);
    session.frame(0.0);
    session.input(Slot::Slider(ControlId::ElbowAngle).index(), "0");
    let effects = session.frame(16.0);
    // The frame of a change draws the plots and leaves their descriptions to the timer.
    assert_eq!(
        readout(&session, ReadoutKey::Tip).as_deref(),
        Some("(2.000, 0.000)")
    );
    assert_eq!(text(&session, arm), None);
    assert!(effects.contains(Effects::ANNOUNCE_LATER));
    session.announce();
    let description = text(&session, arm).expect("the arm plot's description is written");
    assert!(
        description.contains("tip at (2.000, 0.000)"),
        "{description}"
    );
    session.announce();
    assert!(session.edits().is_empty(), "written once");
}

#[test]
fn a_first_frame_in_another_state_than_the_markup_writes_its_descriptions_at_once() {
    let arm = Slot::Description(experiment::PlotKey::Arm);
    let mut session = hydrated(&[("url-state", "")], Some("?q2=0"));
    session.frame(0.0);
    let description = text(&session, arm).expect("written on the first frame");
    assert!(
        description.contains("tip at (2.000, 0.000)"),
        "{description}"
    );
}

#[test]
fn the_markup_carries_each_plots_description() {
    // A session takes the rendered descriptions as written, so markup without them would leave
    // the plots undescribed until the first change had settled.
    let options = MarkupOptions {
        stylesheets: None,
        share: false,
        all_parts: false,
    };
    let html = markup(&[], &options).expect("renders");
    for (key, says) in [
        ("arm", "tip at (1.000, 1.000)"),
        ("velocity", "speed 0.500 m/s"),
        ("convergence", "the local slope is 2.00"),
        ("detail", "4.999 mm (0.004999 m)"),
    ] {
        let at = html
            .find(&format!("id=\"description-{key}\""))
            .unwrap_or_else(|| panic!("no description element for {key}"));
        let text = &html[at..];
        let text = &text[text.find('>').expect("opened") + 1..text.find("</p>").expect("closed")];
        assert!(text.contains(says), "{key}: {text}");
    }
}

#[test]
fn copying_a_link_falls_back_to_a_selected_field_where_the_page_refuses() {
    let mut session = hydrated(&[], None);
    session.frame(0.0);
    let effects = session.click(Slot::ShareCopyLink.index());
    assert!(effects.contains(Effects::COPY));
    assert_eq!(
        session.copy_text(),
        "https://example.org/lesson/index.html?q1=0&q2=90&rate1=0.50&rate2=-0.50&dt=0.20#experiment"
    );
    let effects = session.copied(false);
    assert!(effects.contains(Effects::SELECT));
    assert_eq!(session.selected_field(), Slot::ShareField(0).index());
    session.frame(16.0);
    let edits = session.unpacked_edits();
    assert!(
        edits.contains(&(Slot::SharePanel.index(), "rhidden", "")),
        "{edits:?}"
    );
    assert!(
        edits.iter().any(
            |(slot, operation, value)| *slot == Slot::ShareField(0).index()
                && *operation == "v"
                && value.contains("q1=0&q2=90")
        ),
        "{edits:?}"
    );
}

#[test]
fn dragging_the_tip_handle_moves_the_arm_by_inverse_kinematics() {
    let mut session = hydrated(&[("interactions", "all")], None);
    session.frame(0.0);
    let analysis = session.last().expect("a frame was drawn").0;
    let screen = ScreenMatrix {
        a: 2.0,
        b: 0.0,
        c: 0.0,
        d: 2.0,
        e: 0.0,
        f: 0.0,
    };
    // Press on the tip itself (two screen pixels per user unit), then move it to (1.2, 0.5) m.
    let spot = analysis.handles[Handle::Tip.index()];
    let on_screen = |data: DVec2| spot.frame.to_px(data) * 2.0;
    let slot = Slot::Handle(Handle::Tip).index();
    let effects = session.pointer(slot, PointerPhase::Down, 7, on_screen(spot.centre), screen);
    if cfg!(feature = "interactions") {
        assert!(effects.contains(Effects::CAPTURE | Effects::PREVENT_DEFAULT));
        session.pointer(
            slot,
            PointerPhase::Move,
            7,
            on_screen(DVec2::new(1.2, 0.5)),
            screen,
        );
        session.pointer(
            slot,
            PointerPhase::Move,
            8,
            on_screen(DVec2::new(0.0, 2.0)),
            screen,
        );
        session.pointer(slot, PointerPhase::Up, 7, on_screen(DVec2::ZERO), screen);
        session.frame(16.0);
        assert_eq!(
            readout(&session, ReadoutKey::Tip).as_deref(),
            Some("(1.200, 0.500)")
        );
    }
}

#[test]
fn a_state_object_sets_what_it_names_or_is_refused_whole() {
    let mut session = hydrated(&[], None);
    session.frame(0.0);
    let refused = session.set_state(&[
        ("q2".to_owned(), Field::Number(0.0)),
        ("dt".to_owned(), Field::Text("soon".to_owned())),
    ]);
    let error = refused.expect_err("a string for dt is refused");
    assert_eq!(
        (error.kind, error.key.as_str()),
        (StateErrorKind::Type, "dt")
    );
    session.frame(16.0);
    assert_eq!(
        session.query(),
        "q1=0&q2=90&rate1=0.50&rate2=-0.50&dt=0.20",
        "nothing of a refused object applies"
    );

    let effects = session
        .set_state(&[("q2".to_owned(), Field::Number(0.0))])
        .expect("accepted");
    assert!(effects.contains(Effects::RENDER));
    session.frame(32.0);
    assert_eq!(session.query(), "q1=0&q2=0&rate1=0.50&rate2=-0.50&dt=0.20");
    assert_eq!(session.state()[1], ("q2", 0.0));
    assert_eq!(
        readout(&session, ReadoutKey::Tip).as_deref(),
        Some("(2.000, 0.000)")
    );
    let figures = session.figures().expect("figures");
    assert_eq!((figures.rank, figures.determinant), (1, 0.0));
}

#[test]
fn the_markup_has_every_slot_the_walk_writes_once() {
    let options = MarkupOptions {
        stylesheets: Some("css/"),
        share: true,
        all_parts: true,
    };
    let html = markup(&[("interactions", "all")], &options).expect("renders");
    let mut slots: Vec<u16> = html
        .match_indices("data-slot=\"")
        .map(|(at, _)| {
            let rest = &html[at + 11..];
            rest[..rest.find('"').expect("closed")]
                .parse()
                .expect("a number")
        })
        .collect();
    let count = slots.len();
    slots.sort_unstable();
    slots.dedup();
    assert_eq!(slots.len(), count, "a slot is rendered twice");
    let mut session = Session::new(
        &[("interactions", "all")],
        None,
        Some("https://x.org/"),
        None,
    );
    session.set_attribute("interactions", Some("all"));
    session.frame(0.0);
    for (slot, _, _) in session.unpacked_edits() {
        assert!(
            slots.binary_search(&slot).is_ok(),
            "the walk writes slot {slot} ({:?}), which the markup does not render",
            Slot::from_index(slot)
        );
    }
}

#[test]
fn every_styleable_part_is_listed_and_every_listed_part_is_rendered() {
    let options = MarkupOptions {
        stylesheets: None,
        share: true,
        all_parts: true,
    };
    let html = markup(&[("interactions", "all")], &options).expect("renders");
    let mut rendered: Vec<&str> = html
        .match_indices(" part=\"")
        .flat_map(|(at, _)| {
            let rest = &html[at + 7..];
            rest[..rest.find('"').expect("closed")].split(' ')
        })
        .collect();
    rendered.sort_unstable();
    rendered.dedup();
    let mut listed: Vec<&str> = experiment::view::markup::CSS_PARTS
        .iter()
        .map(|(name, _)| *name)
        .collect();
    listed.sort_unstable();
    assert_eq!(rendered, listed);
}

#[test]
fn a_short_step_is_shown_to_the_precision_it_was_given() {
    let mut session = hydrated(&[], None);
    session.frame(0.0);
    session
        .set_state(&[("dt".to_owned(), Field::Number(0.025))])
        .expect("accepted");
    session.frame(16.0);
    let texts: Vec<String> = session
        .unpacked_edits()
        .into_iter()
        .map(|(_, _, value)| value.to_owned())
        .collect();
    assert!(
        texts.iter().all(|text| !text.contains("0.03 s")),
        "0.025 s rounded somewhere: {texts:?}"
    );
    assert!(
        texts.iter().any(|text| text.contains("0.025")),
        "0.025 s shown somewhere: {texts:?}"
    );
}

#[test]
// The interactions' keys: without the feature none is part of a state (see `without_interactions`).
#[cfg(feature = "interactions")]
fn the_state_lists_its_keys_by_the_registrys_names_and_order() {
    let mut session = Session::new(&[("interactions", "all")], None, None, None);
    let names = |session: &Session| -> Vec<&'static str> {
        session.state().into_iter().map(|(name, _)| name).collect()
    };
    let registry: Vec<&str> = experiment::StateKey::ALL
        .into_iter()
        .map(|key| key.name())
        .filter(|name| *name != "preset")
        .collect();
    // No velocity is requested yet, so its two keys are absent and the rest keep their order.
    let without_request: Vec<&str> = registry
        .iter()
        .copied()
        .filter(|name| !["vx", "vy"].contains(name))
        .collect();
    assert_eq!(names(&session), without_request);
    let request = [
        ("vx".to_owned(), Field::Number(0.25)),
        ("vy".to_owned(), Field::Number(-0.5)),
    ];
    session.set_state(&request).unwrap();
    assert_eq!(names(&session), registry);
    let state = session.state();
    assert!(
        state.contains(&("vx", 0.25)) && state.contains(&("vy", -0.5)),
        "{state:?}"
    );
}

/// The view model as the light module builds it, without the interactions. In the browser an
/// element that asks for an interaction gets the full module; this is a page that loads the light
/// one regardless. Asked for all of them, the element draws, answers and records what an element
/// asked for none does, through every slot of the interactions' panels, and refuses their keys.
#[test]
#[cfg(not(feature = "interactions"))]
fn without_interactions() {
    use experiment::{Action, SettingId};
    let mut asked = Session::new(&[("interactions", "all")], None, None, None);
    let mut plain = Session::new(&[], None, None, None);
    let settings = [
        SettingId::UpperLength,
        SettingId::ForeLength,
        SettingId::Damping,
    ];
    let fields: Vec<(u16, &str)> = settings
        .iter()
        .flat_map(|&id| {
            [
                (Slot::SettingSlider(id).index(), "0.6"),
                (Slot::SettingNumber(id).index(), "0.6"),
            ]
        })
        .collect();
    // What a reader or the page does to the element, one step at a time.
    type Step<'a> = Box<dyn Fn(&mut Session) -> Effects + 'a>;
    let mut steps: Vec<Step<'_>> = vec![
        Box::new(|session| session.frame(0.0)),
        Box::new(|session| session.adopt_fields(&fields)),
    ];
    for &(slot, _) in &fields {
        steps.push(Box::new(move |session| session.input(slot, "0.7")));
        steps.push(Box::new(move |session| session.commit(slot, "0.8")));
    }
    for action in Action::ALL {
        steps.push(Box::new(move |session| {
            session.click(Slot::Action(action).index())
        }));
    }
    for (step, run) in steps.iter().enumerate() {
        assert_eq!(run(&mut asked), run(&mut plain), "step {step}");
        asked.frame(0.0);
        plain.frame(0.0);
        assert_eq!(
            asked.unpacked_edits(),
            plain.unpacked_edits(),
            "step {step}"
        );
    }
    let names: Vec<&str> = asked.state().into_iter().map(|(name, _)| name).collect();
    assert_eq!(names, ["q1", "q2", "rate1", "rate2", "dt"]);
    for key in ["l1", "l2", "damping", "tx", "ty", "vx", "vy"] {
        let refused = asked
            .set_state(&[(key.to_owned(), Field::Number(0.5))])
            .expect_err("refused");
        assert_eq!(
            (refused.kind, refused.key.as_str()),
            (StateErrorKind::Type, key)
        );
    }
    assert_eq!(asked.state(), plain.state());
}
