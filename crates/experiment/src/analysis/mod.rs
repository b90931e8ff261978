//! Layer 3, every number the experiment shows, computed once per update by the core: the
//! kinematics, the finite step and its error curve, the motion over the step, the interactions'
//! numbers, and where each plot's data lands (its frame) and where each handle sits.

mod figures;
mod frame;
mod handles;
mod manipulation;

use kinematics::{
    Angles, Arm, Contributions, DMat2, DVec2, ErrorSample, FiniteStep, InputError, JointRates,
    LocalSlope, Pose, Singularity, VelocityEllipse, contributions, error_floor, finite_step,
    jacobian, joint_positions, local_slope, pose_at, singularity, tip_path_into, velocity_ellipse,
};

pub use figures::{Contributions as FigureContributions, Figures};
pub use frame::{
    DETAIL_THRESHOLD, DetailFrame, Frame, INNER, LEFT, LogFrame, MAX_TICKS, MAX_Y_DECADES, SIZE,
    TOP,
};
pub(crate) use frame::{decade_at_or_below, log10_or};
pub use handles::{Handle, HandleSpot};
pub use manipulation::ManipulationAnalysis;

use crate::memo::{Memo, memoised};
use crate::spec::{Interaction, Overlay};
use crate::state::{ControlId, Controls, ViewOptions, settle};
use handles::handle_spots;
use manipulation::analyse_manipulation;

/// The ellipse is J applied to unit rates, a velocity in m/s; drawn as the displacement over
/// this many seconds it shares the arm plot's metres and stays about the size of a link.
pub const ELLIPSE_SECONDS: f64 = 0.5;

/// The decades of the step-error plot's Δt axis: 10⁻³ s to 10⁰ s.
pub const DURATION_DECADES: [i32; 2] = [-3, 0];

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
    /// Where each plot's data lands.
    pub frames: Frames,
    /// Where each handle sits, in [`Handle::ALL`] order.
    pub handles: [HandleSpot; 4],
}

/// The frame of each plot for one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frames {
    /// The arm plot: the reach and every point drawn, with the interactions' target and
    /// gradient arrow.
    pub arm: Frame,
    /// The velocity plot: every arrow, and a requested velocity.
    pub velocity: Frame,
    /// The step-error plot: whole decades that hold the curve and the current step.
    pub convergence: LogFrame,
    /// The close-up of the step's end: the linear prediction and the exact step.
    pub detail: DetailFrame,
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
    let (elbow, tip) = joint_positions(&arm, angles);
    let velocity = contributions.total();
    let ellipse = velocity_ellipse(&arm, angles);
    let step = finite_step(&arm, angles, rates, duration)?;
    let convergence = convergence(&arm, angles, rates, duration)?;
    let manipulation = analyse_manipulation(controls, &manipulation, angles, rates)?;
    let frames = Frames {
        arm: arm_frame(
            &arm,
            options,
            [elbow, tip, step.linear, step.exact],
            tip,
            &ellipse,
            &manipulation,
        ),
        velocity: velocity_frame(&contributions, velocity, &manipulation),
        convergence: convergence_frame(&convergence, step.error),
        detail: DetailFrame::fit(step.linear, step.exact, step.error),
    };
    let requested = manipulation.request.map_or(velocity, |(asked, _)| asked);
    let handles = handle_spots(
        [manipulation.state.target(), elbow, tip, requested],
        frames.arm,
        frames.velocity,
        manipulation.state.interactions,
    );
    Ok(Analysis {
        controls: *controls,
        options: *options,
        arm,
        angles,
        rates,
        elbow,
        tip,
        jacobian: jacobian(&arm, angles),
        contributions,
        velocity,
        singularity: singularity(&arm, angles),
        ellipse,
        step,
        convergence,
        motion: motion(&arm, angles, rates, duration, options.motion_fraction())?,
        manipulation,
        frames,
        handles,
    })
}

/// The arm plot's frame: the reach and `points`, the ellipse at the tip when it is drawn, and
/// the gradient view's target and arrow head when that is on.
fn arm_frame(
    arm: &Arm,
    options: &ViewOptions,
    points: [DVec2; 4],
    tip: DVec2,
    ellipse: &VelocityEllipse,
    manipulation: &ManipulationAnalysis,
) -> Frame {
    let widest = |extent: f64, point: &DVec2| extent.max(point.x.abs()).max(point.y.abs());
    let mut extent = points.iter().fold(arm.reach(), widest);
    if options.overlays.contains(Overlay::Ellipse) {
        let [major, minor] = ellipse.semi_axes().map(|axis| axis * ELLIPSE_SECONDS);
        // Half the ellipse's bounding box: the widest reach of σ₁cos t u₁ + σ₂sin t u₂ per axis.
        let ellipse_half = DVec2::new(major.x.hypot(minor.x), major.y.hypot(minor.y));
        extent = widest(extent, &(tip.abs() + ellipse_half));
    }
    if manipulation
        .state
        .interactions
        .contains(Interaction::Gradient)
    {
        let target = manipulation.state.target();
        let gradient_head = tip + manipulation.gradient.position_gradient;
        extent = [target, gradient_head].iter().fold(extent, widest);
    }
    Frame::fit(extent, 1.0)
}

/// The velocity plot's frame: every arrow, and a requested velocity.
fn velocity_frame(
    contributions: &Contributions,
    velocity: DVec2,
    manipulation: &ManipulationAnalysis,
) -> Frame {
    let requested = manipulation
        .request
        .map_or(0.0, |(asked, _)| asked.x.abs().max(asked.y.abs()));
    let extent = [contributions.shoulder, contributions.elbow, velocity]
        .iter()
        .fold(requested, |widest, v| widest.max(v.x.abs()).max(v.y.abs()));
    Frame::fit(extent, 1.0)
}

/// The step-error plot's frame: the curve's errors and the current step's, above the floor.
fn convergence_frame(convergence: &Convergence, error: f64) -> LogFrame {
    let [low, high] = DURATION_DECADES;
    LogFrame::fit(
        low,
        high,
        convergence
            .samples
            .iter()
            .map(|sample| sample.error)
            .chain(std::iter::once(error)),
        convergence.floor,
    )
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
    memoised(
        &MEMO,
        (*arm, angles.elbow(), rates, duration),
        |&(arm, elbow, rates, duration)| {
            let level = Angles::new(0.0, elbow)?;
            let mut samples = [ErrorSample {
                duration: 0.0,
                error: 0.0,
            }; CURVE_POINTS];
            for (sample, duration) in samples.iter_mut().zip(curve_durations()) {
                *sample = ErrorSample {
                    duration,
                    error: finite_step(&arm, level, rates, duration)?.error,
                };
            }
            Ok(Convergence {
                samples,
                slope: local_slope(&arm, level, rates, duration)?,
                floor: error_floor(&arm),
            })
        },
    )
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
    tip_path_into(arm, angles, rates, duration, &mut path)?;
    Ok(Motion {
        time,
        pose: pose_at(arm, angles, rates, time)?,
        linear: finite_step(arm, angles, rates, time)?.linear,
        path,
    })
}
