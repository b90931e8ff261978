//! Tests of the arm module: the worked example of lesson-facts §4, forward
//! kinematics, the Jacobian against finite differences, contributions, and
//! refusal of unusable angles, rates and link lengths.

mod support;

use std::f64::consts::{FRAC_PI_2, PI};

use kinematics::format::{fixed, pair};
use kinematics::{
    Angles, Arm, DMat2, DVec2, InputError, JointRates, Quantity, contributions, elbow_position,
    jacobian, joint_positions, tip_position, tip_speed, tip_velocity,
};
use support::{
    LENGTHS, angle_samples, arms, assert_close, default_angles, default_rates,
    finite_difference_jacobian, rate_samples,
};

// §4, the worked example.

#[test]
fn default_tip_is_at_one_one() {
    let tip = tip_position(&Arm::UNIT, default_angles());
    assert_close!(tip, DVec2::new(1.0, 1.0), 1e-15);
    assert_eq!(pair(tip, 6), "(1.000000, 1.000000)");
    assert_eq!(pair(tip, 3), "(1.000, 1.000)");
}

#[test]
fn joint_positions_are_the_elbow_and_the_tip_to_the_last_bit() {
    for arm in arms() {
        for q in angle_samples() {
            let (elbow, tip) = joint_positions(&arm, q);
            assert_eq!(elbow, elbow_position(&arm, q), "{q:?}");
            assert_eq!(tip, tip_position(&arm, q), "{q:?}");
        }
    }
}

#[test]
fn default_elbow_is_one_metre_along_x() {
    assert_close!(
        elbow_position(&Arm::UNIT, default_angles()),
        DVec2::new(1.0, 0.0),
        1e-15
    );
}

#[test]
fn default_jacobian_is_minus_one_minus_one_one_zero() {
    let j = jacobian(&Arm::UNIT, default_angles());
    // Rows x and y; columns q₁ and q₂.
    let expected = DMat2::from_cols(DVec2::new(-1.0, 1.0), DVec2::new(-1.0, 0.0));
    assert_close!(j, expected, 1e-15);
    assert_close!(j.row(0), DVec2::new(-1.0, -1.0), 1e-15);
    assert_close!(j.row(1), DVec2::new(1.0, 0.0), 1e-15);
}

#[test]
fn default_velocity_is_straight_up_at_half_a_metre_per_second() {
    let velocity = tip_velocity(&Arm::UNIT, default_angles(), default_rates());
    assert_close!(velocity, DVec2::new(0.0, 0.5), 1e-15);
    assert_eq!(pair(velocity, 6), "(0.000000, 0.500000)");
    let speed = tip_speed(&Arm::UNIT, default_angles(), default_rates());
    assert_close!(speed, 0.5, 1e-15);
    assert_eq!(fixed(speed, 6), "0.500000");
}

#[test]
fn default_contributions_cancel_horizontally() {
    let c = contributions(&Arm::UNIT, default_angles(), default_rates());
    assert_close!(c.shoulder, DVec2::new(-0.5, 0.5), 1e-15);
    assert_close!(c.elbow, DVec2::new(0.5, 0.0), 1e-15);
    assert_close!(c.total(), DVec2::new(0.0, 0.5), 1e-15);
    assert_eq!(pair(c.shoulder, 6), "(-0.500000, 0.500000)");
    // The elbow's y part is −0.5 · 0 = −0.0, which must not print with a sign.
    assert_eq!(pair(c.elbow, 6), "(0.500000, 0.000000)");
    assert_eq!(pair(c.elbow, 3), "(0.500, 0.000)");
}

#[test]
fn degrees_convert_to_the_exact_radians_at_quarter_turns() {
    assert_eq!(default_angles(), Angles::new(0.0, FRAC_PI_2).unwrap());
    for (deg, rad) in [
        (0.0, 0.0),
        (90.0, FRAC_PI_2),
        (-90.0, -FRAC_PI_2),
        (180.0, PI),
        (-180.0, -PI),
        (270.0, 3.0 * FRAC_PI_2),
        (360.0, 2.0 * PI),
    ] {
        let q = Angles::from_degrees(deg, deg).unwrap();
        assert_eq!(q.shoulder(), rad, "{deg}°");
        assert_eq!(q.elbow(), rad, "{deg}°");
    }
    for deg in [1.0, 30.0, -45.0, 179.0, 12.345] {
        let q = Angles::from_degrees(deg, -deg).unwrap();
        assert_close!(q.shoulder(), deg * PI / 180.0, 1e-15, "{deg}°");
        assert_close!(q.elbow(), -deg * PI / 180.0, 1e-15, "{deg}°");
    }
}

#[test]
fn accessors_return_what_was_given() {
    let arm = Arm::new(1.7, 0.9).unwrap();
    assert_eq!((arm.upper_len(), arm.fore_len()), (1.7, 0.9));
    assert_eq!(arm.reach(), 1.7 + 0.9);
    assert_eq!(Arm::default(), Arm::UNIT);
    assert_eq!(
        (
            Arm::UNIT.upper_len(),
            Arm::UNIT.fore_len(),
            Arm::UNIT.reach()
        ),
        (1.0, 1.0, 2.0)
    );

    let q = Angles::new(0.25, -1.5).unwrap();
    assert_eq!((q.shoulder(), q.elbow()), (0.25, -1.5));
    assert_eq!(q.to_vec(), DVec2::new(0.25, -1.5));
    let moved = q.moved_by(DVec2::new(0.5, 0.25)).unwrap();
    assert_eq!(moved.to_vec(), DVec2::new(0.75, -1.25));

    let rates = JointRates::new(0.5, -0.5).unwrap();
    assert_eq!((rates.shoulder(), rates.elbow()), (0.5, -0.5));
    assert_eq!(rates.to_vec(), DVec2::new(0.5, -0.5));
    assert_eq!(JointRates::from_vec(DVec2::new(0.5, -0.5)).unwrap(), rates);
    assert_eq!(Angles::default().to_vec(), DVec2::ZERO);
    assert_eq!(JointRates::default().to_vec(), DVec2::ZERO);
}

// §2 and §3, over many configurations.

#[test]
fn tip_follows_the_forward_kinematics_formula() {
    for arm in arms() {
        let (l1, l2) = (arm.upper_len(), arm.fore_len());
        for q in angle_samples() {
            let (q1, q2) = (q.shoulder(), q.elbow());
            let expected = DVec2::new(
                l1 * q1.cos() + l2 * (q1 + q2).cos(),
                l1 * q1.sin() + l2 * (q1 + q2).sin(),
            );
            assert_close!(tip_position(&arm, q), expected, 1e-12, "{arm:?} {q:?}");
            assert_close!(
                elbow_position(&arm, q),
                DVec2::new(l1 * q1.cos(), l1 * q1.sin()),
                1e-12,
                "{arm:?} {q:?}"
            );
        }
    }
}

#[test]
fn jacobian_matches_the_closed_form() {
    for arm in arms() {
        let (l1, l2) = (arm.upper_len(), arm.fore_len());
        for q in angle_samples() {
            let (s1, c1) = q.shoulder().sin_cos();
            let (s12, c12) = (q.shoulder() + q.elbow()).sin_cos();
            let expected = DMat2::from_cols(
                DVec2::new(-l1 * s1 - l2 * s12, l1 * c1 + l2 * c12),
                DVec2::new(-l2 * s12, l2 * c12),
            );
            assert_close!(jacobian(&arm, q), expected, 1e-12, "{arm:?} {q:?}");
        }
    }
}

#[test]
fn jacobian_matches_central_finite_differences() {
    let h = 1e-5;
    for arm in arms() {
        for q in angle_samples() {
            let analytic = jacobian(&arm, q);
            let numeric = finite_difference_jacobian(&arm, q, h);
            assert_close!(analytic, numeric, 1e-6, "{arm:?} {q:?}");
        }
    }
}

#[test]
fn jacobian_columns_are_the_sweeps_of_each_joint() {
    for arm in arms() {
        for q in angle_samples() {
            let j = jacobian(&arm, q);
            let tip = tip_position(&arm, q);
            let elbow = elbow_position(&arm, q);
            // Shoulder: the whole arm turns about the origin. Elbow: only link 2,
            // about the elbow.
            assert_close!(j.x_axis, tip.perp(), 1e-12, "{arm:?} {q:?}");
            assert_close!(j.y_axis, (tip - elbow).perp(), 1e-12, "{arm:?} {q:?}");
            assert_close!(j.y_axis.length(), arm.fore_len(), 1e-12, "{arm:?} {q:?}");
        }
    }
}

#[test]
fn contributions_sum_to_the_tip_velocity() {
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(3) {
            let j = jacobian(&arm, q);
            for rates in rate_samples() {
                let c = contributions(&arm, q, rates);
                let velocity = tip_velocity(&arm, q, rates);
                assert_close!(c.shoulder, j.x_axis * rates.shoulder(), 1e-15);
                assert_close!(c.elbow, j.y_axis * rates.elbow(), 1e-15);
                assert_close!(
                    c.shoulder + c.elbow,
                    velocity,
                    1e-12,
                    "{arm:?} {q:?} {rates:?}"
                );
                assert_close!(c.total(), velocity, 1e-12);
                assert_close!(
                    velocity,
                    j * rates.to_vec(),
                    1e-12,
                    "{arm:?} {q:?} {rates:?}"
                );
                assert_close!(tip_speed(&arm, q, rates), velocity.length(), 1e-12);
            }
        }
    }
}

#[test]
fn velocity_is_the_time_derivative_along_the_motion() {
    // ṗ = J q̇ is the chain rule, exact at the instant: compare with a central
    // difference of the tip along q(t) = q + q̇ t.
    let h = 1e-6;
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(5) {
            for rates in rate_samples() {
                let ahead = tip_position(&arm, q.moved_by(rates.to_vec() * h).unwrap());
                let behind = tip_position(&arm, q.moved_by(-rates.to_vec() * h).unwrap());
                let numeric = (ahead - behind) / (2.0 * h);
                assert_close!(
                    tip_velocity(&arm, q, rates),
                    numeric,
                    1e-6,
                    "{arm:?} {q:?} {rates:?}"
                );
            }
        }
    }
}

#[test]
fn tip_stays_within_the_annulus_the_links_can_reach() {
    for arm in arms() {
        let (l1, l2) = (arm.upper_len(), arm.fore_len());
        for q in angle_samples() {
            let distance = tip_position(&arm, q).length();
            assert!(distance <= l1 + l2 + 1e-12, "{arm:?} {q:?}: {distance}");
            assert!(distance <= arm.reach() + 1e-12, "{arm:?} {q:?}: {distance}");
            assert!(
                distance >= (l1 - l2).abs() - 1e-12,
                "{arm:?} {q:?}: {distance}"
            );
            let forearm = (tip_position(&arm, q) - elbow_position(&arm, q)).length();
            assert_close!(forearm, l2, 1e-12, "{arm:?} {q:?}");
            assert_close!(elbow_position(&arm, q).length(), l1, 1e-12, "{arm:?} {q:?}");
        }
    }
}

#[test]
fn straight_arm_reaches_full_length_and_folded_arm_the_difference() {
    for &(l1, l2) in &LENGTHS {
        let arm = Arm::new(l1, l2).unwrap();
        for shoulder_deg in [-180.0, -90.0, 0.0, 45.0, 90.0, 180.0] {
            let straight = Angles::from_degrees(shoulder_deg, 0.0).unwrap();
            let folded = Angles::from_degrees(shoulder_deg, 180.0).unwrap();
            assert_close!(tip_position(&arm, straight).length(), l1 + l2, 1e-12);
            assert_close!(tip_position(&arm, folded).length(), (l1 - l2).abs(), 1e-12);
        }
    }
}

// Bad input.

const NON_FINITE: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

fn is_not_finite(error: InputError, quantity: Quantity, value: f64) -> bool {
    match error {
        InputError::NotFinite {
            quantity: q,
            value: v,
        } => q == quantity && (v == value || (v.is_nan() && value.is_nan())),
        _ => false,
    }
}

#[test]
fn angles_refuse_non_finite_values_in_radians_and_degrees() {
    for bad in NON_FINITE {
        for constructor in [Angles::new, Angles::from_degrees] {
            let error = constructor(bad, 0.0).unwrap_err();
            assert!(
                is_not_finite(error, Quantity::ShoulderAngle, bad),
                "{error:?}"
            );
            assert_eq!(error.quantity(), Quantity::ShoulderAngle);
            let error = constructor(0.5, bad).unwrap_err();
            assert!(is_not_finite(error, Quantity::ElbowAngle, bad), "{error:?}");
            assert_eq!(error.quantity(), Quantity::ElbowAngle);
            // The shoulder is checked first.
            let error = constructor(bad, bad).unwrap_err();
            assert_eq!(error.quantity(), Quantity::ShoulderAngle);
        }
    }
}

#[test]
fn moving_angles_past_the_largest_f64_is_refused() {
    let q = Angles::new(f64::MAX, -f64::MAX).unwrap();
    let error = q.moved_by(DVec2::new(f64::MAX, 0.0)).unwrap_err();
    assert!(
        is_not_finite(error, Quantity::ShoulderAngle, f64::INFINITY),
        "{error:?}"
    );
    let error = q.moved_by(DVec2::new(0.0, -f64::MAX)).unwrap_err();
    assert!(
        is_not_finite(error, Quantity::ElbowAngle, f64::NEG_INFINITY),
        "{error:?}"
    );
    let error = q.moved_by(DVec2::new(f64::NAN, 0.0)).unwrap_err();
    assert!(
        is_not_finite(error, Quantity::ShoulderAngle, f64::NAN),
        "{error:?}"
    );
}

#[test]
fn rates_refuse_non_finite_values() {
    for bad in NON_FINITE {
        let error = JointRates::new(bad, 0.0).unwrap_err();
        assert!(
            is_not_finite(error, Quantity::ShoulderRate, bad),
            "{error:?}"
        );
        let error = JointRates::new(0.0, bad).unwrap_err();
        assert!(is_not_finite(error, Quantity::ElbowRate, bad), "{error:?}");
        let error = JointRates::from_vec(DVec2::new(1.0, bad)).unwrap_err();
        assert!(is_not_finite(error, Quantity::ElbowRate, bad), "{error:?}");
        let error = JointRates::from_vec(DVec2::new(bad, 1.0)).unwrap_err();
        assert!(
            is_not_finite(error, Quantity::ShoulderRate, bad),
            "{error:?}"
        );
    }
}

#[test]
fn link_lengths_must_be_finite_and_positive() {
    for bad in NON_FINITE {
        let error = Arm::new(bad, 1.0).unwrap_err();
        assert!(
            is_not_finite(error, Quantity::UpperLength, bad),
            "{error:?}"
        );
        let error = Arm::new(1.0, bad).unwrap_err();
        assert!(is_not_finite(error, Quantity::ForeLength, bad), "{error:?}");
    }
    for bad in [0.0, -0.0, -1.0, -2.5, -f64::MIN_POSITIVE, -5e-324, f64::MIN] {
        let error = Arm::new(bad, 1.0).unwrap_err();
        assert_eq!(
            error,
            InputError::NonPositiveLength {
                quantity: Quantity::UpperLength,
                value: bad
            }
        );
        let error = Arm::new(1.0, bad).unwrap_err();
        assert_eq!(
            error,
            InputError::NonPositiveLength {
                quantity: Quantity::ForeLength,
                value: bad
            }
        );
    }
    // Tiny and huge positive lengths are lengths.
    for good in [5e-324, f64::MIN_POSITIVE, 1e-9, 1e300, f64::MAX] {
        let arm = Arm::new(good, good).unwrap();
        assert_eq!((arm.upper_len(), arm.fore_len()), (good, good));
    }
}
