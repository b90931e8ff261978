//! Inverse kinematics of the two-link arm: the joint angles that put the tip
//! on a given point, in closed form by the law of cosines. A point the tip
//! cannot reach is replaced by the nearest point it can, on the boundary of
//! the ring L₁ − L₂ ≤ ‖p‖ ≤ L₁ + L₂.

use std::f64::consts::PI;

use glam::DVec2;

use crate::arm::{Angles, Arm};
use crate::error::{InputError, Quantity, require_finite};

/// Which of the two mirror-image elbow poses that reach the same point.
///
/// Both branches meet where the arm is straight or folded, so a drag that
/// passes through those poses keeps the branch it had; see [`ElbowBranch::of`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ElbowBranch {
    /// q₂ ≥ 0: the forearm bends counter-clockwise from link 1.
    #[default]
    CounterClockwise,
    /// q₂ < 0: the forearm bends clockwise from link 1.
    Clockwise,
}

impl ElbowBranch {
    /// The branch of `q`, or `None` when the elbow is exactly straight or
    /// folded and both branches describe it.
    pub fn of(q: Angles) -> Option<ElbowBranch> {
        if q.is_singular() {
            None
        } else if q.elbow().sin() > 0.0 {
            Some(ElbowBranch::CounterClockwise)
        } else {
            Some(ElbowBranch::Clockwise)
        }
    }

    /// The other branch.
    pub fn flipped(self) -> ElbowBranch {
        match self {
            ElbowBranch::CounterClockwise => ElbowBranch::Clockwise,
            ElbowBranch::Clockwise => ElbowBranch::CounterClockwise,
        }
    }

    fn sign(self) -> f64 {
        match self {
            ElbowBranch::CounterClockwise => 1.0,
            ElbowBranch::Clockwise => -1.0,
        }
    }
}

/// Whether the requested point was reachable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reach {
    /// The tip is on the requested point.
    Reached,
    /// The point was farther than L₁ + L₂; the tip is on the outer circle, arm straight.
    BeyondOuter,
    /// The point was nearer than |L₁ − L₂|; the tip is on the inner circle, arm folded.
    InsideInner,
}

/// The angles that put the tip on a point, or on the nearest reachable one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution {
    /// q₁ in (−π, π] and q₂ in [−π, π], radians.
    pub angles: Angles,
    /// Where the tip is with these angles, m: the requested point when it
    /// was reachable, else the nearest point of the boundary along the same ray.
    pub tip: DVec2,
    /// Whether, and which way, the point was out of reach.
    pub reach: Reach,
}

/// The joint angles that place the tip at `target` (m) on `branch`.
///
/// The elbow angle comes from the law of cosines,
/// cos q₂ = (‖p‖² − L₁² − L₂²) / (2 L₁ L₂), and the shoulder angle from the
/// direction of p less the angle link 2 adds: q₁ = atan2(p) − atan2(L₂ sin q₂, L₁ + L₂ cos q₂).
///
/// A target beyond L₁ + L₂ is moved in along its ray to the outer circle
/// (q₂ = 0 exactly, the straight arm); one nearer than |L₁ − L₂| is moved out
/// to the inner circle (q₂ = ±π exactly, the folded arm), so both boundaries
/// are the exact singular configurations. A target on the shoulder itself, which
/// has no direction, is treated as lying along +x. Refused only if a coordinate
/// is not finite.
///
/// ```
/// use kinematics::{Arm, DVec2, ElbowBranch, Reach, solve_ik, tip_position};
/// let ik = solve_ik(&Arm::UNIT, DVec2::new(1.0, 1.0), ElbowBranch::CounterClockwise)?;
/// assert_eq!((ik.angles.shoulder(), ik.angles.elbow()), (0.0, std::f64::consts::FRAC_PI_2));
/// let far = solve_ik(&Arm::UNIT, DVec2::new(3.0, 4.0), ElbowBranch::CounterClockwise)?;
/// assert_eq!(far.reach, Reach::BeyondOuter);
/// assert!((far.tip - DVec2::new(1.2, 1.6)).length() < 1e-12);
/// # Ok::<(), kinematics::InputError>(())
/// ```
pub fn solve_ik(arm: &Arm, target: DVec2, branch: ElbowBranch) -> Result<IkSolution, InputError> {
    require_finite(Quantity::Coordinate, target.x)?;
    require_finite(Quantity::Coordinate, target.y)?;
    let (upper, fore) = (arm.upper_len(), arm.fore_len());
    let outer = upper + fore;
    let inner = (upper - fore).abs();
    // `length` of a vector near f64::MAX overflows; its direction does not need it.
    let distance = target.length();
    let direction = if distance > 0.0 && distance.is_finite() {
        target / distance
    } else if target == DVec2::ZERO {
        DVec2::X
    } else {
        (target / target.abs().max_element()).normalize_or(DVec2::X)
    };
    // atan2 of the point itself where it has a direction: the same angle as
    // the unit vector's, without the rounding of the division.
    let heading = if distance > 0.0 {
        target.y.atan2(target.x)
    } else {
        direction.y.atan2(direction.x)
    };

    if distance > outer {
        let angles = Angles::new(wrap(heading), 0.0)?;
        return Ok(IkSolution {
            angles,
            tip: direction * outer,
            reach: Reach::BeyondOuter,
        });
    }
    if distance < inner {
        // Folded: the tip is at (L₁ − L₂) along link 1, so link 1 points
        // towards the target when L₁ > L₂ and away from it otherwise.
        let shoulder = if upper > fore { heading } else { heading + PI };
        let angles = Angles::new(wrap(shoulder), branch.sign() * PI)?;
        return Ok(IkSolution {
            angles,
            tip: direction * inner,
            reach: Reach::InsideInner,
        });
    }
    // ‖p‖² directly, not ‖p‖ squared: (1, 1) must give cos q₂ = 0 exactly.
    let distance_squared = target.length_squared();
    // Not `f64::clamp`: its panic message would pull float formatting into the module.
    #[allow(clippy::manual_clamp)]
    let cos_elbow = ((distance_squared - upper * upper - fore * fore) / (2.0 * upper * fore))
        .max(-1.0)
        .min(1.0);
    // `+ 0.0` turns a −0 elbow (acos(1) on the clockwise branch) into +0.
    let elbow = branch.sign() * cos_elbow.acos() + 0.0;
    let (sin_elbow, cos_elbow) = elbow.sin_cos();
    let shoulder = heading - (fore * sin_elbow).atan2(upper + fore * cos_elbow);
    Ok(IkSolution {
        angles: Angles::new(wrap(shoulder), elbow)?,
        tip: target,
        reach: Reach::Reached,
    })
}

/// The angle in (−π, π].
fn wrap(angle: f64) -> f64 {
    if angle > PI {
        angle - 2.0 * PI
    } else if angle <= -PI {
        angle + 2.0 * PI
    } else {
        angle
    }
}
