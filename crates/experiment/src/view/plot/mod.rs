//! Plots as plain data: each plot is a fixed list of SVG marks whose attributes change with
//! the state, so the page's elements are rendered once and then only their attributes and text
//! are updated. Each plot's module owns all of its marks, the interactions' ones included.
//!
//! Adding a plot means adding a module with a [`PlotSpec`], a key in [`PlotKey`] and a line in
//! [`scene`]; the markup, the widget and the snapshots handle any plot.

pub mod arm;
pub mod axes;
pub mod convergence;
pub mod detail;
pub mod log_axes;
pub mod path;
pub mod svg;
pub mod velocity;

use std::rc::Rc;

use kinematics::format::FixedText;

use crate::analysis::Analysis;
use crate::spec::{Overlay, PlotKey};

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

/// A text a plot shows: the value of one of a mark's attributes, or a cell of its data table.
/// Numbers are held inline, not on the heap: an update formats some hundreds of them, and most
/// are only compared with the last update's.
#[derive(Clone, PartialEq)]
pub enum PlotText {
    /// A constant, such as the 0 of a hidden mark's geometry.
    Static(&'static str),
    /// A number as [`px`] formats it.
    Number(FixedText),
    /// Any other text: path data, point lists, a cell with words around its number.
    Text(String),
}

impl PlotText {
    /// The attribute's text.
    pub fn as_str(&self) -> &str {
        match self {
            PlotText::Static(text) => text,
            PlotText::Number(number) => number.as_str(),
            PlotText::Text(text) => text,
        }
    }
}

impl std::ops::Deref for PlotText {
    type Target = str;
    fn deref(&self) -> &str {
        self.as_str()
    }
}

impl std::fmt::Display for PlotText {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(self.as_str())
    }
}

impl std::fmt::Debug for PlotText {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Debug::fmt(self.as_str(), formatter)
    }
}

impl From<String> for PlotText {
    fn from(text: String) -> PlotText {
        PlotText::Text(text)
    }
}

impl From<FixedText> for PlotText {
    fn from(number: FixedText) -> PlotText {
        PlotText::Number(number)
    }
}

/// One SVG element of a plot. A plot always has the same marks in the same
/// order with the same attribute names; only values, text and visibility change.
#[derive(Clone, Debug, PartialEq)]
pub struct Mark {
    /// Stable name, unique in its plot (`tip`, `sum-head`, `x-tick-3`, …). Only the markup
    /// writes it, so the module, built without the `markup` feature, holds no names.
    #[cfg(feature = "markup")]
    pub key: &'static str,
    /// Element kind.
    pub tag: Tag,
    /// CSS class that gives the mark its colour, dash and shape; only the markup writes it.
    #[cfg(feature = "markup")]
    pub class: &'static str,
    /// The values of its tag's geometry attributes, in [`Tag::geometry`] order, then a text
    /// mark's text; none while hidden (see [`Mark::attrs`]). Numbers cost no allocation of
    /// their own. One list for both keeps the mark small: a plot's marks are moved as they are
    /// gathered.
    geometry: Vec<PlotText>,
    /// False when the mark has nothing to show (a zero vector, an unused tick).
    pub visible: bool,
}

/// A mark's key or class. Only the markup writes names, so without the `markup` feature a name
/// holds nothing: its text is dropped where it is written, and the module carries no names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Name {
    #[cfg(feature = "markup")]
    text: &'static str,
}

impl Name {
    /// The name with this text.
    // Always inlined, so that without the markup the text is dead where it is written.
    #[inline(always)]
    pub const fn new(text: &'static str) -> Name {
        #[cfg(not(feature = "markup"))]
        let _ = text;
        Name {
            #[cfg(feature = "markup")]
            text,
        }
    }

    /// The name's text.
    #[cfg(feature = "markup")]
    pub const fn as_str(self) -> &'static str {
        self.text
    }
}

impl From<&'static str> for Name {
    #[inline(always)]
    fn from(text: &'static str) -> Name {
        Name::new(text)
    }
}

impl Mark {
    /// A visible mark with no text.
    // The names are taken here, inlined, so that the module, which holds none, is passed none.
    #[inline(always)]
    pub fn new(key: impl Into<Name>, tag: Tag, class: impl Into<Name>) -> Mark {
        Mark::from_names(key.into(), tag, class.into())
    }

    // Out of line: inlined, it is a dozen stores at each of its call sites.
    #[inline(never)]
    fn from_names(key: Name, tag: Tag, class: Name) -> Mark {
        #[cfg(not(feature = "markup"))]
        let _ = (key, class);
        Mark {
            #[cfg(feature = "markup")]
            key: key.as_str(),
            tag,
            #[cfg(feature = "markup")]
            class: class.as_str(),
            // Set once, at its exact size; a mark that stays hidden allocates nothing.
            geometry: Vec::new(),
            visible: true,
        }
    }

    /// What debug checks call the mark: its key, or its tag where names are not kept.
    fn name(&self) -> &'static str {
        #[cfg(feature = "markup")]
        return self.key;
        #[cfg(not(feature = "markup"))]
        return self.tag.name();
    }

    /// The mark at these coordinates in SVG user units, one for each of its tag's geometry
    /// attributes in order (`x1, y1, x2, y2` for a line, `cx, cy, r` for a circle, …), each
    /// written with two decimals.
    // One call per mark, out of line: call sites only gather their numbers, where building the
    // attributes one by one at each of the plots' fifty call sites made up a large part of the
    // module's code.
    #[inline(never)]
    pub fn at(mut self, coordinates: &[f64]) -> Mark {
        debug_assert_eq!(
            coordinates.len(),
            self.tag.geometry().len(),
            "{} given the wrong number of coordinates",
            self.name()
        );
        // A text mark's text comes next, into the room left for it.
        let room = coordinates.len() + usize::from(self.tag == Tag::Text);
        self.geometry = Vec::with_capacity(room);
        self.geometry
            .extend(coordinates.iter().map(|&value| PlotText::Number(px(value))));
        self
    }

    /// The mark drawn by this path data (a [`Tag::Path`]) or point list (a [`Tag::Polygon`]).
    #[inline(never)]
    pub fn drawn(mut self, data: String) -> Mark {
        debug_assert!(
            matches!(self.tag, Tag::Path | Tag::Polygon),
            "{} is not drawn by path data",
            self.name()
        );
        self.geometry = vec![PlotText::Text(data)];
        self
    }

    /// The text mark, placed with [`Mark::at`], with its text set.
    pub fn with_text(mut self, text: String) -> Mark {
        debug_assert!(
            self.tag == Tag::Text && self.geometry.len() == self.tag.geometry().len(),
            "{} given text before its place",
            self.name()
        );
        self.geometry.push(PlotText::Text(text));
        self
    }

    /// The text of a text mark; empty for other marks, and while hidden.
    pub fn text(&self) -> &str {
        self.geometry
            .get(self.tag.geometry().len())
            .map_or("", PlotText::as_str)
    }

    /// The mark shown, or hidden with its geometry at 0 and no text (see [`Mark::when`]).
    pub fn shown(self, visible: bool) -> Mark {
        if visible { self } else { self.blank() }
    }

    /// The mark drawn by `draw` when `shown`; otherwise hidden, with no text and its tag's
    /// geometry at 0 as [`Mark::attrs`] reads it. Marks that are off (most of the overlays' and
    /// interactions' marks, most of the time) then cost no formatting and no allocation, keep
    /// their attribute names, and read the same in every state.
    pub fn when(self, shown: bool, draw: impl FnOnce(Mark) -> Mark) -> Mark {
        if shown { draw(self) } else { self.blank() }
    }

    // Kept out of line: `when` is instantiated once per call site, this once.
    #[inline(never)]
    fn blank(mut self) -> Mark {
        self.geometry.clear();
        Mark {
            visible: false,
            ..self
        }
    }

    /// The mark's attributes in order: its tag's geometry with the values it was given, or,
    /// while hidden, at 0 (empty for path data and point lists), which it does not hold.
    /// Browsers log an error for an empty length, hence the 0.
    pub fn attrs(&self) -> impl Iterator<Item = (&'static str, &PlotText)> + '_ {
        static ZERO: PlotText = PlotText::Static("0");
        static EMPTY: PlotText = PlotText::Static("");
        // Only `Mark::blank` hides a mark, and it drops what the mark held; a shown mark was
        // given all of its geometry.
        debug_assert!(
            self.visible || self.geometry.is_empty(),
            "{} hidden with attributes",
            self.name()
        );
        debug_assert!(
            !self.visible || self.geometry.len() >= self.tag.geometry().len(),
            "{} shown without all of its geometry",
            self.name()
        );
        let blank = if matches!(self.tag, Tag::Path | Tag::Polygon) {
            &EMPTY
        } else {
            &ZERO
        };
        self.tag
            .geometry()
            .iter()
            .enumerate()
            .map(move |(index, &name)| (name, self.geometry.get(index).unwrap_or(blank)))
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

/// The linear prediction's square, explained the same way wherever it is drawn.
pub(crate) const LINEAR_ENTRY: LegendEntry = LegendEntry {
    class: "mark-linear",
    label: "Linear prediction f(q) + JΔq",
    swatch: Swatch::OpenSquare,
    overlay: None,
};

/// The exact step's square, explained the same way wherever it is drawn.
pub(crate) const EXACT_ENTRY: LegendEntry = LegendEntry {
    class: "mark-exact",
    label: "Exact step f(q + Δq)",
    swatch: Swatch::FilledSquare,
    overlay: None,
};

/// A plot's state-dependent content.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotScene {
    /// The frame, grid, ticks and axis labels, drawn first. Shared: they depend only on the
    /// plot's range, which most updates leave as it was.
    pub axes: Rc<[Mark]>,
    /// The marks of the data, drawn over the axes.
    pub marks: Vec<Mark>,
    /// The plotted values as the cells of a table, row by row: each row is a header cell then a
    /// cell for each further column of [`PlotSpec::table_columns`]; always the same number of
    /// rows. One list rather than one per row: a row would be an allocation of its own.
    pub table: Vec<PlotText>,
}

impl PlotScene {
    /// Every mark in drawing order, the axes first: always the same keys in the same order.
    pub fn all_marks(&self) -> impl Iterator<Item = &Mark> {
        self.axes.iter().chain(&self.marks)
    }
}

/// What never changes about a plot: its texts. Only the markup reads them, so they stay out of
/// the module, which only updates values.
#[derive(Clone, Copy, Debug)]
pub struct PlotSpec {
    /// Which plot this is.
    pub key: PlotKey,
    /// The plot's title, with its unit.
    pub title: &'static str,
    /// The legend entries.
    pub legend: &'static [LegendEntry],
    /// Column headings of the plot's data table, the first over the row headers.
    pub table_columns: &'static [&'static str],
    /// The number of marks (axes first) the plot always has.
    pub marks: usize,
    /// The number of rows of its data table.
    pub table_rows: usize,
}

/// Every plot's spec, in display order.
pub static PLOTS: [PlotSpec; 4] = [arm::SPEC, velocity::SPEC, convergence::SPEC, detail::SPEC];

impl PlotKey {
    /// This plot's texts.
    pub fn spec(self) -> &'static PlotSpec {
        &PLOTS[self.index()]
    }
}

/// The number of marks of each plot, axes included, in [`PlotKey::ALL`] order.
pub const MARK_COUNTS: [usize; 4] = [
    arm::MARKS,
    velocity::MARKS,
    convergence::MARKS,
    detail::MARKS,
];
/// The number of data-table cells of each plot, header cells included.
pub const TABLE_CELLS: [usize; 4] = [
    arm::TABLE_ROWS * 3,
    velocity::TABLE_ROWS * 3,
    convergence::TABLE_ROWS * 2,
    detail::TABLE_ROWS * 3,
];

/// Draws `plot` for a state.
pub fn scene(plot: PlotKey, analysis: &Analysis) -> Rc<PlotScene> {
    match plot {
        PlotKey::Arm => arm::scene(analysis),
        PlotKey::Velocity => velocity::scene(analysis),
        PlotKey::Convergence => convergence::scene(analysis),
        PlotKey::Detail => detail::scene(analysis),
    }
}

/// The text description of `plot` with the live values, for readers who cannot see it. Not
/// part of its scene: the page brings it up to date once a change has settled (see
/// [`crate::view::descriptions`]), not on every frame of a drag.
pub fn description(plot: PlotKey, analysis: &Analysis) -> String {
    match plot {
        PlotKey::Arm => arm::description(analysis),
        PlotKey::Velocity => velocity::description(analysis),
        PlotKey::Convergence => convergence::description(analysis),
        PlotKey::Detail => detail::description(analysis),
    }
}

/// A plot's table cells (see [`PlotScene::table`]) for rows of a name and a point: the name,
/// then x and y to `decimals` decimals. Cells are pushed one at a time: gathering a row in an
/// array and then moving it into the list cost more in copies than the row's allocation did.
pub(crate) fn point_table(
    rows: &[(&'static str, kinematics::DVec2)],
    decimals: u8,
) -> Vec<PlotText> {
    use kinematics::format::fixed_text;
    let mut cells = Vec::with_capacity(3 * rows.len());
    for &(label, point) in rows {
        cells.push(PlotText::Static(label));
        cells.push(PlotText::Number(fixed_text(point.x, decimals)));
        cells.push(PlotText::Number(fixed_text(point.y, decimals)));
    }
    cells
}

/// A vector is drawn unless both components read as 0.000.
pub(crate) fn is_drawn(vector: kinematics::DVec2) -> bool {
    vector.x.abs() >= 5e-4 || vector.y.abs() >= 5e-4
}

/// A coordinate in SVG user units, two decimals (a hundredth of a pixel or so).
pub(crate) fn px(value: f64) -> FixedText {
    kinematics::format::fixed_text(value, 2)
}

/// The number of legend entries of each plot, in [`PlotKey::ALL`] order.
pub const LEGEND_COUNTS: [usize; 4] = [
    arm::LEGEND.len(),
    velocity::LEGEND.len(),
    convergence::LEGEND.len(),
    detail::LEGEND.len(),
];

/// The overlay each legend entry belongs to, without its texts, so that the module can hide
/// an entry with its overlay without carrying the legend's labels.
pub const fn legend_overlays<const N: usize>(legend: &[LegendEntry]) -> [Option<Overlay>; N] {
    let mut overlays = [None; N];
    let mut index = 0;
    while index < N && index < legend.len() {
        overlays[index] = legend[index].overlay;
        index += 1;
    }
    overlays
}

/// The overlay of each legend entry of `plot`, in legend order.
pub fn legend_overlay(plot: PlotKey, entry: usize) -> Option<Overlay> {
    const ARM: [Option<Overlay>; LEGEND_COUNTS[0]] = legend_overlays(arm::LEGEND);
    const VELOCITY: [Option<Overlay>; LEGEND_COUNTS[1]] = legend_overlays(velocity::LEGEND);
    const CONVERGENCE: [Option<Overlay>; LEGEND_COUNTS[2]] = legend_overlays(convergence::LEGEND);
    const DETAIL: [Option<Overlay>; LEGEND_COUNTS[3]] = legend_overlays(detail::LEGEND);
    let overlays: &[Option<Overlay>] = match plot {
        PlotKey::Arm => &ARM,
        PlotKey::Velocity => &VELOCITY,
        PlotKey::Convergence => &CONVERGENCE,
        PlotKey::Detail => &DETAIL,
    };
    overlays.get(entry).copied().flatten()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn attributes(mark: &Mark) -> Vec<(&'static str, String)> {
        mark.attrs()
            .map(|(name, value)| (name, value.to_string()))
            .collect()
    }

    #[test]
    fn coordinates_take_their_tags_attribute_names_in_order() {
        let line = Mark::new("shaft", Tag::Line, "mark").at(&[1.0, -2.5, 3.004, 0.0]);
        assert_eq!(
            attributes(&line),
            [
                ("x1", "1.00"),
                ("y1", "-2.50"),
                ("x2", "3.00"),
                ("y2", "0.00")
            ]
            .map(|(name, value)| (name, value.to_owned()))
        );
        let circle = Mark::new("dot", Tag::Circle, "mark").at(&[10.0, 20.0, 5.5]);
        assert_eq!(
            attributes(&circle),
            [("cx", "10.00"), ("cy", "20.00"), ("r", "5.50")]
                .map(|(name, value)| (name, value.to_owned()))
        );
        let path = Mark::new("outline", Tag::Path, "mark").drawn("M0,0L1,1".to_owned());
        assert_eq!(attributes(&path), [("d", "M0,0L1,1".to_owned())]);
        assert_eq!(path.text(), "");
        let label = Mark::new("label", Tag::Text, "mark")
            .at(&[4.0, 8.0])
            .with_text("0.5".to_owned());
        assert_eq!(
            attributes(&label),
            [("x", "4.00"), ("y", "8.00")].map(|(name, value)| (name, value.to_owned()))
        );
        assert_eq!(label.text(), "0.5");
        assert_eq!(label.clone().shown(false).text(), "");
    }

    #[test]
    fn a_hidden_mark_reads_its_geometry_at_zero_and_holds_nothing() {
        let rect = Mark::new("box", Tag::Rect, "mark")
            .at(&[1.0, 2.0, 3.0, 4.0])
            .shown(false);
        assert!(!rect.visible);
        assert!(rect.geometry.is_empty());
        assert_eq!(
            attributes(&rect),
            ["x", "y", "width", "height"].map(|name| (name, "0".to_owned()))
        );
        let head = Mark::new("head", Tag::Polygon, "mark")
            .when(false, |mark| mark.drawn("1,1 2,2 3,1".to_owned()));
        assert_eq!(attributes(&head), [("points", String::new())]);
    }

    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "given the wrong number of coordinates")]
    fn too_few_coordinates_are_caught_in_debug_builds() {
        let _ = Mark::new("dot", Tag::Circle, "mark").at(&[1.0, 2.0]);
    }
}
