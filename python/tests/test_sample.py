"""The bundled sample data/1crn.xyzr: the Python diagram equals the CLI's `evd stats`."""

import json
import os
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

import evd
from checks import check_diagram
from conftest import read_xyzr


def cli_path(repo):
    env = os.environ.get("EVD_CLI")
    if env:
        return Path(env)
    return repo / "target" / "release" / "evd"


def test_1crn_matches_cli_stats(repo):
    cli = cli_path(repo)
    if not cli.is_file():
        pytest.skip(f"no evd CLI at {cli}: build it (cargo build --release --bin evd) or set EVD_CLI")
    sample = repo / "data" / "1crn.xyzr"
    out = subprocess.run([str(cli), "stats", str(sample)], capture_output=True, text=True, check=True)
    stats = json.loads(out.stdout)
    balls = read_xyzr(sample)
    assert stats["balls"] == len(balls) == 327
    t0 = time.perf_counter()
    with evd.build(balls) as d:
        seconds = time.perf_counter() - t0
        assert len(d.vertices) == stats["vertices"] > 0
        assert len(d.edges) == stats["edges"]
        assert len(d.faces) == stats["faces"]
        assert d.counts.hidden == stats["hidden"]
        assert d.components == stats["components"]
        k = d.edges.kind
        assert (k == evd.EDGE_SEGMENT).sum() == stats["edges_segment"]
        assert (k == evd.EDGE_RAY).sum() == stats["edges_ray"]
        assert (k == evd.EDGE_LINE).sum() == stats["edges_line"]
        assert (k == evd.EDGE_CLOSED).sum() == stats["edges_closed"]
        info = d.ball_info
        assert int((info.bounded & ~info.hidden).sum()) == stats["bounded_regions"]
        assert seconds < 30


def test_1crn_structure(repo):
    balls = read_xyzr(repo / "data" / "1crn.xyzr")
    with evd.build(balls) as d:
        check_diagram(d, balls)
        # A protein: most atoms are buried, so most regions are bounded.
        assert d.ball_info.bounded.mean() > 0.3
