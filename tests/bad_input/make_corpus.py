#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the bad-input corpus under tests/bad_input/cases/ from the good files in common/.

common/ holds the first 10 epochs of data/demo (four RTKLIB .pos files, 1 Hz) and the 340 sensor
lines ($PSXN,23, 33 Hz) that cover them. Each case is a folder with a survey.toml and the one
malformed input it is about; the other inputs are the good ones in common/. The files are
committed; this script is their provenance (python3 make_corpus.py rewrites them byte for byte:
the binary junk comes from a fixed seed).
"""
import os
import random
import shutil

HERE = os.path.dirname(os.path.abspath(__file__))
COMMON = os.path.join(HERE, "common")
CASES = os.path.join(HERE, "cases")

GEOMETRY = [
    ("A1", "[0.0, 0.0, 0.0]"),
    ("A2", "[0.1993, 14.3875, -0.0024]"),
    ("A3", "[15.0519, 0.1483, -0.1075]"),
    ("A4", "[14.8971, 14.2538, 0.8699]"),
]


def read(path):
    with open(os.path.join(COMMON, path), "rb") as f:
        return f.read()


def pos_lines(antenna):
    return read(f"gnss/{antenna}.pos").decode().splitlines(keepends=True)


HEADER = 9  # comment lines before the data in common/gnss/*.pos


def sensor_lines():
    return read("mru/mru.nmea").decode().splitlines(keepends=True)


def nmea(body):
    """'$BODY*hh' with a correct checksum."""
    c = 0
    for ch in body:
        c ^= ord(ch)
    return f"${body}*{c:02X}"


def survey(name, *, files=None, geometry=None, sensor="../../common/mru/mru.nmea", antennas_extra="",
           antenna_extra=None, gnss="", sensor_extra="", head="", gnss_format="rtklib-pos"):
    """A survey for case `name`; files maps antenna name to a path relative to the case."""
    files = files or {}
    antenna_extra = antenna_extra or {}
    geometry = geometry or GEOMETRY
    out = [f"# bad-input case {name} (make_corpus.py)\n", head, "[antennas]\n", 'frame = "xstbd-yfwd-zup"\n',
           "sigma_m = 0.005\n", antennas_extra]
    for antenna, xyz in geometry:
        path = files.get(antenna, f"../../common/gnss/{antenna}.pos")
        out += ["\n[[antennas.antenna]]\n", f'name = "{antenna}"\n', f"xyz_m = {xyz}\n", f'positions = "{path}"\n',
                antenna_extra.get(antenna, "")]
    out += ["\n[gnss]\n", f'format = "{gnss_format}"\n', 'min_quality = "fix"\n', gnss]
    out += ["\n[sensor]\n", f'file = "{sensor}"\n', 'format = "nmea"\n', 'time_scale = "utc"\n', sensor_extra]
    return "".join(out)


def case(name, own=None, **survey_args):
    """Writes cases/<name>/survey.toml and the case's own files (name -> bytes or str)."""
    d = os.path.join(CASES, name)
    os.makedirs(d, exist_ok=True)
    for fname, content in (own or {}).items():
        data = content.encode() if isinstance(content, str) else content
        with open(os.path.join(d, fname), "wb") as f:
            f.write(data)
    if "survey_text" in survey_args:
        text = survey_args["survey_text"]
    else:
        text = survey(name, **survey_args)
    with open(os.path.join(d, "survey.toml"), "wb") as f:
        f.write(text.encode() if isinstance(text, str) else text)


def write_common_csv():
    """common/csv/<antenna>.csv: the same records as common/gnss/*.pos in the position CSV."""
    os.makedirs(os.path.join(COMMON, "csv"), exist_ok=True)
    for antenna, _ in GEOMETRY:
        rows = ["# " + antenna + ": common/gnss/" + antenna + ".pos as position CSV (make_corpus.py)\n",
                "time_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,quality,satellites\n"]
        for line in pos_lines(antenna)[HEADER:]:
            f = line.split()
            quality = {"1": "fixed", "2": "float"}[f[5]]
            rows.append(f"{f[0].replace('/', '-')}T{f[1]},{f[2]},{f[3]},{f[4]},{f[8]},{f[7]},{f[9]},{quality},{f[6]}\n")
        with open(os.path.join(COMMON, "csv", antenna + ".csv"), "w") as out:
            out.write("".join(rows))


def main():
    write_common_csv()
    if os.path.isdir(CASES):
        shutil.rmtree(CASES)
    rng = random.Random(20240607)
    junk = bytes(rng.randrange(256) for _ in range(3000))
    a2 = pos_lines("A2")
    head, data = a2[:HEADER], a2[HEADER:]
    mru = sensor_lines()

    # --- position files (antenna A2, RTKLIB .pos) ---
    case("pos_empty", {"A2.pos": b""}, files={"A2": "A2.pos"})
    case("pos_binary", {"A2.pos": junk}, files={"A2": "A2.pos"})
    case("pos_junk_after_header", {"A2.pos": "".join(head + data[:5]).encode() + junk + b"\n" + "".join(data[5:]).encode()},
         files={"A2": "A2.pos"})
    case("pos_truncated_last_line", {"A2.pos": "".join(head + data[:-1]) + data[-1][:40]}, files={"A2": "A2.pos"})
    case("pos_crlf_mixed",
         {"A2.pos": "".join(l.replace("\n", "\r\n") if i % 2 else l for i, l in enumerate(head + data))},
         files={"A2": "A2.pos"})
    case("pos_non_monotonic", {"A2.pos": "".join(head + data[5:] + data[:5])}, files={"A2": "A2.pos"})
    case("pos_duplicate_time", {"A2.pos": "".join(head + data[:4] + [data[3]] + data[4:])}, files={"A2": "A2.pos"})

    def field(line, i, value):
        f = line.split()
        f[i] = value
        return "   ".join(f) + "\n"

    nan_huge = list(data)
    nan_huge[1] = field(data[1], 2, "nan")          # latitude NaN
    nan_huge[2] = field(data[2], 3, "inf")          # longitude infinite
    nan_huge[3] = field(data[3], 4, "1e308")        # height huge
    nan_huge[4] = field(data[4], 7, "1e200")        # sdn huge: its square overflows
    nan_huge[5] = field(data[5], 2, "1" + "0" * 400)  # latitude beyond the double range
    case("pos_nan_huge", {"A2.pos": "".join(head + nan_huge)}, files={"A2": "A2.pos"})
    cols = list(data)
    cols[2] = " ".join(data[2].split()[:-1]) + "\n"    # one column short
    cols[6] = data[6].rstrip("\n") + "   7.0\n"       # one column too many
    cols[7] = "2018/11/20\n"                          # a date alone
    case("pos_wrong_columns", {"A2.pos": "".join(head + cols)}, files={"A2": "A2.pos"})
    case("pos_no_header", {"A2.pos": "".join(data)}, files={"A2": "A2.pos"})
    case("pos_missing_file", files={"A2": "no_such_A2.pos"})

    # --- the survey file ---
    case("survey_unknown_key", antennas_extra='colour = "red"\n')
    case("survey_wrong_type", survey_text=survey("survey_wrong_type").replace("sigma_m = 0.005", 'sigma_m = "5 mm"'))
    case("survey_wrong_type_xyz",
         survey_text=survey("survey_wrong_type_xyz").replace("[15.0519, 0.1483, -0.1075]", '[15.0519, "0.1483", -0.1075]'))
    case("survey_missing_sensor", sensor="no_such.nmea")
    case("survey_two_antennas", geometry=GEOMETRY[:2])
    ident = list(GEOMETRY)
    ident[2] = ("A3", GEOMETRY[1][1])
    case("survey_identical_coordinates", geometry=ident)
    case("survey_binary", survey_text=junk[:400])
    case("survey_empty", survey_text="")

    # --- the sensor log ---
    case("sensor_empty", {"mru.nmea": b""}, sensor="mru.nmea")
    case("sensor_binary", {"mru.nmea": junk}, sensor="mru.nmea")
    case("sensor_junk_lines", {"mru.nmea": "".join(mru[:100]).encode() + junk + b"\n" + "".join(mru[100:]).encode()},
         sensor="mru.nmea")
    case("sensor_truncated_last_line", {"mru.nmea": "".join(mru[:-1]) + mru[-1][:45]}, sensor="mru.nmea")
    case("sensor_crlf_mixed", {"mru.nmea": "".join(l.replace("\n", "\r\n") if i % 3 == 0 else l for i, l in enumerate(mru))},
         sensor="mru.nmea")
    case("sensor_non_monotonic", {"mru.nmea": "".join(mru[:50] + mru[150:200] + mru[50:150] + mru[200:])},
         sensor="mru.nmea")
    case("sensor_duplicate_time", {"mru.nmea": "".join(mru[:60] + [mru[59], mru[59]] + mru[60:])}, sensor="mru.nmea")
    bad = list(mru)
    tag = lambda line: line.split(" ", 1)[0]
    bad[10] = f"{tag(mru[10])} {nmea('PSXN,23,nan,0.84,30.47,0.00')}\n"
    bad[20] = f"{tag(mru[20])} {nmea('PSXN,23,1.62,inf,30.47,0.00')}\n"
    bad[30] = f"{tag(mru[30])} {nmea('PSXN,23,1.62,0.84,1e300,0.00')}\n"
    bad[40] = f"{tag(mru[40])} {nmea('PSXN,23,1.62,0.84,' + '9' * 400 + ',0.00')}\n"
    bad[50] = f"{tag(mru[50])} {nmea('PSXN,23,1.62,0.84,30.47,nan')}\n"
    case("sensor_nan_huge", {"mru.nmea": "".join(bad)}, sensor="mru.nmea")
    cols = list(mru)
    cols[10] = f"{tag(mru[10])} {nmea('PSXN,23,1.62,0.84')}\n"               # fields short
    cols[20] = f"{tag(mru[20])} {nmea('PSXN,23,1.62,0.84,30.47,0.00,1,2,3')}\n"  # fields extra
    cols[30] = f"{tag(mru[30])}\n"                                          # a tag alone
    case("sensor_wrong_fields", {"mru.nmea": "".join(cols)}, sensor="mru.nmea")
    case("sensor_bad_time_tags", {"mru.nmea": "".join(
        l if i % 50 else "2018-13-40T99:99:99.000Z " + l.split(" ", 1)[1] for i, l in enumerate(mru))},
         sensor="mru.nmea")
    # --- position CSV (docs/formats/position-csv.md), antenna A2; the others from common/csv ---
    csv_head = "time_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,quality,satellites\n"
    csv_files = {a: "../../common/csv/" + a + ".csv" for a, _ in GEOMETRY}

    def csv_case(name, content):
        case(name, {"A2.csv": content}, files=dict(csv_files, A2="A2.csv"), gnss="", head="",
             **{"gnss_format": "csv"})

    a2csv = read("csv/A2.csv").decode().splitlines(keepends=True)
    csv_case("csv_empty", b"")
    csv_case("csv_binary", junk)
    csv_case("csv_header_only", csv_head)
    csv_case("csv_truncated_last_line", "".join(a2csv[:-1]) + a2csv[-1][:30])
    cols = list(a2csv)
    cols[3] = a2csv[3].rstrip("\n").rsplit(",", 1)[0] + "\n"  # a cell short
    cols[5] = a2csv[5].rstrip("\n") + ",7\n"                   # a cell too many
    cols[7] = a2csv[7].replace(",fixed,", ",nan,")            # a bad quality word
    cols[8] = a2csv[8].split(",", 1)[0] + ",nan,inf,1e400,0.01,0.01,0.01,fixed,9\n"
    csv_case("csv_bad_cells", "".join(cols))

    collinear = [("A1", "[0.0, 0.0, 0.0]"), ("A2", "[0.0, 7.0, 0.0]"), ("A3", "[0.0, 14.0, 0.0]"),
                 ("A4", "[0.0, 21.0, 0.0]")]
    case("survey_collinear", geometry=collinear)


if __name__ == "__main__":
    main()
