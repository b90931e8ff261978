//! Rank, determinant and, at a singular configuration, the null-space rates
//! and the one velocity direction the tip can still take.

use glam::DVec2;

use crate::arm::{Angles, Arm, jacobian};

/// How the Jacobian at a configuration maps joint rates to tip velocities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Singularity {
    /// Rank 2: every tip velocity is reachable.
    FullRank {
        /// det J = L₁L₂ sin q₂, m²/rad².
        determinant: f64,
    },
    /// Rank 1: the arm is straight or folded and the columns are parallel.
    RankOne {
        /// A unit rate pair (rad/s) that gives zero tip velocity; its shoulder
        /// component is positive (or, if zero, its elbow component).
        null_rates: DVec2,
        /// The unit direction every tip velocity lies along; its first non-zero
        /// component is positive.
        reachable: DVec2,
        /// The unit direction no rate pair can move the tip along, perpendicular
        /// to `reachable`; its first non-zero component is positive.
        lost: DVec2,
    },
}

impl Singularity {
    /// 2 at full rank, 1 at a singular configuration.
    pub fn rank(&self) -> u8 {
        match self {
            Singularity::FullRank { .. } => 2,
            Singularity::RankOne { .. } => 1,
        }
    }

    /// The determinant, exactly 0 at a singular configuration.
    pub fn determinant(&self) -> f64 {
        match *self {
            Singularity::FullRank { determinant } => determinant,
            Singularity::RankOne { .. } => 0.0,
        }
    }
}

/// det J = L₁L₂ sin q₂ in m²/rad², exactly 0 when [`Angles::is_singular`].
#[doc(alias = "manipulability")]
pub fn determinant(arm: &Arm, q: Angles) -> f64 {
    if q.is_singular() {
        0.0
    } else {
        arm.upper_len() * arm.fore_len() * q.elbow().sin()
    }
}

/// The rank of J: 1 when the elbow is exactly straight or folded, else 2.
///
/// The decision comes from the configuration, not from comparing a computed
/// determinant with a threshold: with positive link lengths det J vanishes
/// exactly at q₂ = 0 and q₂ = ±π, which the controls express as 0° and ±180°.
pub fn rank(q: Angles) -> u8 {
    if q.is_singular() { 1 } else { 2 }
}

/// The rank with its determinant, or, at rank 1, the null space and the
/// surviving direction.
pub fn singularity(arm: &Arm, q: Angles) -> Singularity {
    if !q.is_singular() {
        return Singularity::FullRank {
            determinant: determinant(arm, q),
        };
    }
    let j = jacobian(arm, q);
    // Column 2 always has length L₂ > 0, so J is never zero and the larger
    // row and column are safe to normalise.
    let rows = [j.row(0), j.row(1)];
    let row = if rows[0].length_squared() >= rows[1].length_squared() {
        rows[0]
    } else {
        rows[1]
    };
    let column = if j.x_axis.length_squared() >= j.y_axis.length_squared() {
        j.x_axis
    } else {
        j.y_axis
    };
    let reachable = positive_first(column.normalize_or_zero());
    Singularity::RankOne {
        null_rates: positive_first(row.perp().normalize_or_zero()),
        reachable,
        lost: positive_first(reachable.perp()),
    }
}

/// The same direction, signed so its first clearly non-zero component is positive.
fn positive_first(direction: DVec2) -> DVec2 {
    let leading = if direction.x.abs() > 1e-12 {
        direction.x
    } else {
        direction.y
    };
    let snapped = DVec2::new(snap(direction.x), snap(direction.y));
    if leading < 0.0 { -snapped } else { snapped }
}

/// Rounding residues of a unit vector's components to exactly zero, so a
/// direction along an axis reads as that axis.
fn snap(component: f64) -> f64 {
    if component.abs() < 1e-12 {
        0.0
    } else {
        component
    }
}
