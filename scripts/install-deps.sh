#!/usr/bin/env bash
# Installs the Debian packages cspace builds and tests with. Idempotent: when
# everything is present it prints nothing and touches nothing; otherwise it runs
# one `apt-get update` and installs only what is missing.
# `install-deps.sh fuzz` also installs clang-15 and libFuzzer (for `make fuzz`).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev
  nlohmann-json3-dev libcpp-httplib-dev libflann-dev
  libgtest-dev libgmock-dev libsqlite3-dev libpolyclipping-dev
  chromium wrk
  python3 python3-pytest python3-numpy libompl-dev
  libpq-dev postgresql-15 haproxy
)
if [ "${1:-}" = fuzz ]; then packages+=(clang-15 libfuzzer-15-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}" >&2
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
