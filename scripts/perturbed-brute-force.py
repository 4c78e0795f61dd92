#!/usr/bin/env python3
"""Brute-force Voronoi vertices of balls under the symbolic perturbation of the radii.

The oracle for small tied inputs (tests/double_root.rs): every radius r_i is grown by
eps * w_i, with w_i = STEP**k for the k-th ball in the lexicographic order of (x, y, z, r)
(README, "Exact ties"), and the vertices of the grown balls are found by trying every
quadruple and every other ball, in high-precision arithmetic. With eps far below every other scale
the tied vertices come apart and each is an ordinary vertex of the grown balls (eps and the
precision are set from the number of balls, so that even the last ball's growth decides
before second-order terms do). Hidden balls (inside another, internal tangency included) are
left out first, as the library leaves them out unperturbed. Roots beyond
1e20 are roots at infinity that the perturbation made finite, and are left out, as the library
leaves them out. Quadratic in nothing: use it on a few dozen balls at most.

Usage: python3 scripts/perturbed-brute-force.py BALLS.xyzr
Prints one line per vertex, `i j k l x y z r`, sorted. Needs mpmath.
"""
import itertools
import sys
from fractions import Fraction

from mpmath import lu_solve, matrix, mp, mpf, sqrt

STEP_DIGITS = 6
FAR = 1e20


def read_balls(path):
    """The balls with their radii grown. The last ball's growth, eps * STEP**(n - 1), must stay
    far above eps**2, the order the library's first-order decisions leave out, so eps shrinks
    and the precision grows with the number of balls."""
    global EPS
    rows = [line.split() for line in open(path) if line.strip() and not line.lstrip().startswith("#")]
    raw = [tuple(float(v) for v in row[:4]) for row in rows]
    eps_digits = STEP_DIGITS * len(raw) + 30
    mp.dps = 2 * eps_digits + 60
    EPS = mpf(10) ** -eps_digits
    step = mpf(10) ** -STEP_DIGITS
    order = sorted(range(len(raw)), key=lambda i: raw[i])
    weight = {i: step ** rank for rank, i in enumerate(order)}
    return {i: (mpf(x), mpf(y), mpf(z), mpf(r) + EPS * weight[i]) for i, (x, y, z, r) in enumerate(raw) if i not in hidden(raw)}


def hidden(raw):
    """The balls the library hides before it perturbs anything (README, "Hidden balls"): those
    inside another, internal tangency included, decided exactly on the doubles; of identical
    balls all but the first."""
    exact = [tuple(Fraction(v) for v in b) for b in raw]

    def contains(j, i):
        reach = exact[j][3] - exact[i][3]
        return reach >= 0 and sum((exact[i][k] - exact[j][k]) ** 2 for k in range(3)) <= reach * reach

    return {i for i in range(len(raw)) for j in range(len(raw))
            if j != i and contains(j, i) and not (exact[i] == exact[j] and i < j)}


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def tangent_spheres(balls, quad):
    """The external tangent spheres (x, y, z, rho) of four balls: the line of (p, rho) that
    makes the four tangencies' differences hold, then the quadratic of the first on it."""
    b0 = balls[quad[0]]
    rows, rhs = [], []
    for i in quad[1:]:
        b = balls[i]
        rows.append([-2 * (b0[k] - b[k]) for k in range(3)] + [-2 * (b0[3] - b[3])])
        rhs.append(b0[3] ** 2 - b[3] ** 2 - sum(b0[k] ** 2 - b[k] ** 2 for k in range(3)))
    direction = [(-1) ** c * det3([[r[j] for j in range(4) if j != c] for r in rows]) for c in range(4)]
    size = max(abs(x) for x in direction)
    if size == 0:
        return []
    # Normalised: the growths make some of these minors as small as eps times a weight, and
    # only their ratios matter.
    n = [x / size for x in direction]
    pivot = max(range(4), key=lambda c: abs(n[c]))
    cols = [j for j in range(4) if j != pivot]
    solved = lu_solve(matrix([[r[j] for j in cols] for r in rows]), matrix(rhs))
    base = [mpf(0)] * 4
    for t, j in enumerate(cols):
        base[j] = solved[t]
    d = [base[k] - b0[k] for k in range(3)] + [base[3] + b0[3]]
    a = sum(n[k] ** 2 for k in range(3)) - n[3] ** 2
    b = 2 * (sum(d[k] * n[k] for k in range(3)) - d[3] * n[3])
    c = sum(d[k] ** 2 for k in range(3)) - d[3] ** 2
    # The stable roots q / a and c / q: a is as small as the growths where the radii are equal,
    # and then one root is finite and the other far out (beyond FAR).
    disc = b * b - 4 * a * c
    if disc < 0 or (a == 0 and b == 0):
        return []
    q = -(b + (1 if b >= 0 else -1) * sqrt(disc)) / 2
    params = ([c / q] if q != 0 else []) + ([q / a] if a != 0 else [])
    out = []
    for s in params:
        p = [base[k] + s * n[k] for k in range(4)]
        external = all(p[3] + balls[i][3] >= 0 for i in quad)
        if external and max(abs(x) for x in p) < FAR:
            out.append(p)
    return out


def is_empty(balls, quad, p):
    for j, b in balls.items():
        if j not in quad and sqrt(sum((p[k] - b[k]) ** 2 for k in range(3))) - b[3] - p[3] <= 0:
            return False
    return True


def main():
    balls = read_balls(sys.argv[1])
    vertices = [(quad, p) for quad in itertools.combinations(sorted(balls), 4)
                for p in tangent_spheres(balls, quad) if is_empty(balls, quad, p)]
    for quad, p in sorted(vertices, key=lambda v: (v[0], [float(x) for x in v[1]])):
        print(*quad, *("%.9e" % float(x) for x in p))


if __name__ == "__main__":
    main()
