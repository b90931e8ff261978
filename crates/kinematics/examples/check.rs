//! Recomputes the lesson's numbers for the one-metre arm, rates held constant.

use kinematics::format::pair;
use kinematics::{Angles, Arm, InputError, JointRates, finite_step, tip_position, tip_velocity};

fn main() -> Result<(), InputError> {
    let arm = Arm::UNIT;
    let q = Angles::from_degrees(0.0, 90.0)?;
    let rates = JointRates::new(0.5, -0.5)?;
    println!("Initial tip: {}", pair(tip_position(&arm, q), 6));
    println!("Tip velocity: {}", pair(tip_velocity(&arm, q, rates), 6));
    for (dt, label) in [(0.2, "0.2"), (0.1, "0.1"), (0.0, "0.0")] {
        let step = finite_step(&arm, q, rates, dt)?;
        let error = kinematics::format::fixed(step.error, 6);
        println!("dt={label}: exact={}, error={error}", pair(step.exact, 6));
    }

    // Straight arm, with rates from the null space of J(0, 0).
    let straight = Angles::from_degrees(0.0, 0.0)?;
    let null_rates = JointRates::new(0.5, -1.0)?;
    println!(
        "Null initial velocity: {}",
        pair(tip_velocity(&arm, straight, null_rates), 6)
    );
    let drift = finite_step(&arm, straight, null_rates, 0.2)?;
    println!("Null finite-step tip: {}", pair(drift.exact, 6));
    Ok(())
}
