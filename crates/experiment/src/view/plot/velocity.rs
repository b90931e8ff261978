//! Plot 2, "Velocity contributions": the shoulder's and the elbow's share of
//! the tip velocity and their sum, as arrows from the origin; at rank 1, with
//! the null-space overlay, the one line every velocity lies on and the rates
//! that give none.

use std::rc::Rc;

use kinematics::format::{fixed_text, pair_text};
use kinematics::{DVec2, Singularity};

use super::axes::{AXES_MARKS, axes_marks};
use super::path::arrow_marks;
use super::{LegendEntry, Mark, Name, PlotScene, PlotSpec, Swatch, Tag, is_drawn, point_table};
use crate::analysis::{Analysis, Frame};
use crate::spec::{Interaction, Overlay, PlotKey};

/// The number of marks: 27 of the axes, 3 of the null space, 3 of a request, 7 of the arrows.
pub const MARKS: usize = 40;
/// The rows of the data table.
pub const TABLE_ROWS: usize = 3;

/// The legend entries, in display order.
pub const LEGEND: &[LegendEntry] = &[
    LegendEntry {
        class: "mark-shoulder",
        label: "Shoulder: column 1 × q̇₁ (dashed)",
        swatch: Swatch::Line,
        overlay: None,
    },
    LegendEntry {
        class: "mark-elbow",
        label: "Elbow: column 2 × q̇₂ (dotted)",
        swatch: Swatch::Line,
        overlay: None,
    },
    LegendEntry {
        class: "mark-sum",
        label: "Sum: tip velocity (solid)",
        swatch: Swatch::Line,
        overlay: None,
    },
    LegendEntry {
        class: "mark-reachable",
        label: "At rank 1 only: the one line every tip velocity lies on",
        swatch: Swatch::Line,
        overlay: Some(Overlay::NullSpace),
    },
];

/// The velocity plot.
pub const SPEC: PlotSpec = PlotSpec {
    key: PlotKey::Velocity,
    marks: MARKS,
    table_rows: TABLE_ROWS,
    title: "Velocity contributions (m/s)",
    table_columns: &["Arrow", "vₓ (m/s)", "vᵧ (m/s)"],
    legend: LEGEND,
};

/// Draws the velocity plot for a state.
pub(crate) fn scene(analysis: &Analysis) -> Rc<PlotScene> {
    let vectors = vectors(analysis);
    let frame = analysis.frames.velocity;

    let axes = axes_marks(frame, "vₓ (m/s)", "vᵧ (m/s)");
    // Room for the data's marks up front: the list is extended in parts.
    let mut marks = Vec::with_capacity(MARKS - AXES_MARKS);
    let null_space = null_space(analysis);
    marks.extend(null_space_marks(&frame, null_space));
    marks.extend(request_marks(analysis, &frame));
    marks.extend(arrow(
        &frame,
        ["shoulder-shaft".into(), "shoulder-head".into()],
        "mark-shoulder".into(),
        vectors[0],
    ));
    marks.extend(arrow(
        &frame,
        ["elbow-shaft".into(), "elbow-head".into()],
        "mark-elbow".into(),
        vectors[1],
    ));
    marks.extend(arrow(
        &frame,
        ["sum-shaft".into(), "sum-head".into()],
        "mark-sum".into(),
        vectors[2],
    ));
    let origin = frame.to_px(DVec2::ZERO);
    marks.push(Mark::new("origin", Tag::Circle, "mark-origin").at(&[origin.x, origin.y, 2.5]));

    let table = point_table(
        &[
            ("Shoulder contribution", analysis.contributions.shoulder),
            ("Elbow contribution", analysis.contributions.elbow),
            ("Sum: tip velocity", analysis.velocity),
        ],
        3,
    );
    Rc::new(PlotScene { axes, marks, table })
}

/// The velocity plot's text description, for readers who cannot see it.
pub(crate) fn description(analysis: &Analysis) -> String {
    let vectors = vectors(analysis);
    let frame = analysis.frames.velocity;
    let null_space = null_space(analysis);
    let describe = |vector: DVec2| {
        if is_drawn(vector) {
            format!("{} m/s", pair_text(vector, 3))
        } else {
            format!("{} m/s (zero, no arrow)", pair_text(vector, 3))
        }
    };
    let mut description = format!(
        "Velocity contributions in metres per second, axes from {range} on both vₓ and vᵧ. \
         Shoulder contribution {shoulder}, elbow contribution {elbow}, their sum, the tip \
         velocity, {sum}; speed {speed} m/s.",
        range = super::axes::range_text(&frame),
        shoulder = describe(vectors[0]),
        elbow = describe(vectors[1]),
        sum = describe(vectors[2]),
        speed = fixed_text(analysis.velocity.length(), 3),
    );
    if let Some((null_rates, reachable)) = null_space {
        description.push_str(&format!(
            " At this singular pose every tip velocity lies on the dashed line along {}; the \
             null-space rates {} rad/s, and any multiple of them, give zero velocity.",
            pair_text(reachable, 3),
            pair_text(null_rates, 3),
        ));
    }
    description.push_str(&request_description(analysis));
    description
}

/// The three arrows' vectors: the shoulder's contribution, the elbow's, and their sum.
fn vectors(analysis: &Analysis) -> [DVec2; 3] {
    let contributions = &analysis.contributions;
    [
        contributions.shoulder,
        contributions.elbow,
        analysis.velocity,
    ]
}

/// The null-space rates and the one reachable direction, at a singular pose with the overlay on.
fn null_space(analysis: &Analysis) -> Option<(DVec2, DVec2)> {
    match analysis.singularity {
        Singularity::RankOne {
            null_rates,
            reachable,
            ..
        } if analysis.options.overlays.contains(Overlay::NullSpace) => {
            Some((null_rates, reachable))
        }
        _ => None,
    }
}

/// The line through the origin along the one reachable direction, across the
/// whole frame, and a note naming the null-space rates; all hidden at full
/// rank or with the overlay off.
fn null_space_marks(frame: &Frame, null_space: Option<(DVec2, DVec2)>) -> [Mark; 3] {
    let (null_rates, reachable) = null_space.unwrap_or((DVec2::ZERO, DVec2::ZERO));
    // Stretch the unit direction until its larger component meets the frame edge.
    let widest = reachable.x.abs().max(reachable.y.abs());
    let half = if widest > 0.0 {
        reachable * (frame.half_width / widest)
    } else {
        DVec2::ZERO
    };
    let (from, to) = (frame.to_px(-half), frame.to_px(half));
    let corner = frame.to_px(DVec2::splat(frame.half_width));
    let shown = null_space.is_some();
    [
        Mark::new("reachable-line", Tag::Line, "mark-reachable")
            .when(shown, |mark| mark.at(&[from.x, from.y, to.x, to.y])),
        Mark::new("null-space-label", Tag::Text, "plot-note plot-note-end").when(shown, |mark| {
            mark.at(&[corner.x - 6.0, corner.y + 16.0])
                .with_text(format!(
                    "Null space: q̇ ∝ {} rad/s",
                    pair_text(null_rates, 3)
                ))
        }),
        Mark::new("null-space-note", Tag::Text, "plot-note plot-note-end").when(shown, |mark| {
            mark.at(&[corner.x - 6.0, corner.y + 30.0])
                .with_text("gives zero tip velocity".to_owned())
        }),
    ]
}

/// An arrow from the origin: a shaft line (dashed or dotted by class) and a
/// solid head, both hidden for a zero vector.
fn arrow(frame: &Frame, keys: [Name; 2], class: Name, vector: DVec2) -> [Mark; 2] {
    let from = frame.to_px(DVec2::ZERO);
    arrow_marks(keys, class, from, frame.to_px(vector), is_drawn(vector))
}

/// The velocity plot's request marks, drawn under the contribution arrows:
/// the requested velocity and the shortfall from what the rates deliver.
fn request_marks(analysis: &Analysis, frame: &Frame) -> Vec<Mark> {
    let manipulation = &analysis.manipulation;
    let on = manipulation
        .state
        .interactions
        .contains(Interaction::RequestVelocity);
    let origin = frame.to_px(DVec2::ZERO);
    let delivered = frame.to_px(analysis.velocity);
    let (asked, shown) = match manipulation.request {
        Some((asked, _)) => (asked, on),
        None => (analysis.velocity, false),
    };
    let asked_px = frame.to_px(asked);
    let gap = asked - analysis.velocity;
    let mut marks = Vec::with_capacity(3);
    marks.extend(arrow_marks(
        ["request-shaft".into(), "request-head".into()],
        "mark-request".into(),
        origin,
        asked_px,
        shown && is_drawn(asked),
    ));
    marks.push(
        Mark::new("shortfall", Tag::Line, "mark-shortfall").when(shown && is_drawn(gap), |mark| {
            mark.at(&[delivered.x, delivered.y, asked_px.x, asked_px.y])
        }),
    );
    marks
}

/// A sentence for the velocity plot's description about a request.
fn request_description(analysis: &Analysis) -> String {
    match analysis.manipulation.request {
        Some((asked, resolved)) => format!(
            " Requested velocity {} m/s; the part no rates can produce is {} m/s.",
            pair_text(asked, 3),
            pair_text(resolved.solution.unreachable_part, 3)
        ),
        None => String::new(),
    }
}
