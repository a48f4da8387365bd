#!/usr/bin/env bash
# Installs the Debian packages aeromu builds and tests with (Debian 12 "bookworm").
set -euo pipefail
pkgs=(
  build-essential cmake pkg-config
  libeigen3-dev libsuitesparse-dev libspectra-dev
  cyclonedds-dev cyclonedds-tools
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libspdlog-dev
  libslicot-dev liblapack-dev libblas-dev gfortran
  libplplot-dev plplot-driver-cairo fonts-dejavu-core libmatio-dev
  openssl
  libfftw3-dev
  libceres-dev
  libboost-dev
  clang-14 libfuzzer-14-dev
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
