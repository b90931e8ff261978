//! Every number the experiment shows, computed once per update by the core.

use kinematics::{
    Angles, Arm, Contributions, DMat2, DVec2, ErrorSample, FiniteStep, InputError, JointRates,
    LocalSlope, Pose, Singularity, VelocityEllipse, contributions, elbow_position, error_floor,
    finite_step, jacobian, local_slope, pose_at, singularity, tip_position, velocity_ellipse,
};

use crate::controls::{ControlId, Controls};
use crate::manipulation::settle;
use crate::manipulation_view::{ManipulationAnalysis, analyse_manipulation};
use crate::memo::{Memo, memoised};
use crate::options::ViewOptions;

/// Durations on the convergence curve: 10 per decade from 10⁻³ s to 1 s. Each segment then
/// spans about 9 px of the plot, smooth even where fast rates bend the curve, at half the
/// finite steps and coordinates per update of 20 per decade.
pub const CURVE_POINTS: usize = 31;
/// Points on the exact tip path over the step: 16 chords, within about a pixel of the arc
/// even for the longest, fastest step the sliders allow.
pub const PATH_POINTS: usize = 17;

/// The first duration of each decade on the curve; the rest of a decade are
/// multiples of 10^(1/10), so no general power function is needed.
const DECADES: [f64; 3] = [1e-3, 1e-2, 1e-1];
const PER_DECADE: usize = 10;
const TENTH_DECADE: f64 = 1.258_925_411_794_167_2;

/// The kinematics of one experiment state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Analysis {
    /// The control values this was computed from.
    pub controls: Controls,
    /// The overlays and the motion control's position.
    pub options: ViewOptions,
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
    /// The image of the unit circle of rates under J, and the singular values.
    pub ellipse: VelocityEllipse,
    /// The finite step over Δt.
    pub step: FiniteStep,
    /// The step error against Δt, and its local slope at the current Δt.
    pub convergence: Convergence,
    /// The arm part way through the step, and the exact path over all of it.
    pub motion: Motion,
    /// The loss and gradients, a requested velocity's rates, a held tip.
    pub manipulation: ManipulationAnalysis,
}

/// The step error over a range of durations for the current posture and rates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Convergence {
    /// The error at each of [`CURVE_POINTS`] durations from 10⁻³ s to 1 s.
    pub samples: [ErrorSample; CURVE_POINTS],
    /// d ln e / d ln Δt at the current Δt, or why there is none.
    pub slope: LocalSlope,
    /// Errors below this (m) are rounding, not curvature.
    pub floor: f64,
}

/// The motion during the step with the rates held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// How far into the step the arm is drawn, s.
    pub time: f64,
    /// The arm at that time.
    pub pose: Pose,
    /// The linear prediction at that time, f(q) + J(q) q̇ t, m.
    pub linear: DVec2,
    /// The exact tip path from the start to the end of the step, m.
    pub path: [DVec2; PATH_POINTS],
}

/// Computes everything for `controls` with the lesson's one-metre arm, every
/// overlay on and the arm at the start of the step.
pub fn analyse(controls: &Controls) -> Result<Analysis, InputError> {
    analyse_with(controls, &ViewOptions::default())
}

/// Computes everything for `controls` and `options`.
pub fn analyse_with(controls: &Controls, options: &ViewOptions) -> Result<Analysis, InputError> {
    // A requested velocity sets the rates. The widget settles before it
    // renders too, to move the sliders; settling twice changes nothing.
    let (settled, manipulation) = settle(controls, &options.manipulation);
    let controls = &settled;
    let mut settled_options = *options;
    settled_options.manipulation = manipulation;
    let options = &settled_options;
    let arm = manipulation.arm();
    let angles = Angles::from_degrees(
        controls.get(ControlId::ShoulderAngle),
        controls.get(ControlId::ElbowAngle),
    )?;
    let rates = JointRates::new(
        controls.get(ControlId::ShoulderRate),
        controls.get(ControlId::ElbowRate),
    )?;
    let duration = controls.get(ControlId::Duration);
    let contributions = contributions(&arm, angles, rates);
    Ok(Analysis {
        controls: *controls,
        options: *options,
        arm,
        angles,
        rates,
        elbow: elbow_position(&arm, angles),
        tip: tip_position(&arm, angles),
        jacobian: jacobian(&arm, angles),
        contributions,
        velocity: contributions.total(),
        singularity: singularity(&arm, angles),
        ellipse: velocity_ellipse(&arm, angles),
        step: finite_step(&arm, angles, rates, duration)?,
        convergence: convergence(&arm, angles, rates, duration)?,
        motion: motion(&arm, angles, rates, duration, options.motion_fraction())?,
        manipulation: analyse_manipulation(controls, &manipulation, angles, rates)?,
    })
}

/// The durations of the convergence curve, in order.
pub fn curve_durations() -> [f64; CURVE_POINTS] {
    std::array::from_fn(|index| match DECADES.get(index / PER_DECADE) {
        Some(decade) => decade * TENTH_DECADE.powi((index % PER_DECADE) as i32),
        None => 1.0,
    })
}

fn convergence(
    arm: &Arm,
    angles: Angles,
    rates: JointRates,
    duration: f64,
) -> Result<Convergence, InputError> {
    // Nothing here depends on q₁ (see `kinematics::finite_step`), so it is computed with the
    // shoulder at 0, where a finite step is evaluated once rather than twice, and kept: while
    // a reader drags the shoulder, the 31 steps are not redone.
    thread_local! {
        static MEMO: Memo<(Arm, f64, JointRates, f64), Result<Convergence, InputError>> =
            const { Memo::new(Vec::new()) };
    }
    let key = (*arm, angles.elbow(), rates, duration);
    memoised(&MEMO, key, || {
        let level = Angles::new(0.0, angles.elbow())?;
        let mut samples = [ErrorSample {
            duration: 0.0,
            error: 0.0,
        }; CURVE_POINTS];
        for (sample, duration) in samples.iter_mut().zip(curve_durations()) {
            *sample = ErrorSample {
                duration,
                error: finite_step(arm, level, rates, duration)?.error,
            };
        }
        Ok(Convergence {
            samples,
            slope: local_slope(arm, level, rates, duration)?,
            floor: error_floor(arm),
        })
    })
}

fn motion(
    arm: &Arm,
    angles: Angles,
    rates: JointRates,
    duration: f64,
    fraction: f64,
) -> Result<Motion, InputError> {
    let time = duration * fraction;
    let mut path = [DVec2::ZERO; PATH_POINTS];
    let last = (PATH_POINTS - 1) as f64;
    for (index, point) in path.iter_mut().enumerate() {
        // At the last index the factor is exactly 1, so the path ends on the
        // exact step bit for bit.
        *point = pose_at(arm, angles, rates, duration * (index as f64 / last))?.tip;
    }
    Ok(Motion {
        time,
        pose: pose_at(arm, angles, rates, time)?,
        linear: finite_step(arm, angles, rates, time)?.linear,
        path,
    })
}
