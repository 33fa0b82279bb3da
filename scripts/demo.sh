#!/usr/bin/env bash
# The main job on the bundled default model; outputs go to demo_out/.
set -euo pipefail
BUILD=${1:-build}
FINWING="$BUILD/bin/finwing"
OUT=${FINWING_DEMO_OUT:-demo_out}
mkdir -p "$OUT"
"$FINWING" validate models/bench_three_foils.xml
"$FINWING" bench --repeats 3 --steps 5000
"$FINWING" compare models/tuna.xml --timing --out "$OUT/compare"
