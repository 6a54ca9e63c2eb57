"""The client: one method per route of cspace-server.

    import cspace
    with cspace.Client("http://127.0.0.1:8080") as c:
        s = c.minkowski_2d([[0, 0], [1, 0], [0, 1]], [[0, 0], [2, 0], [2, 2], [0, 2]])
        print(s.area, s.polygons[0].outer)

One keep-alive connection per client, reused across calls (a client is not
thread-safe: give each thread its own). Standard library only; numpy arrays
in and out when numpy is installed.
"""

import base64
import http.client
import json
import os
import socket
import struct
import urllib.parse
from typing import Any, Dict, Optional, Sequence, Tuple

from . import errors as _errors
from .types import (Cspace2d, Cspace3d, Minkowski2d, Minkowski3d, Plan, PlanSe2, Polygon, Polytope, Query,
                    Scene, SceneList, _np, body_in, points_in, points_out, polygon_in, shape_in,
                    values_out)

_RETRYABLE = (http.client.RemoteDisconnected, ConnectionResetError, BrokenPipeError,
              ConnectionAbortedError)


def read_ros_map(yaml_path: str) -> Dict[str, str]:
    """A ROS map's files as /v1/plan/se2 takes them: {"yaml": the YAML
    file's text, "pgm": the image its ``image:`` line names (beside the YAML
    file unless absolute), in base64}. The server parses both."""
    with open(yaml_path, encoding="utf-8") as f:
        yaml = f.read()
    image = None
    for line in yaml.splitlines():
        key, sep, value = line.partition(":")
        if sep and key.strip() == "image":
            image = value.split(" #")[0].strip().strip("'\"")
    if not image:
        raise ValueError(yaml_path + " has no image: line")
    path = image if os.path.isabs(image) else os.path.join(os.path.dirname(yaml_path), image)
    with open(path, "rb") as f:
        pgm = base64.b64encode(f.read()).decode("ascii")
    return {"yaml": yaml, "pgm": pgm}


def sdf_obstacle(distances, dtype: str = "float32") -> Dict[str, Any]:
    """Signed distances at the cell centres (x fastest; a flat sequence or a
    numpy array, which is flattened in C order, [z][y][x]) as the compact
    obstacle form of /v1/cspace/grid: {"sdf": {"float32" or "float64":
    base64 of the little-endian values}}."""
    if dtype not in ("float32", "float64"):
        raise ValueError("dtype is float32 or float64")
    flat = distances.ravel().tolist() if hasattr(distances, "ravel") else list(distances)
    code = "<%d%s" % (len(flat), "f" if dtype == "float32" else "d")
    return {"sdf": {dtype: base64.b64encode(struct.pack(code, *flat)).decode("ascii")}}


class Client:
    """A cspace-server at ``url``. ``token``: the bearer token the server was
    started with (sent on every request). ``timeout``: seconds to wait for a
    connection and for each answer (a computation's own limit is the
    ``timeout_ms`` argument of the compute calls)."""

    def __init__(self, url: str = "http://127.0.0.1:8080", token: Optional[str] = None,
                 timeout: float = 60.0):
        parts = urllib.parse.urlsplit(url)
        if parts.scheme != "http" or not parts.hostname:
            raise ValueError(f"url must be http://host[:port], got {url!r}")
        self._host = parts.hostname
        self._port = parts.port or 80
        self._token = token
        self._timeout = timeout
        self._conn: Optional[http.client.HTTPConnection] = None
        self._used = False  # the connection has carried a request already

    def close(self) -> None:
        """Closes the kept-alive connection (a later call opens a new one)."""
        if self._conn is not None:
            self._conn.close()
            self._conn = None

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- transport -------------------------------------------------------

    def request(self, method: str, path: str, body: Any = None,
                query: Optional[Dict[str, str]] = None,
                headers: Optional[Dict[str, str]] = None) -> Tuple[int, Dict[str, str], bytes]:
        """Sends one request and returns (status, headers, body) of a 2xx
        answer; raises the problem's exception class for any other. ``body``
        is JSON-encoded unless it is bytes or str. The low-level call every
        method uses, for routes or headers they do not cover."""
        if query:
            path += "?" + urllib.parse.urlencode(query)
        if body is None:
            data = None
        elif isinstance(body, (bytes, str)):
            data = body.encode() if isinstance(body, str) else body
        else:
            data = json.dumps(body, allow_nan=False).encode()
        h = {"Accept": "application/json"}
        if data is not None:
            h["Content-Type"] = "application/json"
        if self._token:
            h["Authorization"] = "Bearer " + self._token
        h.update(headers or {})
        status, answer_headers, payload = self._send(method, path, data, h)
        if status >= 400:
            raise self._problem(status, answer_headers, payload)
        return status, answer_headers, payload

    def _send(self, method, path, data, headers):
        # A kept-alive connection the server has closed meanwhile (after its
        # read timeout) fails before any answer: the request never ran, so it
        # is sent once more on a new connection.
        for attempt in (0, 1):
            if self._conn is None:
                self._conn = http.client.HTTPConnection(self._host, self._port,
                                                        timeout=self._timeout)
                self._used = False
            reused = self._used
            try:
                self._conn.request(method, path, body=data, headers=headers)
                self._used = True
                r = self._conn.getresponse()
                payload = r.read()
                answer_headers = {k.lower(): v for k, v in r.getheaders()}
                if answer_headers.get("connection", "").lower() == "close":
                    self.close()
                return r.status, answer_headers, payload
            except _RETRYABLE as e:
                self.close()
                if not reused or attempt == 1:
                    raise _errors.TransportError(f"{method} {path}: {e!r}") from e
            except (socket.timeout, OSError, http.client.HTTPException) as e:
                self.close()
                raise _errors.TransportError(f"{method} {path}: {e!r}") from e
        raise AssertionError("unreachable")

    @staticmethod
    def _problem(status, headers, payload) -> _errors.CspaceError:
        try:
            body = json.loads(payload)
        except ValueError:
            return _errors.UnexpectedResponse(payload[:200].decode(errors="replace"),
                                              status=status)
        if not isinstance(body, dict):
            return _errors.UnexpectedResponse(str(body)[:200], status=status)
        return _errors.error_from_problem(status, body, headers.get("retry-after"))

    def _json(self, method, path, body=None, query=None) -> Any:
        _, _, payload = self.request(method, path, body, query)
        try:
            return json.loads(payload)
        except ValueError as e:
            raise _errors.UnexpectedResponse(f"{path}: not JSON: {payload[:100]!r}") from e

    @staticmethod
    def _options(body: dict, **optional) -> dict:
        for k, v in optional.items():
            if v is not None:
                body[k] = v
        return body

    # --- service ---------------------------------------------------------

    def health(self) -> dict:
        """GET /v1/health: ``{"status": "ok", "version": ..., "store": {"kind",
        "state"}}``; a store that does not answer raises ``UnexpectedResponse``
        (status 503, the same document)."""
        return self._json("GET", "/v1/health")

    def version(self) -> dict:
        """GET /v1/version: the version and every route this server answers."""
        return self._json("GET", "/v1/version")

    def metrics(self) -> str:
        """GET /metrics: Prometheus text."""
        return self.request("GET", "/metrics")[2].decode()

    # --- stateless 2D ----------------------------------------------------

    def minkowski_2d(self, a, b, reflect_b: bool = False, timeout_ms: Optional[int] = None,
                     tolerance: Optional[float] = None, curves: bool = False,
                     convolution: Optional[Dict[str, Any]] = None) -> Minkowski2d:
        """POST /v1/minkowski/2d: a ⊕ b (a ⊕ −b with ``reflect_b``), exact.
        Polygons as Polygon, dict or point sequences (outer rings), or curved
        shapes (``disk``, ``capsule``, ``rounded``), conservative within
        ``tolerance``. ``curves``: also the sum as rings of lines and exact
        arcs (``.curves``). ``convolution``: e.g. ``{"method": "lsc",
        "tolerance": 1e-3}``, also the curved part of the boundaries'
        convolution as B-splines by that method (``.convolution``)."""
        j = self._json("POST", "/v1/minkowski/2d", self._options(
            {"a": shape_in(a), "b": shape_in(b)},
            reflect_b=reflect_b or None, timeout_ms=timeout_ms, tolerance=tolerance,
            curves=curves or None, convolution=convolution))
        return Minkowski2d([Polygon.from_json(p) for p in j["polygons"]], j["area"], j["stats"],
                           j.get("curved"), j.get("curves"), j.get("convolution"))

    def cspace_2d(self, obstacles: Sequence, robot, reference: Sequence[float] = (0.0, 0.0),
                  timeout_ms: Optional[int] = None,
                  tolerance: Optional[float] = None, curves: bool = False) -> Cspace2d:
        """POST /v1/cspace/2d: the C-obstacles (obstacle ⊕ −robot about
        ``reference``) of a translating robot; shapes as minkowski_2d takes them
        (``curves`` as there)."""
        j = self._json("POST", "/v1/cspace/2d", self._options(
            {"obstacles": [shape_in(o) for o in obstacles], "robot": shape_in(robot),
             "reference": list(reference)}, timeout_ms=timeout_ms, tolerance=tolerance,
            curves=curves or None))
        return Cspace2d([Polygon.from_json(p) for p in j["obstacles"]], j["area"], j["stats"],
                        j.get("curved"), j.get("curves"))

    def plan_2d(self, start: Sequence[float], goal: Sequence[float], *, obstacles=None,
                robot=None, reference: Optional[Sequence[float]] = None, bounds=None,
                resolution: Optional[float] = None, grid: Optional[dict] = None,
                robot_radius: Optional[float] = None, search: Optional[str] = None,
                refine: Optional[bool] = None, timeout_ms: Optional[int] = None,
                tolerance: Optional[float] = None,
                complete_to: Optional[float] = None) -> Plan:
        """POST /v1/plan/2d. Among polygons: ``obstacles``, ``robot``,
        ``bounds=((xmin, ymin), (xmax, ymax))`` and ``resolution`` (optional
        for ``search="exact"``, the shortest path itself). On an occupancy
        grid: ``grid={"width", "height", "rows"}`` (Moving AI characters) with
        ``robot`` a polygon or ``robot_radius``. ``search``: "astar" (default),
        "any_angle" or "exact". Among polygons ``refine=False`` keeps the raw
        grid path (by default it is tightened, and a grid no_path is retried
        exactly). On a grid the path is cells unless ``search="exact"`` or
        ``refine=True``: then it is points in map units (cell (x, y) is the
        square [x, x+1] x [y, y+1]) from the start cell's centre, and a
        no_path has a ``proof``, the start's or goal's region of free cells.
        ``complete_to`` (polygons): the widest gap a no_path may leave
        unsearched (default 0: a grid no_path is always retried exactly)."""
        body: Dict[str, Any] = {"start": list(start), "goal": list(goal)}
        if grid is not None:
            body["grid"] = grid
            if robot_radius is not None:
                body["robot"] = {"radius": robot_radius}
            elif robot is not None:
                body["robot"] = polygon_in(robot)
        else:
            if obstacles is None or robot is None or bounds is None:
                raise ValueError("a polygon plan needs obstacles, robot and bounds")
            if resolution is None and search != "exact":
                raise ValueError("a grid search needs a resolution (or use search=\"exact\")")
            body["obstacles"] = [shape_in(o) for o in obstacles]
            body["robot"] = shape_in(robot)
            body["bounds"] = {"min": list(bounds[0]), "max": list(bounds[1])}
        self._options(body, resolution=resolution, tolerance=tolerance,
                      reference=list(reference) if reference is not None else None,
                      search=search, refine=refine, timeout_ms=timeout_ms,
                      complete_to=complete_to)
        return self._plan(self._json("POST", "/v1/plan/2d", body), 2)

    def cspace_se2(self, obstacles: Sequence, robot, reference: Sequence[float] = (0.0, 0.0),
                   headings: Optional[int] = None, timeout_ms: Optional[int] = None,
                   tolerance: Optional[float] = None) -> dict:
        """POST /v1/cspace/se2: the orientation layers of a robot that turns
        about ``reference``: ``layers[i]`` has its heading, interval and
        C-obstacles (Polygon), conservative for every heading of the interval;
        the answer also states sweep_radius and bound."""
        j = self._json("POST", "/v1/cspace/se2", self._options(
            {"obstacles": [shape_in(o) for o in obstacles], "robot": shape_in(robot),
             "reference": list(reference)}, headings=headings, timeout_ms=timeout_ms,
            tolerance=tolerance))
        for layer in j["layers"]:
            layer["obstacles"] = [Polygon.from_json(p) for p in layer["obstacles"]]
        return j

    def plan_se2(self, start: Sequence[float], goal: Sequence[float], *, robot, obstacles=None,
                 bounds=None, resolution: Optional[float] = None, grid: Optional[dict] = None,
                 ros_map: Optional[str] = None, unknown: Optional[str] = None,
                 reference: Optional[Sequence[float]] = None,
                 headings: Optional[int] = None, search: Optional[str] = None,
                 turn_cost: Optional[float] = None, timeout_ms: Optional[int] = None,
                 tolerance: Optional[float] = None) -> PlanSe2:
        """POST /v1/plan/se2: a path over poses ``(x, y, theta)`` for a robot
        that translates and turns about ``reference``, on ``headings``
        orientation layers (default 72). Among ``obstacles`` with ``bounds``
        and cells of ``resolution``; or on an occupancy ``grid`` ({"width",
        "height", "rows"}, Moving AI characters) with ``robot`` a footprint in
        cells and poses ``(column, row, theta)``; or on a ROS map, ``ros_map``
        the path of its YAML file (the image it names is read beside it),
        with ``robot`` and poses in the map's world units and ``unknown``
        cells "blocked" (default) or "free". ``search``: "astar" (default)
        or "any_angle"; ``turn_cost``: what a radian of turning costs, in
        length units (default the robot's reach)."""
        body: Dict[str, Any] = {"robot": shape_in(robot), "start": list(start), "goal": list(goal)}
        if grid is not None:
            body["grid"] = grid
        elif ros_map is not None:
            body["map"] = read_ros_map(ros_map)
            if unknown is not None:
                body["map"]["unknown"] = unknown
        else:
            if obstacles is None or bounds is None or resolution is None:
                raise ValueError("a polygon plan needs obstacles, bounds and resolution")
            body["obstacles"] = [shape_in(o) for o in obstacles]
            body["bounds"] = {"min": list(bounds[0]), "max": list(bounds[1])}
            body["resolution"] = resolution
        self._options(body, reference=list(reference) if reference is not None else None,
                      headings=headings, search=search, turn_cost=turn_cost,
                      timeout_ms=timeout_ms, tolerance=tolerance)
        j = self._json("POST", "/v1/plan/se2", body)
        return PlanSe2(j["status"], points_out(j["path"], 3), j["length"], j["turning"],
                       j["cost"], j["layers"], j["stats"], j.get("map"))

    @staticmethod
    def _plan(j: dict, dim: int) -> Plan:
        return Plan(j["status"], points_out(j.get("path", []), dim), j.get("length", 0.0),
                    j.get("stats", {}), j.get("answered_by"), j.get("complete_to"), j.get("proof"))

    # --- stateless 3D ----------------------------------------------------

    def minkowski_3d(self, a, b, reflect_b: bool = False,
                     timeout_ms: Optional[int] = None) -> Minkowski3d:
        """POST /v1/minkowski/3d: the sum of two convex polytopes (or of
        bodies given as convex parts). Bodies as Polytope, dict, or an (n, 3)
        point set."""
        j = self._json("POST", "/v1/minkowski/3d", self._options(
            {"a": body_in(a), "b": body_in(b)}, reflect_b=reflect_b or None,
            timeout_ms=timeout_ms))
        if "parts" in j:
            return Minkowski3d(None, [Polytope.from_json(p) for p in j["parts"]], j["stats"])
        return Minkowski3d(Polytope.from_json(j), [], j["stats"])

    def cspace_3d(self, obstacles: Sequence, robot,
                  reference: Sequence[float] = (0.0, 0.0, 0.0),
                  timeout_ms: Optional[int] = None) -> Cspace3d:
        """POST /v1/cspace/3d: the convex C-obstacles of a translating
        polytope (one per convex part of each obstacle)."""
        j = self._json("POST", "/v1/cspace/3d", self._options(
            {"obstacles": [body_in(o) for o in obstacles], "robot": body_in(robot),
             "reference": list(reference)}, timeout_ms=timeout_ms))
        return Cspace3d([Polytope.from_json(p) for p in j["obstacles"]], j["stats"])

    def plan_3d(self, start: Sequence[float], goal: Sequence[float], *, obstacles, robot,
                bounds, voxel: float, reference: Optional[Sequence[float]] = None,
                search: Optional[str] = None, timeout_ms: Optional[int] = None) -> Plan:
        """POST /v1/plan/3d: a path on a voxel grid over the 3D C-obstacles."""
        body = self._options(
            {"obstacles": [body_in(o) for o in obstacles], "robot": body_in(robot),
             "bounds": {"min": list(bounds[0]), "max": list(bounds[1])}, "voxel": voxel,
             "start": list(start), "goal": list(goal)},
            reference=list(reference) if reference is not None else None, search=search,
            timeout_ms=timeout_ms)
        return self._plan(self._json("POST", "/v1/plan/3d", body), 3)

    def cspace_grid(self, frame: Dict[str, Any], obstacle: Dict[str, Any], robot: Dict[str, Any], *,
                    outside: Optional[str] = None,
                    timeout_ms: Optional[int] = None) -> Dict[str, Any]:
        """POST /v1/cspace/grid: the C-space grid by volume translation.
        obstacle is {"solid": ...}, {"bits": ...}, {"rows": [...]} or
        {"sdf": [...]} (sdf_obstacle packs one); robot {"solid": ...}, {"polygon": ...},
        {"polytope": ...} or {"cells": ...}. The answer's document, with
        "grid": its cells unpacked to nested lists [z][y][x] of bools (a
        numpy array when numpy is installed), [y][x] in 2D."""
        j = self._json("POST", "/v1/cspace/grid", self._options(
            {"frame": frame, "obstacle": obstacle, "robot": robot}, outside=outside,
            timeout_ms=timeout_ms))
        j["grid"] = _unpack_grid(j)
        return j

    def minkowski_implicit(self, frame: Dict[str, Any], a: Dict[str, Any], b: Dict[str, Any], *,
                           timeout_ms: Optional[int] = None) -> Dict[str, Any]:
        """POST /v1/minkowski/implicit: A (+) B of two implicit solids on the
        frame's grid (B clipped to the frame's box), as cspace_grid answers."""
        j = self._json("POST", "/v1/minkowski/implicit", self._options(
            {"frame": frame, "a": a, "b": b}, timeout_ms=timeout_ms))
        j["grid"] = _unpack_grid(j)
        return j

    # --- stored scenes ---------------------------------------------------

    def create_scene(self, name: str, obstacles: Sequence, dimension: int = 2) -> Scene:
        """POST /v1/scenes: stores the obstacles (validated) and returns the
        scene's summary with its id."""
        return Scene.from_json(self._json("POST", "/v1/scenes",
                                          self._scene_body(name, obstacles, dimension)))

    def create_grid_scene(self, name: str, frame: Optional[Dict[str, Any]],
                          obstacle: Dict[str, Any], dimension: int = 2) -> Scene:
        """POST /v1/scenes with a grid: the frame and obstacle of
        ``cspace_grid`` (frame None for a ROS map obstacle); scene_cspace and
        scene_plan then take the grid robot forms."""
        grid = {"obstacle": obstacle} if frame is None else {"frame": frame, "obstacle": obstacle}
        return Scene.from_json(self._json(
            "POST", "/v1/scenes", {"name": name, "dimension": dimension, "grid": grid}))

    def list_scenes(self, offset: int = 0, limit: int = 100) -> SceneList:
        """GET /v1/scenes: summaries in creation order."""
        j = self._json("GET", "/v1/scenes", query={"offset": str(offset), "limit": str(limit)})
        return SceneList([Scene.from_json(s) for s in j["scenes"]], j["total"], j["offset"],
                         j["limit"])

    def get_scene(self, scene_id: str) -> Scene:
        """GET /v1/scenes/{id}: the scene with its obstacles."""
        return Scene.from_json(self._json("GET", "/v1/scenes/" + _id(scene_id)))

    def replace_scene(self, scene_id: str, name: str, obstacles: Sequence,
                      dimension: int = 2, if_version: Optional[int] = None) -> Scene:
        """PUT /v1/scenes/{id}: replaces it (its version goes up by one). With
        ``if_version`` (the version read), only if the scene is still at it:
        otherwise ``PreconditionFailed``, and no update is lost."""
        _, _, payload = self.request("PUT", "/v1/scenes/" + _id(scene_id),
                                     self._scene_body(name, obstacles, dimension),
                                     headers=_if_match(if_version))
        return Scene.from_json(json.loads(payload))

    def delete_scene(self, scene_id: str, if_version: Optional[int] = None) -> None:
        """DELETE /v1/scenes/{id}; with ``if_version``, only at that version."""
        self.request("DELETE", "/v1/scenes/" + _id(scene_id), headers=_if_match(if_version))

    @staticmethod
    def _scene_body(name, obstacles, dimension) -> dict:
        to_json = shape_in if dimension == 2 else body_in
        return {"name": name, "dimension": dimension, "obstacles": [to_json(o) for o in obstacles]}

    def scene_cspace(self, scene_id: str, robot, reference: Optional[Sequence[float]] = None,
                     timeout_ms: Optional[int] = None):
        """POST /v1/scenes/{id}/cspace: the scene's C-space for this robot
        (cached by the server): a Cspace2d or a Cspace3d."""
        j = self._json("POST", f"/v1/scenes/{_id(scene_id)}/cspace",
                       self._scene_robot(robot, reference, timeout_ms))
        if "area" in j:
            return Cspace2d([Polygon.from_json(p) for p in j["obstacles"]], j["area"], j["stats"])
        return Cspace3d([Polytope.from_json(p) for p in j["obstacles"]], j["stats"])

    def scene_plan(self, scene_id: str, robot, start: Sequence[float], goal: Sequence[float],
                   bounds, resolution: Optional[float] = None, voxel: Optional[float] = None,
                   reference: Optional[Sequence[float]] = None, search: Optional[str] = None,
                   refine: Optional[bool] = None, timeout_ms: Optional[int] = None,
                   tolerance: Optional[float] = None,
                   complete_to: Optional[float] = None) -> Plan:
        """POST /v1/scenes/{id}/plan: a path in a stored scene (``resolution``
        in 2D, none needed for ``search="exact"``; ``voxel`` in 3D). The
        scene's C-space and its exact-search structure stay cached."""
        body = self._scene_robot(robot, reference, timeout_ms)
        body.update({"start": list(start), "goal": list(goal),
                     "bounds": {"min": list(bounds[0]), "max": list(bounds[1])}})
        self._options(body, resolution=resolution, voxel=voxel, search=search, refine=refine,
                      complete_to=complete_to)
        return self._plan(self._json("POST", f"/v1/scenes/{_id(scene_id)}/plan", body),
                          len(start))

    def scene_plan_se2(self, scene_id: str, robot, start: Sequence[float],
                       goal: Sequence[float], *, bounds, resolution: float,
                       reference: Optional[Sequence[float]] = None,
                       headings: Optional[int] = None, search: Optional[str] = None,
                       turn_cost: Optional[float] = None, timeout_ms: Optional[int] = None,
                       tolerance: Optional[float] = None) -> PlanSe2:
        """POST /v1/scenes/{id}/plan/se2: plan_se2 in a stored 2D scene, its
        orientation layers cached (``stats["cache"]`` says hit or miss)."""
        body = self._options(
            {"robot": shape_in(robot), "bounds": {"min": list(bounds[0]), "max": list(bounds[1])},
             "resolution": resolution, "start": list(start), "goal": list(goal)},
            reference=list(reference) if reference is not None else None, headings=headings,
            search=search, turn_cost=turn_cost, timeout_ms=timeout_ms, tolerance=tolerance)
        j = self._json("POST", f"/v1/scenes/{_id(scene_id)}/plan/se2", body)
        return PlanSe2(j["status"], points_out(j["path"], 3), j["length"], j["turning"],
                       j["cost"], j["layers"], j["stats"], j.get("map"))

    def scene_query(self, scene_id: str, robot, points,
                    reference: Optional[Sequence[float]] = None,
                    timeout_ms: Optional[int] = None) -> Query:
        """POST /v1/scenes/{id}/query: for each point (an (n, 2) or (n, 3)
        array or sequence), inside a C-obstacle and the distance to the
        nearest C-obstacle boundary."""
        body = self._scene_robot(robot, reference, timeout_ms)
        body["points"] = points_in(points)
        j = self._json("POST", f"/v1/scenes/{_id(scene_id)}/query", body)
        return Query(values_out(j["inside"], bool), values_out(j["distance"], float), j["stats"])

    def scene_query_raw(self, scene_id: str, robot, points,
                        reference: Optional[Sequence[float]] = None,
                        timeout_ms: Optional[int] = None) -> Query:
        """scene_query for many points: sent as raw little-endian float64
        (application/octet-stream, the shape and robot in the query string)
        and answered as the inside bits packed and the distances as float64,
        with no JSON either way. The same answers, bit for bit; ``stats``
        from the answer's headers. Distances are +inf, not None, when the
        scene has no C-obstacle."""
        body = self._scene_robot(robot, reference, timeout_ms)
        robot_json = body["robot"]
        dim = 3 if _is_3d_robot(robot) else 2
        if _np is not None:
            arr = _np.ascontiguousarray(_np.asarray(points, dtype="<f8").reshape(-1, dim))
            n, data = arr.shape[0], arr.tobytes()
        else:
            flat = [float(c) for p in points for c in p]
            n, data = len(flat) // dim, struct.pack(f"<{len(flat)}d", *flat)
        query = {"shape": f"{n},{dim}", "robot": json.dumps(robot_json)}
        if "reference" in body:
            query["reference"] = json.dumps(body["reference"])
        if "timeout_ms" in body:
            query["timeout_ms"] = str(body["timeout_ms"])
        _, headers, payload = self.request(
            "POST", f"/v1/scenes/{_id(scene_id)}/query", data, query=query,
            headers={"Content-Type": "application/octet-stream",
                     "Accept": "application/octet-stream"})
        mask = ((n + 7) // 8 + 7) // 8 * 8
        if len(payload) != mask + 8 * n:
            raise _errors.UnexpectedResponse(f"raw query: {len(payload)} bytes for {n} points")
        if _np is not None:
            bits = _np.frombuffer(payload, dtype=_np.uint8, count=(n + 7) // 8)
            inside = _np.unpackbits(bits, bitorder="little")[:n].astype(bool)
            distance = _np.frombuffer(payload, dtype="<f8", count=n, offset=mask).copy()
        else:
            inside = [bool(payload[i // 8] >> (i % 8) & 1) for i in range(n)]
            distance = list(struct.unpack_from(f"<{n}d", payload, mask))
        stats = {"cache": headers.get("cspace-cache"),
                 "scene_version": int(headers.get("cspace-scene-version", 0)),
                 "points": int(headers.get("cspace-points", n)),
                 "elapsed_ms": float(headers.get("cspace-elapsed-ms", 0))}
        return Query(inside, distance, stats)

    def render_svg(self, scene_id: str, robot=None, reference=None, path=None) -> str:
        """GET /v1/scenes/{id}/render.svg: obstacles, and with ``robot`` the
        C-obstacles, and a ``path``, as SVG text (2D scenes)."""
        query = {}
        if robot is not None:
            query["robot"] = json.dumps(shape_in(robot))
        if reference is not None:
            query["reference"] = json.dumps(list(reference))
        if path is not None:
            query["path"] = json.dumps(points_in(path))
        return self.request("GET", f"/v1/scenes/{_id(scene_id)}/render.svg", query=query)[2].decode()

    def _scene_robot(self, robot, reference, timeout_ms) -> dict:
        body = {"robot": body_in(robot) if _is_3d_robot(robot) else shape_in(robot)}
        return self._options(body, reference=list(reference) if reference is not None else None,
                             timeout_ms=timeout_ms)


def _is_3d_robot(robot) -> bool:
    """A Polytope, a body dict, or an (n, 3) point set; else a 2D polygon."""
    if isinstance(robot, (Polytope, Polygon)) or isinstance(robot, dict):
        return isinstance(robot, Polytope) or ("vertices" in robot or "parts" in robot)
    return len(robot) > 0 and len(robot[0]) == 3  # a point sequence


def _if_match(version: Optional[int]) -> Dict[str, str]:
    return {} if version is None else {"If-Match": '"%d"' % version}


def _id(scene_id: str) -> str:
    return urllib.parse.quote(scene_id, safe="")


def _unpack_grid(answer: Dict[str, Any]):
    """The answer's base64 bits (x fastest, then y, then z) as nested lists
    [z][y][x] ([y][x] in 2D), or a numpy bool array of that shape."""
    size = answer["frame"]["size"]
    nx, ny, nz = size[0], size[1], size[2] if len(size) == 3 else 1
    raw = base64.b64decode(answer["cells"])
    flat = [bool((raw[n >> 3] >> (n & 7)) & 1) for n in range(nx * ny * nz)]
    shape = (nz, ny, nx) if len(size) == 3 else (ny, nx)
    try:
        import numpy as np  # optional
        return np.array(flat, dtype=bool).reshape(shape)
    except ImportError:
        rows = [flat[i:i + nx] for i in range(0, len(flat), nx)]
        return rows if len(size) == 2 else [rows[k * ny:(k + 1) * ny] for k in range(nz)]
