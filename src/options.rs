//! Build options.

/// Options for [`crate::Diagram::build`]. `Options::default()` suits molecular inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Edge length of a spatial-grid cell, in the input's length unit; `0.0` picks one from the
    /// ball density (about two balls per cell).
    pub grid_cell: f64,
    /// Balls whose centres lie within this distance of each other and whose radii differ by no
    /// more than it are merged into one (`merge.rs`): the first of them in the lexicographic
    /// order of (x, y, z, r) is kept, and each other is reported as hidden, with
    /// [`crate::BallInfo::merged`] and `hidden_by` the ball kept, and takes part in nothing.
    /// For clusters of copies a few units in the last place apart (the symmetry expansion of a
    /// crystal structure), whose exact diagram lies below the resolution of doubles; `0.0`
    /// (the default) merges nothing (exact duplicates are hidden anyway), and so do negative and
    /// non-finite values, which the C API refuses. A build refused for a tie among copies
    /// names, in [`crate::Error::Degenerate`]'s detail, the value that merges every cluster of
    /// copies in the input.
    pub merge_within: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options { grid_cell: 0.0, merge_within: 0.0 }
    }
}
