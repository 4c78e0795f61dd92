// The atoms with the most Voronoi neighbours (the balls whose regions share a face with theirs),
// with the volume and area of their regions, from C++17 through evd's C API.
//
//   neighbours FILE.xyzr
//
// FILE holds one ball `x y z r` per line ('#' lines and blank lines are skipped). Output, on
// standard output:
//   one line per atom, most neighbours first (ties: lower index first), at most TOP lines:
//     `ball neighbours volume area bounded|clipped`   (0-based ball index in file order;
//     volume and area of its region, measured inside the bound when `clipped`)
//   then one summary line:
//     `# balls N faces F neighbours S`   (S = the sum of every ball's neighbour count)
#include <evd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr std::size_t TOP = 10;
// Mesh edge length of the region measures, in Å. Coarser than the 0.425 `evd mesh` picks on
// 1crn: surface atoms have regions of 10^4 Å^3 and more, whose meshes would take a minute;
// at 1.0 the bounded volumes of buried atoms differ from the 0.4 ones by under 0.2 %. Use
// `evd stats --measure --max-edge-length 1` to compare.
constexpr double MAX_EDGE_LENGTH = 1.0;

// A failed evd call: the status and the library's own description of what went wrong.
class EvdError : public std::runtime_error {
 public:
  EvdError(const std::string &call, evd_status s)
      : std::runtime_error(call + ": " + evd_status_message(s) + " (" + evd_last_error() + ")"),
        status(s) {}
  const evd_status status;
};

// Every evd call goes through this, so that no status can be ignored.
void check(evd_status s, const char *call) {
  if (s != EVD_OK) throw EvdError(call, s);
}

struct DiagramFree {
  void operator()(evd_diagram *d) const noexcept { evd_diagram_free(d); }
};
// The diagram is released however main is left, exceptions included.
using Diagram = std::unique_ptr<evd_diagram, DiagramFree>;

std::vector<evd_ball> read_xyzr(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<evd_ball> balls;
  std::string line;
  for (std::size_t lineno = 1; std::getline(in, line); ++lineno) {
    const auto start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    std::istringstream fields(line);
    evd_ball b{};
    if (!(fields >> b.x >> b.y >> b.z >> b.r))
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected `x y z r`");
    balls.push_back(b);
  }
  return balls;
}

Diagram build(const std::vector<evd_ball> &balls) {
  evd_diagram *raw = nullptr;
  check(evd_build(balls.data(), balls.size(), nullptr, &raw), "evd_build");
  return Diagram(raw);
}

// The bound that unbounded regions are measured inside: the sphere around the centre of the
// centres' bounding box reaching half its diagonal plus two largest radii, as `evd mesh` uses.
struct Bound {
  double center[3];
  double radius;
};

Bound bound_of(const std::vector<evd_ball> &balls) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double max_r = 0.0;
  for (const evd_ball &b : balls) {
    const double c[3] = {b.x, b.y, b.z};
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
    max_r = std::max(max_r, b.r);
  }
  Bound out{{0.0, 0.0, 0.0}, 1.0};
  if (balls.empty()) return out;
  double diag2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    out.center[k] = 0.5 * (lo[k] + hi[k]);
    diag2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
  }
  out.radius = std::max(0.5 * std::sqrt(diag2) + 2.0 * max_r, 1.0);
  return out;
}

// Per ball, its number of faces (neighbours): the length of its range in the ball-face list.
std::vector<std::uint32_t> face_counts(const evd_diagram *d) {
  const std::uint32_t *start = nullptr;
  std::size_t len = 0;
  check(evd_diagram_ball_face_offsets(d, &start, &len), "evd_diagram_ball_face_offsets");
  std::vector<std::uint32_t> counts(len - 1);
  for (std::size_t b = 0; b + 1 < len; ++b) counts[b] = start[b + 1] - start[b];
  return counts;
}

// Ball indices, most faces first, then by index, so the order is reproducible.
std::vector<std::uint32_t> by_neighbours(const std::vector<std::uint32_t> &faces) {
  std::vector<std::uint32_t> order(faces.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&faces](std::uint32_t a, std::uint32_t b) { return faces[a] > faces[b]; });
  return order;
}

void print_atom(const evd_diagram *d, std::uint32_t ball, std::uint32_t faces, const Bound &bound) {
  evd_region_measure m{};
  check(evd_diagram_region_measure(d, ball, MAX_EDGE_LENGTH, bound.center, bound.radius, &m),
        "evd_diagram_region_measure");
  std::printf("%u %u %.4f %.4f %s\n", ball, faces, m.volume, m.area,
              (m.flags & EVD_CLIPPED) ? "clipped" : "bounded");
}

void report(const evd_diagram *d, const Bound &bound) {
  evd_counts counts{};
  check(evd_diagram_counts(d, &counts), "evd_diagram_counts");
  const std::vector<std::uint32_t> faces = face_counts(d);
  const std::size_t n = faces.size();
  const std::vector<std::uint32_t> order = by_neighbours(faces);
  for (std::size_t k = 0; k < std::min(TOP, n); ++k) print_atom(d, order[k], faces[order[k]], bound);
  unsigned long long sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += faces[i];
  std::printf("# balls %zu faces %zu neighbours %llu\n", n, counts.faces, sum);
}

}  // namespace

int main(int argc, char **argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.xyzr\n", argv[0]);
    return 2;
  }
  try {
    const std::vector<evd_ball> balls = read_xyzr(argv[1]);
    const Diagram d = build(balls);
    report(d.get(), bound_of(balls));
  } catch (const std::exception &e) {
    std::fprintf(stderr, "neighbours: %s\n", e.what());
    return 1;
  }
  return 0;
}
