//! The arm, its joint angles and rates, forward kinematics and the 2 × 2
//! position Jacobian.

use std::f64::consts::{FRAC_PI_2, PI};

use glam::{DMat2, DVec2};

use crate::error::{InputError, Quantity, require_finite};

/// Two ideal links joined at the elbow, the first hinged at the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arm {
    upper_len: f64,
    fore_len: f64,
}

impl Arm {
    /// The lesson's arm: two links of 1 m.
    pub const UNIT: Arm = Arm {
        upper_len: 1.0,
        fore_len: 1.0,
    };

    /// An arm with link lengths L₁ = `upper_len` and L₂ = `fore_len` in metres.
    /// Both must be finite and greater than zero.
    pub fn new(upper_len: f64, fore_len: f64) -> Result<Arm, InputError> {
        let check = |quantity, value: f64| {
            require_finite(quantity, value)?;
            if value > 0.0 {
                Ok(value)
            } else {
                Err(InputError::NonPositiveLength { quantity, value })
            }
        };
        Ok(Arm {
            upper_len: check(Quantity::UpperLength, upper_len)?,
            fore_len: check(Quantity::ForeLength, fore_len)?,
        })
    }

    /// L₁, the shoulder-to-elbow length in metres.
    pub fn upper_len(&self) -> f64 {
        self.upper_len
    }

    /// L₂, the elbow-to-tip length in metres.
    pub fn fore_len(&self) -> f64 {
        self.fore_len
    }

    /// The farthest the tip can be from the shoulder, L₁ + L₂.
    pub fn reach(&self) -> f64 {
        self.upper_len + self.fore_len
    }
}

impl Default for Arm {
    fn default() -> Arm {
        Arm::UNIT
    }
}

/// Joint angles in radians: `shoulder` is q₁, `elbow` is q₂.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Angles {
    shoulder: f64,
    elbow: f64,
}

impl Angles {
    /// Angles from radians; both must be finite.
    pub fn new(shoulder: f64, elbow: f64) -> Result<Angles, InputError> {
        Ok(Angles {
            shoulder: require_finite(Quantity::ShoulderAngle, shoulder)?,
            elbow: require_finite(Quantity::ElbowAngle, elbow)?,
        })
    }

    /// Angles from degrees, the unit of the experiment's controls.
    ///
    /// Whole multiples of 90° become the `f64` nearest to the exact multiple of
    /// π/2, so 0° and ±180° at the elbow are recognised as exactly singular
    /// (see [`crate::rank`]) and 90° gives the lesson's exact figures.
    pub fn from_degrees(shoulder_deg: f64, elbow_deg: f64) -> Result<Angles, InputError> {
        require_finite(Quantity::ShoulderAngle, shoulder_deg)?;
        require_finite(Quantity::ElbowAngle, elbow_deg)?;
        Ok(Angles {
            shoulder: degrees_to_radians(shoulder_deg),
            elbow: degrees_to_radians(elbow_deg),
        })
    }

    /// q₁ in radians.
    pub fn shoulder(&self) -> f64 {
        self.shoulder
    }

    /// q₂ in radians.
    pub fn elbow(&self) -> f64 {
        self.elbow
    }

    /// The angles as a vector (q₁, q₂).
    pub fn to_vec(self) -> DVec2 {
        DVec2::new(self.shoulder, self.elbow)
    }

    /// These angles moved by `delta` radians. Refused if the result is not finite.
    pub fn moved_by(self, delta: DVec2) -> Result<Angles, InputError> {
        Angles::new(self.shoulder + delta.x, self.elbow + delta.y)
    }

    /// True when the elbow is exactly straight (q₂ = 0) or folded (q₂ = ±π),
    /// as the `f64` values [`Angles::from_degrees`] gives for 0° and ±180°.
    ///
    /// Only whole turns up to ±4π count: beyond them the `f64` multiples of π
    /// drift from the true multiples, so sin q₂ is no longer zero and J has
    /// full rank (at q₂ = 2⁵²·π, det J ≈ −0.52).
    pub fn is_singular(&self) -> bool {
        // q₂ % π == 0 within ±4π, written without a remainder (a library routine in
        // WebAssembly): of 0, π, 2π, 3π and 4π only 3π is not an exact f64 multiple of π's f64
        // value, so exactly these four magnitudes are.
        let elbow = self.elbow.abs();
        elbow == 0.0 || elbow == PI || elbow == 2.0 * PI || elbow == 4.0 * PI
    }
}

/// Joint rates in rad/s: q̇₁ and q̇₂.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointRates {
    shoulder: f64,
    elbow: f64,
}

impl JointRates {
    /// Rates in rad/s; both must be finite.
    pub fn new(shoulder: f64, elbow: f64) -> Result<JointRates, InputError> {
        Ok(JointRates {
            shoulder: require_finite(Quantity::ShoulderRate, shoulder)?,
            elbow: require_finite(Quantity::ElbowRate, elbow)?,
        })
    }

    /// Rates from a vector (q̇₁, q̇₂), refused if either is not finite.
    pub fn from_vec(rates: DVec2) -> Result<JointRates, InputError> {
        JointRates::new(rates.x, rates.y)
    }

    /// q̇₁ in rad/s.
    pub fn shoulder(&self) -> f64 {
        self.shoulder
    }

    /// q̇₂ in rad/s.
    pub fn elbow(&self) -> f64 {
        self.elbow
    }

    /// The rates as a vector (q̇₁, q̇₂).
    pub fn to_vec(self) -> DVec2 {
        DVec2::new(self.shoulder, self.elbow)
    }
}

/// Degrees to radians, exact at whole multiples of 90°.
fn degrees_to_radians(degrees: f64) -> f64 {
    let quarter_turns = degrees / 90.0;
    if quarter_turns.fract() == 0.0 && quarter_turns.abs() <= 8.0 {
        quarter_turns * FRAC_PI_2
    } else {
        degrees.to_radians()
    }
}

/// (sin, cos) of an angle, exact at multiples of π/2 such as the controls' 0°,
/// ±90° and ±180°, where the library functions leave residues like 6e-17.
fn sin_cos(angle: f64) -> (f64, f64) {
    let quarter_turns = angle / FRAC_PI_2;
    if quarter_turns.fract() == 0.0
        && quarter_turns * FRAC_PI_2 == angle
        && quarter_turns.abs() <= 8.0
    {
        match (quarter_turns as i64).rem_euclid(4) {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        }
    } else {
        angle.sin_cos()
    }
}

/// Unit directions of link 1 (angle q₁) and link 2 (angle q₁ + q₂).
pub(crate) fn link_directions(q: Angles) -> (DVec2, DVec2) {
    let (s1, c1) = sin_cos(q.shoulder);
    let (s2, c2) = sin_cos(q.elbow);
    // The angle-sum identities keep link 2 exact wherever both joints are.
    let upper = DVec2::new(c1, s1);
    let fore = DVec2::new(c1 * c2 - s1 * s2, s1 * c2 + c1 * s2);
    (upper, fore)
}

/// The elbow and the tip, from one evaluation of the links' directions: half the trigonometry
/// of [`elbow_position`] and [`tip_position`] called one after the other, with the same results.
pub fn joint_positions(arm: &Arm, q: Angles) -> (DVec2, DVec2) {
    let (upper, fore) = link_directions(q);
    let elbow = upper * arm.upper_len;
    (elbow, elbow + fore * arm.fore_len)
}

/// The elbow, L₁(cos q₁, sin q₁), in metres.
pub fn elbow_position(arm: &Arm, q: Angles) -> DVec2 {
    link_directions(q).0 * arm.upper_len
}

/// The tip, f(q) = L₁(cos q₁, sin q₁) + L₂(cos(q₁+q₂), sin(q₁+q₂)), in metres.
#[doc(alias = "forward kinematics")]
pub fn tip_position(arm: &Arm, q: Angles) -> DVec2 {
    let (upper, fore) = link_directions(q);
    tip_from_directions(arm, upper, fore)
}

/// The tip for the links' unit directions, as [`link_directions`] gives them.
pub(crate) fn tip_from_directions(arm: &Arm, upper: DVec2, fore: DVec2) -> DVec2 {
    upper * arm.upper_len + fore * arm.fore_len
}

/// The position Jacobian ∂tip/∂q in m/rad.
///
/// Column 1 is the tip velocity from turning the shoulder at 1 rad/s with the
/// elbow held (both links sweep); column 2 from turning the elbow alone (only
/// link 2 moves). Turning a point about a joint moves it along `perp()` of the
/// lever from that joint.
pub fn jacobian(arm: &Arm, q: Angles) -> DMat2 {
    let (upper, fore) = link_directions(q);
    let fore_lever = fore * arm.fore_len;
    let tip = upper * arm.upper_len + fore_lever;
    DMat2::from_cols(tip.perp(), fore_lever.perp())
}

/// Each joint's share of the tip velocity: its Jacobian column times its rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contributions {
    /// Column 1 · q̇₁, m/s.
    pub shoulder: DVec2,
    /// Column 2 · q̇₂, m/s.
    pub elbow: DVec2,
}

impl Contributions {
    /// The tip velocity, the sum of both contributions.
    pub fn total(&self) -> DVec2 {
        self.shoulder + self.elbow
    }
}

/// The shoulder's and the elbow's contribution to the tip velocity.
pub fn contributions(arm: &Arm, q: Angles, rates: JointRates) -> Contributions {
    let j = jacobian(arm, q);
    Contributions {
        shoulder: j.x_axis * rates.shoulder,
        elbow: j.y_axis * rates.elbow,
    }
}

/// The tip velocity ṗ = J(q) q̇ in m/s.
pub fn tip_velocity(arm: &Arm, q: Angles, rates: JointRates) -> DVec2 {
    contributions(arm, q, rates).total()
}

/// The tip speed ‖ṗ‖ in m/s.
pub fn tip_speed(arm: &Arm, q: Angles, rates: JointRates) -> f64 {
    tip_velocity(arm, q, rates).length()
}
