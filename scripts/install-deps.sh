#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian packages attcal needs to build and test, only those that are missing.
# Idempotent; uses sudo when not run as root.
set -euo pipefail

packages=(
  cmake ninja-build g++ make
  libeigen3-dev libgeographiclib-dev libfmt-dev nlohmann-json3-dev libtomlplusplus-dev libcli11-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev
  pkg-config dpkg-dev file
  libgoogle-perftools-dev  # tcmalloc, the attcal executable's allocator (cmake/AttcalAllocator.cmake)
  rtklib  # rnx2rtkp: the peer solutions the gnss tests compare against
  chromium
  python3-numpy python3-pymap3d  # bench/numpy_peer.py: the NumPy peer of bench/e2e.sh (not part of make test)
)
# Node.js and npm: the report's chart library (npm ci at build time) and the browser test's driver.
# Debian's packages, unless a node and an npm are already on PATH (another distribution of them).
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
