//! Plot 1, "Arm and step positions": the links and joints, the current tip,
//! the linear prediction and the exact position after the step; with the
//! overlays, the velocity ellipse at the tip and the motion over the step
//! (the exact tip path, an arc, beside the straight linear path, and the arm
//! at the time the motion control shows).

use std::rc::Rc;

use kinematics::DVec2;
use kinematics::format::{fixed_text, pair_text};

use super::axes::{AXES_MARKS, axes_marks};
use super::path::{PathSink, SvgPath, arrow_marks};
use super::{
    EXACT_ENTRY, LINEAR_ENTRY, LegendEntry, Mark, Name, PlotScene, PlotSpec, Swatch, Tag, is_drawn,
    point_table,
};
use crate::analysis::{Analysis, ELLIPSE_SECONDS, Frame};
use crate::spec::{Interaction, Overlay, PlotKey};

/// The number of marks: 27 of the axes, 17 of the arm and the step, 5 of the interactions.
pub const MARKS: usize = 49;
/// The rows of the data table.
pub const TABLE_ROWS: usize = 5;

/// The legend entries, in display order.
pub const LEGEND: &[LegendEntry] = &[
    LegendEntry {
        class: "mark-link",
        label: "Links and joints",
        swatch: Swatch::Line,
        overlay: None,
    },
    LegendEntry {
        class: "mark-tip",
        label: "Current tip",
        swatch: Swatch::Dot,
        overlay: None,
    },
    LINEAR_ENTRY,
    EXACT_ENTRY,
    LegendEntry {
        class: "mark-ellipse",
        label: "Velocity ellipse: J × every unit rate pair, over 0.5 s",
        swatch: Swatch::Line,
        overlay: Some(Overlay::Ellipse),
    },
    LegendEntry {
        class: "mark-path-exact",
        label: "Exact tip path during the step",
        swatch: Swatch::Line,
        overlay: Some(Overlay::Motion),
    },
    LegendEntry {
        class: "mark-path-linear",
        label: "Linear path f(q) + J q̇ t (dashed)",
        swatch: Swatch::Line,
        overlay: Some(Overlay::Motion),
    },
];

/// The arm plot.
pub const SPEC: PlotSpec = PlotSpec {
    key: PlotKey::Arm,
    marks: MARKS,
    table_rows: TABLE_ROWS,
    title: "Arm and step positions (m)",
    table_columns: &["Point", "x (m)", "y (m)"],
    legend: LEGEND,
};

/// Half the side of the step squares, in user units.
const LINEAR_HALF: f64 = 8.0;
const EXACT_HALF: f64 = 3.5;

/// Half the arms of the target's cross, in user units.
const TARGET_HALF: f64 = 8.0;

/// Which of the arm plot's overlays are drawn, as its marks and its description both need.
struct Overlaid {
    ellipse: bool,
    motion: bool,
    /// The motion overlay is on and the arm is drawn part of the way through the step.
    moved: bool,
}

fn overlaid(analysis: &Analysis) -> Overlaid {
    let overlays = analysis.options.overlays;
    let motion = overlays.contains(Overlay::Motion);
    Overlaid {
        ellipse: overlays.contains(Overlay::Ellipse),
        motion,
        moved: motion && analysis.options.motion_fraction() > 0.0,
    }
}

/// Draws the arm plot for a state.
pub(crate) fn scene(analysis: &Analysis) -> Rc<PlotScene> {
    let step = &analysis.step;
    let shown = overlaid(analysis);
    let motion = &analysis.motion;
    let (elbow_now, tip_now) = if shown.motion {
        (motion.pose.elbow, motion.pose.tip)
    } else {
        (analysis.elbow, analysis.tip)
    };

    let ellipse = &analysis.ellipse;
    let [major, minor] = ellipse.semi_axes().map(|axis| axis * ELLIPSE_SECONDS);
    let reach = analysis.arm.reach();
    let frame = analysis.frames.arm;

    let shoulder = frame.to_px(DVec2::ZERO);
    let start_elbow = frame.to_px(analysis.elbow);
    let start_tip = frame.to_px(analysis.tip);
    let elbow = frame.to_px(elbow_now);
    let tip = frame.to_px(tip_now);
    let linear = frame.to_px(step.linear);
    let exact = frame.to_px(step.exact);
    let linear_now = frame.to_px(motion.linear);

    // Built only for a mark that is shown (see `Mark::when`).
    let ellipse_outline = || {
        let mut outline = SvgPath::with_points(4);
        if ellipse.is_degenerate() {
            outline.move_to(frame.to_px(analysis.tip - major));
            outline.line_to(frame.to_px(analysis.tip + major));
        } else {
            // Two half arcs, end to end of the major axis: the exact ellipse in a dozen
            // numbers where a polygon needs well over a hundred, formatted on every update.
            let major_px = frame.to_px(analysis.tip + major) - start_tip;
            let minor_px = frame.to_px(analysis.tip + minor) - start_tip;
            let radii = DVec2::new(major_px.length(), minor_px.length());
            let rotation = major_px.y.atan2(major_px.x).to_degrees();
            outline.move_to(start_tip + major_px);
            outline.arc_to(radii, rotation, start_tip - major_px);
            outline.arc_to(radii, rotation, start_tip + major_px);
            outline.close();
        }
        outline.into_string()
    };
    let exact_path = || {
        let mut path = SvgPath::with_points(motion.path.len());
        for (index, point) in motion.path.iter().enumerate() {
            let point = frame.to_px(*point);
            if index == 0 {
                path.move_to(point);
            } else {
                path.line_to(point);
            }
        }
        path.into_string()
    };

    let axes = axes_marks(frame, "x (m)", "y (m)");
    // Room for the data's marks up front: the list is extended in parts.
    let mut marks = Vec::with_capacity(MARKS - AXES_MARKS);
    marks.extend([
        Mark::new("reach", Tag::Circle, "mark-reach").at(&[
            shoulder.x,
            shoulder.y,
            reach * frame.scale(),
        ]),
        Mark::new("ellipse", Tag::Path, "mark-ellipse")
            .when(shown.ellipse, |mark| mark.drawn(ellipse_outline())),
        line(
            shown.ellipse,
            "ellipse-major".into(),
            "mark-ellipse-axis".into(),
            start_tip,
            frame.to_px(analysis.tip + major),
        ),
        line(
            shown.ellipse && !ellipse.is_degenerate(),
            "ellipse-minor".into(),
            "mark-ellipse-axis".into(),
            start_tip,
            frame.to_px(analysis.tip + minor),
        ),
        line(
            shown.moved,
            "start-upper-link".into(),
            "mark-ghost".into(),
            shoulder,
            start_elbow,
        ),
        line(
            shown.moved,
            "start-fore-link".into(),
            "mark-ghost".into(),
            start_elbow,
            start_tip,
        ),
        line(
            shown.motion,
            "path-linear".into(),
            "mark-path-linear".into(),
            start_tip,
            linear,
        ),
        Mark::new("path-exact", Tag::Path, "mark-path-exact")
            .when(shown.motion, |mark| mark.drawn(exact_path())),
        line(
            true,
            "upper-link".into(),
            "mark-link".into(),
            shoulder,
            elbow,
        ),
        line(true, "fore-link".into(), "mark-link".into(), elbow, tip),
        circle(
            true,
            "shoulder-joint".into(),
            "mark-joint".into(),
            shoulder,
            5.0,
        ),
        circle(true, "elbow-joint".into(), "mark-joint".into(), elbow, 4.0),
        circle(
            shown.moved,
            "start-tip".into(),
            "mark-start".into(),
            start_tip,
            3.0,
        ),
        // The tip dot is drawn first and larger than the exact square, so a
        // rim of it shows even when the step has not moved the tip.
        circle(true, "tip".into(), "mark-tip".into(), tip, 6.0),
        square("exact".into(), "mark-exact".into(), exact, EXACT_HALF),
        square("linear".into(), "mark-linear".into(), linear, LINEAR_HALF),
        circle(
            shown.moved,
            "linear-now".into(),
            "mark-linear-now".into(),
            linear_now,
            3.5,
        ),
    ]);
    marks.extend(interaction_marks(analysis, &frame));

    let table = point_table(
        &[
            ("Shoulder", DVec2::ZERO),
            ("Elbow", analysis.elbow),
            ("Current tip", analysis.tip),
            ("Linear prediction", step.linear),
            ("Exact step", step.exact),
        ],
        3,
    );
    Rc::new(PlotScene { axes, marks, table })
}

/// The arm plot's text description, for readers who cannot see it.
pub(crate) fn description(analysis: &Analysis) -> String {
    let step = &analysis.step;
    let shown = overlaid(analysis);
    let motion = &analysis.motion;
    let ellipse = &analysis.ellipse;
    let frame = analysis.frames.arm;
    let mut description = format!(
        "Arm and step positions in metres, axes from {range} on both x and y. Shoulder at the \
         origin, elbow at {elbow}, tip at {tip}. After {duration} s with the rates held, the \
         linear prediction is at {linear} and the exact step at {exact}, {error} m apart.",
        range = super::axes::range_text(&frame),
        elbow = pair_text(analysis.elbow, 3),
        tip = pair_text(analysis.tip, 3),
        duration = crate::view::readouts::duration_text(analysis),
        linear = pair_text(step.linear, 3),
        exact = pair_text(step.exact, 3),
        error = fixed_text(step.error, 6),
    );
    if shown.ellipse {
        let [sigma_major, sigma_minor] = ellipse.singular_values;
        description.push(' ');
        description.push_str(&if ellipse.is_degenerate() {
            format!(
                "The velocity ellipse at the tip has collapsed to a segment along {}: σ₁ = {} and \
                 σ₂ = 0 m/rad, so no rates move the tip across it.",
                pair_text(ellipse.axes[0], 3),
                fixed_text(sigma_major, 3),
            )
        } else {
            format!(
                "The velocity ellipse at the tip, J applied to every rate pair of length 1 rad/s \
                 and drawn over {} s, has semi-axes σ₁ = {} and σ₂ = {} m/rad, the longer along {}.",
                fixed_text(ELLIPSE_SECONDS, 1),
                fixed_text(sigma_major, 3),
                fixed_text(sigma_minor, 3),
                pair_text(ellipse.axes[0], 3),
            )
        });
    }
    if shown.motion {
        description.push_str(
            " The exact tip path runs from the tip to the exact step beside the straight \
             dashed path of the linear prediction.",
        );
        if shown.moved {
            description.push_str(&format!(
                " The arm is drawn {} s into the step, its tip at {} where the linear model \
                 says {}; the arm at the start is drawn faint.",
                fixed_text(motion.time, 2),
                pair_text(motion.pose.tip, 3),
                pair_text(motion.linear, 3),
            ));
        }
    }
    description.push_str(&target_description(analysis));
    description
}

fn line(shown: bool, key: Name, class: Name, from: DVec2, to: DVec2) -> Mark {
    Mark::new(key, Tag::Line, class).when(shown, |mark| mark.at(&[from.x, from.y, to.x, to.y]))
}

fn circle(shown: bool, key: Name, class: Name, centre: DVec2, radius: f64) -> Mark {
    Mark::new(key, Tag::Circle, class).when(shown, |mark| mark.at(&[centre.x, centre.y, radius]))
}

fn square(key: Name, class: Name, centre: DVec2, half: f64) -> Mark {
    Mark::new(key, Tag::Rect, class).at(&[centre.x - half, centre.y - half, 2.0 * half, 2.0 * half])
}

/// The interactions' marks: the inner reach circle of unequal links, the loss target, and the
/// gradient arrow at the tip; in a fixed order.
fn interaction_marks(analysis: &Analysis, frame: &Frame) -> Vec<Mark> {
    let manipulation = &analysis.manipulation;
    let interactions = manipulation.state.interactions;
    let gradient_on = interactions.contains(Interaction::Gradient);
    let shoulder = frame.to_px(DVec2::ZERO);
    let tip = frame.to_px(analysis.tip);
    let target = frame.to_px(manipulation.state.target());
    let gradient = manipulation.gradient.position_gradient;

    let cross = || {
        let mut cross = SvgPath::with_points(4);
        cross.move_to(target - DVec2::new(TARGET_HALF, 0.0));
        cross.line_to(target + DVec2::new(TARGET_HALF, 0.0));
        cross.move_to(target - DVec2::new(0.0, TARGET_HALF));
        cross.line_to(target + DVec2::new(0.0, TARGET_HALF));
        cross.into_string()
    };
    let mut marks = vec![
        Mark::new("reach-inner", Tag::Circle, "mark-reach").when(
            manipulation.inner_reach > 0.0,
            |mark| {
                mark.at(&[
                    shoulder.x,
                    shoulder.y,
                    manipulation.inner_reach * frame.scale(),
                ])
            },
        ),
        Mark::new("target", Tag::Circle, "mark-target").when(gradient_on, |mark| {
            mark.at(&[target.x, target.y, TARGET_HALF * 0.75])
        }),
        Mark::new("target-cross", Tag::Path, "mark-target")
            .when(gradient_on, |mark| mark.drawn(cross())),
    ];
    marks.extend(arrow_marks(
        ["gradient-shaft".into(), "gradient-head".into()],
        "mark-gradient".into(),
        tip,
        frame.to_px(analysis.tip + gradient),
        gradient_on && is_drawn(gradient),
    ));
    marks
}

/// A sentence for the arm plot's description about the target and gradient.
fn target_description(analysis: &Analysis) -> String {
    let manipulation = &analysis.manipulation;
    if !manipulation
        .state
        .interactions
        .contains(Interaction::Gradient)
    {
        return String::new();
    }
    format!(
        " The loss target is at {} and the position gradient at the tip is {}.",
        pair_text(manipulation.state.target(), 3),
        pair_text(manipulation.gradient.position_gradient, 3)
    )
}
