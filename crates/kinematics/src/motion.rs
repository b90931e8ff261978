//! The exact motion during a step: with the rates held, the angles move
//! linearly in time, q(t) = q + q̇t, and the tip follows the nonlinear path
//! f(q(t)), an arc where the linear prediction runs along a straight line.

use glam::DVec2;

use crate::arm::{Angles, Arm, JointRates, joint_positions, tip_position};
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
/// and counts above [`MAX_PATH_POINTS`] are treated as that.
#[doc(alias = "motion samples")]
pub fn tip_path(
    arm: &Arm,
    q: Angles,
    rates: JointRates,
    duration: f64,
    count: usize,
) -> Result<Vec<DVec2>, InputError> {
    require_finite(Quantity::Duration, duration)?;
    if duration < 0.0 {
        return Err(InputError::NegativeDuration { value: duration });
    }
    let count = count.min(MAX_PATH_POINTS);
    let last = count.saturating_sub(1).max(1) as f64;
    let angle_change = rates.to_vec() * duration;
    (0..count)
        .map(|index| {
            // At the last point the fraction is exactly 1, so Δq is the step's
            // own q̇Δt and the path ends on the exact step, not a rounding away.
            let fraction = index as f64 / last;
            q.moved_by(angle_change * fraction)
                .map(|angles| tip_position(arm, angles))
        })
        .collect()
}
