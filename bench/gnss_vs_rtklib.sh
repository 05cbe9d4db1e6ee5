#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# attcal spp against RTKLIB's single mode (rnx2rtkp, tests/gnss/rtklib/single.conf) on the
# 5-minute mosaic-X5 files, in the same run: median wall and CPU (user + system) time of N runs
# each, and their ratios. On a loaded machine the wall time waits for a core; the CPU time is
# the work done.
# Usage: bench/gnss_vs_rtklib.sh [BUILD_DIR] [N]
set -euo pipefail
build_dir=${1:-build}
n=${2:-11}
here=$(cd "$(dirname "$0")/.." && pwd)
data=$here/../shared/data/gnss-real/mosaic-x5-1m-static
conf=$here/tests/gnss/rtklib/single.conf
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
# Runs a command n times; prints "wall cpu" medians in seconds.
measure() {
  for _ in $(seq "$n"); do
    /usr/bin/time -o "$tmp/t" -f "%e %U %S" "$@" >/dev/null 2>&1
    cat "$tmp/t"
  done >"$tmp/runs"
  echo "$(awk '{print $1}' "$tmp/runs" | median) $(awk '{print $2 + $3}' "$tmp/runs" | median)"
}
for obs in base rover; do
  read -r aw ac < <(measure "$build_dir/apps/attcal/attcal" spp "$data/$obs.obs" "$data/base.nav" --out "$tmp/a.pos" --quiet)
  read -r rw rc < <(measure rnx2rtkp -k "$conf" -o "$tmp/r.pos" "$data/$obs.obs" "$data/base.nav")
  printf '%s.obs: attcal spp %.2f s wall, %.3f s CPU; rnx2rtkp single %.2f s wall, %.3f s CPU; RTKLIB/attcal %.1f wall, %.1f CPU\n' \
    "$obs" "$aw" "$ac" "$rw" "$rc" "$(echo "$rw / $aw" | bc -l)" "$(echo "$rc / $ac" | bc -l)"
done
