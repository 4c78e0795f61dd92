"""`build` and `Diagram`: the diagram as numpy arrays copied out of the C library."""

import ctypes
import operator
import threading
from dataclasses import dataclass

import numpy as np

from . import _ffi
from .errors import check


@dataclass(frozen=True)
class Counts:
    """Sizes of a diagram (``evd_counts``)."""

    balls: int
    hidden: int
    vertices: int
    edges: int
    faces: int
    components: int


@dataclass(frozen=True, eq=False)
class Vertices:
    """The Voronoi vertices, one row per vertex (m of them).

    - ``balls``  (m, 4) uint32: the four tangent balls, ascending input indices
    - ``sphere`` (m,) uint8: 0 or 1, which of the two tangent spheres of these balls this is
    - ``center`` (m, 3) float64: centre of the tangent sphere
    - ``radius`` (m,) float64: its signed radius (negative where the balls overlap deeply)
    """

    balls: np.ndarray
    sphere: np.ndarray
    center: np.ndarray
    radius: np.ndarray

    def __len__(self):
        return len(self.radius)


@dataclass(frozen=True, eq=False)
class Edges:
    """The Voronoi edges, one row per edge (k of them).

    - ``gates`` (k, 3) uint32: the three gate balls, ascending
    - ``start``, ``end`` (k,) uint32: vertex indices, `NONE` where absent
    - ``kind``  (k,) uint8: `EDGE_SEGMENT`, `EDGE_RAY`, `EDGE_LINE` or `EDGE_CLOSED`
    """

    gates: np.ndarray
    start: np.ndarray
    end: np.ndarray
    kind: np.ndarray

    def __len__(self):
        return len(self.kind)


@dataclass(frozen=True, eq=False)
class Faces:
    """The Voronoi faces, one row per face (f of them).

    - ``balls`` (f, 2) uint32: the two balls, ascending
    - ``edges_offset``, ``edges_count`` (f,) uint32: face i's edges are
      ``edge_list[edges_offset[i] : edges_offset[i] + edges_count[i]]``
    - ``edge_list`` uint32: the flat face-edge list (edge indices)
    """

    balls: np.ndarray
    edges_offset: np.ndarray
    edges_count: np.ndarray
    edge_list: np.ndarray

    def __len__(self):
        return len(self.edges_count)


@dataclass(frozen=True, eq=False)
class BallInfo:
    """What the diagram says about each input ball (n rows, input order).

    - ``hidden``    (n,) bool: the ball lies inside another one, or was merged into one;
      its region is empty
    - ``hidden_by`` (n,) uint32: a ball containing it (or that it was merged into), or `NONE`
    - ``merged``    (n,) bool: hidden because merged (``build(..., merge_within=...)``)
    - ``bounded``   (n,) bool: its region is bounded
    - ``faces_offset``, ``faces_count`` (n,) uint32: ball b's faces are
      ``face_list[faces_offset[b] : faces_offset[b] + faces_count[b]]``
    - ``face_list`` uint32: the flat ball-face list (face indices)
    """

    hidden: np.ndarray
    hidden_by: np.ndarray
    merged: np.ndarray
    bounded: np.ndarray
    faces_offset: np.ndarray
    faces_count: np.ndarray
    face_list: np.ndarray

    def __len__(self):
        return len(self.hidden)


def _frozen(a):
    """A C-contiguous copy of ``a`` that owns its memory and is read-only."""
    out = np.array(a, copy=True, order="C")
    out.setflags(write=False)
    return out


def _as_balls(balls):
    a = np.asarray(balls, dtype=np.float64)
    if a.ndim != 2 or a.shape[1] != 4:
        raise ValueError(f"balls must have shape (n, 4) (x, y, z, r per row), got {a.shape}")
    return np.ascontiguousarray(a)


def build(balls, *, grid_cell=0.0, merge_within=0.0):
    """Builds the Euclidean Voronoi diagram of ``balls``.

    ``balls`` is array-like of shape (n, 4): one ball ``x, y, z, r`` per row (converted to
    float64; n = 0 gives an empty diagram). ``grid_cell`` is the edge length of a spatial-grid
    cell, 0 (the default) for automatic. Balls whose centres lie within ``merge_within`` of
    each other and whose radii differ by no more than it are merged: the first in the order of
    (x, y, z, r) is kept, the others are hidden, ``merged`` in `BallInfo`, with ``hidden_by``
    the ball kept (for copies a few units in the last place apart; 0, the default, merges
    nothing). The build runs without the GIL.

    Raises `ValueError` for a wrong shape, else an `EvdError` subclass for what the library
    rejects: `NonFiniteError`, `NegativeRadiusError`, `InvalidOptionsError`, `TooLargeError`,
    `DegenerateError`, `InternalError`.
    """
    a = _as_balls(balls)
    lib = _ffi.lib()
    opts = _ffi.Options()
    check(lib.evd_options_default(ctypes.byref(opts)))
    opts.grid_cell = float(grid_cell)
    opts.merge_within = float(merge_within)
    ptr = a.ctypes.data_as(ctypes.POINTER(_ffi.Ball)) if len(a) else None
    handle = ctypes.c_void_p()
    check(lib.evd_build(ptr, len(a), ctypes.byref(opts), ctypes.byref(handle)))
    return Diagram._from_handle(handle)


class Diagram:
    """A built diagram.

    It owns a C ``evd_diagram``. Its arrays (`vertices`, `edges`, `faces`, `ball_info`) are
    copied out of the C arrays into numpy arrays on first access, then cached; they are
    read-only and own their memory, so they stay valid after the diagram is closed. `close()`
    frees the C diagram (idempotent); a ``with`` block closes it at its end, and ``__del__``
    closes it as a fallback. After `close()` the arrays already read remain available; reading
    one that was not raises `ValueError`. `counts` is read at build time and always available.
    """

    def __init__(self):
        raise TypeError("use evd.build(balls) to make a Diagram")

    @classmethod
    def _from_handle(cls, handle):
        self = object.__new__(cls)
        self._lock = threading.Lock()
        self._lib = _ffi.lib()  # kept for __del__ during interpreter shutdown
        self._handle = handle
        self._cache = {}
        try:
            c = _ffi.Counts()
            check(self._lib.evd_diagram_counts(handle, ctypes.byref(c)))
            self._counts = Counts(c.balls, c.hidden, c.vertices, c.edges, c.faces, c.components)
        except BaseException:
            self.close()
            raise
        return self

    # --- lifetime ---------------------------------------------------------------------------

    def close(self):
        """Frees the C diagram. Safe to call more than once."""
        lock = getattr(self, "_lock", None)
        if lock is None:  # __init__ refused, or _from_handle failed very early
            return
        with lock:
            handle, self._handle = self._handle, None
            if handle is not None and handle.value is not None:
                self._lib.evd_diagram_free(handle)

    @property
    def closed(self):
        """True once the C diagram has been freed."""
        return self._handle is None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        try:
            self.close()
        except Exception:  # pragma: no cover - never raise from __del__
            pass

    # --- copying out ------------------------------------------------------------------------

    def _copy(self, accessor, ctype, dtype):
        """Copies one borrowed C array into a new numpy array (structured for structs)."""
        data = ctypes.POINTER(ctype)()
        n = ctypes.c_size_t()
        check(getattr(self._lib, accessor)(self._handle, ctypes.byref(data), ctypes.byref(n)))
        out = np.empty(n.value, dtype=dtype)
        if n.value:
            ctypes.memmove(out.ctypes.data, data, n.value * out.itemsize)
        return out

    def _edge_kinds(self, start, end):
        """The kinds of the edges with these ends: the ends tell segments and rays; the library
        tells a line from a closed conic among the (few) edges without vertices."""
        kind = np.where(end != _ffi.NONE, _ffi.EDGE_SEGMENT, _ffi.EDGE_RAY).astype(np.uint8)
        out = ctypes.c_uint32()
        for e in np.flatnonzero(start == _ffi.NONE):
            check(self._lib.evd_diagram_edge_kind(self._handle, int(e), ctypes.byref(out)))
            kind[e] = out.value
        return kind

    def _cached(self, name, make):
        with self._lock:
            value = self._cache.get(name)
            if value is None:
                if self._handle is None:
                    raise ValueError(f"evd.Diagram is closed: {name} was not read before close()")
                value = make()
                self._cache[name] = value
            return value

    @property
    def counts(self):
        """`Counts`: balls, hidden, vertices, edges, faces, components."""
        return self._counts

    @property
    def components(self):
        """Connected components of the edge graph."""
        return self._counts.components

    @property
    def vertices(self):
        """`Vertices` (arrays ``balls``, ``sphere``, ``center``, ``radius``)."""

        def make():
            raw = self._copy("evd_diagram_vertices", _ffi.Vertex, np.dtype(_ffi.Vertex))
            spheres = self._copy("evd_diagram_vertex_spheres", ctypes.c_uint8, np.dtype(np.uint8))
            return Vertices(
                balls=_frozen(raw["balls"]).reshape(-1, 4),
                sphere=_frozen(spheres),
                center=_frozen(raw["center"]).reshape(-1, 3),
                radius=_frozen(raw["radius"]),
            )

        return self._cached("vertices", make)

    @property
    def unproven_vertices(self):
        """Indices of the vertices whose emptiness, or label among two tangent spheres, the
        build did not prove (uint32, ascending; usually empty): every other vertex's sphere is
        proven empty, and its label proven where its four balls have two spheres."""
        return self._cached(
            "unproven_vertices",
            lambda: _frozen(self._copy("evd_diagram_unproven_vertices", ctypes.c_uint32, np.uint32)),
        )

    @property
    def edges(self):
        """`Edges` (arrays ``gates``, ``start``, ``end``, ``kind``)."""

        def make():
            raw = self._copy("evd_diagram_edges", _ffi.Edge, np.dtype(_ffi.Edge))
            return Edges(
                gates=_frozen(raw["gates"]).reshape(-1, 3),
                start=_frozen(raw["start"]),
                end=_frozen(raw["end"]),
                kind=_frozen(self._edge_kinds(raw["start"], raw["end"])),
            )

        return self._cached("edges", make)

    @property
    def faces(self):
        """`Faces` (arrays ``balls``, ``edges_offset``, ``edges_count``, ``edge_list``)."""

        def make():
            raw = self._copy("evd_diagram_faces", _ffi.Face, np.dtype(_ffi.Face))
            flat = self._copy("evd_diagram_face_edges", ctypes.c_uint32, np.uint32)
            start = self._copy("evd_diagram_face_edge_offsets", ctypes.c_uint32, np.uint32)
            return Faces(
                balls=_frozen(raw["balls"]).reshape(-1, 2),
                edges_offset=_frozen(start[:-1]),
                edges_count=_frozen(np.diff(start)),
                edge_list=_frozen(flat),
            )

        return self._cached("faces", make)

    @property
    def ball_info(self):
        """`BallInfo` (arrays ``hidden``, ``hidden_by``, ``merged``, ``bounded``, ``faces_offset``,
        ``faces_count``, ``face_list``)."""

        def make():
            raw = self._copy("evd_diagram_balls", _ffi.BallInfo, np.dtype(_ffi.BallInfo))
            flat = self._copy("evd_diagram_ball_faces", ctypes.c_uint32, np.uint32)
            start = self._copy("evd_diagram_ball_face_offsets", ctypes.c_uint32, np.uint32)
            flags = raw["flags"]
            return BallInfo(
                hidden=_frozen((flags & _ffi.BALL_HIDDEN) != 0),
                hidden_by=_frozen(raw["hidden_by"]),
                merged=_frozen((flags & _ffi.BALL_MERGED) != 0),
                bounded=_frozen((flags & _ffi.BALL_BOUNDED) != 0),
                faces_offset=_frozen(start[:-1]),
                faces_count=_frozen(np.diff(start)),
                face_list=_frozen(flat),
            )

        return self._cached("ball_info", make)

    # --- adjacency --------------------------------------------------------------------------

    def face_edges(self, f):
        """The edge indices bounding face ``f`` (a read-only uint32 array)."""
        faces = self.faces
        f = _index(f, len(faces), "face")
        start = int(faces.edges_offset[f])
        return faces.edge_list[start : start + int(faces.edges_count[f])]

    def ball_faces(self, b):
        """The face indices of ball ``b``'s region (a read-only uint32 array; empty if hidden)."""
        info = self.ball_info
        b = _index(b, len(info), "ball")
        start = int(info.faces_offset[b])
        return info.face_list[start : start + int(info.faces_count[b])]

    def __repr__(self):
        c = self._counts
        state = ", closed" if self.closed else ""
        return (
            f"<evd.Diagram balls={c.balls} hidden={c.hidden} vertices={c.vertices} "
            f"edges={c.edges} faces={c.faces} components={c.components}{state}>"
        )


def _index(i, n, what):
    i = operator.index(i)
    if not 0 <= i < n:
        raise IndexError(f"{what} index {i} out of range (0..{n})")
    return i


def version():
    """The version of the loaded evd library (``evd_version()``), e.g. "0.1.0"."""
    return _ffi.lib().evd_version().decode("ascii")
