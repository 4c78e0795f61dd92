//! Atomic radii: built-in tables (Bondi 1964, Mantina 2009 by element; ProtOr by atom type)
//! and a user's overrides, with a fallback for atoms no table covers.

mod element;
mod protor;
mod user;

use std::collections::BTreeMap;

pub use element::Column;
pub use user::UserRadii;

use super::{Atom, Error};

/// The radius (Å) of an atom that no table and no override covers: 1.80 Å, Voronota's default
/// for atoms without a rule, about a carbon's (Bondi 1.70) plus a margin for an unknown
/// heavier atom.
pub const FALLBACK_RADIUS: f64 = 1.80;

/// A built-in radii table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Table {
    /// By element: A. Bondi, J. Phys. Chem. 68 (1964) 441.
    Bondi1964,
    /// By element: Mantina, Chamberlin, Valero, Cramer, Truhlar, J. Phys. Chem. A 113 (2009) 5806.
    Mantina2009,
    /// By atom type: Tsai, Taylor, Chothia, Gerstein, J. Mol. Biol. 290 (1999) 253, as typed by
    /// FreeSASA's default classifier; atoms it does not type (ligands, ions, hydrogens) get
    /// FreeSASA's element fallback (Mantina 2009 where that has a value).
    ProtOr,
}

impl Table {
    /// Every table, in the order the CLI lists them.
    pub const ALL: [Table; 3] = [Table::Bondi1964, Table::Mantina2009, Table::ProtOr];

    /// The CLI name: `bondi`, `mantina`, `protor`.
    pub fn name(self) -> &'static str {
        match self {
            Table::Bondi1964 => "bondi",
            Table::Mantina2009 => "mantina",
            Table::ProtOr => "protor",
        }
    }

    /// The table for a CLI name.
    pub fn from_name(name: &str) -> Option<Table> {
        Table::ALL.into_iter().find(|t| t.name() == name)
    }

    /// The source, for output metadata.
    pub fn citation(self) -> &'static str {
        match self {
            Table::Bondi1964 => "Bondi 1964, J. Phys. Chem. 68:441 (by element)",
            Table::Mantina2009 => "Mantina et al. 2009, J. Phys. Chem. A 113:5806 (by element)",
            Table::ProtOr => {
                "ProtOr: Tsai et al. 1999, J. Mol. Biol. 290:253 (by atom type, FreeSASA's typing; \
                 other atoms by FreeSASA's element fallback)"
            }
        }
    }

    /// This table's radius for an atom, if it has one.
    pub fn radius(self, atom: &Atom) -> Option<f64> {
        match self {
            Table::Bondi1964 => element::radius(Column::Bondi1964, &atom.element),
            Table::Mantina2009 => element::radius(Column::Mantina2009, &atom.element),
            Table::ProtOr => protor::radius(&atom.residue_name, &atom.name)
                .or_else(|| element::radius(Column::FreeSasaFallback, &atom.element)),
        }
    }
}

/// Where radii come from: a base table (or none) and optional overrides.
#[derive(Clone, Debug, PartialEq)]
pub struct Radii {
    base: Option<Table>,
    user: Option<(String, UserRadii)>,
}

impl Default for Radii {
    /// ProtOr: made for atomic volumes from Voronoi cells, which is what this crate computes.
    fn default() -> Self {
        Radii::table(Table::ProtOr)
    }
}

impl Radii {
    /// A built-in table alone.
    pub fn table(table: Table) -> Radii {
        Radii {
            base: Some(table),
            user: None,
        }
    }

    /// A user file's overrides (see [`UserRadii`]) over its `base` line's table, ProtOr if it
    /// names none. `name` identifies the file in metadata.
    pub fn from_user_file(name: &str, text: &str) -> Result<Radii, Error> {
        let user = UserRadii::parse(text)?;
        Ok(Radii {
            base: user.base.unwrap_or(Some(Table::ProtOr)),
            user: Some((name.to_owned(), user)),
        })
    }

    /// The radius of an atom, `None` when neither the overrides nor the table cover it.
    pub fn radius(&self, atom: &Atom) -> Option<f64> {
        let user = self
            .user
            .as_ref()
            .and_then(|(_, u)| u.radius(&atom.residue_name, &atom.name, &atom.element));
        user.or_else(|| self.base.and_then(|t| t.radius(atom)))
    }

    /// One line naming the sources, for output metadata.
    pub fn description(&self) -> String {
        let base = self.base.map_or("no table", Table::citation);
        match &self.user {
            None => base.to_owned(),
            Some((name, u)) => format!("{name} ({} overrides) over {base}", u.len()),
        }
    }
}

/// The atoms that got [`FALLBACK_RADIUS`], by element (empty string: unknown element).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Fallbacks {
    pub by_element: BTreeMap<String, usize>,
}

impl Fallbacks {
    /// How many atoms got the fallback radius.
    pub fn total(&self) -> usize {
        self.by_element.values().sum()
    }
}

/// Sets every atom's radius from `radii`, [`FALLBACK_RADIUS`] where nothing covers it.
pub fn assign(atoms: &mut [Atom], radii: &Radii) -> Fallbacks {
    let mut fallbacks = Fallbacks::default();
    for atom in atoms {
        atom.ball.radius = radii.radius(atom).unwrap_or_else(|| {
            *fallbacks
                .by_element
                .entry(atom.element.clone())
                .or_default() += 1;
            FALLBACK_RADIUS
        });
    }
    fallbacks
}
