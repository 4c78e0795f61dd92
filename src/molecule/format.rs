//! Which reader a file name asks for, by its extension.

use std::path::Path;

/// A molecular file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// PDB (fixed columns).
    Pdb,
    /// PDBx/mmCIF.
    Mmcif,
}

/// The format of a file and whether it is gzipped, from its name: `.pdb`, `.cif`, `.mmcif`,
/// each optionally followed by `.gz`. `None` for anything else. Lowercase only, because
/// pdbtbx picks its gzip reader by the same lowercase names and would reject `.PDB.GZ`.
pub fn from_path(path: &Path) -> Option<(Format, bool)> {
    let name = path.file_name()?.to_str()?;
    let (stem, gzipped) = match name.strip_suffix(".gz") {
        Some(stem) => (stem, true),
        None => (name, false),
    };
    let format = if stem.ends_with(".pdb") {
        Format::Pdb
    } else if stem.ends_with(".cif") || stem.ends_with(".mmcif") {
        Format::Mmcif
    } else {
        return None;
    };
    Some((format, gzipped))
}

/// True when the file name asks for a molecule reader rather than the plain `x y z r` format.
pub fn is_molecule(path: &Path) -> bool {
    from_path(path).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extensions() {
        let f = |s: &str| from_path(Path::new(s));
        assert_eq!(f("a/1crn.pdb"), Some((Format::Pdb, false)));
        assert_eq!(f("1aon.pdb.gz"), Some((Format::Pdb, true)));
        assert_eq!(f("1AON.PDB.GZ"), None);
        assert_eq!(f("x.cif"), Some((Format::Mmcif, false)));
        assert_eq!(f("x.mmcif.gz"), Some((Format::Mmcif, true)));
        assert_eq!(f("x.xyzr"), None);
        assert_eq!(f("x.gz"), None);
        assert_eq!(f("pdb"), None);
    }
}
