//! The marks of square, equal-scale axes: the frame, the grid, the axes through the origin,
//! the tick labels and the axis labels, and the range as words for text descriptions.

use std::rc::Rc;

use kinematics::DVec2;
use kinematics::format::{fixed, fixed_text};

use super::{Mark, Name, Tag};
use crate::analysis::{Frame, INNER, MAX_TICKS, MAX_Y_DECADES};
use crate::memo::{Memo, memoised};
use crate::view::plot::path::{PathSink, SvgPath};

/// The number of the axes' marks: the frame, the grid and the axes, the tick labels of both
/// axes, and the two axis labels.
pub(crate) const AXES_MARKS: usize = 3 + 2 * MAX_TICKS + 2;

/// The most tick labels an axis has on these axes, or on the y axis of the convergence plot's
/// log axes (its x axis has fewer: `log_axes` checks that too).
const MOST_TICKS: usize = if MAX_TICKS > MAX_Y_DECADES + 1 {
    MAX_TICKS
} else {
    MAX_Y_DECADES + 1
};

/// The keys `x-tick-0`, `x-tick-1`, … of one axis's tick labels.
macro_rules! tick_keys {
    ($axis:literal) => {
        [
            Name::new(concat!($axis, "-tick-0")),
            Name::new(concat!($axis, "-tick-1")),
            Name::new(concat!($axis, "-tick-2")),
            Name::new(concat!($axis, "-tick-3")),
            Name::new(concat!($axis, "-tick-4")),
            Name::new(concat!($axis, "-tick-5")),
            Name::new(concat!($axis, "-tick-6")),
            Name::new(concat!($axis, "-tick-7")),
            Name::new(concat!($axis, "-tick-8")),
            Name::new(concat!($axis, "-tick-9")),
            Name::new(concat!($axis, "-tick-10")),
            Name::new(concat!($axis, "-tick-11")),
            Name::new(concat!($axis, "-tick-12")),
        ]
    };
}

/// Keys of the tick-label marks, in order along each axis, so every frame has the same marks;
/// an axis with fewer ticks takes the first of them.
pub(crate) const X_TICK_KEYS: [Name; MOST_TICKS] = tick_keys!("x");
pub(crate) const Y_TICK_KEYS: [Name; MOST_TICKS] = tick_keys!("y");

/// The axes' marks for `frame`, memoised by the frame and labels, so a drag that keeps the
/// range neither formats nor writes them again.
pub(crate) fn axes_marks(frame: Frame, x_label: &'static str, y_label: &'static str) -> Rc<[Mark]> {
    thread_local! {
        static MEMO: Memo<(Frame, &'static str, &'static str), Rc<[Mark]>> = const { Memo::new(Vec::new()) };
    }
    memoised(&MEMO, (frame, x_label, y_label), |key| {
        build_marks(key).into()
    })
}

/// "-2.5 to 2.5", the range for text descriptions.
pub(crate) fn range_text(frame: &Frame) -> String {
    let decimals = tick_decimals(frame.tick_step);
    format!(
        "{} to {}",
        fixed_text(-frame.half_width, decimals),
        fixed_text(frame.half_width, decimals)
    )
}

fn build_marks(&(frame, x_label, y_label): &(Frame, &'static str, &'static str)) -> Vec<Mark> {
    let low = frame.to_px(DVec2::splat(-frame.half_width));
    let high = frame.to_px(DVec2::splat(frame.half_width));
    let origin = frame.to_px(DVec2::ZERO);
    let ticks = frame.ticks();

    let mut grid = SvgPath::default();
    for &tick in &ticks {
        let at = frame.to_px(DVec2::splat(tick));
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
        Mark::new("frame", Tag::Rect, "plot-frame").at(&[low.x, high.y, INNER, INNER]),
        Mark::new("grid", Tag::Path, "plot-grid").drawn(grid.into_string()),
        Mark::new("axes", Tag::Path, "plot-axis").drawn(axes.into_string()),
    ];
    let decimals = tick_decimals(frame.tick_step);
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
    for (index, &key) in X_TICK_KEYS[..MAX_TICKS].iter().enumerate() {
        let tick = labelled_tick(index);
        let at = frame.to_px(DVec2::splat(tick.unwrap_or(0.0)));
        marks.push(
            Mark::new(key, Tag::Text, "tick-label tick-x")
                .at(&[at.x, low.y + 16.0])
                .with_text(tick.map(|value| fixed(value, decimals)).unwrap_or_default())
                .shown(tick.is_some()),
        );
    }
    for (index, &key) in Y_TICK_KEYS[..MAX_TICKS].iter().enumerate() {
        let tick = labelled_tick(index);
        let at = frame.to_px(DVec2::splat(tick.unwrap_or(0.0)));
        marks.push(
            Mark::new(key, Tag::Text, "tick-label tick-y")
                .at(&[low.x - 6.0, at.y + 4.0])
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
            .at(&[bottom_right.x, bottom_right.y + 34.0])
            .with_text(x_label.to_owned()),
        Mark::new("y-label", Tag::Text, "axis-label axis-label-y")
            .at(&[top_left.x + 4.0, top_left.y + 14.0])
            .with_text(y_label.to_owned()),
    ]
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
    fn tick_labels_have_just_enough_decimals() {
        assert_eq!(tick_decimals(0.5), 1);
        assert_eq!(tick_decimals(0.25), 2);
        assert_eq!(tick_decimals(2.0), 0);
    }

    #[test]
    #[cfg(feature = "markup")]
    fn every_frame_has_the_same_marks() {
        let small = axes_marks(Frame::fit(0.5, 1.0), "x", "y");
        let large = axes_marks(Frame::fit(7.0, 1.0), "x", "y");
        let keys = |marks: &[Mark]| marks.iter().map(|mark| mark.key).collect::<Vec<_>>();
        assert_eq!(keys(&small), keys(&large));
        assert_eq!(small.len(), AXES_MARKS);
        assert_eq!(AXES_MARKS, 27);
    }
}
