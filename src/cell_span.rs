//! The span of grid cells that a spatial box covers along one axis, clamped to the grid.
//!
//! `Grid::cells_within` runs for every end-vertex search, twice: once for the first phase's
//! box and once for the bounds of the arc. Finding each corner's cell (`Grid::cell_of`, a floor
//! clamped to ±2⁴⁰ and moved off the far boundary) and then clamping it to the grid cost about
//! 200 instructions a box, most of it the floor and its range tests; clamped first, the
//! coordinate needs neither, since truncation is the floor of a number that is not negative.
//! These give the very indices the two steps give, for every input (NaN included).

/// The first cell of the span along an axis with `dims` cells, for a box whose low corner is at
/// `v` cell edges from the grid's origin: `cell_of` then clamping to 0..=dims.
#[inline(always)]
pub(crate) fn first_cell(v: f64, dims: i64) -> i64 {
    // NaN and anything below zero: cell 0 (`cell_of` gives 0 for NaN, a negative index else).
    let q = v.max(0.0);
    let last = dims as f64;
    if q < last {
        q as i64
    } else if q == last {
        // A point on the far boundary belongs to the last cell.
        dims - 1
    } else {
        dims
    }
}

/// One past the last cell of the span, for a box whose high corner is at `v` cell edges from
/// the grid's origin: one past `cell_of`, clamped to 0..=dims.
#[inline(always)]
pub(crate) fn end_cell(v: f64, dims: i64) -> i64 {
    // Below zero (not -0.0, whose floor is 0), the corner's cell is -1 or lower: an empty span.
    if v < 0.0 {
        return 0;
    }
    // NaN: `cell_of` gives cell 0.
    let q = v.max(0.0);
    if q < dims as f64 {
        q as i64 + 1
    } else {
        dims
    }
}

/// The cell of a point at `v` cell edges from the grid's origin along an axis with `dims`
/// cells, clamped to the grid's cells 0..dims: `cell_of` then clamping to 0..=dims - 1.
#[inline(always)]
pub(crate) fn clamped_cell(v: f64, dims: i64) -> i64 {
    // NaN and anything below zero: cell 0; the far boundary and beyond: the last cell.
    let q = v.max(0.0);
    if q < dims as f64 {
        q as i64
    } else {
        dims - 1
    }
}
