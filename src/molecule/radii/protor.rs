//! ProtOr radii by residue and atom name (Tsai, Taylor, Chothia, Gerstein, J. Mol. Biol. 290
//! (1999) 253), with the atom typing of FreeSASA's default classifier: `data/radii/protor.txt`,
//! embedded at compile time.

use std::collections::HashMap;
use std::sync::OnceLock;

const TABLE: &str = include_str!("../../../data/radii/protor.txt");

/// Radius by (residue name, atom name).
type Map = HashMap<(String, String), f64>;

fn map() -> &'static Map {
    static MAP: OnceLock<Map> = OnceLock::new();
    MAP.get_or_init(|| parse(TABLE))
}

/// Parses the embedded table. It is part of the build, so a malformed file is a bug: panic.
fn parse(text: &str) -> Map {
    let mut types: HashMap<&str, f64> = HashMap::new();
    let mut radii = Map::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap_or("");
        let mut words = line.split_whitespace();
        let Some(first) = words.next() else { continue };
        if first == "type" {
            let (name, r) = (words.next(), words.next());
            let r: f64 = r
                .and_then(|r| r.parse().ok())
                .expect("protor.txt: bad type line");
            types.insert(name.expect("protor.txt: type name"), r);
            continue;
        }
        for pair in words {
            let (atom, ty) = pair.split_once(':').expect("protor.txt: ATOM:TYPE");
            let r = *types
                .get(ty)
                .unwrap_or_else(|| panic!("protor.txt: unknown type {ty}"));
            radii.insert((first.to_owned(), atom.to_owned()), r);
        }
    }
    radii
}

/// The ProtOr radius of atom `atom` in residue `residue` (PDB names, case as in the PDB:
/// upper), if the classifier knows that atom.
pub fn radius(residue: &str, atom: &str) -> Option<f64> {
    map().get(&(residue.to_owned(), atom.to_owned())).copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_from_the_paper() {
        // Tsai et al. 1999, Table 1 (ProtOr): C3H0 1.61, C3H1 1.76, C4Hn 1.88, N 1.64,
        // O1H0 1.42, O2H1 1.46, S 1.77.
        assert_eq!(radius("ALA", "C"), Some(1.61));
        assert_eq!(radius("PHE", "CZ"), Some(1.76));
        assert_eq!(radius("ALA", "CA"), Some(1.88));
        assert_eq!(radius("GLY", "CA"), Some(1.88));
        assert_eq!(radius("LYS", "NZ"), Some(1.64));
        assert_eq!(radius("ASP", "OD1"), Some(1.42));
        assert_eq!(radius("SER", "OG"), Some(1.46));
        assert_eq!(radius("MET", "SD"), Some(1.77));
        assert_eq!(radius("DA", "P"), Some(1.80));
        assert_eq!(radius("HOH", "O"), Some(1.46));
        assert_eq!(radius("ALA", "HA"), None);
        assert_eq!(radius("HEM", "FE"), None);
    }

    #[test]
    fn every_standard_amino_acid_is_complete() {
        // Each of the 20 has N, CA, C, O and OXT, and as many typed atoms as heavy atoms
        // (the count of heavy atoms in the residue, plus OXT).
        let heavy = [
            ("ALA", 5),
            ("ARG", 11),
            ("ASN", 8),
            ("ASP", 8),
            ("CYS", 6),
            ("GLN", 9),
            ("GLU", 9),
            ("GLY", 4),
            ("HIS", 10),
            ("ILE", 8),
            ("LEU", 8),
            ("LYS", 9),
            ("MET", 8),
            ("PHE", 11),
            ("PRO", 7),
            ("SER", 6),
            ("THR", 7),
            ("TRP", 14),
            ("TYR", 12),
            ("VAL", 7),
        ];
        for (res, n) in heavy {
            let count = map().keys().filter(|(r, _)| r == res).count();
            assert_eq!(count, n + 1, "{res}");
            for atom in ["N", "CA", "C", "O", "OXT"] {
                assert!(radius(res, atom).is_some(), "{res} {atom}");
            }
        }
    }
}
