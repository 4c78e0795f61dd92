"""The Python surface: copies, lifetime, adjacency accessors, version, library lookup."""

import gc
import re
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import evd

BALLS = np.array([[0, 0, 0, 1.0], [4, 0, 0, 1.2], [0, 4, 0, 0.8], [0, 0, 4, 1.0], [3, 3, 3, 1.1]])


def test_version_is_the_crate_version(repo):
    text = (repo / "Cargo.toml").read_text()
    package = text[text.index("[package]"):]
    crate_version = re.search(r'^version\s*=\s*"([^"]+)"', package, re.M).group(1)
    assert evd.version() == crate_version
    assert evd.__version__ == crate_version


def test_arrays_are_read_only_copies_that_outlive_close():
    d = evd.build(BALLS)
    v, e, f, info = d.vertices, d.edges, d.faces, d.ball_info
    fe0, bf0 = d.face_edges(0), d.ball_faces(0)
    assert d.vertices is v  # cached
    d.close()
    assert d.closed
    for a in (v.balls, v.sphere, v.center, v.radius, e.gates, e.kind, f.balls, f.edge_list,
              info.hidden, info.face_list):
        assert a.flags.owndata or a.base is not None and a.base.flags.owndata
        assert not a.flags.writeable
        with pytest.raises(ValueError):
            a[...] = 0
    # Still readable after the C diagram is gone; the allocator may reuse its memory.
    junk = [evd.build(BALLS + 10) for _ in range(5)]
    assert len(v) == 3 and sorted(v.balls[:, 0].tolist()) == [0, 0, 0]
    np.testing.assert_allclose(np.linalg.norm(BALLS[v.balls[0], :3] - v.center[0], axis=1)
                               - BALLS[v.balls[0], 3], v.radius[0], atol=1e-9)
    assert len(fe0) == f.edges_count[0] and len(bf0) == info.faces_count[0]
    assert d.face_edges(0).tolist() == fe0.tolist()  # cached faces survive close
    for j in junk:
        j.close()


def test_closed_diagram_refuses_unread_arrays():
    d = evd.build(BALLS)
    _ = d.vertices
    d.close()
    d.close()  # idempotent
    assert len(d.vertices) == 3
    for name in ("edges", "faces", "ball_info"):
        with pytest.raises(ValueError, match="closed"):
            getattr(d, name)
    with pytest.raises(ValueError):
        d.ball_faces(0)
    assert d.counts.vertices == 3  # counts are read at build time
    assert "closed" in repr(d)


def test_context_manager_closes_even_on_error():
    with pytest.raises(RuntimeError):
        with evd.build(BALLS) as d:
            assert not d.closed
            raise RuntimeError("boom")
    assert d.closed


def test_diagram_cannot_be_made_directly():
    with pytest.raises(TypeError):
        evd.Diagram()


def test_adjacency_accessors():
    with evd.build(BALLS) as d:
        f = d.faces
        for i in range(len(f)):
            fe = d.face_edges(i)
            o, n = int(f.edges_offset[i]), int(f.edges_count[i])
            assert fe.tolist() == f.edge_list[o : o + n].tolist()
        assert sum(len(d.ball_faces(b)) for b in range(5)) == 2 * len(f)
        for bad in (-1, len(f), 10**9):
            with pytest.raises(IndexError):
                d.face_edges(bad)
        with pytest.raises(IndexError):
            d.ball_faces(5)
        with pytest.raises(TypeError):
            d.ball_faces(1.5)
        assert d.ball_faces(np.int64(2)).tolist() == d.ball_faces(2).tolist()


def test_counts_and_repr():
    with evd.build(BALLS) as d:
        c = d.counts
        assert (c.balls, c.hidden, c.vertices) == (5, 0, 3)
        assert c.edges == len(d.edges) and c.faces == len(d.faces) and d.components == c.components
        assert repr(d).startswith("<evd.Diagram balls=5 hidden=0 vertices=3")


def test_unproven_vertices_are_an_empty_index_array_on_general_input():
    with evd.build(BALLS) as d:
        u = d.unproven_vertices
        assert u.dtype == np.uint32 and u.shape == (0,)
        assert not u.flags.writeable


def test_edge_kinds_exposed():
    assert (evd.EDGE_SEGMENT, evd.EDGE_RAY, evd.EDGE_LINE, evd.EDGE_CLOSED) == (0, 1, 2, 3)
    assert evd.NONE == 2**32 - 1
    with evd.build(BALLS) as d:
        kinds = d.edges.kind
        assert set(kinds.tolist()) <= {0, 1, 2, 3}
        # The README example: 3 vertices joined by 3 segments, and 6 rays.
        assert (kinds == evd.EDGE_SEGMENT).sum() == 3 and (kinds == evd.EDGE_RAY).sum() == 6
    # The paper's big brothers: a small ball between two big ones, one closed edge.
    with evd.build([[-10.5, 0, 0, 10], [10.5, 0, 0, 10], [0, 0.3, 0, 1]]) as d:
        assert d.edges.kind.tolist() == [evd.EDGE_CLOSED]
    # Three balls and nothing else: one edge without vertices, unbounded both ways.
    with evd.build([[0, 0, 0, 1], [4, 0.5, 0, 1], [1, 3.7, 0.4, 1]]) as d:
        assert d.edges.kind.tolist() == [evd.EDGE_LINE]


def run_python(code, **env):
    full = dict(os.environ)
    full.update(env)
    return subprocess.run([sys.executable, "-c", code], env=full, capture_output=True, text=True)


def test_evd_library_env_is_used_and_final(tmp_path):
    path = evd.library_path()
    r = run_python("import evd; print(evd.library_path()); print(evd.version())", EVD_LIBRARY=path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == [path, evd.version()]
    missing = tmp_path / "nope.so"
    r = run_python("import evd; evd.version()", EVD_LIBRARY=str(missing))
    assert r.returncode != 0 and "EVD_LIBRARY" in r.stderr and "is not a file" in r.stderr


def test_lookup_order_without_env():
    from evd import _ffi

    env = {k: v for k, v in os.environ.items() if k != "EVD_LIBRARY"}
    r = subprocess.run([sys.executable, "-c", "import evd; print(evd.library_path())"],
                       env=env, capture_output=True, text=True)
    cands = [p for name, p in _ffi.library_candidates() if name != "EVD_LIBRARY"]
    existing = [str(p) for p in cands if p.is_file()]
    if existing:
        assert r.returncode == 0, r.stderr
        assert r.stdout.strip() == existing[0]
    else:
        assert r.returncode != 0 and "not found" in r.stderr
    if os.environ.get("EVD_EXPECT_BUNDLED") == "1":
        bundled = Path(evd.__file__).parent / _ffi.library_name()
        assert bundled.is_file() and r.stdout.strip() == str(bundled)


def test_del_frees_without_close():
    d = evd.build(BALLS)
    handle = d._handle
    assert handle.value
    del d
    gc.collect()  # no crash, no double free; the memory test checks that nothing leaks
