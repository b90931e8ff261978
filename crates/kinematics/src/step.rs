//! A finite move with the joint rates held constant: the linear prediction
//! from the frozen Jacobian against the exact nonlinear position.

use glam::DVec2;

use crate::arm::{Angles, Arm, JointRates, jacobian, tip_position};
use crate::error::{InputError, Quantity, require_finite};

/// What happens to the tip when the rates are held for a duration Δt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FiniteStep {
    /// Δq = q̇ Δt, radians.
    pub angle_change: DVec2,
    /// f(q), where the step starts, m.
    pub start: DVec2,
    /// f(q) + J(q) Δq, the first-order model with J frozen at the start, m.
    pub linear: DVec2,
    /// f(q + Δq), evaluated directly, m.
    pub exact: DVec2,
    /// ‖exact − linear‖, m, measured with the shoulder at 0 (see [`finite_step`]).
    pub error: f64,
}

/// Holds `rates` constant for `duration` seconds from `q`.
///
/// The duration must be finite and not negative; angles that overflow on the
/// way are refused too.
pub fn finite_step(
    arm: &Arm,
    q: Angles,
    rates: JointRates,
    duration: f64,
) -> Result<FiniteStep, InputError> {
    require_finite(Quantity::Duration, duration)?;
    if duration < 0.0 {
        return Err(InputError::NegativeDuration { value: duration });
    }
    let angle_change = rates.to_vec() * duration;
    let end = q.moved_by(angle_change)?;
    let start = tip_position(arm, q);
    let linear = start + jacobian(arm, q) * angle_change;
    let exact = tip_position(arm, end);
    // Turning the shoulder turns the start, the prediction and the end together, so the
    // error's length does not depend on q₁. It is measured with the shoulder at 0, which
    // makes it the same to the last bit for every q₁: a view can then reuse everything that
    // depends only on the error (the step-error plot) while a reader drags the shoulder.
    let error = if q.shoulder() == 0.0 {
        exact.distance(linear)
    } else {
        let level = Angles::new(0.0, q.elbow())?;
        let level_linear = tip_position(arm, level) + jacobian(arm, level) * angle_change;
        tip_position(arm, level.moved_by(angle_change)?).distance(level_linear)
    };
    Ok(FiniteStep {
        angle_change,
        start,
        linear,
        exact,
        error,
    })
}
