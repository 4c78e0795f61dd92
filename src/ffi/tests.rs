//! Tests of the C ABI through its `extern "C"` functions, as C would call them.

use std::ffi::CStr;
use std::ptr;

use super::*;
use evd_status::*;

fn last_error() -> String {
    unsafe { CStr::from_ptr(evd_last_error()) }
        .to_str()
        .unwrap()
        .to_owned()
}

fn ball(x: f64, y: f64, z: f64, r: f64) -> evd_ball {
    evd_ball { x, y, z, r }
}

/// Seven balls of unequal radii in general position (several vertices); the other C API test
/// modules use them too.
pub(super) fn seven() -> Vec<evd_ball> {
    vec![
        ball(0.0, 0.0, 0.0, 1.0),
        ball(4.1, 0.3, -0.2, 1.2),
        ball(0.2, 3.9, 0.4, 0.8),
        ball(-0.3, 0.1, 4.2, 1.1),
        ball(3.2, 2.9, 3.1, 0.9),
        ball(-3.7, 2.2, 1.3, 1.3),
        ball(1.9, -3.4, 2.6, 0.7),
    ]
}

/// A sentinel for "not written": any non-NULL value that is never dereferenced.
fn sentinel() -> *mut evd_diagram {
    ptr::NonNull::<evd_diagram>::dangling().as_ptr()
}

unsafe fn build(balls: &[evd_ball], opts: Option<&evd_options>) -> (evd_status, *mut evd_diagram) {
    let mut d = sentinel();
    let o = opts.map_or(ptr::null(), |o| o as *const _);
    let s = unsafe { evd_build(balls.as_ptr(), balls.len(), o, &mut d) };
    (s, d)
}

/// A progress callback that must never run (`evd_options_default` overwrites it).
unsafe extern "C" fn never_called(_: *const evd_progress, _: *mut std::os::raw::c_void) -> std::os::raw::c_int {
    panic!("a callback that evd_options_default should have reset was called");
}

#[test]
fn options_default() {
    let mut o = evd_options { grid_cell: 9.0, progress: Some(never_called), user_data: sentinel().cast(), merge_within: 0.0 };
    assert_eq!(unsafe { evd_options_default(&mut o) }, EVD_OK);
    assert_eq!(o.grid_cell, 0.0);
    assert!(o.progress.is_none() && o.user_data.is_null());
    assert_eq!(
        unsafe { evd_options_default(ptr::null_mut()) },
        EVD_ERR_NULL_POINTER
    );
    assert!(last_error().contains("out is NULL"), "{}", last_error());
}

#[test]
fn build_null_arguments() {
    let b = seven();
    assert_eq!(
        unsafe { evd_build(b.as_ptr(), b.len(), ptr::null(), ptr::null_mut()) },
        EVD_ERR_NULL_POINTER
    );
    let mut d = sentinel();
    assert_eq!(
        unsafe { evd_build(ptr::null(), 3, ptr::null(), &mut d) },
        EVD_ERR_NULL_POINTER
    );
    assert!(d.is_null());
    assert!(last_error().contains("balls"), "{}", last_error());
}

#[test]
fn build_absurd_n_is_too_large_without_reading() {
    let b = seven();
    for n in [usize::MAX, usize::MAX / 2, 1 << 40, u32::MAX as usize] {
        let mut d = sentinel();
        // `b` holds 7 balls: a read past them would be a bug that Miri/ASan would catch.
        assert_eq!(
            unsafe { evd_build(b.as_ptr(), n, ptr::null(), &mut d) },
            EVD_ERR_TOO_LARGE,
            "{n}"
        );
        assert!(d.is_null());
    }
}

#[test]
fn build_bad_balls() {
    let cases: [(usize, evd_ball, evd_status); 5] = [
        (2, ball(f64::NAN, 0.0, 0.0, 1.0), EVD_ERR_NON_FINITE),
        (0, ball(0.0, f64::INFINITY, 0.0, 1.0), EVD_ERR_NON_FINITE),
        (6, ball(0.0, 0.0, 0.0, f64::INFINITY), EVD_ERR_NON_FINITE),
        (4, ball(0.0, 0.0, 0.0, f64::NAN), EVD_ERR_NON_FINITE),
        (3, ball(0.0, 0.0, 0.0, -1.0), EVD_ERR_NEGATIVE_RADIUS),
    ];
    for (i, bad, status) in cases {
        let mut b = seven();
        b[i] = bad;
        let (s, d) = unsafe { build(&b, None) };
        assert_eq!(s, status, "ball {i} = {bad:?}");
        assert!(d.is_null());
        assert!(
            last_error().contains(&format!("ball {i}")),
            "{}",
            last_error()
        );
    }
}

#[test]
fn build_bad_options() {
    for g in [-1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (s, d) = unsafe { build(&seven(), Some(&evd_options { grid_cell: g, ..evd_options::defaults() })) };
        assert_eq!(s, EVD_ERR_INVALID_OPTIONS, "grid_cell {g}");
        assert!(d.is_null());
        assert!(last_error().contains("grid_cell"), "{}", last_error());
    }
}

#[test]
fn free_null_is_a_noop() {
    unsafe { evd_diagram_free(ptr::null_mut()) };
}

#[test]
fn accessors_reject_null() {
    let mut vp: *const evd_vertex = ptr::null();
    let mut len = 0usize;
    let mut counts = evd_counts::default();
    assert_eq!(
        unsafe { evd_diagram_vertices(ptr::null(), &mut vp, &mut len) },
        EVD_ERR_NULL_POINTER
    );
    assert_eq!(
        unsafe { evd_diagram_counts(ptr::null(), &mut counts) },
        EVD_ERR_NULL_POINTER
    );
    let d = fixture();
    assert_eq!(
        unsafe { evd_diagram_vertices(d, ptr::null_mut(), &mut len) },
        EVD_ERR_NULL_POINTER
    );
    assert_eq!(
        unsafe { evd_diagram_vertices(d, &mut vp, ptr::null_mut()) },
        EVD_ERR_NULL_POINTER
    );
    assert!(last_error().contains("len is NULL"), "{}", last_error());
    assert_eq!(
        unsafe { evd_diagram_counts(d, ptr::null_mut()) },
        EVD_ERR_NULL_POINTER
    );
    assert!(
        vp.is_null() && len == 0 && counts == evd_counts::default(),
        "written on failure"
    );
    unsafe { evd_diagram_free(d) };
}

/// A small hand-made diagram (not a geometric one) that exercises the accessors without the
/// tracer: two vertices (twins, spheres 0 and 1), one segment, one ray, one closed edge, two
/// faces, a hidden ball. The core diagram is
/// assembled field by field and handed to `from_core`, as `evd_build` does with a traced one.
fn fixture() -> *mut evd_diagram {
    use crate::flat::Flat;
    use crate::{BallInfo, Edge, Face, Vertex};
    let v = Vertex { balls: [0, 1, 2, 3], center: [1.0, 2.0, 3.0], radius: 0.5 };
    let core = crate::Diagram {
        balls: (0..5).map(|k| crate::Ball::new([k as f64, 0.0, 0.0], 0.5)).collect(),
        vertices: vec![v, v],
        vertex_spheres: vec![0, 1],
        edges: vec![
            Edge { gates: [0, 1, 2], start: 0, end: 1 },
            Edge { gates: [0, 1, 3], start: 1, end: EVD_NONE },
            Edge { gates: [0, 2, 3], start: EVD_NONE, end: EVD_NONE },
        ],
        closed_edges: vec![2],
        round_trips: Vec::new(),
        faces: vec![Face { balls: [0, 1] }, Face { balls: [1, 2] }],
        face_edges: Flat { start: vec![0, 2, 3], items: vec![0, 1, 0] },
        ball_info: [EVD_NONE, EVD_NONE, EVD_NONE, EVD_NONE, 0].map(|by| BallInfo::new(by, false, false)).to_vec(),
        ball_faces: Flat { start: vec![0, 1, 3, 4, 4, 4], items: vec![0, 0, 1, 1] },
        components: 1,
        unproven_vertices: Vec::new(),
        merge_within: 0.0,
    };
    Box::into_raw(Box::new(evd_diagram::from_core(core).expect("a small diagram")))
}

unsafe fn array<T: Copy>(
    d: *const evd_diagram,
    f: unsafe extern "C" fn(*const evd_diagram, *mut *const T, *mut usize) -> evd_status,
) -> Vec<T> {
    let mut p: *const T = sentinel().cast();
    let mut len = usize::MAX;
    assert_eq!(unsafe { f(d, &mut p, &mut len) }, EVD_OK);
    if len == 0 {
        assert!(p.is_null());
        Vec::new()
    } else {
        unsafe { std::slice::from_raw_parts(p, len) }.to_vec()
    }
}

#[test]
fn accessors_lend_the_core_model() {
    let d = fixture();
    unsafe {
        let vs = array(d, evd_diagram_vertices);
        assert_eq!(vs.len(), 2);
        assert_eq!(
            (vs[1].balls, vs[1].center, vs[1].radius),
            ([0, 1, 2, 3], [1.0, 2.0, 3.0], 0.5)
        );
        assert_eq!(array(d, evd_diagram_vertex_spheres), vec![0, 1]);
        let es = array(d, evd_diagram_edges);
        assert_eq!(es[1], evd_edge { gates: [0, 1, 3], start: 1, end: EVD_NONE });
        let kind = |e| {
            let mut k = u32::MAX;
            (evd_diagram_edge_kind(d, e, &mut k), k)
        };
        assert_eq!(kind(0), (EVD_OK, EVD_EDGE_SEGMENT));
        assert_eq!(kind(1), (EVD_OK, EVD_EDGE_RAY));
        assert_eq!(kind(2), (EVD_OK, EVD_EDGE_CLOSED));
        assert_eq!(kind(3), (EVD_ERR_INVALID_ARGUMENT, u32::MAX), "out of range, nothing written");
        assert_eq!(evd_diagram_edge_kind(d, 0, std::ptr::null_mut()), EVD_ERR_NULL_POINTER);
        assert_eq!(evd_diagram_edge_kind(std::ptr::null(), 0, &mut 0), EVD_ERR_NULL_POINTER);
        let fs = array(d, evd_diagram_faces);
        assert_eq!(fs[1], evd_face { balls: [1, 2] });
        assert_eq!(array(d, evd_diagram_face_edges), vec![0, 1, 0]);
        assert_eq!(array(d, evd_diagram_face_edge_offsets), vec![0, 2, 3]);
        let bs = array(d, evd_diagram_balls);
        assert_eq!(bs.len(), 5);
        assert_eq!(bs[4], evd_ball_info { flags: EVD_BALL_HIDDEN, hidden_by: 0 });
        assert_eq!(array(d, evd_diagram_ball_faces), vec![0, 0, 1, 1]);
        assert_eq!(array(d, evd_diagram_ball_face_offsets), vec![0, 1, 3, 4, 4, 4]);
        let mut c = evd_counts::default();
        assert_eq!(evd_diagram_counts(d, &mut c), EVD_OK);
        assert_eq!(
            c,
            evd_counts {
                balls: 5,
                hidden: 1,
                vertices: 2,
                edges: 3,
                faces: 2,
                components: 1
            }
        );
        evd_diagram_free(d);
    }
}

/// Reads every array of `d` and checks the indices (used on real diagrams).
unsafe fn check_consistent(d: *const evd_diagram, n: usize) -> evd_counts {
    let mut c = evd_counts::default();
    assert_eq!(unsafe { evd_diagram_counts(d, &mut c) }, EVD_OK);
    let (vs, es, fs, fe, bs, bf) = unsafe {
        (
            array(d, evd_diagram_vertices),
            array(d, evd_diagram_edges),
            array(d, evd_diagram_faces),
            array(d, evd_diagram_face_edges),
            array(d, evd_diagram_balls),
            array(d, evd_diagram_ball_faces),
        )
    };
    let (fe_start, bf_start) =
        unsafe { (array(d, evd_diagram_face_edge_offsets), array(d, evd_diagram_ball_face_offsets)) };
    assert_eq!((fe_start.len(), bf_start.len()), (fs.len() + 1, n + 1));
    assert_eq!((fe_start[fs.len()] as usize, bf_start[n] as usize), (fe.len(), bf.len()));
    assert_eq!(
        (c.balls, c.vertices, c.edges, c.faces),
        (n, vs.len(), es.len(), fs.len())
    );
    assert_eq!(bs.len(), n);
    for v in &vs {
        assert!(v.balls.windows(2).all(|w| w[0] < w[1]) && (v.balls[3] as usize) < n);
    }
    let spheres = unsafe { array(d, evd_diagram_vertex_spheres) };
    assert!(spheres.len() == vs.len() && spheres.iter().all(|&s| s <= 1));
    for (k, e) in es.iter().enumerate() {
        assert!(e.gates.windows(2).all(|w| w[0] < w[1]) && (e.gates[2] as usize) < n);
        let ok = |i: u32| (i as usize) < vs.len();
        let mut kind = u32::MAX;
        assert_eq!(unsafe { evd_diagram_edge_kind(d, k as u32, &mut kind) }, EVD_OK);
        match kind {
            EVD_EDGE_SEGMENT => assert!(ok(e.start) && ok(e.end)),
            EVD_EDGE_RAY => assert!(ok(e.start) && e.end == EVD_NONE),
            EVD_EDGE_LINE | EVD_EDGE_CLOSED => assert!(e.start == EVD_NONE && e.end == EVD_NONE),
            k => panic!("edge kind {k}"),
        }
    }
    for (k, f) in fs.iter().enumerate() {
        assert!(f.balls[0] < f.balls[1] && (f.balls[1] as usize) < n);
        let r = fe_start[k] as usize..fe_start[k + 1] as usize;
        assert!(fe[r].iter().all(|&e| (e as usize) < es.len()));
    }
    for (i, b) in bs.iter().enumerate() {
        assert_eq!(b.flags & !(EVD_BALL_HIDDEN | EVD_BALL_BOUNDED), 0);
        let r = bf_start[i] as usize..bf_start[i + 1] as usize;
        assert!(bf[r]
            .iter()
            .all(|&f| fs[f as usize].balls.contains(&(i as u32))));
    }
    assert_eq!(
        c.hidden,
        bs.iter().filter(|b| b.flags & EVD_BALL_HIDDEN != 0).count()
    );
    c
}

// Needs the tracer: fails with EVD_ERR_INTERNAL until it lands.
#[test]
fn build_seven_balls() {
    let b = seven();
    let (s, d) = unsafe { build(&b, None) };
    assert_eq!(s, EVD_OK, "{}", last_error());
    let c = unsafe { check_consistent(d, b.len()) };
    assert!(c.vertices >= 2, "{c:?}");
    unsafe { evd_diagram_free(d) };
}

// Needs the tracer (today n = 0 also reaches it).
#[test]
fn build_empty() {
    let mut d = sentinel();
    assert_eq!(
        unsafe { evd_build(ptr::null(), 0, ptr::null(), &mut d) },
        EVD_OK,
        "{}",
        last_error()
    );
    let c = unsafe { check_consistent(d, 0) };
    assert_eq!(c, evd_counts::default());
    unsafe { evd_diagram_free(d) };
}

// Needs the tracer.
#[test]
fn concurrent_builds_from_four_threads() {
    let reference = {
        let (s, d) = unsafe { build(&seven(), None) };
        assert_eq!(s, EVD_OK, "{}", last_error());
        let c = unsafe { check_consistent(d, 7) };
        unsafe { evd_diagram_free(d) };
        c
    };
    let threads: Vec<_> = (0..4)
        .map(|_| {
            std::thread::spawn(move || {
                for _ in 0..20 {
                    let (s, d) = unsafe { build(&seven(), None) };
                    assert_eq!(s, EVD_OK, "{}", last_error());
                    assert_eq!(unsafe { check_consistent(d, 7) }, reference);
                    unsafe { evd_diagram_free(d) };
                }
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
}

#[test]
fn concurrent_failures_keep_their_own_messages() {
    let threads: Vec<_> = (0..4usize)
        .map(|t| {
            std::thread::spawn(move || {
                for round in 0..200 {
                    let mut b = seven();
                    let i = (t + round) % b.len();
                    b[i].r = -1.0 - t as f64;
                    let (s, d) = unsafe { build(&b, None) };
                    assert_eq!(s, EVD_ERR_NEGATIVE_RADIUS);
                    assert!(d.is_null());
                    assert_eq!(last_error(), format!("ball {i}: radius is negative"));
                }
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
}
