//! `evd mesh` (faces as triangles, edges as polylines, to OBJ or PLY) and the measures of
//! `stats --measure`.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use std::time::Instant;

use evd::geometry::edge_polyline;
use evd::{Ball, Bound, Diagram, Resolution};

use crate::args::MeshArgs;
use crate::json;
use crate::mesh_io::{self, Format, Polylines, Triangles};
use crate::Failure;

/// The resolution from the options, with the defaults for those not given:
/// `max_edge_length` = 0.25 × the median radius of the balls, and a bound sphere centred at
/// the centre of the balls' bounding box (of their centres) with radius half the box's
/// diagonal + 2 × the largest radius. Degenerate inputs fall back to positive values (1/50 of
/// the diagonal, else 1, for the edge length; 1 for the bound).
pub fn resolution(balls: &[Ball], args: &MeshArgs) -> Resolution {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for b in balls {
        for k in 0..3 {
            lo[k] = lo[k].min(b.center[k]);
            hi[k] = hi[k].max(b.center[k]);
        }
    }
    let (center, diagonal) = if balls.is_empty() {
        ([0.0; 3], 0.0)
    } else {
        let c = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
        let d = (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f64>().sqrt();
        (c, d)
    };
    let max_radius = balls.iter().map(|b| b.radius).fold(0.0, f64::max);
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let mut radii: Vec<f64> = balls.iter().map(|b| b.radius).collect();
    radii.sort_by(f64::total_cmp);
    let median = match radii.len() {
        0 => 0.0,
        n if n % 2 == 1 => radii[n / 2],
        n => 0.5 * (radii[n / 2 - 1] + radii[n / 2]),
    };
    let h = [0.25 * median, diagonal / 50.0, 1.0]
        .into_iter()
        .find(|&v| positive(v))
        .unwrap();
    let r = 0.5 * diagonal + 2.0 * max_radius;
    Resolution {
        max_edge_length: args.max_edge_length.unwrap_or(h),
        bound: Bound {
            center,
            radius: args.bound.unwrap_or(if positive(r) { r } else { 1.0 }),
        },
    }
}

/// Header comments naming the resolution, so that a file says how it was made.
fn notes(name: &str, what: &str, res: &Resolution) -> Vec<String> {
    let [x, y, z] = res.bound.center;
    vec![
        format!("evd {} mesh of {name}: {what}", evd::VERSION),
        format!("max_edge_length {}", res.max_edge_length),
        format!("bound_center {x} {y} {z} bound_radius {}", res.bound.radius),
    ]
}

/// Runs `evd mesh`: writes the faces (or edges) of the diagram, or of one region, to the
/// output file; a summary goes to stderr.
pub fn run(name: &str, d: &Diagram, args: &MeshArgs) -> Result<(), Failure> {
    let path = args
        .output
        .as_deref()
        .expect("parse_run requires -o for mesh");
    let format = Format::of(path).ok_or_else(|| {
        Failure::Usage(format!(
            "{}: the output must end in .obj or .ply",
            path.display()
        ))
    })?;
    let n = d.balls().len();
    if let Some(b) = args.ball.filter(|&b| b >= n) {
        return Err(Failure::Input(format!(
            "{name}: --ball {b} is out of range ({n} balls)"
        )));
    }
    let res = resolution(d.balls(), args);
    let faces: Vec<u32> = match args.ball {
        Some(b) => d.ball_faces(b).to_vec(),
        None => (0..d.faces().len() as u32).collect(),
    };
    let scope = match args.ball {
        Some(b) => format!("region of ball {b}"),
        None => "whole diagram".to_owned(),
    };
    let start = Instant::now();
    let (what, summary, written) = if args.edges {
        let mut edges: Vec<u32> = faces
            .iter()
            .flat_map(|&f| d.face_edges(f as usize).iter().copied())
            .collect();
        edges.sort_unstable();
        edges.dedup();
        let mut lines = Polylines::default();
        for &e in &edges {
            lines.push(e, &edge_polyline(d, e as usize, &res));
        }
        let what = format!("edges of the {scope} as polylines");
        let summary = format!(
            "{} edges, {} points",
            lines.lines.len(),
            lines.vertices.len()
        );
        let notes = notes(name, &what, &res);
        (
            what,
            summary,
            write_file(path, |o| {
                mesh_io::write_polylines(&lines, format, &notes, o)
            }),
        )
    } else {
        let mut soup = Triangles::default();
        let (mut clipped, mut defects) = (0usize, 0usize);
        for &f in &faces {
            let mut mesh = d.face_mesh(f as usize, &res);
            let balls = d.faces()[f as usize].balls;
            // Orient a region's faces outwards: the library's normals point to balls[1].
            if args.ball.is_some_and(|b| balls[1] as usize == b) {
                for t in &mut mesh.triangles {
                    t.swap(1, 2);
                }
            }
            clipped += usize::from(mesh.clipped);
            defects += mesh.defects;
            soup.push(f, balls, &mesh.vertices, &mesh.triangles);
        }
        let what = match args.ball {
            Some(_) => format!("faces of the {scope}, normals outwards"),
            None => format!("faces of the {scope}, normals from the lower ball to the higher"),
        };
        let mut summary = format!(
            "{} faces ({clipped} clipped at the bound), {} vertices, {} triangles",
            soup.groups.len(),
            soup.vertices.len(),
            soup.triangles.len()
        );
        if defects > 0 {
            summary.push_str(&format!(", {defects} boundary defects"));
        }
        let notes = notes(name, &what, &res);
        (
            what,
            summary,
            write_file(path, |o| mesh_io::write_triangles(&soup, format, &notes, o)),
        )
    };
    let bytes = written?;
    eprintln!(
        "evd: {}: {what}: {summary}; {bytes} bytes; max_edge_length {}, bound radius {}; {:.3} s",
        path.display(),
        res.max_edge_length,
        res.bound.radius,
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Creates `path` and writes it; returns the bytes written.
fn write_file(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<u64, Failure> {
    let fail = |e: std::io::Error| Failure::Io(format!("{}: cannot write: {e}", path.display()));
    let file = File::create(path).map_err(fail)?;
    let mut out = BufWriter::new(file);
    write(&mut out).and_then(|()| out.flush()).map_err(fail)?;
    let file = out.into_inner().map_err(|e| fail(e.into_error()))?;
    Ok(file.metadata().map_err(fail)?.len())
}

/// The keys `stats --measure` adds: `bounded_volume` and `bounded_area` (sums over the
/// visible balls with bounded regions), the `max_edge_length` used and `measure_seconds`.
pub fn add_measures(object: json::Object, d: &Diagram, args: &MeshArgs) -> json::Object {
    let res = resolution(d.balls(), args);
    let start = Instant::now();
    let measures = d.region_measures(&res);
    let (mut volume, mut area) = (0.0, 0.0);
    for (info, m) in d.ball_info().iter().zip(&measures) {
        if info.bounded() && !info.hidden() {
            volume += m.volume;
            area += m.area;
        }
    }
    object
        .float("bounded_volume", volume)
        .float("bounded_area", area)
        .float("max_edge_length", res.max_edge_length)
        .float("measure_seconds", start.elapsed().as_secs_f64())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_resolution() {
        let balls = [
            Ball::new([0.0, 0.0, 0.0], 1.0),
            Ball::new([4.0, 0.0, 0.0], 3.0),
            Ball::new([0.0, 3.0, 0.0], 2.0),
        ];
        let res = resolution(&balls, &MeshArgs::default());
        assert_eq!(res.max_edge_length, 0.5);
        assert_eq!(res.bound.center, [2.0, 1.5, 0.0]);
        assert_eq!(res.bound.radius, 2.5 + 6.0);
        let given = MeshArgs {
            max_edge_length: Some(0.1),
            bound: Some(9.0),
            ..Default::default()
        };
        let res = resolution(&balls, &given);
        assert_eq!((res.max_edge_length, res.bound.radius), (0.1, 9.0));
        let points = [Ball::new([0.0; 3], 0.0), Ball::new([0.0, 0.0, 10.0], 0.0)];
        let res = resolution(&points, &MeshArgs::default());
        assert_eq!((res.max_edge_length, res.bound.radius), (0.2, 5.0));
        let res = resolution(&[], &MeshArgs::default());
        assert_eq!((res.max_edge_length, res.bound.radius), (1.0, 1.0));
    }
}
