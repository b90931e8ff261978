//! The view model of the Jacobian experiment.
