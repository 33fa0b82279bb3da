#!/usr/bin/env bash
# Regenerates the bundled fish models with `finwing model fish`. The test
# tests/bundled_models_test.sh runs the same commands and expects no change.
set -euo pipefail
FINWING=${1:-build/bin/finwing}
OUT=${2:-models}
"$FINWING" model fish --preset text --name tuna --out "$OUT/tuna.xml"
"$FINWING" model fish --preset appendix --name tuna_appendix \
  --out "$OUT/tuna_appendix.xml"
"$FINWING" model fish --preset carangiform --name carangiform \
  --gait omega_hz=8 amp_deg=15 phase_deg=45 wave_deg=60 \
  --out "$OUT/carangiform.xml"
"$FINWING" model fish --preset anguilliform --name anguilliform \
  --gait omega_hz=4 amp_deg=12 phase_deg=30 wave_deg=60 \
  --out "$OUT/anguilliform.xml"
