// cdt_*: evd's face meshes against CGAL::Constrained_Delaunay_triangulation_2 of the same samples.
//
// evd meshes a face in the canonical position of its two balls (src/geometry/canonical.rs:
// midpoint of the centres at the origin, balls[0] at (0, 0, -d), balls[1] at (0, 0, +d)), where
// the bisector sheet is a graph z(x, y): it projects the boundary polylines to the xy-plane, adds
// a triangular lattice of interior points, builds spade's constrained Delaunay triangulation,
// keeps the inside triangles by parity and lifts every 2D point to the sheet. The C API does not
// expose the 2D samples, but it exposes the lifted mesh, and lifting is invertible: this program
//
//   1. builds the mesh of each compared face with evd_face_mesh_build (vertices, triangles,
//      measure), through the C API;
//   2. maps the mesh vertices back to the canonical position with a rigid motion computed here
//      from the two balls (same definition as canonical.rs, including its choice of the
//      in-plane rotation: x axis = z × (the world axis least aligned with z), normalised;
//      y = z × x), and projects them to xy: these are evd's 2D samples up to rounding;
//   3. inserts them into a CGAL CDT (Epick, Exact_predicates_tag), with the boundary edges of
//      evd's mesh (the edges used by exactly one triangle) as constraints, marks the faces by
//      nesting level (a flood fill from the infinite face that steps one level deeper across
//      each constrained edge) and keeps the odd levels, i.e. the inside;
//   4. lifts each CGAL vertex back to the 3D position of the evd vertex it came from.
//
// Compared per face: the triangle sets (oriented index triples; CGAL's counterclockwise in the
// canonical xy-plane must be evd's "counterclockwise seen from balls[1]"), the projected 2D area
// (same boundary polygon, so it agrees whatever the interior triangulation), and the lifted 3D
// area: CGAL's triangles over evd's vertices against evd_face_mesh_measure. Per region, for the
// bounded balls: the sum of the CGAL face areas against evd_diagram_region_measure's area.
//
// Tolerances, all relative:
//   - The triangles are the same, as oriented triples, on every face (asserted). With the same
//     samples and the same constraints the constrained Delaunay triangulation of the inside is
//     unique unless four samples are cocircular (points outside the region cannot change it:
//     they are not visible from inside across the constraints), both libraries decide with
//     exact predicates, and the triangular lattice has no cocircular neighbours. The 2D points
//     here differ from evd's by the rounding of the round trip through 3D (~1e-16 relative), so
//     only a near-tie closer than that could flip a diagonal; none was seen (measured: no face
//     differs in random n = 50 seeds 1..10 at h = 0.5 (187..233 faces each), seeds 1 and 2 at
//     h = 0.25, 1crn at h = 0.5 (2244 faces)). A failure lists the faces; their area
//     difference is reported separately.
//   - 3D face area 1e-9 (the issue's), region area 1e-9: with the same triangles the areas
//     differ by summation order only (measured: at most 1.8e-15). A flipped diagonal would change
//     the lifted area by about (curvature * h^2) times the quadrilateral's area, which is why
//     the triangles, not only the areas, are compared.
//   - 2D face area 1e-12.
//   - Mesh vertices on the sheet: |z - z(x, y)| <= 1e-12 * scene scale in the frame built here
//     (checks that this frame is evd's canonical frame).
//   - CGAL keeps every sample: no vertex merged, none added by constraint intersections.
//
// Faces compared: those of bounded regions (a face with a ball flagged EVD_BALL_BOUNDED and only
// Segment or Closed edges), which evd meshes whole, without the bound sphere. Unbounded faces
// are not compared: their rim depends on the bound, and a bound holding every vertex of a random
// set is far larger than the scene (far vertices of nearly flat hull quadruples), too many lattice
// points at a fine step.
//
// usage: cdt_compare TEST random N SEED H     (molecular radii in [1.2, 1.9], 1 ball / 18 A^3)
//        cdt_compare TEST file PATH H
#include "common.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <map>
#include <unordered_map>

using namespace evdtest;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<int, K>;  // nesting level, -1 = unset
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

namespace {

struct V3 {
  double x, y, z;
};
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 scaled(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }

double triangle_area(V3 a, V3 b, V3 c) { return 0.5 * norm(cross(sub(b, a), sub(c, a))); }

// The canonical position of a ball pair (first, second), as in src/geometry/canonical.rs.
struct Frame {
  V3 origin, x, y, z;
  double half_distance;
  static bool make(V3 first, V3 second, Frame& f) {
    const V3 axis = sub(second, first);
    const double length = norm(axis);
    if (!(std::isfinite(length) && length > 0)) return false;
    f.z = scaled(axis, 1.0 / length);
    // The world axis least aligned with z, ties resolved in the order x, y, z.
    const double ax = std::abs(f.z.x), ay = std::abs(f.z.y), az = std::abs(f.z.z);
    V3 helper = (ax <= ay && ax <= az) ? V3{1, 0, 0} : (ay <= az ? V3{0, 1, 0} : V3{0, 0, 1});
    const V3 x = cross(f.z, helper);
    f.x = scaled(x, 1.0 / norm(x));
    f.y = cross(f.z, f.x);
    f.origin = scaled(V3{first.x + second.x, first.y + second.y, first.z + second.z}, 0.5);
    f.half_distance = 0.5 * length;
    return true;
  }
  V3 to_canonical(V3 p) const {
    const V3 v = sub(p, origin);
    return {dot(v, x), dot(v, y), dot(v, z)};
  }
};

// The sheet height over canonical (x, y), as in src/geometry/sheet.rs.
double sheet_height(const evd_ball& a, const evd_ball& b, double d, double x, double y) {
  const double alpha = 0.5 * (a.r - b.r);
  const double beta_sq = (d - std::abs(alpha)) * (d + std::abs(alpha));
  return alpha * std::sqrt(1.0 + (x * x + y * y) / beta_sq);
}

// A triangle as an oriented index triple, rotated so that its smallest index comes first.
Tri canonical_rotation(Tri t) {
  while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  return t;
}

struct FaceResult {
  bool ok = false;              // the comparison could be made
  std::string problem;          // why not
  std::size_t vertices = 0, triangles = 0, boundary_edges = 0, cgal_triangles = 0;
  std::size_t cgal_vertices = 0;
  std::size_t same_triangles = 0;  // oriented triples present in both
  bool clipped = false;
  double evd_area = 0, evd_area_own = 0, cgal_area = 0;  // lifted 3D
  double evd_area2 = 0, cgal_area2 = 0;                 // projected 2D
  double max_sheet_dev = 0;                             // |z - z(x, y)|
  double evd_seconds = 0, cgal_seconds = 0;
};

// Flood fill by nesting level: the infinite face's component is level 0; crossing a
// constrained edge goes one level deeper.
void mark_nesting(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::deque<std::pair<CDT::Face_handle, int>> border;  // seeds of the next levels
  border.emplace_back(cdt.infinite_face(), 0);
  while (!border.empty()) {
    auto [seed, level] = border.front();
    border.pop_front();
    if (seed->info() != -1) continue;
    std::deque<CDT::Face_handle> queue{seed};
    seed->info() = level;
    while (!queue.empty()) {
      CDT::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle g = f->neighbor(i);
        if (g->info() != -1) continue;
        if (cdt.is_constrained(CDT::Edge(f, i))) {
          border.emplace_back(g, level + 1);
        } else {
          g->info() = level;
          queue.push_back(g);
        }
      }
    }
  }
}

FaceResult compare_face(const evd_diagram* d, const std::vector<evd_ball>& balls, const evd_face& face,
                        std::uint32_t index, double h, const double* bound_c, double bound_r,
                        double scale) {
  FaceResult r;
  evd_face_mesh* mesh = nullptr;
  Timer t_evd;
  evd_status s = evd_face_mesh_build(d, index, h, bound_c, bound_r, &mesh);
  if (s != EVD_OK) {
    r.problem = fmt("evd_face_mesh_build: status %d: %s", int(s), evd_last_error());
    return r;
  }
  const double* xyz = nullptr;
  const std::uint32_t* idx = nullptr;
  std::size_t nv = 0, nt = 0;
  evd_measure m{};
  if (evd_face_mesh_vertices(mesh, &xyz, &nv) != EVD_OK || evd_face_mesh_triangles(mesh, &idx, &nt) != EVD_OK ||
      evd_face_mesh_measure(mesh, &m) != EVD_OK) {
    r.problem = fmt("a mesh accessor failed: %s", evd_last_error());
    evd_face_mesh_free(mesh);
    return r;
  }
  r.evd_seconds = t_evd.seconds();
  r.vertices = nv;
  r.triangles = nt;
  r.evd_area = m.value;
  r.clipped = (m.flags & EVD_CLIPPED) != 0;
  std::vector<V3> world(nv);
  for (std::size_t i = 0; i < nv; ++i) world[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  std::vector<Tri> tris(nt);
  for (std::size_t t = 0; t < nt; ++t) tris[t] = {idx[3 * t], idx[3 * t + 1], idx[3 * t + 2]};
  evd_face_mesh_free(mesh);
  if (nt == 0) {
    r.problem = "empty mesh";
    return r;
  }

  const evd_ball &a = balls[face.balls[0]], &b = balls[face.balls[1]];
  Frame frame;
  if (!Frame::make({a.x, a.y, a.z}, {b.x, b.y, b.z}, frame)) {
    r.problem = "coincident centres";
    return r;
  }
  std::vector<K::Point_2> plane(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const V3 q = frame.to_canonical(world[i]);
    plane[i] = K::Point_2(q.x, q.y);
    const double dev = std::abs(q.z - sheet_height(a, b, frame.half_distance, q.x, q.y));
    r.max_sheet_dev = std::max(r.max_sheet_dev, dev / scale);
  }

  // evd's own numbers from its triangles: lifted area (over the world vertices), 2D area.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use;  // undirected edge -> count
  std::vector<std::pair<std::uint32_t, std::uint32_t>> directed;
  for (const Tri& t : tris) {
    r.evd_area_own += triangle_area(world[t[0]], world[t[1]], world[t[2]]);
    // CGAL::area is the signed area: positive for counterclockwise triangles.
    r.evd_area2 += CGAL::area(plane[t[0]], plane[t[1]], plane[t[2]]);
    for (int k = 0; k < 3; ++k) {
      std::uint32_t u = t[k], v = t[(k + 1) % 3];
      ++edge_use[{std::min(u, v), std::max(u, v)}];
    }
  }

  // ---- CGAL: same points, boundary edges as constraints.
  Timer t_cgal;
  CDT cdt;
  std::vector<CDT::Vertex_handle> handle(nv);
  CDT::Face_handle hint;
  for (std::size_t i = 0; i < nv; ++i) {
    handle[i] = cdt.insert(plane[i], hint);
    handle[i]->info() = std::uint32_t(i);
    hint = handle[i]->face();
  }
  for (const auto& [e, uses] : edge_use) {
    if (uses == 1) {
      cdt.insert_constraint(handle[e.first], handle[e.second]);
      ++r.boundary_edges;
    } else if (uses != 2) {
      r.problem = fmt("mesh edge (%u %u) used by %d triangles", e.first, e.second, uses);
      return r;
    }
  }
  r.cgal_vertices = cdt.number_of_vertices();
  if (r.cgal_vertices != nv) {
    r.problem = fmt("CGAL has %zu vertices for %zu samples (merged or split)", r.cgal_vertices, nv);
    return r;
  }
  for (std::size_t i = 0; i < nv; ++i) {
    if (handle[i]->info() != i) {
      r.problem = fmt("sample %zu merged with sample %u", i, handle[i]->info());
      return r;
    }
  }
  mark_nesting(cdt);

  TriSet evd_set;
  for (const Tri& t : tris) evd_set.insert(canonical_rotation(t));
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 != 1) continue;
    const Tri t = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    ++r.cgal_triangles;
    r.cgal_area += triangle_area(world[t[0]], world[t[1]], world[t[2]]);
    r.cgal_area2 += CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    if (evd_set.count(canonical_rotation(t))) ++r.same_triangles;
  }
  r.cgal_seconds = t_cgal.seconds();
  r.ok = true;
  return r;
}

double rel(double a, double b) {
  const double m = std::max(std::abs(a), std::abs(b));
  return m > 0 ? std::abs(a - b) / m : 0.0;
}

[[noreturn]] void usage() {
  std::fprintf(stderr, "usage: cdt_compare TEST random N SEED H | cdt_compare TEST file PATH H\n");
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6 && !(argc == 5 && std::string(argv[2]) == "file")) usage();
  const std::string test = argv[1], mode = argv[2];
  Scene scene;
  if (mode == "random") {
    scene = random_scene(std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10), 1.2, 1.9);
  } else if (mode == "file") {
    scene = read_xyzr(argv[3]);
  } else {
    usage();
  }
  const double h = std::atof(argv[argc - 1]);
  std::printf("cdt: %s: %zu balls, scene scale %.4g, max_edge_length %g\n", scene.name.c_str(),
              scene.balls.size(), scene.scale, h);
  Checker ck(test);

  evd_diagram* d = nullptr;
  const evd_status s = evd_build(scene.balls.data(), scene.balls.size(), nullptr, &d);
  if (!ck.check(s == EVD_OK, "evd_build returns EVD_OK", s == EVD_OK ? "" : fmt("status %d: %s", int(s), evd_last_error()))) {
    std::printf("input saved to %s\n", save_scene(scene, test).c_str());
    return ck.finish("evd_build failed");
  }
  const evd_face* faces = nullptr;
  const evd_edge* edges = nullptr;
  const evd_ball_info* info = nullptr;
  const std::uint32_t* face_edges = nullptr;
  const std::uint32_t* ball_faces = nullptr;
  const std::uint32_t* face_edge_at = nullptr;
  const std::uint32_t* ball_face_at = nullptr;
  const evd_vertex* vertices = nullptr;
  std::size_t nf = 0, ne = 0, nb = 0, nfe = 0, nbf = 0, nv = 0, nfe_at = 0, nbf_at = 0;
  const bool read = evd_diagram_faces(d, &faces, &nf) == EVD_OK && evd_diagram_edges(d, &edges, &ne) == EVD_OK &&
                    evd_diagram_balls(d, &info, &nb) == EVD_OK &&
                    evd_diagram_face_edges(d, &face_edges, &nfe) == EVD_OK &&
                    evd_diagram_ball_faces(d, &ball_faces, &nbf) == EVD_OK &&
                    evd_diagram_face_edge_offsets(d, &face_edge_at, &nfe_at) == EVD_OK && nfe_at == nf + 1 &&
                    evd_diagram_ball_face_offsets(d, &ball_face_at, &nbf_at) == EVD_OK && nbf_at == nb + 1 &&
                    evd_diagram_vertices(d, &vertices, &nv) == EVD_OK;
  if (!ck.check(read, "diagram accessors")) {
    evd_diagram_free(d);
    return ck.finish("accessors failed");
  }

  // The bound (unused by the faces compared, which are bounded, but required): around every
  // ball centre and vertex, twice their extent, as tests/geometry_faces.rs does.
  double c[3] = {0, 0, 0};
  std::size_t np = 0;
  auto add = [&](double x, double y, double z) { c[0] += x, c[1] += y, c[2] += z, ++np; };
  for (const evd_ball& b : scene.balls) add(b.x, b.y, b.z);
  for (std::size_t i = 0; i < nv; ++i) add(vertices[i].center[0], vertices[i].center[1], vertices[i].center[2]);
  for (double& v : c) v /= double(np);
  double bound_r = 0;
  for (const evd_ball& b : scene.balls) bound_r = std::max(bound_r, norm(sub({b.x, b.y, b.z}, {c[0], c[1], c[2]})));
  for (std::size_t i = 0; i < nv; ++i)
    bound_r = std::max(bound_r, norm(sub({vertices[i].center[0], vertices[i].center[1], vertices[i].center[2]},
                                         {c[0], c[1], c[2]})));
  bound_r = 2 * bound_r + 1;

  // ---- faces of bounded regions
  std::vector<FaceResult> results(nf);
  std::vector<char> compared(nf, 0);
  std::size_t n_compared = 0, n_problem = 0, n_differ = 0, n_clipped = 0, bounded_balls = 0;
  std::size_t total_tris = 0, total_same = 0, total_cgal_tris = 0, total_vertices = 0;
  double max_rel3 = 0, max_rel2 = 0, max_rel_own = 0, max_dev = 0, max_rel3_differ = 0;
  double sum_evd = 0, sum_cgal = 0, evd_seconds = 0, cgal_seconds = 0;
  std::vector<std::string> problems, differing;
  Timer t_faces;
  for (std::size_t i = 0; i < nb; ++i) bounded_balls += (info[i].flags & EVD_BALL_BOUNDED) != 0;
  for (std::uint32_t f = 0; f < nf; ++f) {
    const evd_face& face = faces[f];
    bool bounded = (info[face.balls[0]].flags & EVD_BALL_BOUNDED) || (info[face.balls[1]].flags & EVD_BALL_BOUNDED);
    for (std::uint32_t k = face_edge_at[f]; bounded && k < face_edge_at[f + 1]; ++k) {
      std::uint32_t kind = 0;
      const bool known = evd_diagram_edge_kind(d, face_edges[k], &kind) == EVD_OK;
      ck.check(known, "evd_diagram_edge_kind of a face's edge");
      bounded = known && (kind == EVD_EDGE_SEGMENT || kind == EVD_EDGE_CLOSED);
    }
    if (!bounded) continue;
    FaceResult r = compare_face(d, scene.balls, face, f, h, c, bound_r, scene.scale);
    compared[f] = 1;
    if (!r.ok) {
      ++n_problem;
      problems.push_back(fmt("face %u (%u %u): %s", f, face.balls[0], face.balls[1], r.problem.c_str()));
      results[f] = r;
      continue;
    }
    ++n_compared;
    evd_seconds += r.evd_seconds;
    cgal_seconds += r.cgal_seconds;
    n_clipped += r.clipped;
    total_vertices += r.vertices;
    total_tris += r.triangles;
    total_cgal_tris += r.cgal_triangles;
    total_same += r.same_triangles;
    const double r3 = rel(r.cgal_area, r.evd_area);
    max_rel3 = std::max(max_rel3, r3);
    max_rel2 = std::max(max_rel2, rel(r.cgal_area2, r.evd_area2));
    max_rel_own = std::max(max_rel_own, rel(r.evd_area_own, r.evd_area));
    max_dev = std::max(max_dev, r.max_sheet_dev);
    sum_evd += r.evd_area;
    sum_cgal += r.cgal_area;
    if (r.same_triangles != r.triangles || r.cgal_triangles != r.triangles) {
      ++n_differ;
      max_rel3_differ = std::max(max_rel3_differ, r3);
      differing.push_back(fmt("face %u: evd %zu triangles, CGAL %zu, %zu shared, area rel diff %.3g", f,
                              r.triangles, r.cgal_triangles, r.same_triangles, r3));
    }
    results[f] = r;
  }
  const double face_seconds = t_faces.seconds();
  std::printf("faces: %zu in the diagram, %zu of bounded regions (%zu bounded balls), %zu compared, "
              "%zu could not be; %zu mesh vertices, %zu evd triangles, %zu CGAL triangles, %zu shared; "
              "%.2f s (evd_face_mesh_build %.2f s, CGAL CDT + marking %.2f s)\n",
              nf, n_compared + n_problem, bounded_balls, n_compared, n_problem, total_vertices, total_tris,
              total_cgal_tris, total_same, face_seconds, evd_seconds, cgal_seconds);
  for (const std::string& p : differing) std::printf("  differs: %s\n", p.c_str());

  ck.check(n_compared > 0, "some faces compared", fmt("%zu", n_compared));
  ck.check(problems.empty(), "every face of a bounded region meshes and inserts into the CDT",
           list_some(problems.begin(), problems.end(), [](const std::string& s) { return s; }, 4));
  ck.check(n_clipped == 0, "no compared face is clipped", fmt("%zu clipped", n_clipped));
  ck.check(max_dev <= 1e-12, "mesh vertices on the sheet in this program's canonical frame",
           fmt("max |z - z(x,y)| / scale = %.3g", max_dev));
  ck.check(max_rel_own <= 1e-12, "evd_face_mesh_measure = sum of its triangles' areas",
           fmt("max rel %.3g", max_rel_own));
  ck.check(n_differ == 0, "CGAL's CDT has evd's triangles (same oriented triples) on every face",
           fmt("%zu of %zu faces differ", n_differ, n_compared));
  ck.check(max_rel2 <= 1e-12, "projected 2D face areas agree within 1e-12", fmt("max rel %.3g", max_rel2));
  ck.check(max_rel3 <= 1e-9, "lifted 3D face areas agree within 1e-9",
           fmt("max rel %.3g (faces that triangulate differently: %.3g)", max_rel3, max_rel3_differ));

  // ---- regions of bounded balls: sum of CGAL face areas vs evd_diagram_region_measure
  std::size_t regions = 0, region_fail = 0;
  double max_rel_region = 0, region_evd = 0, region_cgal = 0;
  // A few regions (evd_diagram_region_measure meshes every face again): up to kRegions bounded
  // balls, evenly spaced in index order.
  const std::size_t kRegions = 10;
  std::vector<std::uint32_t> bounded_list;
  for (std::uint32_t i = 0; i < nb; ++i)
    if (info[i].flags & EVD_BALL_BOUNDED) bounded_list.push_back(i);
  std::vector<std::uint32_t> chosen;
  const std::size_t want = std::min(kRegions, bounded_list.size());
  for (std::size_t k = 0; k < want; ++k) chosen.push_back(bounded_list[k * bounded_list.size() / want]);
  for (std::uint32_t i : chosen) {
    evd_region_measure rm{};
    if (evd_diagram_region_measure(d, i, h, c, bound_r, &rm) != EVD_OK) {
      ++region_fail;
      continue;
    }
    double cgal = 0;
    bool all = true;
    for (std::uint32_t k = ball_face_at[i]; k < ball_face_at[i + 1]; ++k) {
      const std::uint32_t f = ball_faces[k];
      all = all && compared[f] && results[f].ok;
      cgal += results[f].cgal_area;
    }
    if (!all || (rm.flags & EVD_CLIPPED)) {
      ++region_fail;
      continue;
    }
    ++regions;
    region_evd += rm.area;
    region_cgal += cgal;
    max_rel_region = std::max(max_rel_region, rel(cgal, rm.area));
    std::printf("  region of ball %u: %u faces, evd area %.12g, CGAL area %.12g, volume %.6g\n", i,
                  ball_face_at[i + 1] - ball_face_at[i], rm.area, cgal, rm.volume);
  }
  ck.check(regions == want && want > 0 && region_fail == 0, "the chosen bounded regions measured and compared",
           fmt("%zu of %zu chosen, %zu bounded (%zu failed)", regions, want, bounded_balls, region_fail));
  ck.check(max_rel_region <= 1e-9, "region surface (sum of CGAL face areas) = evd_diagram_region_measure within 1e-9",
           fmt("max rel %.3g", max_rel_region));
  evd_diagram_free(d);

  return ck.finish(fmt("%zu faces compared (%zu triangulate differently), %zu triangles; face area max rel diff "
                       "3D %.3g, 2D %.3g; total face area evd %.10g CGAL %.10g; %zu regions, surface max rel "
                       "diff %.3g, total evd %.10g CGAL %.10g",
                       n_compared, n_differ, total_tris, max_rel3, max_rel2, sum_evd, sum_cgal, regions,
                       max_rel_region, region_evd, region_cgal));
}
