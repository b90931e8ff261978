//! The exact motion during a step: with the rates held, the angles move
//! linearly in time, q(t) = q + q̇t, and the tip follows the nonlinear path
//! f(q(t)), an arc where the linear prediction runs along a straight line.

use glam::DVec2;

use crate::arm::{
    Angles, Arm, JointRates, joint_positions, link_directions, tip_from_directions, tip_position,
};
use crate::error::{InputError, Quantity, require_finite};

/// The most points [`tip_path`] returns, so a careless count cannot ask for
/// more memory than a drawing needs.
pub const MAX_PATH_POINTS: usize = 4096;

/// The arm part way through a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// q + q̇t, radians.
    pub angles: Angles,
    /// The elbow, m.
    pub elbow: DVec2,
    /// The tip, m.
    pub tip: DVec2,
}

/// The arm `time` seconds after `q` with `rates` held.
///
/// `time` must be finite and not negative; angles that overflow are refused.
pub fn pose_at(arm: &Arm, q: Angles, rates: JointRates, time: f64) -> Result<Pose, InputError> {
    let angles = angles_at(q, rates, time)?;
    let (elbow, tip) = joint_positions(arm, angles);
    Ok(Pose { angles, elbow, tip })
}

/// The tip of [`pose_at`] alone, without the elbow's trigonometry.
pub fn tip_at(arm: &Arm, q: Angles, rates: JointRates, time: f64) -> Result<DVec2, InputError> {
    Ok(tip_position(arm, angles_at(q, rates, time)?))
}

/// The joint angles `time` seconds after `q` with `rates` held.
fn angles_at(q: Angles, rates: JointRates, time: f64) -> Result<Angles, InputError> {
    require_finite(Quantity::Duration, time)?;
    if time < 0.0 {
        return Err(InputError::NegativeDuration { value: time });
    }
    q.moved_by(rates.to_vec() * time)
}

/// `count` tip positions at evenly spaced times from 0 to `duration`, both
/// included: the exact path over the step.
///
/// The first point is f(q) and the last is exactly the exact step of
/// [`crate::finite_step`]. A count of 0 gives no points, 1 only the start,
/// and counts above [`MAX_PATH_POINTS`] are treated as that. A duration that
/// is negative or not finite, or an end q + q̇·duration that overflows, is
/// refused whatever the count.
#[doc(alias = "motion samples")]
pub fn tip_path(
    arm: &Arm,
    q: Angles,
    rates: JointRates,
    duration: f64,
    count: usize,
) -> Result<Vec<DVec2>, InputError> {
    let mut points = vec![DVec2::ZERO; count.min(MAX_PATH_POINTS)];
    tip_path_into(arm, q, rates, duration, &mut points)?;
    Ok(points)
}

/// Between two points of a path worked out from their angles, this many are turned on from the
/// one before; see [`tip_path_into`].
const TURNED_POINTS: usize = 15;

/// [`tip_path`] written into `points`, one per time, without allocating: for a path drawn on
/// every update.
///
/// From one point to the next each link turns through the same angle, so most points are the
/// one before with both links' directions turned by that fixed rotation, which costs a few
/// multiplications where working a point out from its angles costs two sines and cosines. Every
/// sixteenth point and the last are worked out from their angles, so rounding cannot build up
/// along a long path: for angle changes of a few turns the turned points stay within 1e-14 of
/// the arm's reach of the tip at their time (a drawing needs 1e-3), and the path ends exactly on
/// the step.
pub fn tip_path_into(
    arm: &Arm,
    q: Angles,
    rates: JointRates,
    duration: f64,
    points: &mut [DVec2],
) -> Result<(), InputError> {
    // Refuses a bad duration and angles that overflow; those before the end are smaller.
    let end = angles_at(q, rates, duration)?;
    let angle_change = rates.to_vec() * duration;
    let Some(last) = points.len().checked_sub(1) else {
        return Ok(());
    };
    let intervals = last.max(1) as f64;
    // The turn of link 1 and of link 2 (whose angle is q₁ + q₂) over one interval.
    let (upper_turn, fore_turn) = link_directions(Angles::new(
        angle_change.x / intervals,
        angle_change.y / intervals,
    )?);
    let (mut upper, mut fore) = (DVec2::X, DVec2::X);
    for (index, point) in points.iter_mut().enumerate() {
        if index == last && index > 0 {
            // At the last point the fraction is exactly 1, so Δq is the step's own q̇Δt and
            // the path ends on the exact step, not a rounding away.
            *point = tip_position(arm, end);
        } else if index % (TURNED_POINTS + 1) == 0 {
            (upper, fore) = link_directions(q.moved_by(angle_change * (index as f64 / intervals))?);
            *point = tip_from_directions(arm, upper, fore);
        } else {
            upper = upper_turn.rotate(upper);
            fore = fore_turn.rotate(fore);
            *point = tip_from_directions(arm, upper, fore);
        }
    }
    Ok(())
}
