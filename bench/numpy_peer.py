#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The field check as a user might write it with NumPy: the peer of `attcal run` in bench/e2e.sh.

Usage: bench/numpy_peer.py SURVEY.toml

For a survey of RTKLIB llh .pos files and a logger-tagged $PSXN,23 sensor log (what
`attcal simulate` writes by default): the positions read with np.loadtxt, taken to ECEF and to the
ENU frame at antenna 1 with pymap3d, the epochs where every antenna has a fixed solution matched
by time, the attitude of all of them at once from a batched SVD (Wahba's problem, equal weights, no
covariance, no outlier test), the sensor's lines checked against their NMEA checksums with
vectorised byte operations and read with np.loadtxt, put on GPST, interpolated at the epochs with
np.interp (heading unwrapped; not across gaps over max_gap_s), and the sensor - GNSS
differences reduced to the paper's Table 3 (mean, std, rmse per angle), printed in arc seconds.
It writes no files. Angles as attcal's (docs/conventions.md): heading clockwise from north, pitch
bow up, roll starboard down; body frame x starboard, y forward, z up.
"""

import sys
import tomllib
from pathlib import Path

import numpy as np
import pymap3d

GPST_MINUS_UTC_S = 18.0  # leap seconds since 2017


def read_pos(path):
    """Times (s, GPST, from the file's first day) and lat, lon, height of the fixed (Q = 1) records."""
    date, clock = np.loadtxt(path, comments="%", usecols=(0, 1), dtype=str, unpack=True)
    lat, lon, h, q = np.loadtxt(path, comments="%", usecols=(2, 3, 4, 5), unpack=True)
    stamp = np.char.add(np.char.add(np.char.replace(date, "/", "-"), "T"), clock).astype("datetime64[ms]")
    t = (stamp - stamp[0].astype("datetime64[D]")).astype(np.float64) / 1e3
    fixed = q == 1
    return t[fixed], lat[fixed], lon[fixed], h[fixed]


def read_psxn(path):
    """Stamps (s, UTC, from the first stamp's day) and roll, pitch, heading (deg) of the $PSXN,23
    lines whose NMEA checksum is right."""
    data = np.fromfile(path, dtype=np.uint8)
    ends = np.flatnonzero(data == ord("\n"))
    starts = np.concatenate(([0], ends[:-1] + 1))
    # Lines with one '$', one '*' after it and two hex digits after that: the XOR of the bytes
    # between '$' and '*' against those digits.
    dollar, star = np.flatnonzero(data == ord("$")), np.flatnonzero(data == ord("*"))
    line_d, line_s = np.searchsorted(ends, dollar), np.searchsorted(ends, star)
    n = ends.size
    ok = (np.bincount(line_d, minlength=n)[:n] == 1) & (np.bincount(line_s, minlength=n)[:n] == 1)
    d, s = np.zeros(n, np.int64), np.zeros(n, np.int64)
    d[line_d[line_d < n]], s[line_s[line_s < n]] = dollar[line_d < n], star[line_s < n]
    ok &= (s > d + 1) & (ends - s == 3)
    lines = np.flatnonzero(ok)
    xor = np.bitwise_xor.reduceat(data, np.stack([d[lines] + 1, s[lines]], axis=1).ravel())[::2]
    hexdigit = lambda c: np.where(c >= ord("A"), (c | 0x20) - ord("a") + 10, c - ord("0"))
    given = hexdigit(data[s[lines] + 1].astype(np.int64)) * 16 + hexdigit(data[s[lines] + 2].astype(np.int64))
    lines = lines[xor == given]
    text = data.tobytes()
    good = [text[starts[i]:ends[i]].decode("ascii", "replace") for i in lines]
    good = [line for line in good if line[27:36] == " $PSXN,23"]
    roll, pitch, heading = np.loadtxt(good, delimiter=",", usecols=(2, 3, 4), comments="*", unpack=True)
    stamp = np.array([line[:26] for line in good]).astype("datetime64[us]")
    t = (stamp - stamp[0].astype("datetime64[D]")).astype(np.float64) / 1e6
    return t, roll, pitch, heading


def gnss_attitude(antennas, bf):
    """Epoch times and marine heading, pitch, roll (rad) where every antenna has a fixed record."""
    t = antennas[0][0]
    for a in antennas[1:]:
        t = np.intersect1d(t, a[0])
    ecef = []
    for ta, lat, lon, h in antennas:
        i = np.searchsorted(ta, t)
        ecef.append(np.stack(pymap3d.geodetic2ecef(lat[i], lon[i], h[i]), axis=-1))
    lat1, lon1, h1 = (antennas[0][k][np.searchsorted(antennas[0][0], t)] for k in (1, 2, 3))
    # B = sum_i b_i l_i^T over the baselines (LL = ENU at antenna 1, BF relative to antenna 1).
    b = np.zeros((t.size, 3, 3))
    for k in range(1, len(antennas)):
        e, n, u = pymap3d.ecef2enu(ecef[k][:, 0], ecef[k][:, 1], ecef[k][:, 2], lat1, lon1, h1)
        l = np.stack([e, n, u], axis=-1)
        b += np.einsum("i,nj->nij", bf[k] - bf[0], l)
    uu, _, vt = np.linalg.svd(b)
    d = np.ones((t.size, 3))
    d[:, 2] = np.linalg.det(uu) * np.linalg.det(vt)
    r = np.einsum("nij,nj,njk->nik", uu, d, vt)  # R_ll->bf, b = R l
    pitch = np.arctan2(r[:, 1, 2], np.hypot(r[:, 1, 0], r[:, 1, 1]))
    heading = np.mod(np.arctan2(r[:, 1, 0], r[:, 1, 1]), 2 * np.pi)
    roll = np.arctan2(-r[:, 0, 2], r[:, 2, 2])
    return t, heading, pitch, roll


def main(survey_path):
    survey_path = Path(survey_path)
    survey = tomllib.loads(survey_path.read_text())
    here = survey_path.parent
    antennas = [read_pos(here / a["positions"]) for a in survey["antennas"]["antenna"]]
    bf = [np.array(a["xyz_m"], dtype=np.float64) for a in survey["antennas"]["antenna"]]
    t, heading, pitch, roll = gnss_attitude(antennas, bf)

    st, s_roll, s_pitch, s_heading = read_psxn(here / survey["sensor"]["file"])
    st = st + GPST_MINUS_UTC_S - survey["sensor"].get("latency_s", 0.0)
    # Both series count seconds from their first day; the sensor's first day is the GNSS one here.
    keep = (t >= st[0]) & (t <= st[-1])
    i = np.clip(np.searchsorted(st, t), 1, st.size - 1)
    keep &= (st[i] - st[i - 1]) <= survey["sensor"].get("max_gap_s", 0.2)
    t, heading, pitch, roll = t[keep], heading[keep], pitch[keep], roll[keep]
    sensor = {
        "heading": np.mod(np.interp(t, st, np.unwrap(np.radians(s_heading))), 2 * np.pi),
        "pitch": np.interp(t, st, np.radians(s_pitch)),
        "roll": np.interp(t, st, np.radians(s_roll)),
    }
    gnss = {"heading": heading, "pitch": pitch, "roll": roll}
    arcsec = 180.0 / np.pi * 3600.0
    print(f"{t.size} compared epochs")
    for angle in ("heading", "pitch", "roll"):
        diff = sensor[angle] - gnss[angle]
        if angle == "heading":
            diff = np.mod(diff + np.pi, 2 * np.pi) - np.pi
        mean, std = diff.mean(), diff.std()
        print(f"{angle:8s} mean {mean * arcsec:9.2f}\"  std {std * arcsec:8.2f}\"  rmse {np.hypot(mean, std) * arcsec:8.2f}\"")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
