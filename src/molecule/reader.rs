//! The pdbtbx adapter: a PDB or mmCIF file to plain [`Atom`]s of one model, in file order.
//!
//! Everything that knows about pdbtbx's types is in this file.

use std::collections::{HashMap, HashSet};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

use super::format::{self, Format};
use super::{Atom, Error};
use crate::Ball;

/// The atoms of one model (radii still 0) and that model's number.
pub struct ModelAtoms {
    pub atoms: Vec<Atom>,
    pub model: usize,
}

/// Reads `path` (format and gzip by its extension) and returns the atoms of model `wanted`,
/// or of the first model when `wanted` is `None`. All atoms come back, alternate locations,
/// hydrogens and waters included; selection happens later.
pub fn read_model(path: &Path, wanted: Option<usize>) -> Result<ModelAtoms, Error> {
    let name = path.display().to_string();
    let (fmt, gzipped) =
        format::from_path(path).ok_or_else(|| Error::UnknownFormat(name.clone()))?;
    let text_path = path
        .to_str()
        .ok_or_else(|| Error::Parse(format!("{name}: path is not valid UTF-8")))?;
    let pdb = parse(text_path, fmt, gzipped, wanted.is_none())?;
    let model = match wanted {
        None => pdb.models().next(),
        Some(n) => pdb.models().find(|m| number(m) == n),
    };
    let Some(model) = model else {
        return match wanted {
            Some(n) => Err(Error::NoSuchModel {
                wanted: n,
                available: pdb.models().map(number).collect(),
            }),
            None => Ok(ModelAtoms {
                atoms: Vec::new(),
                model: 1,
            }), // a file without coordinates: an empty molecule
        };
    };
    Ok(ModelAtoms {
        atoms: flatten(model),
        model: number(model),
    })
}

/// A model's number. pdbtbx numbers the model of a PDB file without MODEL records 0; mmCIF
/// files number it 1 (`pdbx_PDB_model_num`), as do PDB files with one MODEL record. Model
/// numbers in the PDB format start at 1, so 0 can only mean "no MODEL record": it becomes 1.
fn number(model: &pdbtbx::Model) -> usize {
    model.serial_number().max(1)
}

/// Runs pdbtbx. It reports bad input as errors, but some malformed files reach an `expect`
/// inside it; those panics become errors too, so that one bad file cannot abort a caller.
fn parse(path: &str, fmt: Format, gzipped: bool, first_only: bool) -> Result<pdbtbx::PDB, Error> {
    let mut options = pdbtbx::ReadOptions::new();
    options
        .set_format(match fmt {
            Format::Pdb => pdbtbx::Format::Pdb,
            Format::Mmcif => pdbtbx::Format::Mmcif,
        })
        .set_decompress(gzipped)
        // Loose: real files carry many small deviations from the format (SEQRES mismatches,
        // odd remarks) that do not matter for coordinates.
        .set_level(pdbtbx::StrictnessLevel::Loose)
        // Stops at the second model: 10x less work on a 10-model NMR file.
        .set_only_first_model(first_only);
    let result = catch_unwind(AssertUnwindSafe(|| options.read(path)));
    match result {
        Ok(Ok((pdb, _warnings))) => Ok(pdb),
        Ok(Err(errors)) => Err(Error::Parse(describe(path, &errors))),
        Err(panic) => {
            let why = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown failure".into());
            Err(Error::Parse(format!("{path}: the reader failed: {why}")))
        }
    }
}

/// The first error pdbtbx gives, on one line.
fn describe(path: &str, errors: &[pdbtbx::PDBError]) -> String {
    match errors.first() {
        Some(e) => format!(
            "{path}: {}: {}",
            e.short_description(),
            e.long_description()
        ),
        None => format!("{path}: cannot read"),
    }
}

/// All atoms of a model, in file order. pdbtbx groups atoms by chain, residue and conformer
/// (so a chain's waters listed after all protein chains, or alternate conformers, come out of
/// file order); a stable sort by serial number restores the order of the file.
fn flatten(model: &pdbtbx::Model) -> Vec<Atom> {
    let mut atoms = Vec::with_capacity(model.atom_count());
    for chain in model.chains() {
        for residue in chain.residues() {
            residue_atoms(chain, residue, &mut atoms);
        }
    }
    atoms.sort_by_key(|a| a.serial);
    atoms
}

/// Appends a residue's atoms, undoing pdbtbx's sharing of atoms without an alternate
/// location: in a residue with conformers A, B, ... pdbtbx copies each such atom into every
/// conformer and divides its occupancy by the number of conformers (blank one included).
/// Copies share the serial number, so `k` copies become one atom again, without an indicator
/// and with `k + 1` times the copies' occupancy. A residue with a single alternate location
/// cannot be undone this way (one copy, nothing to tell it by): there those atoms keep the
/// indicator and half their occupancy; their positions are right either way.
fn residue_atoms(chain: &pdbtbx::Chain, residue: &pdbtbx::Residue, out: &mut Vec<Atom>) {
    let start = out.len();
    for conformer in residue.conformers() {
        for atom in conformer.atoms() {
            out.push(convert(chain, residue, conformer, atom));
        }
    }
    if residue.conformer_count() >= 2 {
        merge_shared_copies(out, start);
    }
    for a in &mut out[start..] {
        a.occupancy = snap(a.occupancy);
    }
}

/// Merges the copies (same serial) of atoms among `out[start..]`, see [`residue_atoms`].
fn merge_shared_copies(out: &mut Vec<Atom>, start: usize) {
    let mut copies: HashMap<usize, usize> = HashMap::new();
    for a in &out[start..] {
        *copies.entry(a.serial).or_default() += 1;
    }
    let mut seen: HashSet<usize> = HashSet::new();
    let mut i = start;
    while i < out.len() {
        let k = copies[&out[i].serial];
        if k < 2 {
            i += 1;
        } else if seen.insert(out[i].serial) {
            out[i].alt_loc.clear();
            out[i].occupancy *= (k + 1) as f64;
            i += 1;
        } else {
            out.remove(i); // a later copy
        }
    }
}

/// `FE` (pdbtbx's spelling) to `Fe`, as element symbols are written.
fn symbol_case(upper: &str) -> String {
    // pdbtbx's symbols are ASCII.
    let mut chars = upper.chars();
    match chars.next() {
        Some(first) => {
            first.to_ascii_uppercase().to_string() + &chars.as_str().to_ascii_lowercase()
        }
        None => String::new(),
    }
}

/// pdbtbx's number parsing can be off by one unit in the last place (`2.9050000000000002`
/// for `2.905`), differently in its PDB and mmCIF readers. Rounding to 10⁻⁶ gives back the
/// double nearest to the written decimal for every value with up to six decimals (the PDB
/// format has three): `n / 10⁶` with an exact integer `n` is correctly rounded.
fn snap(v: f64) -> f64 {
    const SCALE: f64 = 1e6;
    let n = (v * SCALE).round();
    if n.abs() < 9.0e15 {
        n / SCALE
    } else {
        v // too large to hold the integer exactly; no real structure gets here
    }
}

fn convert(
    chain: &pdbtbx::Chain,
    residue: &pdbtbx::Residue,
    conformer: &pdbtbx::Conformer,
    atom: &pdbtbx::Atom,
) -> Atom {
    let (x, y, z) = atom.pos();
    let [x, y, z] = [x, y, z].map(snap);
    Atom {
        serial: atom.serial_number(),
        chain: chain.id().to_owned(),
        residue_name: conformer.name().to_owned(),
        residue_number: residue.serial_number(),
        insertion_code: residue.insertion_code().unwrap_or("").to_owned(),
        name: atom.name().to_owned(),
        element: atom
            .element()
            .map_or(String::new(), |e| symbol_case(e.symbol())),
        alt_loc: conformer.alternative_location().unwrap_or("").to_owned(),
        hetero: atom.hetero(),
        occupancy: atom.occupancy(), // snapped by the caller, after undoing pdbtbx's division
        ball: Ball::new([x, y, z], 0.0),
    }
}
