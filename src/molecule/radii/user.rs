//! A user's radii file: overrides on top of a built-in table.
//!
//! ```text
//! # comment; blank lines are ignored
//! base bondi          the table under the overrides: bondi, mantina, protor (the default) or none
//! Fe 1.40             every atom of element Fe (symbol, any case)
//! HEM FE 1.40         atom FE of residue HEM
//! * OXT 1.50          atom OXT of any residue
//! ```
//!
//! The most specific line wins: residue and atom, then `*` and atom, then element, then the
//! base table.

use std::collections::HashMap;

use super::Table;
use crate::molecule::Error;

/// The parsed overrides.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UserRadii {
    /// `Some(None)` for `base none`; `None` when the file names no base.
    pub base: Option<Option<Table>>,
    by_atom: HashMap<(String, String), f64>,
    by_element: HashMap<String, f64>,
}

impl UserRadii {
    /// Parses the file's text.
    pub fn parse(text: &str) -> Result<UserRadii, Error> {
        let mut radii = UserRadii::default();
        for (i, line) in text.lines().enumerate() {
            let fail = |reason: String| Error::RadiiFile {
                line: i + 1,
                reason,
            };
            let words: Vec<&str> = line
                .split('#')
                .next()
                .unwrap_or("")
                .split_whitespace()
                .collect();
            match words.as_slice() {
                [] => {}
                ["base", name] => radii.base = Some(base(name).map_err(fail)?),
                [element, r] => {
                    radii.by_element.insert(element.to_ascii_uppercase(), value(r).map_err(fail)?);
                }
                [residue, atom, r] => {
                    let key = (residue.to_ascii_uppercase(), atom.to_ascii_uppercase());
                    radii.by_atom.insert(key, value(r).map_err(fail)?);
                }
                _ => {
                    return Err(fail(format!(
                        "expected `ELEMENT RADIUS`, `RESIDUE ATOM RADIUS` or `base TABLE`, found {} fields",
                        words.len()
                    )))
                }
            }
        }
        Ok(radii)
    }

    /// The override for an atom, if a line covers it.
    pub fn radius(&self, residue: &str, atom: &str, element: &str) -> Option<f64> {
        let residue = residue.to_ascii_uppercase();
        let atom = atom.to_ascii_uppercase();
        self.by_atom
            .get(&(residue, atom.clone()))
            .or_else(|| self.by_atom.get(&("*".to_owned(), atom)))
            .or_else(|| self.by_element.get(&element.to_ascii_uppercase()))
            .copied()
    }

    /// How many override lines were read.
    pub fn len(&self) -> usize {
        self.by_atom.len() + self.by_element.len()
    }

    /// True when the file has no override lines.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

fn base(name: &str) -> Result<Option<Table>, String> {
    if name == "none" {
        return Ok(None);
    }
    Table::from_name(name)
        .map(Some)
        .ok_or_else(|| format!("unknown base table `{name}` (bondi, mantina, protor or none)"))
}

fn value(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(r) if r.is_finite() && r >= 0.0 => Ok(r),
        _ => Err(format!("radius `{text}` is not a finite number >= 0")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specific_lines_win() {
        let text = "# my radii\n\nbase bondi\nFe 1.40\nHEM FE 1.30  # haem iron\n* oxt 1.5\n";
        let u = UserRadii::parse(text).unwrap();
        assert_eq!(u.base, Some(Some(Table::Bondi1964)));
        assert_eq!(u.len(), 3);
        assert_eq!(u.radius("HEM", "FE", "Fe"), Some(1.30));
        assert_eq!(u.radius("XYZ", "FE1", "FE"), Some(1.40));
        assert_eq!(u.radius("ALA", "OXT", "O"), Some(1.5));
        assert_eq!(u.radius("ALA", "O", "O"), None);
    }

    #[test]
    fn bad_lines_name_their_number() {
        for (text, line, needle) in [
            ("C 1.7\nN x\n", 2, "`x`"),
            ("C -1\n", 1, "`-1`"),
            ("\n\nA B C D\n", 3, "4 fields"),
            ("base vdw\n", 1, "vdw"),
            ("C nan\n", 1, "nan"),
        ] {
            match UserRadii::parse(text) {
                Err(Error::RadiiFile { line: l, reason }) => {
                    assert_eq!(l, line, "{text:?}");
                    assert!(reason.contains(needle), "{reason}");
                }
                other => panic!("{text:?}: {other:?}"),
            }
        }
        assert_eq!(UserRadii::parse("base none").unwrap().base, Some(None));
    }
}
