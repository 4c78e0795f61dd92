//! Structure input (PDB, mmCIF, gzipped): the CLI side of `evd::molecule`.

use std::path::Path;

use evd::molecule::{self, Molecule, Radii, FALLBACK_RADIUS};

use crate::args::{RadiiChoice, StructureArgs};
use crate::Failure;

/// Reads a structure with the command line's options. Atoms that got the fallback radius are
/// reported on stderr: the run goes on, but the user should know that their radii are a guess.
pub fn read(path: &Path, args: &StructureArgs) -> Result<Molecule, Failure> {
    let radii = radii(&args.radii)?;
    let name = path.display().to_string();
    let m = molecule::read(path, &args.read, &radii).map_err(|e| match e {
        molecule::Error::Parse(msg) => Failure::Input(msg),
        other => Failure::Input(format!("{name}: {other}")),
    })?;
    report_fallbacks(&name, &m);
    Ok(m)
}

fn radii(choice: &RadiiChoice) -> Result<Radii, Failure> {
    match choice {
        RadiiChoice::Table(t) => Ok(Radii::table(*t)),
        RadiiChoice::File(path) => {
            let name = path.display().to_string();
            let text = std::fs::read_to_string(path)
                .map_err(|e| Failure::Input(format!("{name}: cannot read: {e}")))?;
            Radii::from_user_file(&name, &text).map_err(|e| Failure::Input(format!("{name}:{e}")))
        }
    }
}

/// `evd: 4hhb.pdb: 4 atoms have no radius in <table>; they get 1.80 A: Fe 4`.
fn report_fallbacks(name: &str, m: &Molecule) {
    let fallbacks = &m.report.fallbacks;
    if fallbacks.total() == 0 {
        return;
    }
    let by_element: Vec<String> = fallbacks
        .by_element
        .iter()
        .map(|(e, n)| format!("{} {n}", if e.is_empty() { "(unknown element)" } else { e }))
        .collect();
    eprintln!(
        "evd: {name}: {} atoms have no radius in {}; they get {FALLBACK_RADIUS:.2} A: {}",
        fallbacks.total(),
        m.report.radii,
        by_element.join(", ")
    );
}
