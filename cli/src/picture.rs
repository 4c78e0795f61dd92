//! `evd picture`: an SVG drawing of the diagram's edges, or of one region's faces, projected
//! orthographically along a view direction, so that a diagram can be looked at without a 3D
//! viewer; written as SVG, or rasterised to PNG (`crate::png`) when the output ends in `.png`.

use std::ffi::OsString;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use evd::geometry::edge_polyline;
use evd::Diagram;

use crate::args::{parse_run, Kind, RunArgs};
use crate::mesh;
use crate::Failure;

/// The side of the square viewBox, and the margin kept free around the drawing.
const SIZE: f64 = 800.0;
const MARGIN: f64 = 20.0;

/// Where the viewer looks from (`--view`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum View {
    X,
    Y,
    Z,
    /// From the direction (1, 1, 1).
    #[default]
    Iso,
}

#[derive(Clone, Debug, PartialEq)]
pub struct PictureArgs {
    /// The shared options; `mesh.output`, `mesh.ball` and the resolution apply.
    pub run: RunArgs,
    pub view: View,
}

/// `[--view x|y|z|iso]`, then the options of `parse_run` (`--ball`, `-o`, resolution).
pub fn parse(args: Vec<OsString>) -> Result<PictureArgs, Failure> {
    let mut view = View::default();
    let rest = crate::own_options::split(args, |o| {
        if o.key != "--view" {
            return Ok(false);
        }
        view = match o.value()?.as_str() {
            "x" => View::X,
            "y" => View::Y,
            "z" => View::Z,
            "iso" => View::Iso,
            other => return Err(Failure::Usage(format!("--view `{other}`: expected x, y, z or iso"))),
        };
        Ok(true)
    })?;
    let run = parse_run(rest, Kind::Picture)?;
    match &run.mesh.output {
        None => {
            return Err(Failure::Usage(
                "picture needs an output file: -o OUT.svg or -o OUT.png".into(),
            ))
        }
        Some(p) if Format::of(p).is_none() => {
            return Err(Failure::Usage(format!(
                "{}: the output must end in .svg or .png",
                p.display()
            )))
        }
        Some(_) => {}
    }
    Ok(PictureArgs { run, view })
}

/// The file format of the picture, chosen by the output's extension (case-insensitive) so that
/// no extra option is needed and a name cannot disagree with its contents.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Format {
    Svg,
    /// The SVG rendered at its size, `SIZE` × `SIZE` pixels.
    Png,
}

impl Format {
    pub fn of(path: &Path) -> Option<Format> {
        let name = path.to_string_lossy().to_ascii_lowercase();
        if name.ends_with(".svg") {
            Some(Format::Svg)
        } else if name.ends_with(".png") {
            Some(Format::Png)
        } else {
            None
        }
    }

    /// The name the summary line uses.
    fn name(self) -> &'static str {
        match self {
            Format::Svg => "SVG",
            Format::Png => "PNG",
        }
    }
}

/// The bytes of the file to write: the SVG text itself, or its rendering.
fn encode(svg: String, format: Format) -> Result<Vec<u8>, Failure> {
    match format {
        Format::Svg => Ok(svg.into_bytes()),
        Format::Png => crate::png::render(&svg)
            .map_err(|e| Failure::Io(format!("rendering the picture: {e}"))),
    }
}

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn unit(a: V3) -> V3 {
    let n = dot(a, a).sqrt();
    if n > 0.0 {
        a.map(|x| x / n)
    } else {
        a
    }
}

/// An orthographic camera: `toward` points from the scene to the viewer (larger depth =
/// nearer); `right` and `up` span the picture plane.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    pub toward: V3,
    pub right: V3,
    pub up: V3,
}

impl Camera {
    pub fn new(view: View) -> Camera {
        let (toward, world_up) = match view {
            View::X => ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            View::Y => ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
            View::Z => ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
            View::Iso => (unit([1.0, 1.0, 1.0]), [0.0, 0.0, 1.0]),
        };
        let right = unit(cross(world_up, toward));
        let up = cross(toward, right);
        Camera { toward, right, up }
    }

    /// Picture-plane coordinates (x right, y up) and depth.
    fn project(&self, p: V3) -> (f64, f64, f64) {
        (dot(p, self.right), dot(p, self.up), dot(p, self.toward))
    }
}

/// Maps picture-plane coordinates into the viewBox, keeping the aspect ratio and centring.
struct Fit {
    scale: f64,
    cx: f64,
    cy: f64,
}

impl Fit {
    fn new(points: impl Iterator<Item = (f64, f64)>) -> Fit {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for (x, y) in points {
            lo = [lo[0].min(x), lo[1].min(y)];
            hi = [hi[0].max(x), hi[1].max(y)];
        }
        if !(lo[0] <= hi[0] && lo[1] <= hi[1]) {
            return Fit { scale: 1.0, cx: 0.0, cy: 0.0 };
        }
        let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let scale = if extent > 0.0 { (SIZE - 2.0 * MARGIN) / extent } else { 1.0 };
        Fit {
            scale,
            cx: 0.5 * (lo[0] + hi[0]),
            cy: 0.5 * (lo[1] + hi[1]),
        }
    }

    /// viewBox coordinates (y downwards).
    fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (
            0.5 * SIZE + self.scale * (x - self.cx),
            0.5 * SIZE - self.scale * (y - self.cy),
        )
    }
}

/// The opening tag, `notes[0]` as the title and the other notes as comments, and a white
/// background.
fn header(svg: &mut String, notes: &[String]) {
    let _ = writeln!(
        svg,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {SIZE} {SIZE}\" \
         width=\"{SIZE}\" height=\"{SIZE}\">"
    );
    if let Some((title, rest)) = notes.split_first() {
        let _ = writeln!(svg, "<title>{}</title>", escape(title));
        for note in rest {
            let _ = writeln!(svg, "<!-- {} -->", escape(note).replace("--", "- -"));
        }
    }
    let _ = writeln!(
        svg,
        "<rect x=\"0\" y=\"0\" width=\"{SIZE}\" height=\"{SIZE}\" fill=\"white\"/>"
    );
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn points_attr(svg: &mut String, fit: &Fit, pts: &[(f64, f64)]) {
    for (i, &p) in pts.iter().enumerate() {
        let (x, y) = fit.map(p);
        let sep = if i == 0 { "" } else { " " };
        let _ = write!(svg, "{sep}{x:.2},{y:.2}");
    }
}

/// Where the depths `lo..=hi` put `d`: 0 farthest, 1 nearest.
fn nearness(d: f64, lo: f64, hi: f64) -> f64 {
    if hi > lo {
        ((d - lo) / (hi - lo)).clamp(0.0, 1.0)
    } else {
        1.0
    }
}

/// The SVG of the diagram's edges: one `<polyline>` per non-empty edge polyline, far ones
/// first, nearer ones darker and thicker; the visible balls' centres as small grey circles
/// underneath. Returns the text and the number of polylines.
pub fn edges_svg(d: &Diagram, res: &evd::Resolution, cam: &Camera, notes: &[String]) -> (String, usize) {
    let mut lines: Vec<(f64, Vec<(f64, f64)>)> = Vec::new();
    for e in 0..d.edges().len() {
        for run in runs_inside(&edge_polyline(d, e, res), &res.bound) {
            let mut depth = 0.0;
            let pts: Vec<(f64, f64)> = run
                .iter()
                .map(|&p| {
                    let (x, y, z) = cam.project(p);
                    depth += z;
                    (x, y)
                })
                .collect();
            lines.push((depth / run.len() as f64, pts));
        }
    }
    let centres: Vec<(f64, f64)> = d
        .balls()
        .iter()
        .zip(d.ball_info())
        .filter(|(_, info)| !info.hidden())
        .map(|(b, _)| {
            let (x, y, _) = cam.project(b.center);
            (x, y)
        })
        .collect();
    let fit = Fit::new(
        lines
            .iter()
            .flat_map(|(_, p)| p.iter().copied())
            .chain(centres.iter().copied()),
    );
    lines.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (lo, hi) = lines
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), (z, _)| (l.min(*z), h.max(*z)));
    let mut svg = String::new();
    header(&mut svg, notes);
    svg.push_str("<g fill=\"#bbb\" stroke=\"none\">\n");
    for &c in &centres {
        let (x, y) = fit.map(c);
        let _ = writeln!(svg, "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"1.5\"/>");
    }
    svg.push_str("</g>\n<g fill=\"none\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n");
    for (depth, pts) in &lines {
        let t = nearness(*depth, lo, hi);
        let grey = (210.0 - 200.0 * t).round() as u8;
        let width = 0.3 + 1.4 * t;
        svg.push_str("<polyline points=\"");
        points_attr(&mut svg, &fit, pts);
        let _ = writeln!(
            svg,
            "\" stroke=\"rgb({grey},{grey},{grey})\" stroke-width=\"{width:.2}\"/>"
        );
    }
    svg.push_str("</g>\n</svg>\n");
    (svg, lines.len())
}

/// The runs of at least two consecutive points of `poly` inside the bound sphere. Segments to
/// far vertices (a few edges of surface atoms reach hundreds of Å out) would otherwise set the
/// picture's scale and shrink the molecule to a dot; they are drawn up to their last point
/// inside the bound.
pub fn runs_inside<'a>(poly: &'a [[f64; 3]], bound: &evd::Bound) -> Vec<&'a [[f64; 3]]> {
    let inside = |p: &[f64; 3]| {
        let d = sub(*p, bound.center);
        dot(d, d) <= bound.radius * bound.radius
    };
    poly.split(|p| !inside(p)).filter(|run| run.len() >= 2).collect()
}

/// The SVG of ball `ball`'s region: one `<polygon>` per triangle of its faces' meshes, far
/// ones first (painter's algorithm), flat-shaded by a Lambert term against a light from
/// the viewer's upper left. Returns the text and the number of triangles.
pub fn region_svg(
    d: &Diagram,
    ball: usize,
    res: &evd::Resolution,
    cam: &Camera,
    notes: &[String],
) -> (String, usize) {
    let light = unit([0, 1, 2].map(|k| 2.0 * cam.toward[k] + cam.up[k] - 0.5 * cam.right[k]));
    // (depth, projected corners, brightness)
    let mut tris: Vec<(f64, [(f64, f64); 3], f64)> = Vec::new();
    for &f in d.ball_faces(ball) {
        let mesh = d.face_mesh(f as usize, res);
        // The library's normals point to balls[1]; flip them outwards of `ball`'s region.
        let flip = d.faces()[f as usize].balls[1] as usize == ball;
        for t in &mesh.triangles {
            let [a, b, c] = t.map(|i| mesh.vertices[i as usize]);
            let mut n = unit(cross(sub(b, a), sub(c, a)));
            if flip {
                n = n.map(|x| -x);
            }
            let (pa, pb, pc) = (cam.project(a), cam.project(b), cam.project(c));
            let depth = (pa.2 + pb.2 + pc.2) / 3.0;
            // Two-sided: the inside of a face seen through a gap is lit as its outside.
            let lambert = dot(n, light).abs();
            tris.push((depth, [(pa.0, pa.1), (pb.0, pb.1), (pc.0, pc.1)], lambert));
        }
    }
    let fit = Fit::new(tris.iter().flat_map(|(_, p, _)| p.iter().copied()));
    tris.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut svg = String::new();
    header(&mut svg, notes);
    svg.push_str("<g stroke-linejoin=\"round\" stroke-width=\"0.3\">\n");
    for (_, pts, lambert) in &tris {
        let k = 0.25 + 0.75 * lambert;
        let fill = [90.0, 150.0, 230.0].map(|c: f64| (c * k).round() as u8);
        let edge = fill.map(|c| (c as f64 * 0.6).round() as u8);
        svg.push_str("<polygon points=\"");
        points_attr(&mut svg, &fit, pts);
        let _ = writeln!(
            svg,
            "\" fill=\"rgb({},{},{})\" stroke=\"rgb({},{},{})\"/>",
            fill[0], fill[1], fill[2], edge[0], edge[1], edge[2]
        );
    }
    svg.push_str("</g>\n</svg>\n");
    (svg, tris.len())
}

/// Runs `evd picture`: writes the SVG or the PNG; a summary goes to stderr.
pub fn run(name: &str, d: &Diagram, args: &PictureArgs) -> Result<(), Failure> {
    let m = &args.run.mesh;
    let path = m.output.as_deref().expect("parse requires -o for picture");
    let n = d.balls().len();
    if let Some(b) = m.ball.filter(|&b| b >= n) {
        return Err(Failure::Input(format!(
            "{name}: --ball {b} is out of range ({n} balls)"
        )));
    }
    let res = mesh::resolution(d.balls(), m);
    let cam = Camera::new(args.view);
    let start = Instant::now();
    let [x, y, z] = res.bound.center;
    let mut notes = vec![
        String::new(),
        format!("view {:?}", args.view).to_lowercase(),
        format!("max_edge_length {}", res.max_edge_length),
        format!("bound_center {x} {y} {z} bound_radius {}", res.bound.radius),
    ];
    let (svg, what) = match m.ball {
        Some(b) => {
            notes[0] = format!("evd {}: region of ball {b} of {name}", evd::VERSION);
            let (svg, k) = region_svg(d, b, &res, &cam, &notes);
            (svg, format!("{k} triangles of the region of ball {b}"))
        }
        None => {
            notes[0] = format!("evd {}: edges of the diagram of {name}", evd::VERSION);
            let (svg, k) = edges_svg(d, &res, &cam, &notes);
            (svg, format!("{k} edge polylines"))
        }
    };
    let format = Format::of(path).expect("parse requires .svg or .png");
    let bytes = encode(svg, format)?;
    std::fs::write(path, &bytes)
        .map_err(|e| Failure::Io(format!("{}: cannot write: {e}", path.display())))?;
    eprintln!(
        "evd: {}: {what}; {} bytes of {}; max_edge_length {}, bound radius {}; {:.3} s",
        path.display(),
        bytes.len(),
        format.name(),
        res.max_edge_length,
        res.bound.radius,
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
