//! Plot 4, "Close-up of the step's end": the neighbourhood of the linear prediction and the
//! exact step magnified until the step error is a gap you can see, with the exact tip path and
//! the linear path arriving, the error written on the gap, an arrow toward the current tip when
//! it lies outside, and a scale bar of a round length.

use std::rc::Rc;

use kinematics::DVec2;
use kinematics::format::{fixed_text, pair_text};

use super::path::{PathSink, SvgPath, arrow_marks};
use super::{
    EXACT_ENTRY, LINEAR_ENTRY, LegendEntry, Mark, Name, PlotScene, PlotSpec, Swatch, Tag,
    point_table, px,
};
use crate::analysis::{Analysis, DETAIL_THRESHOLD, DetailFrame, INNER, LEFT, TOP};
use crate::spec::PlotKey;
use crate::state::ControlId;

/// The number of marks: 2 of the frame and grid, 15 of the step, the labels and the notes.
pub const MARKS: usize = 17;
/// The rows of the data table.
pub const TABLE_ROWS: usize = 4;

/// The legend entries, in display order.
pub const LEGEND: &[LegendEntry] = &[
    LegendEntry {
        class: "mark-tip",
        label: "Current tip, or an arrow toward it",
        swatch: Swatch::Dot,
        overlay: None,
    },
    LINEAR_ENTRY,
    EXACT_ENTRY,
    LegendEntry {
        class: "mark-path-exact",
        label: "Exact tip path",
        swatch: Swatch::Line,
        overlay: None,
    },
    LegendEntry {
        class: "mark-path-linear",
        label: "Linear path (dashed)",
        swatch: Swatch::Line,
        overlay: None,
    },
    LegendEntry {
        class: "mark-gap",
        label: "The step error, drawn as the gap",
        swatch: Swatch::Line,
        overlay: None,
    },
];

/// The close-up plot.
pub const SPEC: PlotSpec = PlotSpec {
    key: PlotKey::Detail,
    marks: MARKS,
    table_rows: TABLE_ROWS,
    title: "Close-up of the step's end (magnified)",
    table_columns: &["Point", "x (m)", "y (m)"],
    legend: LEGEND,
};

/// Half the side of the step squares and the tip's radius, as on the arm plot, in user units.
const LINEAR_HALF: f64 = 8.0;
const EXACT_HALF: f64 = 3.5;
const TIP_RADIUS: f64 = 6.0;

/// How far inside the plot area a point must be to be drawn rather than pointed at.
const INSIDE_MARGIN: f64 = 6.0;

/// Why there is nothing to magnify, when there is not.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Nothing {
    NoStep,
    NoRates,
    TinyError,
}

/// The plot area's corners in user units.
fn area() -> (DVec2, DVec2) {
    (DVec2::new(LEFT, TOP), DVec2::new(LEFT + INNER, TOP + INNER))
}

/// Draws the close-up for a state.
pub(crate) fn scene(analysis: &Analysis) -> Rc<PlotScene> {
    let step = &analysis.step;
    let frame = analysis.frames.detail;
    let nothing = nothing_to_magnify(analysis);
    let shown = nothing.is_none();
    let (top_left, bottom_right) = area();
    let middle = (top_left + bottom_right) / 2.0;

    let tip = frame.to_px(analysis.tip);
    let linear = frame.to_px(step.linear);
    let exact = frame.to_px(step.exact);
    let tip_inside = is_tip_inside(analysis);
    let moves = analysis.tip.distance(step.linear) > 1e-12;
    let pointing = shown && !tip_inside;

    let exact_path = || {
        let points: Vec<DVec2> = analysis
            .motion
            .path
            .iter()
            .map(|point| frame.to_px(*point))
            .collect();
        clipped_polyline(&points)
    };
    let linear_path = clip_segment(tip, linear);
    let gap_direction = (exact - linear).normalize_or(DVec2::X);
    // The labels go on the side of the gap away from the tip, where the paths come in.
    let mut across = gap_direction.perp();
    if across.dot(tip - linear) > 0.0 {
        across = -across;
    }
    let gap_label_at = clamp_label((linear + exact) / 2.0 + across * 16.0 + DVec2::new(0.0, 4.0));

    let toward_tip = (tip - middle).normalize_or(DVec2::X);
    let edge = edge_distance(toward_tip);
    // Beside the line to the tip, on the side away from the exact step, so that it does not sit
    // on the paths.
    let mut beside = toward_tip.perp();
    if beside.dot(exact - linear) > 0.0 {
        beside = -beside;
    }
    // Clear of both paths, which come in from the tip on either side of that line.
    let offset = beside
        .dot(linear - middle)
        .max(beside.dot(exact - middle))
        .max(0.0)
        + 18.0;
    let pointer_end = keep_inside(middle + toward_tip * (edge - 10.0) + beside * offset);
    let pointer_start = keep_inside(middle + toward_tip * (edge - 52.0) + beside * offset);
    let pointer_label_at = clamp_label(pointer_start - toward_tip * 12.0 + DVec2::new(0.0, 4.0));

    let bar_px = frame.scale_bar * frame.scale();
    let bar_left = DVec2::new(top_left.x + 12.0, bottom_right.y - 14.0);
    let bar_right = bar_left + DVec2::new(bar_px, 0.0);
    let scale_bar = || {
        let mut bar = SvgPath::with_points(6);
        let tick = DVec2::new(0.0, 4.0);
        bar.move_to(bar_left - tick);
        bar.line_to(bar_left + tick);
        bar.move_to(bar_left);
        bar.line_to(bar_right);
        bar.move_to(bar_right - tick);
        bar.line_to(bar_right + tick);
        bar.into_string()
    };
    let magnification = magnification(analysis);
    let [note, note_detail] = note_lines(nothing);

    let axes: Rc<[Mark]> = vec![
        Mark::new("frame", Tag::Rect, "plot-frame").at(&[top_left.x, top_left.y, INNER, INNER]),
        Mark::new("grid", Tag::Path, "plot-grid").when(shown, |mark| mark.drawn(grid(&frame))),
    ]
    .into();
    // Room for the data's marks up front (the frame and the grid are the other two): the list
    // is extended in parts.
    let mut marks = Vec::with_capacity(MARKS - 2);
    marks.extend([
        Mark::new("path-exact", Tag::Path, "mark-path-exact")
            .when(shown, |mark| mark.drawn(exact_path())),
        line(
            shown && moves,
            "path-linear".into(),
            "mark-path-linear".into(),
            linear_path,
        ),
        line(
            shown,
            "gap".into(),
            "mark-gap".into(),
            Some((linear, exact)),
        ),
        Mark::new("tip", Tag::Circle, "mark-tip").when(shown && tip_inside, |mark| {
            mark.at(&[tip.x, tip.y, TIP_RADIUS])
        }),
        square(
            shown,
            "exact".into(),
            "mark-exact".into(),
            exact,
            EXACT_HALF,
        ),
        square(
            shown,
            "linear".into(),
            "mark-linear".into(),
            linear,
            LINEAR_HALF,
        ),
        Mark::new("gap-label", Tag::Text, "plot-note plot-note-centre").when(shown, |mark| {
            mark.at(&[gap_label_at.x, gap_label_at.y])
                .with_text(["error ", &measured_text(step.error)].concat())
        }),
    ]);
    marks.extend(arrow_marks(
        ["pointer-shaft".into(), "pointer-head".into()],
        "mark-pointer".into(),
        pointer_start,
        pointer_end,
        pointing,
    ));
    marks.extend([
        Mark::new("pointer-label", Tag::Text, "plot-note plot-note-centre").when(
            pointing,
            |mark| {
                mark.at(&[pointer_label_at.x, pointer_label_at.y])
                    .with_text(
                        [
                            "tip ",
                            &measured_text(analysis.tip.distance(step.exact)),
                            " away",
                        ]
                        .concat(),
                    )
            },
        ),
        Mark::new("scale-bar", Tag::Path, "mark-scale").when(shown, |mark| mark.drawn(scale_bar())),
        Mark::new("scale-label", Tag::Text, "plot-note plot-note-centre").when(shown, |mark| {
            mark.at(&[(bar_left.x + bar_right.x) / 2.0, bar_left.y - 8.0])
                .with_text(round_length_text(frame.scale_bar))
        }),
        Mark::new("magnification", Tag::Text, "plot-note plot-note-end").when(shown, |mark| {
            mark.at(&[bottom_right.x - 6.0, top_left.y + 16.0])
                .with_text(["magnified ×", &fixed_text(magnification, 0)].concat())
        }),
        Mark::new("note", Tag::Text, "plot-note plot-note-centre").when(!shown, |mark| {
            mark.at(&[middle.x, middle.y - 4.0])
                .with_text(note.to_owned())
        }),
        Mark::new("note-detail", Tag::Text, "plot-note plot-note-centre").when(!shown, |mark| {
            mark.at(&[middle.x, middle.y + 12.0])
                .with_text(note_detail.to_owned())
        }),
    ]);

    let table = point_table(
        &[
            ("Current tip", analysis.tip),
            ("Linear prediction", step.linear),
            ("Exact step", step.exact),
            ("Centre of the close-up", frame.centre),
        ],
        6,
    );
    Rc::new(PlotScene { axes, marks, table })
}

/// Why the close-up has nothing to show, or `None` when the step error is a gap worth seeing.
fn nothing_to_magnify(analysis: &Analysis) -> Option<Nothing> {
    let error = analysis.step.error;
    if analysis.controls.get(ControlId::Duration) == 0.0 {
        Some(Nothing::NoStep)
    } else if analysis.rates.to_vec() == DVec2::ZERO {
        Some(Nothing::NoRates)
    } else if !(error.is_finite() && error > DETAIL_THRESHOLD) {
        Some(Nothing::TinyError)
    } else {
        None
    }
}

/// True when the current tip is drawn in the close-up rather than pointed at.
fn is_tip_inside(analysis: &Analysis) -> bool {
    is_inside(analysis.frames.detail.to_px(analysis.tip), INSIDE_MARGIN)
}

/// How many times the arm plot's scale the close-up is drawn at.
fn magnification(analysis: &Analysis) -> f64 {
    analysis.frames.detail.scale() / analysis.frames.arm.scale()
}

/// True when the linear prediction moves the tip by less than a quarter of the step error: the
/// starting velocity is all but zero, and the close-up cannot set the two apart at a scale that
/// also holds the gap.
pub fn is_nearly_still(analysis: &Analysis) -> bool {
    analysis.tip.distance(analysis.step.linear) < analysis.step.error / 4.0
}

/// The two lines of the note shown in place of the close-up.
fn note_lines(nothing: Option<Nothing>) -> [&'static str; 2] {
    match nothing {
        None => ["", ""],
        Some(Nothing::NoStep) => [
            "Δt = 0 s: the step has not begun,",
            "so there is nothing to magnify",
        ],
        Some(Nothing::NoRates) => [
            "Both rates are zero: the tip stays put,",
            "so there is nothing to magnify",
        ],
        Some(Nothing::TinyError) => [
            "The step error is 1 µm or less:",
            "linear and exact agree, nothing to magnify",
        ],
    }
}

/// The close-up's text description, for readers who cannot see it.
pub(crate) fn description(analysis: &Analysis) -> String {
    let step = &analysis.step;
    let nothing = nothing_to_magnify(analysis);
    let tip_inside = is_tip_inside(analysis);
    let magnification = magnification(analysis);
    let opening = "Close-up of the end of the step";
    match nothing {
        Some(Nothing::NoStep) => {
            return format!(
                "{opening}: with Δt = 0 s the step has not begun, so the linear prediction and \
                 the exact step both sit on the tip at {} and there is nothing to magnify.",
                pair_text(analysis.tip, 3)
            );
        }
        Some(Nothing::NoRates) => {
            return format!(
                "{opening}: both rates are zero, so the tip stays at {} and the linear \
                 prediction is exact; there is nothing to magnify.",
                pair_text(analysis.tip, 3)
            );
        }
        Some(Nothing::TinyError) => {
            return format!(
                "{opening}: the step error is {} µm, no more than 1 µm, so the linear prediction \
                 and the exact step at {} are one point at any useful magnification; there is \
                 nothing to magnify.",
                fixed_text(step.error * 1e6, 3),
                pair_text(step.exact, 3)
            );
        }
        None => {}
    }
    let frame = analysis.frames.detail;
    let mut text = format!(
        "{opening}, {width} across and {times} times the arm plot's scale, centred between the \
         linear prediction at {linear} and the exact step at {exact}. The gap between them is \
         the step error, {error} ({metres} m); the scale bar is {bar}. The exact tip path comes \
         in as a solid curve{linear_path}.",
        width = round_length_text(frame.width),
        times = fixed_text(magnification, 0),
        linear = pair_text(step.linear, 3),
        exact = pair_text(step.exact, 3),
        error = measured_text(step.error),
        metres = fixed_text(step.error, 6),
        bar = round_length_text(frame.scale_bar),
        linear_path = if analysis.tip.distance(step.linear) > 1e-12 {
            " and the linear path as a dashed line"
        } else {
            ""
        },
    );
    let drift = analysis.tip.length() - step.exact.length();
    let linear_move = analysis.tip.distance(step.linear);
    if linear_move <= 1e-12 {
        text.push_str(&format!(
            " The tip starts with zero velocity, so the linear prediction is the current tip \
             itself; the exact step still moves it {}.",
            measured_text(analysis.tip.distance(step.exact))
        ));
    } else if is_nearly_still(analysis) {
        text.push_str(&format!(
            " The tip starts almost at rest: the linear prediction is only {} from it, less \
             than a quarter of the error, while the exact step moves it {}.",
            measured_text(linear_move),
            measured_text(analysis.tip.distance(step.exact))
        ));
    } else if analysis.tip.distance(step.exact) < step.error / 4.0 {
        text.push_str(&format!(
            " The exact step comes back almost to where the tip started, {} from it and less \
             than a quarter of the error, while the linear prediction runs on.",
            measured_text(analysis.tip.distance(step.exact))
        ));
    } else if tip_inside {
        text.push_str(&format!(
            " The current tip, where the step starts, is inside the close-up, {} from the exact \
             step.",
            measured_text(analysis.tip.distance(step.exact))
        ));
    } else {
        text.push_str(&format!(
            " The current tip, where the step starts, is {} away, outside the close-up; an arrow \
             at the edge points toward it.",
            measured_text(analysis.tip.distance(step.exact))
        ));
    }
    if drift > DETAIL_THRESHOLD {
        text.push_str(&format!(
            " The exact step ends {} nearer the shoulder than the tip started.",
            measured_text(drift)
        ));
    }
    text
}

/// A measured length with its unit: micrometres to one decimal below a millimetre, millimetres
/// to three below a metre (the readouts' six decimals of a metre), then metres.
pub fn measured_text(metres: f64) -> String {
    length_text(metres, metres, [1, 3, 3])
}

/// A round length (1, 2 or 5 times a power of ten) in whole micrometres, millimetres or metres.
pub fn round_length_text(metres: f64) -> String {
    // The allowance keeps 1 mm, whose float may fall a hair short, in millimetres.
    length_text(metres, metres * (1.0 + 1e-9), [0, 0, 0])
}

/// `metres` in micrometres below a millimetre, millimetres below a metre, else metres, with
/// the decimals given for each unit; `judged` is the length that picks the unit.
fn length_text(metres: f64, judged: f64, decimals: [u8; 3]) -> String {
    let (number, unit) = if judged < 1e-3 {
        (fixed_text(metres * 1e6, decimals[0]), " µm")
    } else if judged < 1.0 {
        (fixed_text(metres * 1e3, decimals[1]), " mm")
    } else {
        (fixed_text(metres, decimals[2]), " m")
    };
    [&*number, unit].concat()
}

/// Grid lines at whole multiples of the scale bar, so they stay put in the world as the view
/// moves. The lines of each direction are evenly spaced, so after the first each is a relative
/// move and a line of constant length: one number changes with the view per direction, not two
/// per line.
fn grid(frame: &DetailFrame) -> String {
    let half = frame.width / 2.0;
    let step = frame.scale_bar;
    let (top_left, _) = area();
    let inner = px(INNER);
    let spacing = px(step * frame.scale());
    let mut grid = String::with_capacity(512);
    for axis in 0..2 {
        let first = ((frame.centre[axis] - half) / step).ceil() as i64;
        let last = ((frame.centre[axis] + half) / step).floor() as i64;
        let mut world = frame.centre;
        world[axis] = first as f64 * step;
        let at = frame.to_px(world);
        for index in first..=last.min(first + 12) {
            if !grid.is_empty() {
                grid.push(' ');
            }
            // Up the page as the world's y grows, so the next horizontal line is higher.
            let pieces: [&str; 6] = match (axis, index == first) {
                (0, true) => ["M", &px(at.x), " ", &px(top_left.y), "v", &inner],
                (0, false) => ["m", &spacing, " -", &inner, "v", &inner],
                (_, true) => ["M", &px(top_left.x), " ", &px(at.y), "h", &inner],
                (_, false) => ["m-", &inner, " -", &spacing, "h", &inner],
            };
            for piece in pieces {
                grid.push_str(piece);
            }
        }
    }
    grid
}

/// True when `point` lies in the plot area, at least `margin` inside its edges.
fn is_inside(point: DVec2, margin: f64) -> bool {
    let (top_left, bottom_right) = area();
    point.is_finite()
        && (top_left.x + margin..=bottom_right.x - margin).contains(&point.x)
        && (top_left.y + margin..=bottom_right.y - margin).contains(&point.y)
}

/// How far from the middle of the plot area its edge is, going along `direction` (a unit vector).
fn edge_distance(direction: DVec2) -> f64 {
    let half = INNER / 2.0;
    let along = |component: f64| {
        if component.abs() < 1e-12 {
            f64::INFINITY
        } else {
            half / component.abs()
        }
    };
    along(direction.x).min(along(direction.y))
}

/// A point moved into the plot area, at least 6 units inside its edges.
fn keep_inside(at: DVec2) -> DVec2 {
    let (top_left, bottom_right) = area();
    at.max(top_left + 6.0).min(bottom_right - 6.0)
}

/// A text anchor kept far enough inside the plot area for a short label to fit.
fn clamp_label(at: DVec2) -> DVec2 {
    let (top_left, bottom_right) = area();
    // `max` then `min`, not `f64::clamp`: its panic message would bring float formatting into
    // the module.
    DVec2::new(
        at.x.max(top_left.x + 44.0).min(bottom_right.x - 44.0),
        at.y.max(top_left.y + 14.0).min(bottom_right.y - 6.0),
    )
}

/// The part of the segment from `from` to `to` inside the plot area (Liang–Barsky), if any.
fn clip_segment(from: DVec2, to: DVec2) -> Option<(DVec2, DVec2)> {
    if !(from.is_finite() && to.is_finite()) {
        return None;
    }
    let (top_left, bottom_right) = area();
    let delta = to - from;
    let (mut enter, mut leave) = (0.0_f64, 1.0_f64);
    for (towards, room) in [
        (-delta.x, from.x - top_left.x),
        (delta.x, bottom_right.x - from.x),
        (-delta.y, from.y - top_left.y),
        (delta.y, bottom_right.y - from.y),
    ] {
        if towards == 0.0 {
            if room < 0.0 {
                return None;
            }
        } else {
            let at = room / towards;
            if towards < 0.0 {
                enter = enter.max(at);
            } else {
                leave = leave.min(at);
            }
        }
    }
    (enter <= leave).then(|| (from + delta * enter, from + delta * leave))
}

/// The parts of a polyline inside the plot area, as a path; a part that leaves and comes back
/// starts again with a move.
fn clipped_polyline(points: &[DVec2]) -> String {
    let mut path = SvgPath::with_points(points.len());
    let mut pen: Option<DVec2> = None;
    for pair in points.windows(2) {
        match clip_segment(pair[0], pair[1]) {
            Some((start, end)) => {
                if pen != Some(start) {
                    path.move_to(start);
                }
                path.line_to(end);
                pen = Some(end);
            }
            None => pen = None,
        }
    }
    path.into_string()
}

fn line(shown: bool, key: Name, class: Name, ends: Option<(DVec2, DVec2)>) -> Mark {
    Mark::new(key, Tag::Line, class).when(shown && ends.is_some(), |mark| {
        let (from, to) = ends.unwrap_or_default();
        mark.at(&[from.x, from.y, to.x, to.y])
    })
}

fn square(shown: bool, key: Name, class: Name, centre: DVec2, half: f64) -> Mark {
    Mark::new(key, Tag::Rect, class).when(shown, |mark| {
        mark.at(&[centre.x - half, centre.y - half, 2.0 * half, 2.0 * half])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_read_in_a_fitting_unit() {
        assert_eq!(measured_text(0.004999167), "4.999 mm");
        assert_eq!(measured_text(0.0000125), "12.5 µm");
        assert_eq!(measured_text(1.5), "1.500 m");
        assert_eq!(round_length_text(0.005), "5 mm");
        assert_eq!(round_length_text(0.001), "1 mm");
        assert_eq!(round_length_text(2e-6), "2 µm");
        assert_eq!(round_length_text(0.5), "500 mm");
        assert_eq!(round_length_text(2.0), "2 m");
    }

    #[test]
    fn clipping_keeps_the_part_inside() {
        let (top_left, bottom_right) = area();
        let middle = (top_left + bottom_right) / 2.0;
        let far = middle + DVec2::new(1000.0, 0.0);
        let (start, end) = clip_segment(middle, far).unwrap();
        assert_eq!(start, middle);
        assert!((end.x - bottom_right.x).abs() < 1e-9);
        assert_eq!(clip_segment(far, far + DVec2::Y), None);
        assert_eq!(clip_segment(middle, DVec2::NAN), None);
    }
}
