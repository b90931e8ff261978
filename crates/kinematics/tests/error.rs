//! Tests of the input error: every constructor refuses bad values with the
//! right variant, and each message names the quantity and the value.

use kinematics::{
    Angles, Arm, DVec2, InputError, JointRates, Quantity, descend, finite_step, loss_gradient,
    rates_for_velocity,
};

const ALL_QUANTITIES: [(Quantity, &str); 11] = [
    (Quantity::ShoulderAngle, "shoulder angle q₁"),
    (Quantity::ElbowAngle, "elbow angle q₂"),
    (Quantity::ShoulderRate, "shoulder rate q̇₁"),
    (Quantity::ElbowRate, "elbow rate q̇₂"),
    (Quantity::Duration, "step duration Δt"),
    (Quantity::UpperLength, "link length L₁"),
    (Quantity::ForeLength, "link length L₂"),
    (Quantity::Coordinate, "coordinate"),
    (Quantity::TipVelocity, "requested tip velocity"),
    (Quantity::Damping, "damping λ"),
    (Quantity::StepSize, "step size η"),
];

/// Every way to provoke an error, with the quantity it must name.
fn provoke(quantity: Quantity, value: f64) -> Result<(), InputError> {
    let q = Angles::default();
    let rates = JointRates::default();
    match quantity {
        Quantity::ShoulderAngle => Angles::new(value, 0.0).map(drop),
        Quantity::ElbowAngle => Angles::from_degrees(0.0, value).map(drop),
        Quantity::ShoulderRate => JointRates::new(value, 0.0).map(drop),
        Quantity::ElbowRate => JointRates::from_vec(DVec2::new(0.0, value)).map(drop),
        Quantity::Duration => finite_step(&Arm::UNIT, q, rates, value).map(drop),
        Quantity::UpperLength => Arm::new(value, 1.0).map(drop),
        Quantity::ForeLength => Arm::new(1.0, value).map(drop),
        Quantity::Coordinate => {
            loss_gradient(&Arm::UNIT, q, rates, DVec2::new(value, 0.0)).map(drop)
        }
        Quantity::TipVelocity => {
            rates_for_velocity(&Arm::UNIT, q, DVec2::new(0.0, value), 0.1).map(drop)
        }
        Quantity::Damping => rates_for_velocity(&Arm::UNIT, q, DVec2::X, value).map(drop),
        Quantity::StepSize => descend(&Arm::UNIT, q, DVec2::ONE, value).map(drop),
    }
}

#[test]
fn labels_name_each_quantity_with_its_symbol() {
    for (quantity, label) in ALL_QUANTITIES {
        assert_eq!(quantity.label(), label);
    }
}

#[test]
fn non_finite_values_are_named_in_the_message() {
    for (quantity, label) in ALL_QUANTITIES {
        for (bad, shown) in [
            (f64::NAN, "NaN"),
            (f64::INFINITY, "∞"),
            (f64::NEG_INFINITY, "-∞"),
        ] {
            let error = provoke(quantity, bad).unwrap_err();
            assert!(
                matches!(error, InputError::NotFinite { quantity: q, value }
                    if q == quantity && (value.to_bits() == bad.to_bits() || value.is_nan() && bad.is_nan())),
                "{quantity:?} {bad}: {error:?}"
            );
            assert_eq!(error.quantity(), quantity);
            let message = error.to_string();
            assert!(message.contains(label), "{message}");
            assert!(message.contains(shown), "{message}");
            assert!(message.contains("finite"), "{message}");
        }
    }
}

#[test]
fn negative_durations_are_named_in_the_message() {
    for (bad, shown) in [
        (-1.0, "-1"),
        (-0.5, "-0.5"),
        (-0.01, "-0.01"),
        (-123.25, "-123.25"),
    ] {
        let error = provoke(Quantity::Duration, bad).unwrap_err();
        assert_eq!(error, InputError::NegativeDuration { value: bad });
        assert_eq!(error.quantity(), Quantity::Duration);
        let message = error.to_string();
        assert!(message.contains("step duration Δt"), "{message}");
        assert!(message.contains(&format!("not {shown} s")), "{message}");
    }
}

#[test]
fn non_positive_lengths_are_named_in_the_message() {
    for quantity in [Quantity::UpperLength, Quantity::ForeLength] {
        for (bad, shown) in [
            (0.0, "0"),
            (-0.0, "0"),
            (-1.0, "-1"),
            (-0.3, "-0.3"),
            (-2.5, "-2.5"),
        ] {
            let error = provoke(quantity, bad).unwrap_err();
            assert_eq!(
                error,
                InputError::NonPositiveLength {
                    quantity,
                    value: bad
                }
            );
            assert_eq!(error.quantity(), quantity);
            let message = error.to_string();
            assert!(message.contains(quantity.label()), "{message}");
            assert!(message.contains(&format!("not {shown} m")), "{message}");
        }
    }
}

#[test]
fn good_values_are_accepted_everywhere() {
    for (quantity, _) in ALL_QUANTITIES {
        for good in [0.5, 1.0, 2.5, 1e-9, 1e6] {
            assert_eq!(provoke(quantity, good), Ok(()), "{quantity:?} {good}");
        }
    }
    // Zero is a duration, an angle, a rate, a coordinate, a velocity, a damping
    // and a step size, but not a length.
    for quantity in [
        Quantity::ShoulderAngle,
        Quantity::ElbowAngle,
        Quantity::ShoulderRate,
        Quantity::ElbowRate,
        Quantity::Duration,
        Quantity::Coordinate,
        Quantity::TipVelocity,
        Quantity::Damping,
        Quantity::StepSize,
    ] {
        assert_eq!(provoke(quantity, 0.0), Ok(()), "{quantity:?}");
        assert_eq!(provoke(quantity, -0.0), Ok(()), "{quantity:?}");
    }
}

#[test]
fn errors_are_std_errors() {
    let error: Box<dyn std::error::Error> =
        Box::new(provoke(Quantity::Duration, -1.0).unwrap_err());
    assert_eq!(
        error.to_string(),
        "step duration Δt must be zero or more, not -1 s"
    );
    assert!(error.source().is_none());
}
