//! One atom of a structure: who it is (chain, residue, name, ...) and its ball.

use crate::Ball;

/// Residue names read as water: the PDB's `HOH` and `DOD` (heavy water) and the common
/// names of simulation packages.
const WATER_NAMES: [&str; 6] = ["HOH", "DOD", "WAT", "H2O", "SOL", "TIP3"];

/// An atom as read from a PDB or mmCIF file, with the ball that stands for it.
///
/// Text fields are trimmed; a field the file leaves blank is the empty string.
#[derive(Clone, Debug, PartialEq)]
pub struct Atom {
    /// Atom serial number (`ATOM`/`HETATM` columns 7–11, mmCIF `_atom_site.id`).
    pub serial: usize,
    /// Chain identifier (mmCIF: `auth_asym_id`, as in the PDB format).
    pub chain: String,
    /// Residue (component) name, e.g. `ALA`, `HOH`, `HEM`.
    pub residue_name: String,
    /// Residue sequence number (mmCIF: `auth_seq_id`).
    pub residue_number: isize,
    /// Insertion code, usually empty.
    pub insertion_code: String,
    /// Atom name, e.g. `CA`, `O5'`.
    pub name: String,
    /// Element symbol (`C`, `Fe`); empty when the file gives none and pdbtbx cannot tell it
    /// from the atom name.
    pub element: String,
    /// Alternate location indicator of the conformer that was kept; empty if none.
    pub alt_loc: String,
    /// True for `HETATM` records (mmCIF `group_PDB`).
    pub hetero: bool,
    /// Occupancy as read (1.0 where the file gives none).
    pub occupancy: f64,
    /// Centre (Å) and radius (Å, from the radii table in use).
    pub ball: Ball,
}

impl Atom {
    /// `chain:RESNUM[icode]:atom`, e.g. `A:ALA12:CA` or `B:GLY100A:N`: short and free of
    /// whitespace, so it can stand in for a ball index in whitespace-separated output.
    pub fn label(&self) -> String {
        format!(
            "{}:{}{}{}:{}",
            self.chain, self.residue_name, self.residue_number, self.insertion_code, self.name
        )
    }

    /// A water molecule's atom, by residue name (see [`is_water_residue`]).
    pub fn is_water(&self) -> bool {
        is_water_residue(&self.residue_name)
    }

    /// A hydrogen, by element. pdbtbx knows no element `D`, so deuterium atoms come with an
    /// empty element and are not counted here.
    pub fn is_hydrogen(&self) -> bool {
        self.element.eq_ignore_ascii_case("H")
    }
}

/// True for residue names read as water: `HOH`, `DOD`, `WAT`, `H2O`, `SOL`, `TIP3`.
pub fn is_water_residue(name: &str) -> bool {
    WATER_NAMES.iter().any(|w| name.eq_ignore_ascii_case(w))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn atom(chain: &str, res: &str, num: isize, icode: &str, name: &str) -> Atom {
        Atom {
            serial: 1,
            chain: chain.into(),
            residue_name: res.into(),
            residue_number: num,
            insertion_code: icode.into(),
            name: name.into(),
            element: "C".into(),
            alt_loc: String::new(),
            hetero: false,
            occupancy: 1.0,
            ball: Ball::new([0.0; 3], 1.7),
        }
    }

    #[test]
    fn labels() {
        assert_eq!(atom("A", "ALA", 12, "", "CA").label(), "A:ALA12:CA");
        assert_eq!(atom("B", "GLY", -3, "A", "N").label(), "B:GLY-3A:N");
    }

    #[test]
    fn water_and_hydrogen() {
        assert!(atom("A", "HOH", 1, "", "O").is_water());
        assert!(atom("A", "wat", 1, "", "O").is_water());
        assert!(!atom("A", "HOX", 1, "", "O").is_water());
        let mut h = atom("A", "ALA", 1, "", "HA");
        assert!(!h.is_hydrogen());
        h.element = "H".into();
        assert!(h.is_hydrogen());
    }
}
