"""ctypes declarations of include/evd.h and the loading of the shared library.

Nothing here is public; see the package docstring for where the library is looked up.
"""

import ctypes
import os
import sys
from pathlib import Path

NONE = 0xFFFF_FFFF  # EVD_NONE

EDGE_SEGMENT = 0
EDGE_RAY = 1
EDGE_LINE = 2
EDGE_CLOSED = 3

BALL_HIDDEN = 1
BALL_BOUNDED = 2
BALL_MERGED = 4

# evd_status
OK = 0
ERR_NULL_POINTER = 1
ERR_NON_FINITE = 2
ERR_NEGATIVE_RADIUS = 3
ERR_TOO_LARGE = 4
ERR_DEGENERATE = 5
ERR_INTERNAL = 6
ERR_INVALID_OPTIONS = 7
ERR_INVALID_ARGUMENT = 8
ERR_CANCELLED = 9  # only with a progress callback, which these bindings never set

c_u32 = ctypes.c_uint32
c_f64 = ctypes.c_double
c_status = ctypes.c_int  # a C enum: int-sized


class Ball(ctypes.Structure):
    _fields_ = [("x", c_f64), ("y", c_f64), ("z", c_f64), ("r", c_f64)]


class Options(ctypes.Structure):
    # progress (a nullable evd_progress_fn) and user_data are left NULL, as
    # evd_options_default writes them: these bindings report no progress.
    _fields_ = [
        ("grid_cell", c_f64),
        ("progress", ctypes.c_void_p),
        ("user_data", ctypes.c_void_p),
        ("merge_within", c_f64),
    ]


class Vertex(ctypes.Structure):
    _fields_ = [
        ("balls", c_u32 * 4),
        ("center", c_f64 * 3),
        ("radius", c_f64),
    ]


class Edge(ctypes.Structure):
    _fields_ = [
        ("gates", c_u32 * 3),
        ("start", c_u32),
        ("end", c_u32),
    ]


class Face(ctypes.Structure):
    _fields_ = [
        ("balls", c_u32 * 2),
    ]


class BallInfo(ctypes.Structure):
    _fields_ = [
        ("flags", c_u32),
        ("hidden_by", c_u32),
    ]


class Counts(ctypes.Structure):
    _fields_ = [
        ("balls", ctypes.c_size_t),
        ("hidden", ctypes.c_size_t),
        ("vertices", ctypes.c_size_t),
        ("edges", ctypes.c_size_t),
        ("faces", ctypes.c_size_t),
        ("components", ctypes.c_size_t),
    ]


# The layouts evd.h promises (x86_64 / aarch64 alike); checked so that a header change that
# this file missed fails at import instead of reading garbage.
_SIZES = {Ball: 32, Options: 16 + 2 * ctypes.sizeof(ctypes.c_void_p), Vertex: 48, Edge: 20, Face: 8, BallInfo: 8}
for _t, _size in _SIZES.items():
    if ctypes.sizeof(_t) != _size:  # pragma: no cover - only on an unexpected ABI
        raise ImportError(f"evd: ctypes layout of {_t.__name__} is {ctypes.sizeof(_t)} bytes, expected {_size}")


def library_name():
    """The file name of the shared library on this platform."""
    if sys.platform == "darwin":
        return "libevd.dylib"
    if sys.platform == "win32":
        return "evd.dll"
    return "libevd.so"


def library_candidates():
    """Where the library is looked for, in order, as (description, path) pairs."""
    here = Path(__file__).resolve().parent
    env = os.environ.get("EVD_LIBRARY")
    out = []
    if env:
        out.append(("EVD_LIBRARY", Path(env)))
    out.append(("bundled", here / library_name()))
    # python/src/evd/_ffi.py -> the repository root is three levels up.
    out.append(("source tree", here.parents[2] / "target" / "release" / library_name()))
    return out


def find_library():
    """The path of the library that `load` would open. Raises OSError if there is none."""
    env = os.environ.get("EVD_LIBRARY")
    if env:
        # An explicit choice is final: no silent fallback to another copy.
        if not Path(env).is_file():
            raise OSError(f"evd: EVD_LIBRARY={env!r} is not a file")
        return Path(env)
    tried = []
    for _, path in library_candidates():
        if path.is_file():
            return path
        tried.append(str(path))
    raise OSError(
        "evd: shared library not found; tried "
        + ", ".join(tried)
        + ". Build it with `cargo build --release --lib -p evd` and set EVD_LIBRARY to its path, "
        "or reinstall the package after building it"
    )


def _declare(lib):
    P = ctypes.POINTER

    def fn(name, restype, *argtypes):
        f = getattr(lib, name)
        f.restype = restype
        f.argtypes = list(argtypes)

    fn("evd_options_default", c_status, P(Options))
    fn("evd_build", c_status, P(Ball), ctypes.c_size_t, P(Options), P(ctypes.c_void_p))
    fn("evd_diagram_free", None, ctypes.c_void_p)
    fn("evd_diagram_counts", c_status, ctypes.c_void_p, P(Counts))
    for name, t in [
        ("evd_diagram_vertices", Vertex),
        ("evd_diagram_vertex_spheres", ctypes.c_uint8),
        ("evd_diagram_unproven_vertices", c_u32),
        ("evd_diagram_edges", Edge),
        ("evd_diagram_faces", Face),
        ("evd_diagram_face_edges", c_u32),
        ("evd_diagram_face_edge_offsets", c_u32),
        ("evd_diagram_balls", BallInfo),
        ("evd_diagram_ball_faces", c_u32),
        ("evd_diagram_ball_face_offsets", c_u32),
    ]:
        fn(name, c_status, ctypes.c_void_p, P(P(t)), P(ctypes.c_size_t))
    fn("evd_diagram_edge_kind", c_status, ctypes.c_void_p, c_u32, P(c_u32))
    fn("evd_last_error", ctypes.c_char_p)
    fn("evd_status_message", ctypes.c_char_p, c_status)
    fn("evd_version", ctypes.c_char_p)
    return lib


_LIB = None
_PATH = None


def lib():
    """The loaded library (loaded on first use)."""
    global _LIB, _PATH
    if _LIB is None:
        path = find_library()
        _LIB = _declare(ctypes.CDLL(str(path)))
        _PATH = path
    return _LIB


def loaded_path():
    """The path of the loaded library (loads it if needed)."""
    lib()
    return _PATH
