//! The Jacobian experiment in the browser.
