//! Molecules as balls: reading PDB and mmCIF files (gzipped too) into atoms that keep their
//! identity, each with a ball whose radius comes from a named table.
//!
//! Behind the `molecule` feature (off by default), which brings in the pdbtbx reader.
//!
//! ```no_run
//! use evd::molecule::{self, Radii, ReadOptions, Table};
//! let m = molecule::read("1crn.pdb".as_ref(), &ReadOptions::default(), &Radii::table(Table::Bondi1964))?;
//! println!("{} atoms of model {}, first {}", m.atoms.len(), m.model, m.atoms[0].label());
//! let d = evd::Diagram::build(&m.balls(), &evd::Options::default());
//! # Ok::<(), molecule::Error>(())
//! ```
//!
//! What is kept (see [`ReadOptions`]): one model (the first by default); one position per
//! atom (the alternate location with the highest occupancy, the first on ties); no hydrogens
//! and no waters unless asked for; other `HETATM` records unless turned off. Atoms come in file
//! order.

mod altloc;
mod atom;
mod error;
mod format;
mod options;
pub mod radii;
mod reader;

use std::path::Path;

pub use atom::{is_water_residue, Atom};
pub use error::Error;
pub use format::{from_path as format_of, is_molecule, Format};
pub use options::ReadOptions;
pub use radii::{Fallbacks, Radii, Table, FALLBACK_RADIUS};

use crate::Ball;

/// A read structure: the kept atoms and how they were chosen.
#[derive(Clone, Debug, PartialEq)]
pub struct Molecule {
    /// The kept atoms, in file order, radii set.
    pub atoms: Vec<Atom>,
    /// The number of the model that was read.
    pub model: usize,
    /// What was dropped and which atoms got the fallback radius.
    pub report: Report,
}

/// Counts of what [`read`] dropped and of radius fallbacks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    /// Atoms of the model in the file, before any selection.
    pub atoms_in_model: usize,
    /// Alternate positions dropped (all but one per atom).
    pub alt_locs_dropped: usize,
    pub hydrogens_dropped: usize,
    pub waters_dropped: usize,
    /// `HETATM` records other than water and hydrogen dropped (`hetatm: false`).
    pub hetatm_dropped: usize,
    /// Atoms that got [`FALLBACK_RADIUS`], by element.
    pub fallbacks: Fallbacks,
    /// The radii's sources ([`Radii::description`]).
    pub radii: String,
}

impl Molecule {
    /// The atoms' balls, in the same order.
    pub fn balls(&self) -> Vec<Ball> {
        self.atoms.iter().map(|a| a.ball).collect()
    }
}

/// Reads a PDB or mmCIF file (format by extension: `.pdb`, `.cif`, `.mmcif`, each optionally
/// `.gz`), selects atoms by `options` and sets their radii from `radii`.
pub fn read(path: &Path, options: &ReadOptions, radii: &Radii) -> Result<Molecule, Error> {
    let model = reader::read_model(path, options.model)?;
    let mut report = Report {
        atoms_in_model: model.atoms.len(),
        radii: radii.description(),
        ..Report::default()
    };
    let (atoms, dropped) = altloc::pick_highest_occupancy(model.atoms);
    report.alt_locs_dropped = dropped;
    let mut atoms = select(atoms, options, &mut report);
    report.fallbacks = radii::assign(&mut atoms, radii);
    Ok(Molecule {
        atoms,
        model: model.model,
        report,
    })
}

/// Applies the hydrogen, water and hetero-atom filters, counting what each drops.
fn select(atoms: Vec<Atom>, options: &ReadOptions, report: &mut Report) -> Vec<Atom> {
    atoms
        .into_iter()
        .filter(|atom| {
            let keep = options.keeps(atom);
            if !keep {
                let counter = if atom.is_hydrogen() {
                    &mut report.hydrogens_dropped
                } else if atom.is_water() {
                    &mut report.waters_dropped
                } else {
                    &mut report.hetatm_dropped
                };
                *counter += 1;
            }
            keep
        })
        .collect()
}

#[cfg(test)]
mod tests;
