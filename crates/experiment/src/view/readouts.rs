//! The readout texts, the sentence that says what the state means, and the
//! short announcement for screen readers.

use kinematics::format::{FixedText, fixed, fixed_text, pair};
use kinematics::{LocalSlope, Singularity};

use crate::analysis::Analysis;
use crate::state::ControlId;

/// One readout under the plots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ReadoutKey {
    /// Tip position, m.
    Tip,
    /// Shoulder contribution, m/s.
    Shoulder,
    /// Elbow contribution, m/s.
    Elbow,
    /// Tip velocity, m/s.
    Velocity,
    /// Tip speed, m/s.
    Speed,
    /// Rank, "2 of 2" or "1 of 2".
    Rank,
    /// Determinant, m²/rad².
    Determinant,
    /// Singular values σ₁, σ₂, m/rad.
    SingularValues,
    /// Step duration, s.
    Duration,
    /// Joint angle change over the step, rad.
    AngleChange,
    /// Linear step prediction, m.
    Linear,
    /// Exact step position, m.
    Exact,
    /// Step error, m.
    Error,
    /// Local slope of the step error on log-log axes.
    Slope,
}

impl ReadoutKey {
    /// Every readout, in display order.
    pub const ALL: [ReadoutKey; 14] = [
        ReadoutKey::Tip,
        ReadoutKey::Shoulder,
        ReadoutKey::Elbow,
        ReadoutKey::Velocity,
        ReadoutKey::Speed,
        ReadoutKey::Rank,
        ReadoutKey::Determinant,
        ReadoutKey::SingularValues,
        ReadoutKey::Duration,
        ReadoutKey::AngleChange,
        ReadoutKey::Linear,
        ReadoutKey::Exact,
        ReadoutKey::Error,
        ReadoutKey::Slope,
    ];

    /// The name in `data-readout`, stable for pages and tests.
    pub fn name(self) -> &'static str {
        match self {
            ReadoutKey::Tip => "tip",
            ReadoutKey::Shoulder => "shoulder",
            ReadoutKey::Elbow => "elbow",
            ReadoutKey::Velocity => "velocity",
            ReadoutKey::Speed => "speed",
            ReadoutKey::Rank => "rank",
            ReadoutKey::Determinant => "determinant",
            ReadoutKey::SingularValues => "singular-values",
            ReadoutKey::Duration => "duration",
            ReadoutKey::AngleChange => "angle-change",
            ReadoutKey::Linear => "linear",
            ReadoutKey::Exact => "exact",
            ReadoutKey::Error => "error",
            ReadoutKey::Slope => "slope",
        }
    }

    /// What the value is, as its label says.
    pub fn label(self) -> &'static str {
        match self {
            ReadoutKey::Tip => "Tip position",
            ReadoutKey::Shoulder => "Shoulder contribution",
            ReadoutKey::Elbow => "Elbow contribution",
            ReadoutKey::Velocity => "Tip velocity",
            ReadoutKey::Speed => "Tip speed",
            ReadoutKey::Rank => "Rank",
            ReadoutKey::Determinant => "Determinant",
            ReadoutKey::SingularValues => "Singular values σ₁, σ₂",
            ReadoutKey::Duration => "Step duration",
            ReadoutKey::AngleChange => "Joint angle change",
            ReadoutKey::Linear => "Linear step prediction",
            ReadoutKey::Exact => "Exact step position",
            ReadoutKey::Error => "Step error",
            ReadoutKey::Slope => "Error slope at Δt (log-log)",
        }
    }

    /// The unit beside the value, empty when it has none.
    pub fn unit(self) -> &'static str {
        match self {
            ReadoutKey::Tip | ReadoutKey::Linear | ReadoutKey::Exact | ReadoutKey::Error => "m",
            ReadoutKey::Shoulder | ReadoutKey::Elbow | ReadoutKey::Velocity | ReadoutKey::Speed => {
                "m/s"
            }
            ReadoutKey::Rank | ReadoutKey::Slope => "",
            ReadoutKey::Determinant => "m²/rad²",
            ReadoutKey::SingularValues => "m/rad",
            ReadoutKey::Duration => "s",
            ReadoutKey::AngleChange => "rad",
        }
    }

    /// The readout with this name.
    pub fn from_name(name: &str) -> Option<ReadoutKey> {
        ReadoutKey::ALL.into_iter().find(|key| key.name() == name)
    }
}

/// The Jacobian's four entries as shown: rows x, y; columns q₁, q₂; 3 decimals. Held inline,
/// as they are only compared with the last update's and written.
pub fn jacobian_cells(analysis: &Analysis) -> [[FixedText; 2]; 2] {
    let j = analysis.jacobian;
    [0, 1].map(|row| [j.x_axis[row], j.y_axis[row]].map(|entry| fixed_text(entry, 3)))
}

/// Every readout of §10 as shown, in [`ReadoutKey::ALL`] order.
pub fn readouts(analysis: &Analysis) -> [String; 14] {
    let step = &analysis.step;
    let contributions = &analysis.contributions;
    ReadoutKey::ALL.map(|key| match key {
        ReadoutKey::Tip => pair(analysis.tip, 3),
        ReadoutKey::Shoulder => pair(contributions.shoulder, 3),
        ReadoutKey::Elbow => pair(contributions.elbow, 3),
        ReadoutKey::Velocity => pair(analysis.velocity, 3),
        ReadoutKey::Speed => fixed(analysis.velocity.length(), 3),
        ReadoutKey::Rank => rank_text(&analysis.singularity).to_owned(),
        ReadoutKey::Determinant => fixed(analysis.singularity.determinant(), 3),
        ReadoutKey::SingularValues => singular_values_text(analysis),
        ReadoutKey::Duration => duration_text(analysis),
        ReadoutKey::AngleChange => pair(step.angle_change, 3),
        ReadoutKey::Linear => pair(step.linear, 3),
        ReadoutKey::Exact => pair(step.exact, 3),
        ReadoutKey::Error => fixed(step.error, 6),
        ReadoutKey::Slope => slope_text(analysis.convergence.slope),
    })
}

/// Δt as its number field shows it: two decimals, or as many as a finer value typed there has.
pub(crate) fn duration_text(analysis: &Analysis) -> String {
    ControlId::Duration
        .spec()
        .format(analysis.controls.get(ControlId::Duration))
}

/// "1.618, 0.618": σ₁ then σ₂, three decimals; σ₂ is exactly 0 at rank 1.
pub(crate) fn singular_values_text(analysis: &Analysis) -> String {
    let [major, minor] = analysis.ellipse.singular_values;
    [&*fixed_text(major, 3), ", ", &fixed_text(minor, 3)].concat()
}

/// The measured slope to two decimals, or in words why there is none.
pub(crate) fn slope_text(slope: LocalSlope) -> String {
    match slope {
        LocalSlope::Measured(value) => fixed(value, 2),
        LocalSlope::NoMotion => "none: rates are zero".to_owned(),
        LocalSlope::NoStep => "none: Δt is zero".to_owned(),
        LocalSlope::BelowFloor => "none: no error".to_owned(),
    }
}

/// "2 of 2" or "1 of 2".
pub fn rank_text(singularity: &Singularity) -> &'static str {
    if singularity.rank() == 2 {
        "2 of 2"
    } else {
        "1 of 2"
    }
}

/// A sentence under the readouts saying what this state means. It never contradicts a readout:
/// a step that moves nothing, rates that are all zero, or a tip that starts at rest each get
/// words of their own.
pub fn status_sentence(analysis: &Analysis) -> String {
    let step = &analysis.step;
    let duration = duration_text(analysis);
    let no_step = analysis.controls.get(ControlId::Duration) == 0.0;
    let rates = analysis.rates;
    let no_rates = rates.shoulder() == 0.0 && rates.elbow() == 0.0;
    match analysis.singularity {
        Singularity::FullRank { .. } => {
            let lead = "Full rank: the columns of J point in different directions, so some pair \
                        of rates drives the tip any way you like.";
            let error = fixed_text(step.error, 6);
            // Joined in one go rather than formatted: a drag away from the singular poses writes
            // this sentence on every frame.
            let parts: &[&str] = if no_step {
                &[
                    lead,
                    " With Δt = 0 s there is no step, so the prediction and the exact position \
                     are both the starting point; lengthen Δt to compare them.",
                ]
            } else if no_rates {
                &[
                    lead,
                    " With both rates at zero the joints stay put for the ",
                    &duration,
                    " s, so the prediction and the exact position are both the starting point; \
                     set a rate to compare them.",
                ]
            } else if error.as_str() == "0.000000" {
                &[
                    lead,
                    " Over ",
                    &duration,
                    " s the straight-line prediction and the exact position agree to within a \
                     micrometre; lengthen Δt to see them part.",
                ]
            } else {
                &[
                    lead,
                    " Over ",
                    &duration,
                    " s the straight-line prediction misses the exact position by ",
                    &error,
                    " m; shorten Δt to see how quickly the linear model becomes exact.",
                ]
            };
            parts.concat()
        }
        Singularity::RankOne {
            null_rates,
            reachable,
            lost,
        } => {
            let shape = if analysis.controls.get(ControlId::ElbowAngle) == 0.0 {
                "straight (q₂ = 0°)"
            } else {
                "folded (q₂ = ±180°)"
            };
            let distance = step.exact.distance(step.start);
            let drift = fixed(distance, 6);
            // At rest as the velocity readout shows it: both components read 0.000.
            let at_rest = analysis.velocity.x.abs() < 5e-4 && analysis.velocity.y.abs() < 5e-4;
            let motion = if no_rates {
                "Both rates are zero, so nothing moves.".to_owned()
            } else if no_step {
                "With Δt = 0 s there is no step, so the tip stays where it is.".to_owned()
            } else if at_rest && distance < 1e-9 {
                format!(
                    "The current rates are such a pair, and the tip stays where it is for the \
                     whole {duration} s: the arm turns about it."
                )
            } else if drift == "0.000000" {
                format!("Over {duration} s the current rates move the tip less than 0.000001 m.")
            } else if at_rest {
                format!(
                    "The current rates are such a pair: the tip starts at rest, yet over \
                     {duration} s it moves {drift} m, because J changes as the arm turns."
                )
            } else {
                format!("Over {duration} s the current rates move the tip {drift} m.")
            };
            format!(
                "Rank 1: the arm is {shape}, so both columns of J lie along {} and no choice of \
                 rates moves the tip along {} at this instant. Rates along {} rad/s give zero tip \
                 velocity. {motion}",
                pair(reachable, 3),
                pair(lost, 3),
                pair(null_rates, 3),
            )
        }
    }
}

/// What a polite live region says once a change settles: velocity and rank.
pub fn announcement(analysis: &Analysis) -> String {
    format!(
        "Tip velocity {} metres per second, speed {}, rank {}.",
        pair(analysis.velocity, 3),
        fixed(analysis.velocity.length(), 3),
        rank_text(&analysis.singularity)
    )
}
