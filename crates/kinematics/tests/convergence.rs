//! Tests of the step-error curve and its measured slope: the lesson's §5
//! figures, second order for small steps (also from a finite-difference
//! acceleration), the null motion of §6, and no NaN where nothing moves.

mod support;

use kinematics::format::fixed;
use kinematics::{
    Angles, Arm, DVec2, InputError, JointRates, LocalSlope, error_floor, finite_step, local_slope,
    step_errors, tip_position,
};
use support::{
    Lcg, angle_samples, arms, assert_close, default_angles, default_rates, folded, rate_samples,
    straight,
};

fn null_rates() -> JointRates {
    JointRates::new(0.5, -1.0).unwrap()
}

fn slope(arm: &Arm, q: Angles, rates: JointRates, duration: f64) -> f64 {
    match local_slope(arm, q, rates, duration).unwrap() {
        LocalSlope::Measured(slope) => slope,
        other => panic!("{q:?} {rates:?} {duration}: expected a slope, got {other:?}"),
    }
}

#[test]
fn the_curve_passes_through_the_lessons_step_errors() {
    let samples = step_errors(
        &Arm::UNIT,
        default_angles(),
        default_rates(),
        &[0.2, 0.1, 0.0],
    )
    .unwrap();
    let shown: Vec<(String, String)> = samples
        .iter()
        .map(|sample| (fixed(sample.duration, 1), fixed(sample.error, 6)))
        .collect();
    assert_eq!(
        shown,
        [
            ("0.2", "0.004999"),
            ("0.1", "0.001250"),
            ("0.0", "0.000000")
        ]
        .map(|(a, b)| (a.to_owned(), b.to_owned()))
    );
    assert_eq!(samples[2].error, 0.0);
}

#[test]
fn halving_the_step_quarters_the_error_at_the_default_state() {
    let durations: Vec<f64> = (0..10).map(|k| 0.2 / f64::from(1 << k)).collect();
    let samples = step_errors(&Arm::UNIT, default_angles(), default_rates(), &durations).unwrap();
    for pair in samples.windows(2) {
        let ratio = pair[0].error / pair[1].error;
        assert!((ratio - 4.0).abs() < 0.01, "{pair:?}: ratio {ratio}");
    }
    // §5: for this state e ≈ Δt²/8.
    for sample in &samples {
        let estimate = sample.duration * sample.duration / 8.0;
        assert!(
            (sample.error - estimate).abs() <= 0.01 * estimate,
            "{sample:?}"
        );
    }
}

#[test]
fn the_default_slope_reads_two() {
    for duration in [0.001, 0.01, 0.1, 0.2] {
        let measured = slope(&Arm::UNIT, default_angles(), default_rates(), duration);
        assert_eq!(fixed(measured, 2), "2.00", "Δt = {duration}: {measured}");
    }
    // Far from the instant the regime ends: at 1 s the angles change by 0.5 rad
    // and the slope has drifted below 2.
    let long = slope(&Arm::UNIT, default_angles(), default_rates(), 1.0);
    assert!(long < 1.99 && long > 1.5, "{long}");
}

#[test]
fn the_null_motion_drifts_at_second_order_too() {
    // Zero velocity at the start, yet e = 2(1 − cos(Δt/2)) ≈ Δt²/4.
    for duration in [0.001, 0.01, 0.2] {
        let measured = slope(&Arm::UNIT, straight(), null_rates(), duration);
        assert!(
            (measured - 2.0).abs() < 0.005,
            "Δt = {duration}: {measured}"
        );
        let error = finite_step(&Arm::UNIT, straight(), null_rates(), duration)
            .unwrap()
            .error;
        assert_close!(error, 2.0 * (1.0 - (duration / 2.0).cos()), 1e-15);
    }
}

#[test]
fn small_steps_have_slope_two_wherever_the_tip_accelerates() {
    // The error is ½‖p̈‖Δt² + O(Δt³) with p̈ the tip's acceleration along the
    // constant-rate motion; estimate p̈ by central differences and compare.
    let mut rng = Lcg::new(0x5EED_0008);
    let samples = angle_samples();
    let rates = rate_samples();
    let mut checked = 0;
    for arm in arms() {
        for _ in 0..60 {
            let q = samples[(rng.next_u64() % samples.len() as u64) as usize];
            let q_dot = rates[(rng.next_u64() % rates.len() as u64) as usize];
            let h = 1e-4;
            let at = |t: f64| tip_position(&arm, q.moved_by(q_dot.to_vec() * t).unwrap());
            let acceleration = (at(h) - 2.0 * at(0.0) + at(-h)) / (h * h);
            // Skip states whose acceleration is too small to read above rounding.
            if acceleration.length() < 1e-2 * arm.reach() {
                continue;
            }
            let duration = 1e-3;
            let error = finite_step(&arm, q, q_dot, duration).unwrap().error;
            let predicted = 0.5 * acceleration.length() * duration * duration;
            assert!(
                (error - predicted).abs() <= 0.02 * predicted,
                "{arm:?} {q:?} {q_dot:?}: {error} vs {predicted}"
            );
            let measured = slope(&arm, q, q_dot, duration);
            assert!(
                (measured - 2.0).abs() < 0.05,
                "{arm:?} {q:?} {q_dot:?}: {measured}"
            );
            checked += 1;
        }
    }
    assert!(checked > 200, "only {checked} states checked");
}

#[test]
fn nothing_to_measure_is_said_so_never_nan() {
    let still = JointRates::new(0.0, 0.0).unwrap();
    assert_eq!(
        local_slope(&Arm::UNIT, default_angles(), still, 0.2),
        Ok(LocalSlope::NoMotion)
    );
    assert_eq!(
        local_slope(&Arm::UNIT, default_angles(), default_rates(), 0.0),
        Ok(LocalSlope::NoStep)
    );
    // The folded arm spun by its shoulder: the tip stays on the shoulder and
    // the linear model is exact at every Δt.
    let spin = JointRates::new(0.5, 0.0).unwrap();
    assert_eq!(
        local_slope(&Arm::UNIT, folded(), spin, 0.2),
        Ok(LocalSlope::BelowFloor)
    );
    let errors = step_errors(&Arm::UNIT, folded(), spin, &[0.001, 0.1, 1.0]).unwrap();
    assert!(
        errors
            .iter()
            .all(|sample| sample.error < error_floor(&Arm::UNIT))
    );
    assert_eq!(LocalSlope::BelowFloor.value(), None);
    // A step so short its error is rounding.
    assert_eq!(
        local_slope(&Arm::UNIT, default_angles(), default_rates(), 1e-12),
        Ok(LocalSlope::BelowFloor)
    );
}

#[test]
fn slopes_are_finite_for_every_sampled_state() {
    for arm in arms() {
        for q in angle_samples().into_iter().step_by(5) {
            for rates in rate_samples() {
                for duration in [0.0, 1e-3, 0.2, 1.0] {
                    let result = local_slope(&arm, q, rates, duration).unwrap();
                    if let LocalSlope::Measured(value) = result {
                        assert!(value.is_finite(), "{q:?} {rates:?} {duration}");
                    }
                }
            }
        }
    }
}

#[test]
fn unusable_durations_are_refused_by_name() {
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        let slope = local_slope(&Arm::UNIT, default_angles(), default_rates(), bad);
        let curve = step_errors(&Arm::UNIT, default_angles(), default_rates(), &[0.1, bad]);
        for error in [slope.unwrap_err(), curve.unwrap_err()] {
            assert!(matches!(
                error,
                InputError::NegativeDuration { .. } | InputError::NotFinite { .. }
            ));
            assert!(error.to_string().contains("step duration Δt"), "{error}");
        }
    }
    // Overflowing on the way is refused, not NaN.
    let huge = local_slope(&Arm::UNIT, default_angles(), default_rates(), f64::MAX);
    assert!(huge.is_err());
    assert_eq!(
        step_errors(&Arm::UNIT, default_angles(), default_rates(), &[]),
        Ok(Vec::new())
    );
}

#[test]
fn the_floor_scales_with_the_arm() {
    assert_eq!(error_floor(&Arm::UNIT), 2e-12);
    let long = Arm::new(2.5, 2.5).unwrap();
    assert_close!(error_floor(&long), 5e-12, 1e-27);
    let _ = DVec2::ZERO;
}
