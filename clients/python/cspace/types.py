"""Results of the client's calls, and the conversions of their geometry.

Point lists come back as numpy arrays (shape ``(n, 2)`` or ``(n, 3)``, float64)
when numpy is installed, and as lists of tuples otherwise; inputs may be
either, or plain nested lists.
"""

from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence

try:  # numpy is optional: used when present
    import numpy as _np
except ImportError:  # pragma: no cover - exercised on machines without numpy
    _np = None

HAVE_NUMPY = _np is not None


def points_out(rows: Sequence[Sequence[float]], dim: int = 2):
    """A list of points from the server: an (n, dim) array, or tuples."""
    if _np is not None:
        return _np.asarray(rows, dtype=float).reshape(len(rows), dim)
    return [tuple(float(v) for v in p) for p in rows]


def values_out(values: Sequence, dtype):
    """A list of numbers or booleans from the server: a 1-D array of dtype
    (float or bool), or the list itself without numpy."""
    if _np is not None:
        return _np.asarray(values, dtype=dtype)
    return list(values)


def points_in(points) -> List[List[float]]:
    """Points to send: numpy arrays, tuples or lists, as nested lists of floats.
    Integers stay integers (the server reads both)."""
    if _np is not None and isinstance(points, _np.ndarray):
        return points.tolist()
    return [list(p) for p in points]


@dataclass
class Polygon:
    """A polygon with holes: ``outer`` counter-clockwise, ``holes`` clockwise
    in answers (any orientation is accepted in requests)."""

    outer: Any
    holes: List[Any] = field(default_factory=list)

    def to_json(self) -> dict:
        """The polygon as the server reads it."""
        body = {"outer": points_in(self.outer)}
        if self.holes:
            body["holes"] = [points_in(h) for h in self.holes]
        return body

    @classmethod
    def from_json(cls, j: dict) -> "Polygon":
        """A polygon of an answer."""
        return cls(points_out(j["outer"]), [points_out(h) for h in j.get("holes", [])])


def _is_pieces(ring) -> bool:
    """Whether a ring is a list of pieces (line, arc, bspline dicts)."""
    return isinstance(ring, (list, tuple)) and len(ring) > 0 and isinstance(ring[0], dict)


def polygon_in(p) -> dict:
    """A polygon to send: a Polygon, a dict ``{"outer", "holes"?}``, or a
    sequence (or (n, 2) array) of points taken as the outer ring. Rings of
    pieces (see ``curved``) are sent as they are."""
    if isinstance(p, Polygon):
        return p.to_json()
    if isinstance(p, dict) and (_is_pieces(p.get("outer"))
                                or any(_is_pieces(h) for h in p.get("holes", []))):
        return dict(p)
    if isinstance(p, dict):
        out = {"outer": points_in(p["outer"])}
        if p.get("holes"):
            out["holes"] = [points_in(h) for h in p["holes"]]
        return out
    return {"outer": points_in(p)}


def disk(radius: float, center: Sequence[float] = (0.0, 0.0)) -> dict:
    """A disk to send as a 2D robot or obstacle."""
    return {"disk": float(radius), "center": [float(center[0]), float(center[1])]}


def capsule(a: Sequence[float], b: Sequence[float], radius: float) -> dict:
    """The points within ``radius`` of the segment ab."""
    return {"capsule": [[float(a[0]), float(a[1])], [float(b[0]), float(b[1])]],
            "radius": float(radius)}


def rounded(polygon, radius: float) -> dict:
    """The points within ``radius`` of a polygon (its offset)."""
    return {"polygon": polygon_in(polygon), "radius": float(radius)}


def _point(p: Sequence[float]) -> list:
    return [float(p[0]), float(p[1])]


def line(a: Sequence[float], b: Sequence[float]) -> dict:
    """A straight piece of a curved ring, from a to b."""
    return {"line": [_point(a), _point(b)]}


def arc(center: Sequence[float], radius: float, start: float, end: float,
        ccw: bool = True) -> dict:
    """A circular piece: from angle ``start`` to ``end`` (radians),
    counter-clockwise unless ``ccw`` is False; equal angles are the circle."""
    return {"arc": {"center": _point(center), "radius": float(radius), "start": float(start),
                    "end": float(end), "ccw": bool(ccw)}}


def bspline(degree: int, knots: Sequence[float], points, weights=None) -> dict:
    """A clamped (rational, with ``weights``) B-spline piece."""
    piece = {"degree": int(degree), "knots": [float(k) for k in knots],
             "points": points_in(points)}
    if weights is not None:
        piece["weights"] = [float(w) for w in weights]
    return {"bspline": piece}


def curved(outer, holes=()) -> dict:
    """A region bounded by rings of pieces (``line``, ``arc``, ``bspline``),
    each piece starting where the previous ends; either orientation."""
    out = {"outer": list(outer)}
    if holes:
        out["holes"] = [list(h) for h in holes]
    return out


def shape_in(p) -> dict:
    """A 2D shape to send: a polygon as polygon_in takes it, or a curved
    shape (disk, capsule, rounded) as a dict."""
    if isinstance(p, dict) and "polygon" in p:
        return {**p, "polygon": polygon_in(p["polygon"])}
    if isinstance(p, dict) and ("disk" in p or "capsule" in p):
        return dict(p)
    return polygon_in(p)


@dataclass
class Polytope:
    """A convex polytope: vertices (n, 3), faces as lists of vertex indices
    (counter-clockwise seen from outside), and its volume. ``obstacle`` is the
    index of the obstacle a C-obstacle belongs to, when it is one."""

    vertices: Any
    faces: List[List[int]]
    volume: Optional[float] = None
    obstacle: Optional[int] = None

    def to_json(self) -> dict:
        """The polytope as the server reads it."""
        return {"vertices": points_in(self.vertices), "faces": [list(f) for f in self.faces]}

    @classmethod
    def from_json(cls, j: dict) -> "Polytope":
        """A polytope of an answer."""
        return cls(points_out(j["vertices"], 3), [list(f) for f in j["faces"]], j.get("volume"),
                   j.get("obstacle"))


def body_in(b) -> dict:
    """A 3D body to send: a Polytope, a dict (``{"vertices", "faces"?}`` or
    ``{"parts": [...]}``, passed through), or an (n, 3) point set whose convex
    hull the server takes."""
    if isinstance(b, Polytope):
        return b.to_json()
    if isinstance(b, dict):
        out = dict(b)
        if "vertices" in out:
            out["vertices"] = points_in(out["vertices"])
        if "parts" in out:
            out["parts"] = [body_in(p) for p in out["parts"]]
        return out
    return {"vertices": points_in(b)}


@dataclass
class Minkowski2d:
    """POST /v1/minkowski/2d: the sum's polygons, its area and the stats."""

    polygons: List[Polygon]
    area: float
    stats: Dict[str, Any]
    curved: Optional[Dict[str, Any]] = None  # {"conservative", "tolerance", "bound"} when curved
    # With curves=True: {"polygons": rings of {"line"} / {"arc"} pieces, "bound", "arcs", ...}
    curves: Optional[Dict[str, Any]] = None
    # With convolution={"method": ...}: {"curves": [{"bspline": ...}], "error", "segments", ...}
    convolution: Optional[Dict[str, Any]] = None


@dataclass
class Cspace2d:
    """The C-obstacles of a 2D C-space (their union's area and the stats)."""

    obstacles: List[Polygon]
    area: float
    stats: Dict[str, Any]
    curved: Optional[Dict[str, Any]] = None  # {"conservative", "tolerance", "bound"} when curved
    # With curves=True: the C-obstacles as rings of lines and exact arcs (as Minkowski2d's)
    curves: Optional[Dict[str, Any]] = None


@dataclass
class Minkowski3d:
    """POST /v1/minkowski/3d: the sum as one polytope, or as ``parts`` when
    either body was given as convex parts."""

    polytope: Optional[Polytope]
    parts: List[Polytope]
    stats: Dict[str, Any]


@dataclass
class Cspace3d:
    """The convex C-obstacles of a 3D C-space."""

    obstacles: List[Polytope]
    stats: Dict[str, Any]


@dataclass
class Plan:
    """A plan's answer: ``status`` is found, no_path, start_in_collision,
    goal_in_collision, out_of_bounds, timeout or limit_exceeded; ``path`` the
    waypoints (empty unless found) and ``length`` its length. Among 2D
    polygons also ``answered_by`` (the search whose answer it is) and, on a
    no_path, ``complete_to``: no path keeps a clearance above half of it;
    ``proof`` when no path exists at all ({"c_obstacle", "hole",
    "enclosed"}: a hole encloses one endpoint; {"region", "enclosed":
    "start"}: C-obstacles reaching the bounds wall the start's region off;
    on an occupancy grid {"region", "enclosed": "start" or "goal"}: that
    endpoint's region of free cells), and then ``complete_to`` is 0."""

    status: str
    path: Any
    length: float
    stats: Dict[str, Any]
    answered_by: Optional[str] = None
    complete_to: Optional[float] = None
    proof: Optional[Dict[str, Any]] = None

    @property
    def found(self) -> bool:
        """Whether a path was found."""
        return self.status == "found"


@dataclass
class PlanSe2:
    """A plan for a robot that turns (POST /v1/plan/se2): ``path`` the poses
    (x, y, theta) from start to goal, each step a translation at one heading
    or a turn in place; ``length`` of the translations, ``turning`` the
    radians turned, ``cost`` = length + turn_cost x turning. ``layers``
    states the model: headings, step, sweep_radius and bound (each layer is
    conservative for its whole heading interval), so a no_path means none in
    that model at this resolution. ``map``: on a ROS map, the map as read
    (width, height, resolution, origin, occupied and unknown cells)."""

    status: str
    path: Any
    length: float
    turning: float
    cost: float
    layers: Dict[str, Any]
    stats: Dict[str, Any]
    map: Optional[Dict[str, Any]] = None

    @property
    def found(self) -> bool:
        """Whether a path was found."""
        return self.status == "found"


@dataclass
class Query:
    """Point query on a scene: per point, inside a C-obstacle (boundary
    included) and the distance to the nearest C-obstacle boundary."""

    inside: Any
    distance: Any
    stats: Dict[str, Any]


@dataclass
class Scene:
    """A stored scene; ``obstacles`` (or ``grid``, for a grid scene) only when
    the scene itself was fetched."""

    id: str
    name: str
    dimension: int
    version: int
    created: str
    updated: str
    obstacles: Optional[List[Any]] = None
    grid: Optional[Dict[str, Any]] = None

    @classmethod
    def from_json(cls, j: dict) -> "Scene":
        """A scene (or its summary) of an answer."""
        obstacles = j.get("obstacles")
        if obstacles is not None:
            obstacles = [Polygon.from_json(o) if j["dimension"] == 2 else o for o in obstacles]
        return cls(j["id"], j["name"], j["dimension"], j["version"], j["created"], j["updated"],
                   obstacles, j.get("grid"))


@dataclass
class SceneList:
    """GET /v1/scenes: a page of scene summaries and the number stored."""

    scenes: List[Scene]
    total: int
    offset: int
    limit: int
