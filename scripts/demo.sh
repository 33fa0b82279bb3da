#!/usr/bin/env bash
# The main job on the bundled default model; outputs go to demo_out/.
set -euo pipefail
BUILD=${1:-build}
FINWING="$BUILD/bin/finwing"
OUT=${FINWING_DEMO_OUT:-demo_out}
mkdir -p "$OUT"
"$FINWING" validate models/bench_three_foils.xml
"$FINWING" bench --repeats 3 --steps 5000
# Off-screen rendering (docs/rendering.md): the montage of the Table 3.2
# foil over one period (Fig. 3.20), the strobe diagram of the tuna's gait
# (Fig. 3.13) and a short MP4 of the tuna swimming, slowed down 8 times.
"$FINWING" render models/foil_heave_pitch.xml --montage 8 --size 480x360 \
  --out "$OUT/foil_heave_pitch_montage.png"
"$FINWING" render models/tuna.xml --strobe 8 --start 2 \
  --out "$OUT/tuna_strobe.png"
"$FINWING" render models/tuna.xml --video "$OUT/tuna.mp4" --camera track \
  --start 2 --duration 0.5 --slowdown 8 --fps 30
