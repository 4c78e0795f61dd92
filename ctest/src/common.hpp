// Shared helpers of the CGAL comparison programs (dt_compare.cpp, rt_compare.cpp): input
// (xyzr files, seeded random sets), running evd through its C API, timing, pair/tuple keys and
// result bookkeeping. Header-only on purpose: each program is a single translation unit.
#pragma once

#include <evd.h>  // deliberately without an extern "C" wrapper: the header must provide it

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

namespace evdtest {

struct Scene {
  std::string name;            // e.g. "random n=1000 seed=2" or the file name
  std::vector<evd_ball> balls; // input order = index
  double scale = 1.0;          // bounding-box diagonal of the balls (centres +- radii)
};

inline double bbox_scale(const std::vector<evd_ball>& b) {
  if (b.empty()) return 1.0;
  double lo[3] = {b[0].x - b[0].r, b[0].y - b[0].r, b[0].z - b[0].r};
  double hi[3] = {b[0].x + b[0].r, b[0].y + b[0].r, b[0].z + b[0].r};
  for (const evd_ball& q : b) {
    const double c[3] = {q.x, q.y, q.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], c[k] - q.r);
      hi[k] = std::max(hi[k], c[k] + q.r);
    }
  }
  const double d = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                             (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return d > 0 ? d : 1.0;
}

// Reads "x y z r" lines (further columns ignored, '#' starts a comment). Exits on error.
inline Scene read_xyzr(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cannot open %s\n", path.c_str());
    std::exit(2);
  }
  Scene s;
  s.name = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  std::string line;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    evd_ball b;
    if (ls >> b.x >> b.y >> b.z >> b.r) s.balls.push_back(b);
  }
  if (s.balls.empty()) {
    std::fprintf(stderr, "%s: no balls\n", path.c_str());
    std::exit(2);
  }
  s.scale = bbox_scale(s.balls);
  return s;
}

// n balls with centres uniform in a cube holding one ball per `volume_per_ball` (A^3) and radii
// uniform in [rmin, rmax]. Deterministic for a given seed (std::mt19937_64, libstdc++).
inline Scene random_scene(std::size_t n, std::uint64_t seed, double rmin, double rmax,
                          double volume_per_ball = 18.0) {
  Scene s;
  char buf[128];
  std::snprintf(buf, sizeof buf, "random n=%zu seed=%llu r=[%g,%g]", n, (unsigned long long)seed,
                rmin, rmax);
  s.name = buf;
  const double side = std::cbrt(volume_per_ball * double(n));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, side);
  std::uniform_real_distribution<double> rad(rmin, rmax);
  s.balls.resize(n);
  for (evd_ball& b : s.balls) {
    b.x = coord(rng);
    b.y = coord(rng);
    b.z = coord(rng);
    b.r = rmin == rmax ? rmin : rad(rng);
  }
  s.scale = bbox_scale(s.balls);
  return s;
}

// Writes the scene with round-trip precision, so that a failure can be reproduced exactly.
inline std::string save_scene(const Scene& s, const std::string& tag) {
  std::string path = "failed_" + tag + ".xyzr";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return "(could not write " + path + ")";
  std::fprintf(f, "# %s\n", s.name.c_str());
  for (const evd_ball& b : s.balls) std::fprintf(f, "%.17g %.17g %.17g %.17g\n", b.x, b.y, b.z, b.r);
  std::fclose(f);
  return path;
}

class Timer {
 public:
  Timer() : t0_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_;
};

// A copy of everything evd_build returned (the diagram is freed right away).
struct EvdResult {
  evd_status status = EVD_ERR_INTERNAL;
  std::string error;
  double seconds = 0;
  evd_counts counts{};
  std::vector<evd_vertex> vertices;
  std::vector<uint8_t> vertex_spheres;  // per vertex, which tangent sphere (0 or 1)
  std::vector<evd_edge> edges;
  std::vector<uint32_t> edge_kinds;  // per edge, its EVD_EDGE_* kind
  std::vector<evd_face> faces;
  std::vector<uint32_t> face_edges;
  std::vector<evd_ball_info> balls;
  std::vector<uint32_t> ball_faces;
};

template <class T>
static void copy_array(const T* data, size_t len, std::vector<T>& out) {
  out.assign(data, data + len);
}

inline EvdResult run_evd(const Scene& s) {
  EvdResult r;
  evd_diagram* d = nullptr;
  Timer t;
  r.status = evd_build(s.balls.data(), s.balls.size(), nullptr, &d);
  r.seconds = t.seconds();
  if (r.status != EVD_OK) {
    r.error = evd_last_error();
    return r;
  }
  const evd_vertex* v;
  const uint8_t* spheres;
  const evd_edge* e;
  const evd_face* f;
  const uint32_t* u;
  const evd_ball_info* b;
  size_t len;
  bool ok = evd_diagram_counts(d, &r.counts) == EVD_OK;
  ok = ok && evd_diagram_vertices(d, &v, &len) == EVD_OK;
  if (ok) copy_array(v, len, r.vertices);
  ok = ok && evd_diagram_vertex_spheres(d, &spheres, &len) == EVD_OK;
  if (ok) copy_array(spheres, len, r.vertex_spheres);
  ok = ok && evd_diagram_edges(d, &e, &len) == EVD_OK;
  if (ok) copy_array(e, len, r.edges);
  r.edge_kinds.assign(r.edges.size(), EVD_EDGE_CLOSED + 1);
  for (std::size_t k = 0; ok && k < r.edges.size(); ++k)
    ok = evd_diagram_edge_kind(d, std::uint32_t(k), &r.edge_kinds[k]) == EVD_OK;
  ok = ok && evd_diagram_faces(d, &f, &len) == EVD_OK;
  if (ok) copy_array(f, len, r.faces);
  ok = ok && evd_diagram_face_edges(d, &u, &len) == EVD_OK;
  if (ok) copy_array(u, len, r.face_edges);
  ok = ok && evd_diagram_balls(d, &b, &len) == EVD_OK;
  if (ok) copy_array(b, len, r.balls);
  ok = ok && evd_diagram_ball_faces(d, &u, &len) == EVD_OK;
  if (ok) copy_array(u, len, r.ball_faces);
  evd_diagram_free(d);
  if (!ok) {
    r.status = EVD_ERR_INTERNAL;
    r.error = "an evd_diagram_* accessor failed";
  }
  return r;
}

// ---- keys for sets of index tuples ------------------------------------------------------------
inline std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

using Quad = std::array<std::uint32_t, 4>;
using Tri = std::array<std::uint32_t, 3>;

template <std::size_t N>
struct ArrayHash {
  std::size_t operator()(const std::array<std::uint32_t, N>& a) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t x : a) h = (h ^ x) * 1099511628211ull;
    return std::size_t(h ^ (h >> 29));
  }
};
using QuadSet = std::unordered_set<Quad, ArrayHash<4>>;
using TriSet = std::unordered_set<Tri, ArrayHash<3>>;
using PairSet = std::unordered_set<std::uint64_t>;

template <std::size_t N>
std::array<std::uint32_t, N> sorted(std::array<std::uint32_t, N> a) {
  std::sort(a.begin(), a.end());
  return a;
}

inline std::string quad_str(const Quad& q) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "(%u %u %u %u)", q[0], q[1], q[2], q[3]);
  return buf;
}
inline std::string tri_str(const Tri& q) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%u %u %u)", q[0], q[1], q[2]);
  return buf;
}
inline std::string pair_str(std::uint64_t k) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%u %u)", unsigned(k >> 32), unsigned(k & 0xffffffffu));
  return buf;
}

// ---- result bookkeeping -----------------------------------------------------------------------
class Checker {
 public:
  explicit Checker(std::string test) : test_(std::move(test)) {}
  // Records one named check; prints "  [ok]" or "  [FAIL]" with the detail.
  bool check(bool ok, const char* what, const std::string& detail = "") {
    std::printf("  [%s] %s%s%s\n", ok ? "ok" : "FAIL", what, detail.empty() ? "" : ": ",
                detail.c_str());
    if (!ok) ++failures_;
    ++checks_;
    return ok;
  }
  int failures() const { return failures_; }
  // Final line, also collected by scripts/cgal-tests.sh from the CTest log.
  int finish(const std::string& summary) const {
    std::printf("RESULT %s: %s: %s (%d checks, %d failed)\n", test_.c_str(),
                failures_ ? "FAIL" : "ok", summary.c_str(), checks_, failures_);
    std::fflush(stdout);
    return failures_ ? 1 : 0;
  }

 private:
  std::string test_;
  int failures_ = 0;
  int checks_ = 0;
};

// Lists up to `max` items of a container of strings-making lambda results.
template <class It, class F>
std::string list_some(It first, It last, F str, std::size_t max = 8) {
  std::string out;
  std::size_t k = 0;
  for (; first != last && k < max; ++first, ++k) out += (k ? " " : "") + str(*first);
  if (first != last) out += " ...";
  return out;
}

inline std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
inline std::string fmt(const char* f, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(buf, sizeof buf, f, ap);
  va_end(ap);
  return buf;
}

inline void print_evd_counts(const EvdResult& r) {
  std::printf("evd: %zu balls, %zu hidden, %zu vertices, %zu edges, %zu faces, %zu components\n",
              r.counts.balls, r.counts.hidden, r.counts.vertices, r.counts.edges, r.counts.faces,
              r.counts.components);
}

inline void print_times(const char* cgal_what, double evd_s, double cgal_s) {
  std::printf("time: evd_build %.4f s, CGAL %s %.4f s, ratio evd/CGAL %.1f\n", evd_s, cgal_what,
              cgal_s, cgal_s > 0 ? evd_s / cgal_s : 0.0);
}

}  // namespace evdtest
