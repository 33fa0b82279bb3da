#!/usr/bin/env bash
# On-demand benchmark of the gait sweep (not a test: minutes).
#  1. Parallel efficiency: a 20 x 20 subsample of App. D.2 with 1 and with 2
#     threads; efficiency = T1 / (2 T2).
#  2. The whole App. D.2 grid (10,000 gaits, AM and DW on, steady-state
#     default) with 2 threads: wall time and gaits per second per core.
# Usage: scripts/bench_sweep.sh [BUILD] [OUT]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-bench_sweep_out}
FINWING="$BUILD/bin/finwing"
mkdir -p "$OUT"
rm -rf "$OUT/sub1" "$OUT/sub2" "$OUT/full"
sed -e 's/values = "1:40:100"/values = "1:40:20"/' \
    -e 's/values = "5:55:100"/values = "5:55:20"/' \
    -e 's/name = "appendix_d2"/name = "appendix_d2_20x20"/' \
    experiments/appendix_d2.toml > "$OUT/appendix_d2_20x20.toml"
wall() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['timings']['wall_seconds'])" "$1"; }
"$FINWING" sweep "$OUT/appendix_d2_20x20.toml" --out "$OUT/sub1" --threads 1 --quiet
"$FINWING" sweep "$OUT/appendix_d2_20x20.toml" --out "$OUT/sub2" --threads 2 --quiet
cmp "$OUT/sub1/grid.csv" "$OUT/sub2/grid.csv"
t1=$(wall "$OUT/sub1/sweep.json")
t2=$(wall "$OUT/sub2/sweep.json")
"$FINWING" sweep experiments/appendix_d2.toml --out "$OUT/full" --threads 2
tf=$(wall "$OUT/full/sweep.json")
python3 - "$t1" "$t2" "$tf" <<'PY'
import sys
t1, t2, tf = map(float, sys.argv[1:])
print("20 x 20 subsample: 1 thread %.1f s, 2 threads %.1f s: parallel efficiency %.0f %%"
      % (t1, t2, 100 * t1 / (2 * t2)))
print("App. D.2 grid, 10,000 gaits, 2 threads: %.1f s wall = %.1f min, %.1f gaits/s, "
      "%.1f gaits/s/core" % (tf, tf / 60, 10000 / tf, 10000 / tf / 2))
PY
