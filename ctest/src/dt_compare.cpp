// dt_*: with one common radius the Euclidean Voronoi diagram of balls is the Voronoi diagram of
// the centres, i.e. the dual of their Delaunay triangulation. This program compares evd's output
// with CGAL::Delaunay_triangulation_3 (Exact_predicates_inexact_constructions_kernel):
//
//   vertices : evd vertex quadruples            == finite Delaunay cells (as index sets)
//   centres  : evd vertex centre / radius       == circumcentre / circumradius - r, within 1e-9
//              relative (certified bound: the circumcentre is an interval enclosure from
//              Exact_predicates_exact_constructions_kernel, refined to exact when wide); the
//              scale is max(scene bounding-box diagonal, circumradius)
//   edges    : evd edges (gate triples, kind, end vertices) == Delaunay facets (interior facet:
//              segment between its two cells' vertices; hull facet: ray from the finite cell's)
//   faces    : evd faces (ball pairs)            == finite Delaunay edges
//   unbounded: balls without EVD_BALL_BOUNDED    == convex-hull vertices (adjacent to infinity)
//
// Degeneracy: random double coordinates are in general position, but rounded protein
// coordinates (0.001 A) can be exactly co-spherical. Cells whose circumsphere passes exactly
// through the opposite vertex of a neighbour (exact side_of_sphere == ON_BOUNDARY) are
// "co-spherical"; such groups have no unique triangulation, so the comparison excludes exactly:
// co-spherical cells, facets and edges incident to one, and evd items whose balls all lie in one
// co-spherical group. The counts of everything excluded are printed.
//
// usage: dt_compare TEST random N SEED [RADIUS]
//        dt_compare TEST file PATH [RADIUS]          (the file's radii are replaced by RADIUS)
#include "common.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <map>
#include <numeric>
#include <unordered_map>

using namespace evdtest;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<int, K, CGAL::Delaunay_triangulation_cell_base_3<K>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using DT = CGAL::Delaunay_triangulation_3<K, Tds>;

namespace {

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) { return p[x] == x ? x : p[x] = find(p[x]); }
  void unite(int a, int b) { p[find(a)] = find(b); }
};

[[noreturn]] void usage() {
  std::fprintf(stderr, "usage: dt_compare TEST random N SEED [RADIUS] | dt_compare TEST file PATH [RADIUS]\n");
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) usage();
  const std::string test = argv[1], mode = argv[2];
  double radius = 1.5;
  Scene scene;
  if (mode == "random" && argc >= 5) {
    if (argc >= 6) radius = std::atof(argv[5]);
    scene = random_scene(std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10),
                         radius, radius);
  } else if (mode == "file") {
    if (argc >= 5) radius = std::atof(argv[4]);
    scene = read_xyzr(argv[3]);
    for (evd_ball& b : scene.balls) b.r = radius;
    scene.scale = bbox_scale(scene.balls);
  } else {
    usage();
  }
  const std::size_t n = scene.balls.size();
  std::printf("dt: %s: %zu balls, common radius %g, scene scale %.4g\n", scene.name.c_str(), n,
              radius, scene.scale);
  Checker ck(test);

  // ---- evd
  const EvdResult ev = run_evd(scene);
  const bool evd_ok = ck.check(ev.status == EVD_OK, "evd_build returns EVD_OK",
                               ev.status == EVD_OK ? "" : fmt("status %d: %s", int(ev.status), ev.error.c_str()));
  if (evd_ok) print_evd_counts(ev);

  // ---- CGAL
  std::vector<std::pair<K::Point_3, std::uint32_t>> pts;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    pts.emplace_back(K::Point_3(scene.balls[i].x, scene.balls[i].y, scene.balls[i].z), std::uint32_t(i));
  Timer tdt;
  DT dt(pts.begin(), pts.end());
  const double dt_seconds = tdt.seconds();
  std::printf("CGAL: Delaunay_triangulation_3 of %zu points: %zu vertices, %zu finite cells, "
              "%zu finite facets, %zu finite edges\n",
              n, dt.number_of_vertices(), dt.number_of_finite_cells(), dt.number_of_finite_facets(),
              dt.number_of_finite_edges());
  print_times("Delaunay_triangulation_3", ev.seconds, dt_seconds);
  if (!ck.check(dt.dimension() == 3, "CGAL triangulation is 3-dimensional")) return ck.finish("flat input");

  // ---- co-spherical (degenerate) cells, in groups
  int ncells = 0;
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) c->info() = ncells++;
  std::vector<char> deg(ncells, 0);
  UnionFind uf(ncells);
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    for (int i = 0; i < 4; ++i) {
      DT::Cell_handle nb = c->neighbor(i);
      if (nb->info() < c->info()) continue;  // each pair once
      const DT::Vertex_handle opp = nb->vertex(nb->index(DT::Cell_handle(c)));
      CGAL::Bounded_side side;
      if (!dt.is_infinite(opp)) {
        side = dt.side_of_sphere(c, opp->point());
      } else {
        side = dt.side_of_sphere(nb, c->vertex(i)->point());
      }
      if (side == CGAL::ON_BOUNDARY) {
        deg[c->info()] = deg[nb->info()] = 1;
        uf.unite(c->info(), nb->info());
      }
    }
  }
  // Members of each co-spherical group, and the groups of each ball.
  std::unordered_map<int, std::unordered_set<std::uint32_t>> group_members;
  for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c) {
    if (!deg[c->info()]) continue;
    auto& m = group_members[uf.find(c->info())];
    for (int i = 0; i < 4; ++i)
      if (!dt.is_infinite(c->vertex(i))) m.insert(c->vertex(i)->info());
  }
  std::unordered_map<std::uint32_t, std::vector<int>> groups_of;
  for (auto& [g, m] : group_members)
    for (std::uint32_t b : m) groups_of[b].push_back(g);
  auto in_one_group = [&](const std::uint32_t* idx, int k) {
    auto it = groups_of.find(idx[0]);
    if (it == groups_of.end()) return false;
    for (int g : it->second) {
      const auto& m = group_members[g];
      bool all = true;
      for (int j = 1; j < k && all; ++j) all = m.count(idx[j]) != 0;
      if (all) return true;
    }
    return false;
  };
  std::size_t deg_finite_cells = 0;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) deg_finite_cells += deg[c->info()];
  std::printf("co-spherical: %zu finite CGAL cells (of %zu) are co-spherical with a neighbour, in %zu "
              "groups; %s\n",
              deg_finite_cells, dt.number_of_finite_cells(), group_members.size(),
              group_members.empty() ? "nothing is excluded"
                                    : "items in these groups are excluded from the comparison");

  if (!evd_ok) {  // nothing to compare; the co-spherical count above tells whether it was degenerate
    std::printf("input saved to %s\n", save_scene(scene, test).c_str());
    return ck.finish(fmt("evd_build failed (status %d) on an input with %zu co-spherical CGAL cells",
                         int(ev.status), deg_finite_cells));
  }

  auto quad_of = [&](DT::Cell_handle c) {
    return sorted(Quad{c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(),
                       c->vertex(3)->info()});
  };

  // ---- vertices
  std::unordered_map<Quad, std::uint32_t, ArrayHash<4>> evd_vertex_of;  // quad -> vertex index
  std::size_t dup_vertices = 0, bad_sphere = 0;
  for (std::size_t i = 0; i < ev.vertices.size(); ++i) {
    const evd_vertex& v = ev.vertices[i];
    const Quad q{v.balls[0], v.balls[1], v.balls[2], v.balls[3]};
    if (!evd_vertex_of.emplace(q, std::uint32_t(i)).second) ++dup_vertices;
    if (ev.vertex_spheres[i] > 1) ++bad_sphere;
  }
  ck.check(dup_vertices == 0, "no quadruple appears twice among evd vertices (equal radii: one tangent sphere)",
           fmt("%zu duplicates", dup_vertices));
  ck.check(bad_sphere == 0, "every vertex sphere label is 0 or 1", fmt("%zu bad", bad_sphere));

  QuadSet cgal_certain, cgal_deg;
  std::vector<Quad> missing_v;
  double max_center_rel = 0, max_radius_rel = 0;
  Quad worst_center{};
  std::size_t exact_refinements = 0;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    const Quad q = quad_of(c);
    if (deg[c->info()]) {
      cgal_deg.insert(q);
      continue;
    }
    cgal_certain.insert(q);
    auto it = evd_vertex_of.find(q);
    if (it == evd_vertex_of.end()) {
      missing_v.push_back(q);
      continue;
    }
    const evd_vertex& v = ev.vertices[it->second];
    EK::Point_3 p[4];
    for (int k = 0; k < 4; ++k) {
      const evd_ball& b = scene.balls[q[k]];
      p[k] = EK::Point_3(b.x, b.y, b.z);
    }
    EK::Point_3 cc = CGAL::circumcenter(p[0], p[1], p[2], p[3]);
    EK::FT r2 = CGAL::squared_distance(cc, p[0]);
    std::pair<double, double> iv[3] = {CGAL::to_interval(cc.x()), CGAL::to_interval(cc.y()),
                                       CGAL::to_interval(cc.z())};
    std::pair<double, double> ir2 = CGAL::to_interval(r2);
    const double tight = 1e-13 * std::max(scene.scale, std::sqrt(std::max(0.0, ir2.second)));
    bool wide = ir2.second - ir2.first > tight * tight + 1e-13 * ir2.second;
    for (int k = 0; k < 3; ++k) wide = wide || iv[k].second - iv[k].first > tight;
    if (wide) {  // refine to the exact value
      ++exact_refinements;
      CGAL::exact(cc);
      CGAL::exact(r2);
      for (int k = 0; k < 3; ++k) iv[k] = CGAL::to_interval(k == 0 ? cc.x() : k == 1 ? cc.y() : cc.z());
      ir2 = CGAL::to_interval(r2);
    }
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double e = std::max(std::abs(v.center[k] - iv[k].first), std::abs(v.center[k] - iv[k].second));
      d2 += e * e;
    }
    const double rlo = std::sqrt(std::max(0.0, ir2.first)), rhi = std::sqrt(std::max(0.0, ir2.second));
    const double s = std::max(scene.scale, rhi);
    const double crel = std::sqrt(d2) / s;
    const double rrel = std::max(std::abs(v.radius + radius - rlo), std::abs(v.radius + radius - rhi)) / s;
    if (crel > max_center_rel) {
      max_center_rel = crel;
      worst_center = q;
    }
    max_radius_rel = std::max(max_radius_rel, rrel);
  }
  std::vector<Quad> extra_v;
  std::size_t excluded_v = 0;
  for (const auto& [q, i] : evd_vertex_of) {
    (void)i;
    if (cgal_certain.count(q)) continue;
    if (cgal_deg.count(q) || in_one_group(q.data(), 4))
      ++excluded_v;
    else
      extra_v.push_back(q);
  }
  std::printf("vertices: evd %zu, CGAL finite cells %zu (compared %zu, co-spherical %zu); "
              "evd vertices in co-spherical groups (excluded) %zu\n",
              ev.vertices.size(), dt.number_of_finite_cells(), cgal_certain.size(), cgal_deg.size(),
              excluded_v);
  ck.check(missing_v.empty(), "every CGAL cell is an evd vertex",
           fmt("%zu missing", missing_v.size()) +
               (missing_v.empty() ? "" : ": " + list_some(missing_v.begin(), missing_v.end(), quad_str)));
  ck.check(extra_v.empty(), "every evd vertex is a CGAL cell",
           fmt("%zu extra", extra_v.size()) +
               (extra_v.empty() ? "" : ": " + list_some(extra_v.begin(), extra_v.end(), quad_str)));
  std::printf("centres: max |evd centre - circumcentre| / scale = %.3e (at %s), max |evd radius + r - "
              "circumradius| / scale = %.3e (%zu of %zu circumcentres refined to exact)\n",
              max_center_rel, quad_str(worst_center).c_str(), max_radius_rel, exact_refinements,
              cgal_certain.size());
  if (max_center_rel > 1e-9) {
    // Diagnostics of the worst vertex: its balls, both centres, and how well each satisfies the
    // tangency equations (a small residual with a large centre error = ill-conditioned quadruple).
    const std::uint32_t worst = evd_vertex_of[worst_center];
    const evd_vertex& v = ev.vertices[worst];
    EK::Point_3 p[4];
    for (int k = 0; k < 4; ++k) {
      const evd_ball& b = scene.balls[worst_center[k]];
      std::printf("  worst vertex ball %u: %.17g %.17g %.17g %.17g\n", worst_center[k], b.x, b.y, b.z, b.r);
      p[k] = EK::Point_3(b.x, b.y, b.z);
    }
    const EK::Point_3 cc = CGAL::circumcenter(p[0], p[1], p[2], p[3]);
    const double c[3] = {CGAL::to_double(CGAL::exact(cc.x())), CGAL::to_double(CGAL::exact(cc.y())),
                         CGAL::to_double(CGAL::exact(cc.z()))};
    const double R = std::sqrt(CGAL::to_double(CGAL::exact(CGAL::squared_distance(cc, p[0]))));
    const double vol = CGAL::to_double(CGAL::exact(CGAL::volume(p[0], p[1], p[2], p[3])));
    auto residual = [&](const double* x, double t) {
      double m = 0;
      for (int k = 0; k < 4; ++k) {
        const evd_ball& b = scene.balls[worst_center[k]];
        m = std::max(m, std::abs(std::hypot(x[0] - b.x, x[1] - b.y, x[2] - b.z) - b.r - t));
      }
      return m;
    };
    std::printf("  worst vertex: evd centre (%.17g, %.17g, %.17g) t %.17g, sphere %u; max tangency residual "
                "%.3e\n",
                v.center[0], v.center[1], v.center[2], v.radius, unsigned(ev.vertex_spheres[worst]), residual(v.center, v.radius));
    std::printf("  worst vertex: exact circumcentre (%.17g, %.17g, %.17g) R - r %.17g; residual %.3e; "
                "tetrahedron volume %.3e, circumradius %.4g\n",
                c[0], c[1], c[2], R - radius, residual(c, R - radius), vol, R);
    K::Point_3 q[4];
    for (int k = 0; k < 4; ++k) {
      const evd_ball& b = scene.balls[worst_center[k]];
      q[k] = K::Point_3(b.x, b.y, b.z);
    }
    const K::Point_3 cd = CGAL::circumcenter(q[0], q[1], q[2], q[3]);
    std::printf("  worst vertex: for comparison, CGAL's double-precision (Epick) circumcentre is off by "
                "%.3e / scale\n",
                std::hypot(cd.x() - c[0], cd.y() - c[1], cd.z() - c[2]) / std::max(scene.scale, R));
  }
  ck.check(max_center_rel <= 1e-9, "vertex centres == circumcentres within 1e-9 relative",
           fmt("max %.3e", max_center_rel));
  ck.check(max_radius_rel <= 1e-9, "vertex radii == circumradius - r within 1e-9 relative",
           fmt("max %.3e", max_radius_rel));

  // ---- edges (Voronoi edges <-> Delaunay facets)
  std::unordered_map<Tri, std::vector<std::uint32_t>, ArrayHash<3>> evd_edges_of;
  for (std::size_t i = 0; i < ev.edges.size(); ++i) {
    const evd_edge& e = ev.edges[i];
    evd_edges_of[Tri{e.gates[0], e.gates[1], e.gates[2]}].push_back(std::uint32_t(i));
  }
  auto vertex_quad = [&](std::uint32_t vi, Quad& q) {
    if (vi >= ev.vertices.size()) return false;
    const evd_vertex& v = ev.vertices[vi];
    q = Quad{v.balls[0], v.balls[1], v.balls[2], v.balls[3]};
    return true;
  };
  TriSet cgal_facets_all;
  std::size_t facets_certain = 0, facets_deg = 0, edge_missing = 0, edge_wrong = 0;
  std::vector<std::string> edge_problems;
  for (auto f = dt.finite_facets_begin(); f != dt.finite_facets_end(); ++f) {
    const DT::Cell_handle c = f->first, nb = c->neighbor(f->second);
    Tri t;
    for (int k = 0, j = 0; k < 4; ++k)
      if (k != f->second) t[j++] = c->vertex(k)->info();
    t = sorted(t);
    cgal_facets_all.insert(t);
    if (deg[c->info()] || deg[nb->info()]) {
      ++facets_deg;
      continue;
    }
    ++facets_certain;
    auto it = evd_edges_of.find(t);
    if (it == evd_edges_of.end()) {
      ++edge_missing;
      if (edge_problems.size() < 8) edge_problems.push_back("missing " + tri_str(t));
      continue;
    }
    bool ok = it->second.size() == 1;
    const evd_edge& e = ev.edges[it->second[0]];
    const std::uint32_t kind = ev.edge_kinds[it->second[0]];
    Quad qs{}, qe{};
    if (ok && !dt.is_infinite(c) && !dt.is_infinite(nb)) {
      const Quad a = quad_of(c), b = quad_of(nb);
      ok = kind == EVD_EDGE_SEGMENT && vertex_quad(e.start, qs) && vertex_quad(e.end, qe) &&
           ((qs == a && qe == b) || (qs == b && qe == a));
    } else if (ok) {
      const Quad a = quad_of(dt.is_infinite(c) ? nb : c);
      ok = kind == EVD_EDGE_RAY && e.end == EVD_NONE && vertex_quad(e.start, qs) && qs == a;
    }
    if (!ok) {
      ++edge_wrong;
      if (edge_problems.size() < 8)
        edge_problems.push_back(fmt("%s: %zu evd edges, kind %u start %u end %u", tri_str(t).c_str(),
                                    it->second.size(), kind, e.start, e.end));
    }
  }
  std::size_t edge_extra = 0, edge_excluded = 0;
  for (const auto& [t, list] : evd_edges_of) {
    if (cgal_facets_all.count(t)) continue;
    if (in_one_group(t.data(), 3)) {
      edge_excluded += list.size();
    } else {
      edge_extra += list.size();
      if (edge_problems.size() < 8) edge_problems.push_back("extra " + tri_str(t));
    }
  }
  std::printf("edges: evd %zu, CGAL finite facets %zu (compared %zu, next to a co-spherical cell %zu); "
              "evd edges in co-spherical groups (excluded) %zu\n",
              ev.edges.size(), dt.number_of_finite_facets(), facets_certain, facets_deg, edge_excluded);
  ck.check(edge_missing == 0 && edge_wrong == 0 && edge_extra == 0,
           "evd edges == Delaunay facets (gates, segment/ray, end vertices)",
           fmt("%zu missing, %zu wrong, %zu extra", edge_missing, edge_wrong, edge_extra) +
               (edge_problems.empty() ? "" : ": " + list_some(edge_problems.begin(), edge_problems.end(),
                                                            [](const std::string& s) { return s; })));

  // ---- faces (Voronoi faces <-> Delaunay edges)
  PairSet evd_faces;
  std::size_t dup_faces = 0;
  for (const evd_face& f : ev.faces)
    if (!evd_faces.insert(pair_key(f.balls[0], f.balls[1])).second) ++dup_faces;
  PairSet cgal_edges_all;
  std::size_t dt_edges_certain = 0, dt_edges_deg = 0;
  std::vector<std::uint64_t> missing_f, extra_f;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const std::uint64_t k = pair_key(e->first->vertex(e->second)->info(), e->first->vertex(e->third)->info());
    cgal_edges_all.insert(k);
    bool certain = true;
    auto cc = dt.incident_cells(*e), done = cc;
    do {
      certain = certain && !deg[cc->info()];
    } while (++cc != done);
    if (!certain) {
      ++dt_edges_deg;
      continue;
    }
    ++dt_edges_certain;
    if (!evd_faces.count(k)) missing_f.push_back(k);
  }
  std::size_t excluded_f = 0;
  for (std::uint64_t k : evd_faces) {
    if (cgal_edges_all.count(k)) continue;
    const std::uint32_t ab[2] = {std::uint32_t(k >> 32), std::uint32_t(k & 0xffffffffu)};
    if (in_one_group(ab, 2))
      ++excluded_f;
    else
      extra_f.push_back(k);
  }
  std::printf("faces: evd %zu, CGAL finite edges %zu (compared %zu, next to a co-spherical cell %zu); "
              "evd faces in co-spherical groups (excluded) %zu\n",
              ev.faces.size(), dt.number_of_finite_edges(), dt_edges_certain, dt_edges_deg, excluded_f);
  ck.check(dup_faces == 0, "no ball pair appears twice among evd faces", fmt("%zu duplicates", dup_faces));
  ck.check(missing_f.empty(), "every Delaunay edge is an evd face",
           fmt("%zu missing", missing_f.size()) +
               (missing_f.empty() ? "" : ": " + list_some(missing_f.begin(), missing_f.end(), pair_str)));
  ck.check(extra_f.empty(), "every evd face is a Delaunay edge",
           fmt("%zu extra", extra_f.size()) +
               (extra_f.empty() ? "" : ": " + list_some(extra_f.begin(), extra_f.end(), pair_str)));

  // ---- unbounded regions <-> convex hull
  std::vector<DT::Vertex_handle> hull;
  dt.adjacent_vertices(dt.infinite_vertex(), std::back_inserter(hull));
  std::unordered_set<std::uint32_t> hull_set, unbounded;
  for (auto v : hull) hull_set.insert(v->info());
  std::size_t hidden = 0;
  for (std::size_t i = 0; i < ev.balls.size(); ++i) {
    if (ev.balls[i].flags & EVD_BALL_HIDDEN) {
      ++hidden;
      continue;
    }
    if (!(ev.balls[i].flags & EVD_BALL_BOUNDED)) unbounded.insert(std::uint32_t(i));
  }
  std::vector<std::uint32_t> only_hull, only_evd;
  for (std::uint32_t h : hull_set)
    if (!unbounded.count(h)) only_hull.push_back(h);
  for (std::uint32_t u : unbounded)
    if (!hull_set.count(u)) only_evd.push_back(u);
  std::sort(only_hull.begin(), only_hull.end());
  std::sort(only_evd.begin(), only_evd.end());
  auto u32s = [](std::uint32_t x) { return std::to_string(x); };
  std::printf("unbounded: evd %zu balls, CGAL convex-hull vertices %zu; evd hidden %zu, CGAL duplicate "
              "points %zu\n",
              unbounded.size(), hull_set.size(), hidden, n - dt.number_of_vertices());
  ck.check(ev.balls.size() == n, "evd reports one ball info per input ball");
  ck.check(hidden == n - dt.number_of_vertices(), "hidden balls == duplicate centres",
           fmt("evd %zu, CGAL %zu", hidden, n - dt.number_of_vertices()));
  ck.check(only_hull.empty() && only_evd.empty(), "unbounded regions == convex-hull vertices",
           fmt("%zu hull vertices bounded in evd, %zu unbounded in evd but not on the hull", only_hull.size(),
               only_evd.size()) +
               (only_hull.empty() ? "" : "; hull-only: " + list_some(only_hull.begin(), only_hull.end(), u32s)) +
               (only_evd.empty() ? "" : "; evd-only: " + list_some(only_evd.begin(), only_evd.end(), u32s)));

  if (ck.failures()) std::printf("input saved to %s\n", save_scene(scene, test).c_str());
  return ck.finish(fmt("vertices %zu/%zu, edges %zu/%zu, faces %zu/%zu, hull %zu/%zu, co-spherical cells "
                       "excluded %zu, max centre dev %.2e, evd %.3fs vs CGAL DT %.3fs (x%.1f)",
                       ev.vertices.size(), dt.number_of_finite_cells(), ev.edges.size(),
                       dt.number_of_finite_facets(), ev.faces.size(), dt.number_of_finite_edges(),
                       unbounded.size(), hull_set.size(), deg_finite_cells, max_center_rel, ev.seconds,
                       dt_seconds, dt_seconds > 0 ? ev.seconds / dt_seconds : 0.0));
}
