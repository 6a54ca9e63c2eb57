#!/usr/bin/env bash
# Scale-out bench on this machine: throughput through HAProxy with 1 and 2
# replicas sharing one PostgreSQL store (scripts/cluster.sh), beside one
# replica without HAProxy, for stateless sums (two 16-gons) and scene plans
# (a stored room, its C-space cached); then scene write latency (PUT, one
# client, sequential) on SQLite and on PostgreSQL, each a server on its own.
# Every answer is checked: a run with a non-2xx answer or a socket error fails.
# Usage: tests/bench/cluster.sh [DURATION=10] [WRITES=500]; needs build/bin/cspace-server.
set -euo pipefail
shopt -s inherit_errexit
cd "$(dirname "$0")/../.."
DURATION="${1:-10}"
WRITES="${2:-500}"
SERVER="${CSPACE_SERVER_BIN:-build/bin/cspace-server}"
[ -x "$SERVER" ] || { echo "cluster.sh: build first (make build)" >&2; exit 2; }
command -v wrk >/dev/null || { echo "cluster.sh: no wrk (scripts/install-deps.sh)" >&2; exit 2; }
WORK="$(mktemp -d /tmp/cspace-cluster-bench.XXXXXX)"
chmod 755 "$WORK"
PIDS=()
cleanup() {
  scripts/cluster.sh stop "$WORK/c" >/dev/null 2>&1 || true
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  scripts/pg-throwaway.sh stop "$WORK/pg" >/dev/null 2>&1 || true
  rm -rf "$WORK"
}
trap cleanup EXIT

python3 - "$WORK" <<'PY'
import json, math, sys
work = sys.argv[1]
def ngon(n, r, cx, cy, phase):
    return [[cx + r * math.cos(phase + 2 * math.pi * k / n), cy + r * math.sin(phase + 2 * math.pi * k / n)] for k in range(n)]
def box(x0, y0, x1, y1):
    return {"outer": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]}
json.dump({"a": {"outer": ngon(16, 1.0, 0, 0, 0.1)}, "b": {"outer": ngon(16, 0.5, 3, 1, 0.3)}},
          open(f"{work}/sum.json", "w"))
room = [box(2, -3, 3, 2), box(5, -2, 6, 3), box(8, -3, 9, 2), box(-1, -4, 11, -3.5), box(-1, 3.5, 11, 4)]
json.dump({"name": "bench room", "dimension": 2, "obstacles": room}, open(f"{work}/scene.json", "w"))
json.dump({"robot": box(-0.3, -0.3, 0.3, 0.3), "start": [0, 0], "goal": [10, 0],
           "bounds": {"min": [-1, -3.4], "max": [11, 3.4]}, "resolution": 0.1},
          open(f"{work}/plan.json", "w"))
PY
cat >"$WORK/report.lua" <<'LUA'
done = function(summary, latency, requests)
  io.write(string.format("RESULT requests=%d duration_us=%d non2xx=%d connect=%d read=%d write=%d timeout=%d p50_us=%d p99_us=%d\n",
    summary.requests, summary.duration, summary.errors.status, summary.errors.connect,
    summary.errors.read, summary.errors.write, summary.errors.timeout,
    latency:percentile(50), latency:percentile(99)))
end
LUA
post_script() {  # body file -> lua file
  { echo 'wrk.method = "POST"'; echo 'wrk.headers["Content-Type"] = "application/json"'
    echo "local f = io.open(\"$1\", \"r\"); wrk.body = f:read(\"*a\"); f:close()"
    cat "$WORK/report.lua"; } >"$1.lua"
}
post_script "$WORK/sum.json"
post_script "$WORK/plan.json"

ROWS="$WORK/rows"
: >"$ROWS"
# Until the replicas have finished what the last run left in flight (wrk
# stops with 64 requests sent; their computations would queue before the next
# run's and turn some of its requests away with 503).
settle() {
  for r in $REPLICA_PORTS; do
    for _ in $(seq 100); do
      curl -sf "http://127.0.0.1:$r/metrics" |
        awk '/^cspace_admission_(running|waiting) / {s += $2} END {exit s > 0}' && break
      sleep 0.1
    done
  done
}
load() {  # label url path body
  local out
  settle
  out="$(wrk -t2 -c64 -d"${DURATION}s" --timeout 5s -s "$4.lua" "$2$3" | grep RESULT)"
  echo "$1 $3 $out" | tee -a "$ROWS"
}
scene_in() {  # url -> id of a new bench scene, its C-space warmed
  local id
  id="$(curl -sf "$1/v1/scenes" -d @"$WORK/scene.json" | python3 -c 'import json,sys; print(json.load(sys.stdin)["id"])')"
  curl -sf "$1/v1/scenes/$id/plan" -d @"$WORK/plan.json" | python3 -c 'import json,sys; assert json.load(sys.stdin)["status"] == "found"'
  echo "$id"
}

for replicas in 1 2; do
  url="$(scripts/cluster.sh start "$WORK/c" "$replicas")"
  . "$WORK/c/cluster.env"
  id="$(scene_in "$url")"
  for r in $REPLICA_PORTS; do  # every replica's cache warm
    curl -sf "http://127.0.0.1:$r/v1/scenes/$id/plan" -d @"$WORK/plan.json" >/dev/null
  done
  if [ "$replicas" -eq 1 ]; then
    direct="http://127.0.0.1:$REPLICA_PORTS"
    load "direct-1" "$direct" /v1/minkowski/2d "$WORK/sum.json"
    load "direct-1" "$direct" "/v1/scenes/$id/plan" "$WORK/plan.json"
  fi
  load "haproxy-$replicas" "$url" /v1/minkowski/2d "$WORK/sum.json"
  load "haproxy-$replicas" "$url" "/v1/scenes/$id/plan" "$WORK/plan.json"
  scripts/cluster.sh stop "$WORK/c" >/dev/null
done

# Write latency: one client, WRITES sequential PUTs of one scene, per store.
pg="$(scripts/pg-throwaway.sh start "$WORK/pg")"
# Not in a command substitution: its subshell would keep the pid from cleanup.
start_server() {  # label flags...; sets url
  local label="$1"; shift
  "$SERVER" --port 0 --no-access-log --no-demo-scene "$@" >"$WORK/$label.out" 2>&1 &
  PIDS+=($!)
  for _ in $(seq 100); do grep -q listening "$WORK/$label.out" && break; sleep 0.1; done
  url="$(sed -n 's/.*listening on \(http:.*\)$/\1/p' "$WORK/$label.out")"
}
start_server sqlite --data-dir "$WORK/sqlite"
sqlite_url="$url"
start_server postgresql --data-dir "$WORK/pgserver" --store "$pg"
pg_url="$url"

python3 - "$ROWS" "$WORK/scene.json" "$WRITES" "sqlite=$sqlite_url" "postgresql=$pg_url" <<'PY'
import http.client, json, sys, time, urllib.parse
rows, scene_file, writes = sys.argv[1], sys.argv[2], int(sys.argv[3])
scene = json.load(open(scene_file))
ok = True
print()
print("| route | 1 replica, direct | 1 replica via HAProxy | 2 replicas via HAProxy |")
print("| --- | --- | --- | --- |")
table = {}
for line in open(rows):
    label, path, _, *kv = line.split()
    v = {k: int(x) for k, x in (s.split("=") for s in kv)}
    errors = v["non2xx"] + v["connect"] + v["read"] + v["write"] + v["timeout"]
    if errors:
        ok = False
    route = "scene plan" if "/plan" in path else "16-gon sum"
    kinds = ", ".join(f"{v[k]} {k}" for k in ("non2xx", "connect", "read", "write", "timeout") if v[k])
    table.setdefault(route, {})[label] = (
        f"{v['requests'] / (v['duration_us'] / 1e6):,.0f} req/s, p50 {v['p50_us'] / 1e3:.2f} ms, "
        f"p99 {v['p99_us'] / 1e3:.2f} ms" + (f", errors: {kinds}" if errors else ""))
for route, cells in table.items():
    print(f"| {route} | {cells.get('direct-1', '-')} | {cells.get('haproxy-1', '-')} | "
          f"{cells.get('haproxy-2', '-')} |")
print()
print(f"| store | scene PUT p50 | p99 | ({writes} sequential PUTs, one client) |")
print("| --- | --- | --- | --- |")
for arg in sys.argv[4:]:
    name, url = arg.split("=", 1)
    u = urllib.parse.urlsplit(url)
    c = http.client.HTTPConnection(u.hostname, u.port)
    body = json.dumps(scene)
    c.request("POST", "/v1/scenes", body, {"Content-Type": "application/json"})
    r = c.getresponse()
    sid = json.loads(r.read())["id"]
    times = []
    for i in range(writes):
        t0 = time.perf_counter()
        c.request("PUT", f"/v1/scenes/{sid}", body,
                  {"Content-Type": "application/json", "If-Match": f'"{i + 1}"'})
        r = c.getresponse()
        payload = r.read()
        times.append(time.perf_counter() - t0)
        if r.status != 200 or json.loads(payload)["version"] != i + 2:
            print(f"  FAIL: {name} PUT {i}: {r.status} {payload[:200]!r}")
            ok = False
            break
    times.sort()
    print(f"| {name} | {times[len(times) // 2] * 1e3:.2f} ms | "
          f"{times[min(len(times) - 1, int(len(times) * 0.99))] * 1e3:.2f} ms | |")
print()
print("all answers checked" if ok else "FAILED: some answers were errors")
sys.exit(0 if ok else 1)
PY
