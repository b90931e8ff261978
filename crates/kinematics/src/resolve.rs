//! The other direction of ṗ = J q̇: joint rates for a requested tip velocity,
//! by the exact inverse where J has full rank, the Moore–Penrose
//! pseudoinverse, and damped least squares, with the part of the request
//! that no rates can produce.

use glam::{DMat2, DVec2};

use crate::arm::{Angles, Arm, jacobian};
use crate::error::{InputError, Quantity, require_finite};

/// Joint rates for one requested tip velocity, three ways.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateSolution {
    /// J⁻¹ v, rad/s, at full rank; `None` at a singular configuration, where
    /// J has no inverse.
    pub exact: Option<DVec2>,
    /// J⁺ v, rad/s: of the rate pairs whose velocity is closest to v, the
    /// shortest. Equal to `exact` at full rank.
    pub pseudoinverse: DVec2,
    /// (JᵀJ + λ²I)⁻¹ Jᵀ v, rad/s: damped least squares, which trades some
    /// accuracy for rates that stay bounded near a singularity. Equal to
    /// `pseudoinverse` when λ = 0.
    pub damped: DVec2,
    /// J J⁺ v, m/s: the part of v in the column space of J, which the
    /// pseudoinverse rates produce.
    pub reachable_part: DVec2,
    /// v − J J⁺ v, m/s: the part of v along the lost direction, which no rates
    /// can produce; zero at full rank.
    pub unreachable_part: DVec2,
}

/// The Moore–Penrose pseudoinverse J⁺ of the arm's Jacobian at `q`, rad/m.
///
/// At full rank it is J⁻¹. At the straight or folded arm
/// ([`Angles::is_singular`]) J has rank 1, J = σ u vᵀ, and J⁺ = v uᵀ / σ =
/// Jᵀ / ‖J‖², with ‖J‖ the Frobenius norm; J is never zero there because
/// column 2 has length L₂ > 0. The rank is decided from the configuration, as
/// everywhere in this crate, so J⁺ jumps from J⁻¹ (huge entries near the
/// singularity) to the bounded rank-1 formula exactly at it.
#[doc(alias = "Moore-Penrose")]
pub fn pseudoinverse(arm: &Arm, q: Angles) -> DMat2 {
    let j = jacobian(arm, q);
    if q.is_singular() {
        let norm_squared = j.x_axis.length_squared() + j.y_axis.length_squared();
        j.transpose() * (1.0 / norm_squared)
    } else {
        j.inverse()
    }
}

/// The damped least-squares inverse (JᵀJ + λ²I)⁻¹ Jᵀ at `q`, rad/m.
///
/// `damping` λ is in m/rad, the unit of J's entries; only λ² matters, so its
/// sign does not. For λ ≠ 0 the matrix in brackets is positive definite and
/// always invertible; λ = 0 gives [`pseudoinverse`], its limit as λ → 0.
/// Refused if λ is not finite.
#[doc(alias = "Levenberg-Marquardt")]
#[doc(alias = "DLS")]
pub fn damped_inverse(arm: &Arm, q: Angles, damping: f64) -> Result<DMat2, InputError> {
    require_finite(Quantity::Damping, damping)?;
    if damping == 0.0 {
        return Ok(pseudoinverse(arm, q));
    }
    let j = jacobian(arm, q);
    let damped_normal = j.transpose() * j + DMat2::from_diagonal(DVec2::splat(damping * damping));
    Ok(damped_normal.inverse() * j.transpose())
}

/// Rates that produce the tip velocity `velocity` (m/s) at `q`, exactly where
/// possible, by the pseudoinverse and by damped least squares with `damping` λ.
///
/// Refused if a velocity component or λ is not finite.
///
/// ```
/// use kinematics::{Angles, Arm, DVec2, rates_for_velocity};
/// // The straight arm cannot move its tip along itself: (1, 0) is unreachable.
/// let straight = Angles::from_degrees(0.0, 0.0)?;
/// let solution = rates_for_velocity(&Arm::UNIT, straight, DVec2::new(1.0, 0.5), 0.0)?;
/// assert_eq!(solution.exact, None);
/// assert!((solution.pseudoinverse - DVec2::new(0.2, 0.1)).length() < 1e-15);
/// assert_eq!(solution.unreachable_part, DVec2::new(1.0, 0.0));
/// # Ok::<(), kinematics::InputError>(())
/// ```
pub fn rates_for_velocity(
    arm: &Arm,
    q: Angles,
    velocity: DVec2,
    damping: f64,
) -> Result<RateSolution, InputError> {
    require_finite(Quantity::TipVelocity, velocity.x)?;
    require_finite(Quantity::TipVelocity, velocity.y)?;
    let j = jacobian(arm, q);
    let pseudoinverse = pseudoinverse(arm, q) * velocity;
    let damped = damped_inverse(arm, q, damping)? * velocity;
    let reachable_part = j * pseudoinverse;
    // At rank 1 the unreachable part is exactly the projection on the lost
    // direction; subtracting would leave rounding residue in the other component.
    let unreachable_part = if q.is_singular() {
        let along = reachable_direction(j);
        let lost = along.perp();
        let part = lost * lost.dot(velocity);
        let tolerance = 1e-15 * velocity.abs().max_element();
        DVec2::new(snap(part.x, tolerance), snap(part.y, tolerance))
    } else {
        DVec2::ZERO
    };
    Ok(RateSolution {
        exact: (!q.is_singular()).then_some(pseudoinverse),
        pseudoinverse,
        damped,
        reachable_part,
        unreachable_part,
    })
}

/// The unit direction of the longer column of a rank-1 J, which spans its
/// column space.
fn reachable_direction(j: DMat2) -> DVec2 {
    let column = if j.x_axis.length_squared() >= j.y_axis.length_squared() {
        j.x_axis
    } else {
        j.y_axis
    };
    column.normalize_or_zero()
}

/// Rounding residue of a projection to exactly zero, so a velocity along an
/// axis reads as that axis.
fn snap(component: f64, tolerance: f64) -> f64 {
    if component.abs() <= tolerance {
        0.0
    } else {
        component
    }
}
