"""build/close in a loop returns the C diagram's memory."""

import gc
from pathlib import Path

import numpy as np

import evd
from conftest import read_xyzr


def rss_kib():
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def leak_per_build(make, rounds):
    for _ in range(10):  # warm up allocator and caches
        make()
    gc.collect()
    before = rss_kib()
    for _ in range(rounds):
        make()
    gc.collect()
    return (rss_kib() - before) / rounds


def test_build_close_loop_does_not_leak(repo):
    balls = read_xyzr(repo / "data" / "1crn.xyzr")[:100]

    def make():
        d = evd.build(balls)
        _ = d.vertices, d.edges, d.faces, d.ball_info
        d.close()

    # How much one diagram holds, to know what a leak would look like.
    d = evd.build(balls)
    c = d.counts
    held_kib = (56 * c.vertices + 24 * c.edges + 16 * c.faces + 4 * 3 * c.edges + 16 * c.balls
                + 4 * 2 * c.faces) / 1024
    d.close()
    assert held_kib > 20
    per_build = leak_per_build(make, 100)
    assert per_build < 0.1 * held_kib, f"{per_build:.1f} KiB kept per build (diagram: {held_kib:.0f} KiB)"


def test_del_without_close_does_not_leak(repo):
    balls = read_xyzr(repo / "data" / "1crn.xyzr")[:100]

    def make():
        evd.build(balls)  # dropped at once: __del__ frees it

    with evd.build(balls) as d:
        held_kib = (56 * d.counts.vertices + 24 * d.counts.edges) / 1024
    assert leak_per_build(make, 100) < 0.1 * held_kib
