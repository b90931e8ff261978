//! The one error type of the core: which input was unusable and what it was.

use std::fmt;

use crate::format::describe_value;

/// The quantity an [`InputError`] is about, named the way the lesson names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Shoulder angle q₁.
    ShoulderAngle,
    /// Elbow angle q₂.
    ElbowAngle,
    /// Shoulder rate q̇₁.
    ShoulderRate,
    /// Elbow rate q̇₂.
    ElbowRate,
    /// Step duration Δt.
    Duration,
    /// Upper-arm length L₁.
    UpperLength,
    /// Forearm length L₂.
    ForeLength,
    /// A coordinate of a point such as a loss target.
    Coordinate,
    /// A component of a requested tip velocity.
    TipVelocity,
    /// The damping λ of damped least squares.
    Damping,
    /// The step size η of gradient descent.
    StepSize,
}

impl Quantity {
    /// The name a reader sees, with its symbol.
    pub fn label(self) -> &'static str {
        match self {
            Quantity::ShoulderAngle => "shoulder angle q₁",
            Quantity::ElbowAngle => "elbow angle q₂",
            Quantity::ShoulderRate => "shoulder rate q̇₁",
            Quantity::ElbowRate => "elbow rate q̇₂",
            Quantity::Duration => "step duration Δt",
            Quantity::UpperLength => "link length L₁",
            Quantity::ForeLength => "link length L₂",
            Quantity::Coordinate => "coordinate",
            Quantity::TipVelocity => "requested tip velocity",
            Quantity::Damping => "damping λ",
            Quantity::StepSize => "step size η",
        }
    }
}

/// Why an input was refused. The message names the quantity and the value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InputError {
    /// The value is NaN or infinite.
    NotFinite { quantity: Quantity, value: f64 },
    /// A duration below zero: the step model runs forward in time only.
    NegativeDuration { value: f64 },
    /// A link length that is zero or negative.
    NonPositiveLength { quantity: Quantity, value: f64 },
}

impl InputError {
    /// The quantity that was refused.
    pub fn quantity(&self) -> Quantity {
        match *self {
            InputError::NotFinite { quantity, .. } => quantity,
            InputError::NegativeDuration { .. } => Quantity::Duration,
            InputError::NonPositiveLength { quantity, .. } => quantity,
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            InputError::NotFinite { quantity, value } => write!(
                f,
                "{} must be a finite number, not {}",
                quantity.label(),
                describe_value(value)
            ),
            InputError::NegativeDuration { value } => write!(
                f,
                "step duration Δt must be zero or more, not {} s",
                describe_value(value)
            ),
            InputError::NonPositiveLength { quantity, value } => write!(
                f,
                "{} must be greater than zero, not {} m",
                quantity.label(),
                describe_value(value)
            ),
        }
    }
}

impl std::error::Error for InputError {}

/// Returns `value` if it is finite, otherwise the error naming `quantity`.
pub(crate) fn require_finite(quantity: Quantity, value: f64) -> Result<f64, InputError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(InputError::NotFinite { quantity, value })
    }
}
