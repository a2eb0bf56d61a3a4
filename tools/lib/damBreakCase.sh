# Sourced by the benchmark scripts: a copy of a dam-break tutorial at another
# resolution.
#
#   damBreakCase METHOD DIM RES
#     copies tutorials/METHOD/damBreakDIM to $work/DIMRES/, sets
#     l0 = a/RES (a = 0.05715 m, the column width) and runs spumeGen. Sets
#     caseDir, l0, nParticles and nFluid; returns 1 (with a message) when
#     spumeGen fails. Needs $repo, $build and $work.
damBreakCase() {
  local method="$1" dim="$2" res="$3"
  caseDir="$work/$dim$res/$method/damBreak$dim"
  mkdir -p "$caseDir"
  cp -r "$repo/tutorials/$method/damBreak$dim/constant" "$repo/tutorials/$method/damBreak$dim/system" "$caseDir/"
  l0=$(awk -v r="$res" 'BEGIN { printf "%.10g", 0.05715 / r }')
  "$build/bin/spumeDictionary" -entry l0 -set "$l0" "$caseDir/system/particleDict" > /dev/null
  if ! "$build/bin/spumeGen" -case "$caseDir" > "$caseDir/log.spumeGen" 2>&1; then
    echo "$dim a/$res: spumeGen failed, see $caseDir/log.spumeGen"
    return 1
  fi
  nParticles=$(awk '/particles \(l0/ { print $2; exit }' "$caseDir/log.spumeGen")
  nFluid=$(awk '$1 == "fluid" { print $2; exit }' "$caseDir/log.spumeGen")
}
