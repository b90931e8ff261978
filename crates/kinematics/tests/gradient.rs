//! Tests of the squared-distance loss gradient: the figures of lesson-facts §7,
//! the composed-map route, the joint gradient against finite differences, the
//! loss rate both ways, and refusal of unusable targets.

mod support;

use std::f64::consts::FRAC_PI_2;

use kinematics::compose::{ArmMap, DifferentiableMap, SquaredDistance, compose};
use kinematics::{
    Angles, Arm, DVec2, InputError, JointRates, Quantity, jacobian, loss_gradient, tip_position,
    tip_velocity,
};
use support::{
    Lcg, angle_samples, arms, assert_close, default_angles, default_rates,
    finite_difference_gradient, rate_samples,
};

const DEFAULT_TARGET: DVec2 = DVec2::new(1.0, 2.0);

fn loss_at(arm: &Arm, q: Angles, target: DVec2) -> f64 {
    0.5 * (tip_position(arm, q) - target).length_squared()
}

#[test]
fn default_target_gradients_and_loss_rate() {
    let g = loss_gradient(
        &Arm::UNIT,
        default_angles(),
        default_rates(),
        DEFAULT_TARGET,
    )
    .unwrap();
    assert_close!(g.loss, 0.5, 1e-15);
    assert_close!(g.position_gradient, DVec2::new(0.0, -1.0), 1e-15);
    assert_close!(g.joint_gradient, DVec2::new(-1.0, 0.0), 1e-15);
    assert_close!(g.loss_rate_from_position, -0.5, 1e-15);
    assert_close!(g.loss_rate_from_joints, -0.5, 1e-15);
    // (0, −1)·(0, 0.5) and (−1, 0)·(0.5, −0.5), spelled out.
    let velocity = tip_velocity(&Arm::UNIT, default_angles(), default_rates());
    assert_close!(g.position_gradient.dot(velocity), -0.5, 1e-15);
    assert_close!(g.joint_gradient.dot(default_rates().to_vec()), -0.5, 1e-15);
}

#[test]
fn composed_map_route_gives_the_same_gradient() {
    let loss_of_angles = compose(
        SquaredDistance {
            target: DEFAULT_TARGET,
        },
        ArmMap(Arm::UNIT),
    );
    let x = [0.0, FRAC_PI_2];
    let row = loss_of_angles.jacobian(x);
    assert_close!(row.rows, [[-1.0, 0.0]], 1e-15);
    assert_close!(loss_of_angles.value(x), [0.5], 1e-15);
    let g = loss_gradient(
        &Arm::UNIT,
        default_angles(),
        default_rates(),
        DEFAULT_TARGET,
    )
    .unwrap();
    assert_close!(DVec2::from_array(row.rows[0]), g.joint_gradient, 1e-15);
    // The transpose of the 1 × 2 row is the gradient column.
    assert_close!(row.transpose().rows, [[-1.0], [0.0]], 1e-15);
}

fn targets() -> Vec<DVec2> {
    let mut rng = Lcg::new(0x5EED_0006);
    let mut targets = vec![DEFAULT_TARGET, DVec2::ZERO, DVec2::new(-3.0, 0.5)];
    for _ in 0..5 {
        targets.push(DVec2::new(rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0)));
    }
    targets
}

#[test]
fn composed_route_agrees_with_loss_gradient_everywhere() {
    for arm in arms() {
        for target in targets() {
            let loss_of_angles = compose(SquaredDistance { target }, ArmMap(arm));
            for q in angle_samples().into_iter().step_by(7) {
                let g = loss_gradient(&arm, q, JointRates::default(), target).unwrap();
                let x = q.to_vec().to_array();
                assert_close!(loss_of_angles.value(x)[0], g.loss, 1e-12, "{arm:?} {q:?}");
                let row = loss_of_angles.jacobian(x).rows[0];
                assert_close!(
                    DVec2::from_array(row),
                    g.joint_gradient,
                    1e-12,
                    "{arm:?} {q:?}"
                );
            }
        }
    }
}

#[test]
fn joint_gradient_matches_finite_differences_of_the_loss() {
    let h = 1e-6;
    for arm in arms() {
        for target in targets() {
            for q in angle_samples().into_iter().step_by(5) {
                let g = loss_gradient(&arm, q, JointRates::default(), target).unwrap();
                let numeric = finite_difference_gradient(|q| loss_at(&arm, q, target), q, h);
                assert_close!(g.joint_gradient, numeric, 1e-6, "{arm:?} {q:?} {target}");
                assert_close!(g.loss, loss_at(&arm, q, target), 1e-12);
            }
        }
    }
}

#[test]
fn gradients_are_related_by_the_jacobian_transpose() {
    for arm in arms() {
        for target in targets() {
            for q in angle_samples().into_iter().step_by(9) {
                let g = loss_gradient(&arm, q, JointRates::default(), target).unwrap();
                assert_close!(g.position_gradient, tip_position(&arm, q) - target, 1e-15);
                let expected = jacobian(&arm, q).transpose() * g.position_gradient;
                assert_close!(g.joint_gradient, expected, 1e-12, "{arm:?} {q:?}");
            }
        }
    }
}

#[test]
fn loss_rates_agree_both_ways_and_with_the_motion() {
    let h = 1e-6;
    for arm in arms() {
        for target in targets() {
            for q in angle_samples().into_iter().step_by(13) {
                for rates in rate_samples() {
                    let g = loss_gradient(&arm, q, rates, target).unwrap();
                    let scale = 1.0 + g.position_gradient.length() * rates.to_vec().length();
                    assert_close!(
                        g.loss_rate_from_position,
                        g.loss_rate_from_joints,
                        1e-12 * scale,
                        "{arm:?} {q:?} {rates:?} {target}"
                    );
                    // dℓ/dt along q(t) = q + q̇ t, by a central difference.
                    let ahead = loss_at(&arm, q.moved_by(rates.to_vec() * h).unwrap(), target);
                    let behind = loss_at(&arm, q.moved_by(-rates.to_vec() * h).unwrap(), target);
                    assert_close!(
                        g.loss_rate_from_joints,
                        (ahead - behind) / (2.0 * h),
                        1e-6 * scale,
                        "{arm:?} {q:?} {rates:?} {target}"
                    );
                }
            }
        }
    }
}

#[test]
fn gradient_vanishes_at_the_target() {
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(17) {
            let target = tip_position(&arm, q);
            let g = loss_gradient(&arm, q, default_rates(), target).unwrap();
            assert_eq!(g.loss, 0.0);
            assert_eq!(g.position_gradient, DVec2::ZERO);
            assert_close!(g.joint_gradient, DVec2::ZERO, 0.0);
            assert_close!(g.loss_rate_from_joints, 0.0, 0.0);
        }
    }
}

#[test]
fn targets_must_be_finite() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for target in [
            DVec2::new(bad, 0.0),
            DVec2::new(0.0, bad),
            DVec2::new(bad, bad),
        ] {
            let error =
                loss_gradient(&Arm::UNIT, default_angles(), default_rates(), target).unwrap_err();
            assert!(
                matches!(error, InputError::NotFinite { quantity: Quantity::Coordinate, value }
                    if value.to_bits() == bad.to_bits() || (value.is_nan() && bad.is_nan())),
                "{target}: {error:?}"
            );
            assert_eq!(error.quantity(), Quantity::Coordinate);
            let message = error.to_string();
            assert!(message.contains("coordinate"), "{message}");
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
}
