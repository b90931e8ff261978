//! Tests that no public function panics, whatever `f64` it is given: every
//! function is called with NaN, ±∞, ±0, the largest and smallest normal and
//! subnormal values wherever the types let them be built.

mod support;

use std::f64::consts::FRAC_PI_2;
use std::hint::black_box;
use std::panic::{AssertUnwindSafe, catch_unwind};

use kinematics::compose::{
    ArmMap, DifferentiableMap, Matrix, SquaredDistance, compose,
    exercise::{SquarePlusProduct, SquarePlusTwice, WeightedSum},
};
use kinematics::format::{describe_value, fixed, pair, pair_text, write_fixed_bytes};
use kinematics::{
    Angles, Arm, DVec2, JointRates, contributions, determinant, elbow_position, finite_step,
    jacobian, loss_gradient, rank, singularity, tip_position, tip_speed, tip_velocity,
};
use support::{EXTREMES, Lcg, finite_extremes};

/// Runs `f`, failing the test with `what` if it panics.
fn no_panic(what: impl FnOnce() -> String, f: impl FnOnce()) {
    if catch_unwind(AssertUnwindSafe(f)).is_err() {
        panic!("panicked on {}", what());
    }
}

/// True for strings like "-0", "-0.000": a sign in front of a zero.
fn is_negative_zero(text: &str) -> bool {
    text.strip_prefix('-')
        .is_some_and(|rest| rest.chars().all(|c| c == '0' || c == '.'))
}

/// Values for angles and rates: the extremes plus a few ordinary ones.
fn finite_values() -> Vec<f64> {
    finite_extremes().chain([1.0, FRAC_PI_2, -3.0]).collect()
}

/// Every arm the extremes can build.
fn extreme_arms() -> Vec<Arm> {
    let mut arms = Vec::new();
    for a in EXTREMES.into_iter().chain([1.0, 0.3]) {
        for b in EXTREMES.into_iter().chain([1.0, 2.5]) {
            if let Ok(arm) = Arm::new(a, b) {
                arms.push(arm);
            }
        }
    }
    assert!(arms.len() > 40, "only {} arms", arms.len());
    arms
}

/// Calls every arm-level function once.
fn exercise_everything(arm: Arm, q: Angles, rates: JointRates, duration: f64, target: DVec2) {
    black_box((arm.upper_len(), arm.fore_len(), arm.reach()));
    black_box((q.shoulder(), q.elbow(), q.to_vec(), q.is_singular()));
    black_box((rates.shoulder(), rates.elbow(), rates.to_vec()));
    let tip = black_box(tip_position(&arm, q));
    black_box(elbow_position(&arm, q));
    let j = black_box(jacobian(&arm, q));
    black_box(j.determinant());
    let c = black_box(contributions(&arm, q, rates));
    black_box(c.total());
    black_box(tip_velocity(&arm, q, rates));
    black_box(tip_speed(&arm, q, rates));
    black_box((determinant(&arm, q), rank(q)));
    let s = black_box(singularity(&arm, q));
    black_box((s.rank(), s.determinant()));
    match finite_step(&arm, q, rates, duration) {
        Ok(step) => {
            black_box(pair(step.exact, 6));
            black_box(fixed(step.error, 6));
        }
        Err(error) => {
            black_box((error.to_string(), error.quantity().label()));
        }
    }
    match loss_gradient(&arm, q, rates, target) {
        Ok(g) => {
            black_box(fixed(g.loss_rate_from_joints, 3));
        }
        Err(error) => {
            black_box(error.to_string());
        }
    }
    black_box(pair(tip, 3));
    if let Err(error) = q.moved_by(target) {
        black_box(error.to_string());
    }
}

#[test]
fn constructors_never_panic() {
    for a in EXTREMES {
        for b in EXTREMES {
            no_panic(
                || format!("constructors({a:e}, {b:e})"),
                || {
                    for result in [Angles::new(a, b), Angles::from_degrees(a, b)] {
                        match result {
                            Ok(q) => {
                                black_box(q.moved_by(DVec2::new(a, b)).map_err(|e| e.to_string()))
                                    .ok();
                            }
                            Err(e) => {
                                black_box(e.to_string());
                            }
                        }
                    }
                    for result in [
                        JointRates::new(a, b),
                        JointRates::from_vec(DVec2::new(a, b)),
                    ] {
                        black_box(result.map_err(|e| e.to_string())).ok();
                    }
                    black_box(Arm::new(a, b).map_err(|e| e.to_string())).ok();
                },
            );
        }
    }
}

#[test]
fn arm_functions_never_panic_over_every_arm_and_angle() {
    let values = finite_values();
    let rates = JointRates::new(0.5, -0.5).unwrap();
    for arm in extreme_arms() {
        for &q1 in &values {
            for &q2 in &values {
                for q in [
                    Angles::new(q1, q2).unwrap(),
                    Angles::from_degrees(q1, q2).unwrap(),
                ] {
                    no_panic(
                        || format!("{arm:?} {q:?}"),
                        || exercise_everything(arm, q, rates, 0.2, DVec2::new(1.0, 2.0)),
                    );
                }
            }
        }
    }
}

#[test]
fn step_and_gradient_never_panic_over_every_rate_duration_and_target() {
    let values = finite_values();
    let angles = [
        Angles::new(0.0, FRAC_PI_2).unwrap(),
        Angles::new(0.0, 0.0).unwrap(),
    ];
    for q in angles {
        for &r1 in &values {
            for &r2 in &values {
                let rates = JointRates::new(r1, r2).unwrap();
                for duration in EXTREMES {
                    for t in EXTREMES {
                        let target = DVec2::new(t, -t);
                        no_panic(
                            || format!("{q:?} {rates:?} Δt={duration:e} target={target}"),
                            || exercise_everything(Arm::UNIT, q, rates, duration, target),
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn random_mixtures_of_extremes_never_panic() {
    let values = finite_values();
    let arms = extreme_arms();
    let mut rng = Lcg::new(0x5EED_000E);
    for _ in 0..20_000 {
        let arm = rng.pick(&arms);
        let q = Angles::new(rng.pick(&values), rng.pick(&values)).unwrap();
        let rates = JointRates::new(rng.pick(&values), rng.pick(&values)).unwrap();
        let duration = rng.pick(&EXTREMES);
        let target = DVec2::new(rng.pick(&EXTREMES), rng.pick(&EXTREMES));
        no_panic(
            || format!("{arm:?} {q:?} {rates:?} Δt={duration:e} target={target}"),
            || exercise_everything(arm, q, rates, duration, target),
        );
    }
}

#[test]
fn maps_and_matrices_never_panic() {
    let arms = extreme_arms();
    for a in EXTREMES {
        for b in EXTREMES {
            let x = [a, b];
            no_panic(
                || format!("maps at {x:?}"),
                || {
                    for &arm in arms.iter().step_by(7) {
                        let map = ArmMap(arm);
                        black_box((map.value(x), map.jacobian(x)));
                        let loss = compose(
                            SquaredDistance {
                                target: DVec2::new(b, a),
                            },
                            map,
                        );
                        black_box((loss.value(x), loss.jacobian(x)));
                    }
                    let target = DVec2::new(a, b);
                    let loss = SquaredDistance { target };
                    black_box((loss.value(x), loss.jacobian(x)));
                    black_box((SquarePlusProduct.value(x), SquarePlusProduct.jacobian(x)));
                    black_box((WeightedSum.value(x), WeightedSum.jacobian(x)));
                    black_box((SquarePlusTwice.value(x), SquarePlusTwice.jacobian(x)));
                    let g_after_f = compose(WeightedSum, SquarePlusProduct);
                    black_box((g_after_f.value(x), g_after_f.jacobian(x)));
                    let m = Matrix::from_rows([[a, b], [b, a]]);
                    black_box((m.transpose(), m.apply(x), m * m));
                },
            );
        }
    }
}

#[test]
fn formatting_never_panics_and_never_prints_negative_zero() {
    let mut values: Vec<f64> = EXTREMES.to_vec();
    values.extend([
        0.5,
        -0.5,
        1e15,
        -1e15,
        999_999_999_999_999.9,
        -4.9e-7,
        1.8446744073709552e10,
    ]);
    for value in values {
        for decimals in 0..=u8::MAX {
            no_panic(
                || format!("fixed({value:e}, {decimals})"),
                || {
                    let text = fixed(value, decimals);
                    assert!(!is_negative_zero(&text), "{value:e} at {decimals}: {text}");
                    let mut out = Vec::new();
                    write_fixed_bytes(&mut out, value, decimals);
                    assert_eq!(out, text.as_bytes());
                    let p = pair(DVec2::new(value, -value), decimals);
                    assert_eq!(
                        pair_text(DVec2::new(value, -value), decimals).to_string(),
                        p
                    );
                    let inner = p.trim_start_matches('(').trim_end_matches(')');
                    for part in inner.split(", ") {
                        assert!(!is_negative_zero(part), "{p}");
                    }
                },
            );
        }
        no_panic(
            || format!("describe_value({value:e})"),
            || {
                let text = describe_value(value);
                assert!(!text.is_empty() && text != "-0", "{value:e}: {text}");
            },
        );
    }
}
