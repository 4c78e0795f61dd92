//! Tests of the contact entry points, called as C would call them.

use std::f64::consts::PI;
use std::ptr;

use super::last_error::current;
use super::*;
use crate::contacts::{atom_measures, contacts, ContactOptions};
use crate::{Ball, Diagram, Options};
use evd_status::*;

/// Crambin (327 atoms), `x y z r` per line.
fn crambin() -> Vec<evd_ball> {
    include_str!("../../data/1crn.xyzr")
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            evd_ball { x: v[0], y: v[1], z: v[2], r: v[3] }
        })
        .collect()
}

fn build(balls: &[evd_ball]) -> (*mut evd_diagram, Diagram) {
    let mut d = ptr::null_mut();
    let s = unsafe { evd_build(balls.as_ptr(), balls.len(), ptr::null(), &mut d) };
    assert_eq!(s, EVD_OK, "{}", current());
    let core: Vec<Ball> = balls.iter().map(Ball::from).collect();
    (d, Diagram::build(&core, &Options::default()).unwrap())
}

/// A pointer that must not be written by a failing call.
fn sentinel<T>() -> *mut T {
    ptr::NonNull::<T>::dangling().as_ptr()
}

unsafe fn pairs_of<'a>(c: *const evd_contacts) -> &'a [evd_contact] {
    let (mut p, mut n) = (sentinel::<evd_contact>() as *const _, usize::MAX);
    assert_eq!(unsafe { evd_contacts_pairs(c, &mut p, &mut n) }, EVD_OK);
    if n == 0 {
        assert!(p.is_null());
        return &[];
    }
    unsafe { std::slice::from_raw_parts(p, n) }
}

unsafe fn atoms_of<'a>(c: *const evd_contacts) -> &'a [evd_atom_measure] {
    let (mut p, mut n) = (sentinel::<evd_atom_measure>() as *const _, usize::MAX);
    assert_eq!(unsafe { evd_contacts_atoms(c, &mut p, &mut n) }, EVD_OK);
    if n == 0 {
        return &[];
    }
    unsafe { std::slice::from_raw_parts(p, n) }
}

#[test]
fn crambin_contacts_equal_the_rust_api() {
    let balls = crambin();
    assert_eq!(balls.len(), 327);
    let (d, core) = build(&balls);
    for (probe, h) in [(1.4, 0.5), (0.0, 0.5), (1.2, 0.2)] {
        let o = ContactOptions { probe, max_edge_length: h, sas_points: EVD_CONTACTS_SAS_POINTS };
        let set = contacts(&core, &o);
        let atoms = atom_measures(&core, &set, &o);
        let mut c = ptr::null_mut();
        assert_eq!(unsafe { evd_contacts_build(d, probe, h, &mut c) }, EVD_OK, "{}", current());
        assert!(!c.is_null());
        let pairs = unsafe { pairs_of(c) };
        assert!(set.contacts.len() > 300, "probe {probe}: {} contacts", set.contacts.len());
        assert_eq!(pairs.len(), set.contacts.len());
        for (p, e) in pairs.iter().zip(&set.contacts) {
            assert_eq!((p.face, p.a, p.b, p.area), (e.face, e.balls[0], e.balls[1], e.area));
            assert!(p.a < p.b && p.area > 0.0);
        }
        let got = unsafe { atoms_of(c) };
        assert_eq!(got.len(), balls.len());
        for (g, e) in got.iter().zip(&atoms) {
            assert_eq!((g.sas_area, g.volume, g.contact_area), (e.sas_area, e.volume, e.contact_area));
        }
        // The total contact area counts every pair twice over the atoms.
        let by_pairs: f64 = pairs.iter().map(|p| p.area).sum();
        let by_atoms: f64 = got.iter().map(|a| a.contact_area).sum();
        assert!((by_atoms - 2.0 * by_pairs).abs() <= 1e-9 * by_pairs, "{by_atoms} vs 2 * {by_pairs}");
        if probe > 0.0 {
            let sas: f64 = got.iter().map(|a| a.sas_area).sum();
            assert!(sas > 2000.0 && sas < 4000.0, "crambin SAS {sas}");
        }
        let mut anomalies = usize::MAX;
        assert_eq!(unsafe { evd_contacts_anomalies(c, &mut anomalies) }, EVD_OK);
        assert_eq!(anomalies, set.anomalies);
        assert_eq!(anomalies, 0);
        unsafe { evd_contacts_free(c) };
    }
    unsafe { evd_diagram_free(d) };
}

/// Five balls spaced far apart except two: equal radii 1 at distance 3. Their face is the
/// bisector plane; the part within p = 1.4 of both is the disk of radius² (1 + p)² − 1.5².
#[test]
fn two_close_balls_give_the_exact_disk() {
    let b = |x, y, z, r| evd_ball { x, y, z, r };
    let balls = [
        b(0.0, 0.0, 0.0, 1.0),
        b(3.0, 0.0, 0.0, 1.0),
        b(40.0, 1.0, 0.0, 1.0),
        b(-2.0, 45.0, 3.0, 1.0),
        b(1.0, -3.0, 50.0, 1.0),
    ];
    let (d, _) = build(&balls);
    let mut c = ptr::null_mut();
    assert_eq!(unsafe { evd_contacts_build(d, 1.4, 0.5, &mut c) }, EVD_OK, "{}", current());
    let pairs = unsafe { pairs_of(c) };
    assert_eq!(pairs.len(), 1, "{pairs:?}");
    assert_eq!((pairs[0].a, pairs[0].b), (0, 1));
    let exact = PI * (2.4f64.powi(2) - 1.5f64.powi(2));
    assert!((pairs[0].area - exact).abs() < 1e-9 * exact, "{} vs {exact}", pairs[0].area);
    let atoms = unsafe { atoms_of(c) };
    assert_eq!(atoms.len(), 5);
    assert_eq!(atoms[0].contact_area, pairs[0].area);
    assert_eq!(atoms[2].contact_area, 0.0);
    // An isolated ball: its whole SAS sphere and SAS ball.
    let full = 4.0 * PI * 2.4f64.powi(2);
    assert!((atoms[2].sas_area - full).abs() < 1e-9 * full, "{}", atoms[2].sas_area);
    assert!((atoms[2].volume - full * 2.4 / 3.0).abs() < 1e-9 * full);
    assert!(atoms[0].sas_area < full * 0.9);
    unsafe { evd_contacts_free(c) };
    unsafe { evd_diagram_free(d) };
}

#[test]
fn null_pointers_are_rejected_and_nothing_is_written() {
    let (d, _) = build(&crambin());
    let mut out = sentinel::<evd_contacts>();
    assert_eq!(unsafe { evd_contacts_build(ptr::null(), 1.4, 0.5, &mut out) }, EVD_ERR_NULL_POINTER);
    assert_eq!(out, sentinel());
    assert_eq!(current(), "evd_contacts_build: d is NULL");
    assert_eq!(unsafe { evd_contacts_build(d, 1.4, 0.5, ptr::null_mut()) }, EVD_ERR_NULL_POINTER);
    assert_eq!(current(), "evd_contacts_build: out is NULL");

    let mut c = ptr::null_mut();
    assert_eq!(unsafe { evd_contacts_build(d, 1.4, 0.5, &mut c) }, EVD_OK);
    let (mut p, mut n) = (sentinel::<evd_contact>() as *const _, 77usize);
    unsafe {
        assert_eq!(evd_contacts_pairs(ptr::null(), &mut p, &mut n), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_contacts_pairs(c, ptr::null_mut(), &mut n), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_contacts_pairs(c, &mut p, ptr::null_mut()), EVD_ERR_NULL_POINTER);
    }
    assert_eq!((p, n), (sentinel::<evd_contact>() as *const _, 77));
    let (mut a, mut m) = (sentinel::<evd_atom_measure>() as *const _, 78usize);
    unsafe {
        assert_eq!(evd_contacts_atoms(ptr::null(), &mut a, &mut m), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_contacts_atoms(c, ptr::null_mut(), &mut m), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_contacts_atoms(c, &mut a, ptr::null_mut()), EVD_ERR_NULL_POINTER);
    }
    assert_eq!((a, m), (sentinel::<evd_atom_measure>() as *const _, 78));
    let mut k = 79usize;
    unsafe {
        assert_eq!(evd_contacts_anomalies(ptr::null(), &mut k), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_contacts_anomalies(c, ptr::null_mut()), EVD_ERR_NULL_POINTER);
    }
    assert_eq!(k, 79);
    unsafe {
        evd_contacts_free(c);
        evd_contacts_free(ptr::null_mut());
        evd_diagram_free(d);
    }
}

#[test]
fn bad_probe_or_edge_length_is_an_invalid_argument() {
    let (d, _) = build(&crambin());
    for (probe, h, word) in [
        (-0.1, 0.5, "probe"),
        (f64::NAN, 0.5, "probe"),
        (f64::INFINITY, 0.5, "probe"),
        (1.4, 0.0, "max_edge_length"),
        (1.4, -1.0, "max_edge_length"),
        (1.4, f64::NAN, "max_edge_length"),
        (1.4, f64::INFINITY, "max_edge_length"),
    ] {
        let mut out = sentinel::<evd_contacts>();
        let s = unsafe { evd_contacts_build(d, probe, h, &mut out) };
        assert_eq!(s, EVD_ERR_INVALID_ARGUMENT, "probe {probe}, h {h}");
        assert_eq!(out, sentinel(), "probe {probe}, h {h}: out written");
        let msg = current();
        assert!(msg.starts_with("evd_contacts_build: ") && msg.contains(word), "{msg}");
    }
    unsafe { evd_diagram_free(d) };
}
