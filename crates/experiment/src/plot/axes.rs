//! Square, equal-scale axes that fit their data with nice round limits, and
//! the grid, tick and label marks that go with them.

use std::rc::Rc;

use kinematics::DVec2;
use kinematics::format::fixed;

use super::{Mark, SIZE, Tag, px};
use crate::memo::{Memo, memoised};
use crate::plot::path::{PathSink, SvgPath};

/// Left and bottom margins hold tick labels; the plot area is square.
pub(crate) const LEFT: f64 = 44.0;
pub(crate) const TOP: f64 = 12.0;
/// The side of the square plot area in user units.
pub const INNER: f64 = SIZE - LEFT - 12.0;

/// The most ticks one axis can carry; the widget keeps this many label elements.
pub const MAX_TICKS: usize = 11;

/// Keys of the tick-label marks, so every frame has the same marks.
const X_TICK_KEYS: [&str; MAX_TICKS] = [
    "x-tick-0",
    "x-tick-1",
    "x-tick-2",
    "x-tick-3",
    "x-tick-4",
    "x-tick-5",
    "x-tick-6",
    "x-tick-7",
    "x-tick-8",
    "x-tick-9",
    "x-tick-10",
];
const Y_TICK_KEYS: [&str; MAX_TICKS] = [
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
];

/// A square data range [−h, h] × [−h, h] centred on the origin, mapped to the
/// plot area with the same scale on both axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// h, the data distance from the centre to each edge.
    pub half_width: f64,
    /// Distance between ticks, in data units.
    pub tick_step: f64,
}

impl Frame {
    /// The smallest nice frame that shows `extent` (the largest |coordinate| to
    /// keep visible) with a margin, and never less than `minimum`.
    ///
    /// Limits come from a short list of round numbers, so dragging a slider
    /// changes the range only when the data crosses one of them.
    pub fn fit(extent: f64, minimum: f64) -> Frame {
        let wanted = if extent.is_finite() {
            (extent * 1.1).max(minimum)
        } else {
            minimum
        };
        let half_width = nice_at_least(wanted, &[1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0]);
        Frame {
            half_width,
            tick_step: tick_step(half_width),
        }
    }

    /// User units per data unit, the same horizontally and vertically.
    pub fn scale(&self) -> f64 {
        INNER / (2.0 * self.half_width)
    }

    /// A data point in SVG user units (y flips: data is y-up, SVG y-down).
    pub fn to_px(&self, point: DVec2) -> DVec2 {
        let centre = DVec2::new(LEFT + INNER / 2.0, TOP + INNER / 2.0);
        centre + DVec2::new(point.x, -point.y) * self.scale()
    }

    /// A point in SVG user units back in data units: the inverse of
    /// [`Frame::to_px`], for pointer positions.
    pub fn to_data(&self, user: DVec2) -> DVec2 {
        let centre = DVec2::new(LEFT + INNER / 2.0, TOP + INNER / 2.0);
        let offset = (user - centre) / self.scale();
        DVec2::new(offset.x, -offset.y)
    }

    /// The tick values from −h to h.
    pub fn ticks(&self) -> Vec<f64> {
        let count = (self.half_width / self.tick_step + 1e-9).floor() as i64;
        (-count..=count)
            .map(|index| index as f64 * self.tick_step)
            .collect()
    }

    /// "−2.5 to 2.5", the range for text descriptions.
    pub fn range_text(&self) -> String {
        let decimals = tick_decimals(self.tick_step);
        format!(
            "{} to {}",
            fixed(-self.half_width, decimals),
            fixed(self.half_width, decimals)
        )
    }

    /// The frame, grid, axes through the origin, tick labels and axis labels.
    pub fn marks(&self, x_label: &'static str, y_label: &'static str) -> Rc<[Mark]> {
        thread_local! {
            static MEMO: Memo<(Frame, &'static str, &'static str), Rc<[Mark]>> = const { Memo::new(Vec::new()) };
        }
        memoised(&MEMO, (*self, x_label, y_label), || {
            self.build_marks(x_label, y_label).into()
        })
    }

    fn build_marks(&self, x_label: &'static str, y_label: &'static str) -> Vec<Mark> {
        let low = self.to_px(DVec2::splat(-self.half_width));
        let high = self.to_px(DVec2::splat(self.half_width));
        let origin = self.to_px(DVec2::ZERO);
        let ticks = self.ticks();

        let mut grid = SvgPath::default();
        for &tick in &ticks {
            let at = self.to_px(DVec2::splat(tick));
            grid.move_to(DVec2::new(at.x, high.y));
            grid.line_to(DVec2::new(at.x, low.y));
            grid.move_to(DVec2::new(low.x, at.y));
            grid.line_to(DVec2::new(high.x, at.y));
        }
        let mut axes = SvgPath::default();
        axes.move_to(DVec2::new(low.x, origin.y));
        axes.line_to(DVec2::new(high.x, origin.y));
        axes.move_to(DVec2::new(origin.x, high.y));
        axes.line_to(DVec2::new(origin.x, low.y));

        let mut marks = vec![
            Mark::new("frame", Tag::Rect, "plot-frame")
                .attr("x", px(low.x))
                .attr("y", px(high.y))
                .attr("width", px(INNER))
                .attr("height", px(INNER)),
            Mark::new("grid", Tag::Path, "plot-grid").attr("d", grid.0),
            Mark::new("axes", Tag::Path, "plot-axis").attr("d", axes.0),
        ];
        let decimals = tick_decimals(self.tick_step);
        // With many ticks, every other one is labelled (always including 0) so
        // labels never crowd; the grid keeps every tick.
        let centre = ticks.len() / 2;
        let every = if ticks.len() > 7 { 2 } else { 1 };
        let labelled_tick = |index: usize| {
            ticks
                .get(index)
                .copied()
                .filter(|_| index.abs_diff(centre) % every == 0)
        };
        for (index, key) in X_TICK_KEYS.into_iter().enumerate() {
            let tick = labelled_tick(index);
            let at = self.to_px(DVec2::splat(tick.unwrap_or(0.0)));
            marks.push(
                Mark::new(key, Tag::Text, "tick-label tick-x")
                    .attr("x", px(at.x))
                    .attr("y", px(low.y + 16.0))
                    .with_text(tick.map(|value| fixed(value, decimals)).unwrap_or_default())
                    .shown(tick.is_some()),
            );
        }
        for (index, key) in Y_TICK_KEYS.into_iter().enumerate() {
            let tick = labelled_tick(index);
            let at = self.to_px(DVec2::splat(tick.unwrap_or(0.0)));
            marks.push(
                Mark::new(key, Tag::Text, "tick-label tick-y")
                    .attr("x", px(low.x - 6.0))
                    .attr("y", px(at.y + 4.0))
                    .with_text(tick.map(|value| fixed(value, decimals)).unwrap_or_default())
                    .shown(tick.is_some()),
            );
        }
        marks.extend(axis_labels(
            DVec2::new(low.x, high.y),
            DVec2::new(high.x, low.y),
            x_label,
            y_label,
        ));
        marks
    }
}

/// The x label under the plot area's bottom-right corner and the y label inside
/// its top-left corner, shared by every plot's axes.
pub(crate) fn axis_labels(
    top_left: DVec2,
    bottom_right: DVec2,
    x_label: &'static str,
    y_label: &'static str,
) -> [Mark; 2] {
    [
        Mark::new("x-label", Tag::Text, "axis-label axis-label-x")
            .attr("x", px(bottom_right.x))
            .attr("y", px(bottom_right.y + 34.0))
            .with_text(x_label.to_owned()),
        Mark::new("y-label", Tag::Text, "axis-label axis-label-y")
            .attr("x", px(top_left.x + 4.0))
            .attr("y", px(top_left.y + 14.0))
            .with_text(y_label.to_owned()),
    ]
}

/// The smallest `mantissa × 10ᵏ` not below `value`.
fn nice_at_least(value: f64, mantissas: &[f64]) -> f64 {
    let value = value.max(1e-9);
    let mut magnitude = 10f64.powf(value.log10().floor());
    loop {
        for &mantissa in mantissas {
            let candidate = mantissa * magnitude;
            if candidate >= value * (1.0 - 1e-12) {
                return candidate;
            }
        }
        magnitude *= 10.0;
    }
}

/// The tick spacing that puts at most [`MAX_TICKS`] ticks on [−h, h].
fn tick_step(half_width: f64) -> f64 {
    let intervals = (MAX_TICKS - 1) as f64;
    nice_at_least(2.0 * half_width / intervals, &[1.0, 2.0, 2.5, 5.0])
}

/// Enough decimals to tell ticks `step` apart: 0.5 → 1, 0.25 → 2, 2 → 0.
fn tick_decimals(step: f64) -> u8 {
    let mut decimals = 0;
    while decimals < 4
        && (step * 10f64.powi(decimals) - (step * 10f64.powi(decimals)).round()).abs() > 1e-9
    {
        decimals += 1;
    }
    decimals as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_are_round_and_cover_the_extent() {
        assert_eq!(Frame::fit(2.0, 0.0).half_width, 2.5);
        assert_eq!(Frame::fit(0.5, 1.0).half_width, 1.0);
        assert_eq!(Frame::fit(5.4, 1.0).half_width, 6.0);
        assert_eq!(Frame::fit(f64::NAN, 1.0).half_width, 1.0);
        for extent in [0.01, 0.3, 1.7, 2.2, 3.3, 9.9, 47.0] {
            let frame = Frame::fit(extent, 0.0);
            assert!(frame.half_width >= extent * 1.1 - 1e-12, "{extent}");
            assert!(frame.ticks().len() <= MAX_TICKS, "{extent}");
            assert!(frame.ticks().len() >= 5, "{extent}");
        }
    }

    #[test]
    fn equal_scale_and_y_up() {
        let frame = Frame::fit(2.0, 0.0);
        let origin = frame.to_px(DVec2::ZERO);
        let right = frame.to_px(DVec2::X);
        let up = frame.to_px(DVec2::Y);
        assert!((right.x - origin.x - (origin.y - up.y)).abs() < 1e-12);
        assert!(up.y < origin.y);
    }

    #[test]
    fn tick_labels_have_just_enough_decimals() {
        assert_eq!(tick_decimals(0.5), 1);
        assert_eq!(tick_decimals(0.25), 2);
        assert_eq!(tick_decimals(2.0), 0);
    }
}
