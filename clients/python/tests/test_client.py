"""The Python client against the real server: every route, every problem
class, keep-alive reuse and reconnection, numpy in and out, and the README's
example run as written."""

import json
import math
import os
import pathlib
import random
import re
import socket
import subprocess
import sys
import threading
import time

import pytest

import cspace
from conftest import ROOT, SERVER

if cspace.HAVE_NUMPY:
    import numpy as np
else:  # the client without numpy: plain lists
    np = None

SQUARE = [[-0.25, -0.25], [0.25, -0.25], [0.25, 0.25], [-0.25, 0.25]]
CUBE = [[x, y, z] for x in (-0.25, 0.25) for y in (-0.25, 0.25) for z in (-0.25, 0.25)]


def star(n, r, inner):
    return [[(r * inner if i % 2 else r) * math.cos(2 * math.pi * i / n),
             (r * inner if i % 2 else r) * math.sin(2 * math.pi * i / n)] for i in range(n)]


def box(x0, y0, x1, y1):
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def box3(x0, y0, z0, x1, y1, z1):
    return [[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]


@pytest.fixture
def client(server):
    with cspace.Client(server.url) as c:
        yield c


# --- routes ---------------------------------------------------------------


def test_service_routes(client):
    assert client.health()["status"] == "ok"
    routes = {(r["method"], r["path"]) for r in client.version()["routes"]}
    assert ("POST", "/v1/minkowski/2d") in routes and ("GET", "/v1/scenes/{id}") in routes
    assert "cspace_requests_total" in client.metrics()


def test_minkowski_2d_exact_area_and_numpy_arrays(client):
    a = np.array(box(0, 0, 2, 1)) if np is not None else box(0, 0, 2, 1)
    s = client.minkowski_2d(a, box(0, 0, 1, 1))
    assert s.area == pytest.approx(6.0, abs=0)  # 3 x 2, exact
    assert len(s.polygons) == 1 and s.stats["input_vertices"] == [4, 4]
    if np is not None:
        assert isinstance(s.polygons[0].outer, np.ndarray) and s.polygons[0].outer.shape == (4, 2)
    with_hole = cspace.Polygon(box(0, 0, 10, 10), [box(2, 2, 8, 8)])
    t = client.minkowski_2d(with_hole, box(0, 0, 1, 1), reflect_b=True)
    assert len(t.polygons[0].holes) == 1
    assert t.area == pytest.approx(11 * 11 - 5 * 5, abs=1e-12)


def test_cspace_and_plan_2d(client):
    obstacles = [box(4, -3, 5, 3), {"outer": box(6, 0, 8, 3)}]
    c = client.cspace_2d(obstacles, SQUARE)
    assert len(c.obstacles) == 2 and c.area == pytest.approx(1.5 * 6.5 + 2.5 * 3.5)
    p = client.plan_2d((0, 0), (9, 0), obstacles=obstacles, robot=SQUARE,
                       bounds=((-1, -5), (10, 5)), resolution=0.25, search="any_angle")
    assert p.found and p.length > 9 and len(p.path) >= 3
    assert list(p.path[0]) == [0, 0] and list(p.path[-1]) == [9, 0]
    blocked = client.plan_2d((4.5, 0), (9, 0), obstacles=obstacles, robot=SQUARE,
                             bounds=((-1, -5), (10, 5)), resolution=0.25)
    assert blocked.status == "start_in_collision" and not blocked.found
    grid = client.plan_2d((0, 1), (5, 2), grid={"width": 6, "height": 4,
                                                "rows": ["......", ".@@@@.", "......", "@@@@.."]},
                          robot_radius=0)
    assert grid.found and grid.length >= math.hypot(5, 1)
    # The exact shortest path among the blocked cells, from centre to centre.
    rows = {"width": 6, "height": 4, "rows": ["......", "..@@..", "..@@..", "......"]}
    best = math.hypot(1.5, 2.5) + math.hypot(3.5, 0.5)
    exact = client.plan_2d((0, 0), (5, 3), grid=rows, search="exact")
    assert exact.found and exact.answered_by == "exact"
    assert best <= exact.length <= best + 1e-9
    assert list(exact.path[0]) == [0.5, 0.5] and list(exact.path[-1]) == [5.5, 3.5]
    taut = client.plan_2d((0, 0), (5, 3), grid=rows, search="any_angle", refine=True)
    assert taut.found and best <= taut.length <= best + 1e-9
    sealed = client.plan_2d((0, 0), (4, 2), search="exact",
                            grid={"width": 5, "height": 3, "rows": ["..@..", "..@..", "..@.."]})
    assert sealed.status == "no_path" and sealed.proof["enclosed"] == "start"
    assert sealed.proof["region"] == [[0, 0], [0, 3], [2, 3], [2, 0]]


def test_curved_shapes_2d(client):
    # A unit square (+) a disk of radius 0.5: Steiner's 1 + 4 r + pi r^2, from above.
    m = client.minkowski_2d(box(0, 0, 1, 1), cspace.disk(0.5), tolerance=1e-4)
    exact = 1 + 2 + math.pi * 0.25
    assert m.curved["conservative"] and m.curved["bound"] <= 1e-4
    assert exact <= m.area <= exact + 5e-4
    # As lines and exact arcs: four of each, the arcs of radius 0.5 about the corners.
    arcs = client.minkowski_2d(box(0, 0, 1, 1), cspace.disk(0.5), curves=True).curves
    assert (arcs["arcs"], arcs["lines"], arcs["line_rings"]) == (4, 4, 0)
    assert arcs["bound"] < 1e-12
    corners = sorted(tuple(p["arc"]["center"]) for p in arcs["polygons"][0]["outer"] if "arc" in p)
    assert corners == [(0, 0), (0, 1), (1, 0), (1, 1)]
    assert client.cspace_2d([box(0, 0, 1, 1)], cspace.disk(0.5), curves=True).curves["arcs"] == 4
    c = client.cspace_2d([cspace.capsule((0, 0), (2, 0), 0.25)], cspace.disk(0.25))
    assert c.curved["tolerance"] > 0 and c.area >= 2 * 2 * 0.5 + math.pi * 0.25
    walls = [box(4.5, -1, 5.5, 4.5), cspace.rounded(box(4.5, 5.5, 5.5, 11), 0.0)]
    p = client.plan_2d((2, 5), (8, 5), obstacles=walls, robot=cspace.disk(0.5),
                       bounds=((0, 0), (10, 10)), search="exact")
    assert p.status == "no_path"  # the gap is exactly the disk's diameter
    with pytest.raises(cspace.InvalidRequest) as e:
        client.cspace_2d([box(0, 0, 1, 1)], cspace.disk(-1))
    assert e.value.errors[0].pointer == "/robot/disk"
    # The convolution of two disks' circles by TMC, exact on arcs: one closed
    # curve, its ends on the circle of radius 1.5 about (1, 1).
    conv = client.minkowski_2d(cspace.disk(1.0, (1, 1)), cspace.disk(0.5),
                               convolution={"method": "tmc"}).convolution
    assert conv["method"] == "tmc" and conv["measure"] == "normal_deviation"
    assert len(conv["curves"]) == 1 and conv["error"] <= conv["tolerance"]
    for p in (conv["curves"][0]["bspline"]["points"][0], conv["curves"][0]["bspline"]["points"][-1]):
        assert abs(math.hypot(p[0] - 1, p[1] - 1) - 1.5) < 1e-12
    with pytest.raises(cspace.InvalidRequest) as e:
        client.minkowski_2d(cspace.disk(1.0), cspace.disk(0.5), convolution={"method": "xyz"})
    assert e.value.errors[0].pointer == "/convolution/method"


def test_rings_of_pieces_2d(client):
    # A stadium of lines and half circles (+) a unit square: convex, so its
    # area is A + w_x + w_y + 1 = (4 + pi) + 4 + 2 + 1, from above.
    stadium = cspace.curved([cspace.line((1, 0), (3, 0)),
                             cspace.arc((3, 1), 1, -math.pi / 2, math.pi / 2),
                             cspace.line((3, 2), (1, 2)),
                             cspace.arc((1, 1), 1, math.pi / 2, 3 * math.pi / 2)])
    m = client.minkowski_2d(stadium, box(0, 0, 1, 1), tolerance=1e-5)
    assert m.curved["conservative"] and m.curved["bound"] <= 1e-5
    exact = 11 + math.pi
    assert exact <= m.area <= exact + (8 + 2 * math.pi) * m.curved["bound"] + 1e-9
    blob = cspace.curved([cspace.bspline(3, [0, 0, 0, 0, 1, 2, 3, 3, 3, 3],
                                         [(1, 0), (1, -1), (-1, -1), (-1, 1), (1, 1), (1, 0)])])
    c = client.cspace_2d([blob], cspace.disk(0.1), tolerance=1e-4)
    assert c.curved["bound"] <= 1e-4 and c.area > 0
    broken = cspace.curved([cspace.line((0, 0), (1, 0)), cspace.line((1, 0.5), (0, 0))])
    with pytest.raises(cspace.InvalidGeometry) as e:
        client.cspace_2d([broken], cspace.disk(0.1))
    assert e.value.errors[0].pointer == "/obstacles/0/outer/1"


def test_turning_robot_se2(client):
    # A rod 1.6 long turns the corner of a 1-wide L corridor; one 3.0 long cannot.
    walls = [box(-1, -1, 11, 0), box(-1, 1, 9, 11), box(10, 0, 11, 11), box(-1, 0, 0, 1),
             box(9, 10, 10, 11)]
    def rod(length):
        return box(-length / 2, -0.05, length / 2, 0.05)
    kw = dict(obstacles=walls, bounds=((-1, -1), (11, 11)), resolution=0.1, headings=36)
    p = client.plan_se2((1.5, 0.5, 0.0), (9.5, 8.0, math.pi / 2), robot=rod(1.6), **kw)
    assert p.found and len(p.path[0]) == 3 and p.turning >= math.pi / 2 - 1e-9
    assert p.layers["conservative"] and p.layers["headings"] == 36
    assert abs(p.cost - (p.length + p.layers["reach"] * p.turning)) < 1e-9
    assert client.plan_se2((2.0, 0.5, 0.0), (9.5, 8.0, math.pi / 2), robot=rod(3.0),
                           **kw).status == "no_path"
    scene = client.create_scene("corridor", walls)
    in_scene = {k: v for k, v in kw.items() if k != "obstacles"}
    cached = [client.scene_plan_se2(scene.id, rod(1.6), (1.5, 0.5, 0.0), (9.5, 8.0, math.pi / 2),
                                    **in_scene) for _ in range(2)]
    assert [c.stats["cache"] for c in cached] == ["miss", "hit"]
    assert cached[1].found and cached[1].path.tolist() == p.path.tolist()
    rows = ["".join("." if (1 <= y <= 5 and 1 <= x <= 38) or (34 <= x <= 38 and 1 <= y <= 38)
                    else "@" for x in range(40)) for y in range(40)]
    g = client.plan_se2((8, 3, 0.0), (36, 30, math.pi / 2), robot=box(-2.5, -0.3, 2.5, 0.3),
                        grid={"width": 40, "height": 40, "rows": rows})
    assert g.found and g.layers["growth"] > 0.7 and list(g.path[-1][:2]) == [36, 30]
    layers = client.cspace_se2(walls[:1], rod(1.0), headings=4)
    assert len(layers["layers"]) == 4 and layers["sweep_radius"] > 0
    with pytest.raises(cspace.InvalidRequest) as e:
        client.plan_se2((1.5, 0.5, 0.0), (9.5, 8.0, 0.0), robot=rod(1.6), **dict(kw, headings=2))
    assert e.value.errors[0].pointer == "/headings"


def test_turning_robot_on_a_ros_map(client):
    # Nav2's TurtleBot3 sandbox from its YAML and PGM files, in metres.
    yaml = os.path.join(ROOT, "tests", "data", "maps", "ros", "tb3_sandbox.yaml")
    rod = box(-0.4, -0.08, 0.4, 0.08)
    p = client.plan_se2((-1.63, -0.57, 0.1), (1.58, 0.61, math.pi / 2), robot=rod,
                        ros_map=yaml, headings=36)
    assert p.found and list(p.path[0]) == [-1.63, -0.57, 0.1]
    assert p.map["resolution"] == 0.05 and p.map["origin"] == [-10, -10, 0]
    outside = client.plan_se2((-1.63, -0.57, 0.1), (-8, -8, 0), robot=rod, ros_map=yaml,
                              headings=36)
    assert outside.status == "goal_in_collision"  # unknown cells are blocked by default
    free = client.plan_se2((-1.63, -0.57, 0.1), (-8, -8, 0), robot=rod, ros_map=yaml,
                           headings=36, unknown="free")
    assert free.status == "no_path" and free.map["unknown_cells"] == "free"
    body = cspace.read_ros_map(yaml)
    body["pgm"] = "not base64!"
    with pytest.raises(cspace.InvalidRequest) as e:
        client._json("POST", "/v1/plan/se2", {"map": body, "robot": {"outer": rod},
                                              "start": [0, 0, 0], "goal": [1, 1, 0]})
    assert e.value.errors[0].pointer == "/map/pgm"


def test_exact_and_refined_plans_2d(client):
    # One box: the C-obstacle is [3.75, 5.25] x [-3.25, 3.25]; the shortest
    # path from (0, 0) to (9, 0) goes over two of its corners.
    obstacles, bounds = [box(4, -3, 5, 3)], ((-1, -5), (10, 5))
    shortest = 2 * math.hypot(3.75, 3.25) + 1.5
    exact = client.plan_2d((0, 0), (9, 0), obstacles=obstacles, robot=SQUARE, bounds=bounds,
                           search="exact")
    assert exact.found and exact.answered_by == "exact" and len(exact.path) == 4
    assert shortest < exact.length < shortest * (1 + 1e-9)
    raw = client.plan_2d((0, 0), (9, 0), obstacles=obstacles, robot=SQUARE, bounds=bounds,
                         resolution=0.25, refine=False)
    tight = client.plan_2d((0, 0), (9, 0), obstacles=obstacles, robot=SQUARE, bounds=bounds,
                           resolution=0.25)
    assert raw.length > shortest * 1.05 and tight.length < shortest * (1 + 1e-9)
    with pytest.raises(ValueError):
        client.plan_2d((0, 0), (9, 0), obstacles=obstacles, robot=SQUARE, bounds=bounds)
    # A wall across the bounds: no path, and what that no_path guarantees.
    wall = [box(4, -9, 5, 9)]
    coarse = client.plan_2d((0, 0), (9, 0), obstacles=wall, robot=SQUARE, bounds=bounds,
                            resolution=0.25, refine=False)
    assert coarse.status == "no_path" and coarse.complete_to == pytest.approx(0.5 * math.sqrt(2) * (1 + 1e-6))
    # Refined, but asked to be complete only to gaps of 1: the grid's answer.
    enough = client.plan_2d((0, 0), (9, 0), obstacles=wall, robot=SQUARE, bounds=bounds,
                            resolution=0.25, complete_to=1.0)
    assert enough.answered_by == "astar" and enough.complete_to == coarse.complete_to
    none = client.plan_2d((0, 0), (9, 0), obstacles=wall, robot=SQUARE, bounds=bounds,
                          search="exact")
    # The wall reaches past the bounds' edges: proven, the start's region walled off.
    assert none.status == "no_path" and none.complete_to == 0 and none.proof["enclosed"] == "start"
    assert min(p[0] for p in none.proof["region"]) == bounds[0][0]
    # A wall whose C-obstacle stops 0.25 short of the bounds: the way round it.
    short = client.plan_2d((0, 0), (9, 0), obstacles=[box(4, -4.5, 5, 9)], robot=SQUARE,
                           bounds=bounds, search="exact")
    assert short.found and short.proof is None


def test_3d_routes(client):
    s = client.minkowski_3d(CUBE, box3(-1, -1, -1, 1, 1, 1))
    assert s.polytope is not None and s.polytope.volume == pytest.approx(2.5 ** 3)
    parts = client.minkowski_3d({"parts": [{"vertices": box3(0, 0, 0, 1, 1, 1)},
                                           {"vertices": box3(1, 0, 0, 2, 1, 1)}]}, CUBE)
    assert len(parts.parts) == 2 and parts.polytope is None
    c = client.cspace_3d([box3(1, -1, -1, 2, 1, 1)], CUBE)
    assert len(c.obstacles) == 1 and c.obstacles[0].obstacle == 0
    p = client.plan_3d((-2, 0, 0), (4, 0, 0), obstacles=[box3(1, -1, -1, 2, 1, 1)], robot=CUBE,
                       bounds=((-3, -3, -3), (5, 3, 3)), voxel=0.25)
    assert p.found and len(p.path[0]) == 3


def test_grid_routes(client):
    frame = {"origin": [0, 0], "cell": 1, "size": [8, 4]}
    g = client.cspace_grid(frame, {"rows": ["........", "...@....", "........", "........"]},
                           {"cells": [[0, 0], [1, 0]]})
    # Cell (x, 1) is blocked when (x, 1) or (x + 1, 1) is: x = 2 and x = 3.
    assert g["occupied"] == 2
    assert [bool(v) for v in g["grid"][1]] == [False, False, True, True, False, False, False, False]
    m = client.minkowski_implicit({"origin": [-1, -1, -1], "cell": 0.1, "size": [20, 20, 20]},
                                  {"sphere": {"center": [0, 0, 0], "radius": 0.3}},
                                  {"sphere": {"center": [0, 0, 0], "radius": 0.2}})
    assert 0 < m["occupied"] < 8000 and len(m["grid"]) == 20
    # The same obstacle as signed distances: packed, and as a list.
    d = [abs(x - 3) + abs(y - 1) - 0.2 for y in range(4) for x in range(8)]
    packed = client.cspace_grid(frame, cspace.sdf_obstacle(d), {"cells": [[0, 0], [1, 0]]})
    listed = client.cspace_grid(frame, {"sdf": d}, {"cells": [[0, 0], [1, 0]]})
    assert packed["cells"] == listed["cells"] == g["cells"]  # blocked: (3, 1) alone
    with pytest.raises(cspace.InvalidRequest) as e:
        client.cspace_grid(frame, cspace.sdf_obstacle(d[1:], "float64"), {"cells": [[0, 0]]})
    assert e.value.errors[0].pointer == "/obstacle/sdf/float64"
    with pytest.raises(cspace.InvalidRequest) as e:
        client.cspace_grid(frame, {"solid": {"blob": 1}}, {"cells": [[0, 0]]})
    assert e.value.errors[0].pointer == "/obstacle/solid/blob"
    scene = client.create_grid_scene("py grid", frame, {"rows": ["........", "...@....",
                                                                 "........", "........"]})
    assert client.get_scene(scene.id).grid["obstacle"]["rows"][1] == "...@...."
    client.delete_scene(scene.id)


def test_scene_lifecycle_and_scene_routes(client):
    scene = client.create_scene("py room", [box(4, -3, 5, 3), box(6, 0, 8, 3)])
    assert scene.dimension == 2 and scene.version == 1
    assert any(s.id == scene.id for s in client.list_scenes(limit=1000).scenes)
    got = client.get_scene(scene.id)
    assert len(got.obstacles) == 2 and isinstance(got.obstacles[0], cspace.Polygon)
    cs = client.scene_cspace(scene.id, SQUARE)
    assert isinstance(cs, cspace.Cspace2d) and len(cs.obstacles) == 2
    again = client.scene_cspace(scene.id, SQUARE)
    assert again.stats["cache"] == "hit"
    plan = client.scene_plan(scene.id, SQUARE, (0, 0), (9, 0), ((-1, -5), (10, 5)),
                             resolution=0.25)
    assert plan.found
    pts = [[0, 0], [4.5, 0], [5.5, 1.5]]
    pts = np.array(pts) if np is not None else pts
    q = client.scene_query(scene.id, SQUARE, pts)
    assert list(q.inside) == [False, True, False]
    assert q.distance[0] == pytest.approx(3.75) and q.distance[2] == pytest.approx(0.25)
    # Raw float64 points: the same answers, bit for bit, and the same stats.
    rng = random.Random(5)
    many = [[rng.uniform(-2, 12), rng.uniform(-5, 5)] for _ in range(1001)]
    many = np.array(many) if np is not None else many
    raw = client.scene_query_raw(scene.id, SQUARE, many)
    doc = client.scene_query(scene.id, SQUARE, many)
    assert list(raw.inside) == list(doc.inside) and list(raw.distance) == list(doc.distance)
    assert 0 < sum(raw.inside) < 1001
    assert raw.stats["cache"] == "hit" and raw.stats["points"] == 1001
    assert raw.stats["scene_version"] == doc.stats["scene_version"]
    with pytest.raises(cspace.InvalidRequest) as e:
        client.scene_query_raw(scene.id, SQUARE, [[0, float("nan")]])
    assert e.value.errors[0].pointer == "/points/0/1"
    svg = client.render_svg(scene.id, robot=SQUARE, path=[[0, 0], [9, 0]])
    assert svg.startswith("<svg") and "obstacles" in svg
    replaced = client.replace_scene(scene.id, "renamed", [box(4, -3, 5, 3)])
    assert replaced.version == 2 and replaced.name == "renamed"
    # A writer that read version 1 is refused; one that read 2 gets through.
    with pytest.raises(cspace.PreconditionFailed) as e:
        client.replace_scene(scene.id, "stale", [box(4, -3, 5, 3)], if_version=1)
    assert e.value.status == 412 and e.value.code == "stale_version"
    assert client.replace_scene(scene.id, "fresh", [box(4, -3, 5, 3)], if_version=2).version == 3
    with pytest.raises(cspace.PreconditionFailed):
        client.delete_scene(scene.id, if_version=2)
    assert client.health()["store"] == {"kind": "sqlite", "state": "ok"}
    client.delete_scene(scene.id, if_version=3)
    with pytest.raises(cspace.SceneNotFound) as e:
        client.get_scene(scene.id)
    assert e.value.status == 404


def test_3d_scene(client):
    scene = client.create_scene("py 3d", [{"vertices": box3(1, -1, -1, 2, 1, 1)}], dimension=3)
    cs = client.scene_cspace(scene.id, CUBE)
    assert isinstance(cs, cspace.Cspace3d) and len(cs.obstacles) == 1
    q = client.scene_query(scene.id, CUBE, [[1.5, 0, 0], [-2, 0, 0]])
    assert list(q.inside) == [True, False]
    raw = client.scene_query_raw(scene.id, CUBE, [[1.5, 0, 0], [-2, 0, 0]])
    assert list(raw.inside) == [True, False] and list(raw.distance) == list(q.distance)
    with pytest.raises(cspace.Unsupported):
        client.render_svg(scene.id)


# --- errors ----------------------------------------------------------------


def test_request_errors_carry_pointers_and_codes(client):
    with pytest.raises(cspace.InvalidGeometry) as e:
        client.minkowski_2d([[0, 0], [1, 1], [1, 0], [0, 1]], SQUARE)
    assert e.value.code == "self_intersection" and e.value.status == 422
    assert e.value.errors[0].pointer.startswith("/a/outer/")
    with pytest.raises(cspace.InvalidRequest) as e:
        client.request("POST", "/v1/minkowski/2d", {"a": {"outer": SQUARE}})
    assert e.value.errors[0].pointer == "/b"
    with pytest.raises(cspace.MalformedJson):
        client.request("POST", "/v1/minkowski/2d", "{")
    with pytest.raises(cspace.LimitExceeded) as e:
        client.plan_2d((0, 0), (1, 1), obstacles=[], robot=SQUARE, bounds=((0, 0), (1e7, 1e7)),
                       resolution=1e-3)
    assert e.value.code == "too_many_cells"
    with pytest.raises(cspace.InvalidGrid):
        client.plan_2d((0, 0), (1, 0), grid={"width": 3, "height": 1, "rows": ["..x"]},
                       robot_radius=0)
    with pytest.raises(cspace.BadQuery):
        client.list_scenes(limit=0)
    with pytest.raises(cspace.NotFound):
        client.request("GET", "/v1/nope")
    with pytest.raises(cspace.MethodNotAllowed):
        client.request("PATCH", "/v1/scenes", "{}")
    with pytest.raises(cspace.CrossOrigin):
        client.request("POST", "/v1/minkowski/2d", "{}", headers={"Origin": "http://evil.example"})
    with pytest.raises(cspace.UnsupportedMediaType):
        client.request("POST", "/v1/minkowski/2d", "x",
                       headers={"Content-Type": "multipart/form-data; boundary=x"})
    with pytest.raises(cspace.BadRange):
        client.request("GET", "/v1/health", headers={"Range": "bytes=oops"})
    with pytest.raises(cspace.Timeout):
        client.minkowski_2d(star(2000, 10, 0.3), star(400, 2, 0.4), timeout_ms=1)
    assert client.health()["status"] == "ok"  # the connection survives every error


def raw_problem(port, request: bytes):
    """Sends bytes the standard library would not, half-closed, and reads
    the problem answer."""
    with socket.create_connection(("127.0.0.1", port), timeout=30) as s:
        s.sendall(request)
        s.shutdown(socket.SHUT_WR)
        data = b""
        while chunk := s.recv(65536):
            data += chunk
    head, _, rest = data.partition(b"\r\n\r\n")
    length = int(re.search(rb"Content-Length: (\d+)", head).group(1))
    status = int(head.split()[1])
    return cspace.errors.error_from_problem(status, json.loads(rest[:length]))


def test_errors_only_raw_bytes_can_cause(server):
    e = raw_problem(server.port, b"GET /v1/health HTTP/1.1\r\nHost: x\r\nX-Bad: a\x01b\r\n\r\n")
    assert isinstance(e, cspace.BadHeader) and e.status == 400
    e = raw_problem(server.port, b"POST /v1/minkowski/2d HTTP/1.1\r\nHost: x\r\n"
                                 b"Content-Length: 100\r\n\r\n{\"a\":")
    assert isinstance(e, cspace.IncompleteBody)
    e = raw_problem(server.port, b"NONSENSE\r\n\r\n")
    assert isinstance(e, cspace.HttpError) and e.status == 400


def test_token_limits_overload_and_storage(start_server):
    s = start_server("--compute-slots", "1", "--compute-queue", "0", "--max-body-mb", "1",
                     "--token", "s3cret")
    with cspace.Client(s.url) as anonymous, pytest.raises(cspace.Unauthorized) as e:
        anonymous.create_scene("x", [SQUARE])
    assert e.value.status == 401
    c = cspace.Client(s.url, token="s3cret")
    assert c.create_scene("x", [SQUARE]).version == 1
    with pytest.raises(cspace.PayloadTooLarge):
        c.request("POST", "/v1/minkowski/2d", "[" + "0," * 600000 + "0]")
    busy = threading.Thread(target=lambda: _ignore(lambda: cspace.Client(s.url).minkowski_2d(
        star(2000, 10, 0.3), star(400, 2, 0.4), timeout_ms=3000)))
    busy.start()
    for _ in range(200):  # until the expensive sum holds the one slot
        if "cspace_admission_running 1" in c.metrics():
            break
        time.sleep(0.05)
    with pytest.raises(cspace.Overloaded) as e:
        c.cspace_2d([SQUARE], SQUARE)
    assert e.value.retry_after == 1
    busy.join()
    shim = os.environ.get("CSPACE_FAULT_SHIM")
    if shim:
        trigger = s.dir + "/fail-now"
        f = start_server(env={"LD_PRELOAD": shim, "CSPACE_FAULT_TRIGGER": trigger,
                              "ASAN_OPTIONS": "verify_asan_link_order=0"})
        fc = cspace.Client(f.url)
        scene = fc.create_scene("kept", [SQUARE])
        pathlib.Path(trigger).write_text("1")
        with pytest.raises(cspace.Storage) as e:
            fc.delete_scene(scene.id)
        assert e.value.code == "storage"
        pathlib.Path(trigger).unlink()
        assert fc.get_scene(scene.id).name == "kept"


def _ignore(f):
    try:
        f()
    except cspace.CspaceError:
        pass


def test_every_problem_type_has_its_class():
    for slug, cls in cspace.PROBLEM_CLASSES.items():
        e = cspace.errors.error_from_problem(
            503, {"type": "/problems/" + slug, "title": "t", "detail": "d", "status": 503,
                  "errors": [{"pointer": "/x", "message": "m"}], "code": "c"}, "2")
        assert type(e) is cls and isinstance(e, cspace.CspaceError)
        assert e.errors == [cspace.FieldError("/x", "m")] and e.retry_after == 2.0
        assert getattr(cspace, cls.__name__) is cls
    unknown = cspace.errors.error_from_problem(418, {"type": "/problems/teapot", "detail": "d"})
    assert type(unknown) is cspace.CspaceError
    # Every slug the server's source can send is known to the client.
    sent = set()
    for src in (ROOT / "server" / "src").glob("*.cpp"):
        sent |= set(re.findall(r'\b\d{3},\s*"([a-z]+(?:-[a-z]+)+)"', src.read_text()))
        sent |= set(re.findall(r'[?:]\s*"([a-z]+(?:-[a-z]+)+)"\s*[,\n]', src.read_text()))
    assert sent and sent <= set(cspace.PROBLEM_CLASSES), sent - set(cspace.PROBLEM_CLASSES)


# --- transport -------------------------------------------------------------


def test_keep_alive_reuse_and_reconnect(start_server):
    s = start_server("--read-timeout-s", "1")
    c = cspace.Client(s.url)
    c.health()
    first = c._conn
    for _ in range(20):
        c.health()
    assert c._conn is first  # one connection for all of them
    time.sleep(1.6)  # the server closes the idle connection
    assert c.health()["status"] == "ok"  # and the client opens a new one
    assert c._conn is not first
    c.close()
    with pytest.raises(cspace.TransportError):
        cspace.Client("http://127.0.0.1:9", timeout=2).health()


def test_readme_example_runs(server):
    readme = (ROOT / "clients" / "python" / "README.md").read_text()
    code = re.search(r"```python\n(.*?)```", readme, re.S).group(1)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                         env={**os.environ, "CSPACE_URL": server.url,
                              "PYTHONPATH": str(ROOT / "clients" / "python")})
    assert out.returncode == 0, out.stderr
    assert "path found" in out.stdout
