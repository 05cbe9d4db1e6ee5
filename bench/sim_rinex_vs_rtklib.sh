#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# attcal baselines against RTKLIB's moving-base mode (rnx2rtkp) on a simulated four-antenna
# vessel in raw GNSS: attcal simulate SCENARIO (default data/scenarios/rinex.toml: the paper's
# antennas, 15 min at 1 Hz, GPS L1/L2 and Galileo E1/E5b from the mosaic-X5 base.nav, noise,
# multipath, receiver clocks of up to 1 ms, 3 cycle slips per antenna), then
#   - attcal baselines A1 A2 A3 A4 (all three baselines in one filter, 15 deg mask, the default
#     fix-and-hold), and again with --ambiguity-mode continuous ("attcal-c": RTKLIB's mode here),
#   - attcal baselines DIR/survey.toml ("attcal+h": the default with the surveyed hull, the
#     rigid-body test of fixed candidates, survey sigma_m 5 mm), and
#   - rnx2rtkp with ../shared/data/gnss-real/rtklib-reference/movingbase.conf (movingbase,
#     L1+L2, continuous AR, ratio 3, 15 deg mask), one run per baseline A1 -> Ak.
# Printed per baseline, side by side: fixed epochs of all antenna-1 epochs, and for the fixed
# epochs the RMS of the 3-D error and of the length error (mm) against the truth b = x_k - x_1,
# each antenna at its own reception instant (rinex/reception.csv; both programs compute each
# receiver's geometry at its own reception time) over the fixed epochs within 5 cm, the fixed
# epochs whose 3-D error exceeds 5 cm (wrong integers: a DD wavelength is 19-25 cm) and the
# largest 3-D error. RTKLIB's solution time is the rover's
# tag less its clock (up to 1 ms): it is matched to the nearest tag.
# Usage: bench/sim_rinex_vs_rtklib.sh [BUILD_DIR] [SCENARIO]
set -euo pipefail
build_dir=${1:-build}
here=$(cd "$(dirname "$0")/.." && pwd)
scenario=${2:-$here/data/scenarios/rinex.toml}
ref=$here/../shared/data/gnss-real/rtklib-reference
attcal=$build_dir/apps/attcal/attcal
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3

"$attcal" simulate "$scenario" --out "$tmp/sim" --quiet
nav=$("$py" -c 'import json,sys; print(json.load(open(sys.argv[1]))["rinex"]["navigation"])' "$tmp/sim/truth.json")
obs=$tmp/sim/rinex
"$attcal" baselines "$obs/A1.obs" "$obs/A2.obs" "$obs/A3.obs" "$obs/A4.obs" --nav "$nav" --out "$tmp/a" --quiet
"$attcal" baselines "$obs/A1.obs" "$obs/A2.obs" "$obs/A3.obs" "$obs/A4.obs" --nav "$nav" --out "$tmp/c" --quiet \
  --ambiguity-mode continuous
"$attcal" baselines "$tmp/sim/survey.toml" --out "$tmp/h" --quiet  # with the surveyed hull
for k in 2 3 4; do
  rnx2rtkp -k "$ref/movingbase.conf" -o "$tmp/r_A$k.pos" "$obs/A$k.obs" "$obs/A1.obs" "$nav" >/dev/null 2>&1
done

"$py" - "$tmp" <<'PY'
import sys, numpy as np, pymap3d
tmp = sys.argv[1]
truth = {}  # (tag seconds of day, antenna) -> ECEF at reception
tags = set()
for line in open(f"{tmp}/sim/rinex/reception.csv").readlines()[1:]:
    t, name, clock, x, y, z = line.strip().split(",")
    hh, mm, ss = t[11:].split(":")
    sod = round(int(hh) * 3600 + int(mm) * 60 + float(ss), 3)
    truth[(sod, name)] = np.array([float(x), float(y), float(z)])
    if name == "A1": tags.add(sod)
def enu_rotation(ecef):
    lat, lon, _ = pymap3d.ecef2geodetic(*ecef)
    la, lo = np.radians(lat), np.radians(lon)
    return np.array([[-np.sin(lo), np.cos(lo), 0],
                     [-np.sin(la) * np.cos(lo), -np.sin(la) * np.sin(lo), np.cos(la)],
                     [np.cos(la) * np.cos(lo), np.cos(la) * np.sin(lo), np.sin(la)]])
def read_pos(path):
    """Epochs of an e/n/u-baseline .pos: (seconds of day, ENU (m), Q); the ENU origin if given."""
    rows, origin = [], None
    for line in open(path):
        if line.startswith("% ref pos"):
            v = line.split(":")[1].split()
            if len(v) >= 3: origin = np.array(list(map(float, v[:3])))
            continue
        if line.startswith("%") or not line.strip(): continue
        f = line.split()
        if "/" in f[0]:  # yyyy/mm/dd hh:mm:ss.sss
            hh, mm, ss = f[1].split(":")
            sod = int(hh) * 3600 + int(mm) * 60 + float(ss)
        else:  # GPS week, seconds of week
            sod = float(f[1]) % 86400.0
        rows.append((sod, np.array(list(map(float, f[2:5]))), int(f[5])))
    return rows, origin
print(f"{len(tags)} epochs of antenna 1; errors of fixed epochs against the truth at each antenna's reception instant")
print(f"  {'':9} {'baseline':8} {'fixed':>17} {'RMS 3-D':>10} {'RMS length':>11} {'> 5 cm':>7} {'max 3-D':>12}")
print(f"  (RMS over the fixed epochs within 5 cm)")
for k in (2, 3, 4):
    for prog, path in (("attcal", f"{tmp}/a/A{k}.pos"), ("attcal-c", f"{tmp}/c/A{k}.pos"), ("attcal+h", f"{tmp}/h/A{k}.pos"),
                       ("rnx2rtkp", f"{tmp}/r_A{k}.pos")):
        rows, origin = read_pos(path)
        fixed, e3, el, wrong = 0, [], [], 0
        for sod, enu, q in rows:
            tag = round(sod)
            if abs(sod - tag) > 0.01 or tag not in tags or (tag, f"A{k}") not in truth or q != 1: continue
            x1, xk = truth[(tag, "A1")], truth[(tag, f"A{k}")]
            r = enu_rotation(origin if origin is not None else x1)
            b = r @ (xk - x1)
            err = enu - b
            fixed += 1
            e3.append(np.linalg.norm(err)); el.append(np.linalg.norm(enu) - np.linalg.norm(b))
            wrong += np.linalg.norm(err) > 0.05
        e3, el = np.array(e3), np.array(el)
        right = e3 <= 0.05
        rms = lambda v: 1e3 * np.sqrt(np.mean(v ** 2)) if len(v) else float("nan")
        print(f"  {prog:9} A1-A{k}    {fixed:4d}/{len(tags):4d} ({100 * fixed / len(tags):5.1f} %) "
              f"{rms(e3[right]):7.2f} mm {rms(el[right]):8.2f} mm {wrong:7d} {1e3 * e3.max():9.1f} mm")
PY
