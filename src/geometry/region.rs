//! Areas of faces, and areas and volumes of regions, from the oriented face meshes.
//!
//! The volume of a region follows from the divergence theorem: for a closed surface oriented
//! outwards, `V = Σ det(v0 − o, v1 − o, v2 − o) / 6` over its triangles, for any apex `o`.
//! A bounded region is closed by its faces; its apex is its ball's centre. An unbounded region
//! is measured inside the bound ball `(C, R)`: its faces inside the bound plus the patch `P` of
//! the bound sphere that lies in the region close it. With the apex at `C`, the patch
//! contributes exactly `R · area(P) / 3 = R³ Ω / 3`, where `Ω` is the solid angle of `P`,
//! found from its boundary, the faces' rim edges (chords between rim samples taken as great
//! circle arcs, an O(h²) error like the chords of the faces themselves).
//!
//! The area of a region is the sum of its faces' areas (inside the bound for unbounded
//! faces; the patch of the bound sphere is not counted).

use std::f64::consts::PI;

use super::face_mesh::FaceMesh;
use super::Resolution;
use crate::Diagram;

/// A measured quantity, and whether it was cut at the bound sphere (the face or region is
/// unbounded, and only its part inside the bound was measured).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measure {
    pub value: f64,
    pub clipped: bool,
}

/// Area and volume of one region.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegionMeasure {
    pub area: f64,
    pub volume: f64,
    /// The region is unbounded: both numbers are of its part inside the bound.
    pub clipped: bool,
}

impl Diagram {
    /// The area of face `f` (inside `res.bound` when the face is unbounded).
    pub fn face_area(&self, f: usize, res: &Resolution) -> Measure {
        let mesh = self.face_mesh(f, res);
        Measure {
            value: mesh.area(),
            clipped: mesh.clipped,
        }
    }

    /// The area of the boundary of ball `b`'s region: the sum of its faces' areas.
    pub fn region_area(&self, b: usize, res: &Resolution) -> Measure {
        let m = self.region_measure(b, res);
        Measure {
            value: m.area,
            clipped: m.clipped,
        }
    }

    /// The volume of ball `b`'s region (inside `res.bound` when it is unbounded).
    pub fn region_volume(&self, b: usize, res: &Resolution) -> Measure {
        let m = self.region_measure(b, res);
        Measure {
            value: m.volume,
            clipped: m.clipped,
        }
    }

    /// Area and volume of ball `b`'s region, meshing each of its faces once.
    pub fn region_measure(&self, b: usize, res: &Resolution) -> RegionMeasure {
        let mut acc = RegionSum::new(self, b, res);
        for &f in self.ball_faces(b) {
            acc.add_face(self.faces()[f as usize].balls, &self.face_mesh(f as usize, res));
        }
        acc.finish()
    }

    /// [`Self::region_measure`] of every ball, meshing each face once for both its balls.
    pub fn region_measures(&self, res: &Resolution) -> Vec<RegionMeasure> {
        let mut sums: Vec<RegionSum> =
            (0..self.balls().len()).map(|b| RegionSum::new(self, b, res)).collect();
        for (f, face) in self.faces().iter().enumerate() {
            let mesh = self.face_mesh(f, res);
            for ball in face.balls {
                sums[ball as usize].add_face(face.balls, &mesh);
            }
        }
        sums.into_iter().map(RegionSum::finish).collect()
    }
}

/// The running sums of one region.
struct RegionSum {
    ball: u32,
    hidden: bool,
    bounded: bool,
    has_faces: bool,
    apex: [f64; 3],
    bound_radius: f64,
    area: f64,
    six_volume: f64,
    solid_angle: f64,
}

impl RegionSum {
    fn new(d: &Diagram, b: usize, res: &Resolution) -> RegionSum {
        let info = &d.ball_info()[b];
        RegionSum {
            ball: b as u32,
            hidden: info.hidden(),
            bounded: info.bounded(),
            has_faces: !d.ball_faces(b).is_empty(),
            apex: if info.bounded() { d.balls()[b].center } else { res.bound.center },
            bound_radius: res.bound.radius,
            area: 0.0,
            six_volume: 0.0,
            solid_angle: 0.0,
        }
    }

    /// Adds a face of this region with balls `pair`, meshed as `mesh`.
    fn add_face(&mut self, pair: [u32; 2], mesh: &FaceMesh) {
        // The mesh's normals point towards pair[1]: outwards for pair[0]'s region.
        let outward = if pair[0] == self.ball { 1.0 } else { -1.0 };
        self.area += mesh.area();
        let tets: f64 = mesh.triangles.iter().map(|t| det_from(self.apex, mesh.corners(t))).sum();
        self.six_volume += outward * tets;
        if !self.bounded {
            // The patch's boundary runs against the faces' rim: reversed for an outward mesh.
            let angle: f64 = mesh
                .rim_edges
                .iter()
                .map(|&[u, v]| {
                    let (u, v) = (mesh.vertices[u as usize], mesh.vertices[v as usize]);
                    triangle_solid_angle(self.apex, REFERENCE, v, u)
                })
                .sum();
            self.solid_angle += outward * angle;
        }
    }

    fn finish(self) -> RegionMeasure {
        if self.hidden {
            return RegionMeasure {
                area: 0.0,
                volume: 0.0,
                clipped: false,
            };
        }
        let mut volume = self.six_volume / 6.0;
        if !self.bounded {
            let omega = if self.has_faces {
                self.solid_angle.rem_euclid(4.0 * PI)
            } else {
                4.0 * PI // alone: the region is all of space
            };
            volume += self.bound_radius.powi(3) * omega / 3.0;
        }
        RegionMeasure {
            area: self.area,
            volume,
            clipped: !self.bounded,
        }
    }
}

/// `det(a − o, b − o, c − o)`: six times the signed volume of the tetrahedron.
fn det_from(o: [f64; 3], [a, b, c]: [[f64; 3]; 3]) -> f64 {
    let (a, b, c) = (sub(a, o), sub(b, o), sub(c, o));
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// A fixed unit direction for the fan of spherical triangles; any direction gives the patch's
/// solid angle modulo 4π. An irrational-looking one keeps it off symmetric inputs' rims.
const REFERENCE: [f64; 3] = [0.538_016_277_3, 0.804_372_156_2, -0.252_142_393_7];

/// The signed solid angle at `o` of the spherical triangle with unit direction `q` and the
/// directions of points `u`, `v` (Van Oosterom & Strackee): positive when `q, u, v` run
/// counterclockwise seen from outside.
fn triangle_solid_angle(o: [f64; 3], q: [f64; 3], u: [f64; 3], v: [f64; 3]) -> f64 {
    let unit = |p: [f64; 3]| {
        let w = sub(p, o);
        let n = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        [w[0] / n, w[1] / n, w[2] / n]
    };
    let (a, b, c) = (unit_dir(q), unit(u), unit(v));
    let dot = |x: [f64; 3], y: [f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    let triple = det_from([0.0; 3], [a, b, c]);
    2.0 * triple.atan2(1.0 + dot(a, b) + dot(b, c) + dot(c, a))
}

fn unit_dir(q: [f64; 3]) -> [f64; 3] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    [q[0] / n, q[1] / n, q[2] / n]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn octant_has_an_eighth_of_the_sphere() {
        let o = [1.0, 2.0, 3.0];
        let corners = [[2.0, 2.0, 3.0], [1.0, 3.0, 3.0], [1.0, 2.0, 4.0]];
        // Fan over the octant's boundary (counterclockwise seen from outside).
        let omega: f64 = (0..3)
            .map(|k| triangle_solid_angle(o, REFERENCE, corners[k], corners[(k + 1) % 3]))
            .sum();
        assert!((omega.rem_euclid(4.0 * PI) - PI / 2.0).abs() < 1e-12, "{omega}");
    }

    #[test]
    fn unit_cube_volume_by_tetrahedra() {
        // Two triangles per face, outward, apex at a corner and at the centre.
        let v = |i: usize| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64];
        let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        for apex in [[0.0; 3], [0.5; 3], [3.0, -1.0, 2.0]] {
            let six: f64 = quads
                .iter()
                .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
                .map(|t| det_from(apex, t.map(v)))
                .sum();
            assert!((six / 6.0 - 1.0).abs() < 1e-12, "{apex:?}: {}", six / 6.0);
        }
    }
}
