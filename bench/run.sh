#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every benchmark program of a build (median of 5 repetitions each). Numbers move with the
# machine's load: compare ratios within one run (e.g. BM_GaussHelmert4FullCov against
# BM_GaussHelmert4DenseReference), not absolute times across runs.
# Usage: bench/run.sh [BUILD_DIR]
set -euo pipefail
build_dir=${1:-build}
for program in "$build_dir"/bench/*_bench; do
  "$program" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
             --benchmark_display_aggregates_only=true --benchmark_min_time=0.2
done
