//! What the interactions add to the view: the numbers behind them (loss and
//! gradients, the rates for a requested velocity, a tip held on the boundary)
//! and their readouts, notes and handle labels, in screen terms.

use kinematics::format::{fixed, pair};
use kinematics::{
    Angles, DVec2, ElbowBranch, InputError, JointRates, LossGradient, Reach, loss_gradient,
};

use crate::analysis::Analysis;
use crate::controls::{ControlId, Controls};
use crate::manipulation::{
    DESCENT_STEP, Hold, Interaction, Manipulation, Resolved, SettingId, resolve,
};
use crate::plot::manipulation::handle_positions;
use crate::readouts::Readout;

/// The numbers of the interactions for one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ManipulationAnalysis {
    /// The state they were computed from.
    pub state: Manipulation,
    /// The loss towards the target and its gradients.
    pub gradient: LossGradient,
    /// The requested velocity and the rates for it, when a request is active.
    pub request: Option<(DVec2, Resolved)>,
    /// A tip held on the boundary by the last drag, while the angles are its.
    pub hold: Option<Hold>,
    /// |L₁ − L₂|, the radius of the circle the tip cannot enter, m.
    pub inner_reach: f64,
}

/// Computes the interactions' numbers. `controls` must already be settled
/// (see [`crate::manipulation::settle`]), so the rates are the request's.
pub(crate) fn analyse_manipulation(
    controls: &Controls,
    state: &Manipulation,
    angles: Angles,
    rates: JointRates,
) -> Result<ManipulationAnalysis, InputError> {
    let arm = state.arm();
    let request = match state.request() {
        Some(velocity) if state.interactions.contains(Interaction::RequestVelocity) => {
            Some((velocity, resolve(controls, state, velocity)?))
        }
        _ => None,
    };
    Ok(ManipulationAnalysis {
        state: *state,
        gradient: loss_gradient(&arm, angles, rates, state.target())?,
        request,
        hold: state.hold(controls),
        inner_reach: (arm.upper_len() - arm.fore_len()).abs(),
    })
}

/// The readouts of every interaction's panel, in this order.
pub static MANIPULATION_READOUTS: [(&str, Interaction); 15] = [
    ("elbow-bend", Interaction::DragArm),
    ("request", Interaction::RequestVelocity),
    ("rates-exact", Interaction::RequestVelocity),
    ("rates-pinv", Interaction::RequestVelocity),
    ("rates-damped", Interaction::RequestVelocity),
    ("rates-applied", Interaction::RequestVelocity),
    ("unreachable", Interaction::RequestVelocity),
    ("target", Interaction::Gradient),
    ("loss", Interaction::Gradient),
    ("position-gradient", Interaction::Gradient),
    ("joint-gradient", Interaction::Gradient),
    ("loss-rate-position", Interaction::Gradient),
    ("loss-rate-joints", Interaction::Gradient),
    ("reach-range", Interaction::LinkLengths),
    ("folded-tip", Interaction::LinkLengths),
];

/// The handles a reader drags: a key, the plot it sits over, and the
/// interaction that shows it.
pub static HANDLES: [(&str, &str, Interaction); 4] = [
    ("target", "arm", Interaction::Gradient),
    ("elbow", "arm", Interaction::DragArm),
    ("tip", "arm", Interaction::DragArm),
    ("velocity", "velocity", Interaction::RequestVelocity),
];

/// Where one handle sits over its plot and what it is called.
#[derive(Clone, Debug, PartialEq)]
pub struct HandleView {
    /// The key of [`HANDLES`].
    pub key: &'static str,
    /// The distance from the plot's left edge, as a CSS percentage ("63.250%").
    pub left: String,
    /// The distance from the plot's top edge, as a CSS percentage.
    pub top: String,
    /// The accessible name, with the live position.
    pub label: String,
    /// False when its interaction is off.
    pub shown: bool,
}

/// Everything the interactions' panels show for one state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ManipulationScene {
    /// Readouts in [`MANIPULATION_READOUTS`] order.
    pub readouts: Vec<Readout>,
    /// One note per interaction, in [`Interaction::ALL`] order: what to do,
    /// or what just happened (a tip held at the boundary, rates scaled down).
    pub notes: [String; 4],
    /// True when the request's rates had to be scaled to fit the sliders.
    pub rates_scaled: bool,
    /// Each handle, in [`HANDLES`] order.
    pub handles: Vec<HandleView>,
}

/// The interactions' readouts, notes and handle labels; empty when no interaction is on, as
/// there are no panels or handles to show them in.
pub fn manipulation_scene(full: &Analysis) -> ManipulationScene {
    let analysis = &full.manipulation;
    if !analysis.state.interactions.any() {
        return ManipulationScene::default();
    }
    let controls = &full.controls;
    let (tip, elbow, velocity) = (full.tip, full.elbow, full.velocity);
    let rank = full.singularity.rank();
    let readout = |key, label, value, unit| Readout {
        key,
        label,
        value,
        unit,
    };
    let gradient = &analysis.gradient;
    let state = &analysis.state;
    let q2 = controls.get(ControlId::ElbowAngle);
    let bend = if q2 == 0.0 {
        "straight (q₂ = 0°)"
    } else if q2.abs() == 180.0 {
        "folded (q₂ = ±180°)"
    } else {
        match ElbowBranch::of(Angles::from_degrees(0.0, q2).unwrap_or_default()) {
            Some(ElbowBranch::Clockwise) => "clockwise (q₂ < 0)",
            _ => "counter-clockwise (q₂ > 0)",
        }
    };
    let none = || "none yet".to_owned();
    let request = analysis.request;
    let exact_text = match request {
        Some((_, resolved)) => match resolved.solution.exact {
            Some(exact) => pair(exact, 3),
            None => "none: J has rank 1".to_owned(),
        },
        None => none(),
    };
    let arm = state.arm();
    // Without a request the rate readouts say so, with no unit beside the words.
    let unit_if = |unit: &'static str| if request.is_some() { unit } else { "" };
    let exact_unit = match request {
        Some((_, resolved)) if resolved.solution.exact.is_some() => "rad/s",
        _ => "",
    };
    let readouts = vec![
        readout("elbow-bend", "Elbow bend", bend.to_owned(), ""),
        readout(
            "request",
            "Requested velocity v",
            request.map_or_else(none, |(v, _)| pair(v, 3)),
            unit_if("m/s"),
        ),
        readout("rates-exact", "Exact rates J⁻¹v", exact_text, exact_unit),
        readout(
            "rates-pinv",
            "Pseudoinverse rates J⁺v",
            request.map_or_else(none, |(_, r)| pair(r.solution.pseudoinverse, 3)),
            unit_if("rad/s"),
        ),
        readout(
            "rates-damped",
            "Damped least-squares rates",
            request.map_or_else(none, |(_, r)| pair(r.solution.damped, 3)),
            unit_if("rad/s"),
        ),
        readout(
            "rates-applied",
            "Rates set on the sliders",
            request.map_or_else(none, |(_, r)| pair(r.applied, 3)),
            unit_if("rad/s"),
        ),
        readout(
            "unreachable",
            "Unreachable part of v",
            request.map_or_else(none, |(_, r)| pair(r.solution.unreachable_part, 3)),
            unit_if("m/s"),
        ),
        readout("target", "Target", pair(state.target(), 3), "m"),
        readout(
            "loss",
            "Loss ℓ = ½‖p − target‖²",
            fixed(gradient.loss, 3),
            "m²",
        ),
        readout(
            "position-gradient",
            "Position gradient ∇ₚℓ",
            pair(gradient.position_gradient, 3),
            "m",
        ),
        readout(
            "joint-gradient",
            "Joint-space gradient Jᵀ∇ₚℓ",
            pair(gradient.joint_gradient, 3),
            "m²/rad",
        ),
        readout(
            "loss-rate-position",
            "Loss rate ∇ₚℓ · ṗ",
            fixed(gradient.loss_rate_from_position, 3),
            "m²/s",
        ),
        readout(
            "loss-rate-joints",
            "Loss rate (Jᵀ∇ₚℓ) · q̇",
            fixed(gradient.loss_rate_from_joints, 3),
            "m²/s",
        ),
        readout(
            "reach-range",
            "Distance of the tip from the shoulder",
            format!(
                "{} to {}",
                fixed(analysis.inner_reach, 2),
                fixed(arm.reach(), 2)
            ),
            "m",
        ),
        readout(
            "folded-tip",
            "Folded tip (q₂ = 180°) from the shoulder",
            fixed(analysis.inner_reach, 3),
            "m",
        ),
    ];

    let drag_note = match analysis.hold {
        Some(hold) => {
            let (boundary, shape) = match hold.reach {
                Reach::InsideInner => (
                    format!(
                        "is nearer the shoulder than |L₁ − L₂| = {} m",
                        fixed(analysis.inner_reach, 2)
                    ),
                    "the inner circle with the arm folded",
                ),
                _ => (
                    format!("is beyond the arm's reach of {} m", fixed(arm.reach(), 2)),
                    "the outer circle with the arm straight",
                ),
            };
            format!(
                "{} m {boundary}, so the tip is held on {shape}, at {} m: rank 1 of 2.",
                pair(hold.asked, 3),
                pair(tip, 3)
            )
        }
        None => "Drag the tip or the elbow on the arm plot, or focus one and press the arrow \
                 keys; inverse kinematics sets the angles, keeping the elbow bent the same way."
            .to_owned(),
    };

    let limit = ControlId::ShoulderRate.spec().max;
    let request_note = match request {
        None => "Drag the head of the tip-velocity arrow (or focus it and press the arrow keys) \
                 to ask for a velocity; the rates that produce it are set on the sliders."
            .to_owned(),
        Some((asked, resolved)) => {
            let damping = state.get(SettingId::Damping);
            let mut note = match resolved.solution.exact {
                Some(_) if damping == 0.0 && resolved.scale < 1.0 => {
                    "J is invertible here, so the exact rates J⁻¹v would produce the request."
                        .to_owned()
                }
                Some(_) if damping == 0.0 => {
                    "J is invertible here, so the exact rates J⁻¹v produce the request.".to_owned()
                }
                Some(_) => format!(
                    "Damping λ = {} m/rad shrinks the rates, so the tip does not quite follow \
                     the request.",
                    fixed(damping, 2)
                ),
                None => format!(
                    "J has rank 1: no rates move the tip along the lost direction, so {} m/s of \
                     the request cannot be produced; the pseudoinverse gives the shortest rates \
                     for the reachable part {} m/s.",
                    pair(resolved.solution.unreachable_part, 3),
                    pair(resolved.solution.reachable_part, 3)
                ),
            };
            if resolved.scale < 1.0 {
                note.push_str(&format!(
                    " The rates {} rad/s are beyond the sliders' ±{} rad/s, so both are scaled \
                     by {} to fit: the tip moves at {} m/s instead of {} m/s.",
                    pair(resolved.wanted, 3),
                    fixed(limit, 2),
                    fixed(resolved.scale, 3),
                    pair(velocity, 3),
                    pair(asked, 3)
                ));
            }
            note
        }
    };

    let mut gradient_note = format!(
        "Drag the target ⊕ or focus it and press the arrow keys. The arrow at the tip is \
         ∇ₚℓ, pointing away from the target; “Step down the gradient” moves the angles by \
         −η Jᵀ∇ₚℓ with η = {} rad²/m².",
        fixed(DESCENT_STEP, 1)
    );
    let distance = state.target().length();
    if distance > arm.reach() || distance < analysis.inner_reach {
        // Out of reach the loss has a floor above zero, and descent ends at a
        // singular pose pointing at the target, where Jᵀ∇ₚℓ vanishes.
        let (gap, pose) = if distance > arm.reach() {
            (distance - arm.reach(), "straight")
        } else {
            (analysis.inner_reach - distance, "folded")
        };
        gradient_note.push_str(&format!(
            " The target is {} m from the shoulder, out of reach: the loss cannot fall below \
             {} m², and descent ends with the arm {pose}.",
            fixed(distance, 3),
            fixed(0.5 * gap * gap, 3)
        ));
    }
    let lengths_note = if analysis.inner_reach == 0.0 {
        "With equal links the folded arm brings the tip back onto the shoulder.".to_owned()
    } else {
        format!(
            "With unequal links the folded arm leaves the tip {} m from the shoulder, and no \
             pose reaches nearer. The rank still drops to 1 exactly when the arm is straight \
             or folded: det J = L₁L₂ sin q₂.",
            fixed(analysis.inner_reach, 2)
        )
    };

    let labels = [
        format!("Loss target at {} m", pair(state.target(), 3)),
        format!(
            "Elbow at {} m, shoulder angle {}°",
            pair(elbow, 3),
            ControlId::ShoulderAngle
                .spec()
                .format(controls.get(ControlId::ShoulderAngle))
        ),
        format!("Arm tip at {} m, rank {rank} of 2", pair(tip, 3)),
        match request {
            Some((asked, _)) => format!("Requested tip velocity {} m/s", pair(asked, 3)),
            None => format!("Tip velocity {} m/s", pair(velocity, 3)),
        },
    ];

    ManipulationScene {
        readouts,
        notes: [drag_note, request_note, gradient_note, lengths_note],
        rates_scaled: request.is_some_and(|(_, resolved)| resolved.scale < 1.0),
        handles: HANDLES
            .iter()
            .zip(labels)
            .zip(handle_positions(full))
            .map(|((&(key, _, _), label), (at, shown))| HandleView {
                key,
                left: percent(at.x),
                top: percent(at.y),
                label,
                shown,
            })
            .collect(),
    }
}

/// A fraction as a CSS percentage with three decimals, "63.250%".
fn percent(fraction: f64) -> String {
    let mut text = fixed(fraction * 100.0, 3);
    text.push('%');
    text
}
