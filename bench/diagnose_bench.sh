#!/usr/bin/env bash
# Wall time and peak memory of `mowersim diagnose` on the MTR 122 (docs/benchmarks.md,
# docs/diagnosis.md "Time"): six "measured" FRFs of 1000 lines (1-50 Hz, synthesized with 4 kg at
# a rail node, 2 % noise), with the whole library and with parts of it (how the time grows with
# the library), and the modal-table path on the paper's EXP column. One process per run; the
# split is diagnosis.json's timing_s. Usage: bench/diagnose_bench.sh [BUILD]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/bin/mowersim" synthesize vehicles/mtr122/mtr122.ssd --effect added_mass:longeron_left.n30:4 \
  --noise 0.02 --floor 0.004 --seed 3 --fmin 1 --fmax 50 --resolution 0.049049049 --out "$out/m" > /dev/null
run() {  # run LABEL ARGS...: wall seconds, peak RSS, and the split of one diagnose process
  local label=$1
  shift
  /usr/bin/time -f "%e %M" -o "$out/time" "$build/bin/mowersim" diagnose vehicles/mtr122/mtr122.ssd "$@" \
    --out "$out/d" > "$out/log" 2>&1 || { echo "$label: failed: $(tail -1 "$out/log")"; return; }
  read -r wall rss < "$out/time"
  printf '%-44s %7.2f s %8.1f MB  ' "$label" "$wall" "$(awk "BEGIN{print $rss/1024}")"
  python3 - "$out/d/diagnosis.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
t = j["timing_s"]
keys = [k for k in t if k not in ("total", "diagnosis")]
cause = j["cause"]
named = "none" if cause is None else cause["kind"] + " at " + cause["location"]
print("%d candidates, %s; " % (j["library_size"], named) + ", ".join("%s %.2f" % (k, t[k]) for k in keys))
PY
}
run "FRFs, 1000 lines, whole library" --measured "$out/m/measured_level1.uff"
run "FRFs, 1000 lines, added_mass only" --measured "$out/m/measured_level1.uff" --kinds added_mass
run "FRFs, 1000 lines, 3 kinds" --measured "$out/m/measured_level1.uff" \
  --kinds tire_stiffness,tire_damping,sensor_gain
run "modal table (paper EXP), whole library" --measured vehicles/mtr122/table2.csv --column exp_hz
