//! End-to-end tests of `evd mesh` and `evd stats --measure`: the files parse back, their
//! counts match, and what they hold agrees with the library's measures.

mod common;

use common::{crambin_balls, evd, ok, temp, CRAMBIN};
use evd::geometry::edge_polyline;
use evd::{Ball, Bound, Diagram, Options, Resolution};

fn crambin() -> (String, Vec<Ball>) {
    (CRAMBIN.to_owned(), crambin_balls())
}

/// `n` random balls in a cube of side 12, radii in [1, 2) (a small linear congruential
/// generator, so the set is the same on every run); written to a file.
fn random_set(n: usize, seed: u64) -> (String, Vec<Ball>) {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let balls: Vec<Ball> = (0..n)
        .map(|_| Ball::new([12.0 * next(), 12.0 * next(), 12.0 * next()], 1.0 + next()))
        .collect();
    let text: String = balls
        .iter()
        .map(|b| {
            format!(
                "{} {} {} {}\n",
                b.center[0], b.center[1], b.center[2], b.radius
            )
        })
        .collect();
    let path = temp("random.xyzr");
    std::fs::write(&path, text).unwrap();
    (path.to_str().unwrap().to_owned(), balls)
}

/// An OBJ file read back: vertices, triangles (0-based), polylines (0-based) and the
/// resolution named in its header comments.
#[derive(Default)]
struct Obj {
    vertices: Vec<[f64; 3]>,
    triangles: Vec<[usize; 3]>,
    lines: Vec<Vec<usize>>,
    comments: Vec<String>,
}

fn parse_obj(text: &str) -> Obj {
    let mut obj = Obj::default();
    for line in text.lines() {
        let mut words = line.split_whitespace();
        let tag = words.next().unwrap_or("");
        let rest: Vec<&str> = words.collect();
        match tag {
            "#" => obj.comments.push(line[2..].to_owned()),
            "v" => {
                assert_eq!(rest.len(), 3, "{line}");
                let v: Vec<f64> = rest.iter().map(|w| w.parse().unwrap()).collect();
                obj.vertices.push([v[0], v[1], v[2]]);
            }
            "f" | "l" => {
                let idx: Vec<usize> = rest.iter().map(|w| w.parse().unwrap()).collect();
                for &i in &idx {
                    assert!(
                        i >= 1 && i <= obj.vertices.len(),
                        "index {i} out of range: {line}"
                    );
                }
                let idx: Vec<usize> = idx.iter().map(|i| i - 1).collect();
                if tag == "f" {
                    assert_eq!(idx.len(), 3, "{line}");
                    obj.triangles.push([idx[0], idx[1], idx[2]]);
                } else {
                    assert!(idx.len() >= 2, "{line}");
                    obj.lines.push(idx);
                }
            }
            "g" => assert_eq!(rest.len(), 1, "{line}"),
            other => panic!("unexpected OBJ line tag {other:?}: {line}"),
        }
    }
    obj
}

/// The resolution the header comments name.
fn resolution_of(comments: &[String]) -> Resolution {
    let find = |key: &str| -> Vec<f64> {
        let line = comments.iter().find(|c| c.starts_with(key)).expect(key);
        line.split_whitespace()
            .filter_map(|w| w.parse().ok())
            .collect()
    };
    let h = find("max_edge_length")[0];
    let b = find("bound_center");
    Resolution {
        max_edge_length: h,
        bound: Bound {
            center: [b[0], b[1], b[2]],
            radius: b[3],
        },
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Total area, and the volume enclosed (divergence theorem, apex `o`).
fn area_volume(obj: &Obj, o: [f64; 3]) -> (f64, f64) {
    let (mut area, mut six_volume) = (0.0, 0.0);
    for t in &obj.triangles {
        let [a, b, c] = t.map(|i| obj.vertices[i]);
        let n = cross(sub(b, a), sub(c, a));
        area += 0.5 * dot(n, n).sqrt();
        six_volume += dot(sub(a, o), cross(sub(b, o), sub(c, o)));
    }
    (area, six_volume / 6.0)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

fn median_radius(balls: &[Ball]) -> f64 {
    let mut r: Vec<f64> = balls.iter().map(|b| b.radius).collect();
    r.sort_by(f64::total_cmp);
    let n = r.len();
    if n % 2 == 1 {
        r[n / 2]
    } else {
        0.5 * (r[n / 2 - 1] + r[n / 2])
    }
}

#[test]
fn obj_region_matches_region_measure() {
    let (path, balls) = crambin();
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let bounded = (0..balls.len())
        .find(|&b| d.ball_info()[b].bounded() && b >= 10)
        .unwrap();
    let unbounded = (0..balls.len())
        .find(|&b| !d.ball_info()[b].bounded())
        .unwrap();
    for ball in [bounded, unbounded] {
        let out = temp("cell.obj");
        let o = evd(&[
            "mesh",
            &path,
            "--ball",
            &ball.to_string(),
            "-o",
            out.to_str().unwrap(),
        ]);
        ok(&o);
        let obj = parse_obj(&std::fs::read_to_string(&out).unwrap());
        let res = resolution_of(&obj.comments);
        // The documented defaults.
        assert_eq!(res.max_edge_length, 0.25 * median_radius(&balls));
        let want = d.region_measure(ball, &res);
        assert_eq!(want.clipped, ball == unbounded);
        let meshes: Vec<_> = d
            .ball_faces(ball)
            .iter()
            .map(|&f| d.face_mesh(f as usize, &res))
            .collect();
        assert_eq!(
            obj.vertices.len(),
            meshes.iter().map(|m| m.vertices.len()).sum::<usize>()
        );
        assert_eq!(
            obj.triangles.len(),
            meshes.iter().map(|m| m.triangles.len()).sum::<usize>()
        );
        assert!(!obj.triangles.is_empty());
        let (area, volume) = area_volume(&obj, balls[ball].center);
        assert!(
            close(area, want.area, 1e-9),
            "ball {ball}: area {area} vs {}",
            want.area
        );
        if ball == bounded {
            // Outward normals: the closed surface encloses the region's (positive) volume.
            assert!(
                close(volume, want.volume, 1e-9),
                "volume {volume} vs {}",
                want.volume
            );
            assert!(volume > 0.0);
        }
    }
}

/// Reads an ASCII PLY: the header's elements (name, count, property count, has a list), and
/// the body lines, checked against the counts.
fn check_ply(text: &str) -> Vec<(String, usize)> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("ply"));
    assert_eq!(lines.next(), Some("format ascii 1.0"));
    let mut elements: Vec<(String, usize, usize, bool)> = Vec::new();
    for line in lines.by_ref() {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w[0] {
            "comment" => {}
            "element" => elements.push((w[1].to_owned(), w[2].parse().unwrap(), 0, false)),
            "property" => {
                let e = elements.last_mut().unwrap();
                e.2 += 1;
                e.3 |= w[1] == "list";
            }
            "end_header" => break,
            other => panic!("unexpected header line {other:?}"),
        }
    }
    let body: Vec<&str> = lines.collect();
    assert_eq!(
        body.len(),
        elements.iter().map(|e| e.1).sum::<usize>(),
        "body line count"
    );
    let vertices = elements[0].1;
    let mut at = 0;
    for (name, count, props, list) in &elements {
        for line in &body[at..at + count] {
            let w: Vec<&str> = line.split_whitespace().collect();
            if *list {
                let n: usize = w[0].parse().unwrap();
                assert_eq!(w.len(), 1 + n + props - 1, "{name}: {line}");
                for i in &w[1..=n] {
                    assert!(i.parse::<usize>().unwrap() < vertices, "{line}");
                }
            } else {
                assert_eq!(w.len(), *props, "{name}: {line}");
                for x in &w {
                    assert!(x.parse::<f64>().unwrap().is_finite(), "{line}");
                }
                if name == "edge" {
                    for i in &w[..2] {
                        assert!(i.parse::<usize>().unwrap() < vertices, "{line}");
                    }
                }
            }
        }
        at += count;
    }
    elements.into_iter().map(|e| (e.0, e.1)).collect()
}

#[test]
fn ply_counts_match_body_and_library() {
    let (path, balls) = random_set(25, 7);
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let out = temp("all.ply");
    let o = evd(&[
        "mesh",
        &path,
        "--max-edge-length",
        "0.6",
        "-o",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    let text = std::fs::read_to_string(&out).unwrap();
    let elements = check_ply(&text);
    let comments: Vec<String> = text
        .lines()
        .filter_map(|l| l.strip_prefix("comment "))
        .map(str::to_owned)
        .collect();
    let res = resolution_of(&comments);
    assert_eq!(res.max_edge_length, 0.6);
    let (mut nv, mut nt) = (0, 0);
    for f in 0..d.faces().len() {
        let m = d.face_mesh(f, &res);
        nv += m.vertices.len();
        nt += m.triangles.len();
    }
    assert_eq!(
        elements,
        vec![("vertex".to_owned(), nv), ("face".to_owned(), nt)]
    );
    assert!(nt > 0);
}

#[test]
fn edges_obj_and_ply_hold_the_polylines() {
    let (path, balls) = random_set(25, 11);
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let obj_path = temp("edges.obj");
    let ply_path = temp("edges.ply");
    for out in [&obj_path, &ply_path] {
        let o = evd(&[
            "mesh",
            &path,
            "--edges",
            "--max-edge-length",
            "0.5",
            "--bound",
            "30",
            "-o",
            out.to_str().unwrap(),
        ]);
        ok(&o);
    }
    let obj = parse_obj(&std::fs::read_to_string(&obj_path).unwrap());
    // The bound's centre is the centre of the balls' bounding box, as the header says.
    let file_res = resolution_of(&obj.comments);
    assert_eq!(
        (file_res.max_edge_length, file_res.bound.radius),
        (0.5, 30.0)
    );
    let polylines: Vec<Vec<[f64; 3]>> = (0..d.edges().len())
        .map(|e| edge_polyline(&d, e, &file_res))
        .collect();
    let points: usize = polylines.iter().map(Vec::len).sum();
    let segments: usize = polylines.iter().map(|p| p.len().saturating_sub(1)).sum();
    let kept = polylines.iter().filter(|p| !p.is_empty()).count();
    assert!(points > 0 && kept > 0);
    assert_eq!(obj.vertices.len(), points);
    assert_eq!(obj.lines.len(), kept);
    assert_eq!(obj.lines.iter().map(Vec::len).sum::<usize>(), points);
    assert!(obj.triangles.is_empty());
    // Each polyline's points, in order, are the library's.
    let mut library = polylines.iter().filter(|p| !p.is_empty());
    for line in &obj.lines {
        let want = library.next().unwrap();
        let got: Vec<[f64; 3]> = line.iter().map(|&i| obj.vertices[i]).collect();
        assert_eq!(&got, want);
    }
    let elements = check_ply(&std::fs::read_to_string(&ply_path).unwrap());
    assert_eq!(
        elements,
        vec![("vertex".to_owned(), points), ("edge".to_owned(), segments)]
    );
}

/// The flat `{"key":number,...}` object of `evd stats`, numbers only.
fn stat(json: &str, key: &str) -> Option<f64> {
    let start = json.find(&format!("\"{key}\":"))? + key.len() + 3;
    let rest = &json[start..];
    let end = rest.find([',', '}']).unwrap();
    Some(rest[..end].parse().unwrap())
}

#[test]
fn stats_measure_sums_bounded_regions() {
    let (path, balls) = random_set(40, 3);
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    let plain = evd(&["stats", &path]);
    ok(&plain);
    let plain = String::from_utf8(plain.stdout).unwrap();
    assert_eq!(stat(&plain, "bounded_volume"), None);
    assert_eq!(stat(&plain, "bounded_area"), None);
    let o = evd(&["stats", "--measure", &path]);
    ok(&o);
    let json = String::from_utf8(o.stdout).unwrap();
    let h = stat(&json, "max_edge_length").unwrap();
    assert_eq!(h, 0.25 * median_radius(&balls));
    // Bounded regions are meshed whole: the bound does not matter for them.
    let res = Resolution {
        max_edge_length: h,
        bound: Bound {
            center: [6.0; 3],
            radius: 100.0,
        },
    };
    let (mut volume, mut area, mut count) = (0.0, 0.0, 0);
    for b in 0..balls.len() {
        let info = d.ball_info()[b];
        if info.bounded() && !info.hidden() {
            let m = d.region_measure(b, &res);
            volume += m.volume;
            area += m.area;
            count += 1;
        }
    }
    assert!(count > 0 && volume > 0.0);
    let got_volume = stat(&json, "bounded_volume").unwrap();
    let got_area = stat(&json, "bounded_area").unwrap();
    assert!(close(got_volume, volume, 1e-9), "{got_volume} vs {volume}");
    assert!(close(got_area, area, 1e-9), "{got_area} vs {area}");
    // Every other key is that of plain `stats`, in the same order.
    let keys = |s: &str| -> Vec<String> {
        s.split('"')
            .skip(1)
            .step_by(2)
            .map(str::to_owned)
            .filter(|k| k != "seconds")
            .collect()
    };
    let (plain_keys, measured_keys) = (keys(&plain), keys(&json));
    assert_eq!(measured_keys[..plain_keys.len()], plain_keys[..]);
}

#[test]
fn structure_input_and_usage_errors() {
    let pdb = concat!(env!("CARGO_MANIFEST_DIR"), "/../data/1crn.pdb");
    let out = temp("p.ply");
    ok(&evd(&[
        "mesh",
        pdb,
        "--ball",
        "3",
        "-o",
        out.to_str().unwrap(),
    ]));
    assert!(!check_ply(&std::fs::read_to_string(&out).unwrap()).is_empty());
    let (path, _) = crambin();
    let bad = temp("x.stl");
    for args in [
        vec!["mesh", path.as_str()],
        vec!["mesh", path.as_str(), "-o", bad.to_str().unwrap()],
        vec![
            "mesh",
            path.as_str(),
            "--ball",
            "327",
            "-o",
            out.to_str().unwrap(),
        ],
        vec!["stats", "--bound", "3", path.as_str()],
    ] {
        let o = evd(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8_lossy(&o.stderr).starts_with("evd: "));
    }
    assert!(!bad.exists());
}
