//! Build options.

/// Options for [`crate::Diagram::build`]. `Options::default()` suits molecular inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Edge length of a spatial-grid cell, in the input's length unit; `0.0` picks one from the
    /// ball density (about two balls per cell).
    pub grid_cell: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options { grid_cell: 0.0 }
    }
}
