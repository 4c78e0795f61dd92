"""evd against the brute-force oracle (bruteforce.py) on small random sets."""

from types import SimpleNamespace

import numpy as np
import pytest

import evd
from bruteforce import hidden_balls, random_balls, unbounded_by_directions, voronoi_vertices
from checks import check_diagram


def match_vertices(d, balls):
    """Asserts that evd's vertices are the oracle's: every sure vertex found (centre and radius),
    nothing found that the oracle does not have at least as an unsure candidate."""
    sure, unsure = voronoi_vertices(balls)
    v = d.vertices
    got = {}
    for i in range(len(v)):
        got.setdefault(tuple(int(x) for x in v.balls[i]), []).append(i)
    scale = 1.0 + np.abs(balls).max()

    def close(i, p, t):
        tol = 1e-6 * (scale + abs(t))
        return np.linalg.norm(v.center[i] - p) <= tol and abs(v.radius[i] - t) <= tol

    used = set()
    for quad, p, t in sure:
        hits = [i for i in got.get(quad, []) if close(i, p, t) and i not in used]
        assert hits, f"oracle vertex {quad} at {p} r={t} missing from evd"
        used.add(hits[0])
    for i in range(len(v)):
        if i in used:
            continue
        quad = tuple(int(x) for x in v.balls[i])
        ok = any(q == quad and close(i, p, t) for q, p, t in unsure)
        assert ok, f"evd vertex {quad} at {v.center[i]} r={v.radius[i]} is not an oracle vertex"
    return len(sure), len(unsure)


CASES = [(seed, n) for seed in range(12) for n in (5, 7, 10, 14)]


@pytest.mark.parametrize("seed,n", CASES)
def test_random_sets_match_oracle(seed, n):
    balls = random_balls(np.random.default_rng(1000 + seed), n)
    with evd.build(balls) as d:
        n_sure, _ = match_vertices(d, balls)
        assert len(d.vertices) >= n_sure
        check_diagram(d, balls)
        info = d.ball_info
        for b in unbounded_by_directions(balls):
            assert not info.bounded[b], f"ball {b} wins a direction but is 'bounded'"


@pytest.mark.parametrize("seed", range(6))
def test_points_and_spread_radii(seed):
    """Radii from 0 (points) to 2.5, in a tighter cube: many overlaps, some negative radii."""
    rng = np.random.default_rng(2000 + seed)
    balls = random_balls(rng, 12, side=5.0, rmin=0.0, rmax=2.5)
    balls[rng.random(12) < 0.25, 3] = 0.0
    with evd.build(balls) as d:
        match_vertices(d, balls)
        check_diagram(d, balls)


def test_oracle_is_not_vacuous():
    """The oracle finds vertices, and altered copies of evd's answer fail the comparison."""
    balls = random_balls(np.random.default_rng(7), 10)
    sure, _ = voronoi_vertices(balls)
    assert len(sure) >= 10
    with evd.build(balls) as d:
        v = d.vertices
        assert len(v) == len(sure)
    match_vertices(SimpleNamespace(vertices=v), balls)

    def altered(keep=slice(None), shift=0.0, radius=0.0):
        centre = v.center.copy()
        centre[0, 1] += shift
        r = v.radius.copy()
        r[0] += radius
        return SimpleNamespace(vertices=evd.Vertices(v.balls[keep], v.sphere[keep], centre[keep], r[keep]))

    for fake in (altered(keep=slice(1, None)), altered(shift=1e-3), altered(radius=1e-3)):
        with pytest.raises(AssertionError):
            match_vertices(fake, balls)


def test_five_ball_example():
    """The README's five balls: three vertices, every ball unbounded, one component."""
    balls = [[0, 0, 0, 1.0], [4, 0, 0, 1.2], [0, 4, 0, 0.8], [0, 0, 4, 1.0], [3, 3, 3, 1.1]]
    with evd.build(balls) as d:
        assert len(d.vertices) == 3
        assert d.components == 1
        assert not d.ball_info.bounded.any()
        assert {tuple(q) for q in d.vertices.balls.tolist()} == {(0, 1, 2, 4), (0, 1, 3, 4), (0, 2, 3, 4)}
        match_vertices(d, np.array(balls))
        check_diagram(d, balls)


def test_bounded_centre_ball():
    """A small ball in the middle of a shell of balls has a bounded region."""
    dirs = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1],
                     [1, 1, 1], [-1, -1, 1], [1, -1, -1], [-1, 1, -1]], dtype=float)
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    shell = np.column_stack([4.0 * dirs * np.linspace(1.0, 1.05, len(dirs))[:, None],
                             np.linspace(1.0, 1.3, len(dirs))])
    balls = np.vstack([[[0.1, -0.05, 0.02, 0.7]], shell])
    with evd.build(balls) as d:
        assert d.ball_info.bounded[0]
        assert not d.ball_info.bounded[1:].all()
        match_vertices(d, balls)
        check_diagram(d, balls)
