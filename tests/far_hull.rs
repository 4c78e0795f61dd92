//! Random cubes whose hull has nearly flat quadruples with tangent spheres ~1e6 times larger
//! than the scene. Searched in the rational edge frame of such a far vertex, the points near
//! the balls crowd next to an asymptote and were misordered: the builds failed with "an edge
//! that ends at an already traced edge" (a ray traced from the far vertex that a near vertex's
//! edge then reached). Far frames now order touches by height over the gates' plane.

use evd::{Ball, Diagram, Options};

fn read(name: &str) -> Vec<Ball> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            Ball::new([v[0], v[1], v[2]], v[3])
        })
        .collect()
}

fn builds_valid(name: &str) {
    let balls = read(name);
    let d = Diagram::build(&balls, &Options::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
    let far = d.vertices().iter().filter(|v| v.radius > 1e5).count();
    assert!(far > 0, "{name}: the case lost its far vertex ({} vertices)", d.vertices().len());
    evd::check::assert_valid(&d);
}

#[test]
fn far_hull_vertex_a() {
    builds_valid("far_hull_a.xyzr");
}

#[test]
fn far_hull_vertex_b() {
    builds_valid("far_hull_b.xyzr");
}
