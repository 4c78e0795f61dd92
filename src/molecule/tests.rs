//! Reading the structures in `data/`. Expected counts come from the files' own text (counted
//! here with plain line scans, independent of pdbtbx) or from data/README.md.

use std::path::{Path, PathBuf};

use super::*;

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name)
}

/// Everything kept: hydrogens, waters, hetero atoms.
fn all() -> ReadOptions {
    ReadOptions {
        hydrogens: true,
        waters: true,
        ..ReadOptions::default()
    }
}

fn bondi() -> Radii {
    Radii::table(Table::Bondi1964)
}

/// `ATOM`/`HETATM` lines of a PDB file's text that satisfy `keep`.
fn count_records(path: &Path, keep: impl Fn(&str) -> bool) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .filter(|l| l.starts_with("ATOM") || l.starts_with("HETATM"))
        .filter(|l| keep(l))
        .count()
}

#[test]
fn pdb_and_mmcif_agree_on_1ubq() {
    let pdb = read(&data("1ubq.pdb"), &all(), &Radii::default()).unwrap();
    let cif = read(&data("1ubq.cif"), &all(), &Radii::default()).unwrap();
    assert_eq!(pdb.atoms.len(), 660);
    assert_eq!(cif.atoms.len(), 660);
    // Serial numbers differ after the protein: the PDB file's TER record takes number 603,
    // and mmCIF has no TER. Everything else, balls included, is the same.
    for (p, c) in pdb.atoms.iter().zip(&cif.atoms) {
        let offset = if p.is_water() { 1 } else { 0 };
        assert_eq!(p.serial, c.serial + offset, "{}", p.label());
        assert_eq!(
            Atom {
                serial: c.serial,
                ..p.clone()
            },
            *c
        );
    }
    assert_eq!(pdb.model, cif.model);
}

#[test]
fn ubiquitin_defaults_drop_waters_keep_partial_occupancy() {
    let path = data("1ubq.pdb");
    let m = read(&path, &ReadOptions::default(), &bondi()).unwrap();
    let waters = count_records(&path, |l| &l[17..20] == "HOH");
    assert_eq!(waters, 58);
    assert_eq!(m.atoms.len(), 660 - waters);
    assert_eq!(m.report.waters_dropped, waters);
    assert!(m.atoms.iter().all(|a| !a.is_water()));
    // 57 atoms (waters included) have occupancy < 1 and no alternate location: all are
    // kept, with their occupancy as written.
    let partial = |l: &str| l[54..60].trim().parse::<f64>().unwrap() < 1.0;
    let everything = read(&path, &all(), &bondi()).unwrap();
    let kept_partial = everything
        .atoms
        .iter()
        .filter(|a| a.occupancy < 1.0)
        .count();
    assert_eq!(kept_partial, 57);
    assert_eq!(count_records(&path, partial), 57);
    let protein_partial = count_records(&path, |l| partial(l) && &l[17..20] != "HOH");
    assert_eq!(
        m.atoms.iter().filter(|a| a.occupancy < 1.0).count(),
        protein_partial
    );
    assert_eq!(m.report.alt_locs_dropped, 0);
    assert!(everything.atoms.iter().any(|a| a.occupancy == 0.78));
    let first = &m.atoms[0];
    assert_eq!(
        (first.serial, first.label().as_str(), first.element.as_str()),
        (1, "A:MET1:N", "N")
    );
}

#[test]
fn crambin_with_bondi_radii_is_the_bundled_sample() {
    // data/1crn.xyzr was made independently (first model, radius by element, Bondi 1964).
    let m = read(&data("1crn.pdb"), &ReadOptions::default(), &bondi()).unwrap();
    let text = std::fs::read_to_string(data("1crn.xyzr")).unwrap();
    let sample: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
        .collect();
    assert_eq!(m.atoms.len(), sample.len());
    for (atom, row) in m.atoms.iter().zip(&sample) {
        let b = atom.ball;
        assert_eq!(
            [b.center[0], b.center[1], b.center[2], b.radius],
            row[..],
            "{}",
            atom.label()
        );
    }
    assert_eq!(m.report.fallbacks.total(), 0);
    assert!(m.report.radii.contains("Bondi 1964"));
}

#[test]
fn protor_radii_by_atom_type() {
    let m = read(
        &data("1crn.pdb"),
        &ReadOptions::default(),
        &Radii::default(),
    )
    .unwrap();
    let r = |label: &str| {
        m.atoms
            .iter()
            .find(|a| a.label() == label)
            .unwrap()
            .ball
            .radius
    };
    assert_eq!(r("A:THR1:CA"), 1.88); // C4H1
    assert_eq!(r("A:THR1:C"), 1.61); // C3H0
    assert_eq!(r("A:THR1:O"), 1.42); // O1H0
    assert_eq!(r("A:THR1:OG1"), 1.46); // O2H1
    assert_eq!(m.report.fallbacks.total(), 0);
    assert!(m.report.radii.contains("Tsai"));
}

#[test]
fn nmr_ensemble_has_ten_models() {
    let path = data("1d3z.pdb.gz");
    let first = read(&path, &all(), &bondi()).unwrap();
    assert_eq!((first.model, first.atoms.len()), (1, 1231));
    assert!(first.atoms.iter().any(Atom::is_hydrogen));
    let last = read(
        &path,
        &ReadOptions {
            model: Some(10),
            ..all()
        },
        &bondi(),
    )
    .unwrap();
    assert_eq!((last.model, last.atoms.len()), (10, 1231));
    // Same atoms, other coordinates.
    assert!(first
        .atoms
        .iter()
        .zip(&last.atoms)
        .all(|(a, b)| a.label() == b.label()));
    assert_ne!(first.balls(), last.balls());
    match read(
        &path,
        &ReadOptions {
            model: Some(11),
            ..all()
        },
        &bondi(),
    ) {
        Err(Error::NoSuchModel {
            wanted: 11,
            available,
        }) => {
            assert_eq!(available, (1..=10).collect::<Vec<_>>())
        }
        other => panic!("{other:?}"),
    }
    // Default: no hydrogens.
    let heavy = read(&path, &ReadOptions::default(), &bondi()).unwrap();
    assert_eq!(heavy.atoms.len() + heavy.report.hydrogens_dropped, 1231);
    assert!(heavy.report.hydrogens_dropped > 0 && !heavy.atoms.iter().any(Atom::is_hydrogen));
}

#[test]
fn haemoglobin_crlf_hetero_atoms_and_fallbacks() {
    let path = data("4hhb.pdb");
    assert!(std::fs::read(&path)
        .unwrap()
        .windows(2)
        .any(|w| w == b"\r\n"));
    let m = read(&path, &ReadOptions::default(), &bondi()).unwrap();
    // data/README.md: 4,779 atoms, 221 waters; the shared ready-made balls have 4,558.
    assert_eq!(m.atoms.len(), 4558);
    assert_eq!(m.report.atoms_in_model, 4779);
    let chains: std::collections::BTreeSet<&str> =
        m.atoms.iter().map(|a| a.chain.as_str()).collect();
    assert_eq!(chains.into_iter().collect::<Vec<_>>(), ["A", "B", "C", "D"]);
    // The last column (element) parses despite the CR: four haem irons.
    let irons = m.atoms.iter().filter(|a| a.element == "Fe").count();
    assert_eq!(irons, 4);
    assert!(m
        .atoms
        .iter()
        .all(|a| !a.name.contains('\r') && !a.element.contains('\r')));
    // Bondi has no iron: exactly those four get the fallback.
    assert_eq!(m.report.fallbacks.by_element.get("Fe"), Some(&4));
    assert_eq!(m.report.fallbacks.total(), 4);
    // File order: serial numbers increase although pdbtbx groups waters with their chain.
    assert!(m.atoms.windows(2).all(|w| w[0].serial < w[1].serial));

    let no_het = ReadOptions {
        hetatm: false,
        ..ReadOptions::default()
    };
    let protein = read(&path, &no_het, &bondi()).unwrap();
    let het = count_records(&path, |l| l.starts_with("HETATM") && &l[17..20] != "HOH");
    assert_eq!(protein.atoms.len(), 4558 - het);
    assert_eq!(protein.report.hetatm_dropped, het);
    assert!(protein.atoms.iter().all(|a| !a.hetero));
}

#[test]
fn alternate_locations_keep_highest_occupancy() {
    let text = "\
ATOM      1  N   SER A   5      1.000   0.000   0.000  1.00 10.00            N
ATOM      2  CA ASER A   5      2.000   0.000   0.000  0.40 10.00            C
ATOM      3  CA BSER A   5      2.100   0.000   0.000  0.60 10.00            C
ATOM      4  CB ASER A   5      3.000   0.000   0.000  0.50 10.00            C
ATOM      5  CB BSER A   5      3.100   0.000   0.000  0.50 10.00            C
ATOM      6  C   SER A   5      4.000   0.000   0.000  0.90 10.00            C
ATOM      7  N   GLY A   6      5.000   0.000   0.000  1.00 10.00            N
END
";
    let path = std::env::temp_dir().join(format!("evd-altloc-{}.pdb", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let m = read(&path, &ReadOptions::default(), &bondi()).unwrap();
    let kept: Vec<(usize, &str)> = m
        .atoms
        .iter()
        .map(|a| (a.serial, a.alt_loc.as_str()))
        .collect();
    assert_eq!(kept, [(1, ""), (3, "B"), (4, "A"), (6, ""), (7, "")]);
    assert_eq!(m.report.alt_locs_dropped, 2);
    // Atoms without an indicator keep their occupancy in a residue with alternates.
    let occupancy: Vec<f64> = m.atoms.iter().map(|a| a.occupancy).collect();
    assert_eq!(occupancy, [1.0, 0.6, 0.5, 0.9, 1.0]);
    assert_eq!(m.atoms[1].ball.center[0], 2.1);
    let _ = std::fs::remove_file(&path);
}

#[test]
fn user_file_overrides_the_table() {
    let radii = Radii::from_user_file("mine", "base bondi\nFe 1.40\n* OXT 1.0\n").unwrap();
    let m = read(&data("4hhb.pdb"), &ReadOptions::default(), &radii).unwrap();
    assert_eq!(m.report.fallbacks.total(), 0);
    for a in &m.atoms {
        let want = match (a.element.as_str(), a.name.as_str()) {
            ("Fe", _) => 1.40,
            (_, "OXT") => 1.0,
            (e, _) => Table::Bondi1964.radius(a).unwrap_or_else(|| panic!("{e}")),
        };
        assert_eq!(a.ball.radius, want, "{}", a.label());
    }
    assert!(m
        .report
        .radii
        .starts_with("mine (2 overrides) over Bondi 1964"));
}

#[test]
fn bad_paths() {
    let opts = ReadOptions::default();
    assert!(matches!(
        read(Path::new("x.xyzr"), &opts, &bondi()),
        Err(Error::UnknownFormat(_))
    ));
    assert!(matches!(
        read(Path::new("/nonexistent/x.pdb"), &opts, &bondi()),
        Err(Error::Parse(_))
    ));
}
