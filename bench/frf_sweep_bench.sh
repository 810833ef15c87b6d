#!/usr/bin/env bash
# Wall time and peak memory (/usr/bin/time -v) of `mowersim frf --method sweep` on the MTR 122
# with a Shaker at P2 (docs/frf.md, "Performance"): a 20 s linear sweep 1 .. 50 Hz at 10 N,
# sampled at 1 kHz, H1 over blocks of 8000 samples, once with the strong coupling and once with
# the co-simulation; then the analytic FRF at the same band for comparison. The vehicle files
# are copied to a scratch folder, FMU paths made absolute, and a Shaker (0.2 kg armature on
# 1 kN/m, 2 N s/m) added 0.1 m below P2 (longeron_right.n46, x = 46/48 of 1.58 m) with a rod.
# Usage: bench/frf_sweep_bench.sh [BUILD] [COUPLINGS]   (COUPLINGS default "strong cosim";
# a timeout per run in seconds from FRF_BENCH_TIMEOUT, default 7200; FRF_BENCH_OUT=DIR keeps
# each run's frf.uff and frf.csv in DIR/<run>, else they are removed)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=$(cd "${1:-build}" && pwd)
couplings=${2:-strong cosim}
limit=${FRF_BENCH_TIMEOUT:-7200}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
keep=${FRF_BENCH_OUT:-$work}
cp vehicles/mtr122/mtr122.ssv vehicles/mtr122/mtr122_calibrated.ssv "$work/"
sed -e "s|\.\./\.\./build/fmus/|$build/fmus/|g" \
    -e 's|</ssd:Elements>|  <ssd:Component name="shaker" type="application/x-fmu-sharedlibrary" source="'"$build"'/fmus/Shaker.fmu"/>\n    </ssd:Elements>|' \
    -e 's|</mech:Mechanics>|  <mech:Joint name="stinger" type="rod" a="shaker.armature" b="longeron_right.n46"/>\n        </mech:Mechanics>|' \
    vehicles/mtr122/mtr122.ssd > "$work/mtr122_shaker.ssd"
# The Shaker's parameters go into the first .ssv (before its closing tag).
x=$(awk 'BEGIN{printf "%.12g", 1.58 * 46 / 48}')
python3 - "$work/mtr122.ssv" "$x" <<'PY'
import sys
path, x = sys.argv[1], sys.argv[2]
p = {"direction_z": ("1", "1"), "armature_x": (x, "m"), "armature_y": ("-0.3", "m"),
     "armature_z": ("0.22", "m"), "armature_mass": ("0.2", "kg"),
     "suspension_stiffness": ("1000", "N/m"), "suspension_damping": ("2", "N.s/m"),
     "start_frequency": ("1", "Hz"), "stop_frequency": ("50", "Hz"), "duration": ("20", "s"),
     "amplitude": ("10", "N")}
lines = "".join('    <ssv:Parameter name="shaker.%s"><ssv:Real value="%s" unit="%s"/></ssv:Parameter>\n'
                % (k, v, u) for k, (v, u) in p.items())
s = open(path).read()
i = s.rindex("</ssv:Parameters>")
open(path, "w").write(s[:i] + lines + "  " + s[i:])
PY
# The rail at n46 is at z = 0.32 m (start_z, straight rail): the armature 0.1 m below it.
run() {  # run LABEL ARGS...
  local label=$1
  shift
  if timeout "$limit" /usr/bin/time -v -o "$work/time" "$build/bin/mowersim" frf "$work/mtr122_shaker.ssd" \
      --input P2 --outputs P1,P2,P3,P4,P5,P6 --fmin 1 --fmax 50 "$@" --out "$keep/$label" > "$work/log" 2>&1; then
    printf '%-24s %10s s wall %8.1f MB peak   %s\n' "$label" \
      "$(grep 'Elapsed (wall' "$work/time" | awk '{print $NF}')" \
      "$(awk '/Maximum resident/{print $NF/1024}' "$work/time")" "$(head -1 "$work/log")"
  else
    echo "$label: failed or stopped after $limit s: $(tail -2 "$work/log" | tr '\n' ' ')"
  fi
}
run analytic --method analytic --resolution 0.125
for c in $couplings; do
  run "sweep-$c" --method sweep --coupling "$c"
done
