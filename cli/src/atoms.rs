//! `evd atoms`: the balls that were read, one TSV row each, with the atoms' identities.

use std::io::{self, Write};

use crate::input::Input;

/// The column header (tab-separated).
pub const COLUMNS: [&str; 12] = [
    "index", "serial", "chain", "resname", "resnum", "icode", "atom", "element", "x", "y", "z", "r",
];

/// A `#` line naming the source (and for a structure the model and the radii's sources), the
/// header, then one row per ball. Empty fields (no insertion code, no element, every identity
/// field of an `x y z r` file) are written `.`, so that every row has 12 non-empty fields.
/// Numbers use Rust's shortest round-trip form: the value read, no more digits.
pub fn write(input: &Input, out: &mut dyn Write) -> io::Result<()> {
    match &input.molecule {
        Some(m) => writeln!(
            out,
            "# evd atoms: {}; model {}; radii: {}",
            input.name, m.model, m.report.radii
        )?,
        None => writeln!(
            out,
            "# evd atoms: {}; balls without atom identities",
            input.name
        )?,
    }
    writeln!(out, "{}", COLUMNS.join("\t"))?;
    for (i, ball) in input.balls.iter().enumerate() {
        write!(out, "{i}")?;
        for field in input.identity(i) {
            write!(out, "\t{field}")?;
        }
        let [x, y, z] = ball.center;
        writeln!(out, "\t{x}\t{y}\t{z}\t{}", ball.radius)?;
    }
    Ok(())
}
