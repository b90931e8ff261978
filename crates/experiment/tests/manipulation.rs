//! The interactions as a reader meets them: dragging the tip and the elbow,
//! points out of reach, the elbow kept on its branch, a requested velocity at
//! full rank, near and at a singularity, damping, the gradient view with the
//! lesson's figures (§7), a step down the gradient, and unequal links.

use experiment::plot::Mark;
use experiment::state::{
    self as manipulation, Hold, drag_elbow, drag_request, drag_target, drag_tip, mirror_elbow,
    nudge_tip, settle, step_down_gradient,
};
use experiment::{
    ControlId, Controls, Interaction, Interactions, Manipulation, PLOTS, Preset, Scene, SettingId,
    ViewOptions, view_with,
};
use kinematics::{DVec2, Reach};

fn options(manipulation: Manipulation) -> ViewOptions {
    let mut options = ViewOptions::default();
    options.manipulation = manipulation;
    options
}

fn all() -> Manipulation {
    Manipulation::with_interactions(Interactions::ALL)
}

fn scene_of(controls: &Controls, manipulation: &Manipulation) -> Scene {
    view_with(controls, &options(*manipulation)).expect("a valid state")
}

fn extra<'a>(scene: &'a Scene, key: &str) -> &'a str {
    scene
        .panels
        .readout(key)
        .unwrap_or_else(|| panic!("no readout {key}"))
}

fn mark<'a>(scene: &'a Scene, plot: &str, key: &str) -> &'a Mark {
    let index = PLOTS
        .iter()
        .position(|spec| spec.key.name() == plot)
        .unwrap();
    scene.plots[index]
        .all_marks()
        .find(|mark| mark.key == key)
        .unwrap_or_else(|| panic!("no mark {key}"))
}

fn handle<'a>(scene: &'a Scene, key: &str) -> &'a experiment::view::panels::HandleView {
    scene
        .panels
        .handles
        .iter()
        .find(|handle| handle.handle.name() == key)
        .unwrap_or_else(|| panic!("no handle {key}"))
}

fn attr(mark: &Mark, name: &str) -> f64 {
    let text = &mark.attrs().find(|(n, _)| *n == name).unwrap().1;
    text.parse().unwrap()
}

fn angles(controls: &Controls) -> (f64, f64) {
    (
        controls.get(ControlId::ShoulderAngle),
        controls.get(ControlId::ElbowAngle),
    )
}

#[test]
fn dragging_the_tip_puts_it_under_the_pointer() {
    let state = all();
    let moved = drag_tip(&Controls::default(), &state, DVec2::new(1.234, 0.871)).unwrap();
    assert_eq!(moved.reach, Reach::Reached);
    let scene = scene_of(&moved.controls, &moved.manipulation);
    // The point is rounded to the centimetre grid, then reached exactly.
    assert_eq!(scene.readout("tip"), Some("(1.230, 0.870)"));
    let (q1, q2) = angles(&moved.controls);
    assert!(q2 > 0.0, "the elbow stays bent counter-clockwise: {q2}");
    // q₂ from the law of cosines: cos q₂ = (1.23² + 0.87² − 2) / 2.
    let expected_q2 = ((1.23_f64.powi(2) + 0.87_f64.powi(2) - 2.0) / 2.0)
        .acos()
        .to_degrees();
    assert!((q2 - expected_q2).abs() < 1e-9, "{q2} vs {expected_q2}");
    assert!(q1 < 0.0, "the shoulder turns below the axis: {q1}");
    assert_eq!(scene.readout("rank"), Some("2 of 2"));
    assert!(scene.panels.notes[0].starts_with("Drag the tip"));
    // The tip mark, and the handle laid over it, are where the plot's frame puts the point.
    let analysis = experiment::analyse_with(&moved.controls, &options(moved.manipulation)).unwrap();
    let at = analysis.frames.arm.to_px(DVec2::new(1.23, 0.87));
    let tip = mark(&scene, "arm", "tip");
    assert!((attr(tip, "cx") - at.x).abs() < 0.01);
    assert!((attr(tip, "cy") - at.y).abs() < 0.01);
    let handle = handle(&scene, "tip");
    assert_eq!(handle.left, format!("{:.3}%", at.x / 3.2));
    assert_eq!(handle.top, format!("{:.3}%", at.y / 3.2));
    assert!(
        handle.label.starts_with("Arm tip at (1.230, 0.870) m"),
        "{}",
        handle.label
    );
    assert!(handle.shown);
    let without_drag = Manipulation::with_interactions(Interactions::from_list("gradient"));
    let hidden = scene_of(&moved.controls, &without_drag);
    assert!(
        !hidden.panels.handles[2].shown,
        "no tip handle without drag-arm"
    );
}

#[test]
fn the_frame_maps_pointer_positions_back_to_data() {
    let analysis = experiment::analyse(&Controls::default()).unwrap();
    for frame in [analysis.frames.arm, analysis.frames.velocity] {
        for point in [DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(-2.2, 0.4)] {
            let back = frame.to_data(frame.to_px(point));
            assert!((back - point).length() < 1e-12, "{point} → {back}");
        }
    }
}

#[test]
fn a_point_beyond_reach_holds_the_tip_on_the_circle_with_a_note() {
    let state = all();
    let moved = drag_tip(&Controls::default(), &state, DVec2::new(3.0, 4.0)).unwrap();
    assert_eq!(moved.reach, Reach::BeyondOuter);
    let scene = scene_of(&moved.controls, &moved.manipulation);
    assert_eq!(scene.readout("tip"), Some("(1.200, 1.600)"));
    assert_eq!(moved.controls.get(ControlId::ElbowAngle), 0.0);
    assert_eq!(scene.readout("rank"), Some("1 of 2"));
    assert_eq!(scene.readout("determinant"), Some("0.000"));
    let note = &scene.panels.notes[0];
    assert!(
        note.contains("(3.000, 4.000) m is beyond the arm's reach of 2.00 m"),
        "{note}"
    );
    assert!(note.contains("held on the outer circle"), "{note}");
    assert!(note.contains("(1.200, 1.600) m: rank 1 of 2"), "{note}");
    assert!(scene.status.starts_with("Rank 1"), "{}", scene.status);
    // Once the angles are changed another way the note goes.
    let later = moved.controls.with(ControlId::ElbowAngle, 10.0).0;
    assert!(scene_note(&later, &moved.manipulation).starts_with("Drag the tip"));
}

fn scene_note(controls: &Controls, manipulation: &Manipulation) -> String {
    scene_of(controls, manipulation).panels.notes[0].clone()
}

#[test]
fn a_drag_through_the_straight_arm_keeps_the_elbow_bend() {
    for start_q2 in [90.0, -90.0] {
        let controls = Controls::default().with(ControlId::ElbowAngle, start_q2).0;
        let mut state = Manipulation::default();
        let out = drag_tip(&controls, &state, DVec2::new(2.5, 0.3)).unwrap();
        assert_eq!(out.controls.get(ControlId::ElbowAngle), 0.0);
        state = out.manipulation;
        let back = drag_tip(&out.controls, &state, DVec2::new(1.2, 0.9)).unwrap();
        let q2 = back.controls.get(ControlId::ElbowAngle);
        assert_eq!(
            q2.signum(),
            start_q2.signum(),
            "from {start_q2}° back to {q2}°"
        );
    }
}

#[test]
fn the_keyboard_nudges_the_tip_and_turns_the_shoulder() {
    let state = Manipulation::default();
    let right = nudge_tip(&Controls::default(), &state, DVec2::X).unwrap();
    assert_eq!(
        scene_of(&right.controls, &state).readout("tip"),
        Some("(1.050, 1.000)")
    );
    let up = nudge_tip(&right.controls, &right.manipulation, DVec2::Y).unwrap();
    assert_eq!(
        scene_of(&up.controls, &state).readout("tip"),
        Some("(1.050, 1.050)")
    );
    // Pressing on past the reach holds the tip on the circle, along the ray to
    // the point asked for, and pressing back returns step by step.
    let mut controls = Controls::default();
    let mut manipulation = state;
    for _ in 0..30 {
        let moved = nudge_tip(&controls, &manipulation, DVec2::X).unwrap();
        controls = moved.controls;
        manipulation = moved.manipulation;
    }
    assert_eq!(
        scene_of(&controls, &manipulation).readout("tip"),
        Some("(1.857, 0.743)")
    );
    assert_eq!(
        manipulation.hold(&controls).map(|hold| hold.asked),
        Some(DVec2::new(2.5, 1.0))
    );
    let back = nudge_tip(&controls, &manipulation, -DVec2::X).unwrap();
    assert_eq!(
        back.manipulation
            .hold(&back.controls)
            .map(|hold: Hold| hold.asked.x),
        Some(2.45)
    );

    let turned = manipulation::nudge_elbow(&Controls::default(), 1.0);
    assert_eq!(turned.get(ControlId::ShoulderAngle), 1.0);
    let wrapped = manipulation::nudge_elbow(
        &Controls::default().with(ControlId::ShoulderAngle, 180.0).0,
        1.0,
    );
    assert_eq!(wrapped.get(ControlId::ShoulderAngle), -179.0);
}

#[test]
fn dragging_the_elbow_turns_the_shoulder_alone() {
    let controls = drag_elbow(&Controls::default(), DVec2::new(0.0, 0.7));
    assert_eq!(angles(&controls), (90.0, 90.0));
    let scene = scene_of(&controls, &Manipulation::default());
    assert_eq!(scene.readout("tip"), Some("(-1.000, 1.000)"));
    assert_eq!(
        drag_elbow(&controls, DVec2::ZERO),
        controls,
        "no direction, no change"
    );
}

#[test]
fn mirroring_the_elbow_keeps_the_tip() {
    let mirrored = mirror_elbow(&Controls::default(), &all()).unwrap();
    assert_eq!(angles(&mirrored.controls), (90.0, -90.0));
    let scene = scene_of(&mirrored.controls, &mirrored.manipulation);
    assert_eq!(scene.readout("tip"), Some("(1.000, 1.000)"));
    assert_eq!(extra(&scene, "elbow-bend"), "clockwise (q₂ < 0)");
}

#[test]
fn a_request_at_full_rank_is_met_exactly() {
    let state = drag_request(&all(), DVec2::new(0.02, 0.49));
    let (controls, settled) = settle(&Controls::default(), &state);
    // The request snaps to (0, 0.5) m/s, the worked example's velocity.
    assert_eq!(controls.get(ControlId::ShoulderRate), 0.5);
    assert_eq!(controls.get(ControlId::ElbowRate), -0.5);
    let scene = scene_of(&controls, &settled);
    assert_eq!(extra(&scene, "request"), "(0.000, 0.500)");
    assert_eq!(extra(&scene, "rates-exact"), "(0.500, -0.500)");
    assert_eq!(extra(&scene, "rates-pinv"), "(0.500, -0.500)");
    assert_eq!(extra(&scene, "rates-applied"), "(0.500, -0.500)");
    assert_eq!(extra(&scene, "unreachable"), "(0.000, 0.000)");
    assert_eq!(scene.readout("velocity"), Some("(0.000, 0.500)"));
    assert!(scene.panels.notes[1].starts_with("J is invertible"));
    assert!(!scene.panels.rates_scaled);
    // Any request round-trips: the rates set produce it.
    for velocity in [
        DVec2::new(-0.3, 0.2),
        DVec2::new(0.45, -0.1),
        DVec2::new(0.0, -0.35),
    ] {
        let state = drag_request(&all(), velocity);
        let (controls, settled) = settle(&Controls::default(), &state);
        let scene = scene_of(&controls, &settled);
        assert_eq!(scene.readout("velocity").unwrap(), extra(&scene, "request"));
    }
}

#[test]
fn near_a_singularity_the_rates_blow_up_and_are_scaled_to_fit() {
    let near = Controls::default().with(ControlId::ElbowAngle, 1.0).0;
    let state = drag_request(&all(), DVec2::new(-1.0, 0.0));
    let (controls, settled) = settle(&near, &state);
    let scene = scene_of(&controls, &settled);
    assert_eq!(extra(&scene, "rates-exact"), "(-57.290, 114.589)");
    assert!(scene.panels.rates_scaled);
    let (rate1, rate2) = (
        controls.get(ControlId::ShoulderRate),
        controls.get(ControlId::ElbowRate),
    );
    assert!(
        (rate2 - 2.0).abs() < 1e-12,
        "the larger rate is at the limit: {rate2}"
    );
    assert!(
        (rate1 / rate2 + 0.5).abs() < 1e-3,
        "the ratio is kept: {rate1} {rate2}"
    );
    let note = &scene.panels.notes[1];
    assert!(note.contains("beyond the sliders' ±2.00 rad/s"), "{note}");
    assert!(note.contains("scaled by 0.017"), "{note}");
    // Scaled rates still move the tip the requested way, slowly.
    assert_eq!(scene.readout("velocity"), Some("(-0.017, 0.000)"));
}

#[test]
fn at_the_straight_arm_the_lost_direction_cannot_be_requested() {
    let straight = Preset::Straight.controls();
    let state = drag_request(&all(), DVec2::new(1.0, 0.0));
    let (controls, settled) = settle(&straight, &state);
    let scene = scene_of(&controls, &settled);
    assert_eq!(extra(&scene, "rates-exact"), "none: J has rank 1");
    assert_eq!(extra(&scene, "rates-pinv"), "(0.000, 0.000)");
    assert_eq!(extra(&scene, "unreachable"), "(1.000, 0.000)");
    assert_eq!(scene.readout("velocity"), Some("(0.000, 0.000)"));
    let note = &scene.panels.notes[1];
    assert!(note.starts_with("J has rank 1"), "{note}");
    assert!(
        note.contains("(1.000, 0.000) m/s of the request cannot be produced"),
        "{note}"
    );
    assert!(mark(&scene, "velocity", "shortfall").visible);
    // The lesson's (1, 0.5): rates (0.2, 0.1) deliver (0, 0.5).
    let state = drag_request(&all(), DVec2::new(1.0, 0.5));
    let (controls, settled) = settle(&straight, &state);
    let scene = scene_of(&controls, &settled);
    assert_eq!(extra(&scene, "rates-pinv"), "(0.200, 0.100)");
    assert_eq!(scene.readout("velocity"), Some("(0.000, 0.500)"));
}

#[test]
fn damping_shrinks_the_rates_and_zero_damping_is_the_pseudoinverse() {
    let near = Controls::default().with(ControlId::ElbowAngle, 5.0).0;
    let request = DVec2::new(-0.1, 0.0);
    let mut last = f64::INFINITY;
    for damping in [0.0, 0.05, 0.1, 0.5] {
        let state = drag_request(&all().with(SettingId::Damping, damping).0, request);
        let (controls, settled) = settle(&near, &state);
        let scene = scene_of(&controls, &settled);
        let size = DVec2::new(
            controls.get(ControlId::ShoulderRate),
            controls.get(ControlId::ElbowRate),
        )
        .length();
        assert!(size < last, "λ = {damping}: {size} ≥ {last}");
        last = size;
        if damping == 0.0 {
            assert_eq!(extra(&scene, "rates-damped"), extra(&scene, "rates-pinv"));
        } else {
            assert_ne!(extra(&scene, "rates-damped"), extra(&scene, "rates-pinv"));
            assert!(scene.panels.notes[1].contains("Damping λ"));
        }
    }
}

#[test]
fn setting_the_rates_by_hand_ends_a_request() {
    let state = drag_request(&all(), DVec2::new(0.0, 0.5));
    let (controls, settled) = settle(&Controls::default(), &state);
    assert!(settled.request().is_some());
    let by_hand = controls.with(ControlId::ShoulderRate, 1.0).0;
    let (after, dropped) = settle(&by_hand, &settled);
    assert_eq!(after, by_hand);
    assert_eq!(dropped.request(), None);
    // Moving the arm keeps the request and re-solves for the new pose.
    let moved = controls.with(ControlId::ElbowAngle, 60.0).0;
    let (resolved, kept) = settle(&moved, &settled);
    assert!(kept.request().is_some());
    assert_eq!(
        scene_of(&resolved, &kept).readout("velocity"),
        Some("(0.000, 0.500)")
    );
}

#[test]
fn the_gradient_view_shows_the_lessons_figures() {
    let scene = scene_of(&Controls::default(), &all());
    assert_eq!(extra(&scene, "target"), "(1.000, 2.000)");
    assert_eq!(extra(&scene, "loss"), "0.500");
    assert_eq!(extra(&scene, "position-gradient"), "(0.000, -1.000)");
    assert_eq!(extra(&scene, "joint-gradient"), "(-1.000, 0.000)");
    assert_eq!(extra(&scene, "loss-rate-position"), "-0.500");
    assert_eq!(extra(&scene, "loss-rate-joints"), "-0.500");
    // (1, 2) is √5 m out, beyond the 2 m reach: the loss has a floor of ½(√5 − 2)².
    let note = &scene.panels.notes[2];
    assert!(
        note.contains(
            "2.236 m from the shoulder, out of reach: the loss cannot fall below 0.028 m²"
        ),
        "{note}"
    );
    let reachable = scene_of(
        &Controls::default(),
        &drag_target(&all(), DVec2::new(0.5, 1.5)),
    );
    assert!(!reachable.panels.notes[2].contains("out of reach"));
    // ∇ₚℓ is drawn at the tip: from (1, 1) to (1, 0), straight down.
    let shaft = mark(&scene, "arm", "gradient-shaft");
    assert!(shaft.visible);
    assert_eq!(attr(shaft, "x1"), attr(shaft, "x2"));
    assert!(
        attr(shaft, "y2") > attr(shaft, "y1"),
        "points down in SVG terms"
    );
    assert!(mark(&scene, "arm", "target").visible);
    assert!(handle(&scene, "target").shown);
}

#[test]
fn stepping_down_the_gradient_lowers_the_loss() {
    let state = all();
    let mut controls = Controls::default();
    let mut losses = Vec::new();
    for _ in 0..5 {
        controls = step_down_gradient(&controls, &state).unwrap();
        losses.push(extra(&scene_of(&controls, &state), "loss").to_owned());
    }
    // The first step turns the shoulder by 0.2 rad = 11.459°.
    assert_eq!(losses[0], "0.361");
    let values: Vec<f64> = losses.iter().map(|text| text.parse().unwrap()).collect();
    assert!(
        values.windows(2).all(|pair| pair[1] < pair[0]),
        "{losses:?}"
    );
    // Moving the target to the tip makes the loss and both gradients zero.
    let on_tip = drag_target(&state, DVec2::new(1.0, 1.0));
    let scene = scene_of(&Controls::default(), &on_tip);
    assert_eq!(extra(&scene, "loss"), "0.000");
    assert_eq!(extra(&scene, "joint-gradient"), "(0.000, 0.000)");
    assert!(
        !mark(&scene, "arm", "gradient-shaft").visible,
        "a zero gradient has no arrow"
    );
}

#[test]
fn unequal_links_leave_the_folded_tip_off_the_shoulder() {
    let state = all()
        .with(SettingId::UpperLength, 1.0)
        .0
        .with(SettingId::ForeLength, 0.5)
        .0;
    let folded = Preset::Folded.controls();
    let scene = scene_of(&folded, &state);
    assert_eq!(scene.readout("tip"), Some("(0.500, 0.000)"));
    assert_eq!(scene.readout("rank"), Some("1 of 2"));
    assert_eq!(scene.readout("determinant"), Some("0.000"));
    assert_eq!(extra(&scene, "folded-tip"), "0.500");
    assert_eq!(extra(&scene, "reach-range"), "0.50 to 1.50");
    assert!(scene.status.contains("folded"), "{}", scene.status);
    assert!(scene.panels.notes[3].contains("0.50 m from the shoulder"));
    assert!(mark(&scene, "arm", "reach-inner").visible);
    // A drag to the shoulder holds the tip on the inner circle, folded.
    let moved = drag_tip(&Controls::default(), &state, DVec2::new(0.1, 0.0)).unwrap();
    assert_eq!(moved.reach, Reach::InsideInner);
    assert_eq!(moved.controls.get(ControlId::ElbowAngle).abs(), 180.0);
    let held = scene_of(&moved.controls, &moved.manipulation);
    assert_eq!(held.readout("tip"), Some("(0.500, 0.000)"));
    assert!(held.panels.notes[0].contains("|L₁ − L₂| = 0.50 m"));
    // Straight and near-straight: the rank logic stays exact.
    let near = Controls::default().with(ControlId::ElbowAngle, 1.0).0;
    assert_eq!(
        self::scene_of(&near, &state).readout("rank"),
        Some("2 of 2")
    );
    let straight = Preset::Straight.controls();
    assert_eq!(
        self::scene_of(&straight, &state).readout("rank"),
        Some("1 of 2")
    );
    assert_eq!(
        self::scene_of(&straight, &state).readout("tip"),
        Some("(1.500, 0.000)")
    );
}

#[test]
fn the_plot_range_follows_the_reach() {
    let long = all()
        .with(SettingId::UpperLength, 1.5)
        .0
        .with(SettingId::ForeLength, 1.5)
        .0;
    let analysis = experiment::analyse_with(&Preset::Straight.controls(), &options(long)).unwrap();
    assert_eq!(analysis.arm.reach(), 3.0);
    assert!(analysis.frames.arm.half_width >= 3.3);
    let scene = scene_of(&Preset::Straight.controls(), &long);
    assert_eq!(scene.readout("tip"), Some("(3.000, 0.000)"));
}

#[test]
fn lengths_are_clamped_with_a_notice_and_ignored_while_their_panel_is_off() {
    let (state, notice) = all().with(SettingId::ForeLength, 7.0);
    assert_eq!(state.get(SettingId::ForeLength), 1.5);
    let message = notice.unwrap().message;
    assert!(
        message.contains("Link length L₂: 7 is outside 0.30 to 1.50 m; using 1.50 m."),
        "{message}"
    );
    let (_, notice) = all().with_text(SettingId::UpperLength, "long");
    assert!(notice.unwrap().message.contains("“long” is not a number"));
    let off = Manipulation::default().with(SettingId::UpperLength, 0.5).0;
    assert_eq!(off.arm().upper_len(), 1.0);
}

#[test]
fn switched_off_interactions_draw_nothing() {
    // By default no interaction is on, so an embed that does not ask for them
    // looks and tabs exactly as before.
    assert_eq!(Interactions::default(), Interactions::NONE);
    let scene = scene_of(&Controls::default(), &Manipulation::default());
    for (key, plot) in [
        ("target", "arm"),
        ("target-cross", "arm"),
        ("gradient-shaft", "arm"),
        ("reach-inner", "arm"),
        ("request-shaft", "velocity"),
        ("shortfall", "velocity"),
    ] {
        assert!(!mark(&scene, plot, key).visible, "{key}");
    }
    assert!(scene.panels.handles.iter().all(|handle| !handle.shown));
    let only_drag = Manipulation::with_interactions(Interactions::from_list("drag-arm"));
    let scene = scene_of(&Controls::default(), &only_drag);
    let shown: Vec<&str> = scene
        .panels
        .handles
        .iter()
        .filter(|handle| handle.shown)
        .map(|handle| handle.handle.name())
        .collect();
    assert_eq!(shown, ["elbow", "tip"]);
    assert!(!Interactions::default().contains(Interaction::Gradient));
}

#[test]
fn state_from_a_query() {
    let pairs = [
        ("l1", "1.2"),
        ("l2", "0.4"),
        ("tx", "-1"),
        ("ty", "0.5"),
        ("vx", "0.3"),
        ("q1", "10"),
    ];
    let (state, notices) = Manipulation::from_pairs(Interactions::ALL, pairs);
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(state.arm().upper_len(), 1.2);
    assert_eq!(state.arm().fore_len(), 0.4);
    assert_eq!(state.target(), DVec2::new(-1.0, 0.5));
    assert_eq!(state.request(), Some(DVec2::new(0.3, 0.0)));
    let (_, notices) = Manipulation::from_pairs(Interactions::ALL, [("tx", "far")]);
    assert_eq!(notices.len(), 1);
    assert!(
        notices[0]
            .message
            .contains("target x: “far” is not a number")
    );
    // The controls' own parser leaves these keys alone.
    let (controls, notices) = Controls::from_query("q1=10&l1=1.2&tx=3&vy=1");
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(controls.get(ControlId::ShoulderAngle), 10.0);
}

/// SVG snapshots of the interactions' states, in `tests/snapshots/manipulation-*.svg`;
/// refresh with `UPDATE_SNAPSHOTS=1 cargo test -p experiment`.
#[test]
fn svg_snapshots_of_the_interactions() {
    let unequal = all()
        .with(SettingId::UpperLength, 1.0)
        .0
        .with(SettingId::ForeLength, 0.5)
        .0;
    let straight_request = settle(
        &Preset::Straight.controls(),
        &drag_request(&all(), DVec2::new(1.0, 0.5)),
    );
    let held = drag_tip(&Controls::default(), &all(), DVec2::new(3.0, 4.0)).unwrap();
    let states: [(&str, Controls, Manipulation); 4] = [
        ("gradient", Controls::default(), all()),
        ("request-straight", straight_request.0, straight_request.1),
        ("unequal-folded", Preset::Folded.controls(), unequal),
        ("held-beyond-reach", held.controls, held.manipulation),
    ];
    let directory = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
    let update = std::env::var_os("UPDATE_SNAPSHOTS").is_some();
    let mut mismatches = Vec::new();
    for (name, controls, manipulation) in states {
        let scene = scene_of(&controls, &manipulation);
        let analysis = experiment::analyse_with(&controls, &options(manipulation)).unwrap();
        let descriptions = experiment::descriptions(&analysis);
        for ((spec, plot), description) in PLOTS.iter().zip(&scene.plots).zip(&descriptions).take(2)
        {
            let path = directory.join(format!("manipulation-{name}-{}.svg", spec.key.name()));
            let actual = experiment::plot::svg::render_svg(spec, plot, description);
            if update {
                std::fs::write(&path, &actual).unwrap();
                continue;
            }
            if std::fs::read_to_string(&path).ok().as_deref() != Some(actual.as_str()) {
                std::fs::write(path.with_extension("changed.svg"), &actual).unwrap();
                mismatches.push(path.display().to_string());
            }
        }
    }
    assert!(
        mismatches.is_empty(),
        "snapshots differ (see *.changed.svg): {mismatches:?}"
    );
}
