//! Tests of the velocity ellipse and the singular values: the straight, folded
//! and worked-example arms, the defining property J vᵢ = σᵢuᵢ everywhere, a
//! brute-force search over unit rates, and exact zeros at rank 1.

mod support;

use std::f64::consts::{PI, TAU};

use kinematics::format::fixed;
use kinematics::{
    Angles, Arm, DMat2, DVec2, Singularity, determinant, ellipse_of_matrix, jacobian,
    singular_values, singularity, velocity_ellipse,
};
use support::{angle_samples, arms, assert_close, cross, default_angles, folded, straight};

/// The readout the experiment shows: "σ₁, σ₂" to three decimals.
fn shown(values: [f64; 2]) -> String {
    format!("{}, {}", fixed(values[0], 3), fixed(values[1], 3))
}

// Lesson-facts §6 and the figures.

#[test]
fn straight_arm_has_singular_values_root_five_and_zero() {
    let ellipse = velocity_ellipse(&Arm::UNIT, straight());
    assert_eq!(ellipse.singular_values, [5f64.sqrt(), 0.0]);
    assert_eq!(shown(ellipse.singular_values), "2.236, 0.000");
    assert!(ellipse.is_degenerate());
    // Every velocity is vertical; the lost direction is along the arm.
    assert_close!(ellipse.axes[0], DVec2::Y, 1e-15);
    assert_close!(ellipse.axes[1], DVec2::X, 1e-15);
    // The null-space rates (1, −2)/√5 give no velocity, and v₁ ∝ (2, 1) gives the most.
    let root5 = 5f64.sqrt();
    assert_close!(
        ellipse.rate_directions[1],
        DVec2::new(1.0, -2.0) / root5,
        1e-15
    );
    assert_close!(
        ellipse.rate_directions[0],
        DVec2::new(2.0, 1.0) / root5,
        1e-15
    );
}

#[test]
fn folded_arm_has_singular_values_one_and_zero() {
    let ellipse = velocity_ellipse(&Arm::UNIT, folded());
    assert_eq!(ellipse.singular_values, [1.0, 0.0]);
    assert_eq!(shown(ellipse.singular_values), "1.000, 0.000");
    assert!(ellipse.is_degenerate());
    // Only the elbow moves the tip, and only vertically.
    assert_close!(ellipse.rate_directions[1], DVec2::X, 1e-15);
    assert_close!(ellipse.axes[0], DVec2::Y, 1e-15);
}

#[test]
fn worked_example_has_the_golden_ratio_pair() {
    // JᵀJ = [[2, 1], [1, 1]], whose eigenvalues are φ² and 1/φ².
    let golden = (1.0 + 5f64.sqrt()) / 2.0;
    let ellipse = velocity_ellipse(&Arm::UNIT, default_angles());
    assert_close!(ellipse.singular_values, [golden, 1.0 / golden], 1e-15);
    assert_eq!(shown(ellipse.singular_values), "1.618, 0.618");
    assert!(!ellipse.is_degenerate());
}

// The definition, everywhere.

/// Checks J vᵢ = σᵢuᵢ, orthonormal axes and rate directions, σ₁ ≥ σ₂ ≥ 0,
/// σ₁σ₂ = |det| and σ₁² + σ₂² = ‖J‖²(Frobenius).
fn check_decomposition(j: DMat2, ellipse: &kinematics::VelocityEllipse, tol: f64, what: &str) {
    let [s1, s2] = ellipse.singular_values;
    assert!(s1 >= s2 && s2 >= 0.0, "{what}: {s1} {s2}");
    let scale = s1.max(1.0);
    for i in 0..2 {
        assert_close!(
            j * ellipse.rate_directions[i],
            ellipse.axes[i] * ellipse.singular_values[i],
            tol * scale,
            "{what}: J v{i}"
        );
        assert_close!(ellipse.axes[i].length(), 1.0, 1e-14, "{what}: |u{i}|");
        assert_close!(
            ellipse.rate_directions[i].length(),
            1.0,
            1e-14,
            "{what}: |v{i}|"
        );
    }
    assert_close!(
        ellipse.axes[0].dot(ellipse.axes[1]),
        0.0,
        1e-14,
        "{what}: u"
    );
    assert_close!(
        ellipse.rate_directions[0].dot(ellipse.rate_directions[1]),
        0.0,
        1e-14,
        "{what}: v"
    );
    let frobenius = j.x_axis.length_squared() + j.y_axis.length_squared();
    assert_close!(s1 * s1 + s2 * s2, frobenius, tol * scale * scale, "{what}");
    assert_close!(
        s1 * s2,
        j.determinant().abs(),
        tol * scale * scale,
        "{what}"
    );
}

#[test]
fn the_decomposition_holds_at_every_sampled_configuration() {
    for arm in arms() {
        for q in angle_samples() {
            let j = jacobian(&arm, q);
            let ellipse = velocity_ellipse(&arm, q);
            check_decomposition(j, &ellipse, 1e-13, &format!("{arm:?} {q:?}"));
        }
    }
}

#[test]
fn any_matrix_decomposes_including_reflections_and_zero() {
    let matrices = [
        DMat2::ZERO,
        DMat2::IDENTITY,
        DMat2::from_cols(DVec2::new(1.0, 0.0), DVec2::new(0.0, -1.0)),
        DMat2::from_cols(DVec2::new(0.0, 3.0), DVec2::new(2.0, 0.0)),
        DMat2::from_cols(DVec2::new(1.0, 2.0), DVec2::new(2.0, 4.0)),
        DMat2::from_cols(DVec2::new(-1e-9, 5.0), DVec2::new(7.0, 1e-300)),
        DMat2::from_cols(DVec2::new(3.0, -1.0), DVec2::new(0.5, 0.25)),
    ];
    for m in matrices {
        let ellipse = ellipse_of_matrix(m);
        check_decomposition(m, &ellipse, 1e-14, &format!("{m:?}"));
        assert!(
            ellipse.singular_values.iter().all(|s| s.is_finite()),
            "{m:?}"
        );
    }
    assert_eq!(ellipse_of_matrix(DMat2::ZERO).singular_values, [0.0, 0.0]);
}

#[test]
fn semi_axes_are_the_longest_and_shortest_images_of_unit_rates() {
    // Brute force: J applied to 3600 unit rate directions.
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(7) {
            let j = jacobian(&arm, q);
            let lengths: Vec<f64> = (0..3600)
                .map(|k| (j * DVec2::from_angle(TAU * f64::from(k) / 3600.0)).length())
                .collect();
            let longest = lengths.iter().copied().fold(0.0, f64::max);
            let shortest = lengths.iter().copied().fold(f64::INFINITY, f64::min);
            let [s1, s2] = singular_values(&arm, q);
            // ‖Jv‖² = σ₂² + (σ₁² − σ₂²)·sin²δ at an angle δ from v₂ (and likewise
            // about v₁), so sampling every 0.1° misses each squared extreme by at
            // most σ₁²·sin²(0.05°).
            let slack = s1 * s1 * (0.05f64.to_radians().sin().powi(2)) + 1e-12;
            assert!(
                s1 >= longest - 1e-12 && s1 * s1 <= longest * longest + slack,
                "{q:?}: {s1} vs {longest}"
            );
            assert!(
                s2 <= shortest + 1e-12 && s2 * s2 >= shortest * shortest - slack,
                "{q:?}: {s2} vs {shortest}"
            );
        }
    }
}

#[test]
fn every_point_of_the_ellipse_is_j_times_a_unit_rate() {
    let arm = Arm::new(1.7, 0.9).unwrap();
    let q = Angles::new(0.4, 2.1).unwrap();
    let j = jacobian(&arm, q);
    let ellipse = velocity_ellipse(&arm, q);
    for k in 0..24 {
        let angle = TAU * f64::from(k) / 24.0;
        let rates =
            ellipse.rate_directions[0] * angle.cos() + ellipse.rate_directions[1] * angle.sin();
        assert_close!(rates.length(), 1.0, 1e-14);
        assert_close!(ellipse.point_at(angle), j * rates, 1e-14, "angle {angle}");
    }
}

// Rank 1: exact zeros, agreeing with the rank.

#[test]
fn rank_one_configurations_report_exactly_zero() {
    for arm in arms() {
        for shoulder in [0.0, 0.3, -1.1, PI, 7.0, 37f64.to_radians()] {
            for elbow in [0.0, -0.0, PI, -PI, 2.0 * PI] {
                let q = Angles::new(shoulder, elbow).unwrap();
                assert!(q.is_singular());
                let ellipse = velocity_ellipse(&arm, q);
                assert_eq!(ellipse.singular_values[1], 0.0, "{arm:?} {q:?}");
                assert!(ellipse.is_degenerate());
                assert_eq!(shown([0.0, ellipse.singular_values[1]]), "0.000, 0.000");
                let Singularity::RankOne {
                    null_rates,
                    reachable,
                    lost,
                } = singularity(&arm, q)
                else {
                    panic!("{q:?} is singular");
                };
                assert_eq!(ellipse.rate_directions[1], null_rates);
                assert_eq!(ellipse.axes, [reachable, lost]);
                assert_close!(
                    jacobian(&arm, q) * null_rates,
                    DVec2::ZERO,
                    1e-15 * arm.reach()
                );
            }
        }
    }
}

#[test]
fn near_singular_configurations_have_a_small_but_nonzero_minor_axis() {
    // σ₂ = |det|/σ₁ shrinks like sin q₂, and the closed form keeps its digits.
    for elbow in [1e-3, 1e-6, 1e-9, PI - 1e-7] {
        let q = Angles::new(0.2, elbow).unwrap();
        let [s1, s2] = singular_values(&Arm::UNIT, q);
        assert!(s2 > 0.0, "{elbow}");
        let expected = determinant(&Arm::UNIT, q).abs() / s1;
        assert!(
            (s2 - expected).abs() <= 1e-6 * expected,
            "{elbow}: {s2} vs {expected}"
        );
    }
}

#[test]
fn the_ellipse_is_a_segment_along_the_columns_at_rank_one() {
    let ellipse = velocity_ellipse(&Arm::UNIT, straight());
    let j = jacobian(&Arm::UNIT, straight());
    let [major, minor] = ellipse.semi_axes();
    assert_eq!(minor, DVec2::ZERO);
    // Both columns lie along the major axis.
    assert_close!(cross(major, j.x_axis), 0.0, 1e-15);
    assert_close!(cross(major, j.y_axis), 0.0, 1e-15);
}
