//! What the view draws besides the five controls: which overlays an embedder
//! switched on, and how far through the step the motion control has moved
//! the arm.

use kinematics::format::fixed;

use crate::controls::{ControlId, Controls};
use crate::manipulation::Manipulation;

/// An optional layer drawn over a plot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Overlay {
    /// The velocity ellipse at the tip, on the arm plot.
    Ellipse,
    /// At rank 1, the line every velocity lies on and the null-space rates, on
    /// the velocity plot.
    NullSpace,
    /// The exact tip path and the linear path over the step, and the arm moved
    /// to the time the motion control shows.
    Motion,
}

impl Overlay {
    /// Every overlay, in the order of the `overlays` attribute's documentation.
    pub const ALL: [Overlay; 3] = [Overlay::Ellipse, Overlay::NullSpace, Overlay::Motion];

    /// The name used in the `overlays` attribute.
    pub fn key(self) -> &'static str {
        match self {
            Overlay::Ellipse => "ellipse",
            Overlay::NullSpace => "null-space",
            Overlay::Motion => "motion",
        }
    }
}

/// Which overlays are drawn. All are, unless an embedder lists fewer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Overlays {
    shown: [bool; 3],
}

impl Default for Overlays {
    fn default() -> Overlays {
        Overlays::ALL
    }
}

impl Overlays {
    /// Every overlay.
    pub const ALL: Overlays = Overlays { shown: [true; 3] };
    /// No overlay.
    pub const NONE: Overlays = Overlays { shown: [false; 3] };

    /// True when `overlay` is drawn.
    pub fn contains(self, overlay: Overlay) -> bool {
        self.shown[overlay as usize]
    }

    /// These overlays with one switched on or off.
    pub fn with(mut self, overlay: Overlay, shown: bool) -> Overlays {
        self.shown[overlay as usize] = shown;
        self
    }

    /// The overlays an attribute value lists, separated by spaces or commas:
    /// `"ellipse motion"`, `"none"`, `"all"`. Names it does not know are
    /// ignored, as the `plots` attribute ignores unknown plots.
    pub fn from_list(list: &str) -> Overlays {
        let mut overlays = Overlays::NONE;
        for word in list.split([' ', ',', '\t', '\n']).map(str::trim) {
            if word == "all" {
                overlays = Overlays::ALL;
            }
            if let Some(overlay) = Overlay::ALL
                .into_iter()
                .find(|overlay| overlay.key() == word)
            {
                overlays = overlays.with(overlay, true);
            }
        }
        overlays
    }
}

/// Everything the view needs beyond the controls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewOptions {
    /// The overlays to draw.
    pub overlays: Overlays,
    /// The interactions, the link lengths, the loss target and any requested velocity.
    pub manipulation: Manipulation,
    motion_fraction: f64,
}

impl Default for ViewOptions {
    fn default() -> ViewOptions {
        ViewOptions {
            overlays: Overlays::ALL,
            manipulation: Manipulation::default(),
            motion_fraction: 0.0,
        }
    }
}

impl ViewOptions {
    /// Options with these overlays and the arm at the start of the step.
    pub fn with_overlays(overlays: Overlays) -> ViewOptions {
        ViewOptions {
            overlays,
            ..ViewOptions::default()
        }
    }

    /// These options with the arm moved `fraction` of the way through the step
    /// (0 at the start, 1 at the end). Values outside 0 … 1 are clamped and NaN
    /// counts as 0.
    pub fn with_motion_fraction(mut self, fraction: f64) -> ViewOptions {
        // Not `f64::clamp`: its panic message would pull float formatting into
        // the module. Comparisons with NaN are false, so NaN lands on 0.
        self.motion_fraction = if fraction > 1.0 {
            1.0
        } else if fraction > 0.0 {
            fraction
        } else {
            0.0
        };
        self
    }

    /// How far through the step the arm is drawn, 0 … 1. Always 0 when the
    /// motion overlay is off.
    pub fn motion_fraction(&self) -> f64 {
        if self.overlays.contains(Overlay::Motion) {
            self.motion_fraction
        } else {
            0.0
        }
    }
}

/// What the motion control shows beside itself: "0.10 s of 0.20 s".
pub fn motion_time_text(controls: &Controls, fraction: f64) -> String {
    let [time, duration] = motion_times(controls, fraction);
    format!("{time} s of {duration} s")
}

/// What the motion control's slider says to assistive technology, units
/// spelled out as the other sliders do: "0.10 seconds of 0.20 seconds".
pub fn motion_time_spoken(controls: &Controls, fraction: f64) -> String {
    let [time, duration] = motion_times(controls, fraction);
    format!("{time} seconds of {duration} seconds")
}

/// The time into the step and the step's duration, two decimals each.
fn motion_times(controls: &Controls, fraction: f64) -> [String; 2] {
    let duration = controls.get(ControlId::Duration);
    let options = ViewOptions::default().with_motion_fraction(fraction);
    [
        fixed(options.motion_fraction() * duration, 2),
        fixed(duration, 2),
    ]
}
