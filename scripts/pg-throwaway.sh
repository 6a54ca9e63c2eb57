#!/usr/bin/env bash
# A throwaway PostgreSQL 15 cluster in a directory, for tests and for
# scripts/cluster.sh. It listens only on a Unix socket in that directory (no
# TCP port to collide with), trusts local connections, and keeps PostgreSQL's
# durable defaults (fsync, synchronous_commit).
#
#   pg-throwaway.sh start DIR   initdb on first use, start, print the store URI
#   pg-throwaway.sh stop DIR    fast shutdown (the data stay for a later start)
#   pg-throwaway.sh reset DIR   stop, remove the data, start afresh (the tests' fixture)
#   pg-throwaway.sh createdb DIR NAME   a new empty database NAME (dropped first if
#                               there); prints its URI
#   pg-throwaway.sh uri DIR     print the URI: postgresql:///cspace?host=DIR&user=cspace
#   pg-throwaway.sh psql DIR DB ARGS...   psql on database DB (the tests hold locks with it)
#
# PostgreSQL refuses to run as root: as root the cluster runs as the
# unprivileged user `postgres` (made by Debian's postgresql package), owning DIR.
set -euo pipefail

usage="usage: pg-throwaway.sh start|stop|reset|uri DIR, or createdb DIR NAME"
cmd=${1:?$usage}
dir=${2:?$usage}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
bin=""
for b in /usr/lib/postgresql/15/bin /usr/lib/postgresql/*/bin; do
  if [ -x "$b/initdb" ]; then bin=$b; break; fi
done
[ -n "$bin" ] || { echo "pg-throwaway: no PostgreSQL server (apt-get install postgresql-15)" >&2; exit 2; }

as_owner=()
if [ "$(id -u)" -eq 0 ]; then
  chown postgres: "$dir"
  as_owner=(runuser -u postgres --)
fi
uri="postgresql:///cspace?host=$dir&user=cspace"

stop() {
  if [ -f "$dir/data/postmaster.pid" ]; then
    "${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -m fast -w -t 60 stop >/dev/null
  fi
}

case "$cmd" in
  uri) echo "$uri" ;;
  createdb)
    name=${3:?$usage}
    [[ $name =~ ^[a-z_][a-z0-9_]*$ ]] || { echo "pg-throwaway: bad database name $name" >&2; exit 2; }
    PGOPTIONS="-c client_min_messages=warning" "${as_owner[@]}" "$bin/psql" -h "$dir" -U cspace \
      -d postgres -qX -v ON_ERROR_STOP=1 \
      -c "DROP DATABASE IF EXISTS $name WITH (FORCE)" -c "CREATE DATABASE $name" >/dev/null
    echo "postgresql:///$name?host=$dir&user=cspace"
    ;;
  psql)
    db=${3:?$usage}
    shift 3
    exec "${as_owner[@]}" "$bin/psql" -h "$dir" -U cspace -d "$db" -qX "$@"
    ;;
  reset)
    stop
    rm -rf "$dir/data"
    exec "$0" start "$dir"
    ;;
  start)
    if [ ! -f "$dir/data/PG_VERSION" ]; then
      "${as_owner[@]}" "$bin/initdb" -D "$dir/data" -U cspace --auth=trust -E UTF8 \
        --locale=C.UTF-8 >"$dir/initdb.log" 2>&1 ||
        { cat "$dir/initdb.log" >&2; exit 1; }
    fi
    "${as_owner[@]}" "$bin/pg_ctl" -D "$dir/data" -l "$dir/postgres.log" -w -t 60 \
      -o "-c listen_addresses= -c unix_socket_directories=$dir -c max_connections=200" \
      start >/dev/null || { tail -20 "$dir/postgres.log" >&2; exit 1; }
    if ! "${as_owner[@]}" "$bin/psql" -h "$dir" -U cspace -d postgres -Atqc \
      "SELECT 1 FROM pg_database WHERE datname = 'cspace'" | grep -q 1; then
      "${as_owner[@]}" "$bin/createdb" -h "$dir" -U cspace cspace
    fi
    echo "$uri"
    ;;
  stop) stop ;;
  *) echo "pg-throwaway: unknown command $cmd; $usage" >&2; exit 2 ;;
esac
