#!/usr/bin/env bash
# The main job on the bundled default model; outputs go to demo_out/.
set -euo pipefail
BUILD=${1:-build}
FINWING="$BUILD/bin/finwing"
OUT=${FINWING_DEMO_OUT:-demo_out}
mkdir -p "$OUT"
"$FINWING" validate models/bench_three_foils.xml
"$FINWING" bench --repeats 3 --steps 5000
# Gait sweep, optimization and figures of Ch. 4 on the quick experiment.
"$FINWING" sweep experiments/quick.toml --out "$OUT/quick" --quiet
"$FINWING" optimize "$OUT/quick" --out "$OUT/quick_optimal" \
  --gamma 0,1,5,10,20,50,75,100 --speeds 1,2,5,10,15 --adaptive
"$FINWING" plot "$OUT/quick_optimal"
