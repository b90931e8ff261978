//! Geometry written to a sink: the same arrow or square can become an SVG
//! path string, a polygon's point list, or anything else that takes points.

use kinematics::DVec2;
use kinematics::format::write_fixed_bytes;

use super::{Mark, Name, Tag};

/// Receives outlines point by point, in SVG user units.
pub trait PathSink {
    /// Starts a new outline at `point`.
    fn move_to(&mut self, point: DVec2);
    /// Continues the outline to `point`.
    fn line_to(&mut self, point: DVec2);
    /// Closes the current outline.
    fn close(&mut self);
}

/// An SVG `d` attribute, coordinates to two decimals. Built as bytes and checked as UTF-8 once,
/// when taken as text: a path holds dozens of numbers.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SvgPath(Vec<u8>);

impl SvgPath {
    fn command(&mut self, letter: u8, point: DVec2) {
        if !self.0.is_empty() {
            self.0.push(b' ');
        }
        self.0.push(letter);
        write_fixed_bytes(&mut self.0, point.x, 2);
        self.0.push(b' ');
        write_fixed_bytes(&mut self.0, point.y, 2);
    }

    /// The path data.
    pub fn into_string(self) -> String {
        text(self.0)
    }
}

/// Bytes that only ever receive whole UTF-8 texts, as text.
fn text(bytes: Vec<u8>) -> String {
    String::from_utf8(bytes).unwrap_or_default()
}

impl SvgPath {
    /// An empty path with room for `points` points, so a long curve is not copied as it grows.
    pub fn with_points(points: usize) -> SvgPath {
        SvgPath(Vec::with_capacity(points * 16))
    }

    /// An elliptical arc to `to` with semi-axes `radii`, the first turned by `rotation`
    /// degrees, swept clockwise on screen along the shorter way round.
    pub fn arc_to(&mut self, radii: DVec2, rotation: f64, to: DVec2) {
        self.0.extend_from_slice(b" A");
        write_fixed_bytes(&mut self.0, radii.x, 2);
        self.0.push(b' ');
        write_fixed_bytes(&mut self.0, radii.y, 2);
        self.0.push(b' ');
        write_fixed_bytes(&mut self.0, rotation, 2);
        self.0.extend_from_slice(b" 0 1 ");
        write_fixed_bytes(&mut self.0, to.x, 2);
        self.0.push(b' ');
        write_fixed_bytes(&mut self.0, to.y, 2);
    }
}

impl PathSink for SvgPath {
    fn move_to(&mut self, point: DVec2) {
        self.command(b'M', point);
    }

    fn line_to(&mut self, point: DVec2) {
        self.command(b'L', point);
    }

    fn close(&mut self) {
        self.0.extend_from_slice(b" Z");
    }
}

/// A `<polygon>` `points` attribute: "x,y x,y …"; outlines are implicitly closed. Built as bytes,
/// like [`SvgPath`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PointList(Vec<u8>);

impl PointList {
    /// The point list.
    pub fn into_string(self) -> String {
        text(self.0)
    }
}

impl PathSink for PointList {
    fn move_to(&mut self, point: DVec2) {
        self.line_to(point);
    }

    fn line_to(&mut self, point: DVec2) {
        if !self.0.is_empty() {
            self.0.push(b' ');
        }
        write_fixed_bytes(&mut self.0, point.x, 2);
        self.0.push(b',');
        write_fixed_bytes(&mut self.0, point.y, 2);
    }

    fn close(&mut self) {}
}

/// The triangle of an arrow head pointing from `from` to `to`, in pixels.
///
/// Returns where the shaft should end, so a thick or dashed shaft does not
/// poke through the point. A short arrow gets a proportionally smaller head.
pub fn arrow_head(from: DVec2, to: DVec2, sink: &mut impl PathSink) -> DVec2 {
    const HEAD_LENGTH: f64 = 11.0;
    const HEAD_HALF_WIDTH: f64 = 5.0;
    let shaft = to - from;
    let length = shaft.length();
    if length == 0.0 {
        return to;
    }
    let along = shaft / length;
    let scale = (length * 0.6 / HEAD_LENGTH).min(1.0);
    let base = to - along * HEAD_LENGTH * scale;
    let across = along.perp() * HEAD_HALF_WIDTH * scale;
    sink.move_to(to);
    sink.line_to(base + across);
    sink.line_to(base - across);
    sink.close();
    base
}

/// A shaft and a head from `from` to `to` (user units), both hidden when not `shown`.
pub(crate) fn arrow_marks(
    keys: [Name; 2],
    class: Name,
    from: DVec2,
    to: DVec2,
    shown: bool,
) -> [Mark; 2] {
    let mut head = PointList::default();
    let shaft_end = if shown {
        // Three points of up to eight characters each and their separators, grown once.
        head.0.reserve(3 * 18);
        arrow_head(from, to, &mut head)
    } else {
        from
    };
    [
        Mark::new(keys[0], Tag::Line, class).when(shown, |mark| {
            mark.at(&[from.x, from.y, shaft_end.x, shaft_end.y])
        }),
        Mark::new(keys[1], Tag::Polygon, class).when(shown, |mark| mark.drawn(head.into_string())),
    ]
}
