#!/bin/bash
# rbcStretching.sh <tutorial dir> <work dir>: the stretching tutorial (its
# Allrun fails unless rbcStretch -check and rbcCalibrate -check pass), then
# the outputs a user opens
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
./Allrun
for f in postProcessing/stretching/membrane.dat postProcessing/stretching/fluid.dat \
         postProcessing/calibration/report.dat constant/cellTypes/RBCcalibrated
do
    [ -s "$f" ] || { echo "missing $f"; exit 1; }
done
# the Table 3 report: diameters grow (axial) and shrink (transverse) with force
awk '!/^#/ { if (n++ && ($2 <= a || $3 >= t)) bad = 1; a = $2; t = $3 }
     END { exit bad }' postProcessing/stretching/membrane.dat \
    || { echo "diameters not monotonic in force"; exit 1; }
grep -q DataSet membranes.pvd || { echo "no membranes written"; exit 1; }
echo "rbcStretching: Table 3 run, fluid = membrane-only within 1%, calibration within bounds"
