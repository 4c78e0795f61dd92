"""Hidden balls: inside another ball, duplicates, internally tangent."""

import numpy as np

import evd
from bruteforce import hidden_balls, random_balls
from checks import check_diagram
from test_oracle import match_vertices


def test_hidden_balls_match_oracle(rng):
    balls = random_balls(rng, 12)
    # Put a smaller ball inside each of three balls.
    inner = []
    for b in (1, 5, 9):
        c, r = balls[b, :3], balls[b, 3]
        off = rng.normal(size=3)
        off *= 0.3 * r / np.linalg.norm(off)
        inner.append([*(c + off), 0.5 * r])
    balls = np.vstack([balls, inner])
    expect = hidden_balls(balls)
    assert expect[12:].all()
    with evd.build(balls) as d:
        info = d.ball_info
        np.testing.assert_array_equal(info.hidden, expect)
        assert d.counts.hidden == int(expect.sum()) >= 3
        for b in np.flatnonzero(expect):
            assert info.hidden_by[b] != evd.NONE
        match_vertices(d, balls)
        check_diagram(d, balls)


def test_hidden_balls_do_not_change_the_diagram(rng):
    """The diagram with hidden balls added equals the one without them, up to renumbering."""
    base = random_balls(rng, 10)
    base_hidden = hidden_balls(base)
    hosts = np.flatnonzero(~base_hidden)[[1, -2]]
    inner = np.array([[*base[hosts[0], :3], 0.2 * base[hosts[0], 3]], [*base[hosts[1], :3], 0.0]])
    # Hidden balls interleaved: new index of base ball i.
    balls = np.vstack([base[:4], inner[:1], base[4:], inner[1:]])
    new_of_old = np.array([0, 1, 2, 3, 5, 6, 7, 8, 9, 10])
    expect = np.zeros(12, dtype=bool)
    expect[new_of_old] = base_hidden
    expect[[4, 11]] = True
    with evd.build(base) as a, evd.build(balls) as b:
        assert b.ball_info.hidden.tolist() == expect.tolist()
        # hidden_by names *a* containing ball (check_diagram checks containment).
        assert (b.ball_info.hidden_by[[4, 11]] != evd.NONE).all()
        va = {(tuple(int(x) for x in new_of_old[q]), int(s)) for q, s in zip(a.vertices.balls, a.vertices.sphere)}
        vb = {(tuple(int(x) for x in q), int(s)) for q, s in zip(b.vertices.balls, b.vertices.sphere)}
        assert va == vb and len(va) > 0
        assert len(a.edges) == len(b.edges) and len(a.faces) == len(b.faces)
        check_diagram(b, balls)


def test_duplicate_balls():
    balls = np.array([[0, 0, 0, 1.0], [4, 0, 0, 1.2], [0, 4, 0, 0.8], [0, 0, 4, 1.0],
                      [3, 3, 3, 1.1], [4, 0, 0, 1.2]])
    with evd.build(balls) as d:
        info = d.ball_info
        assert info.hidden[[1, 5]].sum() == 1
        assert not info.hidden[[0, 2, 3, 4]].any()
        h = 1 if info.hidden[1] else 5
        assert info.hidden_by[h] == 6 - h
        assert len(d.vertices) == 3
        check_diagram(d, balls)


def test_internally_tangent_ball_is_hidden():
    balls = np.array([[0, 0, 0, 2.0], [1, 0, 0, 1.0], [5, 0, 0, 1.0], [0, 5, 0, 1.0],
                      [0, 0, 5, 1.0], [4, 4, 4, 1.0]])
    with evd.build(balls) as d:
        assert d.ball_info.hidden.tolist() == [False, True, False, False, False, False]
        assert d.ball_info.hidden_by[1] == 0
        check_diagram(d, balls)


def test_copies_merge_on_request():
    """Copies a few units in the last place apart merge into the first by (x, y, z, r)."""
    base = np.array([[0.0, 0.0, 0.0, 1.0], [3.0, 0.0, 0.0, 1.2], [0.0, 3.0, 0.0, 0.8], [0.0, 0.0, 3.0, 1.0],
                     [2.5, 2.5, 2.5, 1.1]])
    copy = base[1].copy()
    copy[0] = np.nextafter(copy[0], -np.inf)
    balls = np.vstack([base, copy])
    with evd.build(balls, merge_within=1e-9) as d:
        info = d.ball_info
        np.testing.assert_array_equal(info.merged, [False, True, False, False, False, False])
        np.testing.assert_array_equal(info.hidden, info.merged)
        assert info.hidden_by[1] == 5
        with evd.build(np.vstack([base[[0, 2, 3, 4]], copy])) as alone:
            assert d.counts.vertices == alone.counts.vertices
    try:
        evd.build(balls, merge_within=-1.0)
    except evd.InvalidOptionsError:
        pass
    else:
        raise AssertionError("a negative merge_within was accepted")


def test_a_refusal_of_copies_names_the_merge_within_that_builds_them():
    """Six copies of one ball a few ulps apart: refused unmerged, with the value that merges them."""
    six = np.array([
        [3.3785860081362733, -1.2911561434821883, -2.9278675832674312, 0.647198222403027],
        [3.3785860081362706, -1.2911561434821888, -2.9278675832674295, 0.6471982224030268],
        [3.3785860081362693, -1.2911561434821879, -2.9278675832674304, 0.647198222403027],
        [3.3785860081362715, -1.2911561434821883, -2.9278675832674277, 0.647198222403027],
        [3.3785860081362706, -1.2911561434821883, -2.9278675832674304, 0.6471982224030273],
        [3.3785860081362706, -1.2911561434821883, -2.9278675832674295, 0.647198222403027],
    ])
    try:
        evd.build(six)
    except evd.DegenerateError as refusal:
        message = str(refusal)
    else:
        raise AssertionError("six copies a few ulps apart built unmerged")
    within = float(message.split("a merge_within of ")[1].split(" ")[0])
    with evd.build(six, merge_within=within) as d:
        assert int(d.ball_info.merged.sum()) == 5
