/* Reads balls (`x y z r` per line) from a file, builds their Voronoi diagram with evd, computes
 * the contact areas with a 1.4 A probe and prints the 10 largest as `i j area` (0-based ball
 * indices in file order), largest first.
 *
 *   contacts [file.xyzr]      (default: the repository's data/1crn.xyzr) */
#include <evd.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef EVD_DEFAULT_XYZR
#define EVD_DEFAULT_XYZR "data/1crn.xyzr"
#endif

#define PROBE 1.4
#define MAX_EDGE_LENGTH 0.5
#define TOP 10

/* Reads the balls of `path` into a malloc'ed array; returns NULL on failure. Blank lines and
 * lines starting with '#' are skipped. */
static evd_ball *read_xyzr(const char *path, size_t *n) {
  FILE *f = fopen(path, "r");
  if (!f) {
    perror(path);
    return NULL;
  }
  size_t cap = 256, len = 0;
  evd_ball *balls = malloc(cap * sizeof *balls);
  char line[512];
  size_t lineno = 0;
  while (balls && fgets(line, sizeof line, f)) {
    ++lineno;
    const char *s = line + strspn(line, " \t\r\n");
    if (*s == '\0' || *s == '#') continue;
    evd_ball b;
    if (sscanf(s, "%lf %lf %lf %lf", &b.x, &b.y, &b.z, &b.r) != 4) {
      fprintf(stderr, "%s:%zu: expected `x y z r`\n", path, lineno);
      free(balls);
      balls = NULL;
      break;
    }
    if (len == cap) {
      evd_ball *grown = realloc(balls, 2 * cap * sizeof *balls);
      if (!grown) {
        free(balls);
        balls = NULL;
        break;
      }
      balls = grown;
      cap *= 2;
    }
    balls[len++] = b;
  }
  fclose(f);
  *n = len;
  return balls;
}

static int by_area_desc(const void *x, const void *y) {
  const evd_contact *a = x, *b = y;
  if (a->area != b->area) return a->area < b->area ? 1 : -1;
  if (a->a != b->a) return a->a < b->a ? -1 : 1;
  return a->b < b->b ? -1 : (a->b > b->b);
}

int main(int argc, char **argv) {
  const char *path = argc > 1 ? argv[1] : EVD_DEFAULT_XYZR;
  size_t n = 0;
  evd_ball *balls = read_xyzr(path, &n);
  if (!balls) return 1;

  evd_diagram *d = NULL;
  evd_status s = evd_build(balls, n, NULL, &d);
  free(balls); /* evd copied them */
  if (s != EVD_OK) {
    fprintf(stderr, "evd_build: %s (%s)\n", evd_status_message(s), evd_last_error());
    return 1;
  }
  evd_contacts *c = NULL;
  s = evd_contacts_build(d, PROBE, MAX_EDGE_LENGTH, &c);
  if (s != EVD_OK) {
    fprintf(stderr, "evd_contacts_build: %s (%s)\n", evd_status_message(s), evd_last_error());
    evd_diagram_free(d);
    return 1;
  }
  const evd_contact *pairs; /* borrowed from c */
  size_t count;
  if (evd_contacts_pairs(c, &pairs, &count) != EVD_OK) {
    fprintf(stderr, "evd_contacts_pairs: %s\n", evd_last_error());
    evd_contacts_free(c);
    evd_diagram_free(d);
    return 1;
  }
  /* The borrowed array must not be modified: sort a copy. */
  evd_contact *sorted = malloc((count ? count : 1) * sizeof *sorted);
  int rc = 1;
  if (sorted) {
    if (count) memcpy(sorted, pairs, count * sizeof *sorted);
    qsort(sorted, count, sizeof *sorted, by_area_desc);
    for (size_t k = 0; k < count && k < TOP; ++k)
      printf("%u %u %.4f\n", sorted[k].a, sorted[k].b, sorted[k].area);
    fprintf(stderr, "%s: %zu balls, %zu contacts (probe %.1f)\n", path, n, count, PROBE);
    rc = count >= TOP ? 0 : 1;
    free(sorted);
  }
  evd_contacts_free(c);
  evd_diagram_free(d);
  return rc;
}
