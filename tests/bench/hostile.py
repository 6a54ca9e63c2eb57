#!/usr/bin/env python3
"""Hostile-client figures for the real server on 127.0.0.1 (issues 18, 19).

  1. /v1/health latency (p50, p99, max over 200 requests) while 70 clients
     post expensive 2D sums at once, and beside 1000 idle connections;
  2. the server's peak resident memory (VmHWM) for one body of 1, 4 and
     16 MB, each in a fresh server, and for 32 concurrent 16 MB bodies.

Usage: tests/bench/hostile.py [SERVER=build/bin/cspace-server]. Standard
library only; prints one line per figure."""
import json, math, os, socket, subprocess, sys, tempfile, threading, time, http.client

SERVER = sys.argv[1] if len(sys.argv) > 1 else "build/bin/cspace-server"


def start(extra=()):
    work = tempfile.mkdtemp()
    p = subprocess.Popen([SERVER, "--port", "0", "--data-dir", work + "/data", "--no-demo-scene",
                          "--no-access-log", *extra], stdout=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    return p, int(line.rsplit(":", 1)[1])


def star(n, r, inner):
    return {"outer": [[(r * inner if i % 2 else r) * math.cos(2 * math.pi * i / n),
                       (r * inner if i % 2 else r) * math.sin(2 * math.pi * i / n)] for i in range(n)]}


def post(port, path, body, timeout=120):
    """The answer's status and, for a problem, its code ("503 overloaded")."""
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    try:
        c.request("POST", path, body, {"Content-Type": "application/json"})
        r = c.getresponse()
        text = r.read()
        if r.status < 400:
            return str(r.status)
        try:
            return f"{r.status} {json.loads(text).get('code', '')}".strip()
        except ValueError:
            return f"{r.status} (not JSON)"
    except Exception as e:
        return f"no answer ({type(e).__name__})"
    finally:
        c.close()


def health_latency(port, n=200):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    ms = []
    for _ in range(n):
        t0 = time.perf_counter()
        c.request("GET", "/v1/health")
        c.getresponse().read()
        ms.append(1e3 * (time.perf_counter() - t0))
        time.sleep(0.005)
    ms.sort()
    return ms[len(ms) // 2], ms[int(0.99 * (len(ms) - 1))], ms[-1]


def vm_hwm_mb(pid):
    for line in open(f"/proc/{pid}/status"):
        if line.startswith("VmHWM"):
            return int(line.split()[1]) / 1024
    return float("nan")


def main():
    p, port = start()
    body = json.dumps({"a": star(2000, 10, 0.3), "b": star(400, 2, 0.4), "timeout_ms": 3000})
    statuses = []
    threads = [threading.Thread(target=lambda: statuses.append(post(port, "/v1/minkowski/2d", body)))
               for _ in range(70)]
    for t in threads:
        t.start()
    time.sleep(0.3)
    p50, p99, mx = health_latency(port)
    for t in threads:
        t.join()
    counts = {s: statuses.count(s) for s in sorted(set(statuses))}
    print(f"health beside 70 expensive sums: p50 {p50:.2f} ms  p99 {p99:.2f} ms  max {mx:.2f} ms; "
          f"sum answers by status {counts}")
    idle = [socket.create_connection(("127.0.0.1", port)) for _ in range(1000)]
    p50, p99, mx = health_latency(port)
    print(f"health beside 1000 idle connections: p50 {p50:.2f} ms  p99 {p99:.2f} ms  max {mx:.2f} ms")
    for s in idle:
        s.close()
    p.terminate()
    p.wait()

    def body_of(mb):
        # A polygon of as many vertices as fit in mb megabytes: decoded whole,
        # then refused (too_many_vertices); the peak is the document tree.
        parts, size, i = [], 0, 0
        while size < mb * 1e6 - 64:
            v = f"[{i}.125,{(i * 7919) % 1000}.5]"
            parts.append(v)
            size += len(v) + 1
            i += 1
        return '{"a":{"outer":[' + ",".join(parts) + ']},"b":{"outer":[[0,0],[1,0],[0,1]]}}'
    for mb in (1, 4, 16):
        p, port = start()
        base = vm_hwm_mb(p.pid)
        b = body_of(mb)
        status = post(port, "/v1/minkowski/2d", b)
        peak = vm_hwm_mb(p.pid)
        print(f"one {len(b) / 1e6:.1f} MB body: status {status}, peak RSS {peak:.0f} MB "
              f"(start {base:.0f} MB, {(peak - base) / (len(b) / 1e6):.1f}x the body)")
        p.terminate()
        p.wait()
    p, port = start()
    b = body_of(16)
    statuses = []
    threads = [threading.Thread(target=lambda: statuses.append(post(port, "/v1/minkowski/2d", b)))
               for _ in range(32)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    counts = {s: statuses.count(s) for s in sorted(set(statuses))}
    alive = p.poll() is None
    print(f"32 concurrent 16 MB bodies: peak RSS {vm_hwm_mb(p.pid) if alive else float('nan'):.0f} MB, "
          f"answers by status {counts}, server {'up' if alive else 'DEAD'}")
    p.terminate()
    p.wait()


if __name__ == "__main__":
    main()
