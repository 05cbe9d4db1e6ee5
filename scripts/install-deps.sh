#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian packages attcal needs to build and test, only those that are missing.
# Idempotent; uses sudo when not run as root.
set -euo pipefail

packages=(
  cmake ninja-build g++ make
  libeigen3-dev libgeographiclib-dev libfmt-dev nlohmann-json3-dev libtomlplusplus-dev libcli11-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  pkg-config dpkg-dev file
  rtklib  # rnx2rtkp: the peer solutions the gnss tests compare against
)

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
