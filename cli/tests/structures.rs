//! End-to-end tests of structure input (PDB, mmCIF, gzipped) on the files in `data/`.
//!
//! Expected values come from elsewhere than the code under test: `data/1crn.xyzr` was made
//! independently from `data/1crn.pdb` (Bondi radii by element), counts from data/README.md.

use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

fn evd(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_evd"))
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("run evd")
}

fn data(name: &str) -> String {
    format!("{}/../data/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("stdout is UTF-8")
}
fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs evd and asserts success.
fn ok(args: &[&str]) -> Output {
    let o = evd(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

/// The data rows of `evd atoms`, split into fields (the `#` line and the header dropped).
fn atom_rows(args: &[&str]) -> Vec<Vec<String>> {
    let text = stdout(&ok(args));
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("# evd atoms: "));
    assert_eq!(
        lines.next().unwrap(),
        "index\tserial\tchain\tresname\tresnum\ticode\tatom\telement\tx\ty\tz\tr"
    );
    lines
        .map(|l| l.split('\t').map(str::to_owned).collect::<Vec<_>>())
        .inspect(|row| assert_eq!(row.len(), 12, "{row:?}"))
        .collect()
}

fn xyzr_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
        .collect()
}

#[test]
fn crambin_pdb_with_bondi_is_the_sample() {
    let pdb = data("1crn.pdb");
    let rows = atom_rows(&["atoms", "--radii", "bondi", &pdb]);
    let sample = xyzr_rows(&std::fs::read_to_string(data("1crn.xyzr")).unwrap());
    assert_eq!(rows.len(), 327);
    for (i, (row, ball)) in rows.iter().zip(&sample).enumerate() {
        assert_eq!(row[0], i.to_string());
        let xyzr: Vec<f64> = row[8..].iter().map(|v| v.parse().unwrap()).collect();
        assert_eq!(&xyzr, ball, "row {i}");
    }
    assert_eq!(rows[0][1..8], ["1", "A", "THR", "1", ".", "N", "N"]);
    // Same balls, so the same diagram, line for line.
    let from_pdb = ok(&["vertices", "--radii=bondi", &pdb]);
    let from_xyzr = ok(&["vertices", &data("1crn.xyzr")]);
    assert_eq!(from_pdb.stdout, from_xyzr.stdout);
    assert!(!from_pdb.stdout.is_empty());
}

#[test]
fn labels_name_the_same_balls_as_indices() {
    let pdb = data("1crn.pdb");
    let labels: Vec<String> = atom_rows(&["atoms", &pdb])
        .iter()
        .map(|r| format!("{}:{}{}:{}", r[2], r[3], r[4], r[6]))
        .collect();
    let plain = stdout(&ok(&["vertices", &pdb]));
    let labelled = stdout(&ok(&["vertices", "--labels", &pdb]));
    assert_eq!(plain.lines().count(), labelled.lines().count());
    assert!(labelled.starts_with("A:THR1:N "), "{}", &labelled[..40]);
    for (p, l) in plain.lines().zip(labelled.lines()) {
        let (p, l): (Vec<&str>, Vec<&str>) = (p.split(' ').collect(), l.split(' ').collect());
        for k in 0..4 {
            assert_eq!(labels[p[k].parse::<usize>().unwrap()], l[k]);
        }
        assert_eq!(p[4..], l[4..]);
    }
}

#[test]
fn pdb_and_mmcif_give_the_same_atoms() {
    let args = |f: &str| vec!["atoms".to_owned(), "--waters".into(), data(f)];
    let run = |f: &str| atom_rows(&args(f).iter().map(String::as_str).collect::<Vec<_>>());
    let (pdb, cif) = (run("1ubq.pdb"), run("1ubq.cif"));
    assert_eq!(pdb.len(), 660);
    assert_eq!(pdb.len(), cif.len());
    for (p, c) in pdb.iter().zip(&cif) {
        // Column 1 (serial) differs for the waters: the PDB's TER record takes a number.
        assert_eq!((&p[..1], &p[2..]), (&c[..1], &c[2..]));
    }
    let stats = |f: &str| {
        let text = stdout(&ok(&["stats", &data(f)]));
        text.split(",\"seconds\"").next().unwrap().to_owned()
    };
    assert_eq!(stats("1ubq.pdb"), stats("1ubq.cif"));
}

#[test]
fn selection_options() {
    let hb = data("4hhb.pdb");
    let n = |args: &[&str]| atom_rows(args).len();
    // data/README.md: 4,779 atoms, 221 waters, no hydrogens.
    assert_eq!(n(&["atoms", &hb]), 4779 - 221);
    assert_eq!(n(&["atoms", "--waters", &hb]), 4779);
    let protein = atom_rows(&["atoms", "--no-hetatm", &hb]);
    assert!(protein.iter().all(|r| r[3] != "HEM" && r[3] != "PO4"));
    assert!(protein.len() < 4558);
    // 1d3z: 10 models of 1,231 atoms with hydrogens; default drops the hydrogens.
    let nmr = data("1d3z.pdb.gz");
    let with_h = atom_rows(&["atoms", "--hydrogens", "--model", "10", &nmr]);
    assert_eq!(with_h.len(), 1231);
    let heavy = atom_rows(&["atoms", &nmr]);
    assert!(heavy.iter().all(|r| r[7] != "H") && with_h.iter().any(|r| r[7] == "H"));
    assert!(heavy.len() < 1231);
    let o = evd(&["stats", "--model", "11", &nmr]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("models: 1 2 3 4 5 6 7 8 9 10"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn fallback_radii_are_reported() {
    let hb = data("4hhb.pdb");
    let o = ok(&["atoms", "--radii", "bondi", &hb]);
    let err = stderr(&o);
    assert!(
        err.contains("4 atoms have no radius") && err.contains("Fe 4"),
        "{err}"
    );
    assert!(err.contains("Bondi 1964"), "{err}");
    // FreeSASA's fallback (under ProtOr) has iron, and Mantina has none.
    assert!(ok(&["atoms", &hb]).stderr.is_empty());
    assert!(stderr(&ok(&["atoms", "--radii", "mantina", &hb])).contains("Fe 4"));
    let stats = stdout(&ok(&["stats", "--radii", "bondi", &hb]));
    assert!(stats.contains("\"fallback_radii\":4,"), "{stats}");
    assert!(stats.contains("\"radii\":\"Bondi 1964"), "{stats}");
}

#[test]
fn radii_file_overrides() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let good = dir.join("radii-good.txt");
    std::fs::write(&good, "# test\nbase bondi\nFe 1.40\n* OXT 1.25\n").unwrap();
    let rows = atom_rows(&[
        "atoms",
        "--radii",
        good.to_str().unwrap(),
        &data("4hhb.pdb"),
    ]);
    let fe: Vec<&Vec<String>> = rows.iter().filter(|r| r[7] == "Fe").collect();
    assert_eq!(fe.len(), 4);
    assert!(fe.iter().all(|r| r[11] == "1.4"));
    assert!(rows
        .iter()
        .filter(|r| r[6] == "OXT")
        .all(|r| r[11] == "1.25"));
    assert!(rows.iter().any(|r| r[6] == "OXT"));
    assert!(rows.iter().filter(|r| r[7] == "C").all(|r| r[11] == "1.7")); // Bondi carbon

    let bad = dir.join("radii-bad.txt");
    std::fs::write(&bad, "C 1.7\nN wide\n").unwrap();
    let o = evd(&["atoms", "--radii", bad.to_str().unwrap(), &data("1crn.pdb")]);
    assert_eq!(o.status.code(), Some(2));
    let want = format!("evd: {}:2: ", bad.display());
    assert!(stderr(&o).starts_with(&want), "{}", stderr(&o));
    assert!(o.stdout.is_empty());
}

#[test]
fn usage_and_input_errors() {
    let xyzr = data("1crn.xyzr");
    for args in [
        vec!["stats", "--model", "1", xyzr.as_str()],
        vec!["vertices", "--radii", "bondi", xyzr.as_str()],
        vec!["vertices", "--labels", xyzr.as_str()],
        vec!["vertices", "--labels"],
        vec!["stats", "--labels", "x.pdb"],
    ] {
        let o = evd(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).starts_with("evd: "), "{args:?}");
    }
    let broken = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("broken.pdb");
    std::fs::write(&broken, "ATOM      1  N   MET A   1      27.340  24.430\n").unwrap();
    let o = evd(&["stats", broken.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).starts_with(&format!("evd: {}: ", broken.display())));
    assert!(o.stdout.is_empty());
}

#[test]
fn atoms_of_a_ball_file_have_no_identity() {
    let rows = atom_rows(&["atoms", &data("1crn.xyzr")]);
    assert_eq!(rows.len(), 327);
    assert!(rows.iter().all(|r| r[1..8].iter().all(|f| f == ".")));
}
