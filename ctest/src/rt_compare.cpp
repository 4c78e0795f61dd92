// rt_*: evd against CGAL::Regular_triangulation_3 with weights r^2 (the power diagram), and an
// exact certification of every evd vertex.
//
//   equal      radii all within 1e-7 of 1.5 (random centres): the power diagram and the
//              Euclidean (additively weighted) diagram of such balls have the same neighbour
//              pairs, so evd faces == RT finite edges exactly (RT edges only join non-hidden
//              vertices).
//   molecular  random radii in [1.2, 1.9] at 1 ball / 18 A^3, or a protein file: the two
//              diagrams differ, so the program prints both neighbour-pair counts and their
//              Jaccard index |A n B| / |A u B| and asserts it is at least FLOOR (measured, see
//              ctest/CMakeLists.txt).
//   certify    (every mode) each evd vertex v with signed radius t and balls i = 1..4, in
//              Exact_predicates_exact_constructions_kernel_with_sqrt (CORE::Expr), with the
//              double inputs and outputs converted exactly:
//                tangency  | |v - c_i| - r_i - t |  <= 1e-9 * scale     (max printed)
//                emptiness no ball j with |v - c_j| - r_j < t - 1e-9 * scale; balls strictly
//                          closer than t at all (exact sign, rounded double centre) are counted
//                          and the deepest is printed.
//              scale = bounding-box diagonal of the balls. Candidates for emptiness come from a
//              uniform grid (each vertex visits only cells within t + r_max).
//
// usage: rt_compare TEST equal N SEED
//        rt_compare TEST molecular N SEED FLOOR
//        rt_compare TEST file PATH FLOOR
#include "common.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel_with_sqrt.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

using namespace evdtest;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb0 = CGAL::Regular_triangulation_vertex_base_3<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K, Vb0>;
using Cb = CGAL::Regular_triangulation_cell_base_3<K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using RT = CGAL::Regular_triangulation_3<K, Tds>;
using XFT = CGAL::Exact_predicates_exact_constructions_kernel_with_sqrt::FT;

namespace {

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: rt_compare TEST equal N SEED | rt_compare TEST molecular N SEED FLOOR | "
               "rt_compare TEST file PATH FLOOR\n");
  std::exit(2);
}

// Uniform grid over the ball centres.
struct Grid {
  double lo[3], h;
  int dim[3];
  std::vector<std::uint32_t> start, items;  // CSR: cell -> ball indices
  explicit Grid(const std::vector<evd_ball>& b) {
    double hi[3];
    lo[0] = hi[0] = b[0].x;
    lo[1] = hi[1] = b[0].y;
    lo[2] = hi[2] = b[0].z;
    for (const evd_ball& q : b) {
      const double c[3] = {q.x, q.y, q.z};
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
    }
    const double vol = std::max(1e-300, (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1));
    h = std::cbrt(3.0 * vol / double(b.size()));  // about three balls per cell
    for (int k = 0; k < 3; ++k) dim[k] = std::max(1, std::min(256, int((hi[k] - lo[k]) / h) + 1));
    std::vector<std::uint32_t> cell(b.size());
    start.assign(std::size_t(dim[0]) * dim[1] * dim[2] + 1, 0);
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double c[3] = {b[i].x, b[i].y, b[i].z};
      int g[3];
      for (int k = 0; k < 3; ++k) g[k] = clampi(int(std::floor((c[k] - lo[k]) / h)), k);
      cell[i] = std::uint32_t((std::size_t(g[2]) * dim[1] + g[1]) * dim[0] + g[0]);
      ++start[cell[i] + 1];
    }
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    items.resize(b.size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < b.size(); ++i) items[fill[cell[i]]++] = std::uint32_t(i);
  }
  int clampi(int g, int k) const { return std::max(0, std::min(dim[k] - 1, g)); }
  // Calls f(j) for every ball whose centre may lie within distance R of p.
  template <class F>
  void query(const double p[3], double R, F f) const {
    int g0[3], g1[3];
    for (int k = 0; k < 3; ++k) {
      g0[k] = clampi(int(std::floor(std::max(-1e9, (p[k] - R - lo[k]) / h))), k);
      g1[k] = clampi(int(std::floor(std::min(1e9, (p[k] + R - lo[k]) / h))), k);
    }
    for (int z = g0[2]; z <= g1[2]; ++z)
      for (int y = g0[1]; y <= g1[1]; ++y)
        for (int x = g0[0]; x <= g1[0]; ++x) {
          // distance from p to the cell box (boundary cells extend to infinity)
          const int g[3] = {x, y, z};
          double d2 = 0;
          for (int k = 0; k < 3; ++k) {
            const double a = g[k] == 0 ? -1e300 : lo[k] + g[k] * h;
            const double b = g[k] == dim[k] - 1 ? 1e300 : lo[k] + (g[k] + 1) * h;
            const double e = p[k] < a ? a - p[k] : p[k] > b ? p[k] - b : 0.0;
            d2 += e * e;
          }
          if (d2 > R * R) continue;
          const std::size_t c = (std::size_t(z) * dim[1] + y) * dim[0] + x;
          for (std::uint32_t i = start[c]; i < start[c + 1]; ++i) f(items[i]);
        }
  }
};

double interval_abs_max(const std::pair<double, double>& iv) {
  return std::max(std::abs(iv.first), std::abs(iv.second));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) usage();
  const std::string test = argv[1], mode = argv[2];
  Scene scene;
  double floor = -1;
  if (mode == "equal" && argc == 5) {
    scene = random_scene(std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10),
                         1.5 - 0.5e-7, 1.5 + 0.5e-7);
  } else if (mode == "molecular" && argc == 6) {
    scene = random_scene(std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10), 1.2, 1.9);
    floor = std::atof(argv[5]);
  } else if (mode == "file" && argc == 5) {
    scene = read_xyzr(argv[3]);
    floor = std::atof(argv[4]);
  } else {
    usage();
  }
  const std::size_t n = scene.balls.size();
  double rmin = scene.balls[0].r, rmax = rmin;
  for (const evd_ball& b : scene.balls) rmin = std::min(rmin, b.r), rmax = std::max(rmax, b.r);
  std::printf("rt: %s: %zu balls, radii [%.9g, %.9g], scene scale %.4g\n", scene.name.c_str(), n, rmin,
              rmax, scene.scale);
  Checker ck(test);

  // ---- evd
  const EvdResult ev = run_evd(scene);
  if (!ck.check(ev.status == EVD_OK, "evd_build returns EVD_OK",
                ev.status == EVD_OK ? "" : fmt("status %d: %s", int(ev.status), ev.error.c_str()))) {
    std::printf("input saved to %s\n", save_scene(scene, test).c_str());
    return ck.finish("evd_build failed");
  }
  print_evd_counts(ev);

  // ---- CGAL regular triangulation, weights r^2
  std::vector<std::pair<RT::Weighted_point, std::uint32_t>> wpts;
  wpts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const evd_ball& b = scene.balls[i];
    wpts.emplace_back(RT::Weighted_point(K::Point_3(b.x, b.y, b.z), b.r * b.r), std::uint32_t(i));
  }
  Timer trt;
  RT rt(wpts.begin(), wpts.end());
  const double rt_seconds = trt.seconds();
  std::printf("CGAL: Regular_triangulation_3 (weights r^2): %zu vertices (%zu hidden), %zu finite cells, "
              "%zu finite edges\n",
              rt.number_of_vertices(), n - rt.number_of_vertices(), rt.number_of_finite_cells(),
              rt.number_of_finite_edges());
  print_times("Regular_triangulation_3", ev.seconds, rt_seconds);
  double dt_seconds = 0;
  {  // for the record: the Delaunay triangulation of the centres of the same input
    std::vector<K::Point_3> pts;
    pts.reserve(n);
    for (const evd_ball& b : scene.balls) pts.emplace_back(b.x, b.y, b.z);
    Timer tdt;
    CGAL::Delaunay_triangulation_3<K> dt(pts.begin(), pts.end());
    dt_seconds = tdt.seconds();
    print_times("Delaunay_triangulation_3 (centres)", ev.seconds, dt_seconds);
  }
  std::printf("hidden: evd %zu (inside another ball), CGAL %zu (empty power cell)\n", ev.counts.hidden,
              n - rt.number_of_vertices());

  // ---- neighbour pairs
  PairSet A, B;
  for (const evd_face& f : ev.faces) A.insert(pair_key(f.balls[0], f.balls[1]));
  for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e)
    B.insert(pair_key(e->first->vertex(e->second)->info(), e->first->vertex(e->third)->info()));
  std::size_t inter = 0;
  std::vector<std::uint64_t> only_a, only_b;
  for (std::uint64_t k : A) {
    if (B.count(k))
      ++inter;
    else
      only_a.push_back(k);
  }
  for (std::uint64_t k : B)
    if (!A.count(k)) only_b.push_back(k);
  std::sort(only_a.begin(), only_a.end());
  std::sort(only_b.begin(), only_b.end());
  const std::size_t uni = A.size() + B.size() - inter;
  const double jaccard = uni ? double(inter) / double(uni) : 1.0;
  std::printf("neighbour pairs: evd faces %zu, RT edges %zu, common %zu, evd only %zu, RT only %zu, "
              "Jaccard %.4f\n",
              A.size(), B.size(), inter, only_a.size(), only_b.size(), jaccard);
  if (mode == "equal") {
    ck.check(only_a.empty() && only_b.empty(), "neighbour pairs (evd faces == RT edges) match exactly",
             fmt("%zu evd only, %zu RT only", only_a.size(), only_b.size()) +
                 (only_a.empty() ? "" : "; evd only: " + list_some(only_a.begin(), only_a.end(), pair_str)) +
                 (only_b.empty() ? "" : "; RT only: " + list_some(only_b.begin(), only_b.end(), pair_str)));
    // For information: vertex quadruples against RT cells.
    QuadSet cells;
    for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c)
      cells.insert(sorted(Quad{c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(),
                               c->vertex(3)->info()}));
    std::size_t common_v = 0;
    for (const evd_vertex& v : ev.vertices)
      common_v += cells.count(Quad{v.balls[0], v.balls[1], v.balls[2], v.balls[3]});
    std::printf("vertices (information): evd %zu, RT finite cells %zu, common quadruples %zu\n",
                ev.vertices.size(), cells.size(), common_v);
  } else {
    ck.check(jaccard >= floor, "Jaccard index of neighbour pairs >= floor",
             fmt("%.4f vs floor %.4f", jaccard, floor));
  }

  // ---- exact certification of every vertex
  const double tol = 1e-9 * scene.scale;
  Timer tcert;
  double max_tangency = 0;  // certified upper bound of | |v - c_i| - r_i - t |
  std::size_t tangency_fail = 0, bad_index = 0;
  std::size_t violations = 0, deep_violations = 0, exact_checks = 0;
  double max_depth = 0;  // certified upper bound of the deepest violation
  std::string worst_violation;
  Grid grid(scene.balls);
  for (std::size_t vi = 0; vi < ev.vertices.size(); ++vi) {
    const evd_vertex& v = ev.vertices[vi];
    bool idx_ok = true;
    for (int k = 0; k < 4; ++k) idx_ok = idx_ok && v.balls[k] < n;
    if (!idx_ok) {
      ++bad_index;
      continue;
    }
    const XFT vx(v.center[0]), vy(v.center[1]), vz(v.center[2]), t(v.radius);
    for (int k = 0; k < 4; ++k) {
      const evd_ball& b = scene.balls[v.balls[k]];
      const XFT dx = vx - XFT(b.x), dy = vy - XFT(b.y), dz = vz - XFT(b.z);
      const XFT res = CGAL::sqrt(dx * dx + dy * dy + dz * dz) - XFT(b.r) - t;
      const double bound = interval_abs_max(CGAL::to_interval(res));
      max_tangency = std::max(max_tangency, bound);
      if (bound > tol) ++tangency_fail;
    }
    // Emptiness: candidates j with |v - c_j| < t + r_j + tol <= t + r_max + tol.
    const double R = v.radius + rmax + 2 * tol;
    if (!(R > 0)) continue;
    const double p[3] = {v.center[0], v.center[1], v.center[2]};
    const double vmag = std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]);
    const double filter = 1e-12 * (scene.scale + vmag + std::abs(v.radius) + rmax);
    grid.query(p, R, [&](std::uint32_t j) {
      if (j == v.balls[0] || j == v.balls[1] || j == v.balls[2] || j == v.balls[3]) return;
      const evd_ball& b = scene.balls[j];
      const double ddx = p[0] - b.x, ddy = p[1] - b.y, ddz = p[2] - b.z;
      const double gap = std::sqrt(ddx * ddx + ddy * ddy + ddz * ddz) - b.r - v.radius;
      if (gap > filter) return;  // certainly not closer than t (double error far below filter)
      ++exact_checks;
      const XFT dx = vx - XFT(b.x), dy = vy - XFT(b.y), dz = vz - XFT(b.z);
      const XFT depth = t - (CGAL::sqrt(dx * dx + dy * dy + dz * dz) - XFT(b.r));
      if (CGAL::sign(depth) != CGAL::POSITIVE) return;
      ++violations;
      const double d = interval_abs_max(CGAL::to_interval(depth));
      if (d > tol) ++deep_violations;
      if (d > max_depth) {
        max_depth = d;
        worst_violation = fmt("ball %u inside vertex %zu %s by %.3e", j, vi,
                              quad_str(Quad{v.balls[0], v.balls[1], v.balls[2], v.balls[3]}).c_str(), d);
      }
    });
  }
  const double cert_seconds = tcert.seconds();
  std::printf("certification (exact, CORE::Expr, %.2f s): %zu vertices; max tangency residual %.3e = "
              "%.3e x scale; emptiness: %zu candidates decided exactly, %zu balls strictly closer than t "
              "(max depth %.3e = %.3e x scale%s%s)\n",
              cert_seconds, ev.vertices.size(), max_tangency, max_tangency / scene.scale, exact_checks,
              violations, max_depth, max_depth / scene.scale, worst_violation.empty() ? "" : "; worst: ",
              worst_violation.c_str());
  ck.check(bad_index == 0, "evd vertex ball indices are in range", fmt("%zu bad", bad_index));
  ck.check(tangency_fail == 0, "every vertex is tangent to its four balls within 1e-9 x scale",
           fmt("%zu residuals above, max %.3e x scale", tangency_fail, max_tangency / scene.scale));
  ck.check(deep_violations == 0, "no ball is closer to a vertex than its radius t by more than 1e-9 x scale",
           fmt("%zu deeper, %zu strictly closer in all", deep_violations, violations));

  if (ck.failures()) std::printf("input saved to %s\n", save_scene(scene, test).c_str());
  return ck.finish(fmt("pairs evd %zu / RT %zu, Jaccard %.4f%s, max tangency %.2e x scale, "
                       "violations %zu (max depth %.2e x scale), evd %.3fs vs CGAL RT %.3fs (x%.1f), DT %.3fs (x%.1f)",
                       A.size(), B.size(), jaccard, floor >= 0 ? fmt(" (floor %.3f)", floor).c_str() : "",
                       max_tangency / scene.scale, violations, max_depth / scene.scale, ev.seconds,
                       rt_seconds, rt_seconds > 0 ? ev.seconds / rt_seconds : 0.0, dt_seconds,
                       dt_seconds > 0 ? ev.seconds / dt_seconds : 0.0));
}
