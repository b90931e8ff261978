//! The marks the interactions add to the arm and velocity plots: the inner
//! reach circle of unequal links, the loss target and its gradient arrow at
//! the tip, and the requested velocity; and where the handles a reader drags
//! sit over each plot.
//!
//! The handles are not marks: the widget lays buttons over the picture, so
//! the plot stays an image for assistive technology and each handle is a real,
//! focusable control.

use kinematics::DVec2;
use kinematics::format::pair;

use super::axes::Frame;
use super::path::arrow_marks;
use super::{Mark, SIZE, Tag, px};
use crate::analysis::Analysis;
use crate::manipulation::Interaction;

/// Half the arms of the target's cross, in user units.
const TARGET_HALF: f64 = 8.0;

/// The largest |coordinate| the arm plot must show for the interactions, m.
pub(crate) fn arm_extent(analysis: &Analysis) -> f64 {
    let manipulation = &analysis.manipulation;
    if !manipulation
        .state
        .interactions
        .contains(Interaction::Gradient)
    {
        return 0.0;
    }
    let target = manipulation.state.target();
    let gradient_head = analysis.tip + manipulation.gradient.position_gradient;
    [target, gradient_head]
        .iter()
        .fold(0.0_f64, |widest, point| {
            widest.max(point.x.abs()).max(point.y.abs())
        })
}

/// The arm plot's interaction marks, in a fixed order.
pub(crate) fn arm_marks(analysis: &Analysis, frame: &Frame) -> Vec<Mark> {
    let manipulation = &analysis.manipulation;
    let interactions = manipulation.state.interactions;
    let gradient_on = interactions.contains(Interaction::Gradient);
    let shoulder = frame.to_px(DVec2::ZERO);
    let tip = frame.to_px(analysis.tip);
    let target = frame.to_px(manipulation.state.target());
    let gradient = manipulation.gradient.position_gradient;

    let cross = || {
        use super::path::PathSink;
        let mut cross = super::path::SvgPath::default();
        cross.move_to(target - DVec2::new(TARGET_HALF, 0.0));
        cross.line_to(target + DVec2::new(TARGET_HALF, 0.0));
        cross.move_to(target - DVec2::new(0.0, TARGET_HALF));
        cross.line_to(target + DVec2::new(0.0, TARGET_HALF));
        cross.0
    };
    let mut marks = vec![
        Mark::new("reach-inner", Tag::Circle, "mark-reach").when(
            manipulation.inner_reach > 0.0,
            |mark| {
                mark.attr("cx", px(shoulder.x))
                    .attr("cy", px(shoulder.y))
                    .attr("r", px(manipulation.inner_reach * frame.scale()))
            },
        ),
        Mark::new("target", Tag::Circle, "mark-target").when(gradient_on, |mark| {
            mark.attr("cx", px(target.x))
                .attr("cy", px(target.y))
                .attr("r", px(TARGET_HALF * 0.75))
        }),
        Mark::new("target-cross", Tag::Path, "mark-target")
            .when(gradient_on, |mark| mark.attr("d", cross())),
    ];
    marks.extend(arrow_marks(
        ["gradient-shaft", "gradient-head"],
        "mark-gradient",
        tip,
        frame.to_px(analysis.tip + gradient),
        gradient_on && is_drawn(gradient),
    ));
    marks
}

/// The largest |coordinate| the velocity plot must show for a request, m/s.
pub(crate) fn velocity_extent(analysis: &Analysis) -> f64 {
    analysis
        .manipulation
        .request
        .map_or(0.0, |(asked, _)| asked.x.abs().max(asked.y.abs()))
}

/// The velocity plot's request marks, drawn under the contribution arrows:
/// the requested velocity and the shortfall from what the rates deliver.
pub(crate) fn velocity_underlay(analysis: &Analysis, frame: &Frame) -> Vec<Mark> {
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
    let mut marks = Vec::new();
    marks.extend(arrow_marks(
        ["request-shaft", "request-head"],
        "mark-request",
        origin,
        asked_px,
        shown && is_drawn(asked),
    ));
    marks.push(Mark::new("shortfall", Tag::Line, "mark-shortfall").when(
        shown && is_drawn(gap),
        |mark| {
            mark.attr("x1", px(delivered.x))
                .attr("y1", px(delivered.y))
                .attr("x2", px(asked_px.x))
                .attr("y2", px(asked_px.y))
        },
    ));
    marks
}

/// Where each handle of [`crate::HANDLES`] sits, as a fraction of the plot's
/// width and height from its top left corner, and whether it is shown.
pub(crate) fn handle_positions(analysis: &Analysis) -> [(DVec2, bool); 4] {
    let manipulation = &analysis.manipulation;
    let interactions = manipulation.state.interactions;
    let arm = super::arm::frame(analysis);
    let velocity = super::velocity::frame(analysis);
    let at = |frame: &Frame, point: DVec2| frame.to_px(point) / SIZE;
    let asked = manipulation
        .request
        .map_or(analysis.velocity, |(asked, _)| asked);
    [
        (
            at(&arm, manipulation.state.target()),
            interactions.contains(Interaction::Gradient),
        ),
        (
            at(&arm, analysis.elbow),
            interactions.contains(Interaction::DragArm),
        ),
        (
            at(&arm, analysis.tip),
            interactions.contains(Interaction::DragArm),
        ),
        (
            at(&velocity, asked),
            interactions.contains(Interaction::RequestVelocity),
        ),
    ]
}

/// A sentence for the arm plot's description about the target and gradient.
pub(crate) fn arm_description(analysis: &Analysis) -> String {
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
        pair(manipulation.state.target(), 3),
        pair(manipulation.gradient.position_gradient, 3)
    )
}

/// A sentence for the velocity plot's description about a request.
pub(crate) fn velocity_description(analysis: &Analysis) -> String {
    match analysis.manipulation.request {
        Some((asked, resolved)) => format!(
            " Requested velocity {} m/s; the part no rates can produce is {} m/s.",
            pair(asked, 3),
            pair(resolved.solution.unreachable_part, 3)
        ),
        None => String::new(),
    }
}

/// A vector is drawn unless both components read as 0.000.
fn is_drawn(vector: DVec2) -> bool {
    vector.x.abs() >= 5e-4 || vector.y.abs() >= 5e-4
}
