#!/usr/bin/env bash
# Configures and builds aeromu into build/ (Release, warnings as errors in CI).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${AEROMU_BUILD_DIR:-$root/build}"
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DAEROMU_WERROR="$werror" "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
