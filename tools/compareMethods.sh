#!/usr/bin/env bash
# MPS against SPH, speed against accuracy: the 2D dam break (Martin & Moyce
# 1952) with mps, explicitMps and wcsph at a/20 and a/40 (a/80 too with
# --fine), each run to the same end time, 2 OpenMP threads. Writes to the
# results directory (default ./comparison):
#   comparison.csv, comparison.md   one row per run: particles, steps, median
#                                    dt, time per step, wall time, front error
#                                    against the experiment, wall-pressure noise
#   errorVsWallTime.png             front error against wall time (gnuplot)
#   <method>_a<N>/                   log.spumeGen, log.spumeRun, postProcessing/,
#                                    verifyDamBreak.log
# Each run is tests/verification/verifyDamBreak (a temporary copy of the
# tutorials, l0 = a/N set with spumeDictionary's code, the front error after
# the best time shift |s| <= 0.3 over 1 <= T <= 3), so the table and the
# verification tests measure the same thing.
#
# Usage: tools/compareMethods.sh [--fine] [--build DIR] [--methods "mps explicitMps wcsph"]
#                                [--resolutions "20 40"] [--endTime 0.2] [RESULTS_DIR]
# The build directory (default ./build, or $SPUME_BUILD_DIR) must hold
# spumeGen, spumeRun, verifyDamBreak and the plugins. The timings are only as
# good as the machine is idle: the 1-minute load average at the start of each
# run is in the table.
set -euo pipefail

source_dir="$(cd "$(dirname "$0")/.." && pwd)"
build="${SPUME_BUILD_DIR:-$source_dir/build}"
methods="mps explicitMps wcsph"
resolutions="20 40"
# T = t sqrt(2g/a) = 3 at t = 0.162 s; 0.2 s leaves room for a time shift of 0.3.
end_time=0.2
results=comparison
while [ $# -gt 0 ]; do
  case "$1" in
    --fine) resolutions="20 40 80" ;;
    --build) build="$2"; shift ;;
    --methods) methods="$2"; shift ;;
    --resolutions) resolutions="$2"; shift ;;
    --endTime) end_time="$2"; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "compareMethods.sh: unknown option $1" >&2; exit 2 ;;
    *) results="$1" ;;
  esac
  shift
done

build="$(cd "$build" && pwd)"
verify="$build/bin/verifyDamBreak"
for exe in "$verify" "$build/bin/spumeGen" "$build/bin/spumeRun"; do
  [ -x "$exe" ] || { echo "compareMethods.sh: $exe not built (cmake --build $build)" >&2; exit 1; }
done
command -v gnuplot >/dev/null || echo "compareMethods.sh: gnuplot not found, no PNG" >&2

mkdir -p "$results"
results="$(cd "$results" && pwd)"
export OMP_NUM_THREADS=2 SPUME_PLUGIN_PATH="$build/lib/spume"

csv="$results/comparison.csv"
echo "method,resolution,particles,fluid,steps,dt,msPerStep,wall,unshifted,shift,error,speedError,noise,pass,load" \
  > "$csv"
failures=()
start_date="$(date -u '+%Y-%m-%d %H:%M UTC')"
echo "compareMethods: $methods at a/{${resolutions// /,}} to t = $end_time s, results in $results"
for m in $methods; do
  for n in $resolutions; do
    load="$(cut -d' ' -f1 /proc/loadavg)"
    run_dir="$results/${m}_a$n"
    rm -rf "$run_dir"
    mkdir -p "$run_dir"
    printf '  %-12s a/%-3s (load %s) ... ' "$m" "$n" "$load"
    "$verify" "$m" "$n" -endTime "$end_time" -keep "$run_dir" > "$run_dir/verifyDamBreak.log" 2>&1 || true
    # A failed criterion or run keeps the temporary copy of the tutorials
    # (/tmp/spumeVerify_<method><N>_<pid>); what the table needs is in run_dir.
    kept="$(sed -n 's/^case kept in //p; s/^verifyDamBreak: .* see \(.*\)\/log\.spumeRun$/\1/p' \
      "$run_dir/verifyDamBreak.log" | head -n 1)"
    kept="$(echo "$kept" | sed -n 's|^\(.*/spumeVerify_[A-Za-z]*[0-9]*_[0-9]*\)/.*|\1|p')"
    if [ -n "$kept" ]; then
      [ -f "$run_dir/log.spumeRun" ] || cp "$kept"/*/damBreak2D/log.spume* "$run_dir"/ 2>/dev/null || true
      rm -rf "$kept"
    fi
    result="$(grep '^RESULT ' "$run_dir/verifyDamBreak.log" || true)"
    if [ -z "$result" ]; then
      echo "no result: see $run_dir/verifyDamBreak.log"
      why="$(grep -h -m1 'FATAL' "$run_dir/log.spumeRun" 2>/dev/null || head -n 1 "$run_dir/verifyDamBreak.log")"
      failures+=("$m a/$n: ${why#--> }")
      echo "$m,$n,,,,,,,,,,,,0,$load" >> "$csv"
      continue
    fi
    row="$(echo "$result" | awk -v load="$load" '{
      for (i = 2; i <= NF; ++i) { split($i, kv, "="); v[kv[1]] = kv[2] }
      printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", v["method"], v["resolution"], v["particles"],
        v["fluid"], v["steps"], v["dt"], v["msPerStep"], v["wall"], v["unshifted"], v["shift"], v["error"],
        v["speedError"], v["noise"], v["pass"], load }')"
    echo "$row" >> "$csv"
    echo "$row" | awk -F, '{ printf "%s steps, %.1f s, front error %.1f%%\n", $5, $8, 100 * $11 }'
  done
done
end_load="$(cut -d' ' -f1-3 /proc/loadavg)"

md="$results/comparison.md"
{
  echo "2D dam break to t = $end_time s, OMP_NUM_THREADS=2, OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-unset}, $(nproc) cores, $start_date;"
  echo "load average at the end: $end_load."
  echo
  echo "| method | l0 | particles (fluid) | steps | median dt (s) | time/step (ms) | wall (s) | front error (shift s) | unshifted | front speed error | p noise | load |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  awk -F, 'NR > 1 {
    if ($3 == "") { printf "| %s | a/%s | failed | | | | | | | | | %s |\n", $1, $2, $15; next }
    printf "| %s | a/%s | %s (%s) | %s | %.2e | %.3g | %.1f | %.1f%% (%+.3f) | %.1f%% | %.1f%% | %.2f%% | %s |\n",
      $1, $2, $3, $4, $5, $6, $7, $8, 100 * $11, $10, 100 * $9, 100 * $12, 100 * $13, $15 }' "$csv"
  echo
  echo "Front error: the largest |Z_sim(T - s) - Z_exp(T)| / Z_exp(T) over 1 <= T <= 3 against Martin & Moyce"
  echo "(1952), after the single time shift |s| <= 0.3 that minimises it (the experiment's gate opened late)."
  echo "p noise: RMS of the wall-probe pressure (left wall, y = 0.1a, a/20 into the water) about its 0.01 s"
  echo "centred moving average, over rho g 2a. load: 1-minute load average when the run started."
  if [ ${#failures[@]} -gt 0 ]; then
    echo
    echo "Failed runs:"
    for f in "${failures[@]}"; do echo "- $f"; done
  fi
} > "$md"

if command -v gnuplot >/dev/null; then
  gnuplot -e "csv='$csv'; png='$results/errorVsWallTime.png'; methods='$methods'" "$source_dir/tools/compareMethods.gnuplot"
fi
cat "$md"
echo
echo "Wrote $csv, $md$(command -v gnuplot >/dev/null && echo ", $results/errorVsWallTime.png")"
