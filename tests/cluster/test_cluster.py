"""Replicas behind HAProxy on one PostgreSQL store (scripts/cluster.sh), for real.

Each test starts its own cluster: a throwaway PostgreSQL 15, two cspace-server
replicas (CSPACE_SERVER_BIN, default build/bin/cspace-server) and HAProxy.
"""

import http.client
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "clients" / "python"))
import cspace  # noqa: E402

CLUSTER = str(ROOT / "scripts" / "cluster.sh")
PG = str(ROOT / "scripts" / "pg-throwaway.sh")
SQUARE = {"outer": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]}


def box(x0, y0, x1, y1):
    return {"outer": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]}


def scene_body(name, obstacles):
    return {"name": name, "dimension": 2, "obstacles": obstacles}


class Cluster:
    def __init__(self, path):
        self.dir = path
        env = {}
        for line in (path / "cluster.env").read_text().splitlines():
            k, v = line.split("=", 1)
            env[k] = v.strip('"')
        self.url = env["URL"]
        self.replicas = [f"http://127.0.0.1:{p}" for p in env["REPLICA_PORTS"].split()]

    def pid(self, k):
        return int((self.dir / f"r{k}.pid").read_text())


@pytest.fixture
def cluster():
    # Not under pytest's tmp_path: PostgreSQL runs as user postgres when the
    # tests run as root, and must reach its directory.
    path = pathlib.Path(tempfile.mkdtemp(prefix="cspace-cluster-"))
    path.chmod(0o755)
    out = subprocess.run([CLUSTER, "start", str(path), "2"], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    try:
        yield Cluster(path)
    finally:
        subprocess.run([CLUSTER, "stop", str(path)], capture_output=True, timeout=120)
        shutil.rmtree(path, ignore_errors=True)


class Raw:
    """One keep-alive connection; answers (status, content type, body) and
    None when the connection failed (made again for the next call)."""

    def __init__(self, url):
        host, port = url.rsplit("/", 1)[1].split(":")
        self.host, self.port, self.conn = host, int(port), None

    def call(self, method, path, body=None, headers=None):
        if self.conn is None:
            self.conn = http.client.HTTPConnection(self.host, self.port, timeout=30)
        try:
            data = None if body is None else json.dumps(body).encode()
            self.conn.request(method, path, body=data,
                              headers={"Content-Type": "application/json", **(headers or {})})
            r = self.conn.getresponse()
            payload = r.read()
            if r.getheader("Connection", "").lower() == "close":
                self.close()
            return r.status, r.getheader("Content-Type", ""), payload
        except (OSError, http.client.HTTPException):
            self.close()
            return None

    def close(self):
        if self.conn is not None:
            self.conn.close()
            self.conn = None


def test_write_through_one_replica_read_through_the_other(cluster):
    one, two = (cspace.Client(u) for u in cluster.replicas)
    scene = one.create_scene("shared", [box(2, -1, 3, 1)])
    got = two.get_scene(scene.id)
    assert got.version == 1 and len(got.obstacles) == 1
    # Replica one's cached C-space is keyed by (scene, version) read from the
    # store on each request: a replace through replica two is seen at once.
    first = one.scene_cspace(scene.id, SQUARE)
    assert first.stats["cache"] == "miss" and len(first.obstacles) == 1
    assert one.scene_cspace(scene.id, SQUARE).stats["cache"] == "hit"
    two.replace_scene(scene.id, "shared", [box(2, -1, 3, 1), box(5, -1, 6, 1)], if_version=1)
    after = one.scene_cspace(scene.id, SQUARE)
    assert after.stats["cache"] == "miss" and after.stats["scene_version"] == 2
    assert len(after.obstacles) == 2
    through = cspace.Client(cluster.url)
    assert through.get_scene(scene.id).version == 2
    assert any(s.id == scene.id for s in through.list_scenes().scenes)
    health = through.health()
    assert health["store"] == {"kind": "postgresql", "state": "ok"}


def test_concurrent_conditional_puts_from_16_clients(cluster):
    """16 clients through HAProxy, each reading the scene and replacing the
    version it read (If-Match), retrying on 412: every acknowledged PUT has
    its own version, 2..N+1, no gap, no repeat."""
    scene = cspace.Client(cluster.url).create_scene("contended", [box(0, 0, 1, 1)])
    each, writers = 5, 16
    versions, refused, errors = [], [0], []
    lock = threading.Lock()

    def writer(w):
        c = cspace.Client(cluster.url)
        done = 0
        while done < each:
            seen = c.get_scene(scene.id).version
            try:
                s = c.replace_scene(scene.id, f"writer {w}", [box(0, 0, 1, 1)], if_version=seen)
            except cspace.PreconditionFailed:
                with lock:
                    refused[0] += 1
                continue
            except cspace.CspaceError as e:  # anything else fails the test
                with lock:
                    errors.append(repr(e))
                return
            assert s.version == seen + 1
            with lock:
                versions.append(s.version)
            done += 1

    threads = [threading.Thread(target=writer, args=(w,)) for w in range(writers)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert sorted(versions) == list(range(2, 2 + writers * each))
    assert cspace.Client(cluster.url).get_scene(scene.id).version == 1 + writers * each
    assert refused[0] > 0  # they did contend


def test_replica_killed_mid_load(cluster):
    """SIGKILL one replica while 8 clients write through HAProxy: it routes
    around it; no acknowledged write is lost; the only failures are requests
    the dying replica took, and none comes after HAProxy marks it down.

    Not "at most one per client": until the kernel has closed the killed
    process's listening socket it still accepts connections, so a client's
    next request, sent after the kill, can be taken and dropped as well. That
    teardown took long enough under ASan (its large mappings) for one client
    to lose two requests (CI, stop 29)."""
    stop = threading.Event()
    acked, failures, lock = [], [], threading.Lock()
    failed_at = []

    def client(w):
        raw = Raw(cluster.url)
        i = 0
        while not stop.is_set():
            r = raw.call("POST", "/v1/scenes", scene_body(f"c{w}-{i}", [box(i, 0, i + 1, 1)]))
            with lock:
                if r is not None and r[0] == 201:
                    acked.append((time.monotonic(), json.loads(r[2])["id"]))
                else:
                    failures.append(r and r[0])
                    failed_at.append(time.monotonic())
            i += 1

    threads = [threading.Thread(target=client, args=(w,)) for w in range(8)]
    for t in threads:
        t.start()
    time.sleep(1.0)
    killing_at = time.monotonic()
    os.kill(cluster.pid(1), signal.SIGKILL)
    killed_at = time.monotonic()
    time.sleep(2.0)
    stop.set()
    for t in threads:
        t.join()
    assert all(f in (None, 502) for f in failures), failures
    # HAProxy checks every 500 ms and marks a replica down after 2 failures.
    assert all(killing_at <= t < killed_at + 1.5 for t in failed_at), \
        [t - killed_at for t in failed_at]
    assert sum(1 for t, _ in acked if t > killed_at + 0.5) > 20  # the other replica took over
    reader = cspace.Client(cluster.url)
    for _, scene_id in acked:
        assert reader.get_scene(scene_id).id == scene_id
    assert reader.list_scenes(limit=1).total >= len(acked)


def test_postgres_restarted_under_load(cluster):
    """PostgreSQL stopped under load: scene writes answer 503 problem+json
    (storage) while it is down, stateless routes keep answering 200, and once
    it is back writes succeed; nothing acknowledged is lost, and a scene
    stored without a 201 is one whose COMMIT the shutdown cut off, answered
    503 "may or may not have been stored"."""
    stop = threading.Event()
    writes, sums, lock = [], [], threading.Lock()
    tri = {"outer": [[0, 0], [1, 0], [0, 1]]}

    def writer(w):
        raw = Raw(cluster.url)
        i = 0
        while not stop.is_set():
            sent = time.monotonic()
            r = raw.call("POST", "/v1/scenes", scene_body(f"w{w}-{i}", [box(i, 0, i + 1, 1)]))
            with lock:
                writes.append((sent, time.monotonic(), r))
            i += 1
            time.sleep(0.005)

    def summer():
        raw = Raw(cluster.url)
        while not stop.is_set():
            r = raw.call("POST", "/v1/minkowski/2d", {"a": tri, "b": tri})
            with lock:
                sums.append(r and r[0])
            time.sleep(0.005)

    threads = [threading.Thread(target=writer, args=(w,)) for w in range(4)]
    threads.append(threading.Thread(target=summer))
    for t in threads:
        t.start()
    time.sleep(0.8)
    pg = str(cluster.dir / "pg")
    subprocess.run([PG, "stop", pg], check=True, capture_output=True, timeout=60)
    down_at = time.monotonic()
    time.sleep(2.0)
    up_at = time.monotonic()
    subprocess.run([PG, "start", pg], check=True, capture_output=True, timeout=60)
    started_at = time.monotonic()
    time.sleep(2.0)
    stop.set()
    for t in threads:
        t.join()

    assert sums and all(s == 200 for s in sums), sorted(set(sums), key=str)
    # Sent after the stop returned and answered before the start began.
    during = [r for sent, done, r in writes if sent > down_at and done < up_at]
    assert during, "no write was tried while PostgreSQL was down"
    for r in during:
        assert r is not None and r[0] == 503 and r[1] == "application/problem+json", r
        assert json.loads(r[2])["type"] == "/problems/storage"
    for _, _, r in writes:  # every answer is a 201 or a 503 problem, never anything else
        assert r is not None and (r[0] == 201 or (r[0] == 503 and "problem" in r[1])), r
    after = [r for sent, _, r in writes if sent > started_at + 1.0]
    assert after and all(r[0] == 201 for r in after), [r[0] for r in after]
    reader = cspace.Client(cluster.url)
    acked = [json.loads(r[2])["id"] for _, _, r in writes if r[0] == 201]
    for scene_id in acked:
        reader.get_scene(scene_id)
    unknown = sum(1 for _, _, r in writes
                  if r[0] == 503 and "may or may not" in json.loads(r[2])["detail"])
    stored = reader.list_scenes(limit=1).total - 1  # less the demo scene
    assert len(acked) <= stored <= len(acked) + unknown, (len(acked), stored, unknown)
    assert reader.health()["store"]["state"] == "ok"
