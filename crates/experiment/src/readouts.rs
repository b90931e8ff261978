//! The readout texts, the sentence that says what the state means, and the
//! short announcement for screen readers.

use kinematics::format::{fixed, pair};
use kinematics::{DVec2, LocalSlope, Singularity};

use crate::analysis::Analysis;
use crate::controls::ControlId;

/// One labelled value under the plots.
#[derive(Clone, Debug, PartialEq)]
pub struct Readout {
    /// Stable identifier, used by the page and by tests (`tip`, `velocity`, …).
    pub key: &'static str,
    /// What the value is.
    pub label: &'static str,
    /// The value, formatted.
    pub value: String,
    /// The unit, empty when the value has none.
    pub unit: &'static str,
}

/// The keys of [`readouts`], in order.
pub static READOUT_KEYS: [&str; 14] = [
    "tip",
    "shoulder",
    "elbow",
    "velocity",
    "speed",
    "rank",
    "determinant",
    "singular-values",
    "duration",
    "angle-change",
    "linear",
    "exact",
    "error",
    "slope",
];

/// The Jacobian's four entries as shown: rows x, y; columns q₁, q₂; 3 decimals.
pub fn jacobian_cells(analysis: &Analysis) -> [[String; 2]; 2] {
    let j = analysis.jacobian;
    [0, 1].map(|row| [j.x_axis[row], j.y_axis[row]].map(|entry| fixed(entry, 3)))
}

/// Every readout of §10 in display order.
pub fn readouts(analysis: &Analysis) -> Vec<Readout> {
    let readout = |key, label, value, unit| Readout {
        key,
        label,
        value,
        unit,
    };
    let step = &analysis.step;
    let contributions = &analysis.contributions;
    vec![
        readout("tip", "Tip position", pair(analysis.tip, 3), "m"),
        readout(
            "shoulder",
            "Shoulder contribution",
            pair(contributions.shoulder, 3),
            "m/s",
        ),
        readout(
            "elbow",
            "Elbow contribution",
            pair(contributions.elbow, 3),
            "m/s",
        ),
        readout(
            "velocity",
            "Tip velocity",
            pair(analysis.velocity, 3),
            "m/s",
        ),
        readout(
            "speed",
            "Tip speed",
            fixed(analysis.velocity.length(), 3),
            "m/s",
        ),
        readout(
            "rank",
            "Rank",
            rank_text(&analysis.singularity).to_owned(),
            "",
        ),
        readout(
            "determinant",
            "Determinant",
            fixed(analysis.singularity.determinant(), 3),
            "m²/rad²",
        ),
        readout(
            "singular-values",
            "Singular values σ₁, σ₂",
            singular_values_text(analysis),
            "m/rad",
        ),
        readout(
            "duration",
            "Step duration",
            fixed(analysis.controls.get(ControlId::Duration), 2),
            "s",
        ),
        readout(
            "angle-change",
            "Joint angle change",
            pair(step.angle_change, 3),
            "rad",
        ),
        readout(
            "linear",
            "Linear step prediction",
            pair(step.linear, 3),
            "m",
        ),
        readout("exact", "Exact step position", pair(step.exact, 3), "m"),
        readout("error", "Step error", fixed(step.error, 6), "m"),
        readout(
            "slope",
            "Error slope at Δt (log-log)",
            slope_text(analysis.convergence.slope),
            "",
        ),
    ]
}

/// "1.618, 0.618": σ₁ then σ₂, three decimals; σ₂ is exactly 0 at rank 1.
pub(crate) fn singular_values_text(analysis: &Analysis) -> String {
    let [major, minor] = analysis.ellipse.singular_values;
    format!("{}, {}", fixed(major, 3), fixed(minor, 3))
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

/// A sentence under the readouts saying what this state means.
pub fn status_sentence(analysis: &Analysis) -> String {
    let step = &analysis.step;
    let duration = fixed(analysis.controls.get(ControlId::Duration), 2);
    match analysis.singularity {
        Singularity::FullRank { .. } => {
            if step.angle_change == DVec2::ZERO {
                format!(
                    "Full rank: the columns of J point in different directions, so some pair of \
                     rates drives the tip any way you like. With no joint motion over the step \
                     (Δt = {duration} s or zero rates) the prediction and the exact position \
                     coincide; lengthen Δt or set a rate to compare them."
                )
            } else {
                format!(
                    "Full rank: the columns of J point in different directions, so some pair of \
                     rates drives the tip any way you like. Over {duration} s the straight-line \
                     prediction misses the exact position by {} m; shorten Δt to see how quickly \
                     the linear model becomes exact.",
                    fixed(step.error, 6)
                )
            }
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
            let drift = fixed(step.exact.distance(step.start), 6);
            let rates_are_null = analysis.velocity.length() < 5e-4;
            let motion = if rates_are_null {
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
