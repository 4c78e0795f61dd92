"""Checks of a diagram against the definitions, computed in numpy from the input balls.

Used by the tests on every diagram they build; each assertion is a property that a wrong
diagram (or a wrong copy out of the C arrays) breaks.
"""

import itertools
from collections import Counter

import numpy as np

import evd


def check_diagram(d, balls):
    balls = np.asarray(balls, dtype=float)
    c, r = balls[:, :3], balls[:, 3]
    n = len(balls)
    scale = 1.0 + (np.abs(c).max() + r.max() if n else 0.0)
    counts = d.counts
    v, e, f, info = d.vertices, d.edges, d.faces, d.ball_info

    # Sizes, shapes and dtypes.
    assert counts.balls == n == len(info)
    assert counts.vertices == len(v) and counts.edges == len(e) and counts.faces == len(f)
    assert counts.hidden == int(info.hidden.sum())
    assert v.balls.shape == (len(v), 4) and v.balls.dtype == np.uint32
    assert v.center.shape == (len(v), 3) and v.center.dtype == np.float64
    assert v.sphere.dtype == np.uint8 and v.radius.shape == (len(v),)
    assert e.gates.shape == (len(e), 3) and f.balls.shape == (len(f), 2)

    # Vertices: tangent to their four balls, cleared by every ball, distinct.
    keys = set()
    for i in range(len(v)):
        q = v.balls[i]
        assert np.all(np.diff(q.astype(np.int64)) > 0) and q[-1] < n
        assert v.sphere[i] in (0, 1)
        key = (tuple(int(x) for x in q), int(v.sphere[i]))
        assert key not in keys
        keys.add(key)
        p, t = v.center[i], v.radius[i]
        dist = np.linalg.norm(c - p, axis=1) - r
        tol = 1e-7 * (scale + abs(t))
        np.testing.assert_allclose(dist[q], t, atol=tol, rtol=0)
        assert dist.min() >= t - tol, "a ball reaches into a vertex's sphere"

    # Edges: gates, kinds and ends.
    none = evd.NONE
    for k in range(len(e)):
        g = e.gates[k]
        assert np.all(np.diff(g.astype(np.int64)) > 0) and g[-1] < n
        kind, s, t = int(e.kind[k]), int(e.start[k]), int(e.end[k])
        if kind == evd.EDGE_SEGMENT:
            assert s != none and t != none
        elif kind == evd.EDGE_RAY:
            assert s != none and t == none
        elif kind in (evd.EDGE_LINE, evd.EDGE_CLOSED):
            assert s == none and t == none
        else:
            raise AssertionError(f"edge {k}: kind {kind}")
        for end in (s, t):
            if end != none:
                assert end < len(v) and set(g) <= set(v.balls[end]), "edge end misses its gates"

    # Each vertex ends exactly four edges, one for each triple of its balls.
    incident = [[] for _ in range(len(v))]
    for k in range(len(e)):
        for end in (int(e.start[k]), int(e.end[k])):
            if end != none:
                incident[end].append(tuple(int(x) for x in e.gates[k]))
    for i in range(len(v)):
        expect = Counter(itertools.combinations((int(x) for x in v.balls[i]), 3))
        assert Counter(incident[i]) == expect, f"vertex {i}: incident edges {incident[i]}"

    # Faces: pairs unique, each edge on the faces of its three gate pairs and on no other.
    pairs = [tuple(int(x) for x in f.balls[i]) for i in range(len(f))]
    assert all(a < b < n for a, b in pairs) and len(set(pairs)) == len(pairs)
    face_of = {p: i for i, p in enumerate(pairs)}
    on_faces = [[] for _ in range(len(e))]
    for i in range(len(f)):
        fe = d.face_edges(i)
        assert len(fe) == f.edges_count[i]
        for k in fe:
            on_faces[int(k)].append(i)
    for k in range(len(e)):
        g = [int(x) for x in e.gates[k]]
        expect = sorted(face_of[p] for p in itertools.combinations(g, 2))
        assert sorted(on_faces[k]) == expect, f"edge {k} is on faces {on_faces[k]}"
    # Every pair of a vertex's balls has a face.
    for i in range(len(v)):
        for p in itertools.combinations((int(x) for x in v.balls[i]), 2):
            assert p in face_of

    # Ball-face lists: exactly the faces that contain the ball.
    for b in range(n):
        got = sorted(int(x) for x in d.ball_faces(b))
        assert got == sorted(i for i, p in enumerate(pairs) if b in p)

    # Hidden balls take part in nothing and lie inside the ball named.
    for b in range(n):
        if info.hidden[b]:
            h = int(info.hidden_by[b])
            assert h < n and h != b
            assert np.linalg.norm(c[b] - c[h]) + r[b] <= r[h] + 1e-9 * scale
            assert len(d.ball_faces(b)) == 0
            assert b not in v.balls and b not in e.gates and b not in f.balls
        else:
            assert info.hidden_by[b] == none

    # A region with an edge to infinity is unbounded.
    for k in range(len(e)):
        if e.kind[k] in (evd.EDGE_RAY, evd.EDGE_LINE):
            assert not info.bounded[e.gates[k]].any()

    # Components of the edge graph, by union-find.
    parent = list(range(len(v) + len(e)))

    def root(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for k in range(len(e)):
        node = len(v) + k
        for end in (int(e.start[k]), int(e.end[k])):
            if end != none:
                parent[root(node)] = root(end)
    assert counts.components == len({root(x) for x in range(len(v) + len(e))})
