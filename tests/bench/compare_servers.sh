#!/usr/bin/env bash
# Usage: tests/bench/compare_servers.sh SERVER_BINARY: requests/s and p50/p99 of GET /v1/health,
# POST /v1/minkowski/2d (two 16-gons) and POST /v1/cspace/2d (tests/data/cspace2d_l_and_box.json)
# through the real server on loopback with wrk (64 connections, 10 s per route). Run it on two
# builds (before and after a change), alternating, to compare what a client sees.
set -euo pipefail
SERVER="$1"; WORK="$(mktemp -d)"
"$SERVER" --port 0 --data-dir "$WORK/data" --no-demo-scene --no-access-log >"$WORK/out" 2>/dev/null &
PID=$!; trap 'kill $PID; rm -rf $WORK' EXIT
for _ in $(seq 50); do grep -q listening "$WORK/out" 2>/dev/null && break; sleep 0.1; done
PORT="$(sed -n 's/.*:\([0-9]*\)$/\1/p' "$WORK/out")"
python3 - "$WORK" "$(dirname "$0")/../data/cspace2d_l_and_box.json" <<'PY'
import json, math, sys
w=sys.argv[1]
def ngon(n, r, cx, cy, phase):
    return [[cx + r * math.cos(phase + 2 * math.pi * k / n), cy + r * math.sin(phase + 2 * math.pi * k / n)] for k in range(n)]
json.dump({"a": {"outer": ngon(16, 1.0, 0, 0, 0.1)}, "b": {"outer": ngon(16, 0.5, 3, 1, 0.3)}}, open(w+"/m.json", "w"))
json.dump(json.load(open(sys.argv[2])), open(w+"/c.json","w"))
for name in ["m","c"]:
    body=open(w+f"/{name}.json").read()
    open(w+f"/{name}.lua","w").write('wrk.method="POST"\nwrk.headers["Content-Type"]="application/json"\nwrk.body=' + json.dumps(body) + '\n')
PY
for route in health m:/v1/minkowski/2d c:/v1/cspace/2d; do
  if [ "$route" = health ]; then
    out=$(wrk -t2 -c64 -d10s --latency "http://127.0.0.1:$PORT/v1/health")
  else
    out=$(wrk -t2 -c64 -d10s --latency -s "$WORK/${route%%:*}.lua" "http://127.0.0.1:$PORT${route#*:}")
  fi
  echo "$route: $(echo "$out" | grep -E 'Requests/sec' ) p50 $(echo "$out" | awk '/ 50%/{print $2}') p99 $(echo "$out" | awk '/ 99%/{print $2}') $(echo "$out" | grep -E 'Non-2xx|Socket errors' | tr '\n' ' ')"
done
