//! Writers of triangle soups and polylines as Wavefront OBJ and ASCII PLY.
//!
//! Coordinates are written with Rust's `Display` of `f64`: the shortest decimal that reads
//! back to the same number, never in exponent notation. OBJ indices are 1-based, PLY's
//! 0-based. Every triangle and polyline carries the index of the diagram face or edge it came
//! from: an OBJ group `g face_F_A_B` / `g edge_E` before it, a PLY property `diagram_face` /
//! `diagram_edge`.

use std::io::{self, Write};
use std::path::Path;

/// The file formats, chosen by the output's extension.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Format {
    Obj,
    Ply,
}

impl Format {
    /// `.obj` or `.ply` (any case); `None` for anything else.
    pub fn of(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "obj" => Some(Format::Obj),
            "ply" => Some(Format::Ply),
            _ => None,
        }
    }
}

/// Triangles grouped by the diagram face they mesh.
#[derive(Debug, Default)]
pub struct Triangles {
    pub vertices: Vec<[f64; 3]>,
    pub triangles: Vec<[u32; 3]>,
    /// One per face written: (face index, its two balls, first triangle); the face's
    /// triangles run up to the next group's first.
    pub groups: Vec<(u32, [u32; 2], usize)>,
}

/// Polylines, one per diagram edge.
#[derive(Debug, Default)]
pub struct Polylines {
    pub vertices: Vec<[f64; 3]>,
    /// (edge index, first vertex, number of vertices).
    pub lines: Vec<(u32, u32, u32)>,
}

impl Triangles {
    /// Appends one face's mesh (its vertices are not shared with other faces).
    pub fn push(&mut self, face: u32, balls: [u32; 2], vertices: &[[f64; 3]], tris: &[[u32; 3]]) {
        let base = self.vertices.len() as u32;
        self.groups.push((face, balls, self.triangles.len()));
        self.vertices.extend_from_slice(vertices);
        self.triangles
            .extend(tris.iter().map(|t| t.map(|i| i + base)));
    }

    /// The triangles of group `g`.
    fn group_range(&self, g: usize) -> std::ops::Range<usize> {
        let end = self.groups.get(g + 1).map_or(self.triangles.len(), |n| n.2);
        self.groups[g].2..end
    }
}

impl Polylines {
    /// Appends edge `edge`'s polyline; empty ones are skipped.
    pub fn push(&mut self, edge: u32, points: &[[f64; 3]]) {
        if points.is_empty() {
            return;
        }
        let first = self.vertices.len() as u32;
        self.vertices.extend_from_slice(points);
        self.lines.push((edge, first, points.len() as u32));
    }

    /// The number of line segments (PLY edges).
    pub fn segments(&self) -> usize {
        self.lines
            .iter()
            .map(|&(_, _, n)| n.saturating_sub(1) as usize)
            .sum()
    }
}

fn write_vertex(out: &mut dyn Write, prefix: &str, [x, y, z]: [f64; 3]) -> io::Result<()> {
    writeln!(out, "{prefix}{x} {y} {z}")
}

fn comments(out: &mut dyn Write, mark: &str, lines: &[String]) -> io::Result<()> {
    for line in lines {
        writeln!(out, "{mark}{line}")?;
    }
    Ok(())
}

/// Writes `t` in `format`; `notes` become comment lines of the header.
pub fn write_triangles(
    t: &Triangles,
    format: Format,
    notes: &[String],
    out: &mut dyn Write,
) -> io::Result<()> {
    match format {
        Format::Obj => {
            comments(out, "# ", notes)?;
            for &v in &t.vertices {
                write_vertex(out, "v ", v)?;
            }
            for (g, &(face, [a, b], _)) in t.groups.iter().enumerate() {
                writeln!(out, "g face_{face}_{a}_{b}")?;
                for tri in &t.triangles[t.group_range(g)] {
                    let [i, j, k] = tri.map(|i| i as u64 + 1);
                    writeln!(out, "f {i} {j} {k}")?;
                }
            }
            Ok(())
        }
        Format::Ply => {
            ply_vertex_header(out, notes, t.vertices.len())?;
            writeln!(out, "element face {}", t.triangles.len())?;
            writeln!(out, "property list uchar uint vertex_indices")?;
            writeln!(out, "property uint diagram_face\nend_header")?;
            for &v in &t.vertices {
                write_vertex(out, "", v)?;
            }
            for (g, &(face, _, _)) in t.groups.iter().enumerate() {
                for [i, j, k] in &t.triangles[t.group_range(g)] {
                    writeln!(out, "3 {i} {j} {k} {face}")?;
                }
            }
            Ok(())
        }
    }
}

/// The start of a PLY header: magic, format, the notes as comments, and `count` vertices of
/// three doubles each.
fn ply_vertex_header(out: &mut dyn Write, notes: &[String], count: usize) -> io::Result<()> {
    writeln!(out, "ply\nformat ascii 1.0")?;
    comments(out, "comment ", notes)?;
    writeln!(out, "element vertex {count}")?;
    writeln!(out, "property double x\nproperty double y\nproperty double z")
}

/// Writes `p` in `format`: OBJ `l` lines (one per edge), PLY `edge` elements (one per
/// segment).
pub fn write_polylines(
    p: &Polylines,
    format: Format,
    notes: &[String],
    out: &mut dyn Write,
) -> io::Result<()> {
    match format {
        Format::Obj => {
            comments(out, "# ", notes)?;
            for &v in &p.vertices {
                write_vertex(out, "v ", v)?;
            }
            for &(edge, first, n) in &p.lines {
                writeln!(out, "g edge_{edge}")?;
                write!(out, "l")?;
                for i in first..first + n {
                    write!(out, " {}", i as u64 + 1)?;
                }
                writeln!(out)?;
            }
            Ok(())
        }
        Format::Ply => {
            ply_vertex_header(out, notes, p.vertices.len())?;
            writeln!(out, "element edge {}", p.segments())?;
            writeln!(out, "property uint vertex1\nproperty uint vertex2")?;
            writeln!(out, "property uint diagram_edge\nend_header")?;
            for &v in &p.vertices {
                write_vertex(out, "", v)?;
            }
            for &(edge, first, n) in &p.lines {
                for i in first..(first + n).saturating_sub(1) {
                    writeln!(out, "{i} {} {edge}", i + 1)?;
                }
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> String {
        let mut buf = Vec::new();
        write(&mut buf).unwrap();
        String::from_utf8(buf).unwrap()
    }

    #[test]
    fn formats_by_extension() {
        assert_eq!(Format::of(Path::new("a/b.OBJ")), Some(Format::Obj));
        assert_eq!(Format::of(Path::new("c.ply")), Some(Format::Ply));
        assert_eq!(Format::of(Path::new("c.stl")), None);
        assert_eq!(Format::of(Path::new("obj")), None);
    }

    #[test]
    fn two_faces_obj_and_ply() {
        let mut t = Triangles::default();
        let square = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.5],
        ];
        t.push(4, [1, 2], &square, &[[0, 1, 2], [0, 2, 3]]);
        t.push(9, [2, 5], &square[..3], &[[2, 1, 0]]);
        let obj = text(|o| write_triangles(&t, Format::Obj, &["hi".into()], o));
        let want = "# hi\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5\nv 0 0 0\nv 1 0 0\nv 1 1 0\n\
                    g face_4_1_2\nf 1 2 3\nf 1 3 4\ng face_9_2_5\nf 7 6 5\n";
        assert_eq!(obj, want);
        let ply = text(|o| write_triangles(&t, Format::Ply, &[], o));
        assert!(ply.contains("element vertex 7\n") && ply.contains("element face 3\n"));
        assert!(ply.ends_with(
            "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0.5\n0 0 0\n1 0 0\n1 1 0\n\
                               3 0 1 2 4\n3 0 2 3 4\n3 6 5 4 9\n"
        ));
    }

    #[test]
    fn polylines_obj_and_ply() {
        let mut p = Polylines::default();
        p.push(3, &[[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]);
        p.push(4, &[]);
        p.push(5, &[[0.0; 3], [0.0, 0.25, 0.0]]);
        let obj = text(|o| write_polylines(&p, Format::Obj, &[], o));
        assert!(
            obj.ends_with("g edge_3\nl 1 2 3\ng edge_5\nl 4 5\n"),
            "{obj}"
        );
        let ply = text(|o| write_polylines(&p, Format::Ply, &[], o));
        assert!(ply.contains("element vertex 5\n") && ply.contains("element edge 3\n"));
        assert!(ply.ends_with("0 0.25 0\n0 1 3\n1 2 3\n3 4 5\n"), "{ply}");
    }
}
