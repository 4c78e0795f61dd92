//! End-to-end tests of `evd picture`: the SVG is well-formed enough, holds one `<polyline>`
//! per run of edge polyline points inside the bound sphere (or one `<polygon>` per triangle of a
//! region's mesh); a `.png` output is an 800 × 800 PNG of that same SVG with a drawing on it;
//! usage errors exit 2.

mod common;

use common::{crambin_balls, evd, ok, temp, CRAMBIN};
use evd::geometry::edge_polyline;
use evd::{Ball, Bound, Diagram, Options, Resolution};
use resvg::tiny_skia::{Pixmap, Transform};

/// The resolution `--max-edge-length 0.5 --bound 30` gives: the bound is centred at the
/// centre of the balls' bounding box.
fn resolution(balls: &[Ball]) -> Resolution {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for b in balls {
        for k in 0..3 {
            lo[k] = lo[k].min(b.center[k]);
            hi[k] = hi[k].max(b.center[k]);
        }
    }
    Resolution {
        max_edge_length: 0.5,
        bound: Bound {
            center: [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k])),
            radius: 30.0,
        },
    }
}

/// Runs `evd picture` on crambin with the resolution above, writing to a fresh temporary
/// file named `name` (its extension picks the format); returns the file's bytes.
fn picture_file(name: &str, extra: &[&str]) -> Vec<u8> {
    let out = temp(name);
    let mut args = vec![
        "picture",
        CRAMBIN,
        "--max-edge-length",
        "0.5",
        "--bound",
        "30",
        "-o",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    ok(&evd(&args));
    std::fs::read(&out).unwrap()
}

/// Runs `evd picture` to an SVG file; returns the SVG text after checking its framing.
fn picture(extra: &[&str]) -> String {
    let svg = String::from_utf8(picture_file("p.svg", extra)).unwrap();
    assert!(svg.starts_with("<svg "), "{}", &svg[..80.min(svg.len())]);
    assert!(svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<svg").count(), 1);
    assert_eq!(svg.matches("</svg>").count(), 1);
    assert_eq!(svg.matches('<').count(), svg.matches('>').count());
    assert!(svg.contains("viewBox=\"0 0 800 800\""));
    svg
}

/// Every coordinate pair in the `points` attributes lies inside the viewBox.
fn points_in_view(svg: &str) -> usize {
    let mut n = 0;
    for chunk in svg.split("points=\"").skip(1) {
        let list = chunk.split('"').next().unwrap();
        for pair in list.split_whitespace() {
            let (x, y) = pair.split_once(',').unwrap();
            let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            assert!((0.0..=800.0).contains(&x) && (0.0..=800.0).contains(&y), "{pair}");
            n += 1;
        }
    }
    n
}

#[test]
fn edges_one_polyline_per_run_inside_the_bound() {
    let balls = crambin_balls();
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let res = resolution(&balls);
    let polylines: Vec<Vec<[f64; 3]>> = (0..d.edges().len())
        .map(|e| edge_polyline(&d, e, &res))
        .collect();
    // Only the runs of two or more consecutive points inside the bound sphere are drawn.
    let inside = |p: &[f64; 3]| {
        let d: f64 = (0..3).map(|k| (p[k] - res.bound.center[k]).powi(2)).sum();
        d <= res.bound.radius * res.bound.radius
    };
    let runs: Vec<&[[f64; 3]]> =
        polylines.iter().flat_map(|p| p.split(|q| !inside(q))).filter(|r| r.len() >= 2).collect();
    let kept = runs.len();
    let points: usize = runs.iter().map(|r| r.len()).sum();
    assert!(kept > 1000);
    for view in ["iso", "x", "y", "z"] {
        let svg = picture(&["--view", view]);
        assert_eq!(svg.matches("<polyline").count(), kept, "view {view}");
        assert_eq!(svg.matches("<polygon").count(), 0);
        assert_eq!(points_in_view(&svg), points);
        assert!(svg.contains(&format!("<!-- view {view} -->")));
    }
    // The default view is iso.
    assert!(picture(&[]).contains("<!-- view iso -->"));
}

#[test]
fn ball_one_polygon_per_triangle() {
    let balls = crambin_balls();
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let res = resolution(&balls);
    for ball in [0usize, 10, 100] {
        let triangles: usize = d
            .ball_faces(ball)
            .iter()
            .map(|&f| d.face_mesh(f as usize, &res).triangles.len())
            .sum();
        assert!(triangles > 0);
        let svg = picture(&["--ball", &ball.to_string(), "--view=z"]);
        assert_eq!(svg.matches("<polygon").count(), triangles, "ball {ball}");
        assert_eq!(svg.matches("<polyline").count(), 0);
        assert_eq!(points_in_view(&svg), 3 * triangles);
    }
}

#[test]
fn usage_errors_exit_2() {
    let out = temp("u.svg");
    let out = out.to_str().unwrap();
    for bad in [
        &["picture"][..],
        &["picture", CRAMBIN],
        &["picture", "-o"],
        &["picture", "-o", "a.jpg"],
        &["picture", "-o", "a.png.gz"],
        &["picture", "-o", out, "--view"],
        &["picture", "-o", out, "--view", "w"],
        &["picture", "-o", out, "--view=xy"],
        &["picture", "-o", out, "--ball", "-1"],
        &["picture", "-o", out, "--ball", "x"],
        &["picture", "-o", out, "--edges"],
        &["picture", "-o", out, "--measure"],
        &["picture", "-o", out, "--bound", "0"],
        &["picture", "-o", out, "--bogus"],
        &["stats", "--view", "x"],
    ] {
        let o = evd(bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
    }
    // A ball index past the end is bad input, also exit 2, and writes nothing.
    let o = evd(&["picture", "-o", out, "--ball", "327"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!std::path::Path::new(out).exists());
}

/// The eight bytes every PNG file starts with.
const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', b'\r', b'\n', 0x1a, b'\n'];

/// Width and height from the IHDR chunk, which the PNG format puts first, right after the
/// signature: length (4 bytes), "IHDR", then width and height as big-endian u32.
fn ihdr_size(png: &[u8]) -> (u32, u32) {
    assert_eq!(&png[12..16], b"IHDR");
    let be = |k: usize| u32::from_be_bytes(png[k..k + 4].try_into().unwrap());
    (be(16), be(20))
}

/// Pixels that are not the picture's opaque white background.
fn drawn_pixels(p: &Pixmap) -> usize {
    p.pixels()
        .iter()
        .filter(|c| (c.red(), c.green(), c.blue()) != (255, 255, 255))
        .count()
}

/// Checks the PNG written for `extra` and returns its number of drawn pixels: the signature,
/// 800 × 800 (the SVG's size, promised by `evd --help`), opaque everywhere (the SVG paints a
/// white background), and pixel for pixel the rendering of the SVG written for the same
/// arguments, so PNG and SVG cannot drift apart.
fn png_checked(extra: &[&str]) -> usize {
    let png = picture_file("p.png", extra);
    assert_eq!(png[..8], PNG_SIGNATURE);
    assert_eq!(ihdr_size(&png), (800, 800));
    let pixmap = Pixmap::decode_png(&png).unwrap();
    assert_eq!((pixmap.width(), pixmap.height()), (800, 800));
    assert!(pixmap.pixels().iter().all(|c| c.alpha() == 255));
    let svg = picture(extra);
    let tree = resvg::usvg::Tree::from_str(&svg, &Default::default()).unwrap();
    let mut expected = Pixmap::new(800, 800).unwrap();
    resvg::render(&tree, Transform::identity(), &mut expected.as_mut());
    assert!(
        pixmap.pixels() == expected.pixels(),
        "the PNG is not the SVG's rendering"
    );
    drawn_pixels(&pixmap)
}

#[test]
fn png_of_the_edges_is_the_svg_rendered_and_not_blank() {
    let drawn = png_checked(&["--view", "z"]);
    // Thousands of edge polylines at least 0.3 px wide across a 760 px square: well over 2 %
    // of the 640 000 pixels are touched (a blank or nearly blank image is not).
    assert!(drawn > 12_800, "{drawn} drawn pixels");
    // ... but they are lines, not a filled square.
    assert!(drawn < 400_000, "{drawn} drawn pixels");
}

#[test]
fn png_of_a_region_is_mostly_covered() {
    // The region is a convex-looking solid fitted to span the 760 px of the square in one
    // direction; its projection covers a large share of the image (ball 10 is not a sliver:
    // its SVG has 998 triangles).
    let drawn = png_checked(&["--ball", "10", "--view", "iso"]);
    assert!(drawn > 64_000, "{drawn} drawn pixels");
    // The margin (20 units on each side) stays background.
    assert!(drawn < 760 * 760, "{drawn} drawn pixels");
}

#[test]
fn png_extension_is_case_insensitive_and_svg_is_not_png() {
    let png = picture_file("P.PNG", &[]);
    assert_eq!(png[..8], PNG_SIGNATURE);
    let svg = picture_file("p.SVG", &[]);
    assert!(svg.starts_with(b"<svg "));
}
