//! Command-line parsing (hand-rolled: the grammar is tiny).

use std::ffi::OsString;
use std::path::PathBuf;

use evd::molecule::{ReadOptions, Table};
use evd::Options;

use crate::progress::ProgressChoice;
use crate::Failure;

pub const HELP: &str = "\
evd - Euclidean (additively weighted) Voronoi diagram of 3D balls

Usage:
  evd vertices [OPTIONS] [--labels] [FILE]  print the Voronoi vertices, one per line:
                                        `i j k l x y z r` (four ball indices, ascending,
                                        0-based in input order; centre; signed radius);
                                        --labels: atom labels `A:ALA12:CA` for i j k l
  evd stats [OPTIONS] [--measure] [FILE]
                                        print counts and the build time as one JSON line;
                                        --measure adds bounded_volume and bounded_area (sums
                                        over the bounded regions, from their face meshes)
  evd mesh [OPTIONS] [--ball I] [--edges] -o OUT [FILE]
                                        write the faces (of ball I's region with --ball) as
                                        triangles, or with --edges the edges as polylines;
                                        OUT ends in .obj or .ply (ASCII)
  evd picture [OPTIONS] [--ball I] [--view x|y|z|iso] -o OUT [FILE]
                                        draw the edges (or ball I's region, shaded
                                        triangles) projected along x, y, z or (1,1,1)
                                        (iso, the default); OUT ends in .svg (SVG) or
                                        .png (the same drawing, 800 x 800 pixels)
  evd atoms [OPTIONS] [FILE]            print the balls (and atoms) read, as TSV
  evd contacts [OPTIONS] [--probe P] [--max-edge-length H] [--atoms] [--sas-points N]
               [--json] [--timing] [FILE]
                                        contact areas: per atom pair, the part of its face
                                        within P (default 1.4 A) of both atoms (TSV);
                                        --atoms: per atom SAS area (Shrake-Rupley, N points,
                                        default 2000) and region volume inside the SAS ball
  evd bench [--max N] [--seed S]        time Diagram::build on random balls at protein
                                        density (n = 1e3, 1e4, 1e5, 1e6 up to N, default
                                        1e6; seed S, default 1) and on 1aon if present
  evd --help | -h                       print this help
  evd --version | -V                    print the version

FILE, by extension:
  .pdb .cif .mmcif (each also .gz)      a structure: one ball per atom, radius from --radii
  anything else                         one ball `x y z r` per line, whitespace-separated;
                                        `#` starts a comment, blank lines are ignored
FILE `-` reads balls from standard input. Without FILE the bundled sample (crambin,
PDB 1CRN, 327 balls) is used.

Options:
  --grid-cell F   edge length of a spatial-grid cell; 0 (the default) picks one from the
                  ball density
  --merge-within T  merge balls whose centres are within T and radii within T of each
                  other into one (the first by x, y, z, r; the others count as hidden);
                  for copies a few units in the last place apart. Default 0: none
  --progress      show the build's progress on stderr (a bar on a terminal, one line a
                  second otherwise); the default when stderr is a terminal
  --no-progress   never show it
Mesh options (mesh, and stats --measure):
  --max-edge-length H  longest triangle edge / polyline chord (default: 0.25 x the median
                  radius of the input balls)
  --bound R       unbounded faces and edges are cut at the sphere of radius R around the
                  centre of the balls' bounding box (default: half the box's diagonal
                  + 2 x the largest radius)
Structure options (.pdb/.cif input only):
  --radii R       bondi (Bondi 1964, by element), mantina (Mantina et al. 2009, by
                  element), protor (default: Tsai et al. 1999, by atom type), or a FILE
                  of overrides: `ELEMENT R`, `RESIDUE ATOM R` (RESIDUE may be *) and
                  `base bondi|mantina|protor|none` lines. Atoms no table covers get
                  1.80 A; their count is reported on stderr
  --model N       read model N (default: the first)
  --hydrogens     keep hydrogen atoms (default: dropped)
  --waters        keep waters (HOH, DOD, WAT, H2O, SOL, TIP3; default: dropped)
  --no-hetatm     drop other HETATM records (ligands, ions; default: kept)
  Alternate locations: the one with the highest occupancy is kept (the first on ties).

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

/// Where atomic radii come from (`--radii`).
#[derive(Clone, Debug, PartialEq)]
pub enum RadiiChoice {
    Table(Table),
    File(PathBuf),
}

/// The options that only apply to structure (PDB/mmCIF) input.
#[derive(Clone, Debug, PartialEq)]
pub struct StructureArgs {
    pub radii: RadiiChoice,
    pub read: ReadOptions,
    /// The structure options given on the command line, to reject them for `.xyzr` input.
    pub given: Vec<&'static str>,
}

impl Default for StructureArgs {
    fn default() -> Self {
        StructureArgs {
            radii: RadiiChoice::Table(Table::ProtOr),
            read: ReadOptions::default(),
            given: Vec::new(),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct RunArgs {
    pub source: Source,
    pub options: Options,
    pub structure: StructureArgs,
    /// `vertices --labels`: atom labels instead of ball indices.
    pub labels: bool,
    /// `stats --measure`: add the bounded regions' volume and area.
    pub measure: bool,
    /// `mesh` (and `stats --measure`): what to write and how finely.
    pub mesh: MeshArgs,
    /// `--progress` / `--no-progress` (the last one given wins).
    pub progress: ProgressChoice,
}

/// The options of `evd mesh`; `max_edge_length` and `bound` also serve `stats --measure`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshArgs {
    /// `--ball I`: only the faces (or edges) of ball I's region.
    pub ball: Option<usize>,
    /// `--edges`: polylines of the edges instead of triangles.
    pub edges: bool,
    /// `-o`/`--output`: the file written; its extension gives the format.
    pub output: Option<PathBuf>,
    pub max_edge_length: Option<f64>,
    /// `--bound R`: the radius of the clip sphere.
    pub bound: Option<f64>,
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
    Atoms(RunArgs),
    Mesh(RunArgs),
    Picture(crate::picture::PictureArgs),
    Contacts(crate::contacts::ContactArgs),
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
        return Err(usage("missing command (vertices, stats, atoms or bench)"));
    };
    let rest: Vec<OsString> = it.collect();
    if rest.iter().any(|a| a == "--help" || a == "-h") && !rest.iter().any(|a| a == "--") {
        return Ok(Command::Help);
    }
    match utf8(&first)? {
        "--help" | "-h" | "help" => Ok(Command::Help),
        "--version" | "-V" | "version" => Ok(Command::Version),
        "vertices" => Ok(Command::Vertices(parse_run(rest, Kind::Vertices)?)),
        "stats" => Ok(Command::Stats(parse_run(rest, Kind::Stats)?)),
        "atoms" => Ok(Command::Atoms(parse_run(rest, Kind::Atoms)?)),
        "mesh" => {
            let run = parse_run(rest, Kind::Mesh)?;
            if run.mesh.output.is_none() {
                return Err(usage("mesh needs an output file: -o OUT.obj or -o OUT.ply"));
            }
            Ok(Command::Mesh(run))
        }
        "picture" => Ok(Command::Picture(crate::picture::parse(rest)?)),
        "contacts" => Ok(Command::Contacts(crate::contacts::parse(rest)?)),
        "bench" => parse_bench(rest),
        "bench-one" => parse_bench_one(rest),
        other => Err(usage(format!("unknown command `{other}`"))),
    }
}

/// Options that take a value.
const VALUE_OPTIONS: [&str; 9] = [
    "--grid-cell",
    "--merge-within",
    "--radii",
    "--model",
    "--ball",
    "--output",
    "-o",
    "--max-edge-length",
    "--bound",
];

/// The commands that share `parse_run`; each allows its own extra options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kind {
    Vertices,
    Stats,
    Atoms,
    Mesh,
    /// `picture`, whose `--view` `crate::picture::parse` takes first.
    Picture,
    /// `contacts`, whose own options `crate::contacts::parse` takes first.
    Contacts,
}

/// `[--grid-cell F] [structure options] [command options] [--] [FILE]`: `--labels` for
/// `vertices`, `--measure` for `stats`, the mesh options for `mesh` (and, with `--measure`,
/// `--max-edge-length`/`--bound` for `stats`).
pub(crate) fn parse_run(args: Vec<OsString>, kind: Kind) -> Result<RunArgs, Failure> {
    let mut run = RunArgs {
        source: Source::Sample,
        options: Options::default(),
        structure: StructureArgs::default(),
        labels: false,
        measure: false,
        mesh: MeshArgs::default(),
        progress: ProgressChoice::Auto,
    };
    let mut file: Option<OsString> = None;
    let mut it = args.into_iter();
    let mut options_done = false;
    while let Some(arg) = it.next() {
        let text = arg.to_str().filter(|_| !options_done);
        match text {
            Some("--") => options_done = true,
            Some(t) if t.starts_with("--") || t == "-o" => {
                let (key, inline) = match t.split_once('=') {
                    Some((k, v)) => (k, Some(v.to_owned())),
                    None => (t, None),
                };
                let value = if VALUE_OPTIONS.contains(&key) {
                    match inline {
                        Some(v) => Some(v),
                        None => Some(
                            it.next()
                                .ok_or_else(|| usage(format!("{key} needs a value")))
                                .and_then(|v| utf8(&v).map(str::to_owned))?,
                        ),
                    }
                } else if inline.is_some() {
                    return Err(usage(format!("{key} takes no value")));
                } else {
                    None
                };
                apply_option(&mut run, key, value, kind)?;
            }
            Some(t) if t.starts_with('-') && t != "-" => {
                return Err(usage(format!("unknown option `{t}`")))
            }
            _ if file.is_some() => {
                return Err(usage(format!(
                    "unexpected argument {arg:?}: only one FILE is allowed"
                )))
            }
            _ => file = Some(arg),
        }
    }
    run.source = match file {
        None => Source::Sample,
        Some(f) if f == "-" => Source::Stdin,
        Some(f) => Source::File(PathBuf::from(f)),
    };
    let sizes_given = run.mesh.max_edge_length.is_some() || run.mesh.bound.is_some();
    if kind == Kind::Stats && sizes_given && !run.measure {
        return Err(usage(
            "--max-edge-length and --bound need --measure in `stats`",
        ));
    }
    Ok(run)
}

/// Sets one option; `value` is present exactly for the options in `VALUE_OPTIONS`.
fn apply_option(
    run: &mut RunArgs,
    key: &str,
    value: Option<String>,
    kind: Kind,
) -> Result<(), Failure> {
    let value = value.unwrap_or_default();
    let s = &mut run.structure;
    let m = &mut run.mesh;
    let name: &'static str = match key {
        "--grid-cell" => {
            run.options.grid_cell = parse_non_negative(&value, key)?;
            return Ok(());
        }
        "--merge-within" => {
            run.options.merge_within = parse_non_negative(&value, key)?;
            return Ok(());
        }
        "--progress" | "--no-progress" => {
            run.progress = if key == "--progress" { ProgressChoice::On } else { ProgressChoice::Off };
            return Ok(());
        }
        "--measure" if kind == Kind::Stats => {
            run.measure = true;
            return Ok(());
        }
        "--max-edge-length" | "--bound" if matches!(kind, Kind::Stats | Kind::Mesh | Kind::Picture) => {
            let v = parse_positive(&value, key)?;
            if key == "--bound" {
                m.bound = Some(v);
            } else {
                m.max_edge_length = Some(v);
            }
            return Ok(());
        }
        "--ball" if matches!(kind, Kind::Mesh | Kind::Picture) => {
            m.ball = Some(parse_index(&value)?);
            return Ok(());
        }
        "--edges" if kind == Kind::Mesh => {
            m.edges = true;
            return Ok(());
        }
        "-o" | "--output" if matches!(kind, Kind::Mesh | Kind::Picture) => {
            if value.is_empty() {
                return Err(usage(format!("{key} needs a file name")));
            }
            m.output = Some(PathBuf::from(&value));
            return Ok(());
        }
        "--measure" | "--max-edge-length" | "--bound" | "--ball" | "--edges" | "-o"
        | "--output" => {
            let which = match key {
                "--measure" => "`stats`",
                "--max-edge-length" | "--bound" => "`mesh`, `picture` and `stats --measure`",
                "--edges" => "`mesh`",
                _ => "`mesh` and `picture`",
            };
            return Err(usage(format!("{key} applies to {which} only")));
        }
        "--labels" if kind == Kind::Vertices => {
            run.labels = true;
            return Ok(());
        }
        "--labels" => return Err(usage("--labels applies to `vertices` only")),
        "--radii" => {
            s.radii = match Table::from_name(&value) {
                Some(t) => RadiiChoice::Table(t),
                None if value.is_empty() => return Err(usage("--radii needs a value")),
                None => RadiiChoice::File(PathBuf::from(&value)),
            };
            "--radii"
        }
        "--model" => {
            s.read.model = Some(parse_count(&value, "--model")?);
            "--model"
        }
        "--hydrogens" => {
            s.read.hydrogens = true;
            "--hydrogens"
        }
        "--waters" => {
            s.read.waters = true;
            "--waters"
        }
        "--no-hetatm" => {
            s.read.hetatm = false;
            "--no-hetatm"
        }
        other => return Err(usage(format!("unknown option `{other}`"))),
    };
    s.given.push(name);
    Ok(())
}

/// A finite number > 0 (`--max-edge-length`, `--bound`).
fn parse_positive(text: &str, what: &str) -> Result<f64, Failure> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(usage(format!(
            "{what} `{text}`: expected a finite number > 0"
        ))),
    }
}

/// A 0-based ball index (`--ball`).
fn parse_index(text: &str) -> Result<usize, Failure> {
    text.parse::<usize>()
        .map_err(|_| usage(format!("--ball `{text}`: expected a ball index (0-based)")))
}

fn parse_non_negative(text: &str, key: &str) -> Result<f64, Failure> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(usage(format!("{key} `{text}`: expected a finite number >= 0"))),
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
        let Command::Stats(r) = p(&["stats", "--merge-within", "1e-9", "-"]).unwrap() else {
            panic!()
        };
        assert_eq!((r.options.merge_within, r.options.grid_cell), (1e-9, 0.0));
        assert!(p(&["stats", "--merge-within", "-1"]).is_err());
        assert!(p(&["stats", "--merge-within", "nan"]).is_err());
        assert_eq!(r.progress, ProgressChoice::Auto);
        for (args, want) in [
            (&["vertices", "--progress"][..], ProgressChoice::On),
            (&["vertices", "--no-progress"][..], ProgressChoice::Off),
            (&["vertices", "--no-progress", "--progress"][..], ProgressChoice::On),
            (&["vertices", "--progress", "--no-progress"][..], ProgressChoice::Off),
        ] {
            let Command::Vertices(r) = p(args).unwrap() else { panic!() };
            assert_eq!(r.progress, want, "{args:?}");
        }
        assert!(p(&["stats", "--progress=yes"]).is_err());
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
        let Command::Atoms(r) = p(&[
            "atoms",
            "--radii=bondi",
            "--model",
            "3",
            "--hydrogens",
            "--waters",
            "--no-hetatm",
            "x.pdb",
        ])
        .unwrap() else {
            panic!()
        };
        assert_eq!(r.structure.radii, RadiiChoice::Table(Table::Bondi1964));
        let want = ReadOptions {
            model: Some(3),
            hydrogens: true,
            waters: true,
            hetatm: false,
        };
        assert_eq!(r.structure.read, want);
        assert_eq!(r.structure.given.len(), 5);
        let Command::Vertices(r) =
            p(&["vertices", "--labels", "--radii", "my.txt", "a.cif"]).unwrap()
        else {
            panic!()
        };
        assert!(r.labels);
        assert_eq!(r.structure.radii, RadiiChoice::File("my.txt".into()));
        let Command::Mesh(r) = p(&[
            "mesh",
            "--ball=7",
            "-o",
            "c.obj",
            "--max-edge-length",
            "0.5",
            "--bound=30",
            "--edges",
            "x.xyzr",
        ])
        .unwrap() else {
            panic!()
        };
        let want = MeshArgs {
            ball: Some(7),
            edges: true,
            output: Some("c.obj".into()),
            max_edge_length: Some(0.5),
            bound: Some(30.0),
        };
        assert_eq!((r.mesh, r.source), (want, Source::File("x.xyzr".into())));
        let Command::Stats(r) = p(&["stats", "--measure", "--max-edge-length=2"]).unwrap() else {
            panic!()
        };
        assert!(r.measure && r.mesh.max_edge_length == Some(2.0));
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
            &["stats", "--labels"],
            &["atoms", "--model", "0"],
            &["atoms", "--model"],
            &["atoms", "--radii="],
            &["atoms", "--waters=yes"],
            &["bench", "--max", "0"],
            &["bench", "--max", "1.5"],
            &["bench", "--seed", "-3"],
            &["bench-one", "random", "10"],
            &["mesh"],
            &["mesh", "x.xyzr"],
            &["mesh", "-o"],
            &["mesh", "-o", "a.obj", "--ball", "-1"],
            &["mesh", "-o", "a.obj", "--max-edge-length", "0"],
            &["mesh", "-o", "a.obj", "--bound", "inf"],
            &["mesh", "-o", "a.obj", "--measure"],
            &["stats", "--ball", "3"],
            &["stats", "--max-edge-length", "1"],
            &["vertices", "--measure"],
            &["atoms", "--bound", "3"],
        ] {
            assert!(matches!(p(bad), Err(Failure::Usage(_))), "{bad:?}");
        }
    }
}
