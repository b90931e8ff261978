//! Kinematics of an ideal planar two-link arm, the maths of the Jacobian lesson.
//!
//! # Conventions
//!
//! - The shoulder is fixed at the world origin; +x points right, +y up, and
//!   positive angles turn counter-clockwise.
//! - The shoulder angle q₁ is measured from world +x, the elbow angle q₂
//!   relative to the first link, so the second link points along q₁ + q₂.
//! - All angles are radians and all rates rad/s; degrees exist only where a
//!   control value is read ([`Angles::from_degrees`]).
//! - Jacobians are column-major [`glam::DMat2`]s: column *i* is ∂tip/∂qᵢ in m/rad.
//!
//! The crate does no I/O and no public function panics: inputs that cannot
//! describe an arm (NaN, infinities, negative durations, non-positive links)
//! are refused with an [`InputError`] that names the value.
//!
//! ```
//! use kinematics::{Angles, Arm, JointRates, tip_velocity};
//! let q = Angles::from_degrees(0.0, 90.0)?;
//! let rates = JointRates::new(0.5, -0.5)?;
//! assert_eq!(tip_velocity(&Arm::UNIT, q, rates), glam::DVec2::new(0.0, 0.5));
//! # Ok::<(), kinematics::InputError>(())
//! ```

mod arm;
pub mod compose;
mod convergence;
mod descent;
mod ellipse;
mod error;
pub mod format;
mod gradient;
mod inverse;
mod motion;
mod resolve;
mod singularity;
mod step;

pub use arm::{
    Angles, Arm, Contributions, JointRates, contributions, elbow_position, jacobian,
    joint_positions, tip_position, tip_speed, tip_velocity,
};
pub use convergence::{
    ERROR_FLOOR_PER_REACH, ErrorSample, LocalSlope, error_floor, local_slope, step_errors,
};
pub use descent::{DescentStep, descend};
pub use ellipse::{VelocityEllipse, ellipse_of_matrix, singular_values, velocity_ellipse};
pub use error::{InputError, Quantity};
pub use gradient::{LossGradient, loss_gradient};
pub use inverse::{ElbowBranch, IkSolution, Reach, solve_ik};
pub use motion::{MAX_PATH_POINTS, Pose, pose_at, tip_at, tip_path, tip_path_into};
pub use resolve::{RateSolution, damped_inverse, pseudoinverse, rates_for_velocity};
pub use singularity::{Singularity, determinant, rank, singularity};
pub use step::{FiniteStep, finite_step};

pub use glam::{DMat2, DVec2};
