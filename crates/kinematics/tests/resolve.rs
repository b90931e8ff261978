//! Tests of rates for a requested tip velocity: the worked example run
//! backwards, the exact inverse at full rank, the four Penrose conditions and
//! least squares at the straight and folded arms, damped least squares and its
//! limit, the 1/sin q₂ blow-up near a singularity (lesson-facts §6), and
//! refusal of unusable requests.

mod support;

use std::f64::consts::PI;

use kinematics::{
    Angles, Arm, DMat2, DVec2, InputError, Quantity, Singularity, damped_inverse, jacobian,
    pseudoinverse, rates_for_velocity, singular_values, singularity,
};
use support::{
    EXTREMES, Lcg, SINGULAR_ELBOWS, angle_samples, arms, assert_close, default_angles, folded,
    straight,
};

fn velocities() -> Vec<DVec2> {
    let mut rng = Lcg::new(0x5EED_2001);
    let mut list = vec![
        DVec2::X,
        DVec2::Y,
        DVec2::new(0.0, 0.5),
        DVec2::new(-1.0, 0.0),
    ];
    for _ in 0..12 {
        list.push(DVec2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)));
    }
    list
}

fn singular_poses() -> Vec<Angles> {
    let mut poses = Vec::new();
    for shoulder in [0.0, 0.3, -1.1, PI / 2.0, PI, -2.9, 7.0] {
        for elbow in SINGULAR_ELBOWS {
            poses.push(Angles::new(shoulder, elbow).unwrap());
        }
    }
    poses
}

#[test]
fn the_worked_example_backwards() {
    // Asking for the worked example's (0, 0.5) m/s gives back its (0.5, −0.5) rad/s.
    let solution =
        rates_for_velocity(&Arm::UNIT, default_angles(), DVec2::new(0.0, 0.5), 0.0).unwrap();
    assert_eq!(solution.exact, Some(DVec2::new(0.5, -0.5)));
    assert_eq!(solution.pseudoinverse, DVec2::new(0.5, -0.5));
    assert_eq!(solution.damped, DVec2::new(0.5, -0.5));
    assert_eq!(solution.reachable_part, DVec2::new(0.0, 0.5));
    assert_eq!(solution.unreachable_part, DVec2::ZERO);
}

#[test]
fn at_full_rank_the_exact_rates_produce_the_request() {
    for arm in arms() {
        for q in angle_samples() {
            if q.is_singular() || q.elbow().sin().abs() < 0.05 {
                continue;
            }
            let j = jacobian(&arm, q);
            for velocity in velocities() {
                let solution = rates_for_velocity(&arm, q, velocity, 0.0).unwrap();
                let exact = solution.exact.expect("full rank has an exact inverse");
                let scale = 1.0 + velocity.length() / (arm.upper_len() * q.elbow().sin().abs());
                assert_close!(
                    j * exact,
                    velocity,
                    1e-12 * scale,
                    "{arm:?} {q:?} {velocity}"
                );
                assert_eq!(solution.pseudoinverse, exact);
                assert_eq!(solution.unreachable_part, DVec2::ZERO);
            }
        }
    }
}

#[test]
fn the_pseudoinverse_meets_the_four_penrose_conditions_everywhere() {
    for arm in arms() {
        let poses = singular_poses()
            .into_iter()
            .chain(angle_samples().into_iter().step_by(3));
        for q in poses {
            let j = jacobian(&arm, q);
            let plus = pseudoinverse(&arm, q);
            let size = arm.reach() * arm.reach();
            let tolerance = if q.is_singular() { 1e-12 * size } else { 1e-6 };
            if !q.is_singular() && q.elbow().sin().abs() < 0.05 {
                continue;
            }
            assert_close!(j * plus * j, j, tolerance, "J J⁺ J = J at {arm:?} {q:?}");
            assert_close!(plus * j * plus, plus, tolerance / size, "J⁺ J J⁺ = J⁺");
            assert_close!(
                (j * plus).transpose(),
                j * plus,
                tolerance,
                "J J⁺ symmetric"
            );
            assert_close!(
                (plus * j).transpose(),
                plus * j,
                tolerance,
                "J⁺ J symmetric"
            );
            if !q.is_singular() {
                assert_close!(j * plus, DMat2::IDENTITY, 1e-9, "J⁺ = J⁻¹ at full rank");
            }
        }
    }
}

#[test]
fn at_the_straight_arm_only_vertical_velocity_is_reachable() {
    let q = straight();
    // (0, 1) is in the column space: rates (0.4, 0.2) produce it exactly.
    let up = rates_for_velocity(&Arm::UNIT, q, DVec2::Y, 0.0).unwrap();
    assert_eq!(up.exact, None);
    assert_close!(up.pseudoinverse, DVec2::new(0.4, 0.2), 1e-15);
    assert_close!(jacobian(&Arm::UNIT, q) * up.pseudoinverse, DVec2::Y, 1e-15);
    assert_eq!(up.unreachable_part, DVec2::ZERO);
    // (1, 0), along the arm, is lost: the least-squares answer is not to move.
    let along = rates_for_velocity(&Arm::UNIT, q, DVec2::X, 0.0).unwrap();
    assert_eq!(along.pseudoinverse, DVec2::ZERO);
    assert_eq!(along.reachable_part, DVec2::ZERO);
    assert_eq!(along.unreachable_part, DVec2::X);
    // The lesson's (1, 0.5): rates (0.2, 0.1) deliver only (0, 0.5).
    let mixed = rates_for_velocity(&Arm::UNIT, q, DVec2::new(1.0, 0.5), 0.0).unwrap();
    assert_close!(mixed.pseudoinverse, DVec2::new(0.2, 0.1), 1e-15);
    assert_close!(mixed.reachable_part, DVec2::new(0.0, 0.5), 1e-15);
    assert_eq!(mixed.unreachable_part, DVec2::new(1.0, 0.0));
}

#[test]
fn at_the_folded_arm_only_the_elbow_moves_the_tip() {
    let solution = rates_for_velocity(&Arm::UNIT, folded(), DVec2::new(0.3, -0.5), 0.0).unwrap();
    // J(0, π) = [[0, 0], [0, −1]]: (0, −0.5) m/s needs q̇₂ = 0.5 and no shoulder rate.
    assert_close!(solution.pseudoinverse, DVec2::new(0.0, 0.5), 1e-15);
    assert_eq!(solution.unreachable_part, DVec2::new(0.3, 0.0));
}

#[test]
fn pseudoinverse_rates_are_least_squares_and_shortest_at_rank_one() {
    let mut rng = Lcg::new(0x5EED_2002);
    for arm in arms() {
        for q in singular_poses() {
            let j = jacobian(&arm, q);
            let Singularity::RankOne {
                null_rates, lost, ..
            } = singularity(&arm, q)
            else {
                panic!("{q:?} is singular");
            };
            for velocity in velocities() {
                let solution = rates_for_velocity(&arm, q, velocity, 0.0).unwrap();
                let residual = (j * solution.pseudoinverse - velocity).length();
                let scale = 1e-12 * (1.0 + velocity.length()) * arm.reach();
                // The residual is exactly the lost part of the request.
                assert_close!(residual, lost.dot(velocity).abs(), scale, "{arm:?} {q:?}");
                assert_close!(
                    solution.reachable_part + solution.unreachable_part,
                    velocity,
                    scale
                );
                // No other rates come closer, and the answer has no null-space part.
                for _ in 0..20 {
                    let other = DVec2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
                    assert!((j * other - velocity).length() >= residual - scale);
                }
                let null_part = solution.pseudoinverse.dot(null_rates);
                assert_close!(null_part, 0.0, scale / arm.upper_len().min(arm.fore_len()));
            }
        }
    }
}

#[test]
fn damped_least_squares_tends_to_the_pseudoinverse_as_the_damping_vanishes() {
    for arm in arms() {
        let poses = singular_poses()
            .into_iter()
            .chain([default_angles(), Angles::from_degrees(30.0, -60.0).unwrap()]);
        for q in poses {
            let plus = pseudoinverse(&arm, q);
            // On each singular direction σ/(σ² + λ²) differs from 1/σ by
            // λ²/(σ(σ² + λ²)) ≤ λ²/σ³, σ the smallest non-zero singular value.
            let [largest, smallest] = singular_values(&arm, q);
            let sigma = if q.is_singular() { largest } else { smallest };
            let mut last = f64::INFINITY;
            for damping in [0.5, 0.1, 0.01, 1e-3] {
                let gap = (damped_inverse(&arm, q, damping).unwrap() - plus)
                    .to_cols_array()
                    .iter()
                    .fold(0.0_f64, |worst, entry| worst.max(entry.abs()));
                assert!(gap < last, "{arm:?} {q:?} λ = {damping}: {gap} ≥ {last}");
                let bound = damping * damping / sigma.powi(3);
                assert!(
                    gap <= bound * 1.01 + 1e-12,
                    "{arm:?} {q:?} λ = {damping}: {gap} > {bound}"
                );
                last = gap;
            }
            assert_eq!(damped_inverse(&arm, q, 0.0).unwrap(), plus);
            // Only λ² matters.
            assert_eq!(
                damped_inverse(&arm, q, -0.2).unwrap(),
                damped_inverse(&arm, q, 0.2).unwrap()
            );
        }
    }
}

#[test]
fn damped_rates_solve_the_damped_problem_and_stay_bounded() {
    for arm in arms() {
        for q in angle_samples()
            .into_iter()
            .step_by(5)
            .chain(singular_poses())
        {
            let j = jacobian(&arm, q);
            for damping in [0.05, 0.1, 0.5] {
                for velocity in velocities() {
                    let damped = rates_for_velocity(&arm, q, velocity, damping)
                        .unwrap()
                        .damped;
                    // The minimiser of ‖J q̇ − v‖² + λ²‖q̇‖² has zero gradient there.
                    let gradient =
                        j.transpose() * (j * damped - velocity) + damped * damping.powi(2);
                    let scale = 1e-12 * (1.0 + velocity.length()) * arm.reach().powi(2);
                    assert_close!(gradient, DVec2::ZERO, scale, "{arm:?} {q:?} λ = {damping}");
                    // σ/(σ² + λ²) ≤ 1/(2λ) on each singular direction.
                    assert!(damped.length() <= velocity.length() / (2.0 * damping) * (1.0 + 1e-9));
                }
            }
        }
    }
}

#[test]
fn near_a_singularity_the_exact_rates_grow_like_one_over_sin_q2() {
    // Moving the tip towards the shoulder, (−1, 0) m/s, with q₁ = 0:
    // J⁻¹(−1, 0) = (−cos q₂, 1 + cos q₂) / sin q₂, whose length times sin q₂ tends to √5.
    let request = DVec2::new(-1.0, 0.0);
    let mut previous = 0.0;
    for elbow_degrees in [10.0, 1.0, 0.1, 0.01, 0.001] {
        let q = Angles::from_degrees(0.0, elbow_degrees).unwrap();
        let exact = rates_for_velocity(&Arm::UNIT, q, request, 0.0)
            .unwrap()
            .exact
            .unwrap();
        let sin = q.elbow().sin();
        assert_close!(
            exact,
            DVec2::new(-q.elbow().cos(), 1.0 + q.elbow().cos()) / sin,
            1e-9 / sin
        );
        assert!(exact.length() > 9.0 * previous, "{elbow_degrees}°");
        previous = exact.length();
        // ‖J⁻¹ v‖ sin q₂ = √(cos² q₂ + (1 + cos q₂)²) = √5 − O(q₂²).
        let limit = 5.0_f64.sqrt();
        let deviation = (exact.length() * sin - limit).abs();
        assert!(
            deviation < q.elbow().powi(2),
            "{elbow_degrees}°: {deviation}"
        );
        // Damping keeps the rates bounded, at the price of not quite delivering the request.
        let damped = rates_for_velocity(&Arm::UNIT, q, request, 0.1)
            .unwrap()
            .damped;
        assert!(damped.length() <= 1.0 / (2.0 * 0.1) + 1e-9);
    }
    // The lesson's figure: at q₂ = 1° about (−57.3, 114.6) rad/s.
    let one_degree = Angles::from_degrees(0.0, 1.0).unwrap();
    let exact = rates_for_velocity(&Arm::UNIT, one_degree, request, 0.0)
        .unwrap()
        .exact
        .unwrap();
    assert_close!(exact, DVec2::new(-57.29, 114.59), 0.01);
}

#[test]
fn unusable_requests_are_refused_and_extremes_never_panic() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let error = rates_for_velocity(&Arm::UNIT, default_angles(), DVec2::new(bad, 0.0), 0.0)
            .unwrap_err();
        assert!(matches!(
            error,
            InputError::NotFinite {
                quantity: Quantity::TipVelocity,
                ..
            }
        ));
        assert!(error.to_string().contains("requested tip velocity"));
        let error = rates_for_velocity(&Arm::UNIT, default_angles(), DVec2::X, bad).unwrap_err();
        assert!(matches!(
            error,
            InputError::NotFinite {
                quantity: Quantity::Damping,
                ..
            }
        ));
        assert!(error.to_string().contains("damping λ"));
    }
    for arm in arms() {
        for q in singular_poses().into_iter().chain([default_angles()]) {
            for x in EXTREMES.into_iter().filter(|v| v.is_finite()) {
                for damping in EXTREMES.into_iter().filter(|v| v.is_finite()) {
                    let _ = rates_for_velocity(&arm, q, DVec2::new(x, -x), damping);
                    let _ = damped_inverse(&arm, q, damping);
                }
            }
        }
    }
}
