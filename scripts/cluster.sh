#!/usr/bin/env bash
# More than one cspace-server: a throwaway PostgreSQL 15 cluster as the shared
# scene store, N replicas on it, and HAProxy in front with health checks.
#
#   scripts/cluster.sh start DIR [N=2] [PORT=0]   start everything; prints the URL
#   scripts/cluster.sh stop DIR                   stop HAProxy, the replicas, PostgreSQL
#
# DIR holds it all: pg/ (the database; see scripts/pg-throwaway.sh), rK.log
# and rK.pid per replica, haproxy.cfg, and cluster.env (URL=, PORT=, STORE=,
# REPLICA_PORTS=) for scripts that drive the cluster. PORT 0 picks a free
# port. The server binary is $CSPACE_SERVER_BIN, else build/bin/cspace-server.
#
# Routing: HAProxy sends requests to the replicas whose GET /v1/health is 200
# (the process answers and so does the store), round-robin, and re-sends a
# request whose connection could not be made (a dead replica) to another.
# When the store is down for every replica, requests go to the replicas that
# are alive (GET /v1/health/live): the stateless routes keep answering and
# scene routes answer 503 problem+json from the replica itself. With no
# replica alive, HAProxy answers 503 problem+json (no-replica).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
usage="usage: cluster.sh start DIR [N] [PORT] | stop DIR"
cmd=${1:?$usage}
dir=${2:?$usage}

free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# A process that has not exited (an orphan's zombie, left for an init that may
# not reap it, has).
running() {
  kill -0 "$1" 2>/dev/null && ! grep -q '^State:[[:space:]]*Z' "/proc/$1/status" 2>/dev/null
}

stop() {
  [ -d "$dir" ] || return 0
  if [ -f "$dir/haproxy.pid" ]; then kill "$(cat "$dir/haproxy.pid")" 2>/dev/null || true; fi
  for pidfile in "$dir"/r*.pid; do
    [ -f "$pidfile" ] || continue
    local pid; pid="$(cat "$pidfile")"
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 100); do running "$pid" || break; sleep 0.05; done
    kill -KILL "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
  rm -f "$dir/haproxy.pid"
  "$here/pg-throwaway.sh" stop "$dir/pg"
}

# An error page HAProxy sends as it is: an HTTP response with its headers.
problem_page() {  # status reason slug title detail
  local body
  body=$(printf '{"type":"/problems/%s","title":"%s","status":%d,"detail":"%s","errors":[],"code":"%s"}' \
    "$3" "$4" "$1" "$5" "$3")
  printf 'HTTP/1.1 %d %s\r\nContent-Type: application/problem+json\r\nCache-Control: no-cache\r\nContent-Length: %d\r\nConnection: close\r\n\r\n%s' \
    "$1" "$2" "${#body}" "$body"
}

case "$cmd" in
  stop) stop ;;
  start)
    n=${3:-2}
    port=${4:-0}
    [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "cluster.sh: N must be a positive number" >&2; exit 2; }
    server=${CSPACE_SERVER_BIN:-$root/build/bin/cspace-server}
    [ -x "$server" ] || { echo "cluster.sh: no $server (make build first)" >&2; exit 2; }
    command -v haproxy >/dev/null || { echo "cluster.sh: no haproxy (scripts/install-deps.sh)" >&2; exit 2; }
    mkdir -p "$dir"
    dir="$(cd "$dir" && pwd)"
    stop
    trap 'stop' ERR
    store="$("$here/pg-throwaway.sh" start "$dir/pg")"
    ports=()
    for k in $(seq "$n"); do
      demo=(--no-demo-scene)
      [ "$k" -eq 1 ] && demo=()  # one demo scene for the cluster, not one per replica
      setsid "$server" --port 0 --store "$store" --data-dir "$dir/r$k" --no-access-log \
        "${demo[@]}" >"$dir/r$k.log" 2>&1 < /dev/null &
      echo $! >"$dir/r$k.pid"
      for _ in $(seq 100); do grep -q "listening on" "$dir/r$k.log" && break; sleep 0.1; done
      p="$(sed -n 's/.*listening on http:\/\/[^:]*:\([0-9]*\)$/\1/p' "$dir/r$k.log")"
      [ -n "$p" ] || { echo "cluster.sh: replica $k did not start:" >&2; cat "$dir/r$k.log" >&2; exit 1; }
      ports+=("$p")
    done
    [ "$port" -eq 0 ] && port="$(free_port)"
    problem_page 503 "Service Unavailable" no-replica "No replica available" \
      "no cspace-server replica behind the load balancer answers" >"$dir/503.http"
    problem_page 502 "Bad Gateway" bad-gateway "Bad gateway" \
      "the replica serving the request went away before answering" >"$dir/502.http"
    problem_page 504 "Gateway Timeout" gateway-timeout "Gateway timeout" \
      "the replica serving the request did not answer in time" >"$dir/504.http"
    {
      cat <<CFG
global
  maxconn 4000
  pidfile $dir/haproxy.pid

defaults
  mode http
  timeout connect 2s
  timeout client 60s
  timeout server 120s
  timeout http-keep-alive 10s
  # A connection that could not be made (a dead replica) is tried again on
  # another replica; a request already sent is never re-sent.
  retries 3
  option redispatch 1
  errorfile 502 $dir/502.http
  errorfile 503 $dir/503.http
  errorfile 504 $dir/504.http

frontend cspace
  bind 127.0.0.1:$port
  use_backend ready if { nbsrv(ready) gt 0 }
  default_backend live

# Replicas whose process and store answer.
backend ready
  balance roundrobin
  option httpchk GET /v1/health
  http-check expect status 200
  default-server check inter 500ms fall 2 rise 2
CFG
      for k in $(seq "$n"); do echo "  server r$k 127.0.0.1:${ports[$((k - 1))]}"; done
      cat <<CFG

# Replicas that answer at all: while the store is down for all of them.
backend live
  balance roundrobin
  option httpchk GET /v1/health/live
  http-check expect status 200
  default-server check inter 500ms fall 2 rise 2
CFG
      for k in $(seq "$n"); do echo "  server r$k 127.0.0.1:${ports[$((k - 1))]}"; done
    } >"$dir/haproxy.cfg"
    haproxy -c -q -f "$dir/haproxy.cfg"
    haproxy -D -f "$dir/haproxy.cfg"
    url="http://127.0.0.1:$port"
    for _ in $(seq 100); do
      curl -sf "$url/v1/health" >/dev/null 2>&1 && break
      sleep 0.1
    done
    curl -sf "$url/v1/health" >/dev/null || { echo "cluster.sh: HAProxy does not answer on $url" >&2; exit 1; }
    cat >"$dir/cluster.env" <<ENV
URL=$url
PORT=$port
STORE=$store
REPLICA_PORTS="${ports[*]}"
ENV
    trap - ERR
    echo "$url"
    ;;
  *) echo "cluster.sh: $usage" >&2; exit 2 ;;
esac
