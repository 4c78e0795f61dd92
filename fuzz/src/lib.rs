//! Shared code of the evd fuzz targets: decoding fuzz bytes into ball sets of a few kinds, and
//! running one input through the C ABI entry point `evd_build` with every check.
//!
//! # Input layout
//!
//! ```text
//! byte 0   kind (modulo the number of kinds, see [`Kind`])
//! byte 1   n = byte % 65, the number of balls (0..=64)
//! byte 2   options: < 224 automatic grid cell, else an explicit cell size
//! byte 3   a parameter of the kind (scale exponent, how many duplicates, ...)
//! rest     the values, read as needed; when the bytes run out the values continue from a
//!          splitmix64 stream seeded by the whole input, so short inputs give full scenes
//! ```

use evd::ffi::{
    evd_ball, evd_ball_info, evd_build, evd_counts, evd_diagram, evd_diagram_ball_faces,
    evd_diagram_balls, evd_diagram_counts, evd_diagram_edges, evd_diagram_face_edges,
    evd_diagram_face_edge_offsets, evd_diagram_ball_face_offsets,
    evd_diagram_edge_kind, evd_diagram_faces, evd_diagram_free, evd_diagram_unproven_vertices,
    evd_diagram_vertex_spheres,
    evd_diagram_vertices, evd_edge, evd_face, evd_last_error,
    evd_options, evd_status, evd_vertex, EVD_BALL_BOUNDED, EVD_BALL_HIDDEN, EVD_BALL_MERGED,
};
use evd::{Ball, Diagram, Options};
use std::ffi::CStr;
use std::fmt::Write as _;
use std::sync::atomic::{AtomicU64, Ordering};

/// The kinds of input the decoder makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Centres uniform in [-5, 5]^3 at full double precision, radii uniform in [0, 2].
    Random,
    /// Centres and radii on multiples of 0.5 (exact degeneracies: cospherical, coplanar, equal).
    Grid05,
    /// Centres and radii on multiples of 0.001.
    Grid001,
    /// Random balls, a part of them repeated exactly (same centre and radius).
    Duplicates,
    /// Random balls, a part of them repeated with one value moved by 1e-12 to 3e-12.
    NearDuplicates,
    /// A random set scaled by 10^e, e in -6..=6, sometimes also moved far from the origin.
    Scaled,
    /// Points (all radii 0), or a mix of points and balls.
    ZeroRadii,
    /// A random set with NaN or infinite values (any field) or negative radii put in: must be
    /// rejected (except for a radius of -0.0, which is valid). With `param` bit 6 also a
    /// `merge_within` of NaN, -1e-9 or +∞ (`EVD_ERR_INVALID_OPTIONS`) or -0.0 (valid).
    Invalid,
    /// Flat scenes, exactly: equal balls in a coordinate plane (at full precision or on a grid
    /// of 0.5, cocircular), in the tilted plane x + y = 4, collinear balls with equal or random
    /// radii along an axis or along (1, -2, 2).
    Flat,
    /// A sheet turned out of the coordinate planes and rounded to 0.001, as a PDB file writes
    /// it: flat only to within rounding (random points or a hexagonal lattice; equal radii, or
    /// radii uniform in [1.5, 1.9]).
    NearFlat,
    /// Random balls, a part of them repeated in clusters of copies a few units in the last
    /// place apart (one to three of x, y, z, r moved by one to four ulps), as the symmetry
    /// expansion of a crystal structure makes them at special positions. Half the inputs are
    /// built with `merge_within` = 1e-9 (`param` bit 7), which must leave no two balls within
    /// it both unmerged (checked by the run, beside the checker's check of each merge).
    UlpCopies,
}

pub const KINDS: [Kind; 11] = [
    Kind::Random,
    Kind::Grid05,
    Kind::Grid001,
    Kind::Duplicates,
    Kind::NearDuplicates,
    Kind::Scaled,
    Kind::ZeroRadii,
    Kind::Invalid,
    Kind::Flat,
    Kind::NearFlat,
    Kind::UlpCopies,
];

/// One decoded input.
#[derive(Clone, Debug)]
pub struct Input {
    pub kind: Kind,
    pub balls: Vec<evd_ball>,
    pub options: evd_options,
}

/// Reads the fuzz bytes, then a splitmix64 stream seeded from them.
struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
    state: u64,
}

impl<'a> Reader<'a> {
    fn new(data: &'a [u8]) -> Self {
        // FNV-1a of the input seeds the continuation stream.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for &b in data {
            h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
        Reader {
            data,
            pos: 0,
            state: h,
        }
    }

    fn splitmix(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn u8(&mut self) -> u8 {
        if self.pos < self.data.len() {
            self.pos += 1;
            self.data[self.pos - 1]
        } else {
            self.splitmix() as u8
        }
    }

    fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }

    fn u64(&mut self) -> u64 {
        if self.pos + 8 <= self.data.len() {
            let mut b = [0u8; 8];
            b.copy_from_slice(&self.data[self.pos..self.pos + 8]);
            self.pos += 8;
            u64::from_le_bytes(b)
        } else {
            self.pos = self.data.len();
            self.splitmix()
        }
    }

    /// Uniform in [0, 1) with 53 random bits.
    fn unit(&mut self) -> f64 {
        (self.u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

/// `v` moved by `steps` units in the last place (towards +∞ for positive steps).
fn ulps_from(v: f64, steps: i32) -> f64 {
    let mut out = v;
    for _ in 0..steps.unsigned_abs() {
        out = if steps > 0 { out.next_up() } else { out.next_down() };
    }
    out
}

/// A copy of `b` with one to three of its values moved by one to four ulps, the radius never
/// below zero.
fn ulp_copy(r: &mut Reader, b: evd_ball) -> evd_ball {
    let mut values = [b.x, b.y, b.z, b.r];
    let moved = 1 + r.u8() % 3;
    for _ in 0..moved {
        let field = (r.u8() % 4) as usize;
        let steps = 1 + i32::from(r.u8() % 4);
        let steps = if r.u8() & 1 == 0 { steps } else { -steps };
        values[field] = ulps_from(values[field], steps);
    }
    values[3] = values[3].max(0.0);
    evd_ball { x: values[0], y: values[1], z: values[2], r: values[3] }
}

fn random_ball(r: &mut Reader) -> evd_ball {
    evd_ball {
        x: r.range(-5.0, 5.0),
        y: r.range(-5.0, 5.0),
        z: r.range(-5.0, 5.0),
        r: r.range(0.0, 2.0),
    }
}

/// A ball of the flat layout `param % 6` picks (see [`Kind::Flat`]); the plane's level, the
/// shared radius and the axis come from `param` too, so that all balls of an input share them.
fn flat_ball(r: &mut Reader, param: u8) -> evd_ball {
    let level = f64::from(param / 6 % 4) - 1.5;
    let radius = 0.25 + f64::from(param / 24) * 0.2;
    let snap = |x: f64, step: f64| (x / step).round() * step;
    let (u, v) = (r.range(-5.0, 5.0), r.range(-5.0, 5.0));
    let (x, y, z, rad) = match param % 6 {
        0 => (u, v, level, radius),
        1 => (level, snap(u, 0.5), snap(v, 0.5), radius),
        2 => (snap(u, 1.0 / 64.0), 4.0 - snap(u, 1.0 / 64.0), snap(v, 1.0 / 64.0), radius),
        3 => (0.0, u, 0.0, radius),
        4 => (level, level, u, r.range(0.0, 2.0)),
        _ => {
            let s = snap(u, 1.0 / 64.0);
            (1.0 + s, 2.0 - 2.0 * s, 0.5 + 2.0 * s, r.range(0.1, 2.5))
        }
    };
    evd_ball { x, y, z, r: rad }
}

/// Ball `i` of a near-flat sheet (see [`Kind::NearFlat`]): `param` bit 0 picks the lattice,
/// bit 1 equal radii; the sheet is tilted about x, then turned about z.
fn near_flat_ball(r: &mut Reader, param: u8, i: usize, tilt: f64, turn: f64) -> evd_ball {
    let (x, y) = if param & 1 == 0 {
        let (col, row) = ((i % 7) as f64, (i / 7) as f64);
        (col * 2.13, row * 2.46 + if i % 2 == 1 { 1.23 } else { 0.0 })
    } else {
        (r.range(0.0, 12.0), r.range(0.0, 12.0))
    };
    let (y, z) = (y * tilt.cos(), y * tilt.sin());
    let round = |v: f64| (v * 1000.0).round() / 1000.0;
    let rad = if param & 2 == 0 { 1.7 } else { round(r.range(1.5, 1.9)) };
    evd_ball { x: round(x * turn.cos() - y * turn.sin()), y: round(x * turn.sin() + y * turn.cos()), z: round(z), r: rad }
}

/// The kinds named in `EVD_FUZZ_KINDS` (comma-separated, as printed in the stats, e.g.
/// `Random,Grid001`), or all kinds when it is unset or empty. Unknown names are an error.
pub fn kinds_from_env() -> Vec<Kind> {
    let v = std::env::var("EVD_FUZZ_KINDS").unwrap_or_default();
    let picked: Vec<Kind> = v
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|name| {
            *KINDS
                .iter()
                .find(|k| format!("{k:?}").eq_ignore_ascii_case(name))
                .unwrap_or_else(|| {
                    panic!("EVD_FUZZ_KINDS: unknown kind {name:?} (kinds: {KINDS:?})")
                })
        })
        .collect();
    if picked.is_empty() {
        KINDS.to_vec()
    } else {
        picked
    }
}

/// Decodes fuzz bytes into an input of any kind. Every byte string decodes to something.
pub fn decode(data: &[u8]) -> Input {
    decode_among(data, &KINDS)
}

/// Decodes fuzz bytes into an input of one of `kinds` (byte 0 picks among them).
pub fn decode_among(data: &[u8], kinds: &[Kind]) -> Input {
    let mut rd = Reader::new(data);
    let kind = kinds[rd.u8() as usize % kinds.len()];
    let n = rd.u8() as usize % 65;
    let opt = rd.u8();
    let param = rd.u8();
    let mut balls: Vec<evd_ball> = Vec::with_capacity(n);
    let mut scale = 1.0;
    let mut merge_within = 0.0;
    match kind {
        Kind::Random => {
            for _ in 0..n {
                balls.push(random_ball(&mut rd));
            }
        }
        Kind::Grid05 | Kind::Grid001 => {
            let (step, half) = if kind == Kind::Grid05 {
                (0.5, 8)
            } else {
                (0.001, 4000)
            };
            let span = 2 * half + 1;
            let rspan = if kind == Kind::Grid05 { 5 } else { 2001 };
            for _ in 0..n {
                let mut c = [0.0; 3];
                for v in &mut c {
                    *v = (i32::from(rd.u16()) % span - half) as f64 * step;
                }
                let rad = (i32::from(rd.u16()) % rspan) as f64 * step;
                balls.push(evd_ball {
                    x: c[0],
                    y: c[1],
                    z: c[2],
                    r: rad,
                });
            }
        }
        Kind::Duplicates | Kind::NearDuplicates => {
            // `distinct` originals (at least one when n > 0), the rest copies of them.
            let distinct = if n == 0 { 0 } else { 1 + param as usize % n };
            for _ in 0..distinct {
                balls.push(random_ball(&mut rd));
            }
            while balls.len() < n {
                let mut b = balls[rd.u8() as usize % distinct];
                if kind == Kind::NearDuplicates {
                    let delta = f64::from(1 + rd.u8() % 3) * 1e-12;
                    match rd.u8() % 5 {
                        0 => b.x += delta,
                        1 => b.y -= delta,
                        2 => b.z += delta,
                        3 => b.r += delta,
                        _ => {
                            b.x += delta;
                            b.r += delta;
                        }
                    }
                }
                balls.push(b);
            }
            // Copies anywhere in the order, not only at the end.
            for i in (1..balls.len()).rev() {
                let j = rd.u8() as usize % (i + 1);
                balls.swap(i, j);
            }
        }
        Kind::UlpCopies => {
            // Originals, then clusters of copies of a few of them, shuffled.
            let distinct = if n == 0 { 0 } else { 1 + param as usize % n };
            for _ in 0..distinct {
                balls.push(random_ball(&mut rd));
            }
            while balls.len() < n {
                let original = balls[rd.u8() as usize % distinct];
                let copies = 1 + rd.u8() as usize % 4;
                for _ in 0..copies.min(n - balls.len()) {
                    let copy = ulp_copy(&mut rd, original);
                    balls.push(copy);
                }
            }
            for i in (1..balls.len()).rev() {
                let j = rd.u8() as usize % (i + 1);
                balls.swap(i, j);
            }
            if param & 0x80 != 0 {
                merge_within = 1e-9;
            }
        }
        Kind::Scaled => {
            scale = 10f64.powi(i32::from(param % 13) - 6);
            let offset = if param & 0x80 != 0 { 1e3 * scale } else { 0.0 };
            for _ in 0..n {
                let b = random_ball(&mut rd);
                balls.push(evd_ball {
                    x: b.x * scale + offset,
                    y: b.y * scale - offset,
                    z: b.z * scale + offset,
                    r: b.r * scale,
                });
            }
        }
        Kind::ZeroRadii => {
            let mixed = param & 1 != 0;
            for _ in 0..n {
                let mut b = random_ball(&mut rd);
                if !mixed || rd.u8() & 1 == 0 {
                    b.r = 0.0;
                }
                balls.push(b);
            }
        }
        Kind::Flat => {
            for _ in 0..n {
                balls.push(flat_ball(&mut rd, param));
            }
        }
        Kind::NearFlat => {
            let (tilt, turn) = (rd.range(0.0, 3.2), rd.range(0.0, 3.2));
            for i in 0..n {
                balls.push(near_flat_ball(&mut rd, param, i, tilt, turn));
            }
        }
        Kind::Invalid => {
            let n = n.max(1);
            for _ in 0..n {
                balls.push(random_ball(&mut rd));
            }
            let poisoned = 1 + param as usize % 3;
            for _ in 0..poisoned {
                let i = rd.u8() as usize % n;
                // Non-finite values anywhere; negative ones as radii (a negative coordinate is
                // valid, and -0.0 is a valid radius).
                let field = rd.u8() % 4;
                let bad = match rd.u8() % 8 {
                    0 => f64::NAN,
                    1 => f64::INFINITY,
                    2 => f64::NEG_INFINITY,
                    3 => -1.0,
                    4 => -f64::MIN_POSITIVE,
                    5 => -5e-324,
                    6 => -0.0,
                    _ => -1e300,
                };
                match (field, bad.is_finite()) {
                    (0, false) => balls[i].x = bad,
                    (1, false) => balls[i].y = bad,
                    (2, false) => balls[i].z = bad,
                    _ => balls[i].r = bad,
                }
            }
            // An option out of its domain too (checked before the balls), or -0.0, valid.
            if param & 0x40 != 0 {
                merge_within = [f64::NAN, -1e-9, f64::INFINITY, -0.0][usize::from(rd.u8() % 4)];
            }
        }
    }
    let grid_cell = if opt < 224 {
        0.0
    } else {
        f64::from(opt - 223) * 0.25 * scale
    };
    Input {
        kind,
        balls,
        options: evd_options { grid_cell, merge_within, ..evd_options::defaults() },
    }
}

/// The status `evd_build` must return for these balls by the input rules (README): the first
/// ball with a non-finite coordinate or radius, or one beyond `evd::MAX_MAGNITUDE`, gives
/// `EVD_ERR_NON_FINITE`, with a negative
/// radius `EVD_ERR_NEGATIVE_RADIUS`; else the build may succeed or report a degenerate input.
/// `None` when the input is valid.
pub fn expected_rejection(balls: &[evd_ball]) -> Option<evd_status> {
    expected_rejection_with(balls, &evd_options::defaults())
}

/// [`expected_rejection`] with `options`, which `evd_build` checks first: a `merge_within`
/// that is not finite or is below zero gives `EVD_ERR_INVALID_OPTIONS`.
pub fn expected_rejection_with(balls: &[evd_ball], options: &evd_options) -> Option<evd_status> {
    if !(options.merge_within.is_finite() && options.merge_within >= 0.0) {
        return Some(evd_status::EVD_ERR_INVALID_OPTIONS);
    }
    for b in balls {
        if ![b.x, b.y, b.z, b.r].iter().all(|v| v.is_finite() && v.abs() <= evd::MAX_MAGNITUDE) {
            return Some(evd_status::EVD_ERR_NON_FINITE);
        }
        if b.r < 0.0 {
            return Some(evd_status::EVD_ERR_NEGATIVE_RADIUS);
        }
    }
    None
}

/// The balls as Rust source (`Ball::new([x, y, z], r)` lines, values exact), for pasting a
/// failing case into `tests/fuzz_regressions.rs`.
pub fn rust_literal(balls: &[evd_ball]) -> String {
    let mut s = String::from("[\n");
    for b in balls {
        let _ = writeln!(
            s,
            "    Ball::new([{:?}, {:?}, {:?}], {:?}),",
            b.x, b.y, b.z, b.r
        );
    }
    s.push(']');
    s
}

/// What one run gave.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Built, read back, identical to the Rust build, passed the checker: with `vertices`
    /// vertices, `unproven` of which the build did not prove empty
    /// ([`Diagram::unproven_vertices`]).
    Ok { vertices: usize, unproven: usize },
    /// `EVD_ERR_DEGENERATE`: allowed for valid input.
    Degenerate,
    /// Invalid input rejected with the right status.
    Rejected,
    /// Built, but the checker found violations, and the run counts those instead of failing
    /// (`EVD_FUZZ_CHECKER=count`). The message is the finding.
    CheckerFailure(String),
}

/// Whether checker violations are counted (`EVD_FUZZ_CHECKER=count`) rather than crashes.
pub fn count_checker_failures_from_env() -> bool {
    match std::env::var("EVD_FUZZ_CHECKER").as_deref() {
        Ok("count") => true,
        Ok("") | Ok("crash") | Err(_) => false,
        Ok(other) => panic!("EVD_FUZZ_CHECKER: {other:?} (crash or count)"),
    }
}

/// Counters per kind: runs, OK, degenerate, rejected, checker failures (counted).
pub struct Stats {
    counts: [[AtomicU64; 8]; KINDS.len()],
}

impl Stats {
    pub const fn new() -> Self {
        #[allow(clippy::declare_interior_mutable_const)]
        const Z: AtomicU64 = AtomicU64::new(0);
        #[allow(clippy::declare_interior_mutable_const)]
        const ROW: [AtomicU64; 8] = [Z, Z, Z, Z, Z, Z, Z, Z];
        Stats { counts: [ROW; KINDS.len()] }
    }

    pub fn record(&self, kind: Kind, outcome: &Outcome) {
        let k = KINDS.iter().position(|&x| x == kind).unwrap();
        let col = match outcome {
            Outcome::Ok { .. } => 1,
            Outcome::Degenerate => 2,
            Outcome::Rejected => 3,
            Outcome::CheckerFailure(_) => 4,
        };
        self.counts[k][0].fetch_add(1, Ordering::Relaxed);
        self.counts[k][col].fetch_add(1, Ordering::Relaxed);
        if let Outcome::Ok { vertices, unproven } = *outcome {
            self.counts[k][5].fetch_add(u64::from(unproven > 0), Ordering::Relaxed);
            self.counts[k][6].fetch_add(vertices as u64, Ordering::Relaxed);
            self.counts[k][7].fetch_add(unproven as u64, Ordering::Relaxed);
        }
    }

    /// One line per kind: `kind runs ok degenerate (percent) rejected checker-failures
    /// unproven vertices/unproven-vertices` (unproven: the runs built with vertices whose
    /// emptiness is not proven; then the vertices of all runs built, and how many of them).
    pub fn report(&self) -> String {
        let mut s = String::from(
            "evd-fuzz stats: kind runs ok degenerate rejected checker-failures unproven vertices/unproven\n",
        );
        for (k, row) in KINDS.iter().zip(&self.counts) {
            let v: Vec<u64> = row.iter().map(|c| c.load(Ordering::Relaxed)).collect();
            let pct = if v[0] == 0 {
                0.0
            } else {
                100.0 * v[2] as f64 / v[0] as f64
            };
            let _ = writeln!(
                s,
                "evd-fuzz stats: {:<15} {:>8} {:>8} {:>8} ({pct:5.1}%) {:>8} {:>8} {:>8} {}/{}",
                format!("{k:?}"),
                v[0],
                v[1],
                v[2],
                v[3],
                v[4],
                v[5],
                v[6],
                v[7]
            );
        }
        s
    }
}

impl Default for Stats {
    fn default() -> Self {
        Self::new()
    }
}

fn last_error() -> String {
    // SAFETY: evd_last_error returns a valid NUL-terminated string owned by evd.
    unsafe { CStr::from_ptr(evd_last_error()) }
        .to_string_lossy()
        .into_owned()
}

/// Borrows one array of a diagram through its C accessor.
///
/// # Safety
/// `d` must be a live diagram from `evd_build`.
unsafe fn array<'a, T>(
    d: *const evd_diagram,
    f: unsafe extern "C" fn(*const evd_diagram, *mut *const T, *mut usize) -> evd_status,
) -> &'a [T] {
    let mut p: *const T = std::ptr::null();
    let mut n: usize = usize::MAX;
    let s = unsafe { f(d, &mut p, &mut n) };
    assert_eq!(s, evd_status::EVD_OK, "accessor failed: {}", last_error());
    if n == 0 {
        assert!(p.is_null(), "empty array with a non-NULL pointer");
        &[]
    } else {
        assert!(!p.is_null(), "array of {n} with a NULL pointer");
        unsafe { std::slice::from_raw_parts(p, n) }
    }
}

fn bits3(v: [f64; 3]) -> [u64; 3] {
    v.map(f64::to_bits)
}

/// Compares the C arrays of `c` with the Rust diagram `d` of the same input, bitwise.
///
/// # Safety
/// `c` must be a live diagram from `evd_build`.
unsafe fn compare_with_rust(c: *const evd_diagram, d: &Diagram) -> Result<(), String> {
    let mut counts = evd_counts::default();
    let s = unsafe { evd_diagram_counts(c, &mut counts) };
    if s != evd_status::EVD_OK {
        return Err(format!("evd_diagram_counts: {s:?}"));
    }
    let want = evd_counts {
        balls: d.balls().len(),
        hidden: d.hidden_count(),
        vertices: d.vertices().len(),
        edges: d.edges().len(),
        faces: d.faces().len(),
        components: d.components() as usize,
    };
    if counts != want {
        return Err(format!("counts {counts:?}, Rust build {want:?}"));
    }
    let vs: &[evd_vertex] = unsafe { array(c, evd_diagram_vertices) };
    let spheres: &[u8] = unsafe { array(c, evd_diagram_vertex_spheres) };
    if spheres != d.vertex_spheres() {
        return Err(format!("vertex spheres: C {spheres:?}, Rust {:?}", d.vertex_spheres()));
    }
    let unproven: &[u32] = unsafe { array(c, evd_diagram_unproven_vertices) };
    if unproven != d.unproven_vertices() {
        return Err(format!("unproven vertices: C {unproven:?}, Rust {:?}", d.unproven_vertices()));
    }
    for (i, (a, b)) in vs.iter().zip(d.vertices()).enumerate() {
        if a.balls != b.balls
            || bits3(a.center) != bits3(b.center)
            || a.radius.to_bits() != b.radius.to_bits()
        {
            return Err(format!("vertex {i}: C {a:?}, Rust {b:?}"));
        }
    }
    let es: &[evd_edge] = unsafe { array(c, evd_diagram_edges) };
    for (i, (a, b)) in es.iter().zip(d.edges()).enumerate() {
        let mut kind = u32::MAX;
        let s = unsafe { evd_diagram_edge_kind(c, i as u32, &mut kind) };
        if a.gates != b.gates || a.start != b.start || a.end != b.end || (s, kind) != (evd_status::EVD_OK, d.edge_kind(i) as u32) {
            return Err(format!("edge {i}: C {a:?} kind {kind} ({s:?}), Rust {b:?} {:?}", d.edge_kind(i)));
        }
    }
    let fs: &[evd_face] = unsafe { array(c, evd_diagram_faces) };
    for (i, (a, b)) in fs.iter().zip(d.faces()).enumerate() {
        if a.balls != b.balls {
            return Err(format!("face {i}: C {a:?}, Rust {b:?}"));
        }
    }
    let fe: &[u32] = unsafe { array(c, evd_diagram_face_edges) };
    let fe_start: &[u32] = unsafe { array(c, evd_diagram_face_edge_offsets) };
    if fe != d.face_edge_list() || fe_start != d.face_edge_offsets() {
        return Err("face-edge lists differ".into());
    }
    let bs: &[evd_ball_info] = unsafe { array(c, evd_diagram_balls) };
    if bs.len() != d.ball_info().len() {
        return Err(format!(
            "{} ball infos, Rust {}",
            bs.len(),
            d.ball_info().len()
        ));
    }
    for (i, (a, b)) in bs.iter().zip(d.ball_info()).enumerate() {
        let flags = if b.hidden() { EVD_BALL_HIDDEN } else { 0 }
            | if b.bounded() { EVD_BALL_BOUNDED } else { 0 }
            | if b.merged() { EVD_BALL_MERGED } else { 0 };
        if a.flags != flags || a.hidden_by != b.hidden_by {
            return Err(format!("ball {i}: C {a:?}, Rust {b:?}"));
        }
    }
    let bf: &[u32] = unsafe { array(c, evd_diagram_ball_faces) };
    let bf_start: &[u32] = unsafe { array(c, evd_diagram_ball_face_offsets) };
    if bf != d.ball_face_list() || bf_start != d.ball_face_offsets() {
        return Err("ball-face lists differ".into());
    }
    Ok(())
}

/// Runs one input: `evd_build` through the C ABI, then the checks. `Err` is a finding (a crash
/// for the fuzzer) with a message that includes the balls as Rust source.
pub fn run(input: &Input) -> Result<Outcome, String> {
    run_with(input, false)
}

/// Whether the merging left two balls within `merge_within` of each other both unmerged (the
/// checker verifies each merge, not that every copy was merged): an error naming them.
fn unmerged_copies(d: &Diagram, balls: &[Ball]) -> Result<(), String> {
    let within = d.merge_within();
    if !(within > 0.0) {
        return Ok(());
    }
    let kept: Vec<usize> = (0..balls.len()).filter(|&i| !d.ball_info()[i].merged()).collect();
    for (k, &i) in kept.iter().enumerate() {
        if let Some(&j) = kept[k + 1..].iter().find(|&&j| evd::predicates::merges(&balls[i], &balls[j], within)) {
            return Err(format!("balls {i} and {j} are within merge_within {within:e} of each other, and neither was merged"));
        }
    }
    Ok(())
}

/// [`run`], with checker violations reported as [`Outcome::CheckerFailure`] instead of `Err`
/// when `count_checker_failures` is set. Panics, wrong statuses and a C view that differs from
/// the Rust build stay findings.
pub fn run_with(input: &Input, count_checker_failures: bool) -> Result<Outcome, String> {
    let fail = |what: String| {
        Err(format!(
            "{what}\nkind {:?}, {} balls, grid_cell {:?}, merge_within {:?}\nballs: {}",
            input.kind,
            input.balls.len(),
            input.options.grid_cell,
            input.options.merge_within,
            rust_literal(&input.balls)
        ))
    };
    let mut out: *mut evd_diagram = std::ptr::dangling_mut();
    // SAFETY: the pointers are valid for the call.
    let status = unsafe {
        evd_build(
            input.balls.as_ptr(),
            input.balls.len(),
            &input.options,
            &mut out,
        )
    };
    let expected = expected_rejection_with(&input.balls, &input.options);
    if status != evd_status::EVD_OK {
        let msg = last_error();
        if !out.is_null() {
            return fail(format!(
                "evd_build failed with {status:?} but left *out non-NULL"
            ));
        }
        if msg.is_empty() {
            return fail(format!(
                "evd_build failed with {status:?} and an empty evd_last_error"
            ));
        }
        return match (expected, status) {
            (Some(want), got) if got == want => Ok(Outcome::Rejected),
            (Some(want), got) => fail(format!(
                "invalid input: expected {want:?}, got {got:?}: {msg}"
            )),
            (None, evd_status::EVD_ERR_DEGENERATE) => Ok(Outcome::Degenerate),
            (None, got) => fail(format!("valid input: evd_build returned {got:?}: {msg}")),
        };
    }
    // Built: the C view must equal a Rust build of the same balls, which must pass the checker.
    let mut checker_failure = None;
    let result = (|| {
        if let Some(want) = expected {
            return Err(format!("invalid input accepted (expected {want:?})"));
        }
        if out.is_null() {
            return Err("EVD_OK with a NULL diagram".to_string());
        }
        let balls: Vec<Ball> = input
            .balls
            .iter()
            .map(|b| Ball::new([b.x, b.y, b.z], b.r))
            .collect();
        let options = Options {
            grid_cell: input.options.grid_cell,
            merge_within: input.options.merge_within,
            ..Options::default()
        };
        let d = Diagram::build(&balls, &options).map_err(|e| {
            format!("evd_build succeeded, Diagram::build of the same balls failed: {e}")
        })?;
        // SAFETY: `out` is the live diagram just built.
        unsafe { compare_with_rust(out, &d) }
            .map_err(|e| format!("C view differs from the Rust build: {e}"))?;
        unmerged_copies(&d, &balls)?;
        if let Err(msgs) = evd::check::check(&d) {
            let m = format!(
                "checker: {} violation(s):\n  {}",
                msgs.len(),
                msgs.join("\n  ")
            );
            if !count_checker_failures {
                return Err(m);
            }
            checker_failure = Some(m);
        }
        Ok((d.vertices().len(), d.unproven_vertices().len()))
    })();
    // SAFETY: `out` is NULL or the diagram built above, freed once.
    unsafe { evd_diagram_free(out) };
    match (result, checker_failure) {
        (Ok((vertices, unproven)), None) => Ok(Outcome::Ok { vertices, unproven }),
        (Ok(_), Some(m)) => Ok(Outcome::CheckerFailure(format!(
            "{m}\nkind {:?}, {} balls, grid_cell {:?}, merge_within {:?}\nballs: {}",
            input.kind,
            input.balls.len(),
            input.options.grid_cell,
            input.options.merge_within,
            rust_literal(&input.balls)
        ))),
        (Err(e), _) => fail(e),
    }
}
