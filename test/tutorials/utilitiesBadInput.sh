#!/bin/bash
# utilitiesBadInput.sh <tutorials dir> <work dir>: the calibration
# utilities stop with a fatal error (status 1) naming the dictionary entry
# and its allowed range, where they had run on to results that looked valid:
# rbcStretch with a negative pull (a compressed cell, then a different state
# at the next force), residual -1 or one-point patches (199 999 iterations,
# "NOT converged", status 0), a misspelt tolerance; rbcDragCalibrate with
# samples 0 (-nan residuals, status 0) or fewer paper masses than radii
# (zeros); rbcCalibrate with maxEvaluations -5 (a "fitted" type written);
# rbcStretch with the transverse direction along the axis (the axial
# diameter reported twice)
source "$(dirname "$0")/caseCopy.sh" || exit 1
tut=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
fails() {   # name, dictionary, entry, value, message regex, utility...
    local name=$1 dict=$2 entry=$3 value=$4 msg=$5; shift 5
    cp "$dict" "$dict.orig"
    foamDictionary -entry "$entry" -set "$value" "$dict" > /dev/null 2>&1 \
        || foamDictionary -entry "$entry" -add "$value" "$dict" > /dev/null || exit 1
    timeout 120 "$@" > "log.$name" 2>&1
    local st=$?
    mv "$dict.orig" "$dict"
    grep -A1 "FATAL" "log.$name" | tail -1
    [ $st -eq 1 ] || { echo "$name: exit status $st, expected 1"; tail -5 "log.$name"; exit 1; }
    grep -Eq -e "$msg" "log.$name" || { echo "$name: message /$msg/ not found"; exit 1; }
}
( case_copy "$tut/rbcStretching" "$work/stretch"
  blockMesh > log.blockMesh 2>&1 || exit 1
  s=system/stretchingDict
  fails negativeForce $s forces "(-67e-12 130e-12)" \
      "forces .* must be a list of pulls >= 0" rbcStretch -mode membrane
  fails residual $s residual -1 "residual -1 must be in \(0, 1\)" rbcStretch -mode membrane
  fails patchRadius $s patch "{ radius 0; }" "radius 0 must be > 0" rbcStretch -mode membrane
  fails patchPoints $s patch "{ radius 1e-9; }" \
      "the contact patches hold .* at least 2 each" rbcStretch -mode membrane
  fails misspelt $s tolerence 1e-3 \
      "unknown entry 'tolerence' \(did you mean 'tolerance'\?\)" rbcStretch -mode membrane
  fails transverseAlongAxis $s transverse "(1 0 0)" \
      "transverse \(1 0 0\) must be perpendicular to axis \(1 0 0\)" rbcStretch -mode membrane
  fails maxEvaluations system/calibrationDict maxEvaluations -5 \
      "maxEvaluations -5 must be >= 1" rbcCalibrate
) || exit 1
( case_copy "$tut/sphereDrag" "$work/drag"
  blockMesh > log.blockMesh 2>&1 || exit 1
  d=system/dragCalibrationDict
  fails samples $d samples 0 "samples 0 must be >= 2" rbcDragCalibrate
  fails paperMass $d paperMass "(1 2)" "paperMass .* must be empty or one mass per axial radius" \
      rbcDragCalibrate
) || exit 1
echo "utilitiesBadInput: passed"
