#!/bin/bash
# compareCases.sh <channel case> <work dir>: rbcCompareCases, on which the
# channel, micropost and postRow tests rest, passes a case compared with
# itself (differences 0, status 0) and fails, with status 1 and FAILED,
# a case compared with the same channel at a 20% faster inlet (U differs
# from the reference's by a sixth, 0.166 measured, above -tolU 0.02). Short
# runs: 200 steps. (It returned status 0 on failure until it exited through
# a FatalError.) A reference on another mesh is refused.
source "$(dirname "$0")/caseCopy.sh" || exit 1
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
for v in slow fast
do
    ( variant_copy "$src" "$work" $v 2e-5 2e-5
      [ $v = fast ] && foamDictionary -entry boundaryField/inlet/value \
          -set "uniform (0.012 0 0)" 0/U > /dev/null
      run_case
    ) || exit 1
done
cd "$work/slow" || exit 1
compare_passes ../slow 0.02 0.03 log.self "a case against itself" || exit 1
rbcCompareCases -reference ../fast -tolU 0.02 -tolDp 0.03 > log.fast 2>&1
status=$?
grep -E "relative|PASSED|FAILED" log.fast
[ $status -eq 1 ] && grep -q "FAILED: U L2 difference" log.fast \
    || { echo "against the faster inlet: status $status, expected 1 and FAILED"; exit 1; }
# bad options: fatal errors with status 1, not SIGFPE (the same sections,
# a reference at rest) nor a silent x (-axis w)
expect1() {   # name, message, options...
    local name=$1 msg=$2; shift 2
    rbcCompareCases -reference ../fast "$@" > log.$name 2>&1
    local st=$?
    grep -A2 "FATAL" log.$name | head -3
    [ $st -eq 1 ] && grep -q -e "$msg" log.$name \
        || { echo "$name: status $st, expected 1 and '$msg'"; exit 1; }
}
expect1 axis "-axis w: the flow axis is x, y or z" -axis w
rbcCompareCases -reference ../nowhere > log.nowhere 2>&1
st=$?
[ $st -eq 1 ] && grep -q -e '-reference "../nowhere": no such case' log.nowhere \
    || { echo "a missing reference: status $st, expected 1 and 'no such case'"; exit 1; }
expect1 sameSections "both lie in the cell layer" -sections '(3e-5 3e-5)'
expect1 atRest "the reference velocity is zero everywhere at time 0" -time 0
# (found by an audit: -tolDp nan had ended in SIGFPE, -tolU -1 failed
# every comparison, reversed sections given a negative drop, sections
# outside the mesh and a time typed as a word no option named)
expect1 tolNaN "-tolDp nan: must be a positive finite number" -tolDp nan
expect1 tolNegative "-tolU -1: must be a positive finite number" -tolU -1
expect1 sectionsReversed "(3e-05 1e-05): two positions (m) along x, upstream first" -sections '(3e-5 1e-5)'
expect1 sectionsOutside "(1 2): two positions (m) along x, upstream first, within 0 to" -sections '(1 2)'
expect1 timeWord "-time abc: must be a finite number" -time abc
# binary fields (writeFormat binary) read as ASCII ones: the slow case
# written in binary against itself in ASCII (writePrecision 8: the ASCII
# values are rounded to 5e-9 relative; 1.6e-8 in L2 measured, so 1e-7)
( variant_copy "$src" "$work" slowBinary 2e-5 2e-5
  foamDictionary -entry writeFormat -set binary system/controlDict > /dev/null
  run_case ) || exit 1
cd "$work/slowBinary" || exit 1
compare_passes ../slow 1e-7 1e-7 log.binary "binary against ASCII" || exit 1
# a reference on another mesh of the same cell count (graded along x,
# voxelised at the uniform case's spacing): refused, naming the centres
# (it had compared cell by cell at different places: 0.084 "difference")
( variant_copy "$src" "$work" graded 2e-5 2e-5
  sed -i 's/simpleGrading *([^)]*)/simpleGrading (3 1 1)/' system/blockMeshDict
  grep -q "simpleGrading (3 1 1)" system/blockMeshDict || exit 1
  foamDictionary -entry latticeSpacing -add "[0 1 0 0 0 0 0] 1e-6" \
      constant/lbmProperties > /dev/null || exit 1
  run_case ) || exit 1
cd "$work/slow" || exit 1
rbcCompareCases -reference ../graded > log.graded 2>&1
st=$?
grep -A2 "FATAL" log.graded | head -3
[ $st -eq 1 ] && grep -q "has another mesh: 12288 cells against 12288, cell centres up to" log.graded \
    || { echo "graded reference: status $st, expected 1 and 'has another mesh'"; exit 1; }
echo "compareCases: passed"
