#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# End-to-end benchmark (bench/README.md): `attcal run` on a simulated 24 h trial (bench/day.toml:
# 10 Hz GNSS x 4 antennas, 33 Hz sensor, 665 MB of text) and on its first 2 h (bench/h2.toml),
# and the NumPy peer (bench/numpy_peer.py) on the same 2 h, measured in one session with
# /usr/bin/time -v (wall clock, CPU, peak resident set), REPS rounds, the programs taking turns
# within each round so that the machine's load affects them alike. The trials are simulated into
# DATA_DIR once (default: BUILD_DIR/bench-data; never into the source tree).
# Usage: bench/e2e.sh [BUILD_DIR] [DATA_DIR] [REPS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build_dir=${1:-build}
data_dir=${2:-$build_dir/bench-data}
reps=${3:-3}
attcal=$build_dir/apps/attcal/attcal
python=/usr/bin/python3  # Debian's, with python3-numpy and python3-pymap3d

mkdir -p "$data_dir"
for trial in day h2; do
  if [ ! -f "$data_dir/$trial/survey.toml" ]; then
    echo "simulating $here/$trial.toml into $data_dir/$trial"
    "$attcal" simulate "$here/$trial.toml" --out "$data_dir/$trial" >/dev/null
  fi
done
echo "inputs: day $(du -cb "$data_dir"/day/gnss/*.pos "$data_dir"/day/mru/* | tail -1 | cut -f1) bytes," \
     "h2 $(du -cb "$data_dir"/h2/gnss/*.pos "$data_dir"/h2/mru/* | tail -1 | cut -f1) bytes"

log=$(mktemp)
trap 'rm -f "$log"' EXIT
# measure LABEL COMMAND...: one run; prints "LABEL wall_s cpu_s peak_MB".
measure() {
  local label=$1
  shift
  /usr/bin/time -v "$@" >/dev/null 2>"$log" || { cat "$log"; exit 1; }
  awk -v label="$label" '
    /Elapsed \(wall clock\)/ { n = split($NF, p, ":"); wall = (n == 3) ? p[1] * 3600 + p[2] * 60 + p[3] : p[1] * 60 + p[2] }
    /User time/ { cpu += $NF } /System time/ { cpu += $NF }
    /Maximum resident set size/ { rss = $NF / 1024 }
    END { printf "%-10s %8.2f %8.2f %8.0f\n", label, wall, cpu, rss }' "$log"
}

results=$(mktemp)
trap 'rm -f "$log" "$results"' EXIT
printf "%-10s %8s %8s %8s\n" run wall_s cpu_s peak_MB
for ((r = 1; r <= reps; ++r)); do
  measure attcal-24h "$attcal" run "$data_dir/day/survey.toml" --out "$data_dir/day-out" --quiet | tee -a "$results"
  measure attcal-2h "$attcal" run "$data_dir/h2/survey.toml" --out "$data_dir/h2-out" --quiet | tee -a "$results"
  measure numpy-2h "$python" "$here/numpy_peer.py" "$data_dir/h2/survey.toml" | tee -a "$results"
done
# Per round, NumPy's time over attcal's on the same 2 h; then the quietest (smallest) numbers.
awk '
  { wall[$1, ++n[$1]] = $2; cpu[$1, n[$1]] = $3; rss[$1] = ($4 > rss[$1]) ? $4 : rss[$1]
    if (!($1 in best) || $2 < best[$1]) best[$1] = $2
    if (!($1 in bestcpu) || $3 < bestcpu[$1]) bestcpu[$1] = $3 }
  END {
    for (i = 1; i <= n["numpy-2h"]; ++i)
      printf "round %d: numpy-2h / attcal-2h wall %.2f, cpu %.2f\n", i, wall["numpy-2h", i] / wall["attcal-2h", i],
             cpu["numpy-2h", i] / cpu["attcal-2h", i]
    for (k in best) printf "quietest %-10s wall %.2f s, cpu %.2f s, peak %.0f MB\n", k, best[k], bestcpu[k], rss[k]
  }' "$results"
