#!/usr/bin/env bash
# The main job on the bundled default model; outputs go to demo_out/.
set -euo pipefail
BUILD=${1:-build}
FINWING="$BUILD/bin/finwing"
OUT=${FINWING_DEMO_OUT:-demo_out}
mkdir -p "$OUT"
"$FINWING" validate models/bench_three_foils.xml
"$FINWING" bench --repeats 3 --steps 5000
# Ch. 2 and Sec. 3.2.3.5: optimal input waveforms (Fig. 2.1-2.3), the two-link
# cart's equilibrium conditions and run (Fig. 2.5-2.6), the fin on a cart
# (Fig. 3.12). docs/averaging.md.
"$FINWING" waveform optimize --mu 1 --out "$OUT/waveform"
"$FINWING" averaging models/two_link_cart.xml --inputs cart,link1 \
  --at cart=0,link1=-20deg,link2=40deg --absolute-angles --out "$OUT/two_link_cart"
"$FINWING" cart-fin --out "$OUT/cart_fin"
