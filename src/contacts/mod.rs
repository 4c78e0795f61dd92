//! Molecular quantities from the diagram of atoms: contact areas between atoms, solvent
//! accessible surface (SAS) areas and the volumes of the atoms' regions inside their SAS balls.
//!
//! Works on balls (it needs no atom identities), so it is not behind the `molecule` feature.
//! The probe radius p (1.4 Å by default) grows every ball to its SAS ball, radius r + p.
//!
//! - **Contact area** of a face between balls a and b: the area of the part of the face within
//!   distance p of the two balls (inside both SAS balls: on the face the two conditions are
//!   one, since the distances to a and b are equal there). In canonical position that part
//!   projects to a disk `ρ ≤ R` (see `pair.rs`), so the face ∩ disk is bounded by pieces of
//!   the face's edges (those with radius ≤ p) and arcs of the circle ρ = R. Its area is
//!   `∮ Φ(ρ) dϑ` along that boundary (Green's theorem with a radial field, closed-form Φ).
//!   Edge pieces are integrated on the exact conic with Gauss–Legendre nodes; which circle
//!   arcs are inside the face follows from the direction in which the (oriented) face
//!   boundary crosses the circle, and when it does not cross, from one nearest-ball test. No
//!   face is meshed.
//! - **Cone volumes**: the same boundary integral gives `(1/3)∫ (x − c)·n dA` over the contact
//!   patch for each of the two centres: the signed volume of the cone from the ball's centre
//!   over the patch.
//! - **SAS area** of ball i: the area of its SAS sphere not inside any other ball's SAS ball,
//!   which is exactly its part in region i (a point at distance p from ball i is in region i
//!   iff it is at distance ≥ p from every other ball). Computed independently of the diagram
//!   by Shrake–Rupley: a golden-spiral point set on each sphere.
//! - **Volume** of region i inside its SAS ball, by the divergence theorem with apex c_i:
//!   `(r_i + p)·SAS_i / 3 + Σ cone volumes of i's contacts` (on the SAS sphere (x − c)·n = r + p).
//!   [`monte_carlo_volume`] estimates the same volume by sampling, for checks.
//!
//! Hidden balls (inside another ball) have no region: zero area and volume.

mod edges;
mod neighbors;
mod pair;
mod sas;

use std::f64::consts::TAU;

pub use sas::{golden_spiral, monte_carlo_volume, sas_areas};

use edges::{near_part, Crossing, Node};
use neighbors::Neighbors;
use pair::{dist, dot, scale, sub, PairFrame};

use crate::{Diagram, NONE};

/// The default probe radius (water), Å.
pub const DEFAULT_PROBE: f64 = 1.4;

/// Parameters of [`contacts`] and [`atom_measures`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactOptions {
    /// Probe radius p: balls grow to radius r + p.
    pub probe: f64,
    /// Pieces of an edge longer than this get their own 5-point Gauss rule.
    pub max_edge_length: f64,
    /// Points per sphere for the Shrake–Rupley SAS areas.
    pub sas_points: usize,
}

impl Default for ContactOptions {
    fn default() -> Self {
        ContactOptions {
            probe: DEFAULT_PROBE,
            max_edge_length: 0.5,
            sas_points: 2000,
        }
    }
}

/// The contact of two balls across one face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// The face index in the diagram.
    pub face: u32,
    /// The two balls (the face's, ascending).
    pub balls: [u32; 2],
    /// Area of the face within distance p of both balls.
    pub area: f64,
    /// For each ball, the signed volume of the cone from its centre over the contact patch.
    pub cone_volumes: [f64; 2],
}

/// Every contact with positive area, in face order, and how many faces looked inconsistent.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ContactSet {
    pub contacts: Vec<Contact>,
    /// Faces whose boundary crossed the SAS circle an odd number of times, or whose area came
    /// out clearly negative (an inconsistent diagram or a numerical failure). 0 normally.
    pub anomalies: usize,
}

/// Per-ball results.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AtomMeasure {
    /// The SAS area (Shrake–Rupley).
    pub sas_area: f64,
    /// The volume of the ball's region inside its SAS ball.
    pub volume: f64,
    /// The sum of the ball's contact areas.
    pub contact_area: f64,
}

/// Why the options cannot be used, if they cannot.
pub fn options_problem(o: &ContactOptions) -> Option<String> {
    if !(o.probe.is_finite() && o.probe >= 0.0) {
        return Some(format!("probe = {} (must be finite and >= 0)", o.probe));
    }
    if !(o.max_edge_length.is_finite() && o.max_edge_length > 0.0) {
        return Some(format!("max_edge_length = {} (must be finite and > 0)", o.max_edge_length));
    }
    if o.sas_points == 0 {
        return Some("sas_points = 0 (must be > 0)".into());
    }
    None
}

#[derive(Clone, Copy, Debug)]
struct FaceSum {
    sum: [f64; 3],
    theta_sum: f64,
    min_theta: f64,
    min_inward: bool,
    crossings: u32,
}

impl Default for FaceSum {
    fn default() -> Self {
        FaceSum { sum: [0.0; 3], theta_sum: 0.0, min_theta: f64::INFINITY, min_inward: false, crossings: 0 }
    }
}

impl FaceSum {
    fn merge(&mut self, o: &FaceSum) {
        for k in 0..3 {
            self.sum[k] += o.sum[k];
        }
        self.theta_sum += o.theta_sum;
        if o.min_theta < self.min_theta {
            self.min_theta = o.min_theta;
            self.min_inward = o.min_inward;
        }
        self.crossings += o.crossings;
    }
}

/// Adds edge `e`'s boundary integrals and SAS-circle crossings to the sums of its faces
/// `list`.
#[allow(clippy::too_many_arguments)]
fn add_edge(
    d: &Diagram,
    e: usize,
    list: &[u32],
    frames: &[Option<PairFrame>],
    o: &ContactOptions,
    nodes: &mut Vec<Node>,
    crossings: &mut Vec<Crossing>,
    sums: &mut [FaceSum],
) {
    let (balls, faces) = (d.balls(), d.faces());
    let Some(curve) = d.edge_curve(e) else { return };
    near_part(&curve, o.probe, o.max_edge_length, nodes, crossings);
    if nodes.is_empty() {
        return;
    }
    let gates = d.edges()[e].gates;
    for &f in list {
        let frame = frames[f as usize].as_ref().unwrap();
        let pair = faces[f as usize].balls;
        let third = gates.iter().copied().find(|g| !pair.contains(g)).unwrap_or(NONE);
        if third == NONE {
            continue;
        }
        let sign = orientation(frame, nodes, balls[pair[0] as usize].center, balls[third as usize].center);
        let acc = &mut sums[f as usize];
        for n in nodes.iter() {
            let [x, y] = frame.project(n.point);
            let [tx, ty] = frame.project_vector(n.weighted_tangent);
            let w = sign * (x * ty - y * tx);
            let v = frame.phi_over_rho_sq(x * x + y * y);
            for k in 0..3 {
                acc.sum[k] += w * v[k];
            }
        }
        for c in crossings.iter() {
            let [x, y] = frame.project(c.point);
            let theta = y.atan2(x);
            let outward = c.leaving == (sign > 0.0);
            acc.theta_sum += if outward { -theta } else { theta };
            if theta < acc.min_theta {
                acc.min_theta = theta;
                acc.min_inward = !outward;
            }
            acc.crossings += 1;
        }
    }
}

pub(crate) fn visible(d: &Diagram) -> Vec<bool> {
    d.ball_info().iter().map(|b| !b.hidden()).collect()
}

/// The contact areas (and cone volumes) of every face of `d`.
///
/// # Panics
/// If the options are invalid ([`options_problem`]).
pub fn contacts(d: &Diagram, o: &ContactOptions) -> ContactSet {
    if let Some(problem) = options_problem(o) {
        panic!("contacts: {problem}");
    }
    let p = o.probe;
    let balls = d.balls();
    let neighbors = Neighbors::new(balls, &visible(d), p);
    let faces = d.faces();
    let frames: Vec<Option<PairFrame>> = faces
        .iter()
        .map(|f| PairFrame::new(&balls[f.balls[0] as usize], &balls[f.balls[1] as usize], p))
        .collect();
    // Edge -> faces with a possible contact (CSR).
    let ne = d.edges().len();
    let mut starts = vec![0u32; ne + 1];
    for (f, frame) in frames.iter().enumerate() {
        if frame.is_some() {
            for &e in d.face_edges(f) {
                starts[e as usize + 1] += 1;
            }
        }
    }
    for e in 0..ne {
        starts[e + 1] += starts[e];
    }
    let mut fill = starts.clone();
    let mut edge_faces = vec![0u32; starts[ne] as usize];
    for (f, frame) in frames.iter().enumerate() {
        if frame.is_some() {
            for &e in d.face_edges(f) {
                edge_faces[fill[e as usize] as usize] = f as u32;
                fill[e as usize] += 1;
            }
        }
    }
    let edge_work = |range: std::ops::Range<usize>| -> Vec<FaceSum> {
        let mut sums = vec![FaceSum::default(); faces.len()];
        let (mut nodes, mut crossings) = (Vec::<Node>::new(), Vec::<Crossing>::new());
        for e in range {
            let list = &edge_faces[starts[e] as usize..starts[e + 1] as usize];
            if !list.is_empty() {
                add_edge(d, e, list, &frames, o, &mut nodes, &mut crossings, &mut sums);
            }
        }
        sums
    };
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).clamp(1, 8);
    let threads = if ne < 20_000 { 1 } else { threads };
    let sums = if threads == 1 {
        edge_work(0..ne)
    } else {
        let chunk = ne.div_ceil(threads);
        let parts: Vec<Vec<FaceSum>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..threads)
                .map(|t| {
                    let work = &edge_work;
                    s.spawn(move || work(t * chunk..((t + 1) * chunk).min(ne)))
                })
                .collect();
            handles.into_iter().map(|h| h.join().expect("contacts worker panicked")).collect()
        });
        let mut it = parts.into_iter();
        let mut total = it.next().unwrap();
        for part in it {
            for (t, p) in total.iter_mut().zip(part) {
                t.merge(&p);
            }
        }
        total
    };
    let mut out = ContactSet::default();
    for (f, face) in faces.iter().enumerate() {
        let Some(frame) = &frames[f] else { continue };
        let acc = &sums[f];
        let [a, b] = face.balls.map(|i| i as usize);
        let measure = if acc.crossings > 0 {
            if acc.crossings % 2 == 1 {
                out.anomalies += 1;
            }
            acc.theta_sum + if acc.min_inward { TAU } else { 0.0 }
        } else {
            let probe_point = frame.lift(frame.rho_max, 0.0);
            if in_face(d, &neighbors, a, b, probe_point) {
                TAU
            } else {
                0.0
            }
        };
        let r2 = frame.rho_max * frame.rho_max;
        let rim = frame.phi_over_rho_sq(r2).map(|v| v * r2 * measure);
        let total = [0, 1, 2].map(|k| acc.sum[k] + rim[k]);
        let scale_ = r2.max(1e-300);
        let mut area = total[0];
        if area < 0.0 {
            if area < -1e-9 * scale_ {
                out.anomalies += 1;
            }
            area = 0.0;
        }
        if area > 0.0 {
            out.contacts.push(Contact {
                face: f as u32,
                balls: face.balls,
                area,
                cone_volumes: [total[1] / 3.0, total[2] / 3.0],
            });
        }
    }
    out
}

/// +1 when the face of `frame` lies to the left of the edge (as traversed by the nodes) in
/// the canonical plane, −1 otherwise. The face is where the third gate is farther than the
/// face's balls: the side into which `|x − c_k| − |x − c_a|` grows.
fn orientation(frame: &PairFrame, nodes: &[Node], ca: [f64; 3], ck: [f64; 3]) -> f64 {
    let n = &nodes[nodes.len() / 2];
    let [x, y] = frame.project(n.point);
    let [tx, ty] = frame.project_vector(n.weighted_tangent);
    let left = frame.lift_vector(x, y, -ty, tx);
    let unit = |c: [f64; 3]| {
        let v = sub(n.point, c);
        scale(v, 1.0 / dot(v, v).sqrt())
    };
    let grad = sub(unit(ck), unit(ca));
    if dot(grad, left) >= 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// Whether `x` (a point on the sheet of a and b within distance p of them) belongs to their
/// face: no other ball is nearer.
fn in_face(d: &Diagram, neighbors: &Neighbors, a: usize, b: usize, x: [f64; 3]) -> bool {
    let balls = d.balls();
    let own = dist(x, balls[a].center) - balls[a].radius;
    neighbors.of(a).iter().all(|&k| {
        let k = k as usize;
        k == b || dist(x, balls[k].center) - balls[k].radius >= own
    })
}

/// Per-ball SAS area, volume inside the SAS ball and total contact area, from `set` (the
/// [`contacts`] of `d` with the same options) and Shrake–Rupley SAS areas.
pub fn atom_measures(d: &Diagram, set: &ContactSet, o: &ContactOptions) -> Vec<AtomMeasure> {
    let sas = sas_areas(d, o.probe, o.sas_points);
    let mut out: Vec<AtomMeasure> = d
        .balls()
        .iter()
        .zip(&sas)
        .map(|(b, &a)| AtomMeasure { sas_area: a, volume: (b.radius + o.probe) * a / 3.0, contact_area: 0.0 })
        .collect();
    for c in &set.contacts {
        for k in 0..2 {
            let m = &mut out[c.balls[k] as usize];
            m.volume += c.cone_volumes[k];
            m.contact_area += c.area;
        }
    }
    for (m, info) in out.iter_mut().zip(d.ball_info()) {
        if info.hidden() {
            *m = AtomMeasure::default();
        }
    }
    out
}
