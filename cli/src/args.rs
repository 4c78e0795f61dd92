//! Command-line parsing (hand-rolled: the grammar is tiny).

use std::ffi::OsString;
use std::path::PathBuf;

use evd::Options;

use crate::Failure;

pub const HELP: &str = "\
evd - Euclidean (additively weighted) Voronoi diagram of 3D balls

Usage:
  evd vertices [--grid-cell F] [FILE]   print the Voronoi vertices, one per line:
                                        `i j k l x y z r` (four ball indices, ascending,
                                        0-based in input order; centre; signed radius)
  evd stats [--grid-cell F] [FILE]      print counts and the build time as one JSON line
  evd bench [--max N] [--seed S]        time Diagram::build on random balls at protein
                                        density (n = 1e3, 1e4, 1e5, 1e6 up to N, default
                                        1e6; seed S, default 1) and on 1aon if present
  evd --help | -h                       print this help
  evd --version | -V                    print the version

FILE is a text file with one ball `x y z r` per line, whitespace-separated; `#` starts a
comment and blank lines are ignored. FILE `-` reads standard input. Without FILE the
bundled sample (crambin, PDB 1CRN, 327 balls) is used.

Options:
  --grid-cell F   edge length of a spatial-grid cell; 0 (the default) picks one from the
                  ball density

Exit status: 0 on success, 1 if the build or writing the output fails, 2 for usage
errors and bad input (reported as `evd: FILE:LINE: reason`).
";

/// Where the balls come from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// The sample embedded in the binary.
    Sample,
    /// Standard input (`-`).
    Stdin,
    File(PathBuf),
}

#[derive(Clone, Debug, PartialEq)]
pub struct RunArgs {
    pub source: Source,
    pub options: Options,
}

/// What a `bench-one` child process measures.
#[derive(Clone, Debug, PartialEq)]
pub enum BenchInput {
    Random { n: usize, seed: u64 },
    File(PathBuf),
}

#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    Help,
    Version,
    Vertices(RunArgs),
    Stats(RunArgs),
    Bench {
        max: usize,
        seed: u64,
    },
    /// Hidden: one measurement of `evd bench`, run in a child process so that its peak RSS
    /// is its own.
    BenchOne(BenchInput),
}

fn usage(msg: impl Into<String>) -> Failure {
    Failure::Usage(msg.into())
}

fn utf8(arg: &OsString) -> Result<&str, Failure> {
    arg.to_str()
        .ok_or_else(|| usage(format!("argument {arg:?} is not valid UTF-8")))
}

pub fn parse(argv: Vec<OsString>) -> Result<Command, Failure> {
    let mut it = argv.into_iter();
    let Some(first) = it.next() else {
        return Err(usage("missing command (vertices, stats or bench)"));
    };
    let rest: Vec<OsString> = it.collect();
    if rest.iter().any(|a| a == "--help" || a == "-h") && !rest.iter().any(|a| a == "--") {
        return Ok(Command::Help);
    }
    match utf8(&first)? {
        "--help" | "-h" | "help" => Ok(Command::Help),
        "--version" | "-V" | "version" => Ok(Command::Version),
        "vertices" => Ok(Command::Vertices(parse_run(rest)?)),
        "stats" => Ok(Command::Stats(parse_run(rest)?)),
        "bench" => parse_bench(rest),
        "bench-one" => parse_bench_one(rest),
        other => Err(usage(format!("unknown command `{other}`"))),
    }
}

/// `[--grid-cell F] [--] [FILE]`
fn parse_run(args: Vec<OsString>) -> Result<RunArgs, Failure> {
    let mut options = Options::default();
    let mut file: Option<OsString> = None;
    let mut it = args.into_iter();
    let mut options_done = false;
    while let Some(arg) = it.next() {
        let text = arg.to_str();
        if !options_done && text == Some("--") {
            options_done = true;
        } else if !options_done && text == Some("--grid-cell") {
            let value = it
                .next()
                .ok_or_else(|| usage("--grid-cell needs a value"))?;
            options.grid_cell = parse_grid_cell(utf8(&value)?)?;
        } else if let Some(value) = text
            .filter(|_| !options_done)
            .and_then(|t| t.strip_prefix("--grid-cell="))
        {
            options.grid_cell = parse_grid_cell(value)?;
        } else if !options_done && text.is_some_and(|t| t.starts_with('-') && t != "-") {
            return Err(usage(format!(
                "unknown option `{}`",
                text.unwrap_or_default()
            )));
        } else if file.is_some() {
            return Err(usage(format!(
                "unexpected argument {arg:?}: only one FILE is allowed"
            )));
        } else {
            file = Some(arg);
        }
    }
    let source = match file {
        None => Source::Sample,
        Some(f) if f == "-" => Source::Stdin,
        Some(f) => Source::File(PathBuf::from(f)),
    };
    Ok(RunArgs { source, options })
}

fn parse_grid_cell(text: &str) -> Result<f64, Failure> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(usage(format!(
            "--grid-cell `{text}`: expected a finite number >= 0"
        ))),
    }
}

/// `[--max N] [--seed S]`
fn parse_bench(args: Vec<OsString>) -> Result<Command, Failure> {
    let mut max = 1_000_000usize;
    let mut seed = 1u64;
    let mut it = args.into_iter();
    while let Some(arg) = it.next() {
        let arg = utf8(&arg)?.to_owned();
        let (key, inline) = match arg.split_once('=') {
            Some((k, v)) if k.starts_with("--") => (k.to_owned(), Some(v.to_owned())),
            _ => (arg.clone(), None),
        };
        let mut value = || -> Result<String, Failure> {
            match &inline {
                Some(v) => Ok(v.clone()),
                None => it
                    .next()
                    .ok_or_else(|| usage(format!("{key} needs a value")))
                    .and_then(|v| utf8(&v).map(str::to_owned)),
            }
        };
        match key.as_str() {
            "--max" => max = parse_count(&value()?, "--max")?,
            "--seed" => seed = parse_seed(&value()?)?,
            _ => return Err(usage(format!("bench: unexpected argument `{arg}`"))),
        }
    }
    Ok(Command::Bench { max, seed })
}

/// `random N SEED` or `file PATH`
fn parse_bench_one(args: Vec<OsString>) -> Result<Command, Failure> {
    let words: Vec<&OsString> = args.iter().collect();
    match words.as_slice() {
        [kind, n, seed] if *kind == "random" => Ok(Command::BenchOne(BenchInput::Random {
            n: parse_count(utf8(n)?, "bench-one")?,
            seed: parse_seed(utf8(seed)?)?,
        })),
        [kind, path] if *kind == "file" => {
            Ok(Command::BenchOne(BenchInput::File(PathBuf::from(path))))
        }
        _ => Err(usage("bench-one: expected `random N SEED` or `file PATH`")),
    }
}

/// A positive whole number, written as an integer (`100000`, `100_000`) or in scientific
/// notation (`1e5`).
pub fn parse_count(text: &str, what: &str) -> Result<usize, Failure> {
    let clean = text.replace('_', "");
    if let Ok(n) = clean.parse::<usize>() {
        if n > 0 {
            return Ok(n);
        }
    } else if let Ok(v) = clean.parse::<f64>() {
        if v.is_finite() && v >= 1.0 && v.fract() == 0.0 && v <= (1u64 << 52) as f64 {
            return Ok(v as usize);
        }
    }
    Err(usage(format!(
        "{what} `{text}`: expected a positive whole number"
    )))
}

fn parse_seed(text: &str) -> Result<u64, Failure> {
    let parsed = match text.strip_prefix("0x") {
        Some(hex) => u64::from_str_radix(hex, 16),
        None => text.parse::<u64>(),
    };
    parsed.map_err(|_| {
        usage(format!(
            "--seed `{text}`: expected an unsigned 64-bit integer"
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(args: &[&str]) -> Result<Command, Failure> {
        parse(args.iter().map(OsString::from).collect())
    }

    #[test]
    fn commands() {
        assert_eq!(p(&["--version"]).unwrap(), Command::Version);
        assert_eq!(p(&["stats", "--help"]).unwrap(), Command::Help);
        let Command::Vertices(r) = p(&["vertices"]).unwrap() else {
            panic!()
        };
        assert_eq!(r.source, Source::Sample);
        let Command::Stats(r) = p(&["stats", "--grid-cell", "3.5", "-"]).unwrap() else {
            panic!()
        };
        assert_eq!((r.source, r.options.grid_cell), (Source::Stdin, 3.5));
        let Command::Stats(r) = p(&["stats", "--", "-x"]).unwrap() else {
            panic!()
        };
        assert_eq!(r.source, Source::File("-x".into()));
        assert_eq!(
            p(&["bench", "--max", "1e4", "--seed=7"]).unwrap(),
            Command::Bench {
                max: 10_000,
                seed: 7
            }
        );
        assert_eq!(
            p(&["bench-one", "random", "1000", "3"]).unwrap(),
            Command::BenchOne(BenchInput::Random { n: 1000, seed: 3 })
        );
    }

    #[test]
    fn usage_errors() {
        for bad in [
            &[][..],
            &["frobnicate"],
            &["stats", "a", "b"],
            &["stats", "--bogus"],
            &["stats", "--grid-cell"],
            &["stats", "--grid-cell", "-1"],
            &["stats", "--grid-cell", "nan"],
            &["bench", "--max", "0"],
            &["bench", "--max", "1.5"],
            &["bench", "--seed", "-3"],
            &["bench-one", "random", "10"],
        ] {
            assert!(matches!(p(bad), Err(Failure::Usage(_))), "{bad:?}");
        }
    }
}
