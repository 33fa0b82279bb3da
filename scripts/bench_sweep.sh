#!/usr/bin/env bash
# On-demand benchmark of the gait sweep (not a test: minutes).
#  1. Parallel efficiency: a 20 x 20 grid over the App. D.2 ranges with 1 and
#     with 2 threads; efficiency = T1 / (2 T2) in wall time. On a machine
#     that others load, wall time says little: the CPU time of each run is
#     printed too (CPU1 / CPU2 is the work lost to running in parallel).
#     The speed-up is T1 / T2.
#  2. The whole App. D.2 grid (10,000 gaits, AM and DW on, steady-state
#     default) with 2 threads: wall time, CPU time, gaits per second per core.
#  3. Its accuracy: a 10 x 10 subsample (points of the grid itself) run the
#     dissertation's way, 30 s averaged over t >= 10 s, with the model's 1 ms
#     bound and every step halved; the worst |dU/U| of the grid's points
#     against it, and every point beyond 0.1 %.
# Usage: scripts/bench_sweep.sh [BUILD] [OUT]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-bench_sweep_out}
FINWING="$BUILD/bin/finwing"
mkdir -p "$OUT"
rm -rf "$OUT/sub1" "$OUT/sub2" "$OUT/full" "$OUT/reference"
sed -e 's/values = "1:40:100"/values = "1:40:20"/' \
    -e 's/values = "5:55:100"/values = "5:55:20"/' \
    -e 's/name = "appendix_d2"/name = "appendix_d2_20x20"/' \
    experiments/appendix_d2.toml > "$OUT/appendix_d2_20x20.toml"
sed -e 's/values = "1:40:100"/values = "1:40:10"/' \
    -e 's/values = "5:55:100"/values = "5:55:10"/' \
    -e 's/name = "appendix_d2"/name = "appendix_d2_reference"/' \
    -e 's/mode = "steady"/mode = "fixed"/' \
    -e 's/^max_timestep = .*/timestep_divisor = 2/' \
    experiments/appendix_d2.toml > "$OUT/appendix_d2_reference.toml"
python3 - "$FINWING" "$OUT" <<'PY'
import csv, json, resource, subprocess, sys, time
finwing, out = sys.argv[1:]

def run(args):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    subprocess.run([finwing, "sweep"] + args, check=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu

sub = out + "/appendix_d2_20x20.toml"
w1, c1 = run([sub, "--out", out + "/sub1", "--threads", "1", "--quiet"])
w2, c2 = run([sub, "--out", out + "/sub2", "--threads", "2", "--quiet"])
if open(out + "/sub1/grid.csv").read() != open(out + "/sub2/grid.csv").read():
    sys.exit("1 and 2 threads gave different grid.csv")
print("20 x 20: 1 thread %.1f s wall (%.1f s CPU), 2 threads %.1f s wall (%.1f s CPU): "
      "speed-up at 2 threads %.2f (parallel efficiency %.0f %%), CPU1/CPU2 %.0f %%"
      % (w1, c1, w2, c2, w1 / w2, 100 * w1 / (2 * w2), 100 * c1 / c2))
wf, cf = run(["experiments/appendix_d2.toml", "--out", out + "/full", "--threads", "2"])
n = json.load(open(out + "/full/sweep.json"))["points"]
print("App. D.2 grid, %d gaits, 2 threads: %.1f s wall = %.1f min, %.1f s CPU; "
      "%.1f gaits/s (%.1f a core by wall), %.1f gaits per CPU second; %.1f ms CPU per gait"
      % (n, wf, wf / 60, cf, n / wf, n / wf / 2, n / cf, 1000 * cf / n))
run([out + "/appendix_d2_reference.toml", "--out", out + "/reference", "--threads", "2",
     "--quiet"])

def speeds(path):
    rows = csv.DictReader(open(path))
    return {(round(float(r["omega_hz"]), 9), round(float(r["amp_deg"]), 9)):
            float(r["mean_speed"]) for r in rows}

grid, ref = speeds(out + "/full/grid.csv"), speeds(out + "/reference/grid.csv")
errors = {k: grid[k] / u - 1 for k, u in ref.items()}
worst = max(errors, key=lambda k: abs(errors[k]))
print("against the fixed-horizon reference (%d points, 30 s, dt halved): worst |dU/U| "
      "%.4f %% at %.2f Hz, %.1f deg" % (len(errors), 100 * abs(errors[worst]), *worst))
for k, e in sorted(errors.items()):
    if abs(e) > 1e-3:
        print("  beyond 0.1 %%: %.2f Hz, %.1f deg: %+.4f %%" % (*k, 100 * e))
PY
