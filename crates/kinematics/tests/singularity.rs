//! Tests of rank, determinant and the rank-one description: the straight and
//! folded arms of lesson-facts §6, det J = L₁L₂ sin q₂ everywhere, and the
//! null space and reachable direction at every singular configuration.

mod support;

use std::f64::consts::PI;

use kinematics::format::fixed;
use kinematics::{
    Angles, Arm, DMat2, DVec2, JointRates, Singularity, determinant, jacobian, rank, singularity,
    tip_position, tip_velocity,
};
use support::{
    Lcg, NEAR_SINGULAR_ELBOWS, SINGULAR_ELBOWS, angle_samples, arms, assert_close, cross,
    default_angles, folded, rate_samples, straight,
};

/// The parts of a rank-one description; panics at full rank.
fn rank_one(arm: &Arm, q: Angles) -> (DVec2, DVec2, DVec2) {
    match singularity(arm, q) {
        Singularity::RankOne {
            null_rates,
            reachable,
            lost,
        } => (null_rates, reachable, lost),
        other => panic!("{arm:?} {q:?}: expected rank one, got {other:?}"),
    }
}

/// True when the first clearly non-zero component is positive.
fn leads_positive(v: DVec2) -> bool {
    if v.x.abs() > 1e-12 {
        v.x > 0.0
    } else {
        v.y > 0.0
    }
}

// §4.

#[test]
fn default_configuration_has_full_rank_and_unit_determinant() {
    let q = default_angles();
    assert_eq!(rank(q), 2);
    assert!(!q.is_singular());
    assert_eq!(determinant(&Arm::UNIT, q), 1.0);
    assert_eq!(
        singularity(&Arm::UNIT, q),
        Singularity::FullRank { determinant: 1.0 }
    );
    assert_eq!(singularity(&Arm::UNIT, q).rank(), 2);
    assert_eq!(singularity(&Arm::UNIT, q).determinant(), 1.0);
    assert_eq!(fixed(determinant(&Arm::UNIT, q), 3), "1.000");
}

// §6, the straight arm.

#[test]
fn straight_arm_jacobian_loses_the_horizontal() {
    let q = straight();
    let j = jacobian(&Arm::UNIT, q);
    assert_close!(j.row(0), DVec2::new(0.0, 0.0), 1e-15);
    assert_close!(j.row(1), DVec2::new(2.0, 1.0), 1e-15);
    assert_eq!(rank(q), 1);
    assert_eq!(determinant(&Arm::UNIT, q), 0.0);
    assert_eq!(singularity(&Arm::UNIT, q).rank(), 1);
    assert_eq!(singularity(&Arm::UNIT, q).determinant(), 0.0);

    let (null_rates, reachable, lost) = rank_one(&Arm::UNIT, q);
    assert_close!(null_rates, DVec2::new(1.0, -2.0) / 5.0_f64.sqrt(), 1e-15);
    assert_close!(j * null_rates, DVec2::ZERO, 1e-15);
    assert_close!(reachable, DVec2::new(0.0, 1.0), 1e-15);
    assert_close!(lost.abs(), DVec2::new(1.0, 0.0), 1e-15);
    assert_eq!(lost.y, 0.0, "the lost direction is exactly horizontal");
}

#[test]
fn straight_arm_moves_the_tip_only_vertically_at_two_q1_plus_q2() {
    for rates in rate_samples() {
        let velocity = tip_velocity(&Arm::UNIT, straight(), rates);
        assert_eq!(velocity.x, 0.0, "{rates:?}");
        assert_close!(
            velocity.y,
            2.0 * rates.shoulder() + rates.elbow(),
            1e-15,
            "{rates:?}"
        );
    }
    let null = JointRates::new(0.5, -1.0).unwrap();
    assert_eq!(tip_velocity(&Arm::UNIT, straight(), null), DVec2::ZERO);
}

// §6, the folded arm.

#[test]
fn folded_arm_has_rank_one_and_puts_the_tip_on_the_shoulder() {
    let q = folded();
    let j = jacobian(&Arm::UNIT, q);
    assert_close!(j.row(0), DVec2::new(0.0, 0.0), 1e-15);
    assert_close!(j.row(1), DVec2::new(0.0, -1.0), 1e-15);
    assert_eq!(rank(q), 1);
    assert_eq!(determinant(&Arm::UNIT, q), 0.0);
    assert_eq!(tip_position(&Arm::UNIT, q), DVec2::ZERO);

    let (null_rates, reachable, lost) = rank_one(&Arm::UNIT, q);
    // Turning the shoulder alone spins the arm about a tip that stays put.
    assert_close!(null_rates, DVec2::new(1.0, 0.0), 1e-15);
    assert_close!(j * null_rates, DVec2::ZERO, 1e-15);
    assert_close!(reachable, DVec2::new(0.0, 1.0), 1e-15);
    assert_close!(lost.abs(), DVec2::new(1.0, 0.0), 1e-15);
    let spin = JointRates::new(1.0, 0.0).unwrap();
    assert_eq!(tip_velocity(&Arm::UNIT, q, spin), DVec2::ZERO);
}

#[test]
fn controls_at_zero_and_half_turns_are_exactly_singular() {
    for shoulder in [-180.0, -90.0, -37.0, 0.0, 1.0, 90.0, 180.0] {
        for elbow in [0.0, -0.0, 180.0, -180.0, 360.0, -360.0] {
            let q = Angles::from_degrees(shoulder, elbow).unwrap();
            assert!(q.is_singular(), "{shoulder}°, {elbow}°");
            assert_eq!(rank(q), 1, "{shoulder}°, {elbow}°");
            for arm in arms() {
                assert_eq!(determinant(&arm, q), 0.0);
                // Exactly parallel columns: the computed determinant vanishes.
                assert_close!(jacobian(&arm, q).determinant(), 0.0, 1e-15, "{arm:?} {q:?}");
            }
        }
        for elbow in [1.0, -1.0, 90.0, -90.0, 179.0, -179.0, 270.0] {
            let q = Angles::from_degrees(shoulder, elbow).unwrap();
            assert!(!q.is_singular(), "{shoulder}°, {elbow}°");
            assert_eq!(rank(q), 2, "{shoulder}°, {elbow}°");
        }
    }
}

#[test]
fn near_singular_configurations_keep_full_rank() {
    for arm in arms() {
        for &elbow in &NEAR_SINGULAR_ELBOWS {
            let q = Angles::new(0.4, elbow).unwrap();
            assert_eq!(rank(q), 2, "{elbow}");
            let expected = arm.upper_len() * arm.fore_len() * elbow.sin();
            assert_eq!(
                singularity(&arm, q),
                Singularity::FullRank {
                    determinant: expected
                }
            );
            assert_ne!(determinant(&arm, q), 0.0);
        }
    }
}

// §6, det J = L₁L₂ sin q₂ everywhere.

#[test]
fn determinant_is_product_of_lengths_times_sine_of_elbow() {
    for arm in arms() {
        let (l1, l2) = (arm.upper_len(), arm.fore_len());
        for q in angle_samples() {
            let det = determinant(&arm, q);
            let computed = jacobian(&arm, q).determinant();
            assert_close!(det, l1 * l2 * q.elbow().sin(), 1e-12, "{arm:?} {q:?}");
            assert_close!(det, computed, 1e-12, "{arm:?} {q:?}");
            assert_eq!(singularity(&arm, q).determinant(), det, "{arm:?} {q:?}");
            assert_eq!(singularity(&arm, q).rank(), rank(q), "{arm:?} {q:?}");
            assert_eq!(rank(q) == 1, q.is_singular());
            if q.is_singular() {
                assert_eq!(det, 0.0);
            }
        }
    }
}

#[test]
fn determinant_of_a_general_matrix_agrees_with_glam() {
    // The identity det J = L₁L₂ sin q₂ against an independent 2 × 2 determinant.
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(3) {
            let j = jacobian(&arm, q);
            let by_hand = j.x_axis.x * j.y_axis.y - j.y_axis.x * j.x_axis.y;
            assert_close!(by_hand, DMat2::determinant(&j), 1e-12);
            assert_close!(determinant(&arm, q), by_hand, 1e-12, "{arm:?} {q:?}");
        }
    }
}

// The rank-one description at every singular configuration.

fn singular_samples() -> Vec<Angles> {
    let mut rng = Lcg::new(0x5EED_0005);
    let mut samples = Vec::new();
    for &elbow in &SINGULAR_ELBOWS {
        for i in -12..=12 {
            samples.push(Angles::new(f64::from(i) * PI / 12.0, elbow).unwrap());
        }
        for _ in 0..40 {
            samples.push(Angles::new(rng.uniform(-10.0, 10.0), elbow).unwrap());
        }
    }
    for shoulder in [-180.0, -90.0, 0.0, 33.0, 90.0, 180.0] {
        for elbow in [0.0, 180.0, -180.0] {
            samples.push(Angles::from_degrees(shoulder, elbow).unwrap());
        }
    }
    samples
}

#[test]
fn rank_one_null_rates_give_no_tip_velocity() {
    for arm in arms() {
        for q in singular_samples() {
            assert_eq!(rank(q), 1, "{q:?}");
            let (null_rates, _, _) = rank_one(&arm, q);
            assert_close!(null_rates.length(), 1.0, 1e-12, "{arm:?} {q:?}");
            assert!(leads_positive(null_rates), "{arm:?} {q:?}: {null_rates:?}");
            let j = jacobian(&arm, q);
            assert_close!(j * null_rates, DVec2::ZERO, 1e-12, "{arm:?} {q:?}");
            let rates = JointRates::from_vec(null_rates * 1.7).unwrap();
            assert_close!(
                tip_velocity(&arm, q, rates),
                DVec2::ZERO,
                1e-12,
                "{arm:?} {q:?}"
            );
        }
    }
}

#[test]
fn rank_one_columns_and_velocities_lie_along_the_reachable_direction() {
    for arm in arms() {
        for q in singular_samples() {
            let (_, reachable, lost) = rank_one(&arm, q);
            let j = jacobian(&arm, q);
            assert_close!(reachable.length(), 1.0, 1e-12, "{arm:?} {q:?}");
            assert_close!(lost.length(), 1.0, 1e-12, "{arm:?} {q:?}");
            assert!(leads_positive(reachable), "{arm:?} {q:?}: {reachable:?}");
            // Perpendicular to `reachable`; its sign is the singularity module's
            // convention and is not pinned here.
            assert_close!(lost.abs(), reachable.perp().abs(), 1e-15, "{arm:?} {q:?}");
            assert_close!(reachable.dot(lost), 0.0, 1e-12, "{arm:?} {q:?}");
            for column in [j.x_axis, j.y_axis] {
                assert_close!(
                    cross(column, reachable),
                    0.0,
                    1e-12,
                    "{arm:?} {q:?} {column:?}"
                );
                assert_close!(column.dot(lost), 0.0, 1e-12, "{arm:?} {q:?} {column:?}");
            }
            for rates in rate_samples() {
                let velocity = tip_velocity(&arm, q, rates);
                assert_close!(velocity.dot(lost), 0.0, 1e-11, "{arm:?} {q:?} {rates:?}");
            }
        }
    }
}

#[test]
fn rank_one_is_claimed_only_where_the_jacobian_is_rank_one() {
    // Exact f64 multiples of π far from zero drift from the true multiples; a
    // configuration called singular must still have parallel columns.
    let mut elbows = vec![3.0 * PI, -4.0 * PI, 5.0 * PI, 1e6 * PI];
    elbows.extend((10..=60).step_by(10).map(|p| PI * (1u64 << p) as f64));
    for elbow in elbows {
        let q = Angles::new(0.3, elbow).unwrap();
        for arm in arms() {
            let j = jacobian(&arm, q);
            let scale = arm.upper_len() * arm.fore_len();
            if rank(q) == 1 {
                assert_close!(j.determinant() / scale, 0.0, 1e-12, "{arm:?} {q:?}");
                let (null_rates, _, _) = rank_one(&arm, q);
                assert_close!(j * null_rates, DVec2::ZERO, 1e-12, "{arm:?} {q:?}");
            } else {
                assert_close!(
                    determinant(&arm, q),
                    j.determinant(),
                    1e-12,
                    "{arm:?} {q:?}"
                );
            }
        }
    }
}
