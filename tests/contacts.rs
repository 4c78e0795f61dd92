//! Contact areas, SAS areas and SAS-clipped region volumes (`evd::contacts`), checked against
//! closed forms, an independent radial quadrature, face meshes (`Diagram::face_mesh`) clipped
//! by the SAS balls, and Monte Carlo volumes.

mod common;

use std::f64::consts::PI;

use common::{dist, parse_xyzr};
use evd::contacts::{self, atom_measures, monte_carlo_volume, sas_areas, ContactOptions};
use evd::geometry::BisectorSheet;
use evd::{Ball, Bound, Diagram, Options, Resolution};

fn crambin() -> Vec<Ball> {
    parse_xyzr(include_str!("../data/1crn.xyzr")).unwrap()
}

fn opts(probe: f64) -> ContactOptions {
    ContactOptions { probe, ..ContactOptions::default() }
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn two_equal_balls_give_the_disk_and_the_cut_ball() {
    let (r, p, gap) = (1.6, 1.4, 3.9);
    let balls = [Ball::new([0.3, -0.2, 0.1], r), Ball::new([0.3 + gap * 0.6, -0.2, 0.1 + gap * 0.8], r)];
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let set = contacts::contacts(&d, &opts(p));
    assert_eq!(set.anomalies, 0);
    assert_eq!(set.contacts.len(), 1);
    let big = r + p;
    let disk = PI * (big * big - 0.25 * gap * gap);
    let c = set.contacts[0];
    assert!(relative(c.area, disk) < 1e-10, "{} vs {disk}", c.area);
    // Cone over a disk at height gap/2: area * height / 3, the same for both balls.
    for v in c.cone_volumes {
        assert!(relative(v, disk * 0.5 * gap / 3.0) < 1e-10);
    }
    let o = ContactOptions { sas_points: 20_000, ..opts(p) };
    let m = atom_measures(&d, &set, &o);
    let h = big - 0.5 * gap;
    let sas = 4.0 * PI * big * big - 2.0 * PI * big * h;
    let volume = 4.0 / 3.0 * PI * big.powi(3) - PI * h * h * (3.0 * big - h) / 3.0;
    for a in &m {
        assert!(relative(a.sas_area, sas) < 1e-3, "{} vs {sas}", a.sas_area);
        assert!(relative(a.volume, volume) < 1e-3, "{} vs {volume}", a.volume);
        assert!(relative(a.contact_area, disk) < 1e-10);
    }
    // Apart beyond 2(r + p): no contact, whole spheres.
    let far = [balls[0], Ball::new([0.3 + 6.5, -0.2, 0.1], r)];
    let d = Diagram::build(&far, &Options::default()).unwrap();
    assert!(contacts::contacts(&d, &opts(p)).contacts.is_empty());
}

#[test]
fn two_unequal_balls_match_radial_quadrature_and_monte_carlo() {
    let p = 1.4;
    let a = Ball::new([0.0, 0.0, 0.0], 1.9);
    let b = Ball::new([2.1, 1.3, -0.7], 1.2);
    let d = Diagram::build(&[a, b], &Options::default()).unwrap();
    let set = contacts::contacts(&d, &opts(p));
    assert_eq!(set.contacts.len(), 1);
    // Independent: 2π ∫ ρ·stretch(ρ) dρ up to the ρ where the sheet is at distance p.
    let sheet = BisectorSheet::for_balls(&a, &b).unwrap();
    let reach = |rho: f64| dist(sheet.lift(rho, 0.0), a.center) - a.radius - p;
    let (mut lo, mut hi) = (0.0, 10.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if reach(mid) < 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let n = 4000;
    let step = lo / n as f64;
    let area: f64 = (0..n)
        .map(|i| {
            let rho = (i as f64 + 0.5) * step;
            2.0 * PI * rho * sheet.stretch(rho) * step
        })
        .sum();
    assert!(relative(set.contacts[0].area, area) < 1e-6, "{} vs {area}", set.contacts[0].area);
    let m = atom_measures(&d, &set, &ContactOptions { sas_points: 20_000, ..opts(p) });
    for i in 0..2 {
        let (mc, se) = monte_carlo_volume(&d, i, p, 400_000, 7 + i as u64);
        assert!((m[i].volume - mc).abs() < 4.0 * se + 1e-3 * mc, "ball {i}: {} vs MC {mc} ± {se}", m[i].volume);
    }
}

fn bound_for(d: &Diagram) -> Bound {
    let points: Vec<[f64; 3]> = d.balls().iter().map(|b| b.center).chain(d.vertices().iter().map(|v| v.center)).collect();
    let n = points.len() as f64;
    let c = points.iter().fold([0.0; 3], |m, p| [0, 1, 2].map(|k| m[k] + p[k] / n));
    let r = points.iter().map(|p| dist(*p, c)).fold(0.0, f64::max);
    Bound { center: c, radius: 2.0 * r + 1.0 }
}

/// The area of the face's mesh inside the SAS ball of its first ball: every triangle split
/// into `k²` pieces, each counted by its centroid.
fn clipped_mesh_area(d: &Diagram, f: usize, probe: f64, res: &Resolution, k: usize) -> f64 {
    let mesh = d.face_mesh(f, res);
    let a = d.balls()[d.faces()[f].balls[0] as usize];
    let limit = a.radius + probe;
    let mut total = 0.0;
    for t in &mesh.triangles {
        let [p0, p1, p2] = mesh.corners(t);
        let at = |u: f64, v: f64| [0, 1, 2].map(|c| p0[c] + u * (p1[c] - p0[c]) + v * (p2[c] - p0[c]));
        let e1 = [0, 1, 2].map(|c| p1[c] - p0[c]);
        let e2 = [0, 1, 2].map(|c| p2[c] - p0[c]);
        let n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
        let piece = 0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() / (k * k) as f64;
        let h = 1.0 / k as f64;
        for i in 0..k {
            for j in 0..k - i {
                let (u, v) = (i as f64 * h, j as f64 * h);
                if dist(at(u + h / 3.0, v + h / 3.0), a.center) <= limit {
                    total += piece;
                }
                if i + j + 1 < k && dist(at(u + 2.0 * h / 3.0, v + 2.0 * h / 3.0), a.center) <= limit {
                    total += piece;
                }
            }
        }
    }
    total
}

#[test]
fn crambin_contacts_match_clipped_face_meshes() {
    let d = Diagram::build(&crambin(), &Options::default()).unwrap();
    let set = contacts::contacts(&d, &ContactOptions::default());
    assert_eq!(set.anomalies, 0);
    let res = Resolution { max_edge_length: 0.08, bound: bound_for(&d) };
    let by_face: std::collections::HashMap<u32, f64> = set.contacts.iter().map(|c| (c.face, c.area)).collect();
    let (mut sum_ours, mut sum_mesh, mut worst) = (0.0, 0.0, 0.0f64);
    let mut partial = 0;
    let mut worst_face = 0;
    for f in (0..d.faces().len()).step_by(5) {
        // Unbounded faces would be meshed out to the bound sphere: slow, and no different here.
        if !d.faces()[f].balls.iter().all(|&b| d.ball_info()[b as usize].bounded()) {
            continue;
        }
        let ours = by_face.get(&(f as u32)).copied().unwrap_or(0.0);
        let mesh = clipped_mesh_area(&d, f, 1.4, &res, 4);
        let whole = d.face_mesh(f, &res).area();
        if mesh > 0.0 && mesh < 0.98 * whole {
            partial += 1;
        }
        sum_ours += ours;
        sum_mesh += mesh;
        if (ours - mesh).abs() > worst {
            worst = (ours - mesh).abs();
            worst_face = f;
        }
    }
    eprintln!("faces cut: {partial}, total {sum_ours} vs mesh {sum_mesh}, worst {worst} at face {worst_face}");
    assert!(partial > 20, "only {partial} faces cut by the SAS circle");
    assert!(relative(sum_ours, sum_mesh) < 2e-3, "total {sum_ours} vs mesh {sum_mesh}");
    assert!(worst < 0.05, "worst face difference {worst} Å² at face {worst_face}");
}

#[test]
fn huge_probe_gives_whole_bounded_faces() {
    let d = Diagram::build(&crambin(), &Options::default()).unwrap();
    let set = contacts::contacts(&d, &opts(60.0));
    assert_eq!(set.anomalies, 0);
    let res = Resolution { max_edge_length: 0.1, bound: bound_for(&d) };
    let mut checked = 0;
    for c in set.contacts.iter().step_by(5) {
        // Faces reaching vertices farther than half the probe can be cut by the SAS circle;
        // faces of unbounded regions would be meshed out to the bound (slow).
        let f = c.face as usize;
        let far = d.face_edges(f).iter().any(|&e| {
            let e = d.edges()[e as usize];
            [e.start, e.end].iter().any(|&v| v == evd::NONE || d.vertices()[v as usize].radius > 30.0)
        });
        let bounded = d.faces()[f].balls.iter().all(|&b| d.ball_info()[b as usize].bounded());
        if far || !bounded {
            continue;
        }
        let m = d.face_area(f, &res);
        checked += 1;
        assert!((c.area - m.value).abs() < 2e-3 * m.value + 1e-4, "face {}: {} vs mesh {}", c.face, c.area, m.value);
    }
    assert!(checked > 100);
}

#[test]
fn crambin_measures_are_finite_nonnegative_order_independent_and_match_monte_carlo() {
    let balls = crambin();
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let o = ContactOptions::default();
    let set = contacts::contacts(&d, &o);
    assert_eq!(set.anomalies, 0);
    assert!(set.contacts.iter().all(|c| c.area > 0.0 && c.area.is_finite() && c.balls[0] < c.balls[1]));
    let m = atom_measures(&d, &set, &o);
    let total_sas: f64 = m.iter().map(|a| a.sas_area).sum();
    let total_vol: f64 = m.iter().map(|a| a.volume).sum();
    assert!(total_sas.is_finite() && total_sas > 1000.0 && total_vol.is_finite() && total_vol > 0.0);
    for a in &m {
        assert!(a.sas_area >= 0.0 && a.volume > 0.0 && a.contact_area >= 0.0, "{a:?}");
    }
    // Reversed input order: every frame flips, the numbers must not.
    let n = balls.len();
    let rev: Vec<Ball> = balls.iter().rev().copied().collect();
    let dr = Diagram::build(&rev, &Options::default()).unwrap();
    let sr = contacts::contacts(&dr, &o);
    let key = |c: &contacts::Contact, flip: bool| {
        let [a, b] = if flip { c.balls.map(|i| (n - 1) as u32 - i) } else { c.balls };
        (a.min(b), a.max(b))
    };
    let mut fwd: Vec<_> = set.contacts.iter().map(|c| (key(c, false), c.area)).collect();
    let mut bwd: Vec<_> = sr.contacts.iter().map(|c| (key(c, true), c.area)).collect();
    fwd.sort_by(|x, y| x.0.cmp(&y.0));
    bwd.sort_by(|x, y| x.0.cmp(&y.0));
    assert_eq!(fwd.len(), bwd.len());
    for (x, y) in fwd.iter().zip(&bwd) {
        assert_eq!(x.0, y.0);
        assert!((x.1 - y.1).abs() < 1e-9 * (1.0 + x.1), "{x:?} {y:?}");
    }
    // Volumes against Monte Carlo for a few atoms, buried and exposed.
    for i in [0, 17, 60, 150, 222, 326] {
        let (mc, se) = monte_carlo_volume(&d, i, o.probe, 200_000, 11 + i as u64);
        let tol = 4.0 * se + 0.01 * mc;
        assert!((m[i].volume - mc).abs() < tol, "atom {i}: {} vs MC {mc} ± {se}", m[i].volume);
    }
    // SAS areas converge: 2000 vs 20000 points.
    let fine = sas_areas(&d, o.probe, 20_000);
    let fine_total: f64 = fine.iter().sum();
    assert!(relative(total_sas, fine_total) < 2e-3, "{total_sas} vs {fine_total}");
}


/// `scripts/check-sasa.py` against FreeSASA (Lee–Richards) on the same balls; skipped, saying
/// why, when python3 or its `freesasa` module is missing.
#[test]
fn sas_areas_agree_with_freesasa_when_available() {
    let root = env!("CARGO_MANIFEST_DIR");
    let probe = std::process::Command::new("python3").args(["-c", "import freesasa"]).output();
    match probe {
        Ok(o) if o.status.success() => {}
        Ok(o) => {
            eprintln!("SKIP: python3 cannot import freesasa: {}", String::from_utf8_lossy(&o.stderr).trim());
            return;
        }
        Err(e) => {
            eprintln!("SKIP: cannot run python3: {e}");
            return;
        }
    }
    let balls = crambin();
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let sas = sas_areas(&d, 1.4, 2000);
    let mut table = String::from("# x y z r sas (evd, probe 1.4, 2000 points)\n");
    for (b, a) in balls.iter().zip(&sas) {
        let [x, y, z] = b.center;
        table.push_str(&format!("{x} {y} {z} {} {a}\n", b.radius));
    }
    let path = std::env::temp_dir().join(format!("evd-check-sasa-{}.tsv", std::process::id()));
    std::fs::write(&path, table).unwrap();
    let out = std::process::Command::new("python3")
        .arg(format!("{root}/scripts/check-sasa.py"))
        .arg("--table")
        .arg(&path)
        .output()
        .unwrap();
    let _ = std::fs::remove_file(&path);
    let text = String::from_utf8_lossy(&out.stdout);
    eprintln!("{text}");
    assert!(out.status.success(), "check-sasa.py failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
}
