//! Plots as plain data: each plot is a fixed list of SVG marks whose
//! attributes change with the state, so the page builds the elements once and
//! then only updates attributes and text.
//!
//! Adding a plot means adding a module with a [`PlotSpec`] and listing it in
//! [`PLOTS`]; the widget and the static renderer handle any plot.

pub mod arm;
pub mod axes;
pub mod convergence;
pub mod log_axes;
pub mod manipulation;
pub mod path;
pub mod svg;
pub mod velocity;

use std::borrow::Cow;
use std::rc::Rc;

use crate::analysis::Analysis;
use crate::options::Overlay;

/// The side of every plot's square viewBox, in SVG user units.
pub const SIZE: f64 = 320.0;

/// The SVG element a mark is drawn with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tag {
    /// `<line>`: x1, y1, x2, y2.
    Line,
    /// `<circle>`: cx, cy, r.
    Circle,
    /// `<rect>`: x, y, width, height.
    Rect,
    /// `<path>`: d.
    Path,
    /// `<polygon>`: points.
    Polygon,
    /// `<text>`: x, y and its text.
    Text,
}

impl Tag {
    /// The element name.
    pub fn name(self) -> &'static str {
        match self {
            Tag::Line => "line",
            Tag::Circle => "circle",
            Tag::Rect => "rect",
            Tag::Path => "path",
            Tag::Polygon => "polygon",
            Tag::Text => "text",
        }
    }

    /// The geometry attributes every mark of this kind has, in order.
    pub fn geometry(self) -> &'static [&'static str] {
        match self {
            Tag::Line => &["x1", "y1", "x2", "y2"],
            Tag::Circle => &["cx", "cy", "r"],
            Tag::Rect => &["x", "y", "width", "height"],
            Tag::Path => &["d"],
            Tag::Polygon => &["points"],
            Tag::Text => &["x", "y"],
        }
    }
}

/// One SVG element of a plot. A plot always has the same marks in the same
/// order with the same attribute names; only values, text and visibility change.
#[derive(Clone, Debug, PartialEq)]
pub struct Mark {
    /// Stable name, unique in its plot (`tip`, `sum-head`, `x-tick-3`, …).
    pub key: &'static str,
    /// Element kind.
    pub tag: Tag,
    /// CSS class that gives the mark its colour, dash and shape.
    pub class: &'static str,
    /// Geometry attributes, in SVG user units. Borrowed for the constant values of hidden
    /// marks, so that they cost no allocation.
    pub attrs: Vec<(&'static str, Cow<'static, str>)>,
    /// Text content (for [`Tag::Text`]), else empty.
    pub text: String,
    /// False when the mark has nothing to show (a zero vector, an unused tick).
    pub visible: bool,
}

impl Mark {
    /// A visible mark with no text.
    pub fn new(key: &'static str, tag: Tag, class: &'static str) -> Mark {
        Mark {
            key,
            tag,
            class,
            // Marks carry their tag's geometry attributes, so this is the one allocation.
            attrs: Vec::with_capacity(tag.geometry().len()),
            text: String::new(),
            visible: true,
        }
    }

    /// The mark with one more attribute.
    pub fn attr(mut self, name: &'static str, value: String) -> Mark {
        self.attrs.push((name, Cow::Owned(value)));
        self
    }

    /// The mark with its text set.
    pub fn with_text(mut self, text: String) -> Mark {
        self.text = text;
        self
    }

    /// The mark shown, or hidden with its geometry at 0 and no text (see [`Mark::when`]).
    pub fn shown(self, visible: bool) -> Mark {
        if visible { self } else { self.blank() }
    }

    /// The mark drawn by `draw` when `shown`; otherwise hidden, with its tag's geometry
    /// attributes at 0 (paths and point lists empty) and no text. Marks that are off (most of
    /// the overlays' and interactions' marks, most of the time) then cost no formatting, keep
    /// their attribute names, and read the same in every state. Browsers log an error for an
    /// empty length, hence the 0.
    pub fn when(self, shown: bool, draw: impl FnOnce(Mark) -> Mark) -> Mark {
        if shown { draw(self) } else { self.blank() }
    }

    // Kept out of line: `when` is instantiated once per call site, this once.
    #[inline(never)]
    fn blank(mut self) -> Mark {
        self.attrs.clear();
        self.attrs.extend(self.tag.geometry().iter().map(|&name| {
            let value = if matches!(name, "d" | "points") {
                ""
            } else {
                "0"
            };
            (name, Cow::Borrowed(value))
        }));
        Mark {
            text: String::new(),
            visible: false,
            ..self
        }
    }
}

/// The shape drawn beside a legend label.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Swatch {
    /// A filled circle.
    Dot,
    /// A square outline.
    OpenSquare,
    /// A filled square.
    FilledSquare,
    /// A short line, styled by the entry's class (solid, dashed, dotted).
    Line,
}

/// One legend entry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LegendEntry {
    /// The class of the marks it explains.
    pub class: &'static str,
    /// What those marks are.
    pub label: &'static str,
    /// How the swatch is drawn.
    pub swatch: Swatch,
    /// The overlay whose marks it explains, hidden with it; `None` for marks
    /// that are always drawn.
    pub overlay: Option<Overlay>,
}

/// A plot's state-dependent content.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotScene {
    /// A text description with the live values, for readers who cannot see the plot.
    pub description: String,
    /// The frame, grid, ticks and axis labels, drawn first. Shared: they depend only on the
    /// plot's range, which most updates leave as it was.
    pub axes: Rc<[Mark]>,
    /// The marks of the data, drawn over the axes.
    pub marks: Vec<Mark>,
    /// The plotted values as table rows, a header cell then one cell per
    /// column of [`PlotSpec::table_columns`]; always the same number of rows.
    pub table: Vec<Vec<String>>,
}

impl PlotScene {
    /// Every mark in drawing order, the axes first: always the same keys in the same order.
    pub fn all_marks(&self) -> impl Iterator<Item = &Mark> {
        self.axes.iter().chain(&self.marks)
    }
}

/// What never changes about a plot, and how to draw its scene.
#[derive(Clone, Copy, Debug)]
pub struct PlotSpec {
    /// Stable name, used in the embed attribute that shows or hides the plot.
    pub key: &'static str,
    /// The plot's title, with its unit.
    pub title: &'static str,
    /// The legend entries.
    pub legend: &'static [LegendEntry],
    /// Column headings of the plot's data table, the first over the row headers.
    pub table_columns: &'static [&'static str],
    /// Draws the plot for a state.
    pub scene: fn(&Analysis) -> Rc<PlotScene>,
}

/// Every plot, in display order.
pub static PLOTS: [PlotSpec; 3] = [arm::SPEC, velocity::SPEC, convergence::SPEC];

/// A table row for a point or vector: its name, then x and y to three decimals.
pub(crate) fn point_row(label: &str, point: kinematics::DVec2) -> Vec<String> {
    use kinematics::format::fixed;
    vec![label.to_owned(), fixed(point.x, 3), fixed(point.y, 3)]
}

/// A coordinate in SVG user units, two decimals (a hundredth of a pixel or so).
pub(crate) fn px(value: f64) -> String {
    kinematics::format::fixed(value, 2)
}
