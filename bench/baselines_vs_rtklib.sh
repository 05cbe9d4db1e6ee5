#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# attcal baselines against RTKLIB's kinematic mode (rnx2rtkp) on the real mosaic-X5 pair
# (../shared/data/gnss-real/mosaic-x5-1m-static, 301 epochs at 1 Hz, truth 0.9902 m from the
# reference coordinates), with the configurations of ../shared/data/gnss-real/rtklib-reference:
# all signals (kinematic.conf; RTKLIB also uses GLONASS, attcal does not) and GPS L1 only
# (kinematic_L1_gps.conf). The two programs run in alternating rounds, N of each, in the same
# session; printed side by side: fix rate, mean length of the fixed epochs and its scatter
# (sample sd) and their mean against the truth, and the median wall and CPU (user + system)
# time of a run, per epoch, and RTKLIB/attcal ratios: of the medians, and the median of the
# rounds' own ratios (a round's two runs share the machine's state of the moment). Times come
# from the kernel's accounting of the child (wait4: microseconds, where /usr/bin/time prints
# hundredths, too coarse for a 0.1 s run). On a loaded machine the wall time waits for a core;
# the CPU time is the work done.
# Usage: bench/baselines_vs_rtklib.sh [BUILD_DIR] [N]
set -euo pipefail
build_dir=${1:-build}
n=${2:-5}
here=$(cd "$(dirname "$0")/.." && pwd)
data=$here/../shared/data/gnss-real/mosaic-x5-1m-static
ref=$here/../shared/data/gnss-real/rtklib-reference
attcal=$build_dir/apps/attcal/attcal
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
# Runs a command with its output discarded; prints its wall, user and system seconds.
timed() {
  "$py" - "$@" <<'PY'
import os, sys, time
start = time.perf_counter()
pid = os.fork()
if pid == 0:
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    os.dup2(null, 2)
    os.execvp(sys.argv[1], sys.argv[1:])
_, status, usage = os.wait4(pid, 0)
if status != 0: sys.exit(f"{sys.argv[1]} failed ({status})")
print(f"{time.perf_counter() - start:.6f} {usage.ru_utime:.6f} {usage.ru_stime:.6f}")
PY
}
# Fix rate, mean and sd of the fixed lengths (m) of attcal's baselines.csv or RTKLIB's xyz .pos.
stats() {
  "$py" - "$1" "$2" "$data" <<'PY'
import sys, numpy as np, pymap3d
kind, path, data = sys.argv[1:4]
def ecef(f):
    lat, lon, h = map(float, open(f).read().split()[:3])
    return np.array(pymap3d.geodetic2ecef(lat, lon, h))
base = ecef(data + "/base_position.txt")
truth = np.linalg.norm(ecef(data + "/rover_position.txt") - base)
lengths, epochs = [], 0
for line in open(path):
    if kind == "attcal":
        if line.startswith("time_gpst"): continue
        f = line.strip().split(",")
        epochs += 1
        if f[9] == "fixed": lengths.append(np.linalg.norm([float(f[3]), float(f[4]), float(f[5])]))
    else:
        if line.startswith("%") or not line.strip(): continue
        f = line.split()
        epochs += 1
        if f[5] == "1": lengths.append(np.linalg.norm(np.array(list(map(float, f[2:5]))) - base))
l = np.array(lengths)
print(f"{len(l)} {epochs} {l.mean():.5f} {1e3 * l.std(ddof=1):.3f} {1e3 * (l.mean() - truth):+.3f} {truth:.5f}")
PY
}

for variant in all L1; do
  if [ "$variant" = all ]; then
    conf=$ref/kinematic.conf
    opts=()
    label="all systems (GPS GLONASS Galileo BeiDou QZSS), attcal all signals, RTKLIB L1+L2/E5b/B2I"
  else
    conf=$ref/kinematic_L1_gps.conf
    opts=(--systems G --signals G1C)
    label="GPS L1 C/A only"
  fi
  : >"$tmp/a.runs"
  : >"$tmp/r.runs"
  for _ in $(seq "$n"); do
    timed "$attcal" baselines "$data/base.obs" "$data/rover.obs" \
      --nav "$data/base.nav" --out "$tmp/a" --quiet "${opts[@]}" >>"$tmp/a.runs"
    timed rnx2rtkp -k "$conf" -o "$tmp/r.pos" "$data/rover.obs" "$data/base.obs" "$data/base.nav" >>"$tmp/r.runs"
  done
  # Each round's RTKLIB/attcal CPU ratio.
  rr=$(paste "$tmp/a.runs" "$tmp/r.runs" | awk '{print ($5 + $6) / ($2 + $3)}' | median)
  aw=$(awk '{print $1}' "$tmp/a.runs" | median); ac=$(awk '{print $2 + $3}' "$tmp/a.runs" | median)
  rw=$(awk '{print $1}' "$tmp/r.runs" | median); rc=$(awk '{print $2 + $3}' "$tmp/r.runs" | median)
  read -r af ae am asd adiff truth < <(stats attcal "$tmp/a/baselines.csv")
  read -r rf re rm rsd rdiff _ < <(stats rtklib "$tmp/r.pos")
  echo "$label, $n alternating rounds, truth $truth m:"
  printf '  %-9s fixed %3d/%3d (%5.1f %%)  length %s m  sd %6.3f mm  mean-truth %+7.3f mm  %6.3f s wall %6.3f s CPU  %.2f ms CPU/epoch\n' \
    attcal "$af" "$ae" "$(echo "100 * $af / $ae" | bc -l)" "$am" "$asd" "$adiff" "$aw" "$ac" "$(echo "1000 * $ac / $ae" | bc -l)"
  printf '  %-9s fixed %3d/%3d (%5.1f %%)  length %s m  sd %6.3f mm  mean-truth %+7.3f mm  %6.3f s wall %6.3f s CPU  %.2f ms CPU/epoch\n' \
    rnx2rtkp "$rf" "$re" "$(echo "100 * $rf / $re" | bc -l)" "$rm" "$rsd" "$rdiff" "$rw" "$rc" "$(echo "1000 * $rc / $re" | bc -l)"
  printf '  RTKLIB/attcal time: %.2f wall, %.2f CPU of the medians; median of the rounds'"'"' CPU ratios %.2f (the issue asks >= 3)\n' \
    "$(echo "$rw / $aw" | bc -l)" "$(echo "$rc / $ac" | bc -l)" "$rr"
done
