//! Tests of the face-mesh and measure entry points, called as C would call them.

use std::ptr;

use super::tests::seven;
use super::*;
use crate::{Ball, Bound, Diagram, Options, Resolution};
use evd_status::*;

const CENTER: [f64; 3] = [0.5, 0.5, 1.5];
const RADIUS: f64 = 40.0;
const H: f64 = 2.0;

fn build(balls: &[evd_ball]) -> (*mut evd_diagram, Diagram) {
    let mut d = ptr::null_mut();
    let s = unsafe { evd_build(balls.as_ptr(), balls.len(), ptr::null(), &mut d) };
    assert_eq!(s, EVD_OK);
    let core: Vec<Ball> = balls.iter().map(Ball::from).collect();
    (d, Diagram::build(&core, &Options::default()).unwrap())
}

fn res() -> Resolution {
    Resolution {
        max_edge_length: H,
        bound: Bound {
            center: CENTER,
            radius: RADIUS,
        },
    }
}

unsafe fn mesh_of(d: *const evd_diagram, face: u32) -> (evd_status, *mut evd_face_mesh) {
    let mut m = ptr::NonNull::<evd_face_mesh>::dangling().as_ptr();
    let s = unsafe { evd_face_mesh_build(d, face, H, CENTER.as_ptr(), RADIUS, &mut m) };
    (s, m)
}

#[test]
fn mesh_arrays_match_the_core_mesh() {
    let (d, core) = build(&seven());
    for f in 0..core.faces().len() {
        let expect = core.face_mesh(f, &res());
        let (s, m) = unsafe { mesh_of(d, f as u32) };
        assert_eq!(s, EVD_OK);
        let (mut xyz, mut nv) = (ptr::null(), 0);
        let (mut tri, mut nt) = (ptr::null(), 0);
        let mut measure = evd_measure { value: -1.0, flags: 9 };
        unsafe {
            assert_eq!(evd_face_mesh_vertices(m, &mut xyz, &mut nv), EVD_OK);
            assert_eq!(evd_face_mesh_triangles(m, &mut tri, &mut nt), EVD_OK);
            assert_eq!(evd_face_mesh_measure(m, &mut measure), EVD_OK);
        }
        assert_eq!((nv, nt), (expect.vertices.len(), expect.triangles.len()));
        assert!(nt > 0, "face {f}: empty");
        let xyz = unsafe { std::slice::from_raw_parts(xyz, 3 * nv) };
        let tri = unsafe { std::slice::from_raw_parts(tri, 3 * nt) };
        assert_eq!(xyz, expect.vertices.concat().as_slice());
        assert_eq!(tri, expect.triangles.concat().as_slice());
        assert_eq!(measure.value, expect.area());
        assert_eq!(measure.flags, if expect.clipped { EVD_CLIPPED } else { 0 });
        unsafe { evd_face_mesh_free(m) };
    }
    unsafe { evd_face_mesh_free(ptr::null_mut()) };
    unsafe { evd_diagram_free(d) };
}

#[test]
fn face_area_and_region_measure_match_the_core() {
    let (d, core) = build(&seven());
    let mut out = evd_measure { value: 0.0, flags: 0 };
    let s = unsafe { evd_diagram_face_area(d, 0, H, CENTER.as_ptr(), RADIUS, &mut out) };
    assert_eq!(s, EVD_OK);
    let expect = core.face_area(0, &res());
    assert_eq!((out.value, out.flags == EVD_CLIPPED), (expect.value, expect.clipped));
    for b in 0..core.balls().len() {
        let mut m = evd_region_measure { area: 0.0, volume: 0.0, flags: 7 };
        let s = unsafe { evd_diagram_region_measure(d, b as u32, H, CENTER.as_ptr(), RADIUS, &mut m) };
        assert_eq!(s, EVD_OK);
        let e = core.region_measure(b, &res());
        assert_eq!((m.area, m.volume), (e.area, e.volume));
        assert_eq!(m.flags, if e.clipped { EVD_CLIPPED } else { 0 });
    }
    unsafe { evd_diagram_free(d) };
}

#[test]
fn bad_arguments_write_nothing() {
    let (d, core) = build(&seven());
    let faces = core.faces().len() as u32;
    let c = CENTER.as_ptr();
    let nan = [f64::NAN, 0.0, 0.0];
    let sentinel = ptr::NonNull::<evd_face_mesh>::dangling().as_ptr();
    let mut m = sentinel;
    let cases: [(evd_status, evd_status); 8] = unsafe {
        [
            (evd_face_mesh_build(ptr::null(), 0, H, c, RADIUS, &mut m), EVD_ERR_NULL_POINTER),
            (evd_face_mesh_build(d, 0, H, ptr::null(), RADIUS, &mut m), EVD_ERR_NULL_POINTER),
            (evd_face_mesh_build(d, 0, H, c, RADIUS, ptr::null_mut()), EVD_ERR_NULL_POINTER),
            (evd_face_mesh_build(d, faces, H, c, RADIUS, &mut m), EVD_ERR_INVALID_ARGUMENT),
            (evd_face_mesh_build(d, 0, 0.0, c, RADIUS, &mut m), EVD_ERR_INVALID_ARGUMENT),
            (evd_face_mesh_build(d, 0, f64::NAN, c, RADIUS, &mut m), EVD_ERR_INVALID_ARGUMENT),
            (evd_face_mesh_build(d, 0, H, c, 0.0, &mut m), EVD_ERR_INVALID_ARGUMENT),
            (evd_face_mesh_build(d, 0, H, nan.as_ptr(), RADIUS, &mut m), EVD_ERR_NON_FINITE),
        ]
    };
    for (k, (got, want)) in cases.iter().enumerate() {
        assert_eq!(got, want, "case {k}");
    }
    assert_eq!(m, sentinel, "out written on failure");

    let mut out = evd_measure { value: 5.0, flags: 5 };
    let mut region = evd_region_measure { area: 5.0, volume: 5.0, flags: 5 };
    let balls = core.balls().len() as u32;
    unsafe {
        assert_eq!(evd_diagram_face_area(d, faces, H, c, RADIUS, &mut out), EVD_ERR_INVALID_ARGUMENT);
        assert_eq!(evd_diagram_face_area(d, 0, H, c, RADIUS, ptr::null_mut()), EVD_ERR_NULL_POINTER);
        let s = evd_diagram_region_measure(d, balls, H, c, RADIUS, &mut region);
        assert_eq!(s, EVD_ERR_INVALID_ARGUMENT);
        let s = evd_diagram_region_measure(ptr::null(), 0, H, c, RADIUS, &mut region);
        assert_eq!(s, EVD_ERR_NULL_POINTER);
    }
    assert_eq!((out.value, out.flags), (5.0, 5));
    assert_eq!((region.area, region.volume, region.flags), (5.0, 5.0, 5));

    let (mut xyz, mut n) = (ptr::null(), 0usize);
    let mut measure = evd_measure { value: 0.0, flags: 0 };
    unsafe {
        assert_eq!(evd_face_mesh_vertices(ptr::null(), &mut xyz, &mut n), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_face_mesh_measure(ptr::null(), &mut measure), EVD_ERR_NULL_POINTER);
        let (s, m) = mesh_of(d, 0);
        assert_eq!(s, EVD_OK);
        assert_eq!(evd_face_mesh_vertices(m, ptr::null_mut(), &mut n), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_face_mesh_triangles(m, ptr::null_mut(), &mut n), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_face_mesh_measure(m, ptr::null_mut()), EVD_ERR_NULL_POINTER);
        evd_face_mesh_free(m);
        evd_diagram_free(d);
    }
}
