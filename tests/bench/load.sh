#!/usr/bin/env bash
# Load test of the real server on 127.0.0.1 with wrk: GET /v1/health, then
# POST /v1/minkowski/2d with two 16-gons, 64 connections, DURATION seconds
# each, in the same run. Reports requests/s, latency percentiles, errors and
# the server's resident memory over the run, and checks the targets
# (>= 10 000 req/s on the Minkowski route, p99 <= 20 ms, no errors, RSS growth
# <= 10 %); issue 14's (>= 40 000 req/s, p99 <= 5 ms) is reported beside them.
# Usage: tests/bench/load.sh [DURATION=30]; needs build/bin/cspace-server.
set -euo pipefail
cd "$(dirname "$0")/../.."
DURATION="${1:-30}"
SERVER=build/bin/cspace-server
[ -x "$SERVER" ] || { echo "load.sh: build first (make bench)" >&2; exit 2; }
if ! command -v wrk >/dev/null; then
  echo "load.sh: installing wrk (Debian package)" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get install -y wrk >/dev/null
fi
WORK="$(mktemp -d)"
trap 'kill "$PID" 2>/dev/null || true; rm -rf "$WORK"' EXIT
"$SERVER" --port 0 --data-dir "$WORK/data" --no-demo-scene >"$WORK/out" 2>/dev/null &
PID=$!
for _ in $(seq 50); do grep -q listening "$WORK/out" 2>/dev/null && break; sleep 0.1; done
PORT="$(sed -n 's/.*:\([0-9]*\)$/\1/p' "$WORK/out")"
URL="http://127.0.0.1:$PORT"

python3 - "$WORK/body.json" <<'PY'
import json, math, sys
def ngon(n, r, cx, cy, phase):
    return [[cx + r * math.cos(phase + 2 * math.pi * k / n), cy + r * math.sin(phase + 2 * math.pi * k / n)] for k in range(n)]
json.dump({"a": {"outer": ngon(16, 1.0, 0, 0, 0.1)}, "b": {"outer": ngon(16, 0.5, 3, 1, 0.3)}}, open(sys.argv[1], "w"))
PY
cat >"$WORK/post.lua" <<LUA
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
local f = io.open("$WORK/body.json", "r"); wrk.body = f:read("*a"); f:close()
LUA
cat >"$WORK/report.lua" <<'LUA'
done = function(summary, latency, requests)
  io.write(string.format("RESULT requests=%d duration_us=%d non2xx=%d connect=%d read=%d write=%d timeout=%d p50_us=%d p99_us=%d max_us=%d\n",
    summary.requests, summary.duration, summary.errors.status, summary.errors.connect,
    summary.errors.read, summary.errors.write, summary.errors.timeout,
    latency:percentile(50), latency:percentile(99), latency.max))
end
LUA
cat "$WORK/report.lua" >>"$WORK/post.lua"

rss() { awk '/VmRSS/ {print $2}' "/proc/$PID/status"; }
sample() { while kill -0 "$PID" 2>/dev/null; do rss >>"$WORK/rss"; sleep 1; done; }
curl -sf "$URL/v1/minkowski/2d" -d @"$WORK/body.json" >/dev/null  # warm up
RSS0="$(rss)"
sample & SAMPLER=$!
run() {  # name, extra wrk args...
  local name="$1"; shift
  wrk -t2 -c64 -d"${DURATION}s" --timeout 5s "$@" | tee "$WORK/$name.txt" | grep -E "Requests/sec|Latency " || true
}
echo "== GET /v1/health, 64 connections, ${DURATION}s"
run health -s "$WORK/report.lua" "$URL/v1/health"
RSS1="$(rss)"
echo "== POST /v1/minkowski/2d (two 16-gons), 64 connections, ${DURATION}s"
run minkowski -s "$WORK/post.lua" "$URL/v1/minkowski/2d"
RSS2="$(rss)"
kill "$SAMPLER" 2>/dev/null || true
RSSMAX="$(sort -n "$WORK/rss" | tail -1)"

python3 - "$WORK" "$RSS0" "$RSS1" "$RSS2" "$RSSMAX" "$DURATION" <<'PY'
import re, sys
work, rss0, rss1, rss2, rssmax, duration = sys.argv[1], *map(int, sys.argv[2:])
samples = [int(x) for x in open(f"{work}/rss")]
ok = True
for name in ("health", "minkowski"):
    line = [l for l in open(f"{work}/{name}.txt") if l.startswith("RESULT")][0]
    v = dict(kv.split("=") for kv in line.split()[1:])
    v = {k: int(x) for k, x in v.items()}
    rps = v["requests"] / (v["duration_us"] / 1e6)
    errors = v["non2xx"] + v["connect"] + v["read"] + v["write"] + v["timeout"]
    print(f"{name:10s} {rps:10.0f} req/s  p50 {v['p50_us']/1e3:6.2f} ms  p99 {v['p99_us']/1e3:6.2f} ms  "
          f"max {v['max_us']/1e3:7.2f} ms  errors {errors}")
    if errors:
        ok = False
    if name == "minkowski":
        if rps < 10000: print("  FAIL: below 10 000 req/s"); ok = False
        if v["p99_us"] > 20000: print("  FAIL: p99 above 20 ms"); ok = False
        # Issue 14's target, reported beside the script's own (not a failure).
        met = rps >= 40000 and v["p99_us"] <= 5000
        print(f"  issue 14 (>= 40 000 req/s, p99 <= 5 ms): {'met' if met else 'NOT met'} "
              f"({rps:.0f} req/s, p99 {v['p99_us']/1e3:.2f} ms)")
growth = (rss2 - rss1) / rss1 * 100
print(f"resident memory: start {rss0/1024:.1f} MB, after health {rss1/1024:.1f} MB, "
      f"after minkowski {rss2/1024:.1f} MB, peak {rssmax/1024:.1f} MB; growth over the Minkowski run {growth:+.1f} %")
# Once warm (5 s into the Minkowski run, every worker's allocator arena in use).
warm = samples[min(len(samples) - 1, duration + 5)]
print(f"steady state: {warm/1024:.1f} MB five seconds into the Minkowski run, {rss2/1024:.1f} MB at its end "
      f"({(rss2 - warm) / warm * 100:+.1f} %)")
if growth > 10: print("  FAIL: memory grew more than 10 %"); ok = False
print("targets met" if ok else "targets NOT met")
sys.exit(0 if ok else 1)
PY
