//! Tests of gradient descent in joint space: the lesson's first step from the
//! default target (1, 2), a falling loss for small steps, convergence to a
//! reachable target and to the nearest reach for an unreachable one, and
//! refusal of unusable step sizes.

mod support;

use kinematics::{
    Angles, Arm, DVec2, InputError, JointRates, Quantity, descend, loss_gradient, tip_position,
};
use support::{Lcg, angle_samples, arms, assert_close, default_angles};

const DEFAULT_TARGET: DVec2 = DVec2::new(1.0, 2.0);

#[test]
fn the_first_step_from_the_worked_example_turns_the_shoulder_alone() {
    let step = descend(&Arm::UNIT, default_angles(), DEFAULT_TARGET, 0.2).unwrap();
    // ∇_qℓ = (−1, 0) m²/rad, so −0.2 ∇_qℓ = (0.2, 0) rad.
    assert_eq!(step.angle_change, DVec2::new(0.2, 0.0));
    assert_eq!(step.loss_before, 0.5);
    assert_close!(
        step.angles.to_vec(),
        DVec2::new(0.2, std::f64::consts::FRAC_PI_2),
        1e-15
    );
    // The tip swings up and to the left, to (cos 0.2 − sin 0.2, sin 0.2 + cos 0.2).
    let tip = tip_position(&Arm::UNIT, step.angles);
    assert_close!(
        tip,
        DVec2::new(0.2_f64.cos() - 0.2_f64.sin(), 0.2_f64.sin() + 0.2_f64.cos()),
        1e-15
    );
    assert_close!(
        step.loss_after,
        0.5 * (tip - DEFAULT_TARGET).length_squared(),
        1e-15
    );
    assert!(step.loss_after < 0.37, "{}", step.loss_after);
}

#[test]
fn a_small_step_lowers_the_loss_wherever_the_gradient_is_not_zero() {
    let mut rng = Lcg::new(0x5EED_3001);
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(7) {
            let target = DVec2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
            let gradient = loss_gradient(&arm, q, JointRates::default(), target).unwrap();
            let size = gradient.joint_gradient.length();
            if size < 1e-6 {
                continue;
            }
            // A step small against the loss's curvature (about reach² per rad²).
            let step_size = 1e-3 / (arm.reach() * arm.reach());
            let step = descend(&arm, q, target, step_size).unwrap();
            assert!(step.loss_after < step.loss_before, "{arm:?} {q:?} {target}");
            // To first order the loss falls by η‖∇_qℓ‖².
            let predicted = step_size * size * size;
            let fall = step.loss_before - step.loss_after;
            assert!(
                (fall - predicted).abs() <= 0.05 * predicted + 1e-15,
                "{fall} vs {predicted}"
            );
        }
    }
}

#[test]
fn repeated_steps_reach_a_reachable_target() {
    let target = DVec2::new(0.5, 1.5);
    let mut q = default_angles();
    let mut loss = f64::INFINITY;
    for _ in 0..400 {
        let step = descend(&Arm::UNIT, q, target, 0.2).unwrap();
        assert!(step.loss_after <= step.loss_before + 1e-15);
        q = step.angles;
        loss = step.loss_after;
    }
    assert!(loss < 1e-12, "loss {loss}");
    assert_close!(tip_position(&Arm::UNIT, q), target, 1e-6);
}

#[test]
fn the_default_target_is_out_of_reach_and_descent_straightens_the_arm() {
    // (1, 2) is √5 ≈ 2.236 m from the shoulder, beyond the 2 m reach: the best
    // the arm can do is point straight at it, leaving ½(√5 − 2)² ≈ 0.0279 m².
    let mut q = default_angles();
    for _ in 0..2000 {
        q = descend(&Arm::UNIT, q, DEFAULT_TARGET, 0.2).unwrap().angles;
    }
    let tip = tip_position(&Arm::UNIT, q);
    assert_close!(tip, DEFAULT_TARGET * (2.0 / 5.0_f64.sqrt()), 1e-3);
    let floor = 0.5 * (5.0_f64.sqrt() - 2.0).powi(2);
    assert_close!(0.5 * (tip - DEFAULT_TARGET).length_squared(), floor, 1e-6);
}

#[test]
fn an_unreachable_target_pulls_the_arm_straight_towards_it() {
    let arm = Arm::new(1.2, 0.5).unwrap();
    let target = DVec2::new(0.0, 3.0);
    let mut q = Angles::from_degrees(-20.0, 60.0).unwrap();
    for _ in 0..400 {
        q = descend(&arm, q, target, 0.2).unwrap().angles;
    }
    assert_close!(tip_position(&arm, q), DVec2::new(0.0, 1.7), 1e-6);
    assert!(q.elbow().sin().abs() < 1e-6, "straight: q2 = {}", q.elbow());
}

#[test]
fn a_zero_step_changes_nothing_and_unusable_steps_are_refused() {
    let step = descend(&Arm::UNIT, default_angles(), DEFAULT_TARGET, 0.0).unwrap();
    assert_eq!(step.angles, default_angles());
    assert_eq!(step.loss_after, step.loss_before);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let error = descend(&Arm::UNIT, default_angles(), DEFAULT_TARGET, bad).unwrap_err();
        assert!(matches!(
            error,
            InputError::NotFinite {
                quantity: Quantity::StepSize,
                ..
            }
        ));
        let error = descend(&Arm::UNIT, default_angles(), DVec2::new(bad, 0.0), 0.1).unwrap_err();
        assert_eq!(error.quantity(), Quantity::Coordinate);
    }
    // A step so large the angles overflow is refused, not turned into NaN.
    let far = DVec2::new(-5.0, 1.0);
    let error = descend(&Arm::UNIT, default_angles(), far, f64::MAX).unwrap_err();
    assert_eq!(error.quantity(), Quantity::ShoulderAngle);
}
