//! Tests of the finite step: the figures of lesson-facts §5 and §9 exercise 1,
//! the straight-arm null motion of §6, second-order error scaling, a Taylor
//! bound on the error, and refusal of unusable durations.

mod support;

use kinematics::format::{fixed, pair};
use kinematics::{
    Angles, Arm, DVec2, FiniteStep, InputError, JointRates, Quantity, finite_step, jacobian,
    tip_position, tip_velocity,
};
use support::{
    Lcg, angle_samples, arms, assert_close, default_angles, default_rates, rate_samples, straight,
};

fn default_step(duration: f64) -> FiniteStep {
    finite_step(&Arm::UNIT, default_angles(), default_rates(), duration).unwrap()
}

/// The lesson's check line for one duration, as printed in §8.
fn check_line(step: &FiniteStep) -> String {
    format!(
        "exact={}, error={}",
        pair(step.exact, 6),
        fixed(step.error, 6)
    )
}

// §5.

#[test]
fn default_step_of_a_fifth_of_a_second() {
    let step = default_step(0.2);
    assert_close!(step.angle_change, DVec2::new(0.1, -0.1), 1e-15);
    assert_close!(step.start, DVec2::new(1.0, 1.0), 1e-15);
    assert_close!(step.linear, DVec2::new(1.0, 1.1), 1e-15);
    // Link 2's world angle stays π/2, so the exact tip is (cos 0.1, 1 + sin 0.1).
    let (sin, cos) = 0.1_f64.sin_cos();
    assert_close!(step.exact, DVec2::new(cos, 1.0 + sin), 1e-15);
    assert_close!(step.exact, DVec2::new(0.995004, 1.099833), 5e-7);
    assert_close!(
        step.error,
        DVec2::new(cos, 1.0 + sin).distance(DVec2::new(1.0, 1.1)),
        1e-15
    );
    assert_close!(step.error, 0.004999, 5e-7);
    assert_eq!(
        check_line(&step),
        "exact=(0.995004, 1.099833), error=0.004999"
    );
    assert_eq!(pair(step.angle_change, 3), "(0.100, -0.100)");
    assert_eq!(pair(step.linear, 3), "(1.000, 1.100)");
    assert_eq!(pair(step.exact, 3), "(0.995, 1.100)");
}

#[test]
fn default_step_of_a_tenth_of_a_second() {
    let step = default_step(0.1);
    assert_close!(step.angle_change, DVec2::new(0.05, -0.05), 1e-15);
    assert_close!(step.linear, DVec2::new(1.0, 1.05), 1e-15);
    assert_close!(step.exact, DVec2::new(0.998750, 1.049979), 5e-7);
    assert_close!(step.error, 0.001250, 5e-7);
    assert_eq!(
        check_line(&step),
        "exact=(0.998750, 1.049979), error=0.001250"
    );
}

#[test]
fn zero_duration_changes_nothing_and_has_no_error() {
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(7) {
            for rates in rate_samples() {
                for zero in [0.0, -0.0] {
                    let step = finite_step(&arm, q, rates, zero).unwrap();
                    assert_eq!(step.angle_change, DVec2::ZERO);
                    assert_eq!(step.error, 0.0, "{arm:?} {q:?} {rates:?}");
                    assert_eq!(step.exact, step.start);
                    assert_eq!(step.linear, step.start);
                }
            }
        }
    }
    let step = default_step(0.0);
    assert_eq!(
        check_line(&step),
        "exact=(1.000000, 1.000000), error=0.000000"
    );
}

#[test]
fn halving_the_default_step_quarters_the_error() {
    let mut duration = 0.2;
    let mut previous = default_step(duration).error;
    for _ in 0..8 {
        duration /= 2.0;
        let error = default_step(duration).error;
        let ratio = previous / error;
        assert!(
            (3.9..=4.1).contains(&ratio),
            "Δt = {duration}: ratio {ratio}"
        );
        previous = error;
    }
}

/// |p''| bound along q(t) = q + q̇t: p'' = −L₁q̇₁² u₁ − L₂(q̇₁+q̇₂)² u₁₂.
fn second_derivative_bound(arm: &Arm, rates: JointRates) -> f64 {
    let (r1, r2) = (rates.shoulder(), rates.elbow());
    arm.upper_len() * r1 * r1 + arm.fore_len() * (r1 + r2) * (r1 + r2)
}

/// |p'''| bound along the motion: L₁|q̇₁|³ + L₂|q̇₁+q̇₂|³.
fn third_derivative_bound(arm: &Arm, rates: JointRates) -> f64 {
    let (r1, r12) = (
        rates.shoulder().abs(),
        (rates.shoulder() + rates.elbow()).abs(),
    );
    arm.upper_len() * r1.powi(3) + arm.fore_len() * r12.powi(3)
}

/// p'' at the start of the step.
fn second_derivative(arm: &Arm, q: Angles, rates: JointRates) -> DVec2 {
    let (r1, r2) = (rates.shoulder(), rates.elbow());
    let (q1, q12) = (q.shoulder(), q.shoulder() + q.elbow());
    -DVec2::new(q1.cos(), q1.sin()) * arm.upper_len() * r1 * r1
        - DVec2::new(q12.cos(), q12.sin()) * arm.fore_len() * (r1 + r2) * (r1 + r2)
}

#[test]
fn step_error_is_second_order_in_the_duration() {
    let dt = 1e-3;
    let mut checked = 0;
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(4) {
            for rates in rate_samples() {
                // Only where the initial velocity is non-zero and the leading
                // error term is clearly so: |p''| at least a fifth of its bound
                // keeps the third-order term below 1% of it at this Δt, and an
                // error well above rounding keeps the ratio meaningful.
                let bound = second_derivative_bound(&arm, rates);
                if tip_velocity(&arm, q, rates).length() < 1e-3
                    || second_derivative(&arm, q, rates).length() < 0.2 * bound
                    || bound * dt * dt / 8.0 < 1e-10
                {
                    continue;
                }
                let full = finite_step(&arm, q, rates, dt).unwrap().error;
                let half = finite_step(&arm, q, rates, dt / 2.0).unwrap().error;
                let ratio = full / half;
                assert!(
                    (3.5..=4.5).contains(&ratio),
                    "{arm:?} {q:?} {rates:?}: error ratio {ratio}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 1000, "only {checked} samples qualified");
}

#[test]
fn leading_error_is_half_the_second_derivative_times_dt_squared() {
    let dt = 1e-3;
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(9) {
            for rates in rate_samples() {
                let step = finite_step(&arm, q, rates, dt).unwrap();
                let leading = 0.5 * second_derivative(&arm, q, rates).length() * dt * dt;
                let third_order = third_derivative_bound(&arm, rates) / 6.0 * dt * dt * dt;
                assert_close!(
                    step.error,
                    leading,
                    third_order + 1e-13,
                    "{arm:?} {q:?} {rates:?}"
                );
            }
        }
    }
}

#[test]
fn step_error_never_exceeds_the_taylor_bound() {
    let mut rng = Lcg::new(0x5EED_0003);
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(5) {
            for rates in rate_samples() {
                let dt = rng.uniform(0.0, 1.0);
                let step = finite_step(&arm, q, rates, dt).unwrap();
                let bound = 0.5 * second_derivative_bound(&arm, rates) * dt * dt;
                assert!(
                    step.error <= bound + 1e-12,
                    "{arm:?} {q:?} {rates:?} Δt={dt}: {} > {bound}",
                    step.error
                );
            }
        }
    }
}

#[test]
fn step_parts_are_what_they_claim() {
    let mut rng = Lcg::new(0x5EED_0004);
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(11) {
            for rates in rate_samples() {
                let dt = rng.uniform(0.0, 2.0);
                let step = finite_step(&arm, q, rates, dt).unwrap();
                assert_eq!(step.angle_change, rates.to_vec() * dt);
                assert_eq!(step.start, tip_position(&arm, q));
                let end = q.moved_by(step.angle_change).unwrap();
                assert_eq!(step.exact, tip_position(&arm, end));
                assert_close!(
                    step.linear,
                    step.start + jacobian(&arm, q) * step.angle_change,
                    1e-12
                );
                assert_close!(
                    step.linear,
                    step.start + tip_velocity(&arm, q, rates) * dt,
                    1e-12
                );
                // Measured with the shoulder at 0, the error agrees with the distance at the
                // actual q₁ to rounding.
                assert_close!(step.error, step.exact.distance(step.linear), 1e-13);
                assert!(step.error >= 0.0);
            }
        }
    }
}

#[test]
fn the_error_does_not_depend_on_the_shoulder_angle_to_the_last_bit() {
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(7) {
            for rates in rate_samples() {
                let level = Angles::new(0.0, q.elbow()).unwrap();
                for dt in [0.0, 1e-3, 0.2, 1.0] {
                    assert_eq!(
                        finite_step(&arm, q, rates, dt).unwrap().error,
                        finite_step(&arm, level, rates, dt).unwrap().error,
                        "{arm:?} {q:?} {rates:?} {dt}"
                    );
                }
            }
        }
    }
}

// §6: the straight-arm null motion.

#[test]
fn null_motion_starts_still_but_drifts_inward() {
    let rates = JointRates::new(0.5, -1.0).unwrap();
    let velocity = tip_velocity(&Arm::UNIT, straight(), rates);
    assert_eq!(velocity, DVec2::ZERO);
    assert_eq!(pair(velocity, 6), "(0.000000, 0.000000)");

    let step = finite_step(&Arm::UNIT, straight(), rates, 0.2).unwrap();
    assert_close!(step.angle_change, DVec2::new(0.1, -0.2), 1e-15);
    // The frozen Jacobian predicts no motion at all.
    assert_close!(step.linear, DVec2::new(2.0, 0.0), 1e-15);
    assert_close!(step.exact, DVec2::new(2.0 * 0.1_f64.cos(), 0.0), 1e-15);
    assert_close!(step.exact, DVec2::new(1.990008, 0.0), 5e-7);
    assert_eq!(pair(step.exact, 6), "(1.990008, 0.000000)");
    assert!(step.exact.length() < 2.0, "the tip moves inward");
    assert_close!(step.error, 2.0 - 2.0 * 0.1_f64.cos(), 1e-15);
}

#[test]
fn shoulder_turn_of_the_folded_unit_arm_leaves_the_tip_on_the_shoulder() {
    let folded = Angles::from_degrees(0.0, 180.0).unwrap();
    for shoulder_rate in [0.5, -2.0, 1.0] {
        let rates = JointRates::new(shoulder_rate, 0.0).unwrap();
        let step = finite_step(&Arm::UNIT, folded, rates, 0.7).unwrap();
        assert_close!(step.start, DVec2::ZERO, 1e-15);
        assert_close!(step.exact, DVec2::ZERO, 1e-15);
        assert_close!(step.linear, DVec2::ZERO, 1e-15);
        assert_close!(step.error, 0.0, 1e-15);
    }
}

// §9, exercise 1.

#[test]
fn exercise_one_prediction_is_close_but_not_exact() {
    let rates = JointRates::new(0.25, 0.5).unwrap();
    assert_close!(
        tip_velocity(&Arm::UNIT, default_angles(), rates),
        DVec2::new(-0.75, 0.25),
        1e-15
    );
    let step = finite_step(&Arm::UNIT, default_angles(), rates, 0.1).unwrap();
    assert_close!(step.angle_change, DVec2::new(0.025, 0.05), 1e-15);
    assert_close!(step.linear, DVec2::new(0.925, 1.025), 1e-15);
    let expected = DVec2::new(
        0.025_f64.cos() - 0.075_f64.sin(),
        0.025_f64.sin() + 0.075_f64.cos(),
    );
    assert_close!(step.exact, expected, 1e-15);
    assert_close!(step.exact, DVec2::new(0.924758, 1.022186), 5e-7);
    assert_eq!(pair(step.exact, 6), "(0.924758, 1.022186)");
    assert_eq!(pair(step.linear, 6), "(0.925000, 1.025000)");
    assert!(step.error > 1e-3, "close but not exact: {}", step.error);
}

// Bad input.

#[test]
fn durations_must_be_finite() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let error = finite_step(&Arm::UNIT, default_angles(), default_rates(), bad).unwrap_err();
        match error {
            InputError::NotFinite {
                quantity: Quantity::Duration,
                value,
            } => {
                assert!(value.to_bits() == bad.to_bits() || (value.is_nan() && bad.is_nan()));
            }
            other => panic!("{bad}: {other:?}"),
        }
        let message = error.to_string();
        assert!(message.contains("step duration Δt"), "{message}");
        let shown = if bad.is_nan() {
            "NaN"
        } else if bad > 0.0 {
            "∞"
        } else {
            "-∞"
        };
        assert!(message.contains(shown), "{message}");
    }
}

#[test]
fn durations_must_not_be_negative() {
    for (bad, shown) in [
        (-1.0, "-1"),
        (-0.2, "-0.2"),
        (-0.001, "-0.001"),
        (-1e6, "-1000000"),
    ] {
        let error = finite_step(&Arm::UNIT, default_angles(), default_rates(), bad).unwrap_err();
        assert_eq!(error, InputError::NegativeDuration { value: bad });
        assert_eq!(error.quantity(), Quantity::Duration);
        let message = error.to_string();
        assert!(message.contains("step duration Δt"), "{message}");
        assert!(message.contains(shown), "{message}");
    }
    let error = finite_step(
        &Arm::UNIT,
        default_angles(),
        default_rates(),
        -f64::MIN_POSITIVE,
    );
    assert!(
        matches!(error, Err(InputError::NegativeDuration { .. })),
        "{error:?}"
    );
}

#[test]
fn a_step_whose_angles_overflow_is_refused() {
    let rates = JointRates::new(1e300, 0.0).unwrap();
    let error = finite_step(&Arm::UNIT, default_angles(), rates, 1e10).unwrap_err();
    assert!(
        matches!(error, InputError::NotFinite { quantity: Quantity::ShoulderAngle, value } if value == f64::INFINITY),
        "{error:?}"
    );
    let rates = JointRates::new(0.0, -1e300).unwrap();
    let error = finite_step(&Arm::UNIT, default_angles(), rates, 1e10).unwrap_err();
    assert_eq!(error.quantity(), Quantity::ElbowAngle, "{error:?}");
}
