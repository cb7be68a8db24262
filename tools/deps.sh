#!/bin/sh
# deps.sh: install the Debian packages (and the npm glTF validator) the build and the tests
# need. Idempotent and fast when everything is present: one dpkg-query, no network.
# Usage: tools/deps.sh [--check]   (--check: exit 1 when something is missing, install nothing)
set -eu
PKGS="gcc g++ make pkg-config libglpk-dev libcgal-dev libgmp-dev libmpfr-dev libcjson-dev \
libcmocka-dev liblapacke-dev libopenblas-dev libhpdf-dev libtinygltf-dev nlohmann-json3-dev \
libstb-dev coinor-libcbc-dev coinor-libclp-dev qpdf poppler-utils clang-14 libclang-rt-14-dev \
valgrind python3 bc"
here=$(cd "$(dirname "$0")/.." && pwd)
missing=""
for p in $PKGS; do
    if ! dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null | grep -q '^ii'; then
        missing="$missing $p"
    fi
done
# Node.js and npm may come from Debian or from another packaging of Node: accept any.
command -v npm >/dev/null 2>&1 || missing="$missing nodejs npm"
validator="$here/build/npm/node_modules/gltf-validator/package.json"
if [ "${1:-}" = "--check" ]; then
    [ -z "$missing" ] && [ -f "$validator" ] && exit 0
    exit 1
fi
if [ -n "$missing" ]; then
    echo "deps: installing:$missing" >&2
    if [ "$(id -u)" != 0 ]; then
        echo "deps: not root; run as root or install:$missing" >&2
        exit 2
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >&2
    # shellcheck disable=SC2086
    apt-get install -y -qq --no-install-recommends $missing >&2
fi
if [ ! -f "$validator" ]; then
    echo "deps: installing the Khronos glTF validator (npm gltf-validator) into build/npm" >&2
    mkdir -p "$here/build/npm"
    (cd "$here/build/npm" && [ -f package.json ] || echo '{"name":"tg-tools","private":true}' > "$here/build/npm/package.json")
    (cd "$here/build/npm" && npm install --silent --no-audit --no-fund gltf-validator@2.0.0-dev.3.10 >&2) || {
        echo "deps: npm install gltf-validator failed" >&2
        exit 2
    }
fi
exit 0
