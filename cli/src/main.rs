//! `evd`, the command-line front end of the evd crate.
//!
//! ```text
//! evd vertices [OPTIONS] [--labels] [FILE]  Voronoi vertices, one per line
//! evd stats    [OPTIONS] [--measure] [FILE]   counts and build time, one JSON line
//! evd mesh     [OPTIONS] [--ball I] [--edges] -o OUT.obj|OUT.ply [FILE]   faces or edges
//! evd picture  [OPTIONS] [--ball I] [--view x|y|z|iso] -o OUT.svg|OUT.png [FILE]   drawing
//! evd atoms    [OPTIONS] [FILE]   the balls read (with atom identities), TSV
//! evd contacts [OPTIONS] [FILE]   contact areas, SAS areas and volumes (TSV or JSON)
//! evd bench    [--max N] [--seed S]     timing and memory on random inputs
//! ```
//!
//! FILE is a structure (`.pdb`, `.cif`, `.mmcif`, each optionally `.gz`), or holds one ball
//! `x y z r` per line, or is `-` for standard input; without FILE the bundled sample (crambin,
//! 327 balls) is used. Exit status: 0 on success, 1 when the build or an output write fails,
//! 2 for usage errors and bad input.

mod args;
mod atoms;
mod bench;
mod contacts;
mod input;
mod json;
mod mesh;
mod mesh_io;
mod output;
mod own_options;
mod picture;
mod png;
mod progress;
mod structure;

use std::io::{self, BufWriter, Write};
use std::process::ExitCode;
use std::time::Instant;

use args::{Command, RunArgs};
use evd::Diagram;

/// The bundled sample: crambin (PDB 1CRN), 327 balls, from the repository's data/ (the path
/// is relative to this file).
pub const SAMPLE: &str = include_str!("../../data/1crn.xyzr");

/// How the CLI can fail; each variant has its exit status.
#[derive(Debug)]
pub enum Failure {
    /// Bad command line (exit 2).
    Usage(String),
    /// Unreadable or malformed input (exit 2).
    Input(String),
    /// `Diagram::build` failed (exit 1).
    Build(String),
    /// Writing the output or running a child process failed (exit 1).
    Io(String),
}

impl Failure {
    fn code(&self) -> u8 {
        match self {
            Failure::Usage(_) | Failure::Input(_) => 2,
            Failure::Build(_) | Failure::Io(_) => 1,
        }
    }
}

fn main() -> ExitCode {
    let argv: Vec<_> = std::env::args_os().skip(1).collect();
    match run(argv) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            match &failure {
                Failure::Usage(msg) => eprintln!("evd: {msg}\nTry `evd --help`."),
                Failure::Input(msg) | Failure::Build(msg) | Failure::Io(msg) => {
                    eprintln!("evd: {msg}")
                }
            }
            ExitCode::from(failure.code())
        }
    }
}

fn run(argv: Vec<std::ffi::OsString>) -> Result<(), Failure> {
    match args::parse(argv)? {
        Command::Help => emit(|out| out.write_all(args::HELP.as_bytes())),
        Command::Version => emit(|out| writeln!(out, "evd {}", evd::VERSION)),
        Command::Vertices(run) => {
            if run.labels
                && !matches!(&run.source, args::Source::File(p) if evd::molecule::is_molecule(p))
            {
                return Err(Failure::Usage(
                    "--labels needs atom identities: a .pdb or .cif FILE".into(),
                ));
            }
            let (input, d, _) = build(&run)?;
            let labels: Option<Vec<String>> = match (&input.molecule, run.labels) {
                (Some(m), true) => Some(m.atoms.iter().map(|a| a.label()).collect()),
                _ => None,
            };
            emit(|out| output::write_vertices(&d, labels.as_deref(), out))
        }
        Command::Stats(run) => {
            let (input, d, seconds) = build(&run)?;
            let mut object = output::stats_object(&d, seconds, input.molecule.as_ref());
            if run.measure {
                object = mesh::add_measures(object, &d, &run.mesh);
            }
            let json = object.finish();
            emit(|out| writeln!(out, "{json}"))
        }
        Command::Mesh(run) => {
            let (input, d, _) = build(&run)?;
            mesh::run(&input.name, &d, &run.mesh)
        }
        Command::Picture(p) => {
            let (input, d, _) = build(&p.run)?;
            picture::run(&input.name, &d, &p)
        }
        Command::Atoms(run) => {
            let input = input::read(&run.source, &run.structure)?;
            emit(|out| atoms::write(&input, out))
        }
        Command::Contacts(c) => contacts::run(&c),
        Command::Bench { max, seed } => bench::run(max, seed),
        Command::BenchOne(what) => bench::run_one(&what),
    }
}

/// Reads the input and builds its diagram; returns the input, the diagram and the seconds
/// spent in `Diagram::build` alone.
fn build(run: &RunArgs) -> Result<(input::Input, Diagram, f64), Failure> {
    let input = input::read(&run.source, &run.structure)?;
    let start = Instant::now();
    let result = progress::build(&input.balls, &run.options, run.progress);
    let seconds = start.elapsed().as_secs_f64();
    match result {
        Ok(d) => Ok((input, d, seconds)),
        Err(e) => Err(Failure::Build(format!("{}: build failed: {e}", input.name))),
    }
}

/// Writes to a buffered stdout. A closed pipe (`evd vertices | head`) ends the output quietly.
fn emit(write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> Result<(), Failure> {
    let stdout = io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    match write(&mut out).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Failure::Io(format!("cannot write output: {e}"))),
    }
}
