//! How the step error shrinks with the step: the error of the linear
//! prediction at many durations, and its measured order (the slope of
//! log error against log Δt), which is 2 for small steps of a smooth motion.

use crate::arm::{Angles, Arm, JointRates};
use crate::error::{InputError, Quantity, require_finite};
use crate::step::finite_step;

/// Errors smaller than this fraction of the arm's reach are rounding, not
/// curvature: positions near 1 m carry about 1e-16 m of noise, so 1e-12 of the
/// reach leaves four orders of magnitude for the slope to be read cleanly.
pub const ERROR_FLOOR_PER_REACH: f64 = 1e-12;

/// The two durations the slope is measured from are Δt·r and Δt/r; close
/// enough to read the local slope, far enough apart that rounding in the
/// errors does not show in two decimals.
const SLOPE_RATIO: f64 = 1.05;

/// The step error at one duration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorSample {
    /// Δt, s.
    pub duration: f64,
    /// ‖p_exact − p_linear‖ after Δt with the rates held, m.
    pub error: f64,
}

/// The local order of the step error at a duration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LocalSlope {
    /// d ln e / d ln Δt: 2 where halving Δt quarters the error.
    Measured(f64),
    /// Both rates are zero: nothing moves, so there is no error at any Δt.
    NoMotion,
    /// Δt is zero: there is no step to measure.
    NoStep,
    /// The joints move but the tip error stays below the rounding floor
    /// (the folded arm turned by its shoulder alone spins about a tip that
    /// does not move, so the linear model is exact).
    BelowFloor,
}

impl LocalSlope {
    /// The slope, if there was one to measure.
    pub fn value(self) -> Option<f64> {
        match self {
            LocalSlope::Measured(slope) => Some(slope),
            _ => None,
        }
    }
}

/// The smallest error the slope is measured from, m: [`ERROR_FLOOR_PER_REACH`]
/// times the reach.
pub fn error_floor(arm: &Arm) -> f64 {
    arm.reach() * ERROR_FLOOR_PER_REACH
}

/// The step error at each of `durations` (s), holding `rates` from `q`.
///
/// Refused, naming the duration, if any is negative or not finite, or if the
/// angles overflow on the way.
#[doc(alias = "error curve")]
#[doc(alias = "convergence")]
pub fn step_errors(
    arm: &Arm,
    q: Angles,
    rates: JointRates,
    durations: &[f64],
) -> Result<Vec<ErrorSample>, InputError> {
    durations
        .iter()
        .map(|&duration| {
            finite_step(arm, q, rates, duration).map(|step| ErrorSample {
                duration,
                error: step.error,
            })
        })
        .collect()
}

/// The slope of log error against log duration at `duration`, from the errors
/// at `duration`·1.05 and `duration`/1.05.
///
/// Never NaN: zero rates, a zero duration and errors below [`error_floor`]
/// are reported as such instead of as a ratio of zeros.
///
/// ```
/// use kinematics::{Angles, Arm, JointRates, LocalSlope, local_slope};
/// let q = Angles::from_degrees(0.0, 90.0)?;
/// let rates = JointRates::new(0.5, -0.5)?;
/// let slope = local_slope(&Arm::UNIT, q, rates, 0.01)?.value().unwrap();
/// assert!((slope - 2.0).abs() < 1e-3);
/// # Ok::<(), kinematics::InputError>(())
/// ```
pub fn local_slope(
    arm: &Arm,
    q: Angles,
    rates: JointRates,
    duration: f64,
) -> Result<LocalSlope, InputError> {
    require_finite(Quantity::Duration, duration)?;
    if duration < 0.0 {
        return Err(InputError::NegativeDuration { value: duration });
    }
    if rates.shoulder() == 0.0 && rates.elbow() == 0.0 {
        return Ok(LocalSlope::NoMotion);
    }
    if duration == 0.0 {
        return Ok(LocalSlope::NoStep);
    }
    let longer = finite_step(arm, q, rates, duration * SLOPE_RATIO)?.error;
    let shorter = finite_step(arm, q, rates, duration / SLOPE_RATIO)?.error;
    let floor = error_floor(arm);
    if !(longer >= floor && shorter >= floor) {
        return Ok(LocalSlope::BelowFloor);
    }
    Ok(LocalSlope::Measured(
        (longer / shorter).ln() / (2.0 * SLOPE_RATIO.ln()),
    ))
}
