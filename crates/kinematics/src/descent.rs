//! Gradient descent on the squared-distance loss ℓ = ½‖f(q) − target‖² in
//! joint space: one step q ← q − η ∇_qℓ, with ∇_qℓ = Jᵀ(f(q) − target).

use glam::DVec2;

use crate::arm::{Angles, Arm, JointRates, tip_position};
use crate::error::{InputError, Quantity, require_finite};
use crate::gradient::loss_gradient;

/// One step down the loss gradient and what it did to the loss.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DescentStep {
    /// The angles after the step, radians.
    pub angles: Angles,
    /// −η ∇_qℓ, the change in the angles, radians.
    pub angle_change: DVec2,
    /// ℓ before the step, m².
    pub loss_before: f64,
    /// ℓ after the step, evaluated at the new tip, m².
    pub loss_after: f64,
}

/// Moves `q` by −`step_size` · ∇_qℓ for the loss towards `target` (m).
///
/// `step_size` η is in rad²/m², so that η times a gradient in m²/rad is an
/// angle. A small enough η always lowers the loss unless the gradient is zero
/// (at the target, or where the arm's reach is stretched straight at or
/// folded away from it); too large an η can overshoot. Refused if η or a
/// target coordinate is not finite, or if the new angles overflow.
///
/// ```
/// use kinematics::{Angles, Arm, DVec2, descend};
/// let q = Angles::from_degrees(0.0, 90.0)?;
/// let step = descend(&Arm::UNIT, q, DVec2::new(1.0, 2.0), 0.2)?;
/// // ∇_qℓ = (−1, 0): the shoulder turns by +0.2 rad and the loss falls below 0.5 m².
/// assert_eq!(step.angle_change, DVec2::new(0.2, 0.0));
/// assert!(step.loss_after < step.loss_before);
/// # Ok::<(), kinematics::InputError>(())
/// ```
pub fn descend(
    arm: &Arm,
    q: Angles,
    target: DVec2,
    step_size: f64,
) -> Result<DescentStep, InputError> {
    require_finite(Quantity::StepSize, step_size)?;
    let gradient = loss_gradient(arm, q, JointRates::default(), target)?;
    let angle_change = -gradient.joint_gradient * step_size;
    let angles = q.moved_by(angle_change)?;
    Ok(DescentStep {
        angles,
        angle_change,
        loss_before: gradient.loss,
        loss_after: 0.5 * (tip_position(arm, angles) - target).length_squared(),
    })
}
