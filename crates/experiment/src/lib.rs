//! The view model of the Jacobian experiment: from the five control values to
//! everything the page shows, as plain data in screen terms.
//!
//! Nothing here touches the DOM; the widget crate copies these values into
//! elements it built once. See ARCHITECTURE.md.
//!
//! ```
//! use experiment::{Controls, view};
//! let scene = view(&Controls::default())?;
//! assert_eq!(scene.readout("velocity"), Some("(0.000, 0.500)"));
//! assert_eq!(scene.readout("error"), Some("0.004999"));
//! # Ok::<(), kinematics::InputError>(())
//! ```

use std::rc::Rc;

mod analysis;
mod controls;
pub mod exercise;
pub mod manipulation;
mod manipulation_view;
mod memo;
mod options;
pub mod plot;
mod preset;
mod readouts;
pub mod share;
mod static_page;

pub use analysis::{
    Analysis, CURVE_POINTS, Convergence, Motion, PATH_POINTS, analyse, analyse_with,
    curve_durations,
};
pub use controls::{
    CONTROLS, ControlId, ControlSpec, Controls, Notice, ParseProblem, parse_number, query_pairs,
};
pub use manipulation::{Interaction, Interactions, Manipulation, SETTINGS, SettingId, SettingSpec};
pub use manipulation_view::{
    HANDLES, HandleView, MANIPULATION_READOUTS, ManipulationAnalysis, ManipulationScene,
    manipulation_scene,
};
pub use options::{Overlay, Overlays, ViewOptions, motion_time_spoken, motion_time_text};
pub use plot::{PLOTS, PlotScene, PlotSpec};
pub use preset::Preset;
pub use readouts::{
    READOUT_KEYS, Readout, announcement, jacobian_cells, rank_text, readouts, status_sentence,
};
pub use share::Share;
pub use static_page::render_static;

/// Everything the experiment shows for one state.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The Jacobian entries: rows x, y; columns q₁, q₂.
    pub jacobian: [[String; 2]; 2],
    /// The readouts, in [`READOUT_KEYS`] order.
    pub readouts: Vec<Readout>,
    /// What the state means, in a sentence or two.
    pub status: String,
    /// The short summary a live region announces.
    pub announcement: String,
    /// One scene per entry of [`PLOTS`], in the same order.
    /// Shared: a plot that depends only on what did not change is the very same scene.
    pub plots: Vec<Rc<PlotScene>>,
    /// The readouts, notes and handle labels of the interactions.
    pub manipulation: ManipulationScene,
}

impl Scene {
    /// The formatted value of the readout with this key.
    pub fn readout(&self, key: &str) -> Option<&str> {
        self.readouts
            .iter()
            .find(|readout| readout.key == key)
            .map(|readout| readout.value.as_str())
    }
}

/// The whole scene for `controls`, with every overlay and the arm at the
/// start of the step.
pub fn view(controls: &Controls) -> Result<Scene, kinematics::InputError> {
    view_with(controls, &ViewOptions::default())
}

/// The whole scene for `controls` with the overlays and motion time of `options`.
pub fn view_with(
    controls: &Controls,
    options: &ViewOptions,
) -> Result<Scene, kinematics::InputError> {
    let analysis = analyse_with(controls, options)?;
    Ok(Scene {
        jacobian: jacobian_cells(&analysis),
        readouts: readouts(&analysis),
        status: status_sentence(&analysis),
        announcement: announcement(&analysis),
        plots: PLOTS.iter().map(|spec| (spec.scene)(&analysis)).collect(),
        manipulation: manipulation_scene(&analysis),
    })
}
