/* api_*: the C API's statuses on bad input, the n = 0 case, the accessors' contracts and the
 * consistency of a real diagram's arrays. Built three times by ctest/CMakeLists.txt: against the
 * shared library (api_status, and under valgrind: api_valgrind) and against the static library
 * with AddressSanitizer + UndefinedBehaviorSanitizer (api_asan). Exit status 0 = all passed.
 * check_geometry() covers the geometry calls: edge conic, Bezier, arcs and polyline (with
 * evd_beziers_free / evd_points_free), face meshes (build, accessors, measure, free), face area
 * and region measure, on a real diagram and with bad arguments. check_progress() covers the
 * progress callback of evd_options: its reports, its user_data, and cancelling a build. */
#include <evd.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef EVD_EXPECTED_VERSION
#error "EVD_EXPECTED_VERSION must be defined (the crate version, from CMake)"
#endif

static int checks, failures;

#define CHECK(cond, ...)                                               \
  do {                                                                 \
    ++checks;                                                          \
    if (!(cond)) {                                                     \
      ++failures;                                                      \
      printf("  [FAIL] %s:%d: %s -- ", __FILE__, __LINE__, #cond);     \
      printf(__VA_ARGS__);                                             \
      printf("\n");                                                    \
    }                                                                  \
  } while (0)

/* A pointer value that evd must overwrite with NULL on failure. */
static int sentinel_storage;
#define SENTINEL ((evd_diagram *)(void *)&sentinel_storage)

static const char *status_name(evd_status s) {
  switch (s) {
    case EVD_OK: return "EVD_OK";
    case EVD_ERR_NULL_POINTER: return "EVD_ERR_NULL_POINTER";
    case EVD_ERR_NON_FINITE: return "EVD_ERR_NON_FINITE";
    case EVD_ERR_NEGATIVE_RADIUS: return "EVD_ERR_NEGATIVE_RADIUS";
    case EVD_ERR_TOO_LARGE: return "EVD_ERR_TOO_LARGE";
    case EVD_ERR_DEGENERATE: return "EVD_ERR_DEGENERATE";
    case EVD_ERR_INTERNAL: return "EVD_ERR_INTERNAL";
    case EVD_ERR_INVALID_OPTIONS: return "EVD_ERR_INVALID_OPTIONS";
    case EVD_ERR_INVALID_ARGUMENT: return "EVD_ERR_INVALID_ARGUMENT";
    case EVD_ERR_CANCELLED: return "EVD_ERR_CANCELLED";
  }
  return "(unknown)";
}

/* evd_build must fail with `want`, leave *out == NULL and describe the failure. */
static void expect_build_failure(const char *what, const evd_ball *balls, size_t n,
                                 const evd_options *opts, evd_status want) {
  evd_diagram *d = SENTINEL;
  evd_status s = evd_build(balls, n, opts, &d);
  const char *msg = evd_last_error();
  CHECK(s == want, "%s: got %s, want %s", what, status_name(s), status_name(want));
  CHECK(d == NULL, "%s: *out must be NULL after a failure", what);
  CHECK(msg != NULL && msg[0] != '\0', "%s: evd_last_error() must describe the failure", what);
  printf("  %-44s -> %-24s \"%s\"\n", what, status_name(s), msg ? msg : "(null)");
  if (s == EVD_OK && d != NULL && d != SENTINEL) evd_diagram_free(d);
}

/* Checks every array of d against the counts and the documented invariants. */
static void check_diagram(const char *what, const evd_diagram *d, size_t nballs) {
  const evd_vertex *v = NULL;
  const evd_edge *e = NULL;
  const evd_face *f = NULL;
  const uint32_t *fe = NULL, *bf = NULL, *fe_at = NULL, *bf_at = NULL;
  const uint8_t *spheres = NULL;
  const evd_ball_info *bi = NULL;
  size_t nv = 0, ns = 0, ne = 0, nf = 0, nfe = 0, nfe_at = 0, nb = 0, nbf = 0, nbf_at = 0, i, k;
  evd_counts c;
  memset(&c, 0xff, sizeof c);
  CHECK(evd_diagram_counts(d, &c) == EVD_OK, "%s: counts", what);
  CHECK(evd_diagram_vertices(d, &v, &nv) == EVD_OK, "%s: vertices", what);
  CHECK(evd_diagram_vertex_spheres(d, &spheres, &ns) == EVD_OK && ns == nv, "%s: vertex spheres", what);
  CHECK(evd_diagram_edges(d, &e, &ne) == EVD_OK, "%s: edges", what);
  CHECK(evd_diagram_faces(d, &f, &nf) == EVD_OK, "%s: faces", what);
  CHECK(evd_diagram_face_edges(d, &fe, &nfe) == EVD_OK, "%s: face edges", what);
  CHECK(evd_diagram_balls(d, &bi, &nb) == EVD_OK, "%s: balls", what);
  CHECK(evd_diagram_ball_faces(d, &bf, &nbf) == EVD_OK, "%s: ball faces", what);
  CHECK(evd_diagram_face_edge_offsets(d, &fe_at, &nfe_at) == EVD_OK && nfe_at == nf + 1 && fe_at[0] == 0 &&
            fe_at[nf] == nfe,
        "%s: face edge offsets", what);
  CHECK(evd_diagram_ball_face_offsets(d, &bf_at, &nbf_at) == EVD_OK && nbf_at == nb + 1 && bf_at[0] == 0 &&
            bf_at[nb] == nbf,
        "%s: ball face offsets", what);
  if (nfe_at != nf + 1 || nbf_at != nb + 1) return;
  printf("  %s: %zu balls, %zu hidden, %zu vertices, %zu edges, %zu faces, %zu components; "
         "%zu face-edge and %zu ball-face entries\n",
         what, c.balls, c.hidden, c.vertices, c.edges, c.faces, c.components, nfe, nbf);
  CHECK(c.balls == nballs && nb == nballs, "%s: %zu balls counted, %zu infos, want %zu", what,
        c.balls, nb, nballs);
  CHECK(c.vertices == nv && c.edges == ne && c.faces == nf, "%s: counts vs array lengths", what);
  CHECK((nv == 0 || v) && (ne == 0 || e) && (nf == 0 || f) && (nfe == 0 || fe) &&
            (nb == 0 || bi) && (nbf == 0 || bf),
        "%s: a non-empty array has a NULL pointer", what);
  for (i = 0; i < nv; ++i) {
    int ok = spheres[i] <= 1;
    for (k = 0; k < 4; ++k) ok = ok && v[i].balls[k] < nballs && (k == 0 || v[i].balls[k - 1] < v[i].balls[k]);
    ok = ok && isfinite(v[i].center[0]) && isfinite(v[i].center[1]) && isfinite(v[i].center[2]) &&
         isfinite(v[i].radius);
    CHECK(ok, "%s: vertex %zu malformed", what, i);
    if (!ok) break;
  }
  for (i = 0; i < ne; ++i) {
    uint32_t kind = 99;
    int ok = evd_diagram_edge_kind(d, (uint32_t)i, &kind) == EVD_OK && kind <= EVD_EDGE_CLOSED;
    for (k = 0; k < 3; ++k) ok = ok && e[i].gates[k] < nballs && (k == 0 || e[i].gates[k - 1] < e[i].gates[k]);
    switch (kind) {
      case EVD_EDGE_SEGMENT: ok = ok && e[i].start < nv && e[i].end < nv; break;
      case EVD_EDGE_RAY: ok = ok && e[i].start < nv && e[i].end == EVD_NONE; break;
      default: ok = ok && e[i].start == EVD_NONE && e[i].end == EVD_NONE; break;
    }
    CHECK(ok, "%s: edge %zu malformed (kind %u start %u end %u)", what, i, kind, e[i].start, e[i].end);
    if (!ok) break;
  }
  for (i = 0; i < nf; ++i) {
    int ok = f[i].balls[0] < f[i].balls[1] && f[i].balls[1] < nballs && fe_at[i] <= fe_at[i + 1];
    for (k = fe_at[i]; ok && k < fe_at[i + 1]; ++k) ok = fe[k] < ne;
    CHECK(ok, "%s: face %zu malformed", what, i);
    if (!ok) break;
  }
  {
    size_t hidden = 0;
    for (i = 0; i < nb; ++i) {
      int is_hidden = (bi[i].flags & EVD_BALL_HIDDEN) != 0;
      int merged = (bi[i].flags & EVD_BALL_MERGED) != 0;
      int ok = bf_at[i] <= bf_at[i + 1] && (bi[i].flags & ~(EVD_BALL_HIDDEN | EVD_BALL_BOUNDED | EVD_BALL_MERGED)) == 0;
      ok = ok && (!merged || is_hidden);
      ok = ok && (is_hidden ? bi[i].hidden_by < nballs && bf_at[i] == bf_at[i + 1]
                            : bi[i].hidden_by == EVD_NONE);
      for (k = bf_at[i]; ok && k < bf_at[i + 1]; ++k) {
        uint32_t fi = bf[k];
        ok = fi < nf && (f[fi].balls[0] == i || f[fi].balls[1] == i);
      }
      hidden += (size_t)is_hidden;
      CHECK(ok, "%s: ball info %zu malformed", what, i);
      if (!ok) break;
    }
    CHECK(hidden == c.hidden, "%s: %zu hidden flags vs count %zu", what, hidden, c.hidden);
  }
}

static double lcg01(uint64_t *state) {
  *state = *state * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(*state >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- geometry -------------------------------------------------------------------------------- */

/* A ball caged by six neighbours on the axes (its region is bounded), two more balls to break
 * symmetry, and a ball hidden inside ball 0 (index 9). */
static const evd_ball CAGE[10] = {
    {0.0, 0.0, 0.0, 1.0},    {3.1, 0.2, -0.1, 1.1},  {-2.9, 0.3, 0.2, 0.9},  {0.1, 3.2, -0.3, 1.2},
    {-0.2, -3.0, 0.1, 1.0},  {0.3, -0.1, 3.05, 0.95}, {-0.1, 0.2, -3.1, 1.05}, {2.2, 2.4, 2.1, 0.8},
    {-2.3, -2.1, 2.5, 1.15}, {0.1, 0.0, 0.0, 0.3},
};
#define N_CAGE 10

static double dist3(const double *a, const double *b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

static double tri_area(const double *a, const double *b, const double *c) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return 0.5 * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

static int close_rel(double a, double b, double tol) {
  return fabs(a - b) <= tol * fmax(fabs(a), fabs(b));
}

/* `call` must return `want`. */
#define EXPECT(call, want)                                                                 \
  do {                                                                                     \
    evd_status s_ = (call);                                                                \
    CHECK(s_ == (want), "%s: got %s, want %s", #call, status_name(s_), status_name(want)); \
  } while (0)

/* Bad arguments of the edge calls, on edge `seg` (a Segment) and `ray` (a Ray, or EVD_NONE). */
static void check_edge_errors(const evd_diagram *d, uint32_t ne, uint32_t seg, uint32_t ray) {
  const double c[3] = {0, 0, 0}, c_nan[3] = {0, NAN, 0}, c_inf[3] = {INFINITY, 0, 0};
  uint32_t kind = 77;
  evd_bezier bz[2];
  size_t count = 77, len = 77, points = 77;
  evd_bezier *arcs = (evd_bezier *)(void *)&sentinel_storage;
  double *xyz = (double *)(void *)&sentinel_storage;

  EXPECT(evd_diagram_edge_conic(NULL, seg, &kind), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_conic(d, seg, NULL), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_conic(d, ne, &kind), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_conic(d, EVD_NONE, &kind), EVD_ERR_INVALID_ARGUMENT);
  CHECK(kind == 77, "edge_conic wrote its output on failure");

  EXPECT(evd_diagram_edge_bezier(NULL, seg, bz, &count), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_bezier(d, seg, NULL, &count), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_bezier(d, seg, bz, NULL), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_bezier(d, ne, bz, &count), EVD_ERR_INVALID_ARGUMENT);
  if (ray != EVD_NONE) EXPECT(evd_diagram_edge_bezier(d, ray, bz, &count), EVD_ERR_INVALID_ARGUMENT);
  CHECK(count == 77, "edge_bezier wrote *count on failure");

  EXPECT(evd_diagram_edge_arcs(NULL, seg, c, 10.0, &arcs, &len), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_arcs(d, seg, NULL, 10.0, &arcs, &len), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_arcs(d, seg, c, 10.0, NULL, &len), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_arcs(d, seg, c, 10.0, &arcs, NULL), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_arcs(d, ne, c, 10.0, &arcs, &len), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_arcs(d, seg, c, -1.0, &arcs, &len), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_arcs(d, seg, c, NAN, &arcs, &len), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_arcs(d, seg, c, INFINITY, &arcs, &len), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_arcs(d, seg, c_nan, 10.0, &arcs, &len), EVD_ERR_NON_FINITE);
  EXPECT(evd_diagram_edge_arcs(d, seg, c_inf, 10.0, &arcs, &len), EVD_ERR_NON_FINITE);
  CHECK(arcs == (evd_bezier *)(void *)&sentinel_storage && len == 77, "edge_arcs wrote its outputs on failure");

  EXPECT(evd_diagram_edge_polyline(NULL, seg, 0.5, c, 10.0, &xyz, &points), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_polyline(d, seg, 0.5, NULL, 10.0, &xyz, &points), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_polyline(d, seg, 0.5, c, 10.0, NULL, &points), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_polyline(d, seg, 0.5, c, 10.0, &xyz, NULL), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_edge_polyline(d, ne, 0.5, c, 10.0, &xyz, &points), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_polyline(d, seg, 0.0, c, 10.0, &xyz, &points), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_polyline(d, seg, -0.5, c, 10.0, &xyz, &points), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_polyline(d, seg, NAN, c, 10.0, &xyz, &points), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_polyline(d, seg, INFINITY, c, 10.0, &xyz, &points), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_polyline(d, seg, 0.5, c, -2.0, &xyz, &points), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_edge_polyline(d, seg, 0.5, c_nan, 10.0, &xyz, &points), EVD_ERR_NON_FINITE);
  CHECK(xyz == (double *)(void *)&sentinel_storage && points == 77, "edge_polyline wrote its outputs on failure");

  evd_beziers_free(NULL, 0); /* allowed */
  evd_points_free(NULL, 0);  /* allowed */
}

/* Bad arguments of the mesh and measure calls (face `f`, a real face, and ball `b`). */
static void check_mesh_errors(const evd_diagram *d, uint32_t nf, uint32_t nb, uint32_t f) {
  const double c[3] = {0, 0, 0}, c_nan[3] = {NAN, 0, 0}, c_inf[3] = {0, 0, -INFINITY};
  const double bad_h[4] = {0.0, -1.0, NAN, INFINITY};
  const double bad_r[4] = {0.0, -1.0, NAN, INFINITY};
  evd_face_mesh *const msent = (evd_face_mesh *)(void *)&sentinel_storage;
  evd_face_mesh *mesh = msent;
  evd_measure m = {77.0, 77u};
  evd_region_measure rm = {77.0, 77.0, 77u};
  int k;

  EXPECT(evd_face_mesh_build(NULL, f, 0.5, c, 20.0, &mesh), EVD_ERR_NULL_POINTER);
  EXPECT(evd_face_mesh_build(d, f, 0.5, NULL, 20.0, &mesh), EVD_ERR_NULL_POINTER);
  EXPECT(evd_face_mesh_build(d, f, 0.5, c, 20.0, NULL), EVD_ERR_NULL_POINTER);
  EXPECT(evd_face_mesh_build(d, nf, 0.5, c, 20.0, &mesh), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_face_mesh_build(d, EVD_NONE, 0.5, c, 20.0, &mesh), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_face_mesh_build(d, f, 0.5, c_nan, 20.0, &mesh), EVD_ERR_NON_FINITE);
  EXPECT(evd_face_mesh_build(d, f, 0.5, c_inf, 20.0, &mesh), EVD_ERR_NON_FINITE);
  EXPECT(evd_diagram_face_area(NULL, f, 0.5, c, 20.0, &m), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_face_area(d, f, 0.5, NULL, 20.0, &m), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_face_area(d, f, 0.5, c, 20.0, NULL), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_face_area(d, nf, 0.5, c, 20.0, &m), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_face_area(d, f, 0.5, c_nan, 20.0, &m), EVD_ERR_NON_FINITE);
  EXPECT(evd_diagram_region_measure(NULL, 0, 0.5, c, 20.0, &rm), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_region_measure(d, 0, 0.5, NULL, 20.0, &rm), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_region_measure(d, 0, 0.5, c, 20.0, NULL), EVD_ERR_NULL_POINTER);
  EXPECT(evd_diagram_region_measure(d, nb, 0.5, c, 20.0, &rm), EVD_ERR_INVALID_ARGUMENT);
  EXPECT(evd_diagram_region_measure(d, 0, 0.5, c_inf, 20.0, &rm), EVD_ERR_NON_FINITE);
  for (k = 0; k < 4; ++k) {
    EXPECT(evd_face_mesh_build(d, f, bad_h[k], c, 20.0, &mesh), EVD_ERR_INVALID_ARGUMENT);
    EXPECT(evd_face_mesh_build(d, f, 0.5, c, bad_r[k], &mesh), EVD_ERR_INVALID_ARGUMENT);
    EXPECT(evd_diagram_face_area(d, f, bad_h[k], c, 20.0, &m), EVD_ERR_INVALID_ARGUMENT);
    EXPECT(evd_diagram_face_area(d, f, 0.5, c, bad_r[k], &m), EVD_ERR_INVALID_ARGUMENT);
    EXPECT(evd_diagram_region_measure(d, 0, bad_h[k], c, 20.0, &rm), EVD_ERR_INVALID_ARGUMENT);
    EXPECT(evd_diagram_region_measure(d, 0, 0.5, c, bad_r[k], &rm), EVD_ERR_INVALID_ARGUMENT);
  }
  CHECK(mesh == msent, "face_mesh_build wrote *out on failure");
  CHECK(m.value == 77.0 && m.flags == 77u, "face_area wrote *out on failure");
  CHECK(rm.area == 77.0 && rm.volume == 77.0 && rm.flags == 77u, "region_measure wrote *out on failure");

  /* accessors with NULL arguments, on a real mesh */
  mesh = NULL;
  EXPECT(evd_face_mesh_build(d, f, 1.0, c, 20.0, &mesh), EVD_OK);
  if (mesh) {
    const double *xyz = (const double *)c;
    const uint32_t *idx = (const uint32_t *)c;
    size_t n = 77;
    EXPECT(evd_face_mesh_vertices(NULL, &xyz, &n), EVD_ERR_NULL_POINTER);
    EXPECT(evd_face_mesh_vertices(mesh, NULL, &n), EVD_ERR_NULL_POINTER);
    EXPECT(evd_face_mesh_vertices(mesh, &xyz, NULL), EVD_ERR_NULL_POINTER);
    EXPECT(evd_face_mesh_triangles(NULL, &idx, &n), EVD_ERR_NULL_POINTER);
    EXPECT(evd_face_mesh_triangles(mesh, NULL, &n), EVD_ERR_NULL_POINTER);
    EXPECT(evd_face_mesh_triangles(mesh, &idx, NULL), EVD_ERR_NULL_POINTER);
    EXPECT(evd_face_mesh_measure(NULL, &m), EVD_ERR_NULL_POINTER);
    EXPECT(evd_face_mesh_measure(mesh, NULL), EVD_ERR_NULL_POINTER);
    CHECK(xyz == (const double *)c && idx == (const uint32_t *)c && n == 77 && m.value == 77.0,
          "mesh accessors wrote their outputs on failure");
    evd_face_mesh_free(mesh);
  }
  evd_face_mesh_free(NULL); /* allowed */
}

static void check_geometry(void) {
  evd_diagram *d = SENTINEL;
  const evd_vertex *v = NULL;
  const evd_edge *e = NULL;
  const evd_face *f = NULL;
  const evd_ball_info *bi = NULL;
  const uint32_t *bf = NULL, *bf_at = NULL;
  size_t nv = 0, ne = 0, nf = 0, nb = 0, nbf = 0, nbf_at = 0, i, k;
  double c[3] = {0, 0, 0}, bound = 0;
  /* polyline step; meshes use a coarser step, to keep api_valgrind fast (the bound is large) */
  const double h = 0.5, hm = 1.5;
  size_t kinds[5] = {0, 0, 0, 0, 0}, arcs_total = 0, points_total = 0, mesh_vertices = 0, mesh_triangles = 0;
  size_t clipped = 0;
  uint32_t seg = EVD_NONE, ray = EVD_NONE, face0 = EVD_NONE;
  double *face_area = NULL;
  evd_status s = evd_build(CAGE, N_CAGE, NULL, &d);

  printf("geometry:\n");
  CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "cage: got %s (%s)", status_name(s), evd_last_error());
  if (s != EVD_OK || d == NULL || d == SENTINEL) return;
  check_diagram("cage of 10 balls", d, N_CAGE);
  evd_diagram_vertices(d, &v, &nv);
  evd_diagram_edges(d, &e, &ne);
  evd_diagram_faces(d, &f, &nf);
  evd_diagram_balls(d, &bi, &nb);
  evd_diagram_ball_faces(d, &bf, &nbf);
  evd_diagram_ball_face_offsets(d, &bf_at, &nbf_at);
  CHECK((bi[0].flags & EVD_BALL_BOUNDED) && bf_at[1] - bf_at[0] >= 6, "cage: ball 0 bounded, >= 6 faces");
  CHECK((bi[9].flags & EVD_BALL_HIDDEN) && bi[9].hidden_by == 0, "cage: ball 9 hidden by ball 0");
  /* bound: around the origin, holding every ball and vertex with room to spare */
  for (i = 0; i < nb; ++i) {
    const double p[3] = {CAGE[i].x, CAGE[i].y, CAGE[i].z};
    bound = fmax(bound, dist3(p, c) + CAGE[i].r);
  }
  for (i = 0; i < nv; ++i) bound = fmax(bound, dist3(v[i].center, c));
  bound = 1.5 * bound + 1.0;

  /* edges */
  for (i = 0; i < ne; ++i) {
    uint32_t kind = 99, edge_kind = 99;
    evd_bezier bz[2];
    size_t count = 0, len = 0, np = 0;
    evd_bezier *arcs = NULL;
    double *xyz = NULL;
    const double tol = 1e-9 * bound;
    s = evd_diagram_edge_conic(d, (uint32_t)i, &kind);
    CHECK(s == EVD_OK && kind <= EVD_CONIC_HYPERBOLA, "edge %zu: conic %s kind %u", i, status_name(s), kind);
    if (kind <= EVD_CONIC_HYPERBOLA) kinds[kind]++;
    CHECK(evd_diagram_edge_kind(d, (uint32_t)i, &edge_kind) == EVD_OK, "edge %zu: kind", i);
    s = evd_diagram_edge_bezier(d, (uint32_t)i, bz, &count);
    if (edge_kind == EVD_EDGE_SEGMENT) {
      if (seg == EVD_NONE) seg = (uint32_t)i;
      CHECK(s == EVD_OK && (count == 1 || count == 2), "edge %zu: bezier %s, %zu curves", i, status_name(s), count);
      if (s == EVD_OK && (count == 1 || count == 2))
        CHECK(dist3(bz[0].p[0], v[e[i].start].center) <= tol &&
                  dist3(bz[count - 1].p[2], v[e[i].end].center) <= tol &&
                  (count == 1 || dist3(bz[0].p[2], bz[1].p[0]) <= tol),
              "edge %zu: bezier runs from the start vertex to the end vertex", i);
    } else {
      if (edge_kind == EVD_EDGE_RAY && ray == EVD_NONE) ray = (uint32_t)i;
      CHECK(s == EVD_ERR_INVALID_ARGUMENT, "edge %zu (kind %u): bezier %s", i, edge_kind, status_name(s));
    }
    s = evd_diagram_edge_arcs(d, (uint32_t)i, c, bound, &arcs, &len);
    CHECK(s == EVD_OK && (len == 0) == (arcs == NULL), "edge %zu: arcs %s, %zu arcs", i, status_name(s), len);
    if (s == EVD_OK) {
      int ok = edge_kind == EVD_EDGE_SEGMENT ? len >= 1 : 1;
      for (k = 0; k < len; ++k) ok = ok && arcs[k].w1 > 0 && isfinite(arcs[k].w1);
      for (k = 1; k < len; ++k) ok = ok && dist3(arcs[k - 1].p[2], arcs[k].p[0]) <= tol;
      if (edge_kind == EVD_EDGE_SEGMENT && len >= 1)
        ok = ok && dist3(arcs[0].p[0], v[e[i].start].center) <= tol &&
             dist3(arcs[len - 1].p[2], v[e[i].end].center) <= tol;
      CHECK(ok, "edge %zu: %zu arcs with positive weights, joined end to start", i, len);
      arcs_total += len;
      evd_beziers_free(arcs, len);
    }
    s = evd_diagram_edge_polyline(d, (uint32_t)i, h, c, bound, &xyz, &np);
    CHECK(s == EVD_OK && (np == 0) == (xyz == NULL), "edge %zu: polyline %s, %zu points", i, status_name(s), np);
    if (s == EVD_OK) {
      int ok = edge_kind == EVD_EDGE_SEGMENT ? np >= 2 : 1;
      for (k = 1; k < np; ++k) ok = ok && dist3(&xyz[3 * (k - 1)], &xyz[3 * k]) <= h * (1 + 1e-9);
      if (edge_kind == EVD_EDGE_SEGMENT && np >= 2)
        ok = ok && memcmp(&xyz[0], v[e[i].start].center, sizeof(double[3])) == 0 &&
             memcmp(&xyz[3 * (np - 1)], v[e[i].end].center, sizeof(double[3])) == 0;
      if (edge_kind == EVD_EDGE_CLOSED && np >= 2)
        ok = ok && memcmp(&xyz[0], &xyz[3 * (np - 1)], sizeof(double[3])) == 0;
      CHECK(ok, "edge %zu: polyline steps <= %g, segment ends at its vertices", i, h);
      points_total += np;
      evd_points_free(xyz, np);
    }
  }
  printf("  cage: %zu edges (conics: %zu line, %zu circle, %zu ellipse, %zu parabola, %zu hyperbola), "
         "%zu arcs, %zu polyline points, bound radius %.3g\n",
         ne, kinds[0], kinds[1], kinds[2], kinds[3], kinds[4], arcs_total, points_total, bound);
  CHECK(seg != EVD_NONE && ray != EVD_NONE, "cage has a Segment and a Ray edge (%u, %u)", seg, ray);

  /* faces */
  face_area = (double *)calloc(nf ? nf : 1, sizeof(double));
  for (i = 0; i < nf && face_area; ++i) {
    evd_face_mesh *mesh = NULL;
    const double *xyz = NULL;
    const uint32_t *idx = NULL;
    size_t mv = 0, mt = 0;
    double sum = 0;
    evd_measure m = {0, 0}, fa = {0, 0};
    const int bounded = (bi[f[i].balls[0]].flags & EVD_BALL_BOUNDED) || (bi[f[i].balls[1]].flags & EVD_BALL_BOUNDED);
    s = evd_face_mesh_build(d, (uint32_t)i, hm, c, bound, &mesh);
    CHECK(s == EVD_OK && mesh != NULL, "face %zu: mesh %s (%s)", i, status_name(s), evd_last_error());
    if (s != EVD_OK || mesh == NULL) continue;
    CHECK(evd_face_mesh_vertices(mesh, &xyz, &mv) == EVD_OK && evd_face_mesh_triangles(mesh, &idx, &mt) == EVD_OK &&
              evd_face_mesh_measure(mesh, &m) == EVD_OK,
          "face %zu: mesh accessors", i);
    CHECK(mv >= 3 && mt >= 1 && xyz != NULL && idx != NULL, "face %zu: %zu vertices, %zu triangles", i, mv, mt);
    {
      int ok = 1;
      for (k = 0; k < 3 * mv; ++k) ok = ok && isfinite(xyz[k]);
      for (k = 0; k < 3 * mt; ++k) ok = ok && idx[k] < mv;
      CHECK(ok, "face %zu: finite vertices, indices in range", i);
      if (ok)
        for (k = 0; k < mt; ++k) sum += tri_area(&xyz[3 * idx[3 * k]], &xyz[3 * idx[3 * k + 1]], &xyz[3 * idx[3 * k + 2]]);
    }
    CHECK(m.value > 0 && close_rel(m.value, sum, 1e-12), "face %zu: measure %.15g, sum of triangles %.15g", i,
          m.value, sum);
    CHECK((m.flags & ~EVD_CLIPPED) == 0 && (bounded ? m.flags == 0 : 1), "face %zu: flags %u (bounded region: %d)",
          i, m.flags, bounded);
    clipped += (m.flags & EVD_CLIPPED) != 0;
    s = evd_diagram_face_area(d, (uint32_t)i, hm, c, bound, &fa);
    CHECK(s == EVD_OK && fa.value == m.value && fa.flags == m.flags, "face %zu: face_area %s %.15g flags %u", i,
          status_name(s), fa.value, fa.flags);
    face_area[i] = m.value;
    mesh_vertices += mv;
    mesh_triangles += mt;
    if (face0 == EVD_NONE) face0 = (uint32_t)i;
    evd_face_mesh_free(mesh);
  }
  printf("  cage: %zu faces meshed (%zu clipped): %zu vertices, %zu triangles\n", nf, clipped, mesh_vertices,
         mesh_triangles);
  CHECK(clipped > 0 && clipped < nf, "cage: some faces clipped, some not (%zu of %zu)", clipped, nf);

  /* regions: area = sum of the face areas; bounded ball 0 unclipped, hidden ball 9 empty */
  for (i = 0; i < nb && face_area; ++i) {
    evd_region_measure rm = {-1, -1, 99};
    double sum = 0;
    s = evd_diagram_region_measure(d, (uint32_t)i, hm, c, bound, &rm);
    CHECK(s == EVD_OK, "region %zu: %s (%s)", i, status_name(s), evd_last_error());
    if (s != EVD_OK) continue;
    for (k = bf_at[i]; k < bf_at[i + 1]; ++k) sum += face_area[bf[k]];
    if (bi[i].flags & EVD_BALL_HIDDEN) {
      CHECK(rm.area == 0 && rm.volume == 0 && rm.flags == 0, "hidden ball %zu: region (%g, %g, %u)", i, rm.area,
            rm.volume, rm.flags);
      continue;
    }
    CHECK(close_rel(rm.area, sum, 1e-12), "region %zu: area %.15g, sum of its faces %.15g", i, rm.area, sum);
    CHECK(rm.volume > 0 && isfinite(rm.volume), "region %zu: volume %g", i, rm.volume);
    CHECK(rm.flags == ((bi[i].flags & EVD_BALL_BOUNDED) ? 0u : EVD_CLIPPED), "region %zu: flags %u, ball flags %u", i,
          rm.flags, bi[i].flags);
    if (i == 0) {
      /* ball 0's region holds ball 0 (radius 1) and lies in the cube |x|, |y|, |z| < 3.2 */
      CHECK(rm.volume > 4.18879 && rm.volume < 6.4 * 6.4 * 6.4, "region 0: volume %g", rm.volume);
      printf("  cage: region of ball 0: area %.10g, volume %.10g\n", rm.area, rm.volume);
    }
  }
  free(face_area);

  printf("geometry, bad arguments:\n");
  if (seg != EVD_NONE) check_edge_errors(d, (uint32_t)ne, seg, ray);
  if (face0 != EVD_NONE) check_mesh_errors(d, (uint32_t)nf, (uint32_t)nb, face0);
  evd_diagram_free(d);

  /* the empty diagram has no edge, face or ball to ask for */
  d = SENTINEL;
  s = evd_build(NULL, 0, NULL, &d);
  if (s == EVD_OK && d && d != SENTINEL) {
    uint32_t kind = 0;
    evd_face_mesh *mesh = NULL;
    evd_region_measure rm;
    EXPECT(evd_diagram_edge_conic(d, 0, &kind), EVD_ERR_INVALID_ARGUMENT);
    EXPECT(evd_face_mesh_build(d, 0, 0.5, c, 10.0, &mesh), EVD_ERR_INVALID_ARGUMENT);
    EXPECT(evd_diagram_region_measure(d, 0, 0.5, c, 10.0, &rm), EVD_ERR_INVALID_ARGUMENT);
    CHECK(mesh == NULL, "n = 0: *out written on failure");
    evd_diagram_free(d);
  }
}

/* What the progress callback sees through user_data. */
typedef struct {
  int calls;
  int cancel_at; /* answer nonzero on this call (1-based); 0 = never */
  int bad;       /* reports out of order, out of [0, 1], or for another input size */
  size_t balls;
  evd_progress last;
} progress_log;

static int record_progress(const evd_progress *p, void *user_data) {
  progress_log *log = (progress_log *)user_data;
  if (p == NULL) return ++log->bad, 1;
  if (log->calls > 0 && (p->stage < log->last.stage || p->fraction < log->last.fraction)) ++log->bad;
  if (!(p->fraction >= 0.0 && p->fraction <= 1.0) || p->balls != log->balls) ++log->bad;
  if (p->stage != EVD_STAGE_DONE && p->fraction >= 1.0) ++log->bad;
  log->last = *p;
  ++log->calls;
  return log->cancel_at != 0 && log->calls >= log->cancel_at;
}

/* Builds `balls` reporting to record_progress; returns the status, the diagram in *d. */
static evd_status build_with_log(const evd_ball *balls, size_t n, progress_log *log, evd_diagram **d) {
  evd_options opts;
  evd_options_default(&opts);
  opts.progress = record_progress;
  opts.user_data = log;
  log->balls = n;
  *d = SENTINEL;
  return evd_build(balls, n, &opts, d);
}

static void check_progress(const evd_ball *balls, size_t n) {
  progress_log log = {0};
  evd_diagram *d;
  evd_counts c;
  evd_status s = build_with_log(balls, n, &log, &d);
  int cancel_at;
  printf("progress callback:\n");
  CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "with a callback: got %s", status_name(s));
  if (s != EVD_OK) return;
  CHECK(evd_diagram_counts(d, &c) == EVD_OK, "counts");
  CHECK(log.calls >= 5 && log.bad == 0, "%d reports, %d bad", log.calls, log.bad);
  CHECK(log.last.stage == EVD_STAGE_DONE && log.last.fraction == 1.0, "last report: stage %u", log.last.stage);
  CHECK(log.last.vertices == c.vertices && log.last.edges == c.edges,
        "last report %zu vertices %zu edges, diagram %zu %zu", log.last.vertices, log.last.edges,
        c.vertices, c.edges);
  printf("  %d reports, last: %zu vertices, %zu edges\n", log.calls, log.last.vertices, log.last.edges);
  evd_diagram_free(d);
  /* Cancelling at the first report, and at the last one that can still cancel. */
  for (cancel_at = 1; cancel_at < log.calls; cancel_at += log.calls - 2) {
    progress_log again = {0};
    again.cancel_at = cancel_at;
    s = build_with_log(balls, n, &again, &d);
    CHECK(s == EVD_ERR_CANCELLED && d == NULL, "cancel at report %d: got %s", cancel_at, status_name(s));
    CHECK(again.calls == cancel_at, "cancel at report %d: %d calls", cancel_at, again.calls);
    CHECK(strstr(evd_last_error(), "cancelled") != NULL, "message \"%s\"", evd_last_error());
    printf("  cancel at report %-3d -> %s \"%s\"\n", cancel_at, status_name(s), evd_last_error());
  }
  /* The answer to the DONE report is ignored: the diagram is complete by then. */
  {
    progress_log late = {0};
    late.cancel_at = log.calls;
    s = build_with_log(balls, n, &late, &d);
    CHECK(s == EVD_OK, "nonzero at DONE: got %s", status_name(s));
    if (s == EVD_OK) evd_diagram_free(d);
  }
}

int main(void) {
  const evd_ball five[5] = {
      {0.0, 0.0, 0.0, 1.0}, {4.0, 0.0, 0.0, 1.2}, {0.0, 4.0, 0.0, 0.8},
      {0.0, 0.0, 4.0, 1.0}, {3.0, 3.0, 3.0, 1.1},
  };
  evd_ball bad[5];
  evd_options opts;
  evd_diagram *d;
  evd_status s;
  int i;

  printf("evd C API test, evd_version() = \"%s\"\n", evd_version() ? evd_version() : "(null)");
  CHECK(evd_version() != NULL && strcmp(evd_version(), EVD_EXPECTED_VERSION) == 0,
        "evd_version() == \"%s\"", EVD_EXPECTED_VERSION);

  /* evd_status_message: static, never NULL, for every status */
  for (i = EVD_OK; i <= EVD_ERR_CANCELLED; ++i) {
    const char *m = evd_status_message((evd_status)i);
    CHECK(m != NULL && m[0] != '\0', "evd_status_message(%d)", i);
    printf("  evd_status_message(%-24s) = \"%s\"\n", status_name((evd_status)i), m ? m : "(null)");
  }

  /* options */
  memset(&opts, 0xff, sizeof opts);
  CHECK(evd_options_default(&opts) == EVD_OK && opts.grid_cell == 0.0, "evd_options_default");
  CHECK(opts.progress == NULL && opts.user_data == NULL, "evd_options_default: no callback");
  CHECK(opts.merge_within == 0.0, "evd_options_default: nothing merged");
  CHECK(evd_options_default(NULL) == EVD_ERR_NULL_POINTER, "evd_options_default(NULL)");

  printf("bad input:\n");
  expect_build_failure("balls NULL, n = 3", NULL, 3, NULL, EVD_ERR_NULL_POINTER);
  {
    s = evd_build(five, 5, NULL, NULL);
    CHECK(s == EVD_ERR_NULL_POINTER, "out NULL: got %s", status_name(s));
    printf("  %-44s -> %-24s \"%s\"\n", "out NULL", status_name(s), evd_last_error());
  }
  memcpy(bad, five, sizeof bad);
  bad[2].y = NAN;
  expect_build_failure("NaN coordinate (ball 2)", bad, 5, NULL, EVD_ERR_NON_FINITE);
  memcpy(bad, five, sizeof bad);
  bad[4].x = INFINITY;
  expect_build_failure("infinite coordinate (ball 4)", bad, 5, NULL, EVD_ERR_NON_FINITE);
  memcpy(bad, five, sizeof bad);
  bad[1].r = NAN;
  expect_build_failure("NaN radius (ball 1)", bad, 5, NULL, EVD_ERR_NON_FINITE);
  memcpy(bad, five, sizeof bad);
  bad[3].r = -0.5;
  expect_build_failure("negative radius (ball 3)", bad, 5, NULL, EVD_ERR_NEGATIVE_RADIUS);
  /* n far beyond what 32-bit indices address: must be refused before any ball is read */
  expect_build_failure("n = 2^40 (array of 5)", five, (size_t)1 << 40, NULL, EVD_ERR_TOO_LARGE);
  opts.grid_cell = -1.0;
  expect_build_failure("options.grid_cell = -1", five, 5, &opts, EVD_ERR_INVALID_OPTIONS);
  opts.grid_cell = NAN;
  expect_build_failure("options.grid_cell = NaN", five, 5, &opts, EVD_ERR_INVALID_OPTIONS);
  evd_options_default(&opts);
  opts.merge_within = -1e-9;
  expect_build_failure("options.merge_within = -1e-9", five, 5, &opts, EVD_ERR_INVALID_OPTIONS);
  opts.merge_within = INFINITY;
  expect_build_failure("options.merge_within = inf", five, 5, &opts, EVD_ERR_INVALID_OPTIONS);
  evd_options_default(&opts);

  printf("merged copies:\n");
  {
    /* Ball 5 is ball 1 one unit in the last place lower in x: it comes first in the order of
       (x, y, z, r), so ball 1 is merged into it. */
    evd_ball copies[6];
    const evd_ball_info *bi;
    size_t len;
    memcpy(copies, five, sizeof five);
    copies[5] = five[1];
    copies[5].x = nextafter(five[1].x, -INFINITY);
    opts.merge_within = 1e-9;
    d = NULL;
    s = evd_build(copies, 6, &opts, &d);
    CHECK(s == EVD_OK, "merge_within = 1e-9: got %s (%s)", status_name(s), evd_last_error());
    if (s == EVD_OK) {
      check_diagram("merged copies", d, 6);
      CHECK(evd_diagram_balls(d, &bi, &len) == EVD_OK && len == 6, "merged copies: ball info");
      CHECK(bi[1].flags == (EVD_BALL_HIDDEN | EVD_BALL_MERGED) && bi[1].hidden_by == 5,
            "merged copies: ball 1 merged into 5 (flags %u, hidden_by %u)", bi[1].flags, bi[1].hidden_by);
      CHECK((bi[5].flags & (EVD_BALL_HIDDEN | EVD_BALL_MERGED)) == 0, "merged copies: ball 5 kept");
      evd_diagram_free(d);
    }
    evd_options_default(&opts);
  }

  printf("refused copies name the merge_within that builds them:\n");
  {
    /* Six copies of one ball, each one to four units in the last place off (a fuzz input):
       their exact diagram lies below the resolution of doubles, and unmerged the build is
       refused, with a message that names the merge_within that takes them as one ball. */
    static const evd_ball six[6] = {
        {3.3785860081362733, -1.2911561434821883, -2.9278675832674312, 0.647198222403027},
        {3.3785860081362706, -1.2911561434821888, -2.9278675832674295, 0.6471982224030268},
        {3.3785860081362693, -1.2911561434821879, -2.9278675832674304, 0.647198222403027},
        {3.3785860081362715, -1.2911561434821883, -2.9278675832674277, 0.647198222403027},
        {3.3785860081362706, -1.2911561434821883, -2.9278675832674304, 0.6471982224030273},
        {3.3785860081362706, -1.2911561434821883, -2.9278675832674295, 0.647198222403027},
    };
    const char *hint;
    const evd_ball_info *bi;
    size_t len, i, merged = 0;
    d = NULL;
    s = evd_build(six, 6, NULL, &d);
    CHECK(s == EVD_ERR_DEGENERATE && d == NULL, "six copies unmerged: got %s", status_name(s));
    hint = strstr(evd_last_error(), "a merge_within of ");
    CHECK(hint != NULL, "six copies: the message names a merge_within (\"%s\")", evd_last_error());
    if (hint != NULL) {
      opts.merge_within = strtod(hint + strlen("a merge_within of "), NULL);
      printf("  merge_within named: %.17g\n", opts.merge_within);
      s = evd_build(six, 6, &opts, &d);
      CHECK(s == EVD_OK, "six copies with the named merge_within: got %s (%s)", status_name(s), evd_last_error());
      if (s == EVD_OK) {
        check_diagram("six copies merged", d, 6);
        CHECK(evd_diagram_balls(d, &bi, &len) == EVD_OK && len == 6, "six copies: ball info");
        for (i = 0; i < len; i++) merged += (bi[i].flags & EVD_BALL_MERGED) != 0;
        CHECK(merged == 5, "six copies: %zu merged, want 5", merged);
        evd_diagram_free(d);
      }
    }
    evd_options_default(&opts);
  }

  /* accessors on NULL */
  {
    const evd_vertex *v;
    const uint32_t *u;
    size_t len;
    evd_counts c;
    CHECK(evd_diagram_vertices(NULL, &v, &len) == EVD_ERR_NULL_POINTER, "vertices(NULL)");
    CHECK(evd_diagram_face_edges(NULL, &u, &len) == EVD_ERR_NULL_POINTER, "face_edges(NULL)");
    CHECK(evd_diagram_face_edge_offsets(NULL, &u, &len) == EVD_ERR_NULL_POINTER, "face_edge_offsets(NULL)");
    CHECK(evd_diagram_ball_face_offsets(NULL, &u, &len) == EVD_ERR_NULL_POINTER, "ball_face_offsets(NULL)");
    CHECK(evd_diagram_counts(NULL, &c) == EVD_ERR_NULL_POINTER, "counts(NULL)");
    evd_diagram_free(NULL); /* allowed */
  }

  printf("empty input:\n");
  d = SENTINEL;
  s = evd_build(NULL, 0, NULL, &d);
  CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "n = 0, balls NULL: got %s (%s)", status_name(s),
        evd_last_error());
  if (s == EVD_OK && d && d != SENTINEL) {
    check_diagram("n = 0", d, 0);
    {
      const evd_vertex *v = NULL;
      size_t len = 1;
      CHECK(evd_diagram_vertices(d, NULL, &len) == EVD_ERR_NULL_POINTER, "vertices(d, NULL, len)");
      CHECK(evd_diagram_vertices(d, &v, NULL) == EVD_ERR_NULL_POINTER, "vertices(d, data, NULL)");
      CHECK(evd_diagram_counts(d, NULL) == EVD_ERR_NULL_POINTER, "counts(d, NULL)");
    }
    evd_diagram_free(d);
  }
  d = SENTINEL;
  s = evd_build(five, 0, NULL, &d);
  CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "n = 0, balls non-NULL: got %s", status_name(s));
  if (s == EVD_OK && d && d != SENTINEL) {
    check_diagram("n = 0 (non-NULL balls)", d, 0);
    evd_diagram_free(d);
  }

  printf("real input:\n");
  d = SENTINEL;
  CHECK(evd_options_default(&opts) == EVD_OK, "evd_options_default");
  s = evd_build(five, 5, &opts, &d);
  CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "five balls: got %s (%s)", status_name(s),
        evd_last_error());
  if (s == EVD_OK && d && d != SENTINEL) {
    evd_counts c;
    check_diagram("five balls", d, 5);
    CHECK(evd_diagram_counts(d, &c) == EVD_OK && c.vertices >= 2, "five balls: >= 2 vertices");
    evd_diagram_free(d);
  }
  {
    enum { N = 300 };
    static evd_ball many[N];
    uint64_t st = 12345;
    const double side = cbrt(18.0 * N);
    for (i = 0; i < N; ++i) {
      many[i].x = side * lcg01(&st);
      many[i].y = side * lcg01(&st);
      many[i].z = side * lcg01(&st);
      many[i].r = 1.2 + 0.7 * lcg01(&st);
    }
    d = SENTINEL;
    s = evd_build(many, N, NULL, &d);
    CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "300 random balls: got %s (%s)", status_name(s),
          evd_last_error());
    if (s == EVD_OK && d && d != SENTINEL) {
      check_diagram("300 random balls", d, N);
      evd_diagram_free(d);
    }
    check_progress(many, N);
    /* a failure after a success still reports, and a diagram can be rebuilt */
    many[7].r = -1.0;
    expect_build_failure("negative radius (ball 7 of 300)", many, N, NULL, EVD_ERR_NEGATIVE_RADIUS);
  }

  check_geometry();

  printf("%d checks, %d failed\n", checks, failures);
  return failures ? 1 : 0;
}
