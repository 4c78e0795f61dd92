/* Builds the Voronoi diagram of five balls with evd and prints what it contains. */
#include <evd.h>

#include <stdio.h>

int main(void) {
  const evd_ball balls[5] = {
      {0.0, 0.0, 0.0, 1.0}, {4.0, 0.0, 0.0, 1.2}, {0.0, 4.0, 0.0, 0.8},
      {0.0, 0.0, 4.0, 1.0}, {3.0, 3.0, 3.0, 1.1},
  };
  evd_diagram *d = NULL;
  evd_status s = evd_build(balls, 5, NULL, &d);
  if (s != EVD_OK) {
    fprintf(stderr, "evd_build: %s (%s)\n", evd_status_message(s), evd_last_error());
    return 1;
  }
  evd_counts c;
  const evd_vertex *v;
  size_t nv;
  if (evd_diagram_counts(d, &c) != EVD_OK || evd_diagram_vertices(d, &v, &nv) != EVD_OK) {
    fprintf(stderr, "evd accessors failed: %s\n", evd_last_error());
    evd_diagram_free(d);
    return 1;
  }
  printf("evd %s: %zu balls, %zu vertices, %zu edges, %zu faces\n", evd_version(), c.balls,
         c.vertices, c.edges, c.faces);
  for (size_t i = 0; i < nv; ++i)
    printf("  vertex %zu: balls %u %u %u %u, centre (%.4f, %.4f, %.4f), radius %.4f\n", i,
           v[i].balls[0], v[i].balls[1], v[i].balls[2], v[i].balls[3], v[i].center[0],
           v[i].center[1], v[i].center[2], v[i].radius);
  evd_diagram_free(d);
  return c.vertices >= 2 ? 0 : 1;
}
