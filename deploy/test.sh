#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite (CTest).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
cd "${AEROMU_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j2 --timeout 600
