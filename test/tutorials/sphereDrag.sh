#!/bin/bash
# sphereDrag.sh <tutorial dir> <work dir>: the sphereDrag tutorial (its
# Allrun fails unless rbcDragCalibrate -check passes), then the outputs a
# user opens: the membrane series and the Table 1 analogue with 7 shapes
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
./Allrun
n=$(grep -c 'DataSet' membranes.pvd)
[ "$n" -ge 2 ] || { echo "membranes.pvd lists $n files"; exit 1; }
for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' membranes.pvd)
do
    [ -s "$f" ] || { echo "missing $f"; exit 1; }
done
rows=$(grep -vc '^#' postProcessing/dragCalibration/table1.dat)
[ "$rows" -eq 7 ] || { echo "table1.dat has $rows shapes, expected 7"; exit 1; }
# the fitted m_ib against the paper's Table 1 (its last column), within
# 10%: the paper gives neither its LB time step nor its box walls, which
# m_ib absorbs (measured 2.5-3.6% below it), while a slip of a factor in
# the friction's, the mass's or the force's conversion to lattice units
# moves the fit by that factor (the checks of -check are all relative:
# residual, convexity, linearity in the volume)
awk '!/^#/ { r = $8/$14 - 1; if (r < 0) r = -r; if (r > m) m = r; n++ }
     END { printf "fitted m_ib within %.1f%% of the paper'"'"'s Table 1 (%d shapes)\n", 100*m, n;
           exit !(n == 7 && m <= 0.10) }' postProcessing/dragCalibration/table1.dat \
    || { cat postProcessing/dragCalibration/table1.dat; echo "m_ib not within 10% of the paper's"; exit 1; }
# statistics: the volume of the sphere stays within 1% while it slows down
awk '!/^#/ { if (v0 == "") v0 = $10; d = $10/v0 - 1; if (d < 0) d = -d;
     if (d > m) m = d } END { printf "max volume change %.2e\n", m;
     exit (m > 0.01) }' postProcessing/cells/0/cellStatistics.dat
echo "sphereDrag: $n membrane files, 7 shapes calibrated"
