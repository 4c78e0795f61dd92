//! Radii by element: the columns of `data/radii/elements.csv`, embedded at compile time.

use std::sync::OnceLock;

/// The element table, a copy of the shared data set's `vdw_radii_by_element.csv`: columns
/// `Z, element, bondi_1964, mantina_2009, freesasa_fallback, voronota_default`, in Å; an empty
/// cell means that source gives no value.
const CSV: &str = include_str!("../../../data/radii/elements.csv");

/// One column of the element table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Column {
    /// A. Bondi, J. Phys. Chem. 68 (1964) 441, doi:10.1021/j100785a001.
    Bondi1964,
    /// M. Mantina, A. C. Chamberlin, R. Valero, C. J. Cramer, D. G. Truhlar, J. Phys. Chem. A
    /// 113 (2009) 5806, doi:10.1021/jp8111556, Table 12.
    Mantina2009,
    /// FreeSASA's fallback for atoms its classifier does not know: Mantina 2009 where that
    /// has a value, other sources for the transition metals and f-block.
    FreeSasaFallback,
}

impl Column {
    fn header(self) -> &'static str {
        match self {
            Column::Bondi1964 => "bondi_1964",
            Column::Mantina2009 => "mantina_2009",
            Column::FreeSasaFallback => "freesasa_fallback",
        }
    }
}

struct Row {
    symbol: String,
    /// Indexed like `COLUMNS`.
    radii: [Option<f64>; 3],
}

const COLUMNS: [Column; 3] = [
    Column::Bondi1964,
    Column::Mantina2009,
    Column::FreeSasaFallback,
];

fn rows() -> &'static [Row] {
    static ROWS: OnceLock<Vec<Row>> = OnceLock::new();
    ROWS.get_or_init(|| parse(CSV))
}

/// Parses the embedded CSV. It is part of the build, so a malformed file is a bug: panic.
fn parse(text: &str) -> Vec<Row> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let at = |name: &str| {
        header
            .iter()
            .position(|h| h.trim() == name)
            .unwrap_or_else(|| panic!("elements.csv: no column {name}"))
    };
    let symbol_at = at("element");
    let value_at = COLUMNS.map(|c| at(c.header()));
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let radii = value_at.map(|i| {
                let cell = cells.get(i).copied().unwrap_or("");
                (!cell.is_empty()).then(|| cell.parse().expect("elements.csv: bad number"))
            });
            Row {
                symbol: cells[symbol_at].to_owned(),
                radii,
            }
        })
        .collect()
}

/// The radius of `element` (symbol, any case) in `column`, if that source gives one.
pub fn radius(column: Column, element: &str) -> Option<f64> {
    let k = COLUMNS.iter().position(|&c| c == column)?;
    rows()
        .iter()
        .find(|r| r.symbol.eq_ignore_ascii_case(element))
        .and_then(|r| r.radii[k])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        // Bondi 1964 and Mantina 2009 agree on the protein elements ...
        for (e, r) in [
            ("C", 1.70),
            ("N", 1.55),
            ("O", 1.52),
            ("S", 1.80),
            ("P", 1.80),
        ] {
            assert_eq!(radius(Column::Bondi1964, e), Some(r), "{e}");
            assert_eq!(radius(Column::Mantina2009, e), Some(r), "{e}");
        }
        // ... and differ on hydrogen and bromine.
        assert_eq!(radius(Column::Bondi1964, "H"), Some(1.20));
        assert_eq!(radius(Column::Mantina2009, "h"), Some(1.10));
        assert_eq!(radius(Column::Bondi1964, "BR"), Some(1.85));
        assert_eq!(radius(Column::Mantina2009, "Br"), Some(1.83));
        // Iron has no Bondi-type radius in either paper.
        assert_eq!(radius(Column::Bondi1964, "Fe"), None);
        assert_eq!(radius(Column::Mantina2009, "Fe"), None);
        assert_eq!(radius(Column::FreeSasaFallback, "Fe"), Some(1.26));
        assert_eq!(radius(Column::Bondi1964, "Xx"), None);
    }

    #[test]
    fn whole_table_parses() {
        assert_eq!(rows().len(), 103);
        assert!(rows()
            .iter()
            .all(|r| r.radii.iter().flatten().all(|&v| v > 0.5 && v < 4.0)));
    }
}
