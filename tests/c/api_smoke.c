/*
 * C smoke test of the evd C API (include/evd.h), built and run by tests/c_api.rs:
 *
 *   api_smoke            every check: error paths, then real diagrams (needs the tracer)
 *   api_smoke --errors   only the checks that need no successful evd_build
 *
 * The geometry calls (edge conic, Bezier, arcs, polyline, face meshes, face area, region
 * measure) are covered by check_geometry_errors (d = NULL) and check_geometry (a real diagram).
 *
 * Prints each check; exits 0 when all pass, 1 at the first failure.
 */
#include "evd.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int checks = 0;

#define CHECK(cond, ...)                                                        \
  do {                                                                          \
    checks++;                                                                   \
    if (!(cond)) {                                                              \
      fprintf(stderr, "FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond);           \
      fprintf(stderr, __VA_ARGS__);                                             \
      fprintf(stderr, " (last error: \"%s\")\n", evd_last_error());             \
      exit(1);                                                                  \
    }                                                                           \
  } while (0)

/* A non-NULL pointer that is never dereferenced: shows whether *out was written. */
static evd_diagram *const SENTINEL = (evd_diagram *)(uintptr_t)0x10;

/* Seven balls of unequal radii in general position. */
static const evd_ball SEVEN[7] = {
    {0.0, 0.0, 0.0, 1.0},  {4.1, 0.3, -0.2, 1.2}, {0.2, 3.9, 0.4, 0.8},  {-0.3, 0.1, 4.2, 1.1},
    {3.2, 2.9, 3.1, 0.9},  {-3.7, 2.2, 1.3, 1.3}, {1.9, -3.4, 2.6, 0.7},
};
#define N_SEVEN (sizeof SEVEN / sizeof SEVEN[0])

static void expect_build_fails(const evd_ball *balls, size_t n, const evd_options *opts,
                               evd_status want, const char *what) {
  evd_diagram *d = SENTINEL;
  evd_status s = evd_build(balls, n, opts, &d);
  CHECK(s == want, "%s: got status %d (%s), want %d", what, (int)s, evd_status_message(s),
        (int)want);
  CHECK(d == NULL, "%s: *out not set to NULL on failure", what);
  CHECK(evd_last_error() != NULL && evd_last_error()[0] != '\0', "%s: empty last error", what);
  printf("ok   %-44s -> %s: %s\n", what, evd_status_message(s), evd_last_error());
}

static void check_statics(void) {
  const char *v = evd_version();
  CHECK(v != NULL && v[0] >= '0' && v[0] <= '9' && strchr(v, '.') != NULL, "version \"%s\"",
        v ? v : "(null)");
  printf("ok   evd_version = \"%s\"\n", v);
  for (int s = EVD_OK; s <= EVD_ERR_INVALID_ARGUMENT; s++) {
    const char *m = evd_status_message((evd_status)s);
    CHECK(m != NULL && m[0] != '\0', "message of status %d", s);
  }
  CHECK(strcmp(evd_status_message((evd_status)99), "unknown evd_status") == 0, "unknown status");
  printf("ok   evd_status_message for all 9 statuses and an unknown one\n");

  evd_options o;
  o.grid_cell = 9.0;
  CHECK(evd_options_default(&o) == EVD_OK && o.grid_cell == 0.0, "evd_options_default");
  CHECK(evd_options_default(NULL) == EVD_ERR_NULL_POINTER, "evd_options_default(NULL)");
  printf("ok   evd_options_default (and NULL)\n");
}

static void check_errors(void) {
  evd_ball balls[N_SEVEN];

  CHECK(evd_build(SEVEN, N_SEVEN, NULL, NULL) == EVD_ERR_NULL_POINTER, "NULL out");
  printf("ok   evd_build(out = NULL) -> EVD_ERR_NULL_POINTER\n");
  expect_build_fails(NULL, 3, NULL, EVD_ERR_NULL_POINTER, "balls = NULL, n = 3");
  expect_build_fails(SEVEN, SIZE_MAX, NULL, EVD_ERR_TOO_LARGE, "n = SIZE_MAX");
  expect_build_fails(SEVEN, SIZE_MAX / sizeof(evd_ball), NULL, EVD_ERR_TOO_LARGE,
                     "n = SIZE_MAX / sizeof(evd_ball)");
  expect_build_fails(SEVEN, (size_t)UINT32_MAX, NULL, EVD_ERR_TOO_LARGE, "n = UINT32_MAX");

  memcpy(balls, SEVEN, sizeof balls);
  balls[2].y = NAN;
  expect_build_fails(balls, N_SEVEN, NULL, EVD_ERR_NON_FINITE, "NaN coordinate");
  CHECK(strstr(evd_last_error(), "ball 2") != NULL, "last error names ball 2");
  memcpy(balls, SEVEN, sizeof balls);
  balls[5].r = INFINITY;
  expect_build_fails(balls, N_SEVEN, NULL, EVD_ERR_NON_FINITE, "infinite radius");
  memcpy(balls, SEVEN, sizeof balls);
  balls[4].r = -0.5;
  expect_build_fails(balls, N_SEVEN, NULL, EVD_ERR_NEGATIVE_RADIUS, "negative radius");
  CHECK(strstr(evd_last_error(), "ball 4") != NULL, "last error names ball 4");

  const double bad_cells[] = {-1.0, NAN, INFINITY, -INFINITY};
  const char *names[] = {"grid_cell = -1", "grid_cell = NaN", "grid_cell = inf", "grid_cell = -inf"};
  for (size_t i = 0; i < 4; i++) {
    evd_options o;
    CHECK(evd_options_default(&o) == EVD_OK, "defaults");
    o.grid_cell = bad_cells[i];
    expect_build_fails(SEVEN, N_SEVEN, &o, EVD_ERR_INVALID_OPTIONS, names[i]);
  }

  evd_diagram_free(NULL);
  printf("ok   evd_diagram_free(NULL)\n");

  const evd_vertex *vp = NULL;
  const evd_edge *ep = NULL;
  const evd_face *fp = NULL;
  const evd_ball_info *bp = NULL;
  const uint32_t *up = NULL;
  const uint8_t *sp = NULL;
  uint32_t kind = 77;
  size_t len = 12345;
  evd_counts c;
  memset(&c, 0, sizeof c);
  CHECK(evd_diagram_vertices(NULL, &vp, &len) == EVD_ERR_NULL_POINTER, "vertices(NULL)");
  CHECK(evd_diagram_vertex_spheres(NULL, &sp, &len) == EVD_ERR_NULL_POINTER, "vertex_spheres(NULL)");
  CHECK(evd_diagram_unproven_vertices(NULL, &up, &len) == EVD_ERR_NULL_POINTER, "unproven_vertices(NULL)");
  CHECK(evd_diagram_edges(NULL, &ep, &len) == EVD_ERR_NULL_POINTER, "edges(NULL)");
  CHECK(evd_diagram_edge_kind(NULL, 0, &kind) == EVD_ERR_NULL_POINTER, "edge_kind(NULL)");
  CHECK(evd_diagram_faces(NULL, &fp, &len) == EVD_ERR_NULL_POINTER, "faces(NULL)");
  CHECK(evd_diagram_face_edges(NULL, &up, &len) == EVD_ERR_NULL_POINTER, "face_edges(NULL)");
  CHECK(evd_diagram_balls(NULL, &bp, &len) == EVD_ERR_NULL_POINTER, "balls(NULL)");
  CHECK(evd_diagram_ball_faces(NULL, &up, &len) == EVD_ERR_NULL_POINTER, "ball_faces(NULL)");
  CHECK(evd_diagram_face_edge_offsets(NULL, &up, &len) == EVD_ERR_NULL_POINTER, "face_edge_offsets(NULL)");
  CHECK(evd_diagram_ball_face_offsets(NULL, &up, &len) == EVD_ERR_NULL_POINTER, "ball_face_offsets(NULL)");
  CHECK(evd_diagram_counts(NULL, &c) == EVD_ERR_NULL_POINTER, "counts(NULL)");
  CHECK(vp == NULL && ep == NULL && fp == NULL && bp == NULL && up == NULL && sp == NULL && kind == 77 &&
            len == 12345,
        "outputs written on failure");
  printf("ok   every accessor with d = NULL -> EVD_ERR_NULL_POINTER, outputs untouched\n");
}

/* Reads every array of d and checks indices, ranges and counts. */
static evd_counts check_diagram(const evd_diagram *d, size_t n, const char *what) {
  evd_counts c;
  const evd_vertex *vs;
  const evd_edge *es;
  const evd_face *fs;
  const uint32_t *fe;
  const evd_ball_info *bs;
  const uint32_t *bf;
  const uint32_t *fe_at, *bf_at;
  const uint8_t *spheres;
  const uint32_t *unproven;
  size_t nv, ns, nu, ne, nf, nfe, nb, nbf, nfe_at, nbf_at;

  CHECK(evd_diagram_counts(d, &c) == EVD_OK, "%s: counts", what);
  CHECK(evd_diagram_vertices(d, &vs, &nv) == EVD_OK, "%s: vertices", what);
  CHECK(evd_diagram_vertex_spheres(d, &spheres, &ns) == EVD_OK && ns == nv, "%s: vertex spheres", what);
  CHECK(evd_diagram_unproven_vertices(d, &unproven, &nu) == EVD_OK && nu <= nv, "%s: unproven vertices", what);
  for (size_t i = 0; i < nu; i++) {
    CHECK(unproven[i] < nv && (i == 0 || unproven[i - 1] < unproven[i]), "%s: unproven vertex %zu", what, i);
  }
  CHECK(evd_diagram_edges(d, &es, &ne) == EVD_OK, "%s: edges", what);
  CHECK(evd_diagram_faces(d, &fs, &nf) == EVD_OK, "%s: faces", what);
  CHECK(evd_diagram_face_edges(d, &fe, &nfe) == EVD_OK, "%s: face edges", what);
  CHECK(evd_diagram_balls(d, &bs, &nb) == EVD_OK, "%s: balls", what);
  CHECK(evd_diagram_ball_faces(d, &bf, &nbf) == EVD_OK, "%s: ball faces", what);
  CHECK(evd_diagram_face_edge_offsets(d, &fe_at, &nfe_at) == EVD_OK, "%s: face edge offsets", what);
  CHECK(evd_diagram_ball_face_offsets(d, &bf_at, &nbf_at) == EVD_OK, "%s: ball face offsets", what);
  CHECK(nfe_at == nf + 1 && fe_at[0] == 0 && fe_at[nf] == nfe, "%s: %zu face edge offsets", what, nfe_at);
  CHECK(nbf_at == nb + 1 && bf_at[0] == 0 && bf_at[nb] == nbf, "%s: %zu ball face offsets", what, nbf_at);
  if (nfe_at != nf + 1 || nbf_at != nb + 1) return c;
  CHECK(evd_diagram_vertices(d, NULL, &nv) == EVD_ERR_NULL_POINTER, "%s: data NULL", what);
  CHECK(evd_diagram_edges(d, &es, NULL) == EVD_ERR_NULL_POINTER, "%s: len NULL", what);
  CHECK(evd_diagram_counts(d, NULL) == EVD_ERR_NULL_POINTER, "%s: counts out NULL", what);

  CHECK(c.balls == n && nb == n, "%s: %zu balls, %zu infos, want %zu", what, c.balls, nb, n);
  CHECK(c.vertices == nv && c.edges == ne && c.faces == nf, "%s: counts vs lengths", what);
  CHECK((nv == 0 || vs) && (ne == 0 || es) && (nf == 0 || fs) && (nfe == 0 || fe) &&
            (nb == 0 || bs) && (nbf == 0 || bf),
        "%s: NULL data with nonzero length", what);

  for (size_t i = 0; i < nv; i++) {
    const evd_vertex *v = &vs[i];
    CHECK(v->balls[0] < v->balls[1] && v->balls[1] < v->balls[2] && v->balls[2] < v->balls[3] &&
              v->balls[3] < n,
          "%s: vertex %zu balls", what, i);
    CHECK(spheres[i] <= 1, "%s: vertex %zu sphere %u", what, i, (unsigned)spheres[i]);
    CHECK(isfinite(v->center[0]) && isfinite(v->center[1]) && isfinite(v->center[2]) &&
              isfinite(v->radius),
          "%s: vertex %zu not finite", what, i);
  }
  for (size_t i = 0; i < ne; i++) {
    const evd_edge *e = &es[i];
    CHECK(e->gates[0] < e->gates[1] && e->gates[1] < e->gates[2] && e->gates[2] < n,
          "%s: edge %zu gates", what, i);
    uint32_t kind = 99;
    CHECK(evd_diagram_edge_kind(d, (uint32_t)i, &kind) == EVD_OK, "%s: edge %zu kind", what, i);
    switch (kind) {
      case EVD_EDGE_SEGMENT:
        CHECK(e->start < nv && e->end < nv, "%s: segment %zu ends", what, i);
        break;
      case EVD_EDGE_RAY:
        CHECK(e->start < nv && e->end == EVD_NONE, "%s: ray %zu ends", what, i);
        break;
      case EVD_EDGE_LINE:
      case EVD_EDGE_CLOSED:
        CHECK(e->start == EVD_NONE && e->end == EVD_NONE, "%s: vertex-less edge %zu", what, i);
        break;
      default:
        CHECK(0, "%s: edge %zu kind %u", what, i, (unsigned)kind);
    }
  }
  for (size_t i = 0; i < nf; i++) {
    const evd_face *f = &fs[i];
    CHECK(f->balls[0] < f->balls[1] && f->balls[1] < n, "%s: face %zu balls", what, i);
    CHECK(fe_at[i] <= fe_at[i + 1], "%s: face %zu range", what, i);
    for (uint32_t k = fe_at[i]; k < fe_at[i + 1]; k++)
      CHECK(fe[k] < ne, "%s: face %zu edge entry %u", what, i, (unsigned)k);
  }
  size_t hidden = 0, face_slots = 0;
  for (size_t i = 0; i < nb; i++) {
    const evd_ball_info *b = &bs[i];
    CHECK((b->flags & ~(uint32_t)(EVD_BALL_HIDDEN | EVD_BALL_BOUNDED)) == 0, "%s: ball %zu flags",
          what, i);
    if (b->flags & EVD_BALL_HIDDEN) {
      hidden++;
      CHECK(b->hidden_by < n && b->hidden_by != i, "%s: ball %zu hidden_by", what, i);
      CHECK(bf_at[i] == bf_at[i + 1], "%s: hidden ball %zu has faces", what, i);
    } else {
      CHECK(b->hidden_by == EVD_NONE, "%s: visible ball %zu hidden_by", what, i);
    }
    CHECK(bf_at[i] <= bf_at[i + 1], "%s: ball %zu range", what, i);
    for (uint32_t k = bf_at[i]; k < bf_at[i + 1]; k++) {
      uint32_t f = bf[k];
      CHECK(f < nf && (fs[f].balls[0] == i || fs[f].balls[1] == i),
            "%s: ball %zu face entry %u", what, i, (unsigned)k);
    }
    face_slots += bf_at[i + 1] - bf_at[i];
  }
  CHECK(c.hidden == hidden, "%s: %zu hidden counted, %zu flagged", what, c.hidden, hidden);
  CHECK(face_slots == 2 * nf, "%s: %zu ball-face entries for %zu faces", what, face_slots, nf);
  CHECK((c.components == 0) == (ne == 0), "%s: %zu components, %zu edges", what, c.components, ne);
  printf("ok   %s: %zu balls (%zu hidden), %zu vertices, %zu edges, %zu faces, %zu components,"
         " %zu face-edge and %zu ball-face entries consistent\n",
         what, c.balls, c.hidden, nv, ne, nf, c.components, nfe, nbf);
  return c;
}

static void check_builds(void) {
  evd_diagram *d = SENTINEL;
  evd_status s = evd_build(SEVEN, N_SEVEN, NULL, &d);
  CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "build of 7 balls: %s", evd_status_message(s));
  evd_counts c = check_diagram(d, N_SEVEN, "7 balls");
  CHECK(c.vertices >= 2 && c.edges >= 3 && c.faces >= 3, "7 balls: too few features");
  evd_diagram_free(d);

  /* Explicit options, and a hidden ball (inside ball 0). */
  evd_ball eight[N_SEVEN + 1];
  memcpy(eight, SEVEN, sizeof SEVEN);
  eight[N_SEVEN] = (evd_ball){0.1, 0.1, 0.0, 0.3};
  evd_options o;
  CHECK(evd_options_default(&o) == EVD_OK, "defaults");
  o.grid_cell = 2.5;
  d = SENTINEL;
  s = evd_build(eight, N_SEVEN + 1, &o, &d);
  CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "build of 8 balls: %s", evd_status_message(s));
  c = check_diagram(d, N_SEVEN + 1, "8 balls, one hidden, grid_cell 2.5");
  const evd_ball_info *bs;
  size_t nb;
  CHECK(evd_diagram_balls(d, &bs, &nb) == EVD_OK && nb == N_SEVEN + 1, "infos");
  CHECK((bs[N_SEVEN].flags & EVD_BALL_HIDDEN) && bs[N_SEVEN].hidden_by == 0 && c.hidden == 1,
        "ball 7 hidden by ball 0");
  evd_diagram_free(d);

  /* n = 0, with and without a balls pointer. */
  const evd_ball *const inputs[2] = {NULL, SEVEN};
  for (int k = 0; k < 2; k++) {
    d = SENTINEL;
    s = evd_build(inputs[k], 0, NULL, &d);
    CHECK(s == EVD_OK && d != NULL && d != SENTINEL, "empty build: %s", evd_status_message(s));
    c = check_diagram(d, 0, k == 0 ? "n = 0, balls = NULL" : "n = 0, balls != NULL");
    CHECK(c.vertices == 0 && c.edges == 0 && c.faces == 0 && c.components == 0, "empty");
    const evd_vertex *vs = (const evd_vertex *)SEVEN;
    size_t nv = 1;
    CHECK(evd_diagram_vertices(d, &vs, &nv) == EVD_OK && vs == NULL && nv == 0, "empty array");
    evd_diagram_free(d);
  }
}


/* The geometry calls with d = NULL (or a NULL output), and the frees with NULL. */
static void check_geometry_errors(void) {
  const double c[3] = {0.0, 0.0, 0.0};
  uint32_t kind = 77;
  evd_bezier bz[2];
  evd_bezier *arcs = NULL;
  double *xyz = NULL;
  size_t n = 77;
  evd_face_mesh *mesh = (evd_face_mesh *)(uintptr_t)0x10;
  evd_measure m;
  evd_region_measure rm;

  CHECK(evd_diagram_edge_conic(NULL, 0, &kind) == EVD_ERR_NULL_POINTER, "edge_conic(NULL)");
  CHECK(evd_diagram_edge_bezier(NULL, 0, bz, &n) == EVD_ERR_NULL_POINTER, "edge_bezier(NULL)");
  CHECK(evd_diagram_edge_arcs(NULL, 0, c, 10.0, &arcs, &n) == EVD_ERR_NULL_POINTER, "edge_arcs(NULL)");
  CHECK(evd_diagram_edge_polyline(NULL, 0, 0.5, c, 10.0, &xyz, &n) == EVD_ERR_NULL_POINTER,
        "edge_polyline(NULL)");
  CHECK(evd_face_mesh_build(NULL, 0, 0.5, c, 10.0, &mesh) == EVD_ERR_NULL_POINTER, "mesh_build(NULL)");
  CHECK(evd_face_mesh_vertices(NULL, (const double **)&xyz, &n) == EVD_ERR_NULL_POINTER,
        "mesh_vertices(NULL)");
  CHECK(evd_face_mesh_triangles(NULL, (const uint32_t **)(void *)&xyz, &n) == EVD_ERR_NULL_POINTER,
        "mesh_triangles(NULL)");
  CHECK(evd_face_mesh_measure(NULL, &m) == EVD_ERR_NULL_POINTER, "mesh_measure(NULL)");
  CHECK(evd_diagram_face_area(NULL, 0, 0.5, c, 10.0, &m) == EVD_ERR_NULL_POINTER, "face_area(NULL)");
  CHECK(evd_diagram_region_measure(NULL, 0, 0.5, c, 10.0, &rm) == EVD_ERR_NULL_POINTER,
        "region_measure(NULL)");
  CHECK(kind == 77 && n == 77 && arcs == NULL && xyz == NULL && mesh == (evd_face_mesh *)(uintptr_t)0x10,
        "geometry outputs written on failure");
  evd_face_mesh_free(NULL);
  evd_beziers_free(NULL, 0);
  evd_points_free(NULL, 0);
  printf("ok   geometry calls with d = NULL -> EVD_ERR_NULL_POINTER; frees accept NULL\n");
}

/* The geometry calls on the seven-ball diagram: every edge and face, then bad arguments. */
static void check_geometry(void) {
  const double c[3] = {0.0, 0.0, 0.0}, c_nan[3] = {0.0, NAN, 0.0};
  const double bound = 40.0, h = 1.0;
  evd_diagram *d = SENTINEL;
  const evd_edge *es;
  const evd_face *fs;
  const evd_vertex *vs;
  size_t ne, nf, nv, segments = 0, arcs_total = 0, points_total = 0, triangles_total = 0;
  double face_sum = 0.0;
  CHECK(evd_build(SEVEN, N_SEVEN, NULL, &d) == EVD_OK, "build of 7 balls");
  CHECK(evd_diagram_edges(d, &es, &ne) == EVD_OK && evd_diagram_faces(d, &fs, &nf) == EVD_OK &&
            evd_diagram_vertices(d, &vs, &nv) == EVD_OK,
        "accessors");

  for (uint32_t e = 0; e < ne; e++) {
    uint32_t kind = 99, edge_kind = 99;
    evd_bezier bz[2];
    size_t count = 0, len = 0, points = 0;
    evd_bezier *arcs = NULL;
    double *xyz = NULL;
    CHECK(evd_diagram_edge_conic(d, e, &kind) == EVD_OK && kind <= EVD_CONIC_HYPERBOLA, "edge %u conic", e);
    CHECK(evd_diagram_edge_kind(d, e, &edge_kind) == EVD_OK, "edge %u kind", e);
    evd_status s = evd_diagram_edge_bezier(d, e, bz, &count);
    if (edge_kind == EVD_EDGE_SEGMENT) {
      CHECK(s == EVD_OK && (count == 1 || count == 2), "edge %u bezier: %d, %zu curves", e, (int)s, count);
      segments++;
    } else {
      CHECK(s == EVD_ERR_INVALID_ARGUMENT, "edge %u (kind %u) bezier: %d", e, (unsigned)edge_kind, (int)s);
    }
    CHECK(evd_diagram_edge_arcs(d, e, c, bound, &arcs, &len) == EVD_OK && (len == 0) == (arcs == NULL),
          "edge %u arcs", e);
    for (size_t k = 0; k < len; k++) CHECK(arcs[k].w1 > 0.0, "edge %u arc %zu weight %g", e, k, arcs[k].w1);
    evd_beziers_free(arcs, len);
    arcs_total += len;
    CHECK(evd_diagram_edge_polyline(d, e, h, c, bound, &xyz, &points) == EVD_OK && (points == 0) == (xyz == NULL),
          "edge %u polyline", e);
    if (edge_kind == EVD_EDGE_SEGMENT)
      CHECK(points >= 2 && memcmp(xyz, vs[es[e].start].center, sizeof vs[0].center) == 0 &&
                memcmp(xyz + 3 * (points - 1), vs[es[e].end].center, sizeof vs[0].center) == 0,
            "segment %u polyline ends at its vertices", e);
    evd_points_free(xyz, points);
    points_total += points;
  }
  CHECK(segments > 0, "some segments");
  printf("ok   %zu edges: conic, bezier (%zu segments), %zu arcs, %zu polyline points\n", ne, segments,
         arcs_total, points_total);

  for (uint32_t f = 0; f < nf; f++) {
    evd_face_mesh *mesh = NULL;
    const double *xyz = NULL;
    const uint32_t *tri = NULL;
    size_t nvx = 0, nt = 0;
    evd_measure m, a;
    CHECK(evd_face_mesh_build(d, f, h, c, bound, &mesh) == EVD_OK && mesh != NULL, "face %u mesh", f);
    CHECK(evd_face_mesh_vertices(mesh, &xyz, &nvx) == EVD_OK && evd_face_mesh_triangles(mesh, &tri, &nt) == EVD_OK &&
              evd_face_mesh_measure(mesh, &m) == EVD_OK,
          "face %u mesh accessors", f);
    CHECK(nvx >= 3 && nt >= 1 && xyz != NULL && tri != NULL && m.value > 0.0, "face %u: %zu vertices, %zu triangles",
          f, nvx, nt);
    for (size_t k = 0; k < 3 * nt; k++) CHECK(tri[k] < nvx, "face %u index %u of %zu", f, tri[k], nvx);
    CHECK(evd_diagram_face_area(d, f, h, c, bound, &a) == EVD_OK && a.value == m.value && a.flags == m.flags,
          "face %u: face_area %g vs mesh %g", f, a.value, m.value);
    if (fs[f].balls[0] == 0 || fs[f].balls[1] == 0) face_sum += m.value;
    triangles_total += nt;
    evd_face_mesh_free(mesh);
  }
  evd_region_measure rm;
  CHECK(evd_diagram_region_measure(d, 0, h, c, bound, &rm) == EVD_OK, "region 0");
  CHECK(fabs(rm.area - face_sum) <= 1e-12 * face_sum && rm.volume > 0.0, "region 0 area %g, faces %g", rm.area,
        face_sum);
  printf("ok   %zu faces meshed (%zu triangles); region 0: area %g = sum of its faces, volume %g, flags %u\n", nf,
         triangles_total, rm.area, rm.volume, (unsigned)rm.flags);

  /* bad arguments; outputs untouched */
  evd_face_mesh *mesh = (evd_face_mesh *)(uintptr_t)0x10;
  uint32_t kind = 77;
  size_t n = 77;
  double *xyz = NULL;
  evd_measure m = {77.0, 77u};
  CHECK(evd_diagram_edge_conic(d, (uint32_t)ne, &kind) == EVD_ERR_INVALID_ARGUMENT, "conic: edge out of range");
  CHECK(evd_diagram_edge_conic(d, 0, NULL) == EVD_ERR_NULL_POINTER, "conic: out NULL");
  CHECK(evd_diagram_edge_kind(d, (uint32_t)ne, &kind) == EVD_ERR_INVALID_ARGUMENT, "edge kind: edge out of range");
  CHECK(evd_diagram_edge_kind(d, 0, NULL) == EVD_ERR_NULL_POINTER, "edge kind: out NULL");
  CHECK(evd_diagram_edge_polyline(d, 0, 0.0, c, bound, &xyz, &n) == EVD_ERR_INVALID_ARGUMENT, "polyline: h = 0");
  CHECK(evd_diagram_edge_polyline(d, 0, h, c, -1.0, &xyz, &n) == EVD_ERR_INVALID_ARGUMENT, "polyline: radius -1");
  CHECK(evd_diagram_edge_polyline(d, 0, h, c_nan, bound, &xyz, &n) == EVD_ERR_NON_FINITE, "polyline: NaN centre");
  CHECK(evd_face_mesh_build(d, (uint32_t)nf, h, c, bound, &mesh) == EVD_ERR_INVALID_ARGUMENT, "mesh: face range");
  CHECK(evd_face_mesh_build(d, 0, NAN, c, bound, &mesh) == EVD_ERR_INVALID_ARGUMENT, "mesh: h NaN");
  CHECK(evd_face_mesh_build(d, 0, h, c, 0.0, &mesh) == EVD_ERR_INVALID_ARGUMENT, "mesh: radius 0");
  CHECK(evd_face_mesh_build(d, 0, h, NULL, bound, &mesh) == EVD_ERR_NULL_POINTER, "mesh: centre NULL");
  CHECK(evd_face_mesh_build(d, 0, h, c_nan, bound, &mesh) == EVD_ERR_NON_FINITE, "mesh: NaN centre");
  CHECK(evd_diagram_face_area(d, (uint32_t)nf, h, c, bound, &m) == EVD_ERR_INVALID_ARGUMENT, "face_area: range");
  CHECK(evd_diagram_region_measure(d, N_SEVEN, h, c, bound, &rm) == EVD_ERR_INVALID_ARGUMENT, "region: range");
  CHECK(evd_diagram_region_measure(d, 0, -1.0, c, bound, &rm) == EVD_ERR_INVALID_ARGUMENT, "region: h -1");
  CHECK(kind == 77 && n == 77 && xyz == NULL && mesh == (evd_face_mesh *)(uintptr_t)0x10 && m.value == 77.0,
        "outputs written on failure");
  printf("ok   geometry calls with bad index, step, bound -> their statuses, outputs untouched\n");
  evd_diagram_free(d);
}

int main(int argc, char **argv) {
  int errors_only = argc > 1 && strcmp(argv[1], "--errors") == 0;
  printf("evd C API smoke test, evd %s%s\n", evd_version(), errors_only ? " (error paths only)" : "");
  check_statics();
  check_errors();
  check_geometry_errors();
  if (!errors_only) {
    check_builds();
    check_geometry();
  }
  printf("all %d checks passed\n", checks);
  return 0;
}
