/* api_*: the C API's statuses on bad input, the n = 0 case, the accessors' contracts and the
 * consistency of a real diagram's arrays. Built three times by ctest/CMakeLists.txt: against the
 * shared library (api_status, and under valgrind: api_valgrind) and against the static library
 * with AddressSanitizer + UndefinedBehaviorSanitizer (api_asan). Exit status 0 = all passed. */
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
  const uint32_t *fe = NULL, *bf = NULL;
  const evd_ball_info *bi = NULL;
  size_t nv = 0, ne = 0, nf = 0, nfe = 0, nb = 0, nbf = 0, i, k;
  evd_counts c;
  memset(&c, 0xff, sizeof c);
  CHECK(evd_diagram_counts(d, &c) == EVD_OK, "%s: counts", what);
  CHECK(evd_diagram_vertices(d, &v, &nv) == EVD_OK, "%s: vertices", what);
  CHECK(evd_diagram_edges(d, &e, &ne) == EVD_OK, "%s: edges", what);
  CHECK(evd_diagram_faces(d, &f, &nf) == EVD_OK, "%s: faces", what);
  CHECK(evd_diagram_face_edges(d, &fe, &nfe) == EVD_OK, "%s: face edges", what);
  CHECK(evd_diagram_balls(d, &bi, &nb) == EVD_OK, "%s: balls", what);
  CHECK(evd_diagram_ball_faces(d, &bf, &nbf) == EVD_OK, "%s: ball faces", what);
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
    int ok = v[i].sphere <= 1;
    for (k = 0; k < 4; ++k) ok = ok && v[i].balls[k] < nballs && (k == 0 || v[i].balls[k - 1] < v[i].balls[k]);
    ok = ok && isfinite(v[i].center[0]) && isfinite(v[i].center[1]) && isfinite(v[i].center[2]) &&
         isfinite(v[i].radius);
    CHECK(ok, "%s: vertex %zu malformed", what, i);
    if (!ok) break;
  }
  for (i = 0; i < ne; ++i) {
    int ok = e[i].kind <= EVD_EDGE_CLOSED;
    for (k = 0; k < 3; ++k) ok = ok && e[i].gates[k] < nballs && (k == 0 || e[i].gates[k - 1] < e[i].gates[k]);
    switch (e[i].kind) {
      case EVD_EDGE_SEGMENT: ok = ok && e[i].start < nv && e[i].end < nv; break;
      case EVD_EDGE_RAY: ok = ok && e[i].start < nv && e[i].end == EVD_NONE; break;
      default: ok = ok && e[i].start == EVD_NONE && e[i].end == EVD_NONE; break;
    }
    CHECK(ok, "%s: edge %zu malformed (kind %u start %u end %u)", what, i, e[i].kind, e[i].start,
          e[i].end);
    if (!ok) break;
  }
  for (i = 0; i < nf; ++i) {
    int ok = f[i].balls[0] < f[i].balls[1] && f[i].balls[1] < nballs &&
             (size_t)f[i].edges_offset + f[i].edges_count <= nfe;
    for (k = 0; ok && k < f[i].edges_count; ++k) ok = fe[f[i].edges_offset + k] < ne;
    CHECK(ok, "%s: face %zu malformed", what, i);
    if (!ok) break;
  }
  {
    size_t hidden = 0;
    for (i = 0; i < nb; ++i) {
      int is_hidden = (bi[i].flags & EVD_BALL_HIDDEN) != 0;
      int ok = (size_t)bi[i].faces_offset + bi[i].faces_count <= nbf &&
               (bi[i].flags & ~(EVD_BALL_HIDDEN | EVD_BALL_BOUNDED)) == 0;
      ok = ok && (is_hidden ? bi[i].hidden_by < nballs && bi[i].faces_count == 0
                            : bi[i].hidden_by == EVD_NONE);
      for (k = 0; ok && k < bi[i].faces_count; ++k) {
        uint32_t fi = bf[bi[i].faces_offset + k];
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
  for (i = EVD_OK; i <= EVD_ERR_INVALID_OPTIONS; ++i) {
    const char *m = evd_status_message((evd_status)i);
    CHECK(m != NULL && m[0] != '\0', "evd_status_message(%d)", i);
    printf("  evd_status_message(%-24s) = \"%s\"\n", status_name((evd_status)i), m ? m : "(null)");
  }

  /* options */
  memset(&opts, 0xff, sizeof opts);
  CHECK(evd_options_default(&opts) == EVD_OK && opts.grid_cell == 0.0, "evd_options_default");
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

  /* accessors on NULL */
  {
    const evd_vertex *v;
    const uint32_t *u;
    size_t len;
    evd_counts c;
    CHECK(evd_diagram_vertices(NULL, &v, &len) == EVD_ERR_NULL_POINTER, "vertices(NULL)");
    CHECK(evd_diagram_face_edges(NULL, &u, &len) == EVD_ERR_NULL_POINTER, "face_edges(NULL)");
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
    /* a failure after a success still reports, and a diagram can be rebuilt */
    many[7].r = -1.0;
    expect_build_failure("negative radius (ball 7 of 300)", many, N, NULL, EVD_ERR_NEGATIVE_RADIUS);
  }

  printf("%d checks, %d failed\n", checks, failures);
  return failures ? 1 : 0;
}
