#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Seed corpora of the fuzz targets, made from the real test vectors where they lie: the format
# examples and real logs of the shared folder (formats/examples, data), the project's demo data,
# documentation examples and the bad-input corpus (tests/bad_input). Nothing is copied into the
# repository: the seeds are written under OUT, one folder per target.
#   fuzz/make_seeds.sh OUT [SHARED_DIR]     (SHARED_DIR defaults to the folder beside the project)
# Long logs are cut into short slices (a .pos keeps its header), so that mutations stay fast;
# per-sentence targets get the fields after the sentence's address, as they take them.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:?usage: make_seeds.sh OUT [SHARED_DIR]}"
shared="${2:-$root/../shared}"
examples="$shared/formats/examples"
data="$shared/data"
bad="$root/tests/bad_input"
if [ ! -d "$examples" ] || [ ! -d "$data" ]; then
  echo "make_seeds: $shared has no formats/examples or data: seeds from the project's own files only" >&2
fi

rm -rf "$out"
mkdir -p "$out"

# put TARGET NAME: stdin as seed NAME of TARGET (empty input is skipped).
put() {
  mkdir -p "$out/$1"
  local f="$out/$1/$2"
  cat > "$f"
  [ -s "$f" ] || rm -f "$f"
}

# lines_of FILE START COUNT: COUNT lines of FILE from line START (sed reads to the end: no
# SIGPIPE under pipefail).
lines_of() { sed -n "$2,$(($2 + $3 - 1))p" "$1"; }

# existing FILE...: the arguments that are files.
existing() {
  for f in "$@"; do [ -f "$f" ] && printf '%s\n' "$f"; done
  return 0
}

# whole TARGET FILE...: each file as one seed.
whole() {
  local target="$1"; shift
  existing "$@" | while read -r f; do put "$target" "$(basename "$(dirname "$f")")_$(basename "$f")" < "$f"; done
}

# slices TARGET LINES COUNT FILE...: COUNT slices of LINES lines spread over each file (its
# start, its end and evenly between).
slices() {
  local target="$1" lines="$2" count="$3"; shift 3
  existing "$@" | while read -r f; do
    local n step i start
    n=$(wc -l < "$f")
    step=$(( n > lines ? (n - lines) / (count > 1 ? count - 1 : 1) : 1 ))
    for ((i = 0; i < count; i++)); do
      start=$(( i * step + 1 ))
      [ "$start" -le "$n" ] || break
      lines_of "$f" "$start" "$lines" | put "$target" "$(basename "$f").$start"
      [ "$n" -gt "$lines" ] || break
    done
  done
}

# pos_slices TARGET LINES COUNT FILE...: as slices, each slice after the file's '%' header.
pos_slices() {
  local target="$1" lines="$2" count="$3"; shift 3
  existing "$@" | while read -r f; do
    local tmp
    tmp=$(mktemp)
    grep -av "^%" "$f" > "$tmp" || true
    local n step i start
    n=$(wc -l < "$tmp")
    step=$(( n > lines ? (n - lines) / (count > 1 ? count - 1 : 1) : 1 ))
    for ((i = 0; i < count; i++)); do
      start=$(( i * step + 1 ))
      [ "$start" -le "$n" ] || break
      { grep -a "^%" "$f" || true; lines_of "$tmp" "$start" "$lines"; } | put "$target" "$(basename "$f").$start"
      [ "$n" -gt "$lines" ] || break
    done
    rm -f "$tmp"
  done
}

# rinex_slices TARGET LINES FILE...: the header (to END OF HEADER) and LINES lines of records
# from the start, the middle and the end of each RINEX file.
rinex_slices() {
  local target="$1" lines="$2"; shift 2
  existing "$@" | while read -r f; do
    local header n total start
    header=$(grep -an -m 1 "END OF HEADER" "$f" | cut -d: -f1 || true)
    [ -n "$header" ] || continue
    total=$(wc -l < "$f")
    n=$((total - header))
    for start in 1 $((n / 2)) $((n > lines ? n - lines + 1 : 1)); do
      { sed -n "1,${header}p" "$f"; lines_of "$f" $((header + start)) "$lines"; } |
        put "$target" "$(basename "$f").$start"
    done
  done
}

# fields TARGET ADDRESS FILE...: the fields after "$<talker>ADDRESS," (or "$ADDRESS," for a
# proprietary address) up to the checksum, of every such sentence, eight per seed.
fields() {
  local target="$1" address="$2"; shift 2
  existing "$@" | while read -r f; do
    { grep -aoE "\\\$([A-Z]{2})?$address,[^*]*" "$f" || true; } | sed -E "s/^\\\$([A-Z]{2})?$address,//" |
      sed -n 1,64p | split -l 8 - "$out/.split." || true
    mkdir -p "$out/$target"
    for s in "$out"/.split.*; do
      [ -f "$s" ] && mv "$s" "$out/$target/$(basename "$f").${s##*.}"
    done
  done
}

# code_blocks TARGET LANGUAGE FILE...: each ``` block of a Markdown file (``` LANGUAGE ones, or
# every block when LANGUAGE is empty).
code_blocks() {
  local target="$1" language="$2"; shift 2
  existing "$@" | while read -r f; do
    mkdir -p "$out/$target"
    awk -v dir="$out/$target" -v base="$(basename "$f")" -v lang="$language" '
      /^```/ { if (state == 1) { close(file); state = 0 }          # end of a block taken
               else if (state == 2) { state = 0 }                    # end of a block passed over
               else if (lang == "" || $0 == "```" lang) { state = 1; n++; file = dir "/" base "." n }
               else { state = 2 }
               next }
      state == 1 { print > file }' "$f"
  done
}

# untagged: stdin with the logger tags before each '$' removed.
untagged() { sed -E 's/^[^$]*\$/$/'; }

# tagged: TSS1 records (':' lines) of stdin each behind a logger tag a second apart.
tagged() { awk '/^:/ { printf "2014-08-01T00:00:%02d.814000Z %s\n", n++ % 60, $0 }'; }

pos_files=("$examples"/rtklib_pos_*.txt "$data"/gnss-real/rtklib-reference/*.pos
           "$data"/gnss-real/mosaic-x5-1m-static/rover_rtk.pos "$root"/data/demo/gnss/*.pos
           "$bad"/common/gnss/*.pos "$bad"/cases/pos_*/*.pos)
gnss_logs=("$data"/sensor-real/nbp1406-palmer/NBP1406_PCOD-* "$data"/sensor-real/nbp1406-palmer/NBP1406_s330-*
           "$data"/sensor-real/nbp1406-palmer/NBP1406_seap-* "$data"/sensor-real/skq201822s-sikuliaq/SKQ201822S_gnss_cnav-*
           "$data"/sensor-real/skq201822s-sikuliaq/SKQ201822S_ins_seapath_position-*)
nmea_examples=("$examples"/gga.txt "$examples"/gns.txt "$examples"/gst.txt "$examples"/zda.txt "$examples"/rot.txt
               "$examples"/logger_timetagged.txt)
sensor_examples=("$examples"/hdt.txt "$examples"/pashr.txt "$examples"/psxn.txt "$examples"/prdid.txt
                 "$examples"/phtro.txt "$examples"/phinf.txt "$examples"/logger_timetagged.txt)
sensor_logs=("$data"/sensor-real/*/*-20??-??-?? "$root"/data/demo/mru/mru.nmea "$bad"/common/mru/mru.nmea
             "$bad"/cases/sensor_*/*.nmea)
position_csvs=("$bad"/common/csv/*.csv "$bad"/cases/csv_*/*.csv)
surveys=("$root"/data/demo/survey.toml "$bad"/cases/*/survey.toml "$root"/tests/plan/data/*.toml)

# GNSS positions
whole rtklib_pos "$examples"/rtklib_pos_*.txt "$bad"/cases/pos_*/*.pos
pos_slices rtklib_pos 20 3 "${pos_files[@]}"
whole nmea_positions "${nmea_examples[@]}"
existing "${gnss_logs[@]}" | while read -r f; do
  for start in 1 1001 2001; do
    lines_of "$f" "$start" 40 | untagged | put nmea_positions "$(basename "$f").$start"
  done
done
fields nmea_gga GGA "${nmea_examples[@]}" "${gnss_logs[@]}"
fields nmea_gst GST "${nmea_examples[@]}" "${gnss_logs[@]}"
fields nmea_zda ZDA "${nmea_examples[@]}" "${gnss_logs[@]}"
whole position_csv "${position_csvs[@]}"
code_blocks position_csv "" "$root"/docs/formats/position-csv.md

# NMEA framing
whole nmea_sentence "${nmea_examples[@]}" "${sensor_examples[@]}"
slices nmea_sentence 20 2 "${gnss_logs[@]}"

# attitude-sensor logs
whole sensor_nmea "${sensor_examples[@]}" "$bad"/cases/sensor_*/*.nmea
slices sensor_nmea 40 3 "${sensor_logs[@]}"
fields sensor_hdt HDT "$examples"/hdt.txt "$examples"/logger_timetagged.txt "$data"/sensor-real/*/*-20??-??-??
fields sensor_psxn PSXN "$examples"/psxn.txt "$examples"/logger_timetagged.txt "$data"/sensor-real/*/*-20??-??-?? \
  "$root"/data/demo/mru/mru.nmea
fields sensor_pashr PASHR "$examples"/pashr.txt
fields sensor_prdid PRDID "$examples"/prdid.txt
whole sensor_tss1 "$examples"/tss1.txt
if [ -f "$examples"/tss1.txt ]; then tagged < "$examples"/tss1.txt | put sensor_tss1 tss1_tagged.txt; fi
code_blocks sensor_csv "" "$root"/docs/formats/sensor-csv.md
whole sensor_correct "$examples"/psxn.txt "$examples"/pashr.txt "$examples"/prdid.txt "$examples"/hdt.txt \
  "$examples"/tss1.txt
slices sensor_correct 20 1 "$root"/data/demo/mru/mru.nmea
cp "$out"/sensor_tss1/* "$out"/sensor_csv/* "$out"/sensor_correct/ 2>/dev/null || true
whole logger_tag "$examples"/logger_timetagged.txt
cp "$out"/sensor_tss1/tss1_tagged.txt "$out"/logger_tag/ 2>/dev/null || true
slices logger_tag 10 1 "${sensor_logs[@]}"

# RINEX (src/gnss)
rinex_slices rinex_obs 80 "$data"/gnss-real/*/*.obs "$data"/gnss-real/*/*.??o
rinex_slices rinex_nav 40 "$data"/gnss-real/*/*.nav "$data"/gnss-real/*/*.??n
whole logger_clock "$examples"/logger_timetagged.txt
slices logger_clock 30 2 "${gnss_logs[@]}" "$data"/sensor-real/nbp1406-palmer/NBP1406_gp02-*

# configuration files and times
whole survey "${surveys[@]}"
code_blocks survey toml "$root"/docs/survey-file.md
whole scenario "$root"/data/scenarios/*.toml "$root"/data/demo/scenario.toml
existing "${sensor_logs[@]}" "$examples"/logger_timetagged.txt "$root"/data/leap_seconds.txt | while read -r f; do
  { grep -aoE '^[0-9]{4}[-/][0-9]{2}[-/][0-9]{2}([T ][0-9:.]+Z?)?' "$f" || true; } | tr '/' '-' | sed -n 1,8p |
    put iso_time "$(basename "$f")"
done

for d in "$out"/*/; do
  echo "$(basename "$d"): $(find "$d" -type f | wc -l) seeds, $(du -sk "$d" | cut -f1) KiB"
done
