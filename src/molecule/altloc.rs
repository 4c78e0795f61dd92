//! Alternate locations: one position per atom.
//!
//! A file may give an atom several positions (alternate locations `A`, `B`, ...), each with
//! its occupancy. A Voronoi diagram needs one ball per atom, so the position with the highest
//! occupancy is kept; on a tie the first in file order wins, the usual convention (and what
//! PyMOL and Biopython do with equal occupancies).

use std::collections::HashMap;

use super::Atom;

/// The identity of an atom across its alternate locations. The residue name is left out
/// on purpose: in microheterogeneity the alternates are different residues at one position,
/// and their shared backbone atoms must still collapse to one.
fn key(atom: &Atom) -> (&str, isize, &str, &str) {
    (
        &atom.chain,
        atom.residue_number,
        &atom.insertion_code,
        &atom.name,
    )
}

/// Keeps one atom per identity among the atoms that have an alternate location indicator:
/// the one with the highest occupancy, the first on ties. Atoms without an indicator are all
/// kept (a file that repeats an atom without one has a problem this must not hide). The result
/// keeps the order of each identity's first appearance. Returns the atoms and how many were
/// dropped.
pub fn pick_highest_occupancy(atoms: Vec<Atom>) -> (Vec<Atom>, usize) {
    let total = atoms.len();
    let mut slot: HashMap<(String, isize, String, String), usize> = HashMap::new();
    let mut kept: Vec<Atom> = Vec::with_capacity(total);
    for atom in atoms {
        if atom.alt_loc.is_empty() {
            kept.push(atom);
            continue;
        }
        let (chain, num, icode, name) = key(&atom);
        let k = (chain.to_owned(), num, icode.to_owned(), name.to_owned());
        match slot.get(&k) {
            Some(&i) if atom.occupancy > kept[i].occupancy => kept[i] = atom,
            Some(_) => {}
            None => {
                slot.insert(k, kept.len());
                kept.push(atom);
            }
        }
    }
    let dropped = total - kept.len();
    (kept, dropped)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Ball;

    fn atom(serial: usize, name: &str, alt: &str, occupancy: f64) -> Atom {
        Atom {
            serial,
            chain: "A".into(),
            residue_name: "SER".into(),
            residue_number: 5,
            insertion_code: String::new(),
            name: name.into(),
            element: "C".into(),
            alt_loc: alt.into(),
            hetero: false,
            occupancy,
            ball: Ball::new([serial as f64, 0.0, 0.0], 1.7),
        }
    }

    #[test]
    fn highest_occupancy_first_on_ties() {
        let atoms = vec![
            atom(1, "N", "", 1.0),
            atom(2, "CB", "A", 0.4),
            atom(3, "CB", "B", 0.6),
            atom(4, "OG", "A", 0.5),
            atom(5, "OG", "B", 0.5),
            atom(6, "C", "", 1.0),
        ];
        let (kept, dropped) = pick_highest_occupancy(atoms);
        assert_eq!(dropped, 2);
        let serials: Vec<usize> = kept.iter().map(|a| a.serial).collect();
        assert_eq!(serials, [1, 3, 4, 6]);
    }

    #[test]
    fn atoms_without_indicator_untouched() {
        let atoms = vec![atom(1, "N", "", 0.5), atom(2, "N", "", 0.7)];
        let (kept, dropped) = pick_highest_occupancy(atoms.clone());
        assert_eq!((kept, dropped), (atoms, 0));
    }
}
