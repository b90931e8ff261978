//! Every number the experiment shows, computed once per update by the core.

use kinematics::{
    Angles, Arm, Contributions, DMat2, DVec2, FiniteStep, InputError, JointRates, Singularity,
    contributions, elbow_position, finite_step, jacobian, singularity, tip_position,
};

use crate::controls::{ControlId, Controls};

/// The kinematics of one experiment state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Analysis {
    /// The control values this was computed from.
    pub controls: Controls,
    /// The arm.
    pub arm: Arm,
    /// Joint angles, radians.
    pub angles: Angles,
    /// Joint rates, rad/s.
    pub rates: JointRates,
    /// Elbow position, m.
    pub elbow: DVec2,
    /// Tip position, m.
    pub tip: DVec2,
    /// The position Jacobian, m/rad.
    pub jacobian: DMat2,
    /// Each joint's contribution to the tip velocity, m/s.
    pub contributions: Contributions,
    /// The tip velocity, m/s.
    pub velocity: DVec2,
    /// Rank, determinant and null space.
    pub singularity: Singularity,
    /// The finite step over Δt.
    pub step: FiniteStep,
}

/// Computes everything for `controls` with the lesson's one-metre arm.
pub fn analyse(controls: &Controls) -> Result<Analysis, InputError> {
    let arm = Arm::UNIT;
    let angles = Angles::from_degrees(
        controls.get(ControlId::ShoulderAngle),
        controls.get(ControlId::ElbowAngle),
    )?;
    let rates = JointRates::new(
        controls.get(ControlId::ShoulderRate),
        controls.get(ControlId::ElbowRate),
    )?;
    let contributions = contributions(&arm, angles, rates);
    Ok(Analysis {
        controls: *controls,
        arm,
        angles,
        rates,
        elbow: elbow_position(&arm, angles),
        tip: tip_position(&arm, angles),
        jacobian: jacobian(&arm, angles),
        contributions,
        velocity: contributions.total(),
        singularity: singularity(&arm, angles),
        step: finite_step(&arm, angles, rates, controls.get(ControlId::Duration))?,
    })
}
