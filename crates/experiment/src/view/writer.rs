//! The DOM edits of one update: each value of the walk compared with what was last written at
//! its position, and only the changed ones packed, in order, into one string for the page's one
//! apply function.
//!
//! The packing: records joined by U+0001; in a record the slot number, the operation and the
//! value, joined by U+0002. The operation is `t` (text), `v` (a field's value), `a` + a name
//! (set that attribute), `r` + a name (remove it) or `s` + a name (set that style property).
//! Values never hold either separator: text from outside goes through
//! [`crate::spec::shorten`], and anything else is the view model's own.

use std::rc::Rc;

use super::outputs::{Outputs, Property, prerendered};
use super::plot::PlotScene;
use super::slots::Slot;
use crate::spec::PlotKey;

/// The edits of one update, packed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Edits {
    packed: String,
    count: usize,
}

/// Room for the largest batch, every value of a widget with every part (about 14 KB), and the
/// share snippets; taken once, so the buffer never grows during a session.
const EDITS_ROOM: usize = 32 * 1024;

impl Default for Edits {
    fn default() -> Edits {
        Edits {
            packed: String::with_capacity(EDITS_ROOM),
            count: 0,
        }
    }
}

impl Edits {
    /// The packed edits, for the page's apply function.
    pub fn as_str(&self) -> &str {
        &self.packed
    }

    /// How many edits there are.
    pub fn len(&self) -> usize {
        self.count
    }

    /// True when nothing is to be written.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Empties the buffer, keeping its room for the next update.
    pub fn clear(&mut self) {
        self.packed.clear();
        self.count = 0;
    }

    /// Adds one edit.
    pub fn push(&mut self, slot: Slot, property: Property, value: Option<&str>) {
        if self.count > 0 {
            self.packed.push('\u{1}');
        }
        self.count += 1;
        push_number(&mut self.packed, slot.index());
        self.packed.push('\u{2}');
        match (property, value) {
            (Property::Text, _) => self.packed.push('t'),
            (Property::Value, _) => self.packed.push('v'),
            (Property::Attribute(name), Some(_)) => {
                self.packed.push('a');
                self.packed.push_str(name);
            }
            (Property::Attribute(name), None) => {
                self.packed.push('r');
                self.packed.push_str(name);
            }
            (Property::Style(name), _) => {
                self.packed.push('s');
                self.packed.push_str(name);
            }
        }
        self.packed.push('\u{2}');
        for character in value.unwrap_or("").chars() {
            // A separator in a value would split its record; none should ever arrive here.
            self.packed.push(if matches!(character, '\u{1}' | '\u{2}') {
                char::REPLACEMENT_CHARACTER
            } else {
                character
            });
        }
    }

    /// The edits unpacked, for tests and tools: (slot, operation, value).
    pub fn unpacked(&self) -> Vec<(u16, &str, &str)> {
        if self.count == 0 {
            return Vec::new();
        }
        self.packed
            .split('\u{1}')
            .filter_map(|record| {
                let mut fields = record.splitn(3, '\u{2}');
                let slot = fields.next()?.parse().ok()?;
                Some((slot, fields.next()?, fields.next()?))
            })
            .collect()
    }
}

fn push_number(out: &mut String, mut number: u16) {
    let mut digits = [0u8; 5];
    let mut count = 0;
    loop {
        digits[count] = b'0' + (number % 10) as u8;
        count += 1;
        number /= 10;
        if number == 0 {
            break;
        }
    }
    for &digit in digits[..count].iter().rev() {
        out.push(char::from(digit));
    }
}

/// What is on the page at one position of the walk.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Written {
    /// Not known: the next value is written whatever it is.
    Unknown,
    /// This value, or for an attribute `None` when it is absent.
    Is(Option<String>),
}

/// What was last written, position by position: the values before the plots, each plot's, and
/// the plots' descriptions.
#[derive(Clone, Debug, Default)]
pub struct WrittenValues {
    general: Vec<(u16, Written)>,
    plots: [PlotWritten; 4],
    descriptions: Vec<(u16, Written)>,
}

/// Which run of positions a writer is in.
#[derive(Clone, Copy, Debug)]
enum Group {
    General,
    Plot(PlotKey),
    Descriptions,
}

#[derive(Clone, Debug, Default)]
struct PlotWritten {
    scene: Option<Rc<PlotScene>>,
    values: Vec<(u16, Written)>,
}

impl WrittenValues {
    /// Forgets everything, so that the next update writes every value.
    pub fn forget(&mut self) {
        *self = WrittenValues::default();
    }

    /// Forgets what was written to one element, so that the next update writes its values
    /// even where they read as before (a field whose edit was refused).
    pub fn forget_slot(&mut self, slot: Slot) {
        let index = slot.index();
        for (at, written) in &mut self.general {
            if *at == index {
                *written = Written::Unknown;
            }
        }
    }
}

/// Compares the walk with what was written and packs the differences into `edits`; or, when
/// priming, records the walk as what the markup already shows.
#[derive(Debug)]
pub struct DiffWriter<'a> {
    written: &'a mut WrittenValues,
    edits: &'a mut Edits,
    priming: bool,
    group: Group,
    cursor: usize,
}

impl<'a> DiffWriter<'a> {
    /// A writer that packs what changed into `edits`.
    pub fn new(written: &'a mut WrittenValues, edits: &'a mut Edits) -> DiffWriter<'a> {
        DiffWriter {
            written,
            edits,
            priming: false,
            group: Group::General,
            cursor: 0,
        }
    }

    /// A writer that only records what rendered markup shows, for the walk of the state it was
    /// rendered in.
    pub fn priming(written: &'a mut WrittenValues, edits: &'a mut Edits) -> DiffWriter<'a> {
        written.forget();
        DiffWriter {
            priming: true,
            ..DiffWriter::new(written, edits)
        }
    }

    fn position(&mut self, slot: Option<u16>) -> &mut Written {
        let values = match self.group {
            Group::General => &mut self.written.general,
            Group::Plot(plot) => &mut self.written.plots[plot.index()].values,
            Group::Descriptions => &mut self.written.descriptions,
        };
        if values.len() <= self.cursor {
            values.resize(self.cursor + 1, (u16::MAX, Written::Unknown));
        }
        let at = self.cursor;
        self.cursor += 1;
        let (at_slot, written) = &mut values[at];
        if let Some(slot) = slot {
            *at_slot = slot;
        }
        written
    }
}

impl Outputs for DiffWriter<'_> {
    fn put(&mut self, slot: Slot, property: Property, value: Option<&str>) {
        let priming = self.priming;
        let position = self.position(Some(slot.index()));
        if priming {
            *position = if prerendered(slot, property) {
                Written::Is(value.map(str::to_owned))
            } else {
                Written::Unknown
            };
            return;
        }
        let same = matches!(position, Written::Is(written) if written.as_deref() == value);
        if !same {
            // The old text's room is reused, so that a long session does not churn the heap.
            match (&mut *position, value) {
                (Written::Is(Some(written)), Some(value)) => {
                    written.clear();
                    written.push_str(value);
                }
                (position, value) => *position = Written::Is(value.map(str::to_owned)),
            }
            self.edits.push(slot, property, value);
        }
    }

    fn keep(&mut self) {
        self.position(None);
    }

    fn plot(&mut self, plot: PlotKey, scene: &Rc<PlotScene>) -> bool {
        let written = &mut self.written.plots[plot.index()];
        if !self.priming
            && written
                .scene
                .as_ref()
                .is_some_and(|last| Rc::ptr_eq(last, scene))
        {
            return false;
        }
        written.scene = Some(Rc::clone(scene));
        self.group = Group::Plot(plot);
        self.cursor = 0;
        true
    }

    fn descriptions(&mut self) {
        self.group = Group::Descriptions;
        self.cursor = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_changes_are_packed() {
        let mut written = WrittenValues::default();
        let mut edits = Edits::default();
        let mut writer = DiffWriter::new(&mut written, &mut edits);
        writer.put(Slot::Status, Property::Text, Some("a"));
        writer.put(Slot::Status, Property::Attribute("hidden"), None);
        assert_eq!(edits.unpacked(), [(6, "t", "a"), (6, "rhidden", "")]);
        edits.clear();
        let mut writer = DiffWriter::new(&mut written, &mut edits);
        writer.put(Slot::Status, Property::Text, Some("a"));
        writer.put(Slot::Status, Property::Attribute("hidden"), Some(""));
        assert_eq!(edits.unpacked(), [(6, "ahidden", "")]);
    }

    #[test]
    fn primed_values_are_not_written_again_but_styles_are() {
        let mut written = WrittenValues::default();
        let mut edits = Edits::default();
        let mut writer = DiffWriter::priming(&mut written, &mut edits);
        writer.put(Slot::Status, Property::Text, Some("a"));
        writer.put(Slot::Status, Property::Style("left"), Some("1%"));
        assert!(edits.is_empty());
        let mut writer = DiffWriter::new(&mut written, &mut edits);
        writer.put(Slot::Status, Property::Text, Some("a"));
        writer.put(Slot::Status, Property::Style("left"), Some("1%"));
        assert_eq!(edits.unpacked(), [(6, "sleft", "1%")]);
    }

    #[test]
    fn separators_in_values_cannot_split_a_record() {
        let mut edits = Edits::default();
        edits.push(Slot::Notice, Property::Text, Some("x\u{1}y\u{2}z"));
        assert_eq!(edits.unpacked(), [(0, "t", "x\u{FFFD}y\u{FFFD}z")]);
    }
}
