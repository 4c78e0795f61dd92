//! Face meshes, face areas and region volumes (evd::geometry), checked against exact values
//! (equal radii: planar polygons and polyhedra), against the definition of the sheet and the
//! face (distances to the balls), and against Monte Carlo estimates.

mod common;

use common::*;
use evd::{Ball, Bound, Diagram, EdgeKind, Options, Resolution};

/// Balls of radius 1 on a jittered `k × k × k` grid of spacing 3.
fn equal_grid(k: usize, seed: u64) -> Vec<Ball> {
    let mut rng = Rng::new(seed);
    let mut balls = Vec::new();
    for i in 0..k {
        for j in 0..k {
            for l in 0..k {
                let c = [i, j, l].map(|v| 3.0 * v as f64 + rng.range(-0.4, 0.4));
                balls.push(Ball::new(c, 1.0));
            }
        }
    }
    balls
}

/// A bound around all balls and vertices, twice their extent.
fn bound_for(d: &Diagram) -> Bound {
    let points: Vec<[f64; 3]> = d
        .balls()
        .iter()
        .map(|b| b.center)
        .chain(d.vertices().iter().map(|v| v.center))
        .collect();
    let n = points.len() as f64;
    let c = points.iter().fold([0.0; 3], |m, p| [0, 1, 2].map(|k| m[k] + p[k] / n));
    let r = points.iter().map(|p| dist(*p, c)).fold(0.0, f64::max);
    Bound {
        center: c,
        radius: 2.0 * r + 1.0,
    }
}

fn resolution(d: &Diagram, h: f64) -> Resolution {
    Resolution {
        max_edge_length: h,
        bound: bound_for(d),
    }
}

fn ball_dist(b: &Ball, p: [f64; 3]) -> f64 {
    dist(p, b.center) - b.radius
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// Faces of bounded regions (their edges are all segments). Other faces with only segments can
/// reach vertices far out (nearly cospherical hull balls), too large to mesh finely in a test.
fn segment_faces(d: &Diagram) -> Vec<usize> {
    (0..d.faces().len())
        .filter(|&f| {
            let edges = d.face_edges(f);
            let balls = d.faces()[f].balls;
            balls.iter().any(|&b| d.ball_info()[b as usize].bounded())
                && edges.iter().all(|&e| d.edge_kind(e as usize) == EdgeKind::Segment)
        })
        .collect()
}

/// The vertex cycle of a face whose edges are segments forming one loop.
fn vertex_cycle(d: &Diagram, f: usize) -> Vec<[f64; 3]> {
    let mut edges: Vec<[u32; 2]> = d
        .face_edges(f)
        .iter()
        .map(|&e| [d.edges()[e as usize].start, d.edges()[e as usize].end])
        .collect();
    let first = edges.pop().unwrap();
    let mut cycle = vec![first[0], first[1]];
    while let Some(k) = edges.iter().position(|e| e.contains(cycle.last().unwrap())) {
        let e = edges.swap_remove(k);
        let next = if e[0] == *cycle.last().unwrap() { e[1] } else { e[0] };
        cycle.push(next);
    }
    assert!(edges.is_empty(), "face {f}: boundary is not one loop");
    assert_eq!(cycle.first(), cycle.last(), "face {f}: loop does not close");
    cycle.pop();
    cycle.iter().map(|&v| d.vertices()[v as usize].center).collect()
}

/// The area of a planar polygon: half the length of its vector area.
fn polygon_area(points: &[[f64; 3]]) -> f64 {
    let mut s = [0.0; 3];
    // Relative to the first point, to keep the cross products free of cancellation.
    for k in 1..points.len() {
        let c = cross(sub(points[k], points[0]), sub(points[(k + 1) % points.len()], points[0]));
        s = [0, 1, 2].map(|i| s[i] + c[i]);
    }
    0.5 * norm(s)
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

#[test]
fn equal_radii_faces_have_the_exact_polygon_area() {
    let d = Diagram::build(&equal_grid(4, 1), &Options::default()).unwrap();
    let res = resolution(&d, 0.4);
    let faces = segment_faces(&d);
    assert!(faces.len() > 20, "only {} bounded faces", faces.len());
    let mut worst: f64 = 0.0;
    for f in faces {
        let mesh = d.face_mesh(f, &res);
        assert!(!mesh.clipped && mesh.defects == 0, "face {f}");
        let exact = polygon_area(&vertex_cycle(&d, f));
        let err = relative(mesh.area(), exact);
        if err > worst {
            println!("face {f}: area {exact:.3e}, relative error {err:.2e}");
        }
        worst = worst.max(err);
        assert!(err < 1e-9, "face {f}: mesh {} vs polygon {exact}", mesh.area());
    }
    println!("equal radii: worst relative face area error {worst:.2e}");
}

#[test]
fn equal_radii_bounded_regions_have_the_exact_polyhedron_volume() {
    let d = Diagram::build(&equal_grid(4, 2), &Options::default()).unwrap();
    let res = resolution(&d, 0.5);
    let mut checked = 0;
    for b in 0..d.balls().len() {
        if !d.ball_info()[b].bounded() {
            continue;
        }
        // Pyramids from the centre over each planar face: height = half the centre distance.
        let exact: f64 = d
            .ball_faces(b)
            .iter()
            .map(|&f| {
                let [i, j] = d.faces()[f as usize].balls;
                let h = 0.5 * dist(d.balls()[i as usize].center, d.balls()[j as usize].center);
                polygon_area(&vertex_cycle(&d, f as usize)) * h / 3.0
            })
            .sum();
        let m = d.region_measure(b, &res);
        assert!(!m.clipped);
        assert!(relative(m.volume, exact) < 1e-9, "ball {b}: {} vs {exact}", m.volume);
        checked += 1;
    }
    assert!(checked >= 8, "only {checked} bounded regions");
}

/// Checks that every mesh vertex of face `f` is on its sheet and no other ball is nearer;
/// returns the worst relative sheet error and the worst relative intrusion.
fn check_mesh_on_face(d: &Diagram, f: usize, res: &Resolution) -> (f64, f64) {
    let [a, b] = d.faces()[f].balls.map(|i| d.balls()[i as usize]);
    let mesh = d.face_mesh(f, res);
    let (mut sheet_err, mut intrusion): (f64, f64) = (0.0, 0.0);
    for &p in &mesh.vertices {
        let (da, db) = (ball_dist(&a, p), ball_dist(&b, p));
        let scale = dist(p, a.center).max(dist(p, b.center));
        let e = (da - db).abs() / scale;
        assert!(e <= 1e-9, "face {f}: vertex {p:?} off the sheet by {e:.2e}");
        sheet_err = sheet_err.max(e);
        let nearest_other = d
            .balls()
            .iter()
            .enumerate()
            .filter(|(k, _)| !d.faces()[f].balls.contains(&(*k as u32)))
            .map(|(_, o)| ball_dist(o, p))
            .fold(f64::INFINITY, f64::min);
        let depth = (da - nearest_other) / scale;
        assert!(depth <= 1e-9, "face {f}: vertex {p:?} nearer another ball by {depth:.2e}");
        intrusion = intrusion.max(depth);
    }
    (sheet_err, intrusion)
}

#[test]
fn mesh_vertices_are_on_the_face_equal_radii() {
    let d = Diagram::build(&equal_grid(3, 3), &Options::default()).unwrap();
    let res = resolution(&d, 0.3);
    for f in segment_faces(&d) {
        check_mesh_on_face(&d, f, &res);
    }
}



/// Unequal balls: `n` centres in a cube of side `side`, radii in [0.5, 1.5].
fn unequal(n: usize, side: f64, seed: u64) -> Diagram {
    let mut rng = Rng::new(seed);
    Diagram::build(&random_balls(&mut rng, n, side, 0.5, 1.5), &Options::default()).unwrap()
}

#[test]
fn mesh_vertices_are_on_the_face_unequal_radii_with_clipped_faces() {
    let (mut worst_sheet, mut worst_intrusion, mut clipped) = (0.0f64, 0.0f64, 0);
    for seed in [11, 12, 13] {
        let d = unequal(10, 6.0, seed);
        // The bound holds every vertex; the spacing scales with it so the test stays fast.
        let bound = bound_for(&d);
        let res = Resolution {
            max_edge_length: bound.radius / 40.0,
            bound,
        };
        for f in 0..d.faces().len() {
            let (s, i) = check_mesh_on_face(&d, f, &res);
            worst_sheet = worst_sheet.max(s);
            worst_intrusion = worst_intrusion.max(i);
            let mesh = d.face_mesh(f, &res);
            assert!(!mesh.triangles.is_empty(), "seed {seed} face {f}: empty mesh");
            clipped += usize::from(mesh.clipped);
        }
    }
    assert!(clipped > 10, "only {clipped} clipped faces");
    println!("sheet error {worst_sheet:.2e}, intrusion {worst_intrusion:.2e} (relative)");
}

/// The nearest ball to `p` by `|p − c| − r`.
fn nearest(balls: &[Ball], p: [f64; 3]) -> usize {
    (0..balls.len())
        .min_by(|&a, &b| ball_dist(&balls[a], p).total_cmp(&ball_dist(&balls[b], p)))
        .unwrap()
}

/// The bounding box of the region of ball `b` (from its faces' meshes).
fn region_box(d: &Diagram, b: usize, res: &Resolution) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &f in d.ball_faces(b) {
        for p in d.face_mesh(f as usize, res).vertices {
            lo = [0, 1, 2].map(|k| lo[k].min(p[k]));
            hi = [0, 1, 2].map(|k| hi[k].max(p[k]));
        }
    }
    (lo, hi)
}

/// Monte Carlo volume of the points in the box whose nearest ball satisfies `pick`: the
/// estimate and its standard error.
fn monte_carlo(
    balls: &[Ball],
    (lo, hi): ([f64; 3], [f64; 3]),
    samples: usize,
    rng: &mut Rng,
    pick: impl Fn(usize) -> bool,
) -> (f64, f64) {
    let box_volume: f64 = (0..3).map(|k| hi[k] - lo[k]).product();
    let hits = (0..samples)
        .filter(|_| {
            let p = [0, 1, 2].map(|k| rng.range(lo[k], hi[k]));
            pick(nearest(balls, p))
        })
        .count();
    let frac = hits as f64 / samples as f64;
    let se = box_volume * (frac * (1.0 - frac) / samples as f64).sqrt();
    (box_volume * frac, se)
}

#[test]
fn bounded_region_volumes_agree_with_monte_carlo() {
    let d = unequal(60, 12.0, 21);
    let res = resolution(&d, 0.25);
    let mut rng = Rng::new(99);
    let mut checked = 0;
    for b in (0..d.balls().len()).filter(|&b| d.ball_info()[b].bounded()) {
        let m = d.region_measure(b, &res);
        let (mc, se) = monte_carlo(d.balls(), region_box(&d, b, &res), 40_000, &mut rng, |k| k == b);
        println!("ball {b}: mesh {:.4} MC {mc:.4} ± {se:.4} ({:+.2} SE)", m.volume, (m.volume - mc) / se);
        assert!((m.volume - mc).abs() <= 4.0 * se, "ball {b}: {} vs {mc} ± {se}", m.volume);
        checked += 1;
    }
    assert!(checked >= 5, "only {checked} bounded regions");
}

#[test]
fn bounded_region_volumes_add_up_to_their_union() {
    // The union of the bounded regions that lie inside a box around the cluster, sampled in
    // that box: checks that the regions neither overlap nor leave gaps between them.
    let d = unequal(80, 12.0, 31);
    let res = resolution(&d, 0.3);
    let frame = ([-2.0; 3], [14.0; 3]);
    let inside = |(lo, hi): ([f64; 3], [f64; 3])| (0..3).all(|k| lo[k] >= frame.0[k] && hi[k] <= frame.1[k]);
    let members: Vec<usize> = (0..d.balls().len())
        .filter(|&b| d.ball_info()[b].bounded() && inside(region_box(&d, b, &res)))
        .collect();
    assert!(members.len() >= 20, "only {} regions", members.len());
    let total: f64 = members.iter().map(|&b| d.region_measure(b, &res).volume).sum();
    let (mc, se) = monte_carlo(d.balls(), frame, 200_000, &mut Rng::new(5), |k| members.contains(&k));
    println!("{} bounded regions: sum {total:.3}, MC of the union {mc:.3} ± {se:.3}", members.len());
    assert!((total - mc).abs() <= 4.0 * se, "{total} vs {mc} ± {se}");
}

#[test]
fn all_region_volumes_fill_the_bound() {
    // Inside the bound, the regions partition the ball: their volumes (unbounded ones cut at
    // the bound, closed by their patches of the bound sphere) add up to the bound's volume.
    let d = unequal(12, 6.0, 41);
    let bound = bound_for(&d);
    let res = Resolution {
        max_edge_length: bound.radius / 30.0,
        bound,
    };
    let measures = d.region_measures(&res);
    let total: f64 = measures.iter().map(|m| m.volume).sum();
    let exact = 4.0 / 3.0 * std::f64::consts::PI * bound.radius.powi(3);
    assert!(measures.iter().any(|m| m.clipped));
    assert!(measures.iter().all(|m| m.volume > 0.0));
    assert!(relative(total, exact) < 1e-9, "{total} vs {exact}");
}

/// Regions around the two spheres a double sphere parts into (README, "Parted double
/// spheres"), both at one point: there the ball an edge leaves has rate zero, so the way the
/// edge leaves comes from the parting, exactly; the edge between them is the arc of length
/// zero, or all the way round a closed trisector; and the point lies at the trisector's vertex
/// V in the gates' plane, which rounding had put at θ = π, off the curve. The first set is
/// four balls with three centres on a line (an edge runs round their circle); the second, 18
/// balls of a grid with radii from {0, 0.5, 1} (balls 4, 5, 9 and 11 part), whose volumes
/// added up to three times the bound's. Inside the bound the regions partition it, and every
/// region has volume.
#[test]
fn regions_around_parted_double_spheres_fill_the_bound() {
    let sets: [&[[f64; 4]]; 2] = [
        &[[0., 3., 4., 1.], [1., 3., 3., 2.], [1., 3., 4., 1.5], [1., 3., 5., 2.]],
        &[
            [1., 1., 2., 0.], [1., 1., 3., 0.], [1., 1., 4., 0.], [1., 2., 2., 0.], [1., 2., 3., 1.], [1., 2., 4., 1.],
            [1., 3., 2., 0.5], [1., 3., 3., 0.5], [1., 3., 4., 0.], [2., 1., 2., 1.], [2., 1., 3., 0.], [2., 1., 4., 0.],
            [2., 2., 2., 1.], [2., 2., 3., 0.5], [2., 2., 4., 0.5], [2., 3., 2., 0.5], [2., 3., 3., 0.5], [2., 3., 4., 0.5],
        ],
    ];
    for (k, rows) in sets.iter().enumerate() {
        let d = build_rows(rows);
        let parted = (0..d.vertices().len())
            .filter(|&i| (0..i).any(|j| d.vertices()[j].balls == d.vertices()[i].balls && d.vertices()[j].center == d.vertices()[i].center))
            .count();
        assert_eq!(parted, 1, "set {k}: one pair of parted spheres");
        assert_regions_fill_the_bound(&d, k);
    }
}

/// Regions where rounding used to put an edge's vertex or whole conic off its curve. The
/// first set: a double sphere the perturbation parts, at the point where balls 0 and 1 touch
/// externally, which is the vertex V of the trisector of balls 0, 1, 2; the point's plane
/// coordinates from V were both rounding's, their ratio gave θ = −1.37, so both rays of that
/// trisector left the same way and ball 0 had no volume. The second: 18 grid balls with radii
/// from {1, 2} where the trisector of balls 7, 15 and 17 is exactly a parabola that rounding
/// made an ellipse 10¹⁶ times its size, closed, so the tracer's ray on it had no curve and the
/// regions added up to twice the bound. The third: 18 grid balls with radii from
/// {0.5, 1, 1.5, 2} where two vertices of one tie (balls 1, 7, 9, 17 and 1, 3, 9, 17) came out
/// an ulp apart, and the zero-length edge between them, on a closed trisector, was drawn as the
/// whole turn (volumes 8·10⁻⁵ off); the vertices of a tie share one centre now.
#[test]
fn regions_fill_the_bound_where_rounding_met_a_conics_vertex_a_parabola_or_a_tie() {
    let sets: [&[[f64; 4]]; 3] = [
        &[[0., 4., 3., 0.5], [0., 4., 5., 1.5], [1., 3., 3., 1.5], [1., 3., 4., 1.5]],
        &[
            [0., 3., 0., 1.], [0., 3., 1., 2.], [0., 4., 0., 1.], [0., 4., 1., 1.], [0., 5., 0., 1.], [0., 5., 1., 2.],
            [1., 3., 0., 2.], [1., 3., 1., 2.], [1., 4., 0., 2.], [1., 4., 1., 1.], [1., 5., 0., 2.], [1., 5., 1., 1.],
            [2., 3., 0., 1.], [2., 3., 1., 1.], [2., 4., 0., 1.], [2., 4., 1., 1.], [2., 5., 0., 1.], [2., 5., 1., 1.],
        ],
        &[
            [3., 0., 2., 1.5], [3., 0., 3., 2.], [3., 1., 2., 1.5], [3., 1., 3., 2.], [3., 2., 2., 1.5], [3., 2., 3., 1.5],
            [4., 0., 2., 1.], [4., 0., 3., 1.5], [4., 1., 2., 2.], [4., 1., 3., 1.5], [4., 2., 2., 1.], [4., 2., 3., 1.],
            [5., 0., 2., 0.5], [5., 0., 3., 0.5], [5., 1., 2., 2.], [5., 1., 3., 0.5], [5., 2., 2., 2.], [5., 2., 3., 1.5],
        ],
    ];
    for (k, rows) in sets.iter().enumerate() {
        let d = build_rows(rows);
        assert!((0..d.edges().len()).all(|e| d.edge_curve(e).is_some()), "set {k}: an edge without a curve");
        assert_regions_fill_the_bound(&d, k);
    }
}

fn build_rows(rows: &[[f64; 4]]) -> Diagram {
    let balls: Vec<Ball> = rows.iter().map(|r| Ball::new([r[0], r[1], r[2]], r[3])).collect();
    Diagram::build(&balls, &Options::default()).unwrap()
}

/// Inside a bound sphere the regions partition it (volumes add up to 10⁻⁹), and every visible
/// ball's region has volume.
fn assert_regions_fill_the_bound(d: &Diagram, k: usize) {
    let bound = bound_for(d);
    let res = Resolution { max_edge_length: bound.radius / 30.0, bound };
    let measures = d.region_measures(&res);
    let total: f64 = measures.iter().map(|m| m.volume).sum();
    let exact = 4.0 / 3.0 * std::f64::consts::PI * bound.radius.powi(3);
    assert!(relative(total, exact) < 1e-9, "set {k}: {total} vs {exact}");
    for (b, m) in measures.iter().enumerate() {
        assert!(d.ball_info()[b].hidden() || m.volume > 0.0, "set {k}: ball {b} has volume {}", m.volume);
    }
}

/// Area and volume errors against a fine reference, for the convergence table.
#[test]
fn convergence_of_areas_and_volumes() {
    let d = unequal(40, 10.0, 51);
    let bounded: Vec<usize> = (0..d.balls().len()).filter(|&b| d.ball_info()[b].bounded()).collect();
    assert!(!bounded.is_empty());
    let totals = |h: f64| -> (f64, f64) {
        let res = resolution(&d, h);
        bounded.iter().fold((0.0, 0.0), |(a, v), &b| {
            let m = d.region_measure(b, &res);
            (a + m.area, v + m.volume)
        })
    };
    let (ref_area, ref_volume) = totals(0.1);
    println!("{} bounded regions; reference (h = 0.1): area {ref_area:.6}, volume {ref_volume:.6}", bounded.len());
    println!("{:>6} {:>12} {:>12}", "h", "area err", "volume err");
    let mut previous: Option<(f64, f64)> = None;
    for h in [1.6, 0.8, 0.4, 0.2] {
        let (a, v) = totals(h);
        let (ea, ev) = (relative(a, ref_area), relative(v, ref_volume));
        println!("{h:>6} {ea:>12.3e} {ev:>12.3e}");
        if let Some((pa, pv)) = previous {
            // Chords of the edges and flat triangles: second order, so halving h should cut
            // the error by about four; demand at least two.
            assert!(ea < pa / 2.0 && ev < pv / 2.0, "h {h}: {ea:.2e} {ev:.2e} after {pa:.2e} {pv:.2e}");
        }
        previous = Some((ea, ev));
    }
}


/// A ball of radius 0.5 between two of radius 2 (from a grid 0..5 with radii from
/// {0.5, 1, 2}): its region is bounded by one closed edge alone, and its two faces are narrower
/// than a coarse step. With no lattice point inside them they were both meshed flat across the
/// edge and the region had volume 0; the mesh now lays a finer lattice there.
#[test]
fn a_small_region_bounded_by_one_closed_edge_has_volume_at_a_coarse_step() {
    let d = build_rows(&[[4., 1., 2., 2.], [5., 0., 3., 0.5], [5., 0., 5., 2.]]);
    assert_eq!(d.ball_faces(1).len(), 2);
    let volume = |h: f64| {
        let res = Resolution { max_edge_length: h, bound: Bound { center: [5.0, 0.0, 3.0], radius: 50.0 } };
        d.region_volume(1, &res).value
    };
    let (coarse, fine) = (volume(2.8), volume(0.02));
    assert!((0.16..0.17).contains(&fine), "fine: {fine}");
    assert!(coarse > 0.5 * fine && coarse < 1.05 * fine, "coarse {coarse} against fine {fine}");
}
