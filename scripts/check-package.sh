#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the Debian packages (`make package`), installs them with apt-get as a user would, runs
# the installed attcal on its demo, and removes them again. For CI, on a throwaway machine: it
# installs into /usr. Usage: scripts/check-package.sh [BUILD_DIR]
set -euo pipefail
build_dir=${1:-build}
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

(cd "$build_dir" && cpack)
debs=("$build_dir"/attcal_*.deb "$build_dir"/attcal-dev_*.deb)
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${debs[@]/#/./}"
trap 'DEBIAN_FRONTEND=noninteractive $sudo apt-get remove -y -qq attcal attcal-dev' EXIT

out=$(mktemp -d)
(cd "$out" && /usr/bin/attcal --version && /usr/bin/attcal demo --out demo-out > report.txt)
grep -q "Table 3" "$out/report.txt"
test -s "$out/demo-out/summary.json"
grep -q "leeoniya/uPlot" "$out/demo-out/report.html"   # the chart library, embedded from /usr/share/attcal/report
test -f /usr/share/man/man1/attcal-run.1.gz
zcat /usr/share/man/man1/attcal-run.1.gz | grep -q "strict"
test -f /usr/share/doc/attcal/survey-file.md
pkg-config --exists attcal
echo "check-package: the installed attcal ran its demo ($out/demo-out)"
