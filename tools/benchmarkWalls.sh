#!/usr/bin/env bash
# Cost of the MPS wall models side by side, in one run: the dam break of
# tutorials/mps/damBreakSTL3D (a column collapsing onto a wedge, walls from
# STL files) with wall and dummy particles, then with the distance-function
# wall built from the same two STL files and no wall particles, for the same
# number of steps from rest at a fixed step (the body-force limit).
#
#   tools/benchmarkWalls.sh [--build DIR] [--threads N] [--steps N] [--l0 L]
#     --build DIR   build tree with bin/ and lib/spume (default: <repo>/build)
#     --threads N   OMP_NUM_THREADS (default 2)
#     --steps N     time steps (default 40)
#     --l0 L        particle spacing (default the tutorial's, 0.0125 m)
#
# ms/step is the time loop's (the ExecutionTime after step 1 to that after
# the last, over the steps between: start-up, the distance field's
# construction and the final write left out); start/s is spumeRun's wall
# time less its time loop: reading the case and the distance field's
# construction, and the final write.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="$repo/build"
threads=2
steps=40
l0=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift ;;
    --threads) threads="$2"; shift ;;
    --steps) steps="$2"; shift ;;
    --l0) l0="$2"; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "benchmarkWalls: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
export OMP_NUM_THREADS="$threads" OMP_WAIT_POLICY=PASSIVE
export SPUME_PLUGIN_PATH="$build/lib/spume${SPUME_PLUGIN_PATH:+:$SPUME_PLUGIN_PATH}"
work="$(mktemp -d "${TMPDIR:-/tmp}/spumeBenchmarkWalls.XXXXXX")"
trap 'rm -rf "$work"' EXIT
dict() { "$build/bin/spumeDictionary" "$@" > /dev/null; }

echo "MPS wall models on tutorials/mps/damBreakSTL3D, $threads threads, $(uptime | sed 's/.*load/load/')"
fmt="%-17s %9s %8s %6s %8s %8s %10s %9s\n"
printf "$fmt" wall particles fluid steps start/s ms/step neighbours linSolve
for model in particles distanceFunction; do
  c="$work/$model"
  mkdir -p "$c"
  cp -r "$repo/tutorials/mps/damBreakSTL3D/system" "$repo/tutorials/mps/damBreakSTL3D/constant" "$c/"
  [ -z "$l0" ] || dict -entry l0 -set "$l0" "$c/system/particleDict"
  if [ "$model" = distanceFunction ]; then
    spacing=$("$build/bin/spumeDictionary" -entry l0 -value "$c/system/particleDict")
    {
      echo "l0 $spacing;"
      echo "regions { water { type box; min (0 0 0); max (0.2 0.3 0.3); pressure hydrostatic; } }"
    } > "$c/system/particleDict"
    cat >> "$c/system/schemes" <<'END'
wall { type distanceFunction; solids {
  tank  { type stl; file "constant/geometry/tank.stl"; side outside; }
  wedge { type stl; file "constant/geometry/obstacle.stl"; side inside; } } }
END
  fi
  "$build/bin/spumeGen" -case "$c" > "$c/log.spumeGen" 2>&1
  spacing=$("$build/bin/spumeDictionary" -entry l0 -value "$c/system/particleDict")
  dt=$(awk -v l="$spacing" 'BEGIN { printf "%.6g", 0.05 * sqrt(l / 9.81) }')
  dict -entry deltaT -set "$dt" "$c/system/controlDict"
  dict -entry adjustTimeStep -set no "$c/system/controlDict"
  endTime=$(awk -v d="$dt" -v s="$steps" 'BEGIN { printf "%.10g", d * s }')
  dict -entry endTime -set "$endTime" "$c/system/controlDict"
  dict -entry writeInterval -set "$endTime" "$c/system/controlDict"
  t0=$(date +%s.%N)
  "$build/bin/spumeRun" -case "$c" > "$c/log.spumeRun" 2>&1 || { tail -n 20 "$c/log.spumeRun"; exit 1; }
  t1=$(date +%s.%N)
  n=$(grep -m 1 -o 'particles' "$c/log.spumeGen" > /dev/null && grep -m 1 -o '[0-9]* particles' "$c/log.spumeGen" | cut -d' ' -f1)
  nf=$(awk '$1 == "fluid" { print $2; exit }' "$c/log.spumeGen")
  awk -v model="$model" -v n="$n" -v nf="$nf" -v fmt="$fmt" -v total="$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" '
    /^ExecutionTime = / { et[++k] = $3 }
    /^Steps: / { steps = $2 }
    /^  [a-zA-Z]+ +[0-9.]+ +\(/ { phase[$1] = $2 }
    END {
      ms = (et[k] - et[1]) / (k - 1) * 1e3
      printf fmt, model, n, nf, steps, sprintf("%.2f", total - et[k]), sprintf("%.1f", ms), sprintf("%.1f", phase["neighbours"]),
        sprintf("%.1f", phase["linearSolve"])
    }' "$c/log.spumeRun"
done
