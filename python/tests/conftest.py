import os
from pathlib import Path

import numpy as np
import pytest

# python/tests/ -> the repository root.
REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def repo():
    return REPO


@pytest.fixture
def rng():
    return np.random.default_rng(20240611)


def read_xyzr(path):
    """Balls `x y z r` per line, `#` comments and blank lines skipped (the README's format)."""
    rows = []
    for line in Path(path).read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            rows.append([float(x) for x in line.split()])
    return np.array(rows, dtype=float).reshape(-1, 4)
