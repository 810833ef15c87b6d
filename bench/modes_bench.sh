#!/usr/bin/env bash
# Wall time and peak memory of `mowersim modes` on the MTR 122 (FMU loading included), one
# process per run, for 48, 96, 192 and 480 elements per longeron, and the dense check in the
# same run (docs/benchmarks.md). Each variant needs its beam FMU: configure with
#   -DMOWERSIM_EXTRA_LUMPED_BEAM_ELEMENTS="96;192;480"
# (variants whose FMU is missing are reported and skipped). Usage: bench/modes_bench.sh [BUILD]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # run LABEL ARGS...: prints wall seconds and peak RSS of one mowersim process
  local label=$1
  shift
  /usr/bin/time -f "%e %M" -o "$out/time" "$build/bin/mowersim" modes "$@" --out "$out/r" > "$out/log" 2>&1 ||
    { echo "$label: failed: $(tail -1 "$out/log")"; return; }
  read -r wall rss < "$out/time"
  local modes
  modes=$(tail -n +2 "$out/r/modes.csv" | grep -vc ',rigid,' || true)
  printf '%-34s %8.3f s %8.1f MB  %3s modes below 50 Hz  (%s)\n' "$label" "$wall" "$(awk "BEGIN{print $rss/1024}")" \
    "$modes" "$(grep '^time:' "$out/log" | sed 's/^time: //')"
}
for n in 48 96 192 480; do
  ssd=vehicles/mtr122/mtr122.ssd fmu=TimoshenkoBeamLumped
  if [ "$n" != 48 ]; then ssd=vehicles/mtr122/mtr122_e$n.ssd fmu=TimoshenkoBeamLumped$n; fi
  if [ ! -f "$build/fmus/$fmu.fmu" ]; then
    echo "$n elements per longeron: $build/fmus/$fmu.fmu not built (-DMOWERSIM_EXTRA_LUMPED_BEAM_ELEMENTS)"
    continue
  fi
  run "sparse, $n elements per longeron" "$ssd" --fmax 50
done
run "sparse + dense check, 48 elements" vehicles/mtr122/mtr122.ssd --fmax 50 --dense
grep 'Dense check' "$out/log" || true
