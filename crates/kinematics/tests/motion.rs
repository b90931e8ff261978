//! Tests of the exact motion during a step: the path starts at the tip and
//! ends on the exact step, leaves along J q̇ (a finite-difference check), and
//! has the shapes the lesson describes: an arc for the worked example and an
//! inward slide along the axis for the straight-arm null motion.

mod support;

use kinematics::{
    Arm, DVec2, InputError, JointRates, MAX_PATH_POINTS, elbow_position, finite_step, pose_at,
    tip_at, tip_path, tip_path_into, tip_position, tip_velocity,
};
use support::{
    angle_samples, arms, assert_close, default_angles, default_rates, rate_samples, straight,
};

#[test]
fn the_path_runs_from_the_tip_to_the_exact_step() {
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(11) {
            for rates in rate_samples() {
                let path = tip_path(&arm, q, rates, 0.2, 9).unwrap();
                let step = finite_step(&arm, q, rates, 0.2).unwrap();
                assert_eq!(path.len(), 9);
                assert_eq!(path[0], tip_position(&arm, q));
                assert_eq!(path[8], step.exact, "{q:?} {rates:?}");
                // The scrubbed pose at the end is the same point, bit for bit.
                assert_eq!(pose_at(&arm, q, rates, 0.2).unwrap().tip, step.exact);
                for time in [0.0, 0.05, 0.2] {
                    assert_eq!(
                        tip_at(&arm, q, rates, time),
                        pose_at(&arm, q, rates, time).map(|pose| pose.tip)
                    );
                }
            }
        }
    }
}

#[test]
fn the_path_leaves_along_the_tip_velocity() {
    // Forward difference of the path against ṗ = J q̇: error O(h).
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(13) {
            for rates in rate_samples() {
                let h = 1e-6;
                let path = tip_path(&arm, q, rates, h, 2).unwrap();
                let slope = (path[1] - path[0]) / h;
                let velocity = tip_velocity(&arm, q, rates);
                let scale = arm.reach() * rates.to_vec().length().max(1.0).powi(2);
                assert_close!(slope, velocity, 1e-5 * scale, "{arm:?} {q:?} {rates:?}");
            }
        }
    }
}

#[test]
fn the_worked_example_traces_an_arc_of_the_elbow_circle_shifted_up() {
    // Link 2 stays vertical, so the tip is the elbow plus (0, 1): a unit circle
    // about (0, 1), bending left of the straight prediction.
    let path = tip_path(&Arm::UNIT, default_angles(), default_rates(), 0.2, 21).unwrap();
    let step = finite_step(&Arm::UNIT, default_angles(), default_rates(), 0.2).unwrap();
    for point in &path {
        assert_close!(point.distance(DVec2::new(0.0, 1.0)), 1.0, 1e-15);
        assert!(point.x <= 1.0 + 1e-15, "{point:?}");
    }
    // The straight prediction runs up the tangent x = 1; the arc falls inside it.
    assert_close!(step.linear, DVec2::new(1.0, 1.1), 1e-15);
    assert!(path[10].x < 1.0);
}

#[test]
fn the_null_motion_slides_the_tip_inward_along_the_axis() {
    let rates = JointRates::new(0.5, -1.0).unwrap();
    let path = tip_path(&Arm::UNIT, straight(), rates, 0.2, 11).unwrap();
    for pair in path.windows(2) {
        assert!(pair[1].x < pair[0].x, "{pair:?}");
    }
    for (index, point) in path.iter().enumerate() {
        let t = 0.2 * index as f64 / 10.0;
        assert_close!(*point, DVec2::new(2.0 * (t / 2.0).cos(), 0.0), 1e-15);
    }
    assert_close!(path[10], DVec2::new(1.990008, 0.0), 5e-7);
}

#[test]
fn poses_keep_the_links_rigid() {
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(17) {
            for t in [0.0, 0.05, 0.13, 1.0] {
                let pose = pose_at(&arm, q, default_rates(), t).unwrap();
                assert_eq!(pose.elbow, elbow_position(&arm, pose.angles));
                assert_close!(pose.elbow.length(), arm.upper_len(), 1e-12);
                assert_close!(pose.tip.distance(pose.elbow), arm.fore_len(), 1e-12);
                assert_close!(
                    pose.angles.to_vec(),
                    q.to_vec() + default_rates().to_vec() * t,
                    0.0
                );
            }
        }
    }
}

#[test]
fn counts_and_durations_at_the_edges() {
    let (arm, q, rates) = (Arm::UNIT, default_angles(), default_rates());
    assert_eq!(tip_path(&arm, q, rates, 0.2, 0), Ok(Vec::new()));
    assert_eq!(
        tip_path(&arm, q, rates, 0.2, 1),
        Ok(vec![tip_position(&arm, q)])
    );
    assert_eq!(
        tip_path(&arm, q, rates, 0.2, usize::MAX).unwrap().len(),
        MAX_PATH_POINTS
    );
    let still = tip_path(&arm, q, rates, 0.0, 5).unwrap();
    assert!(still.iter().all(|point| *point == tip_position(&arm, q)));
    for bad in [-1.0, f64::NAN, f64::NEG_INFINITY] {
        let error = tip_path(&arm, q, rates, bad, 5).unwrap_err();
        assert_eq!(error.quantity(), kinematics::Quantity::Duration);
        assert!(pose_at(&arm, q, rates, bad).is_err());
        assert!(tip_at(&arm, q, rates, bad).is_err());
    }
    let fast = JointRates::new(f64::MAX, f64::MAX).unwrap();
    assert!(matches!(
        tip_path(&arm, q, fast, 10.0, 3),
        Err(InputError::NotFinite { .. })
    ));
}

#[test]
fn every_point_of_a_path_is_the_tip_at_its_time() {
    // Most points are turned on from the one before rather than worked out from their angles;
    // over paths short and long they stay within 1e-14 of the arm's reach of the tip at their
    // own time (4e-15 at worst over these samples). Every sixteenth point is worked out from its
    // angles, so it is that tip to the bit, and the last is the exact step to the bit.
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(7) {
            for rates in rate_samples() {
                for count in [2, 17, 40, 300] {
                    let duration = 0.7;
                    let path = tip_path(&arm, q, rates, duration, count).unwrap();
                    let last = (count - 1) as f64;
                    for (index, point) in path.iter().enumerate() {
                        let time = duration * (index as f64 / last);
                        let exact = tip_at(&arm, q, rates, time).unwrap();
                        assert_close!(
                            *point,
                            exact,
                            1e-14 * arm.reach(),
                            "{q:?} {rates:?} {index}/{count}"
                        );
                        if index % 16 == 0 {
                            let angles =
                                q.moved_by(rates.to_vec() * duration * (index as f64 / last));
                            assert_eq!(*point, tip_position(&arm, angles.unwrap()), "{index}");
                        }
                    }
                    let step = finite_step(&arm, q, rates, duration).unwrap();
                    assert_eq!(path[count - 1], step.exact);
                }
            }
        }
    }
}

#[test]
fn a_path_written_in_place_is_the_same_path() {
    let (arm, q, rates) = (Arm::UNIT, default_angles(), default_rates());
    let mut points = [DVec2::NAN; 17];
    tip_path_into(&arm, q, rates, 0.2, &mut points).unwrap();
    assert_eq!(points.to_vec(), tip_path(&arm, q, rates, 0.2, 17).unwrap());
    // Bad input is refused as by tip_path, and an empty path is no work.
    assert_eq!(
        tip_path_into(&arm, q, rates, -0.1, &mut points),
        Err(InputError::NegativeDuration { value: -0.1 })
    );
    let mut none: [DVec2; 0] = [];
    assert_eq!(tip_path_into(&arm, q, rates, 0.2, &mut none), Ok(()));
}
