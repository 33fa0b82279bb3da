#!/usr/bin/env bash
# The main job on the bundled default model (the tuna, text set): its
# default gait, the Table 3.2 foil, the benchmark, and the same tuna from
# Python and in its Gymnasium environment. Outputs in demo_out/.
set -euo pipefail
BUILD=${1:-build}
FINWING="$BUILD/bin/finwing"
OUT=${FINWING_DEMO_OUT:-demo_out}
mkdir -p "$OUT"

echo "== The tuna (models/tuna.xml) at 15 Hz, 30 deg, psi_f = 90 deg =="
"$FINWING" run models/tuna.xml --gait omega_hz=15 amp_deg=30 phase_deg=90 \
  --out "$OUT/tuna"
.venv/bin/python - "$OUT/tuna/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"  gait: {s['gait']}")
print(f"  mean speed: {s['mean_speed_bl']:.3f} body lengths per second "
      f"({s['mean_speed']:.3f} m/s), Strouhal {s['strouhal']:.3f}")
PY

echo "== The heaving and pitching foil of Table 3.2 (Fig. 3.10) =="
"$FINWING" phase-sweep models/foil_heave_pitch.xml --phase-deg -180:180:13 \
  --out "$OUT/foil_phase_sweep" | tail -n 3

echo "== Plugin cost against bare MuJoCo (same tree, same run) =="
"$FINWING" bench --repeats 3 --steps 5000

echo "== Gait sweep, optimization and the figures of Ch. 4 (quick experiment) =="
# A fresh sweep each demo: a folder of an earlier build holds another
# fingerprint, which the sweep refuses to resume.
rm -rf "$OUT/quick" "$OUT/quick_optimal" "$OUT/tunnel"
"$FINWING" sweep experiments/quick.toml --out "$OUT/quick" --quiet
"$FINWING" optimize "$OUT/quick" --out "$OUT/quick_optimal" \
  --gamma 0,1,5,10,20,50,75,100 --speeds 1,2,5,10,15 --adaptive
"$FINWING" plot "$OUT/quick_optimal"

echo "== Off-screen rendering (docs/rendering.md) =="
# The montage of the Table 3.2 foil over one period (Fig. 3.20), the strobe
# diagram of the tuna's gait (Fig. 3.13) and a short MP4 of the tuna
# swimming, slowed down 8 times.
"$FINWING" render models/foil_heave_pitch.xml --montage 8 --size 480x360 \
  --out "$OUT/foil_heave_pitch_montage.png"
"$FINWING" render models/tuna.xml --strobe 8 --start 2 \
  --out "$OUT/tuna_strobe.png"
"$FINWING" render models/tuna.xml --video "$OUT/tuna.mp4" --camera track \
  --start 2 --duration 0.5 --slowdown 8 --fps 30

echo "== The plugin model against the independent analytic model (Sec. 3.2) =="
"$FINWING" compare models/tuna.xml --timing --out "$OUT/compare"

echo "== Input waveforms of least cost for mu = 1 (Fig. 2.1-2.3) =="
"$FINWING" waveform optimize --mu 1 --out "$OUT/waveform"

echo "== Two-link mechanism on a cart: (2.19), Fig. 2.5, Fig. 2.6 =="
"$FINWING" averaging models/two_link_cart.xml --inputs cart,link1 \
  --at cart=0,link1=-20deg,link2=40deg --absolute-angles --quiet \
  --out "$OUT/two_link_cart"

echo "== The fin on a cart against its averaged dynamics (Fig. 3.12) =="
"$FINWING" cart-fin --quiet --out "$OUT/cart_fin"

echo "== The ornithopter in the wind tunnel (Ch. 5, docs/ornithopter.md) =="
"$FINWING" tunnel models/ornithopter.xml --alpha-deg 0:50:11 \
  --re 6600,13000,21000 --freq-hz 0,7,12,15 --out "$OUT/tunnel" --quiet
# The 13 g model finds no trim on this sweep (docs/ornithopter.md, Trim);
# 11.5 g does at 2 m/s.
"$FINWING" trim "$OUT/tunnel" --speed 2 --mass-kg 0.0115

echo "== finwing from Python: a run and the Tuna-v0 environment (docs/python.md) =="
.venv/bin/python - <<'PY'
import gymnasium
import numpy as np

import finwing

run = finwing.run("tuna", {"omega_hz": 15, "amp_deg": 30, "phase_deg": 90}, duration=12, average_from=4)
print(f"finwing.run: mean speed {run.summary['mean_speed']:.4f} m/s over {run.table.shape[0]} samples")
env = gymnasium.make("finwing/Tuna-v0", duration=12.0)
env.reset(seed=0)
speeds, truncated = [], False
while not truncated:
    _, _, _, truncated, info = env.step(np.array([15.0, 30.0, 90.0]))
    if info["time"] > 4.0 + 1e-9:
        speeds.append(info["speed"])
print(f"finwing/Tuna-v0 at the same gait: mean speed {np.mean(speeds):.4f} m/s")
PY
