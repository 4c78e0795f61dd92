//! Why reading a molecule failed.

use std::fmt;

/// An error from [`read`](super::read) or from parsing a radii file.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// The file name does not end in a known extension (`.pdb`, `.cif`, `.mmcif`, each
    /// optionally followed by `.gz`).
    UnknownFormat(String),
    /// The file could not be read or parsed; the text is pdbtbx's first error.
    Parse(String),
    /// The requested model number is not in the file; the models that are come with it.
    NoSuchModel {
        wanted: usize,
        available: Vec<usize>,
    },
    /// A radii file line is malformed: its 1-based number and the reason.
    RadiiFile { line: usize, reason: String },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::UnknownFormat(name) => write!(
                f,
                "{name}: unknown format (expected .pdb, .cif or .mmcif, optionally .gz)"
            ),
            Error::Parse(msg) => write!(f, "{msg}"),
            Error::NoSuchModel { wanted, available } => {
                let list: Vec<String> = available.iter().map(usize::to_string).collect();
                write!(f, "no model {wanted} (models: {})", list.join(" "))
            }
            Error::RadiiFile { line, reason } => write!(f, "{line}: {reason}"),
        }
    }
}

impl std::error::Error for Error {}
