//! The marks of log-log axes: whole decades on both axes, the grid and labels that go with
//! them, and numbers written as powers of ten. A power law e = c·Δtᵏ is a straight line of
//! slope k here.

use std::rc::Rc;

use kinematics::DVec2;
use kinematics::format::{fixed, fixed_text};

use super::axes::{X_TICK_KEYS, Y_TICK_KEYS};
use super::path::{PathSink, SvgPath};
use super::{Mark, Tag};
use crate::analysis::{INNER, LogFrame, MAX_Y_DECADES, decade_at_or_below};
use crate::memo::{Memo, memoised};

/// The step durations' axis has a label at each of its four decades, 0.001 s to 1 s.
const X_TICKS: usize = 4;
// The tick-label keys are shared with the linear axes, which must have enough of them.
const _: () = assert!(X_TICKS <= X_TICK_KEYS.len() && MAX_Y_DECADES < Y_TICK_KEYS.len());

/// The log axes' marks for `frame`, memoised by the frame and labels.
pub(crate) fn log_axes_marks(
    frame: LogFrame,
    x_label: &'static str,
    y_label: &'static str,
) -> Rc<[Mark]> {
    thread_local! {
        static MEMO: Memo<(LogFrame, &'static str, &'static str), Rc<[Mark]>> = const { Memo::new(Vec::new()) };
    }
    memoised(&MEMO, (frame, x_label, y_label), |key| {
        build_marks(key).into()
    })
}

/// "10⁻⁸ to 1 m", the y range for text descriptions.
pub(crate) fn y_range_text(frame: &LogFrame) -> String {
    format!(
        "{} to {} m",
        power_of_ten(frame.y_low),
        power_of_ten(frame.y_high)
    )
}

fn build_marks(&(frame, x_label, y_label): &(LogFrame, &'static str, &'static str)) -> Vec<Mark> {
    let top_left = frame.to_px(DVec2::new(f64::from(frame.x_low), f64::from(frame.y_high)));
    let bottom_right = frame.to_px(DVec2::new(f64::from(frame.x_high), f64::from(frame.y_low)));
    let mut grid = SvgPath::default();
    for decade in frame.x_low..=frame.x_high {
        let x = frame.to_px(DVec2::new(f64::from(decade), 0.0)).x;
        grid.move_to(DVec2::new(x, top_left.y));
        grid.line_to(DVec2::new(x, bottom_right.y));
    }
    for decade in frame.y_low..=frame.y_high {
        let y = frame.to_px(DVec2::new(0.0, f64::from(decade))).y;
        grid.move_to(DVec2::new(top_left.x, y));
        grid.line_to(DVec2::new(bottom_right.x, y));
    }
    let mut marks = vec![
        Mark::new("frame", Tag::Rect, "plot-frame").at(&[top_left.x, top_left.y, INNER, INNER]),
        Mark::new("grid", Tag::Path, "plot-grid").drawn(grid.into_string()),
    ];
    for (index, &key) in X_TICK_KEYS[..X_TICKS].iter().enumerate() {
        let decade = frame.x_low + index as i32;
        let shown = decade <= frame.x_high;
        let x = frame
            .to_px(DVec2::new(f64::from(decade.min(frame.x_high)), 0.0))
            .x;
        marks.push(
            Mark::new(key, Tag::Text, "tick-label tick-x")
                .at(&[x, bottom_right.y + 16.0])
                .with_text(if shown {
                    decimal_power_of_ten(decade)
                } else {
                    String::new()
                })
                .shown(shown),
        );
    }
    // With many decades every other one is labelled, counting down from
    // the top, so labels never crowd; the grid keeps every decade.
    let decades = frame.y_high - frame.y_low;
    let every = if decades > 7 { 2 } else { 1 };
    for (index, &key) in Y_TICK_KEYS[..=MAX_Y_DECADES].iter().enumerate() {
        let decade = frame.y_high - index as i32;
        let shown = decade >= frame.y_low && index as i32 % every == 0;
        let y = frame
            .to_px(DVec2::new(0.0, f64::from(decade.max(frame.y_low))))
            .y;
        marks.push(
            Mark::new(key, Tag::Text, "tick-label tick-y")
                .at(&[top_left.x - 6.0, y + 4.0])
                .with_text(if shown {
                    power_of_ten(decade)
                } else {
                    String::new()
                })
                .shown(shown),
        );
    }
    marks.extend(super::axes::axis_labels(
        top_left,
        bottom_right,
        x_label,
        y_label,
    ));
    marks
}

/// 10ᵏ as a tick label: "1", "10", "10⁻⁸".
pub(crate) fn power_of_ten(exponent: i32) -> String {
    match exponent {
        0 => "1".to_owned(),
        1 => "10".to_owned(),
        _ => {
            let mut text = String::from("10");
            if exponent < 0 {
                text.push('⁻');
            }
            for digit in exponent.unsigned_abs().to_string().chars() {
                text.push(superscript(digit));
            }
            text
        }
    }
}

/// 10ᵏ written out for the short x range: "0.001", "0.01", "0.1", "1", "10".
fn decimal_power_of_ten(exponent: i32) -> String {
    if exponent >= 0 {
        let mut text = String::from("1");
        text.extend(std::iter::repeat_n('0', exponent as usize));
        text
    } else {
        fixed(
            1.0 / f64::from(10u32.pow(exponent.unsigned_abs().min(9))),
            exponent.unsigned_abs().min(9) as u8,
        )
    }
}

fn superscript(digit: char) -> char {
    match digit {
        '0' => '⁰',
        '1' => '¹',
        '2' => '²',
        '3' => '³',
        '4' => '⁴',
        '5' => '⁵',
        '6' => '⁶',
        '7' => '⁷',
        '8' => '⁸',
        _ => '⁹',
    }
}

/// A positive value in scientific notation with `decimals` digits after the
/// point of the mantissa: "1.25 × 10⁻⁷". Values from 0.001 to 1000 are written
/// as plain decimals with three significant digits at least.
pub(crate) fn scientific(value: f64, decimals: u8) -> String {
    if !(value > 0.0 && value.is_finite()) {
        return fixed(value, decimals);
    }
    let mut exponent = decade_at_or_below(value);
    let mut mantissa = value / 10f64.powi(exponent);
    // Rounding may carry the mantissa to 10.0.
    if fixed_text(mantissa, decimals).starts_with("10") {
        exponent += 1;
        mantissa /= 10.0;
    }
    if (-3..3).contains(&exponent) {
        let places = (i32::from(decimals) - exponent).max(0) as u8;
        return fixed(value, places);
    }
    format!(
        "{} × {}",
        fixed_text(mantissa, decimals),
        power_of_ten(exponent)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_are_powers_of_ten() {
        assert_eq!(power_of_ten(-8), "10⁻⁸");
        assert_eq!(power_of_ten(-12), "10⁻¹²");
        assert_eq!(power_of_ten(0), "1");
        assert_eq!(power_of_ten(2), "10²");
        assert_eq!(decimal_power_of_ten(-3), "0.001");
        assert_eq!(decimal_power_of_ten(0), "1");
        assert_eq!(decimal_power_of_ten(1), "10");
    }

    #[test]
    fn scientific_notation_for_small_errors() {
        assert_eq!(scientific(1.2499e-7, 2), "1.25 × 10⁻⁷");
        assert_eq!(scientific(9.999e-5, 2), "1.00 × 10⁻⁴");
        assert_eq!(scientific(0.004999, 2), "0.00500");
        assert_eq!(scientific(0.1236, 2), "0.124");
        assert_eq!(scientific(0.0, 2), "0.00");
    }
}
