"""An independent brute-force oracle in plain numpy: no evd code or data is used here.

Distance from a point p to a ball (c, r) is |p - c| - r. A Voronoi vertex is the centre p of a
sphere of signed radius t tangent to four balls, |p - c_i| - r_i = t (i = 1..4), that no other
ball reaches into: |p - c_j| - r_j >= t for every j. A ball inside another (|c_i - c_j| + r_i
<= r_j) has an empty region and takes part in nothing.
"""

import itertools

import numpy as np


def hidden_balls(balls, tol=1e-12):
    """Boolean mask of the balls that lie inside another ball.

    Of two identical balls exactly one is marked (the later one), as one of them must keep
    the region.
    """
    c, r = balls[:, :3], balls[:, 3]
    n = len(balls)
    out = np.zeros(n, dtype=bool)
    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            inside = np.linalg.norm(c[i] - c[j]) + r[i] <= r[j] + tol
            same = np.allclose(balls[i], balls[j], rtol=0, atol=tol)
            if inside and (not same or j < i):
                out[i] = True
                break
    return out


def tangent_spheres(c, r, newton_steps=3):
    """All spheres (centre p, signed radius t) with |p - c_i| - r_i = t for the four balls.

    Subtracting the squared equation of ball 0 from the others leaves a linear system
    A p + B t = rhs (3 equations), so p = u + w t, and ball 0's equation becomes a quadratic in
    t. A root is kept when r_i + t >= 0 for all i (a distance is never negative). Each root is
    polished by a few Newton steps on the unsquared equations. Returns a list of (p, t); empty
    when the centres are (nearly) coplanar.
    """
    c = np.asarray(c, dtype=float)
    r = np.asarray(r, dtype=float)
    A = 2.0 * (c[1:] - c[0])
    B = 2.0 * (r[1:] - r[0])
    rhs = (c[1:] ** 2).sum(axis=1) - (c[0] ** 2).sum() - (r[1:] ** 2 - r[0] ** 2)
    if abs(np.linalg.det(A)) < 1e-12 * np.abs(A).max() ** 3:
        return []
    u = np.linalg.solve(A, rhs)
    w = -np.linalg.solve(A, B)
    d = u - c[0]
    qa = w @ w - 1.0
    qb = 2.0 * (d @ w - r[0])
    qc = d @ d - r[0] ** 2
    if abs(qa) < 1e-14:
        roots = [] if qb == 0 else [-qc / qb]
    else:
        disc = qb * qb - 4.0 * qa * qc
        if disc < 0:
            return []
        s = np.sqrt(disc)
        # The numerically stable pair of quadratic roots.
        q = -0.5 * (qb + np.copysign(s, qb))
        roots = [q / qa, qc / q] if q != 0 else [0.0]
    out = []
    scale = 1.0 + np.abs(c).max() + r.max()
    for t in roots:
        if np.min(r + t) < -1e-9 * scale:
            continue
        p = u + w * t
        x = np.append(p, t)
        for _ in range(newton_steps):
            diff = x[:3] - c
            dist = np.linalg.norm(diff, axis=1)
            if np.any(dist == 0):
                break
            f = dist - r - x[3]
            J = np.hstack([diff / dist[:, None], -np.ones((4, 1))])
            try:
                x = x - np.linalg.solve(J, f)
            except np.linalg.LinAlgError:
                break
        out.append((x[:3], float(x[3])))
    return out


def voronoi_vertices(balls, tol=1e-9):
    """The vertices of the diagram of ``balls`` (an (n, 4) array), by trying every quadruple.

    Returns (sure, unsure): lists of (quad, centre, radius), quad a sorted tuple of 4 indices.
    ``sure`` holds the tangent spheres that every other ball clears by more than ``tol`` (scaled):
    vertices. ``unsure`` holds those that some ball touches within ``tol``: too close to call,
    the diagram may have them or not. A sphere that a ball clearly reaches into is no vertex.
    """
    balls = np.asarray(balls, dtype=float)
    c, r = balls[:, :3], balls[:, 3]
    visible = np.flatnonzero(~hidden_balls(balls))
    scale = 1.0 + np.abs(c).max() + r.max()
    sure, unsure = [], []
    for quad in itertools.combinations(visible, 4):
        quad = tuple(int(i) for i in quad)
        idx = list(quad)
        for p, t in tangent_spheres(c[idx], r[idx]):
            others = np.setdiff1d(np.arange(len(balls)), idx)
            gap = np.linalg.norm(c[others] - p, axis=1) - r[others] - t
            m = gap.min() if len(gap) else np.inf
            eps = tol * (scale + abs(t))
            if m > eps:
                sure.append((quad, p, t))
            elif m > -eps:
                unsure.append((quad, p, t))
    return sure, unsure


def unbounded_by_directions(balls, n_dirs=4000):
    """Balls whose region is certainly unbounded: far out along direction u the nearest ball is
    the one maximising c . u + r, so each ball that wins some sampled direction (by a clear
    margin) has an unbounded region. Hidden balls never win."""
    balls = np.asarray(balls, dtype=float)
    c, r = balls[:, :3], balls[:, 3]
    k = np.arange(n_dirs) + 0.5
    phi = np.arccos(1 - 2 * k / n_dirs)
    theta = np.pi * (1 + 5**0.5) * k
    u = np.stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)], axis=1)
    score = u @ c.T + r[None, :]  # (dirs, balls)
    order = np.argsort(score, axis=1)
    best, second = order[:, -1], order[:, -2]
    rows = np.arange(n_dirs)
    margin = score[rows, best] - score[rows, second]
    return set(int(b) for b in best[margin > 1e-6])


def random_balls(rng, n, side=None, rmin=0.5, rmax=1.5):
    """n random balls in a cube (side chosen so that balls overlap moderately)."""
    if side is None:
        side = 2.2 * n ** (1 / 3) + 1.0
    centres = rng.uniform(0.0, side, size=(n, 3))
    radii = rng.uniform(rmin, rmax, size=n)
    return np.column_stack([centres, radii])
