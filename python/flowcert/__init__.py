"""FlowCert from Python: the exact flow-complex engine and thesis theorem checker.

Every function here runs the code the ``flowcert`` program runs and returns what its ``--json``
option writes (as dicts), plus numpy arrays and exact ``fractions.Fraction`` values:

* :func:`read_points`, :func:`points` -- the sites (a file, an ``(n, 2|3)`` float64 array, or
  exact rationals);
* :func:`critical_points` -- every critical point of the distance function, with its index;
* :func:`flow` -- the exact flow line from a start point, piece by piece;
* :func:`check`, :func:`run_checks`, :func:`check_list` -- the theorem-check registry;
* :func:`reconstruct`, :func:`core`, :func:`wrap` -- complexes as vertex and face arrays;
* :func:`homology` -- Euler characteristic and Betti numbers of a mesh.

Bad input raises :class:`InputError` (a ``ValueError``) with the message the CLI prints.
See docs/python.md for the whole API.
"""

from dataclasses import dataclass, field
from fractions import Fraction
import json
import os

import numpy as np

from . import _flowcert
from ._flowcert import InputError, PointSet

__version__ = _flowcert.__version__

__all__ = [
    "InputError", "PointSet", "read_points", "points", "critical_points", "CriticalPoints",
    "flow", "FlowLine", "check", "run_checks", "check_list", "reconstruct", "core", "wrap",
    "Mesh", "homology",
]


# ---- points -------------------------------------------------------------------------------------

def read_points(path, *, dim=None, weighted=False, exact_input=False, dedupe=False):
    """Reads a point file with the CLI's reader (``flowcert critical FILE`` and its options).

    One point per line (whitespace or comma separated, ``#`` comments, the weight as a last
    column with ``weighted``), or an OFF file. ``exact_input``: every decimal or ``p/q`` is the
    rational it denotes (default: the nearest double, then analysed exactly).
    """
    return _flowcert._read_points(os.fspath(path), _dimension(dim), weighted, exact_input, dedupe)


def points(data, weights=None, *, dedupe=False, name="array"):
    """The sites given in memory, as a :class:`PointSet`.

    ``data`` is an ``(n, 2)`` or ``(n, 3)`` array (or rows) of floats: each double is analysed
    exactly as the rational it is (``double-input``); or rows of ``int``, ``Fraction`` or ``str``
    (``"1/3"``, ``"0.1"`` = 1/10), read as exact rationals (``exact-rational``). ``weights``:
    ``(n,)`` values, the power distance ``|x - p|^2 - w``. The CLI reader's rules apply (finite values, no duplicate points unless
    ``dedupe``); its messages name row ``r`` (1-based) as ``name:r``.
    """
    if isinstance(data, PointSet):
        return data
    def from_doubles(rows):
        # each double is analysed exactly as the rational it is (double-input mode)
        w = None if weights is None else np.ascontiguousarray(weights, dtype=np.float64)
        return _flowcert._points_from_array(np.ascontiguousarray(rows, dtype=np.float64), w, dedupe, name)

    if isinstance(data, np.ndarray) and data.dtype.kind == "f":
        return from_doubles(data)
    rows = [list(row) for row in data]
    values = [v for row in rows for v in row] + ([] if weights is None else list(weights))
    if any(isinstance(v, (float, np.floating)) for v in values) and all(
            isinstance(v, (int, float, np.integer, np.floating)) for v in values):
        return from_doubles(rows)
    if len(rows) == 0:
        return _flowcert._points_from_array(np.empty((0, 2)), None, dedupe, name)
    if not all(isinstance(v, (Fraction, int, str, np.integer)) for v in values):
        raise InputError(f"{name}: coordinates must be floats, or ints, Fractions and strings such as '1/3'")
    # exact values (exact-rational mode): each row a line of the CLI's format, "p/q" fields
    lines = []
    for i, row in enumerate(rows):
        fields = [_exact_text(value) for value in row]
        if weights is not None:
            fields.append(_exact_text(weights[i]))
        lines.append(" ".join(fields))
    dim = len(rows[0])
    return _flowcert._parse_points("\n".join(lines) + "\n", name, dim if dim in (2, 3) else 0,
                                   weights is not None, True, dedupe)


def _exact_text(value):
    if isinstance(value, str):
        return value
    if isinstance(value, (float, np.floating)):
        return str(Fraction(float(value))) if np.isfinite(value) else repr(float(value))
    return str(Fraction(value))


def _dimension(dim):
    if dim is None:
        return 0
    if dim not in (2, 3):
        raise InputError(f"dimension must be 2 or 3, not {dim}")
    return dim


def _as_points(data, weights=None):
    """A PointSet from a PointSet, a path, or in-memory data."""
    if isinstance(data, PointSet):
        return data
    if isinstance(data, (str, os.PathLike)):
        return read_points(data)
    return points(data, weights)


# ---- critical points ----------------------------------------------------------------------------

@dataclass
class CriticalPoints:
    """Every critical point of the (power) distance function h of a point set.

    ``index[i]`` is the Morse index of critical point ``i``, ``simplices[i]`` the site ids of its
    Delaunay simplex, ``exact[i]`` its location as a tuple of ``Fraction`` (``exact_strings[i]``
    as ``"p/q"`` text, as ``flowcert critical --list`` prints), ``height[i]`` the exact value of
    h there, ``coordinates`` the nearest doubles as an ``(m, d)`` array. ``summary`` is the
    ``flowcert critical --json`` document (counts, Morse relation, general position, ...).
    """
    summary: dict
    index: np.ndarray
    simplices: list
    exact: list
    exact_strings: list
    height: list
    height_strings: list
    coordinates: np.ndarray

    def __len__(self):
        return len(self.index)

    def of_index(self, k):
        """The positions (into the lists above) of the index-k critical points."""
        return [i for i, j in enumerate(self.index) if j == k]


def critical_points(data, weights=None, *, threads=1):
    """The critical points of h over ``data`` (a PointSet, a path, or an array; see
    :func:`points`), computed exactly, as :class:`CriticalPoints`."""
    p = _as_points(data, weights)
    if threads < 0:
        raise InputError("threads must be 0 (all cores) or more")
    raw = _flowcert._critical_points(p, threads)
    raw["index"] = np.asarray(raw["index"], dtype=np.int64)
    return CriticalPoints(**raw)


# ---- flow lines ---------------------------------------------------------------------------------

@dataclass
class FlowLine:
    """The exact flow line of the generalized gradient from a start point (``flowcert flow``).

    ``document`` is the ``--json`` document (exact values as ``"p/q"`` strings); ``pieces`` the
    same pieces with ``Fraction`` values (``start``, ``end``, ``driver`` as tuples, ``end`` None
    for a piece that leaves to infinity); ``polyline`` the nearest doubles of the piece
    breakpoints, start first, as an ``(k, d)`` array; ``end`` ``"critical-point"``,
    ``"infinity"`` or ``"piece-limit"``.
    """
    document: dict
    pieces: list = field(default_factory=list)
    polyline: np.ndarray = None

    @property
    def end(self):
        return self.document["end"]

    @property
    def critical_index(self):
        return self.document.get("critical_index")


def flow(data, start, *, max_pieces=100000, weights=None):
    """Traces the flow line of v_Q from ``start`` (a sequence of numbers, Fractions or ``"p/q"``
    strings; read exactly: a float is the rational it is)."""
    p = _as_points(data, weights)
    if max_pieces < 1:
        raise InputError("--max-pieces must be at least 1")
    document = _flowcert._flow(p, [_exact_text(value) for value in start], max_pieces)
    pieces = []
    for piece in document["pieces"]:
        exact = dict(piece)
        for key in ("start", "driver", "end"):
            if exact.get(key) is not None:
                exact[key] = tuple(Fraction(c) for c in exact[key])
        for key in ("h_start", "h_end", "ratio"):
            if key in exact:
                exact[key] = Fraction(exact[key])
        pieces.append(exact)
    corners = [piece["start"] for piece in pieces]
    if pieces and pieces[-1]["end"] is not None:
        corners.append(pieces[-1]["end"])
    polyline = np.array([[float(c) for c in corner] for corner in corners], dtype=np.float64).reshape(
        len(corners), p.dimension)
    return FlowLine(document, pieces, polyline)


# ---- theorem checks -----------------------------------------------------------------------------

def check_list():
    """The registered checks (``flowcert check --list``): dicts with id, reference, lines,
    statement, measures, needs_surface."""
    return _flowcert._check_list()


def run_checks(theorems=None, *, surface=None, eps=None, points=None, seed=1, delta_ratio=0.0, probes=1500,
               threads=0):
    """Runs checks (ids, a list or a comma-separated string; None: all) on certified samples of
    ``surface`` at each ``eps`` (a number or a list), or on ``points`` (a PointSet, path or
    array; with ``surface`` for the ground truth). Returns the ``verdicts`` list of
    ``flowcert check --json``."""
    ids = "" if theorems is None else (theorems if isinstance(theorems, str) else ",".join(theorems))
    if eps is None:
        eps_list = []
    elif isinstance(eps, (int, float)):
        eps_list = [float(eps)]
    else:
        eps_list = [float(e) for e in eps]
    sample = None if points is None else _as_points(points)
    if probes < 0:
        raise InputError("probes must be non-negative")
    return _flowcert._run_checks(ids, surface or "", eps_list, sample, seed, delta_ratio, probes, threads)


def check(theorem, *, surface=None, eps=None, points=None, seed=1, delta_ratio=0.0, probes=1500, threads=0):
    """The verdict of one check on one sample, as the dict ``flowcert check --json`` lists:
    id, reference, statement, sample, hypotheses, worst, bound, margin, status, detail, measured,
    witness. ``surface`` + ``eps`` (one number): a certified sample; or ``points``."""
    if not isinstance(theorem, str) or "," in theorem:
        raise InputError("check() takes one check id; use run_checks() for several")
    if eps is not None and not isinstance(eps, (int, float)):
        raise InputError("check() takes one eps; use run_checks() for several")
    verdicts = run_checks(theorem, surface=surface, eps=eps, points=points, seed=seed, delta_ratio=delta_ratio,
                          probes=probes, threads=threads)
    return verdicts[0]


# ---- complexes ----------------------------------------------------------------------------------

@dataclass
class Mesh:
    """A simplicial complex with exact vertices: ``vertices`` (n, d) float64 (nearest doubles),
    ``vertices_exact`` tuples of Fraction, ``edges`` (e, 2), ``triangles`` (t, 3) and
    ``tetrahedra`` (k, 4) int64 vertex indices (every simplex of the complex, faces included)."""
    vertices: np.ndarray
    vertices_exact: list
    edges: np.ndarray
    triangles: np.ndarray
    tetrahedra: np.ndarray


@dataclass
class ComplexResult:
    """What reconstruct / core / wrap computed: ``summary`` is the command's ``--json`` document
    (Betti numbers, Euler characteristic, counts, general position), ``mesh`` the complex (for
    reconstruct Σ̃, for core the core, for wrap the mesh ``-o`` writes), ``volume`` (reconstruct
    in R² only) cl S̃."""
    summary: dict
    mesh: Mesh
    volume: Mesh = None


def reconstruct(data, *, surface=None, separate="poset", force=False):
    """Algorithm Reconstruct (thesis Fig. 4.1): Σ̃, the boundary of the union of the inner
    stable manifolds (``flowcert reconstruct``). ``surface`` only certifies ε. ``separate`` is
    ``--separate``: ``"poset"`` (thesis Sec. 3.4) or ``"oriented-poles"`` (R³, outside the
    thesis's guarantees, docs/scans.md); ``force`` runs on a sample diagnosed noisy."""
    raw = _flowcert._reconstruct(_as_points(data), surface or "", separate, force)
    volume = Mesh(**raw["volume"]) if "volume" in raw else None
    return ComplexResult(raw["summary"], Mesh(**raw["surface"]), volume)


def core(data, *, surface=None, extend=None, separate="poset", force=False):
    """The medial-axis core (thesis Ch. 5, ``flowcert core``); ``extend`` is the CLI's
    ``--extend`` text (``"ratio=R,angle=DEGREES"``); ``separate`` and ``force`` as for
    reconstruct."""
    raw = _flowcert._core(_as_points(data), surface or "", extend or "", separate, force)
    return ComplexResult(raw["summary"], Mesh(**raw["core"]))


def wrap(data, *, surface=None, original=False, simulate_infinity=False, sphere_points=0):
    """Wrap (thesis Ch. 6, ``flowcert wrap``): modified (default) or ``original``; in R² the mesh
    is I, in R³ the boundary triangles of I."""
    if sphere_points and not 4 <= sphere_points <= 1000000:
        raise InputError("--sphere-points must lie in [4, 1000000]")
    raw = _flowcert._wrap(_as_points(data), surface or "", original, simulate_infinity, sphere_points)
    return ComplexResult(raw["summary"], Mesh(**raw["mesh"]))


def homology(mesh, faces=None, *, name="mesh"):
    """Euler characteristic, Betti numbers over Z/2 and Z/3, components and (for surfaces)
    manifoldness, orientability, genus: the ``flowcert homology --json`` document.

    ``mesh`` is a path (.off, .ply, .json), a :class:`Mesh`, or an ``(n, d)`` vertex array with
    ``faces`` a sequence of vertex-index lists (triangles, edges, polygons) or an (m, k) array.
    """
    if isinstance(mesh, (str, os.PathLike)) and faces is None:
        return _flowcert._homology_file(os.fspath(mesh))
    if isinstance(mesh, Mesh):
        # the exact vertices (their nearest doubles could coincide and merge vertices)
        simplices = [[v] for v in range(len(mesh.vertices_exact))]
        for array in (mesh.edges, mesh.triangles, mesh.tetrahedra):
            simplices += [[int(i) for i in s] for s in array]
        document = {"vertices": [[str(c) for c in p] for p in mesh.vertices_exact], "simplices": simplices}
        return _flowcert._homology_json(json.dumps(document), name)
    vertices = np.asarray(mesh, dtype=np.float64)
    if faces is None:
        raise InputError(f"{name}: give the faces with the vertices")
    face_list = [[int(i) for i in face] for face in faces]
    return _flowcert._homology_arrays(np.ascontiguousarray(vertices, dtype=np.float64), face_list, name)
