//! Reading the input: a structure file (by extension, see `structure.rs`) or balls, one
//! `x y z r` per line, `#` comments, blank lines.

use std::io::Read;

use evd::molecule::{self, Molecule};
use evd::Ball;

use crate::args::{Source, StructureArgs};
use crate::Failure;

/// What was read: a display name for messages, the balls, and for structure files the atoms.
pub struct Input {
    pub name: String,
    pub balls: Vec<Ball>,
    pub molecule: Option<Molecule>,
}

impl Input {
    /// Identity fields of ball `i`: serial chain resname resnum icode atom, then element, each
    /// `.` when empty (and all of them for a ball file), so that TSV rows have no empty field.
    pub fn identity(&self, i: usize) -> [String; 7] {
        let fields = match &self.molecule {
            Some(m) => {
                let a = &m.atoms[i];
                [
                    a.serial.to_string(),
                    a.chain.clone(),
                    a.residue_name.clone(),
                    a.residue_number.to_string(),
                    a.insertion_code.clone(),
                    a.name.clone(),
                    a.element.clone(),
                ]
            }
            None => Default::default(),
        };
        fields.map(|f| if f.is_empty() { ".".to_owned() } else { f })
    }
}

/// Reads `source`: a structure when its file name says so, balls otherwise. Structure
/// options given for a ball file are a usage error rather than silently ignored.
pub fn read(source: &Source, structure: &StructureArgs) -> Result<Input, Failure> {
    if let Source::File(path) = source {
        if molecule::is_molecule(path) {
            let m = crate::structure::read(path, structure)?;
            return Ok(Input {
                name: path.display().to_string(),
                balls: m.balls(),
                molecule: Some(m),
            });
        }
    }
    if let Some(option) = structure.given.first() {
        return Err(Failure::Usage(format!(
            "{option} applies to structure input (.pdb, .cif, .mmcif, optionally .gz) only"
        )));
    }
    let (name, balls) = read_balls(source)?;
    Ok(Input {
        name,
        balls,
        molecule: None,
    })
}

/// Reads and parses `source` as balls; returns its display name (for messages) and the balls.
pub fn read_balls(source: &Source) -> Result<(String, Vec<Ball>), Failure> {
    let (name, bytes) = match source {
        Source::Sample => (
            "<sample 1crn>".to_owned(),
            crate::SAMPLE.as_bytes().to_vec(),
        ),
        Source::Stdin => {
            let mut buf = Vec::new();
            std::io::stdin()
                .lock()
                .read_to_end(&mut buf)
                .map_err(|e| Failure::Input(format!("<stdin>: cannot read: {e}")))?;
            ("<stdin>".to_owned(), buf)
        }
        Source::File(path) => {
            let name = path.display().to_string();
            let buf = std::fs::read(path)
                .map_err(|e| Failure::Input(format!("{name}: cannot read: {e}")))?;
            (name, buf)
        }
    };
    let balls = parse(&bytes)
        .map_err(|(line, reason)| Failure::Input(format!("{name}:{line}: {reason}")))?;
    Ok((name, balls))
}

const FIELDS: [&str; 4] = ["x", "y", "z", "r"];

/// Parses the whole text. On error returns the 1-based line number and the reason.
pub fn parse(text: &[u8]) -> Result<Vec<Ball>, (usize, String)> {
    let mut balls = Vec::new();
    for (i, raw) in text.split(|&b| b == b'\n').enumerate() {
        if let Some(ball) = parse_line(raw).map_err(|reason| (i + 1, reason))? {
            balls.push(ball);
        }
    }
    Ok(balls)
}

/// One line: `Ok(None)` for blank and comment-only lines.
fn parse_line(raw: &[u8]) -> Result<Option<Ball>, String> {
    let line = std::str::from_utf8(raw).map_err(|_| "not valid UTF-8".to_owned())?;
    let line = match line.find('#') {
        Some(hash) => &line[..hash],
        None => line,
    };
    let words: Vec<&str> = line.split_ascii_whitespace().collect();
    if words.is_empty() {
        return Ok(None);
    }
    if words.len() != 4 {
        return Err(format!(
            "expected 4 fields `x y z r`, found {}",
            words.len()
        ));
    }
    let mut v = [0.0f64; 4];
    for (k, word) in words.iter().enumerate() {
        let value: f64 = word
            .parse()
            .map_err(|_| format!("{}: `{word}` is not a number", FIELDS[k]))?;
        if !value.is_finite() {
            return Err(format!("{}: `{word}` is not finite", FIELDS[k]));
        }
        v[k] = value;
    }
    if v[3] < 0.0 {
        return Err(format!("r: radius `{}` is negative", words[3]));
    }
    Ok(Some(Ball::new([v[0], v[1], v[2]], v[3])))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_blank_lines_crlf() {
        let text = b"# header\n\n  1 2 3 0.5  # trailing\r\n\t-1e1\t+2.5 0 0\n#\n   \n4 5 6 0#x";
        let balls = parse(text).unwrap();
        assert_eq!(balls.len(), 3);
        assert_eq!(balls[1], Ball::new([-10.0, 2.5, 0.0], 0.0));
        assert_eq!(balls[2].radius, 0.0);
    }

    #[test]
    fn errors_name_the_line() {
        let cases: [(&[u8], usize, &str); 7] = [
            (b"1 2 3 1\n1 2 3\n", 2, "found 3"),
            (b"1 2 3 1 5", 1, "found 5"),
            (b"\n\n1 2 abc 1", 3, "z: `abc` is not a number"),
            (b"1 2 3 nan", 1, "not finite"),
            (b"1e999 2 3 1", 1, "not finite"),
            (b"# c\n1 2 3 -0.5", 2, "negative"),
            (b"1 2 3 1\n\xff 2 3 1", 2, "UTF-8"),
        ];
        for (text, line, needle) in cases {
            let (l, reason) = parse(text).unwrap_err();
            assert_eq!(l, line, "{reason}");
            assert!(reason.contains(needle), "{reason}");
        }
    }

    #[test]
    fn sample_parses() {
        assert_eq!(parse(crate::SAMPLE.as_bytes()).unwrap().len(), 327);
    }
}
