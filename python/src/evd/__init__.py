"""Python bindings of evd: the Euclidean (additively weighted) Voronoi diagram of 3D balls.

Pure Python over the evd shared library, through ctypes::

    import numpy as np, evd
    balls = np.array([[0, 0, 0, 1.0], [4, 0, 0, 1.2], [0, 4, 0, 0.8], [0, 0, 4, 1.0], [3, 3, 3, 1.1]])
    with evd.build(balls) as d:
        print(d.vertices.center, d.vertices.radius)
        print(d.face_edges(0), d.ball_faces(0), d.ball_info.bounded)

The shared library (``libevd.so``; ``libevd.dylib`` on macOS, ``evd.dll`` on Windows) is
loaded on first use, from the first of:

1. the path in the environment variable ``EVD_LIBRARY`` (if set, it must exist: no fallback);
2. the copy bundled into the package when it was installed (``evd/libevd.so``);
3. ``target/release/libevd.so`` of the source tree, when the package is imported from the
   repository's ``python/src`` (e.g. ``PYTHONPATH=python/src``, or an editable install).

`library_path()` says which file was loaded. Arrays are copies: see `Diagram`.
"""

from ._diagram import BallInfo, Counts, Diagram, Edges, Faces, Vertices, build, version
from ._ffi import (
    BALL_BOUNDED,
    BALL_HIDDEN,
    EDGE_CLOSED,
    EDGE_LINE,
    EDGE_RAY,
    EDGE_SEGMENT,
    NONE,
)
from .errors import (
    DegenerateError,
    EvdError,
    InternalError,
    InvalidInputError,
    InvalidOptionsError,
    NegativeRadiusError,
    NonFiniteError,
    NullPointerError,
    TooLargeError,
)

__version__ = "0.1.0"


def library_path():
    """The path of the shared library in use (loads it if it is not loaded yet)."""
    from ._ffi import loaded_path

    return str(loaded_path())


__all__ = [
    "build",
    "version",
    "library_path",
    "Diagram",
    "Counts",
    "Vertices",
    "Edges",
    "Faces",
    "BallInfo",
    "NONE",
    "EDGE_SEGMENT",
    "EDGE_RAY",
    "EDGE_LINE",
    "EDGE_CLOSED",
    "BALL_HIDDEN",
    "BALL_BOUNDED",
    "EvdError",
    "InvalidInputError",
    "NonFiniteError",
    "NegativeRadiusError",
    "InvalidOptionsError",
    "TooLargeError",
    "DegenerateError",
    "InternalError",
    "NullPointerError",
]
