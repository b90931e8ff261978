//! Log-log axes: whole decades on both axes, the y decades fitted to the
//! data, and the grid and labels that go with them. A power law e = c·Δtᵏ
//! is a straight line of slope k here.

use std::rc::Rc;

use kinematics::DVec2;
use kinematics::format::fixed;

use super::axes::{INNER, LEFT, TOP};
use super::path::{PathSink, SvgPath};
use super::{Mark, Tag, px};
use crate::memo::{Memo, memoised};

/// The most decades the y axis spans; the widget keeps this many labels.
pub const MAX_Y_DECADES: usize = 12;
/// The fewest decades the y axis spans, so a flat curve still has a scale.
const MIN_Y_DECADES: i32 = 4;

const X_TICK_KEYS: [&str; 4] = ["x-tick-0", "x-tick-1", "x-tick-2", "x-tick-3"];
const Y_TICK_KEYS: [&str; MAX_Y_DECADES + 1] = [
    "y-tick-0",
    "y-tick-1",
    "y-tick-2",
    "y-tick-3",
    "y-tick-4",
    "y-tick-5",
    "y-tick-6",
    "y-tick-7",
    "y-tick-8",
    "y-tick-9",
    "y-tick-10",
    "y-tick-11",
    "y-tick-12",
];

/// A plot area with log₁₀ axes from 10^`x_low` to 10^`x_high` and from
/// 10^`y_low` to 10^`y_high`, whole decades at the edges.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogFrame {
    /// The decade at the left edge.
    pub x_low: i32,
    /// The decade at the right edge.
    pub x_high: i32,
    /// The decade at the bottom edge.
    pub y_low: i32,
    /// The decade at the top edge.
    pub y_high: i32,
}

impl LogFrame {
    /// The frame for x decades `x_low` … `x_high` and y decades that hold every
    /// value of `values` at or above `floor` (positive), at least four decades
    /// and at most [`MAX_Y_DECADES`]; the largest values win when they cannot
    /// all fit. With nothing above the floor the y axis ends at 10⁰.
    pub fn fit(x_low: i32, x_high: i32, values: impl Iterator<Item = f64>, floor: f64) -> LogFrame {
        let (smallest, largest) = values
            .filter(|value| *value >= floor && value.is_finite())
            .fold((f64::INFINITY, 0.0_f64), |(low, high), value| {
                (low.min(value), high.max(value))
            });
        let (mut y_low, y_high) = if largest > 0.0 {
            (decade_at_or_below(smallest), decade_at_or_above(largest))
        } else {
            (-MIN_Y_DECADES, 0)
        };
        y_low = y_low
            .min(y_high - MIN_Y_DECADES)
            .max(y_high - MAX_Y_DECADES as i32)
            .max(decade_at_or_below(floor));
        LogFrame {
            x_low,
            x_high: x_high.max(x_low + 1),
            y_low,
            y_high: y_high.max(y_low + 1),
        }
    }

    /// A point given as (log₁₀ x, log₁₀ y) in SVG user units.
    pub fn to_px(&self, log_point: DVec2) -> DVec2 {
        let x_span = f64::from(self.x_high - self.x_low);
        let y_span = f64::from(self.y_high - self.y_low);
        DVec2::new(
            LEFT + (log_point.x - f64::from(self.x_low)) / x_span * INNER,
            TOP + (f64::from(self.y_high) - log_point.y) / y_span * INNER,
        )
    }

    /// A data point (x, y), both positive, in SVG user units; y values below
    /// the bottom of the frame are drawn on it.
    pub fn point_px(&self, x: f64, y: f64) -> DVec2 {
        let bottom = f64::from(self.y_low);
        self.to_px(DVec2::new(x.log10(), log10_or(y, bottom).max(bottom)))
    }

    /// "10⁻⁸ to 1", the y range for text descriptions.
    pub fn y_range_text(&self) -> String {
        format!(
            "{} to {} m",
            power_of_ten(self.y_low),
            power_of_ten(self.y_high)
        )
    }

    /// The frame, the decade grid, and the tick and axis labels.
    pub fn marks(&self, x_label: &'static str, y_label: &'static str) -> Rc<[Mark]> {
        thread_local! {
            static MEMO: Memo<(LogFrame, &'static str, &'static str), Rc<[Mark]>> = const { Memo::new(Vec::new()) };
        }
        memoised(&MEMO, (*self, x_label, y_label), || {
            self.build_marks(x_label, y_label).into()
        })
    }

    fn build_marks(&self, x_label: &'static str, y_label: &'static str) -> Vec<Mark> {
        let top_left = self.to_px(DVec2::new(f64::from(self.x_low), f64::from(self.y_high)));
        let bottom_right = self.to_px(DVec2::new(f64::from(self.x_high), f64::from(self.y_low)));
        let mut grid = SvgPath::default();
        for decade in self.x_low..=self.x_high {
            let x = self.to_px(DVec2::new(f64::from(decade), 0.0)).x;
            grid.move_to(DVec2::new(x, top_left.y));
            grid.line_to(DVec2::new(x, bottom_right.y));
        }
        for decade in self.y_low..=self.y_high {
            let y = self.to_px(DVec2::new(0.0, f64::from(decade))).y;
            grid.move_to(DVec2::new(top_left.x, y));
            grid.line_to(DVec2::new(bottom_right.x, y));
        }
        let mut marks = vec![
            Mark::new("frame", Tag::Rect, "plot-frame")
                .attr("x", px(top_left.x))
                .attr("y", px(top_left.y))
                .attr("width", px(INNER))
                .attr("height", px(INNER)),
            Mark::new("grid", Tag::Path, "plot-grid").attr("d", grid.0),
        ];
        for (index, key) in X_TICK_KEYS.into_iter().enumerate() {
            let decade = self.x_low + index as i32;
            let shown = decade <= self.x_high;
            let x = self
                .to_px(DVec2::new(f64::from(decade.min(self.x_high)), 0.0))
                .x;
            marks.push(
                Mark::new(key, Tag::Text, "tick-label tick-x")
                    .attr("x", px(x))
                    .attr("y", px(bottom_right.y + 16.0))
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
        let decades = self.y_high - self.y_low;
        let every = if decades > 7 { 2 } else { 1 };
        for (index, key) in Y_TICK_KEYS.into_iter().enumerate() {
            let decade = self.y_high - index as i32;
            let shown = decade >= self.y_low && index as i32 % every == 0;
            let y = self
                .to_px(DVec2::new(0.0, f64::from(decade.max(self.y_low))))
                .y;
            marks.push(
                Mark::new(key, Tag::Text, "tick-label tick-y")
                    .attr("x", px(top_left.x - 6.0))
                    .attr("y", px(y + 4.0))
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
}

/// log₁₀ of a positive value, else `fallback`.
pub(crate) fn log10_or(value: f64, fallback: f64) -> f64 {
    if value > 0.0 && value.is_finite() {
        value.log10()
    } else {
        fallback
    }
}

/// The largest whole decade at or below a positive value.
fn decade_at_or_below(value: f64) -> i32 {
    // The tiny allowance keeps exact powers of ten, whose log may round to
    // 2.9999999999999996, on their own decade.
    (log10_or(value, 0.0) + 1e-9).floor() as i32
}

/// The smallest whole decade at or above a positive value.
fn decade_at_or_above(value: f64) -> i32 {
    (log10_or(value, 0.0) - 1e-9).ceil() as i32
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
    if fixed(mantissa, decimals).starts_with("10") {
        exponent += 1;
        mantissa /= 10.0;
    }
    if (-3..3).contains(&exponent) {
        let places = (i32::from(decimals) - exponent).max(0) as u8;
        return fixed(value, places);
    }
    format!("{} × {}", fixed(mantissa, decimals), power_of_ten(exponent))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn y_decades_fit_the_data() {
        let frame = LogFrame::fit(-3, 0, [1.25e-7, 0.004999, 0.124].into_iter(), 2e-12);
        assert_eq!((frame.y_low, frame.y_high), (-7, 0));
        // Zeros and values under the floor are left out; nothing left gives 10⁻⁴ … 1.
        let empty = LogFrame::fit(-3, 0, [0.0, 1e-15].into_iter(), 2e-12);
        assert_eq!((empty.y_low, empty.y_high), (-4, 0));
        // A narrow range is widened downwards, a wide one cut at the bottom.
        let narrow = LogFrame::fit(-3, 0, [0.2, 0.3].into_iter(), 2e-12);
        assert_eq!((narrow.y_low, narrow.y_high), (-4, 0));
        let wide = LogFrame::fit(-3, 0, [3e-12, 2.0].into_iter(), 2e-12);
        assert_eq!((wide.y_low, wide.y_high), (-11, 1));
    }

    #[test]
    fn exact_powers_of_ten_stay_on_their_decade() {
        assert_eq!(decade_at_or_below(1e-3), -3);
        assert_eq!(decade_at_or_above(1e-3), -3);
        assert_eq!(decade_at_or_above(1.0), 0);
        assert_eq!(decade_at_or_above(1.01), 1);
    }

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

    #[test]
    fn the_frame_is_square_and_y_up() {
        let frame = LogFrame {
            x_low: -3,
            x_high: 0,
            y_low: -8,
            y_high: 0,
        };
        let low = frame.to_px(DVec2::new(-3.0, -8.0));
        let high = frame.to_px(DVec2::new(0.0, 0.0));
        assert!((high.x - low.x - INNER).abs() < 1e-12);
        assert!((low.y - high.y - INNER).abs() < 1e-12);
        assert_eq!(frame.point_px(1.0, 0.0).y, low.y);
    }
}
