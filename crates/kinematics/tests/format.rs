//! Tests of the fixed-decimal formatting: the lesson's readouts (§8 and the
//! default readouts of §10), rounding, no negative zero, agreement with the
//! standard library's digits, and words for values without meaningful digits.

mod support;

use kinematics::format::{
    MAX_DECIMALS, describe_value, fixed, fixed_text, pair, pair_text, write_fixed_bytes,
};
use kinematics::{
    Arm, DVec2, contributions, determinant, finite_step, jacobian, rank, tip_position, tip_speed,
    tip_velocity,
};
use support::{EXTREMES, Lcg, default_angles, default_rates};

/// True for strings like "-0", "-0.000": a sign in front of a zero.
fn is_negative_zero(text: &str) -> bool {
    text.strip_prefix('-')
        .is_some_and(|rest| rest.chars().all(|c| c == '0' || c == '.'))
}

#[test]
fn default_readouts_at_three_decimals() {
    let (arm, q, rates) = (Arm::UNIT, default_angles(), default_rates());
    let j = jacobian(&arm, q);
    let rows: Vec<String> = [j.row(0), j.row(1)].map(|row| pair(row, 3)).into();
    assert_eq!(rows, ["(-1.000, -1.000)", "(1.000, 0.000)"]);
    assert_eq!(pair(tip_position(&arm, q), 3), "(1.000, 1.000)");
    let c = contributions(&arm, q, rates);
    assert_eq!(pair(c.shoulder, 3), "(-0.500, 0.500)");
    assert_eq!(pair(c.elbow, 3), "(0.500, 0.000)");
    assert_eq!(pair(tip_velocity(&arm, q, rates), 3), "(0.000, 0.500)");
    assert_eq!(fixed(tip_speed(&arm, q, rates), 3), "0.500");
    assert_eq!(format!("{} of 2", rank(q)), "2 of 2");
    assert_eq!(fixed(determinant(&arm, q), 3), "1.000");
    let step = finite_step(&arm, q, rates, 0.2).unwrap();
    assert_eq!(fixed(0.2, 2), "0.20");
    assert_eq!(pair(step.angle_change, 3), "(0.100, -0.100)");
    assert_eq!(pair(step.linear, 3), "(1.000, 1.100)");
    assert_eq!(pair(step.exact, 3), "(0.995, 1.100)");
    assert_eq!(fixed(step.error, 6), "0.004999");
}

#[test]
fn lesson_figures_at_six_decimals() {
    assert_eq!(fixed(0.0049991670832, 6), "0.004999");
    assert_eq!(
        pair(DVec2::new(0.1_f64.cos(), 1.0 + 0.1_f64.sin()), 6),
        "(0.995004, 1.099833)"
    );
    assert_eq!(
        pair(DVec2::new(2.0 * 0.1_f64.cos(), 1e-17), 6),
        "(1.990008, 0.000000)"
    );
    assert_eq!(
        pair(DVec2::new(2.0 * 0.1_f64.cos(), -1e-17), 6),
        "(1.990008, 0.000000)"
    );
}

#[test]
fn rounds_half_away_from_zero() {
    for (value, decimals, expected) in [
        (0.5, 0, "1"),
        (-0.5, 0, "-1"),
        (1.5, 0, "2"),
        (2.5, 0, "3"),
        (-2.5, 0, "-3"),
        (0.125, 2, "0.13"),
        (-0.125, 2, "-0.13"),
        (0.4, 0, "0"),
        (0.9999999, 6, "1.000000"),
        (-0.9999999, 6, "-1.000000"),
        (9.99951, 3, "10.000"),
        // 9.9995 is stored as 9.99949999…, so it rounds down.
        (9.9995, 3, "9.999"),
        (5.000001e-7, 6, "0.000001"),
        (4.9e-7, 6, "0.000000"),
        (-4.9e-7, 6, "0.000000"),
    ] {
        assert_eq!(fixed(value, decimals), expected, "{value} at {decimals}");
    }
}

#[test]
fn values_below_half_a_unit_never_print_a_sign() {
    for decimals in 0..=MAX_DECIMALS + 3 {
        let half_unit = 0.5 * 10f64.powi(-i32::from(decimals.min(MAX_DECIMALS)));
        for value in [-0.0, -5e-324, -1e-300, -half_unit * 0.999, -half_unit * 0.5] {
            let text = fixed(value, decimals);
            assert!(!text.starts_with('-'), "{value} at {decimals}: {text}");
            assert!(
                text.chars().all(|c| c == '0' || c == '.'),
                "{value} at {decimals}: {text}"
            );
        }
    }
}

#[test]
fn never_prints_negative_zero_for_any_value() {
    let mut rng = Lcg::new(0x5EED_000B);
    let mut values: Vec<f64> = EXTREMES.to_vec();
    for _ in 0..5000 {
        // Mantissa in [-10, 10) scaled by 10^-12 … 10^16.
        values.push(rng.uniform(-10.0, 10.0) * 10f64.powi((rng.next_u64() % 29) as i32 - 12));
    }
    for value in values {
        for decimals in [0, 1, 2, 3, 6, 9, 10, 255] {
            let text = fixed(value, decimals);
            assert!(!is_negative_zero(&text), "{value} at {decimals}: {text}");
            assert!(!text.is_empty());
        }
    }
}

/// True when `value` lies exactly halfway between two `decimals`-digit numbers,
/// judged from its exact decimal expansion (at most 100 fraction digits here).
fn is_exact_tie(value: f64, decimals: u8) -> bool {
    let exact = format!("{value:.100}");
    let fraction = exact.split('.').nth(1).unwrap_or_default();
    let rest = &fraction[usize::from(decimals)..];
    rest.starts_with('5') && rest[1..].chars().all(|c| c == '0')
}

#[test]
fn digits_agree_with_the_standard_library() {
    // Away from exact ties (where the standard library rounds half to even)
    // the digits are the correctly rounded ones, up to 10¹⁵ and 9 decimals.
    let mut rng = Lcg::new(0x5EED_000C);
    for _ in 0..20_000 {
        let exponent = (rng.next_u64() % 25) as i32 - 10;
        let value = rng.uniform(-10.0, 10.0) * 10f64.powi(exponent);
        if value.abs() >= 1e15 {
            continue;
        }
        let decimals = (rng.next_u64() % u64::from(MAX_DECIMALS + 1)) as u8;
        if is_exact_tie(value, decimals) {
            continue;
        }
        let mut expected = format!("{value:.*}", usize::from(decimals));
        if is_negative_zero(&expected) {
            expected.remove(0);
        }
        assert_eq!(fixed(value, decimals), expected, "{value:e} at {decimals}");
    }
}

#[test]
fn large_values_keep_their_digits() {
    // Regression: |value| · 10ᵈ beyond u64 once printed u64::MAX's digits.
    assert_eq!(fixed(1e14, 9), "100000000000000.000000000");
    assert_eq!(fixed(-1e14, 9), "-100000000000000.000000000");
    assert_eq!(fixed(2e10, 9), "20000000000.000000000");
    assert_eq!(fixed(123456789012.5, 9), "123456789012.500000000");
    assert_eq!(fixed(999_999_999_999_999.0, 6), "999999999999999.000000");
    assert_eq!(fixed(999_999_999_999_999.9, 0), "1000000000000000");
    assert_eq!(fixed(18446744073.709553, 9), "18446744073.709552765");
}

#[test]
fn values_without_meaningful_digits_have_words() {
    assert_eq!(fixed(f64::NAN, 3), "NaN");
    assert_eq!(fixed(-f64::NAN, 3), "NaN");
    assert_eq!(fixed(f64::INFINITY, 3), "∞");
    assert_eq!(fixed(f64::NEG_INFINITY, 0), "-∞");
    assert_eq!(fixed(1e15, 3), "≥1e15");
    assert_eq!(fixed(f64::MAX, 3), "≥1e15");
    assert_eq!(fixed(-1e15, 3), "≤-1e15");
    assert_eq!(fixed(f64::MIN, 9), "≤-1e15");
}

#[test]
fn decimals_beyond_the_maximum_are_the_maximum() {
    for value in [1.0, -2.5, 0.123456789123, 1e-10] {
        for decimals in [MAX_DECIMALS + 1, 20, 255] {
            assert_eq!(fixed(value, decimals), fixed(value, MAX_DECIMALS));
        }
    }
    assert_eq!(fixed(1.0, 200), "1.000000000");
}

#[test]
fn inline_texts_and_byte_writers_give_what_the_strings_give() {
    let mut rng = Lcg::new(0x5EED_000D);
    for _ in 0..200 {
        let v = DVec2::new(rng.uniform(-100.0, 100.0), rng.uniform(-1.0, 1.0));
        let decimals = (rng.next_u64() % 12) as u8;
        let mut out = b"x = ".to_vec();
        write_fixed_bytes(&mut out, v.x, decimals);
        assert_eq!(out, format!("x = {}", fixed(v.x, decimals)).into_bytes());
        assert_eq!(fixed_text(v.x, decimals).as_str(), fixed(v.x, decimals));
        assert_eq!(pair_text(v, decimals).to_string(), pair(v, decimals));
        assert_eq!(
            pair(v, decimals),
            format!("({}, {})", fixed(v.x, decimals), fixed(v.y, decimals))
        );
    }
}

#[test]
fn described_values_are_short() {
    for (value, expected) in [
        (-1.0, "-1"),
        (-2.5, "-2.5"),
        (3.0, "3"),
        (0.25, "0.25"),
        (-0.001, "-0.001"),
        (1.0 / 3.0, "0.333333"),
        (0.0, "0"),
        (-0.0, "0"),
        (-1e-9, "-0.000000001"),
        (1e6, "1000000"),
        (f64::NAN, "NaN"),
        (f64::INFINITY, "∞"),
        (f64::NEG_INFINITY, "-∞"),
        (1e20, "≥1e15"),
    ] {
        assert_eq!(describe_value(value), expected, "{value}");
    }
    for value in EXTREMES {
        assert!(!is_negative_zero(&describe_value(value)), "{value}");
    }
}

#[test]
fn digits_at_every_length_read_as_the_standard_library_does() {
    // Whole parts of 1 to 15 digits, with every number of decimals, at each power of ten and
    // either side of it, where a digit written into the wrong place of the buffer would show.
    for power in 0..15 {
        let ten = 10f64.powi(power);
        for value in [ten - 1.0, ten, ten + 1.0, ten * 5.0 - 0.25, ten * 9.875] {
            for decimals in 0..=MAX_DECIMALS {
                if value >= 1e15 || is_exact_tie(value, decimals) {
                    continue;
                }
                let expected = format!("{value:.*}", usize::from(decimals));
                assert_eq!(fixed(value, decimals), expected, "{value} at {decimals}");
                if value != 0.0 {
                    assert_eq!(
                        fixed(-value, decimals),
                        format!("-{expected}"),
                        "-{value} at {decimals}"
                    );
                }
            }
        }
    }
    for whole in 0..=10_000u32 {
        let value = f64::from(whole);
        assert_eq!(fixed(value, 0), whole.to_string());
        assert_eq!(fixed(value + 0.125, 3), format!("{whole}.125"));
    }
}

#[test]
fn the_inline_text_is_the_same_as_the_string() {
    let mut rng = Lcg::new(0x5EED_00F1);
    for _ in 0..5_000 {
        let value = rng.uniform(-1e6, 1e6);
        let decimals = (rng.next_u64() % u64::from(MAX_DECIMALS + 1)) as u8;
        let text = fixed_text(value, decimals);
        assert_eq!(text.as_str(), fixed(value, decimals));
        assert_eq!(text.to_string(), fixed(value, decimals));
    }
    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e15, -1e15] {
        assert_eq!(fixed_text(value, 3).as_str(), fixed(value, 3));
    }
}

/// The formatter's own rounding, with the digits written by the standard library: an oracle for
/// the digit writing alone, which works two digits at a time.
fn rounded_by_the_same_rule(value: f64, decimals: u8) -> String {
    let decimals = decimals.min(MAX_DECIMALS);
    let scale = 10u64.pow(u32::from(decimals));
    let magnitude = value.abs();
    let whole_part = magnitude.trunc();
    let scaled = (magnitude - whole_part) * scale as f64;
    let mut fraction = scaled.trunc() as u64 + u64::from(scaled - scaled.trunc() >= 0.5);
    let mut whole = whole_part as u64;
    if fraction >= scale {
        whole += 1;
        fraction -= scale;
    }
    let sign = if (whole != 0 || fraction != 0) && value < 0.0 {
        "-"
    } else {
        ""
    };
    match decimals {
        0 => format!("{sign}{whole}"),
        _ => format!(
            "{sign}{whole}.{fraction:0width$}",
            width = usize::from(decimals)
        ),
    }
}

#[test]
fn digits_of_many_values_are_written_in_their_places() {
    // A fixed xorshift sequence: magnitudes spread over every order up to 10¹⁵, both signs.
    let mut state = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    for _ in 0..100_000 {
        let mantissa = (next() >> 11) as f64 / (1u64 << 53) as f64;
        let exponent = (next() % 26) as i32 - 10;
        let sign = if next() % 2 == 0 { 1.0 } else { -1.0 };
        let value = sign * mantissa * 10f64.powi(exponent);
        if value.abs() >= 1e15 {
            continue;
        }
        for decimals in 0..=MAX_DECIMALS {
            assert_eq!(
                fixed(value, decimals),
                rounded_by_the_same_rule(value, decimals),
                "{value:e} at {decimals}"
            );
        }
    }
}
