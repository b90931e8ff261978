//! The squared-distance loss of the tip to a target, its gradient in position
//! and in joint space, and the loss rate computed both ways.

use glam::DVec2;

use crate::arm::{Angles, Arm, JointRates, jacobian, tip_position};
use crate::error::{InputError, Quantity, require_finite};

/// The loss ℓ(p) = ½‖p − target‖² at the current tip and how it changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LossGradient {
    /// ℓ at the current tip, m².
    pub loss: f64,
    /// ∇ₚℓ = p − target, m.
    pub position_gradient: DVec2,
    /// ∇_qℓ = Jᵀ ∇ₚℓ, m²/rad.
    pub joint_gradient: DVec2,
    /// dℓ/dt from the position side, ∇ₚℓ · ṗ, m²/s.
    pub loss_rate_from_position: f64,
    /// dℓ/dt from the joint side, ∇_qℓ · q̇, m²/s; equal to the above up to rounding.
    pub loss_rate_from_joints: f64,
}

/// The loss gradient for the tip at `q` moving with `rates`, towards `target` (m).
pub fn loss_gradient(
    arm: &Arm,
    q: Angles,
    rates: JointRates,
    target: DVec2,
) -> Result<LossGradient, InputError> {
    require_finite(Quantity::Coordinate, target.x)?;
    require_finite(Quantity::Coordinate, target.y)?;
    let j = jacobian(arm, q);
    let position_gradient = tip_position(arm, q) - target;
    let joint_gradient = j.transpose() * position_gradient;
    let tip_velocity = j * rates.to_vec();
    Ok(LossGradient {
        loss: 0.5 * position_gradient.length_squared(),
        position_gradient,
        joint_gradient,
        loss_rate_from_position: position_gradient.dot(tip_velocity),
        loss_rate_from_joints: joint_gradient.dot(rates.to_vec()),
    })
}
