#!/usr/bin/env bash
# The main job: installs what is needed, builds, and runs a full analysis of the
# bundled reference wing (models/kth-labwing.toml): modes, flap-to-sensor FRFs,
# p-k flutter with strip theory and with the lifting line.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/deploy/install-deps.sh"
"$root/deploy/build.sh"
aeromu="${AEROMU_BUILD_DIR:-$root/build}/client/aeromu"
model="$root/models/kth-labwing.toml"
echo "== in-vacuum modes"
"$aeromu" modes "$model"
for theory in strip lifting-line; do
  echo "== p-k flutter, $theory"
  "$aeromu" flutter "$model" --speeds 5:30:0.25 --theory "$theory"
done
echo "== FRF y1/delta at 15 m/s, lifting line (every 0.5 Hz)"
"$aeromu" frf "$model" --speed 15 --freqs 0.5:12:0.5 --sensor y1 --theory lifting-line
