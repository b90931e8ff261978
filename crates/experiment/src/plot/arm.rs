//! Plot 1, "Arm and step positions": the links and joints, the current tip,
//! the linear prediction and the exact position after the step.

use kinematics::DVec2;
use kinematics::format::{fixed, pair};

use super::axes::Frame;
use super::{LegendEntry, Mark, PlotScene, PlotSpec, Swatch, Tag, px};
use crate::analysis::Analysis;
use crate::controls::ControlId;

/// The arm plot.
pub const SPEC: PlotSpec = PlotSpec {
    key: "arm",
    title: "Arm and step positions (m)",
    legend: &[
        LegendEntry {
            class: "mark-link",
            label: "Links and joints",
            swatch: Swatch::Line,
        },
        LegendEntry {
            class: "mark-tip",
            label: "Current tip",
            swatch: Swatch::Dot,
        },
        LegendEntry {
            class: "mark-linear",
            label: "Linear prediction f(q) + JΔq",
            swatch: Swatch::OpenSquare,
        },
        LegendEntry {
            class: "mark-exact",
            label: "Exact step f(q + Δq)",
            swatch: Swatch::FilledSquare,
        },
    ],
    scene,
};

/// Half the side of the step squares, in user units.
const LINEAR_HALF: f64 = 8.0;
const EXACT_HALF: f64 = 3.5;

fn scene(analysis: &Analysis) -> PlotScene {
    let step = &analysis.step;
    let reach = analysis.arm.reach();
    let extent = [analysis.elbow, analysis.tip, step.linear, step.exact]
        .iter()
        .fold(reach, |widest, point| {
            widest.max(point.x.abs()).max(point.y.abs())
        });
    let frame = Frame::fit(extent, 1.0);

    let shoulder = frame.to_px(DVec2::ZERO);
    let elbow = frame.to_px(analysis.elbow);
    let tip = frame.to_px(analysis.tip);
    let linear = frame.to_px(step.linear);
    let exact = frame.to_px(step.exact);

    let mut marks = frame.marks("x (m)", "y (m)");
    marks.extend([
        Mark::new("reach", Tag::Circle, "mark-reach")
            .attr("cx", px(shoulder.x))
            .attr("cy", px(shoulder.y))
            .attr("r", px(reach * frame.scale())),
        line("upper-link", "mark-link", shoulder, elbow),
        line("fore-link", "mark-link", elbow, tip),
        circle("shoulder-joint", "mark-joint", shoulder, 5.0),
        circle("elbow-joint", "mark-joint", elbow, 4.0),
        // The tip dot is drawn first and larger than the exact square, so a
        // rim of it shows even when the step has not moved the tip.
        circle("tip", "mark-tip", tip, 6.0),
        square("exact", "mark-exact", exact, EXACT_HALF),
        square("linear", "mark-linear", linear, LINEAR_HALF),
    ]);

    let description = format!(
        "Arm and step positions in metres, axes from {range} on both x and y. Shoulder at the \
         origin, elbow at {elbow}, tip at {tip}. After {duration} s with the rates held, the \
         linear prediction is at {linear} and the exact step at {exact}, {error} m apart.",
        range = frame.range_text(),
        elbow = pair(analysis.elbow, 3),
        tip = pair(analysis.tip, 3),
        duration = fixed(analysis.controls.get(ControlId::Duration), 2),
        linear = pair(step.linear, 3),
        exact = pair(step.exact, 3),
        error = fixed(step.error, 6),
    );
    PlotScene { description, marks }
}

fn line(key: &'static str, class: &'static str, from: DVec2, to: DVec2) -> Mark {
    Mark::new(key, Tag::Line, class)
        .attr("x1", px(from.x))
        .attr("y1", px(from.y))
        .attr("x2", px(to.x))
        .attr("y2", px(to.y))
}

fn circle(key: &'static str, class: &'static str, centre: DVec2, radius: f64) -> Mark {
    Mark::new(key, Tag::Circle, class)
        .attr("cx", px(centre.x))
        .attr("cy", px(centre.y))
        .attr("r", px(radius))
}

fn square(key: &'static str, class: &'static str, centre: DVec2, half: f64) -> Mark {
    Mark::new(key, Tag::Rect, class)
        .attr("x", px(centre.x - half))
        .attr("y", px(centre.y - half))
        .attr("width", px(2.0 * half))
        .attr("height", px(2.0 * half))
}
