//! The velocity ellipse: the tip velocities that every joint-rate pair of
//! length 1 rad/s produces, J applied to the unit circle. Its semi-axes are
//! the singular values of J, and at a singular configuration it collapses to
//! a segment.

use std::f64::consts::FRAC_PI_2;

use glam::{DMat2, DVec2};

use crate::arm::{Angles, Arm, jacobian};
use crate::singularity::{Singularity, singularity};

/// The image of the unit circle of joint rates under a 2 × 2 matrix.
///
/// J vᵢ = σᵢ uᵢ for i = 1, 2: the rate direction vᵢ (rad/s, unit length)
/// moves the tip along uᵢ at σᵢ m/s.
#[doc(alias = "singular value decomposition")]
#[doc(alias = "manipulability ellipse")]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityEllipse {
    /// σ₁ ≥ σ₂ ≥ 0, the semi-axis lengths in m/rad (m/s per rad/s).
    pub singular_values: [f64; 2],
    /// u₁, u₂: unit directions of the semi-axes in tip-velocity space, at
    /// right angles to each other.
    pub axes: [DVec2; 2],
    /// v₁, v₂: the unit rate directions that J sends onto σ₁u₁ and σ₂u₂.
    /// At rank 1, v₂ is the null-space direction.
    pub rate_directions: [DVec2; 2],
}

impl VelocityEllipse {
    /// The two semi-axes σᵢuᵢ, m/s for rates of 1 rad/s.
    pub fn semi_axes(&self) -> [DVec2; 2] {
        [
            self.axes[0] * self.singular_values[0],
            self.axes[1] * self.singular_values[1],
        ]
    }

    /// True when the ellipse is a segment: σ₂ is exactly 0, as
    /// [`velocity_ellipse`] reports at the straight and folded arm.
    pub fn is_degenerate(&self) -> bool {
        self.singular_values[1] == 0.0
    }

    /// The point of the ellipse reached by the unit rates
    /// v₁ cos `angle` + v₂ sin `angle`, that is σ₁ cos(angle) u₁ + σ₂ sin(angle) u₂.
    pub fn point_at(&self, angle: f64) -> DVec2 {
        let (sin, cos) = angle.sin_cos();
        let [major, minor] = self.semi_axes();
        major * cos + minor * sin
    }
}

/// The ellipse of any 2 × 2 matrix, in closed form.
///
/// Splits M into a scaled rotation (E, H) plus a scaled reflection (F, G):
/// the unit vector at angle t goes to Q·(angle t + α) + R·(angle β − t), which is
/// longest, Q + R, where the two parts line up and shortest, |Q − R|, where
/// they oppose. No iteration and no square root of a difference, so σ₂ keeps
/// its precision when it is small. Rounding can leave σ₂ at 1e-16 for a matrix
/// that is exactly rank 1; [`velocity_ellipse`] knows the arm's singular
/// configurations and reports exactly 0 there.
pub fn ellipse_of_matrix(matrix: DMat2) -> VelocityEllipse {
    // Column-major: x_axis is column 1 (a, c), y_axis column 2 (b, d).
    let (a, c) = (matrix.x_axis.x, matrix.x_axis.y);
    let (b, d) = (matrix.y_axis.x, matrix.y_axis.y);
    let e = (a + d) / 2.0;
    let f = (a - d) / 2.0;
    let g = (c + b) / 2.0;
    let h = (c - b) / 2.0;
    let q = e.hypot(h);
    let r = f.hypot(g);
    let alpha = h.atan2(e);
    let beta = g.atan2(f);
    let rate_angle = (beta - alpha) / 2.0;
    let axis_angle = (beta + alpha) / 2.0;
    let major_axis = DVec2::from_angle(axis_angle);
    // A reflection part larger than the rotation part (det < 0) turns the
    // short axis the other way.
    let minor_axis = if q >= r {
        major_axis.perp()
    } else {
        -major_axis.perp()
    };
    VelocityEllipse {
        singular_values: [q + r, (q - r).abs()],
        axes: [major_axis, minor_axis],
        rate_directions: [
            DVec2::from_angle(rate_angle),
            DVec2::from_angle(rate_angle + FRAC_PI_2),
        ],
    }
}

/// The velocity ellipse of the arm's Jacobian at `q`.
///
/// At the straight and folded configurations ([`Angles::is_singular`]) σ₂ is
/// exactly 0, σ₁ is ‖J‖ (Frobenius), the axes are the reachable and lost
/// directions of [`singularity`], and v₂ is its null-space rate pair, so the
/// readouts agree with the rank everywhere.
///
/// ```
/// use kinematics::{Angles, Arm, velocity_ellipse};
/// let ellipse = velocity_ellipse(&Arm::UNIT, Angles::from_degrees(0.0, 0.0)?);
/// assert_eq!(ellipse.singular_values, [5f64.sqrt(), 0.0]);
/// assert!(ellipse.is_degenerate());
/// # Ok::<(), kinematics::InputError>(())
/// ```
pub fn velocity_ellipse(arm: &Arm, q: Angles) -> VelocityEllipse {
    let j = jacobian(arm, q);
    match singularity(arm, q) {
        Singularity::FullRank { .. } => ellipse_of_matrix(j),
        Singularity::RankOne {
            null_rates,
            reachable,
            lost,
        } => {
            // J = σ₁ u₁ v₁ᵀ, so Jᵀu₁ = σ₁ v₁; column 2 has length L₂ > 0, so σ₁ > 0.
            let sigma = (j.x_axis.length_squared() + j.y_axis.length_squared()).sqrt();
            let along = (j.transpose() * reachable / sigma).normalize_or_zero();
            VelocityEllipse {
                singular_values: [sigma, 0.0],
                axes: [reachable, lost],
                rate_directions: [along, null_rates],
            }
        }
    }
}

/// σ₁ ≥ σ₂ ≥ 0 of the arm's Jacobian at `q`, m/rad; σ₂ is exactly 0 at the
/// straight and folded arm. See [`velocity_ellipse`].
#[doc(alias = "svd")]
pub fn singular_values(arm: &Arm, q: Angles) -> [f64; 2] {
    velocity_ellipse(arm, q).singular_values
}
