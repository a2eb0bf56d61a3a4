#!/usr/bin/env bash
# Time spumeGen takes to fill an STL solid: a UV sphere of radius 0.5 m with
# about 100,000 triangles (binary STL, written here), filled inside with
# about 1 M particles (l0 = 8.06 mm), then wall layers along its surface
# (fill surface, 2 wall + 2 dummy layers), each region alone.
#
#   tools/benchmarkFill.sh [--build DIR] [--threads N] [--triangles N] [--l0 L]
#
# The times are spumeGen's wall time per region, writing 0/ included;
# "less base" takes off a run with a tiny clipped region of the same STL
# (reading it, checking it and building its search trees).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="$repo/build"
threads=2
triangles=100000
l0=0.00806
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$(cd "$2" && pwd)"; shift ;;
    --threads) threads="$2"; shift ;;
    --triangles) triangles="$2"; shift ;;
    --l0) l0="$2"; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "benchmarkFill: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
export OMP_NUM_THREADS="$threads"
export SPUME_PLUGIN_PATH="$build/lib/spume${SPUME_PLUGIN_PATH:+:$SPUME_PLUGIN_PATH}"
work="$(mktemp -d "${TMPDIR:-/tmp}/spumeBenchmarkFill.XXXXXX")"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/case/system" "$work/case/constant/geometry"
python3 - "$triangles" "$work/case/constant/geometry/sphere.stl" <<'END'
import math, struct, sys
n = int(sys.argv[1])
# A UV sphere: m rings of 2m segments make 4 m (m - 1) triangles.
m = max(3, int(round((1 + math.sqrt(1 + n)) / 2)))
r = 0.5
def p(i, j):
    th, ph = math.pi * i / m, 2 * math.pi * (j % (2 * m)) / (2 * m)
    if i in (0, m): return (0.0, 0.0, r if i == 0 else -r)  # the poles, one vertex each
    return (r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph), r * math.cos(th))
tris = []
for i in range(m):
    for j in range(2 * m):
        a, b, c, d = p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)
        if i > 0: tris.append((a, b, d))
        if i < m - 1: tris.append((b, c, d))
with open(sys.argv[2], "wb") as f:
    f.write(b"uv sphere".ljust(80, b" "))
    f.write(struct.pack("<I", len(tris)))
    for t in tris:
        f.write(struct.pack("<3f", 0, 0, 0))
        for v in t: f.write(struct.pack("<3f", *v))
        f.write(struct.pack("<H", 0))
print(len(tris), file=sys.stderr)
END
c="$work/case"
echo "dimensions 3; endTime 1; deltaT 1e-3; writeInterval 1;" > "$c/system/controlDict"
echo "rho 1000; g (0 -9.81 0);" > "$c/constant/physicalProperties"
run() {  # region text; prints the seconds spumeGen took
  echo "l0 $l0; regions { s { type stl; file \"constant/geometry/sphere.stl\"; $1 } }" > "$c/system/particleDict"
  local t0 t1
  t0=$(date +%s.%N)
  "$build/bin/spumeGen" -case "$c" > "$c/log" 2>&1 || { cat "$c/log"; exit 1; }
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }'
}
count() { awk '/particles \(l0/ { print $2; exit }' "$c/log"; }
echo "spumeGen filling an STL sphere, $threads threads, $(uptime | sed 's/.*load/load/')"
base=$(run "fill inside; clip { min (-0.02 -0.02 -0.02); max (0.02 0.02 0.02); }")
printf "%-34s %10s %9s %9s\n" region particles seconds "less base"
for spec in "fill inside;" "fill surface; side inside; wallLayers 2; dummyLayers 2;"; do
  s=$(run "$spec")
  printf "%-34s %10s %9s %9s\n" "${spec%%;*}" "$(count)" "$s" "$(awk -v a="$s" -v b="$base" 'BEGIN { printf "%.2f", a - b }')"
done
echo "(base: the STL read and a tiny clipped fill, $base s)"
