//! What to keep of a structure: which model, hydrogens, waters, other hetero atoms.

/// Selection options of [`read`](super::read). The defaults suit a Voronoi diagram of a
/// protein's heavy atoms: the first model, no hydrogens, no waters, other `HETATM` records
/// (ligands, ions, cofactors) kept.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReadOptions {
    /// The model to read, by its number in the file (`MODEL` record, mmCIF
    /// `pdbx_PDB_model_num`); `None` reads the first model.
    pub model: Option<usize>,
    /// Keep hydrogen atoms (default false).
    pub hydrogens: bool,
    /// Keep water molecules (default false); see [`is_water_residue`](super::is_water_residue).
    pub waters: bool,
    /// Keep `HETATM` records other than water (default true).
    pub hetatm: bool,
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions {
            model: None,
            hydrogens: false,
            waters: false,
            hetatm: true,
        }
    }
}

impl ReadOptions {
    /// Whether an atom passes the hydrogen, water and hetero-atom filters.
    pub fn keeps(&self, atom: &super::Atom) -> bool {
        if atom.is_hydrogen() {
            return self.hydrogens;
        }
        if atom.is_water() {
            // Waters are HETATM records in PDB files, but they have their own switch.
            return self.waters;
        }
        !atom.hetero || self.hetatm
    }
}
