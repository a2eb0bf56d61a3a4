#!/usr/bin/env bash
# Time per step of the weakly compressible SPH solver (wcsph) on the dam break
# (tutorials/sph/damBreak2D and damBreak3D) at several particle counts:
# nanoseconds per particle-step, particle interactions per second and the
# split of a step into its phases (the solver's own table).
#
#   tools/benchmarkSph.sh [options] [CASE...]
#     CASE            2D:R or 3D:R, the dam break at l0 = a/R (a = column width);
#                     default 2D:105 2D:340 3D:10 3D:31 (about 27 k, 250 k, 26 k
#                     and 250 k particles; 2D:105 is the size of the 27,254-particle
#                     DualSPHysics comparison, 3D:10 the tutorial's 25,616)
#     --build DIR     build tree with bin/ and lib/spume (default: <repo>/build)
#     --threads N     OMP_NUM_THREADS (default 2), per rank with --ranks
#     --ranks N       run on N MPI ranks (mpirun -np N spumeRun -parallel, more
#                     ranks than cores allowed); the halo column is the
#                     first rank's ms per step exchanging ghosts and
#                     rebuilding the halo (default: 1, a serial run)
#     --steps N       time steps per case (default 200)
#     --timeout S     give up on a case after S seconds (default 300)
#     --scheme NAME   timeIntegration type (default: the tutorial's, symplectic,
#                     two evaluations of the rates a step; verlet makes one)
#     --precision P   pairPrecision (default: single, the AVX-512 pair terms in
#                     sixteen float lanes; double: eight double lanes)
#     --repeat N      run each case N times and report the fastest (default 1:
#                     on a shared machine the spread of single runs is 20-30%)
#     --against DIR   another build tree (bin/ and lib/spume) to compare with:
#                     each of the N runs is a pair, this build then DIR's, on the
#                     same case; both fastest lines are printed and the median
#                     over the pairs of ms/step here over ms/step there (a
#                     shared machine's speed drifts over minutes, and only runs
#                     side by side tell a change of a few percent)
#     --keep          keep the temporary case directories
#
# Every case runs from rest for the given number of steps with the tutorial's
# settings and a fixed time step, 0.2 h / c0 (the acoustic limit at maxCourant
# 0.2 while the column is still slow), and writes only at the end. ms/step is
# the time a step takes in the time loop: the ExecutionTime spumeRun prints
# after step 1 and after step N-1, their difference over the N-2 steps
# between (start-up, the first step's allocations and the final write
# left out, as a long run amortises them; 0.01 s resolution, about 1% here);
# ns/particle-step is that over the particle count.
# Interactions are neighbour relations within the kernel's support served
# per second: each pair (i, j) inside the support counts twice (j of i, i of
# j) in every evaluation of the rates (symplectic evaluates twice a step),
# although the pair loop computes it once for both; as spumeRun reports them.
# pairs/p is that per particle and step (DualSPHysics counts neighbours per
# particle once a step: with symplectic that is half of ours, with verlet
# the same). forces and search are the solver's phases in ms per step,
# averaged over all steps, the first included (its first search and first
# touch of fresh memory: about 0.2 ms a step of search here): forces the
# evaluation of the rates (the per-particle passes, equation of state and
# wall model, and the pair loop with the kernel values), search the Verlet
# list's rebuilds (a search of the fluid rows, the pair blocks), the builds
# of the AVX-512 rows' own list (pairMargin), the displacement checks and
# the reordering by cell every 100 steps (reorderInterval). The pair loop
# is the AVX-512 one where the CPU has it (single-precision terms unless
# --precision double); SPUME_SIMD=off in the environment runs the scalar
# one. OMP_WAIT_POLICY is left as set: unset (libgomp spins a while,
# then sleeps) and ACTIVE give the same times here, PASSIVE (threads sleep at
# once: kinder to a shared machine) is 10-30% slower at this size.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$repo/build"
threads=2
steps=200
timeoutSeconds=300
repeat=1
against=""
scheme=""
precision=""
keep=0
ranks=1
cases=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift ;;
    --threads) threads="$2"; shift ;;
    --ranks) ranks="$2"; shift ;;
    --steps) steps="$2"; shift ;;
    --timeout) timeoutSeconds="$2"; shift ;;
    --repeat) repeat="$2"; shift ;;
    --against) against="$(cd "$2" && pwd)"; shift ;;
    --scheme) scheme="$2"; shift ;;
    --precision) precision="$2"; shift ;;
    --keep) keep=1 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    [23]D:[0-9]*) cases+=("$1") ;;
    *) echo "benchmarkSph: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
[ ${#cases[@]} -gt 0 ] || cases=(2D:105 2D:340 3D:10 3D:31)
for app in spumeGen spumeRun spumeDictionary; do
  [ -x "$build/bin/$app" ] || { echo "benchmarkSph: no $build/bin/$app (build first, or --build DIR)" >&2; exit 1; }
done
[ -z "$against" ] || [ -x "$against/bin/spumeRun" ] || { echo "benchmarkSph: no $against/bin/spumeRun (--against)" >&2; exit 1; }

export OMP_NUM_THREADS="$threads"
launch=("$build/bin/spumeRun")
if [ "$ranks" -gt 1 ]; then
  command -v mpirun > /dev/null || { echo "benchmarkSph: --ranks needs mpirun (openmpi-bin)" >&2; exit 1; }
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  launch=(mpirun -np "$ranks" --oversubscribe -x OMP_NUM_THREADS -x SPUME_PLUGIN_PATH "$build/bin/spumeRun" -parallel)
fi
pluginPath="${SPUME_PLUGIN_PATH:-}"
export SPUME_PLUGIN_PATH="$build/lib/spume${pluginPath:+:$pluginPath}"
work="$(mktemp -d "${TMPDIR:-/tmp}/spumeBenchmarkSph.XXXXXX")"
[ $keep -eq 1 ] && echo "cases in $work" || trap 'rm -rf "$work"' EXIT
dict() { "$build/bin/spumeDictionary" "$@" > /dev/null; }
. "$repo/tools/lib/damBreakCase.sh"

echo "wcsph dam break${scheme:+ ($scheme)}${precision:+ (pairPrecision $precision)}, $ranks rank(s) x $threads threads (OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-unset}), fastest of $repeat${against:+ (each run paired with one of --against)}, $(uptime | sed 's/.*load/load/'), $(nproc --all) cores"
fmt="%-3s %6s %9s %8s %5s %9s %8s %11s %10s %7s %7s %7s %7s\n"
printf "$fmt" dim a/l0 particles fluid steps dt ms/step ns/part-step interact/s pairs/p forces search halo
# The table's line of a run from its log ($1), with the case's variables.
summary() {
  awk -v dim="$dim" -v res="$res" -v n="$n" -v nf="$nFluid" -v dt="$dt" -v fmt="$fmt" '
    /^ExecutionTime = / { et[++k] = $3 }
    /^Steps: / { steps = $2 }
    /^Wall time: / { wall = $3 }
    /^Particle interactions: / { pairs = $3 }
    /^  [a-zA-Z]+ +[0-9.]+ +\(/ { phase[$1] = $2 }
    END {
      ms = (k == steps && steps > 2 ? (et[k - 1] - et[1]) / (steps - 2) : wall / steps) * 1e3
      pairsPerStep = pairs / steps
      printf fmt, dim, res, n, nf, steps, dt, sprintf("%.2f", ms), sprintf("%.0f", ms * 1e6 / n),
        sprintf("%.3g", pairsPerStep / (ms * 1e-3)), sprintf("%.1f", pairsPerStep / n),
        sprintf("%.2f", phase["forces"]), sprintf("%.2f", phase["neighbours"]), sprintf("%.2f", phase["halo"])
    }' "$1"
}

for spec in "${cases[@]}"; do
  dim="${spec%%:*}"
  res="${spec##*:}"
  if ! damBreakCase sph "$dim" "$res"; then
    keep=1
    continue
  fi
  c="$caseDir"
  n="$nParticles"
  # h = 1.5 l0 (the tutorial's kernel), c0 = 10 maxVelocity.
  hRatio=$("$build/bin/spumeDictionary" -entry kernel/h -value "$c/system/schemes" 2>/dev/null || echo 1.5)
  umax=$("$build/bin/spumeDictionary" -entry maxVelocity -value "$c/constant/physicalProperties")
  dt=$(awk -v l="$l0" -v hr="$hRatio" -v u="$umax" 'BEGIN { printf "%.6g", 0.2 * hr * l / (10 * u) }')
  endTime=$(awk -v d="$dt" -v s="$steps" 'BEGIN { printf "%.10g", d * s }')
  dict -entry adjustTimeStep -set no "$c/system/controlDict"
  [ -z "$scheme" ] || dict -entry timeIntegration/type -set "$scheme" "$c/system/schemes"
  [ -z "$precision" ] || echo "pairPrecision $precision;" >> "$c/system/schemes"
  dict -entry deltaT -set "$dt" "$c/system/controlDict"
  dict -entry endTime -set "$endTime" "$c/system/controlDict"
  dict -entry writeControl -set timeStep "$c/system/controlDict"
  dict -entry writeInterval -set "$steps" "$c/system/controlDict"
  best=""
  bestOther=""
  ratios=""
  for ((run = 1; run <= repeat; ++run)); do
    rm -rf "$c"/[0-9]*[1-9]* "$c"/*.pvd
    status=0
    timeout "$timeoutSeconds" "${launch[@]}" -case "$c" > "$c/log.spumeRun" 2>&1 || status=$?
    if [ $status -ne 0 ]; then break; fi
    line=$(summary "$c/log.spumeRun")
    ms=$(echo "$line" | awk '{ print $7 }')
    if [ -z "$best" ] || awk -v a="$ms" -v b="$(echo "$best" | awk '{ print $7 }')" 'BEGIN { exit !(a < b) }'; then
      best="$line"
    fi
    [ -n "$against" ] || continue
    rm -rf "$c"/[0-9]*[1-9]* "$c"/*.pvd
    SPUME_PLUGIN_PATH="$against/lib/spume${pluginPath:+:$pluginPath}" timeout "$timeoutSeconds" \
      "$against/bin/spumeRun" -case "$c" > "$c/log.against" 2>&1 || status=$?
    if [ $status -ne 0 ]; then break; fi
    other=$(summary "$c/log.against")
    msOther=$(echo "$other" | awk '{ print $7 }')
    ratios="$ratios $(awk -v a="$ms" -v b="$msOther" 'BEGIN { printf "%.4f", a / b }')"
    if [ -z "$bestOther" ] || awk -v a="$msOther" -v b="$(echo "$bestOther" | awk '{ print $7 }')" 'BEGIN { exit !(a < b) }'; then
      bestOther="$other"
    fi
  done
  if [ $status -eq 124 ]; then
    printf "%-3s %6s %9s %8s  skipped: more than %s s for %s steps (--timeout)\n" \
      "$dim" "$res" "$n" "$nFluid" "$timeoutSeconds" "$steps"
    continue
  elif [ $status -ne 0 ]; then
    echo "$dim a/$res: spumeRun failed (status $status), see $c/log.spumeRun${against:+ and $c/log.against}"
    keep=1
    trap - EXIT
    continue
  fi
  printf "%s\n" "$best"
  if [ -n "$against" ]; then
    printf "%s   (--against %s)\n" "$bestOther" "$against"
    echo "$ratios" | tr ' ' '\n' | sed '/^$/d' | sort -g | awk -v n="$repeat" '
      { r[++k] = $1 }
      END { m = k % 2 ? r[(k + 1) / 2] : (r[k / 2] + r[k / 2 + 1]) / 2
            printf "    ms/step here over --against, median of %d pairs: %.3f (%.3f to %.3f)\n", k, m, r[1], r[k] }'
  fi
done
