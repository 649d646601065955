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
# diameter reported twice). Found by a review of the calibration
# workflow: rbcStretch with pN typed as N (a NaN residual taken as
# converged, "dV -nan%", status 0), patches that share points (the pulls
# cancel: the rest shape at every force), radius and fraction or forces
# and sweep together (one silently taken), a negative fluid force, a
# maxTime within the ramp (a force never reached reported as that force),
# -check with one mode or with no force common to both (it had passed
# without comparing anything); rbcCalibrate with no measurements or a grid
# of one point (a segfault), diameters in um or measurements out of force
# order (a "calibrated" type written), a misspelt stretchingDict entry
# (ignored), its own input type as output (overwritten); rbcDragCalibrate
# with a mass scan reaching unstable masses ("outside the lattice"), the
# spheroid across the motion (the axial drag law applied) or -check on one
# radius (R^2 = 1). And rbcCalibrate -case writes its type into the case
# (it had written into the working directory)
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
  fails forcesEmpty $s forces "()" \
      "forces .* must be a list of pulls >= 0, at least one" rbcStretch -mode membrane
  fails residual $s residual -1 "residual -1 must be in \(0, 1\)" rbcStretch -mode membrane
  fails patchRadius $s patch "{ radius 0; }" "radius 0 must be > 0" rbcStretch -mode membrane
  fails patchPoints $s patch "{ radius 1e-9; }" \
      "the contact patches hold .* at least 2 each" rbcStretch -mode membrane
  fails misspelt $s tolerence 1e-3 \
      "unknown entry 'tolerence' \(did you mean 'tolerance'\?\)" rbcStretch -mode membrane
  fails transverseAlongAxis $s transverse "(1 0 0)" \
      "transverse \(1 0 0\) must be perpendicular to axis \(1 0 0\)" rbcStretch -mode membrane
  fails maxEvaluations system/calibrationDict maxEvaluations -5 \
      "maxEvaluations -5 must be >= 3 \(the fit's first simplex" rbcCalibrate
  fails divergedPull $s forces "(67)" \
      "under F = 67 N diverged .* forces are in N" rbcStretch -mode membrane
  fails patchesShare $s patch "{ radius 20e-6; }" \
      "the contact patches .* share 400 points" rbcStretch -mode membrane
  # (0.5 had passed the tool's check and terminated it with the membrane
  # library's exception)
  fails patchFractionHalf $s patch "{ fraction 0.5; }" \
      "fraction 0.5 must be in \(0, 0.5\)" rbcStretch -mode membrane
  fails patchBoth $s patch "{ radius 1e-6; fraction 0.2; }" \
      "both radius and fraction are given" rbcStretch -mode membrane
  fails sweepAndForces $s sweep "{ from 0; to 2e-10; steps 2; }" \
      "both forces and sweep are given" rbcStretch -mode membrane
  fails fluidForces $s fluidForces "(-1e-10)" \
      "fluidForces .* must be a list of pulls >= 0" rbcStretch -mode fluid
  fails maxTimeInRamp $s maxTime 2e-5 \
      "maxTime 2e-05 must be > rampTime \(2e-05 s" rbcStretch -mode fluid
  fails checkOneMode $s mode membrane \
      "-check compares the fluid run with the membrane-only equilibrium: it needs mode both" \
      rbcStretch -check
  fails checkNothingCommon $s fluidForces "(100e-12)" \
      "-check: no force of fluidForces .* nothing to compare" rbcStretch -check
  fails measuredEmpty $s measured "()" "measured is empty" rbcCalibrate
  fails measuredMicrons $s measured "((67e-12 12.34 5.05) (130e-12 14.17 4.53))" \
      "the diameters are in m, allowed \(1e-7, 1e-3\)" rbcCalibrate
  fails measuredOrder $s measured "((193e-12 15.3e-6 4.29e-6) (67e-12 12.34e-6 5.05e-6))" \
      "measured: the forces must be >= 0 \(N\) and increasing; entry 1" rbcCalibrate
  fails calibrateMisspelt $s residul 1e-2 \
      "unknown entry 'residul' \(did you mean 'residual'\?\)" rbcCalibrate
  # (an empty list had written a type fitted to nothing; a modulus named
  # twice two values of it)
  fails parametersEmpty system/calibrationDict parameters "()" \
      "parameters \(\): name at least one modulus to fit" rbcCalibrate
  fails parametersTwice system/calibrationDict parameters "(ks ks)" \
      "ks is named twice" rbcCalibrate
  fails outputIsInput system/calibrationDict output RBC \
      "output RBC is the cellType fitted" rbcCalibrate
  cp system/calibrationDict calibrationDict.orig
  foamDictionary -entry method -set grid system/calibrationDict > /dev/null
  fails gridPoints system/calibrationDict grid "{ ks (1e-3 1e-1); kb (1e-5 1e-2); points 1; }" \
      "points 1 must be >= 2" rbcCalibrate
  fails gridRefinements system/calibrationDict grid \
      "{ ks (1e-3 1e-1); kb (1e-5 1e-2); points 2; refinements -1; }" \
      "refinements -1 must be >= 0" rbcCalibrate
  # (a range from 0 had failed in log10 with an error blaming the cell
  # type, a reversed one been searched from its wrong end)
  fails gridRangeZero system/calibrationDict grid \
      "{ ks (1e-3 1e-1); kb (0 1e-2); points 2; refinements 0; }" \
      "kb \(0 0.01\): the range \(low high\) of the grid must have 0 < low < high" rbcCalibrate
  fails gridRangeReversed system/calibrationDict grid \
      "{ ks (1e-1 1e-3); kb (1e-5 1e-2); points 2; refinements 0; }" \
      "ks \(0.1 0.001\): the range \(low high\) of the grid must have 0 < low < high" rbcCalibrate
  mv calibrationDict.orig system/calibrationDict
  # -case from elsewhere: the calibrated type goes into the case (3
  # evaluations, the first simplex)
  foamDictionary -entry maxEvaluations -set 3 system/calibrationDict > /dev/null
  here=$PWD
  (cd / && rbcCalibrate -case "$here" > "$here/log.caseOutput" 2>&1) \
      || { echo "rbcCalibrate -case failed"; tail -5 log.caseOutput; exit 1; }
  [ -f constant/cellTypes/RBCcalibrated ] && [ ! -e /constant ] \
      || { echo "rbcCalibrate -case did not write constant/cellTypes/RBCcalibrated in the case"; exit 1; }
  grep -q "written to \"$here/constant/cellTypes/RBCcalibrated\"" log.caseOutput \
      || { echo "the log does not name the case's file"; exit 1; }
) || exit 1
( case_copy "$tut/sphereDrag" "$work/drag"
  blockMesh > log.blockMesh 2>&1 || exit 1
  d=system/dragCalibrationDict
  fails samples $d samples 0 "samples 0 must be >= 2" rbcDragCalibrate
  fails paperMass $d paperMass "(1 2)" "paperMass .* must be empty or one mass per axial radius" \
      rbcDragCalibrate
  fails massRangeUnstable $d massRange "(1e-5 0.1)" \
      "massRange \(1e-05 0.1\): at a = 2 the point update is unstable below m_ib" rbcDragCalibrate
  fails radiusInMetres $d transverseRadius 4e-6 \
      "transverseRadius 4e-06 must be at least a lattice spacing \\(1 um: in the cell type's length unit\\)" \
      rbcDragCalibrate
  fails rotationAcross $d rotation "(0 0 0)" \
      "90 deg from velocity .* the drag law \(Stokes factor K\) is that of motion along the axis" \
      rbcDragCalibrate
  foamDictionary -entry paperMass -remove $d > /dev/null
  # (a spheroid 60 um long in the 40 um periodic box had been scanned
  # without a word)
  fails radiusLongerThanDomain $d axialRadii "(30)" \
      "axialRadii .* must be shorter than the domain: 2 a below its largest span, 40 um" \
      rbcDragCalibrate
  fails checkOneRadius $d axialRadii "(4)" \
      "-check fits m_ib linearly against the volume, which needs at least 2 radii" \
      rbcDragCalibrate -check
) || exit 1
echo "utilitiesBadInput: passed"
