//! Tests of inverse kinematics: the lesson's pose, round trips f(ik(p)) = p
//! over the whole reachable ring of every arm and both elbow branches, the
//! branch kept, points out of reach held on the boundary at exactly singular
//! poses, the shoulder itself, and refusal of unusable points.

mod support;

use std::f64::consts::{FRAC_PI_2, PI};

use kinematics::{
    Angles, Arm, DVec2, ElbowBranch, InputError, Quantity, Reach, elbow_position, solve_ik,
    tip_position,
};
use support::{EXTREMES, Lcg, angle_samples, arms, assert_close, default_angles};

const BRANCHES: [ElbowBranch; 2] = [ElbowBranch::CounterClockwise, ElbowBranch::Clockwise];

/// Points strictly inside the reachable ring of `arm`, spread over every
/// direction and radius.
fn ring_points(arm: &Arm, rng: &mut Lcg, count: usize) -> Vec<DVec2> {
    let inner = (arm.upper_len() - arm.fore_len()).abs();
    let outer = arm.reach();
    (0..count)
        .map(|_| {
            let radius = inner + (outer - inner) * rng.uniform(0.001, 0.999);
            DVec2::from_angle(rng.uniform(-PI, PI)) * radius
        })
        .collect()
}

#[test]
fn the_worked_example_tip_gives_the_worked_example_angles() {
    let up = solve_ik(
        &Arm::UNIT,
        DVec2::new(1.0, 1.0),
        ElbowBranch::CounterClockwise,
    )
    .unwrap();
    assert_eq!(up.angles, default_angles());
    assert_eq!(up.reach, Reach::Reached);
    assert_eq!(up.tip, DVec2::new(1.0, 1.0));
    // The mirror pose: link 1 straight up, the forearm bent clockwise to the right.
    let down = solve_ik(&Arm::UNIT, DVec2::new(1.0, 1.0), ElbowBranch::Clockwise).unwrap();
    assert_close!(
        down.angles.to_vec(),
        DVec2::new(FRAC_PI_2, -FRAC_PI_2),
        1e-15
    );
    assert_close!(
        elbow_position(&Arm::UNIT, down.angles),
        DVec2::new(0.0, 1.0),
        1e-15
    );
    assert_close!(
        tip_position(&Arm::UNIT, down.angles),
        DVec2::new(1.0, 1.0),
        1e-15
    );
}

#[test]
fn every_reachable_point_round_trips_on_both_branches_of_every_arm() {
    let mut rng = Lcg::new(0x5EED_1001);
    for arm in arms() {
        for point in ring_points(&arm, &mut rng, 400) {
            for branch in BRANCHES {
                let ik = solve_ik(&arm, point, branch).unwrap();
                assert_eq!(ik.reach, Reach::Reached, "{arm:?} {point}");
                assert_eq!(ik.tip, point);
                let reached = tip_position(&arm, ik.angles);
                assert_close!(
                    reached,
                    point,
                    1e-12 * arm.reach(),
                    "{arm:?} {point} {branch:?}"
                );
                assert_eq!(ElbowBranch::of(ik.angles), Some(branch), "{arm:?} {point}");
                let (q1, q2) = (ik.angles.shoulder(), ik.angles.elbow());
                assert!(q1 > -PI && q1 <= PI, "q1 = {q1}");
                assert!((-PI..=PI).contains(&q2), "q2 = {q2}");
            }
        }
    }
}

#[test]
fn forward_then_inverse_recovers_the_pose_on_its_own_branch() {
    for arm in arms() {
        for q in angle_samples() {
            let Some(branch) = ElbowBranch::of(q) else {
                continue;
            };
            // Within a millionth of a radian of straight or folded, acos loses
            // half its digits; those poses are checked by the round trip above.
            if q.elbow().sin().abs() < 1e-3 {
                continue;
            }
            let ik = solve_ik(&arm, tip_position(&arm, q), branch).unwrap();
            // Same elbow and tip: the angles agree up to whole turns.
            let tolerance = 1e-11 * arm.reach();
            assert_close!(
                elbow_position(&arm, ik.angles),
                elbow_position(&arm, q),
                tolerance,
                "{arm:?} {q:?}"
            );
            assert_close!(
                tip_position(&arm, ik.angles),
                tip_position(&arm, q),
                tolerance,
                "{arm:?} {q:?}"
            );
        }
    }
}

#[test]
fn a_point_beyond_reach_is_held_on_the_outer_circle_with_the_arm_straight() {
    let mut rng = Lcg::new(0x5EED_1002);
    for arm in arms() {
        for _ in 0..100 {
            let direction = DVec2::from_angle(rng.uniform(-PI, PI));
            let point = direction * arm.reach() * rng.uniform(1.0001, 50.0);
            for branch in BRANCHES {
                let ik = solve_ik(&arm, point, branch).unwrap();
                assert_eq!(ik.reach, Reach::BeyondOuter);
                assert_eq!(ik.angles.elbow(), 0.0);
                assert!(ik.angles.is_singular(), "the straight arm has rank 1");
                assert_close!(ik.tip, direction * arm.reach(), 1e-12 * arm.reach());
                assert_close!(tip_position(&arm, ik.angles), ik.tip, 1e-12 * arm.reach());
            }
        }
    }
    // The lesson's arm, pulled towards (3, 4): held at (1.2, 1.6), 2 m out.
    let ik = solve_ik(
        &Arm::UNIT,
        DVec2::new(3.0, 4.0),
        ElbowBranch::CounterClockwise,
    )
    .unwrap();
    assert_close!(ik.tip, DVec2::new(1.2, 1.6), 1e-15);
}

#[test]
fn a_point_inside_the_inner_circle_is_held_on_it_with_the_arm_folded() {
    let mut rng = Lcg::new(0x5EED_1003);
    for arm in arms() {
        let inner = (arm.upper_len() - arm.fore_len()).abs();
        if inner == 0.0 {
            continue;
        }
        for _ in 0..100 {
            let direction = DVec2::from_angle(rng.uniform(-PI, PI));
            let point = direction * inner * rng.uniform(0.0, 0.999);
            for branch in BRANCHES {
                let ik = solve_ik(&arm, point, branch).unwrap();
                assert_eq!(ik.reach, Reach::InsideInner, "{arm:?} {point}");
                let folded = match branch {
                    ElbowBranch::CounterClockwise => PI,
                    ElbowBranch::Clockwise => -PI,
                };
                assert_eq!(ik.angles.elbow(), folded, "the branch's sign is kept");
                assert!(ik.angles.is_singular(), "the folded arm has rank 1");
                assert_close!(ik.tip, direction * inner, 1e-12);
                assert_close!(tip_position(&arm, ik.angles), ik.tip, 1e-12 * arm.reach());
            }
        }
    }
}

#[test]
fn the_shoulder_itself_is_reached_by_equal_links_and_not_by_unequal_ones() {
    for arm in arms() {
        let ik = solve_ik(&arm, DVec2::ZERO, ElbowBranch::CounterClockwise).unwrap();
        let inner = (arm.upper_len() - arm.fore_len()).abs();
        assert_eq!(ik.angles.elbow().abs(), PI, "{arm:?}: folded");
        assert!(ik.angles.shoulder().is_finite());
        if inner == 0.0 {
            assert_eq!(ik.reach, Reach::Reached);
            assert_close!(
                tip_position(&arm, ik.angles),
                DVec2::ZERO,
                1e-15 * arm.reach()
            );
        } else {
            // No direction to go along, so the tip is held at +x.
            assert_eq!(ik.reach, Reach::InsideInner);
            assert_close!(ik.tip, DVec2::new(inner, 0.0), 1e-15);
            assert_close!(tip_position(&arm, ik.angles), ik.tip, 1e-12 * arm.reach());
        }
    }
}

#[test]
fn a_drag_across_the_reach_keeps_its_branch_and_moves_smoothly() {
    // A straight drag from inside the ring, out past the outer circle and
    // back, on an unequal arm: the elbow never jumps to the mirror pose.
    let arm = Arm::new(1.2, 0.7).unwrap();
    for branch in BRANCHES {
        let mut previous: Option<Angles> = None;
        for index in 0..=400 {
            let t = f64::from(index) / 400.0;
            let point = DVec2::new(-0.3 + 3.0 * t, 0.8 - 0.5 * t);
            let ik = solve_ik(&arm, point, branch).unwrap();
            if let Some(branch_now) = ElbowBranch::of(ik.angles) {
                assert_eq!(branch_now, branch, "at {point}");
            }
            if let Some(before) = previous {
                let jump = elbow_position(&arm, ik.angles) - elbow_position(&arm, before);
                assert!(
                    jump.length() < 0.1,
                    "elbow jumped by {} at {point}",
                    jump.length()
                );
            }
            previous = Some(ik.angles);
        }
    }
}

#[test]
fn branch_of_a_pose() {
    assert_eq!(
        ElbowBranch::of(default_angles()),
        Some(ElbowBranch::CounterClockwise)
    );
    let of = |q2: f64| ElbowBranch::of(Angles::from_degrees(20.0, q2).unwrap());
    assert_eq!(of(-30.0), Some(ElbowBranch::Clockwise));
    assert_eq!(
        of(200.0),
        Some(ElbowBranch::Clockwise),
        "200° bends like −160°"
    );
    for singular in [0.0, 180.0, -180.0] {
        assert_eq!(of(singular), None, "{singular}°");
    }
    assert_eq!(
        ElbowBranch::Clockwise.flipped(),
        ElbowBranch::CounterClockwise
    );
    assert_eq!(ElbowBranch::default(), ElbowBranch::CounterClockwise);
}

#[test]
fn unusable_points_are_refused_and_extreme_ones_never_panic() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for point in [DVec2::new(bad, 0.0), DVec2::new(0.0, bad)] {
            let error = solve_ik(&Arm::UNIT, point, ElbowBranch::Clockwise).unwrap_err();
            assert!(matches!(
                error,
                InputError::NotFinite {
                    quantity: Quantity::Coordinate,
                    ..
                }
            ));
        }
    }
    for arm in arms() {
        for x in EXTREMES.into_iter().filter(|v| v.is_finite()) {
            for y in EXTREMES.into_iter().filter(|v| v.is_finite()) {
                for branch in BRANCHES {
                    let ik = solve_ik(&arm, DVec2::new(x, y), branch).unwrap();
                    assert!(ik.angles.to_vec().is_finite(), "{x} {y}");
                    assert!(ik.tip.is_finite(), "{x} {y}");
                    assert!(ik.tip.length() <= arm.reach() * (1.0 + 1e-12), "{x} {y}");
                }
            }
        }
    }
}
