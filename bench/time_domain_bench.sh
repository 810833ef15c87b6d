#!/usr/bin/env bash
# Time-domain runs of issue 14's table and of the full MTR 122 (docs/benchmarks.md): released
# from the reference pose and at rest from the static equilibrium, strong coupling (IDA + KLU)
# and co-simulation (1 ms) side by side, one mowersim process each (FMU loading and statics
# included). Prints wall and CPU (user + system) seconds, peak RSS, the run's own summary and
# the strong / co-simulation ratio of wall time; at rest also 10 s, and the cost per simulated
# second of the nine seconds more (the runs' own wall times: loading, statics and the start
# left out), the co-simulation also with its macro-step control (--max-macro-step 0.064). A run longer than LIMIT seconds (default 120) is stopped and reported as such.
# Usage: bench/time_domain_bench.sh [BUILD]   (LIMIT=600 bench/time_domain_bench.sh for more)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
limit=${LIMIT:-120}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if [ ! -x "$build/bin/mowersim" ]; then
  echo "time_domain_bench: $build/bin/mowersim not built" >&2
  exit 1
fi
declare -A wall_of own_of
run() {  # run KEY LABEL ARGS...: one simulate process; wall, CPU, peak RSS, summary
  local key=$1 label=$2
  shift 2
  local status=0
  timeout "$limit" /usr/bin/time -f "%e %U %S %M" -o "$out/time" \
    "$build/bin/mowersim" simulate "$@" --out "$out/r" > "$out/log" 2>&1 || status=$?
  if [ "$status" = 124 ]; then
    printf '%-44s stopped after %s s\n' "$label" "$limit"
    wall_of[$key]=">$limit"
    return
  elif [ "$status" != 0 ]; then
    printf '%-44s failed: %s\n' "$label" "$(tail -1 "$out/log")"
    return
  fi
  local wall user sys rss
  read -r wall user sys rss < "$out/time"
  wall_of[$key]=$wall
  own_of[$key]=$(grep -E '^(strong|cosim):' "$out/log" | sed -E 's/.* ([0-9.]+) s wall \(.*/\1/')
  printf '%-44s %7.2f s wall %7.2f s CPU %7.1f MB  %s\n' "$label" "$wall" \
    "$(awk "BEGIN{print $user + $sys}")" "$(awk "BEGIN{print $rss / 1024}")" \
    "$(grep -E '^(strong|cosim):' "$out/log" | sed -E 's/.* m, //')"
}
ratio() {  # ratio LABEL KEY_STRONG KEY_COSIM
  local s=${wall_of[$2]:-} c=${wall_of[$3]:-}
  if [[ -z "$s" || -z "$c" || "$s" == ">"* || "$c" == ">"* ]]; then
    printf '  %-42s strong / cosim wall: %s / %s\n' "$1" "${s:-n/a}" "${c:-n/a}"
  else
    printf '  %-42s strong / cosim wall: %.2f\n' "$1" "$(awk "BEGIN{print $s / $c}")"
  fi
}
per_second() {  # per_second LABEL KEY_1S KEY_10S: (own wall at 10 s - at 1 s) / 9
  local a=${own_of[$2]:-} b=${own_of[$3]:-}
  if [[ -z "$a" || -z "$b" ]]; then
    printf '  %-42s per simulated second: n/a\n' "$1"
  else
    printf '  %-42s per simulated second: %.3f s\n' "$1" "$(awk "BEGIN{print ($b - $a) / 9}")"
  fi
}
# system KEY LABEL SSD: released 0.2 s and at rest 1 s and 10 s, both couplings, and the
# co-simulation at rest with its macro-step control.
system() {
  local k=$1 name=$2 ssd=$3
  local rest=(--from-equilibrium) macro=(--coupling cosim --max-macro-step 0.064)
  run "${k}_rel_s" "$name released 0.2 s, strong" "$ssd" --stop-time 0.2 --coupling strong
  run "${k}_rel_c" "$name released 0.2 s, cosim" "$ssd" --stop-time 0.2 --coupling cosim
  ratio "$name released" "${k}_rel_s" "${k}_rel_c"
  for t in 1 10; do
    run "${k}_rest${t}_s" "$name at rest $t s, strong" "$ssd" --stop-time $t "${rest[@]}" --coupling strong
    run "${k}_rest${t}_c" "$name at rest $t s, cosim" "$ssd" --stop-time $t "${rest[@]}" --coupling cosim
    run "${k}_rest${t}_m" "$name at rest $t s, cosim, macro <= 64 ms" "$ssd" --stop-time $t "${rest[@]}" "${macro[@]}"
  done
  ratio "$name at rest" "${k}_rest1_s" "${k}_rest1_c"
  per_second "$name at rest, strong" "${k}_rest1_s" "${k}_rest10_s"
  per_second "$name at rest, cosim" "${k}_rest1_c" "${k}_rest10_c"
  per_second "$name at rest, cosim, macro <= 64 ms" "${k}_rest1_m" "${k}_rest10_m"
}
system ex beam_on_tires vehicles/example/beam_on_tires.ssd
system v "MTR 122" vehicles/mtr122/mtr122.ssd
