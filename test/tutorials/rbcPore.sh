#!/bin/bash
# rbcPore.sh <tutorials dir> <work dir>: the calibrated red cell through a
# square pore (ctcFilter's ./Allrun -pore: a 10 um long pore in a 10 x 10 um
# channel, 0.5 um lattice, 600 Pa), at 2 and 4 um only (the study's
# resolution set to 2 um: no bisection between them). Asserted:
#  - blocked at 2 um and passed at 4 um: the critical gap lies in (2, 4] um,
#    well below the cell's 7.8 um diameter (it folds and squeezes) and
#    where experiments put it (red cells pass channels of about 2.7 x 3 um);
#  - the blocked cell stalled (the reason names the speed limit) with its
#    front inside the pore, not merely in front of it;
#  - the passage is not bought with membrane area: the surface grows by
#    less than 5% in both runs (a red cell's membrane ruptures at 3-4%
#    area strain; the area terms hold it, and the 2 um pore would need
#    more area than the cell has);
#  - the walls hold the squeezed membrane: at no time more than 4 of its
#    400 points (1%) inside a wall (the wall repulsion caps its force at a
#    tenth of the cutoff; a point pressed into a pore corner by the jet
#    can cross for a while);
#  - the outcome table and plot are written.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
tut=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
cp -r "$tut/ctcFilter" "$tut/rbcConstriction" "$work/"
cd "$work/ctcFilter"
./Allclean > /dev/null
foamDictionary -entry resolution -set 2 system/gapStudyDict.pore > /dev/null
./Allrun -pore > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
cat log.rbcGapStudy-pore
s=template-pore/gapStudy/gapStudy.summary
grep -q "critical gap RBC: between 2 um (blocked) and 4 um (passed)" $s \
    || { echo "expected the red cell blocked at 2 um and passed at 4 um"; cat $s; exit 1; }
runs=template-pore/gapStudy/runs
o2=$runs/RBC_2/postProcessing/passage/0/outcome
grep -q "slower than" $o2 || { echo "the 2 um run was not blocked by a stall"; cat $o2; exit 1; }
front=$(awk '!/^#/ { f = $3 } END { print f }' $runs/RBC_2/postProcessing/passage/0/passage.dat)
awk -v f="$front" 'BEGIN { exit !(f > 14e-6) }' \
    || { echo "the blocked cell's front ($front m) is not inside the pore (12-22 um)"; exit 1; }
for g in 2 4
do
    st=$runs/RBC_$g/postProcessing/cells/0/cellStatistics.dat
    ds=$(awk '!/^#/ { if (S0 == "") S0 = $11; d = $11/S0 - 1; if (d > m) m = d } END { printf "%.4f", m }' $st)
    echo "pore $g um: largest surface change $ds"
    awk -v d="$ds" 'BEGIN { exit !(d < 0.05) }' \
        || { echo "the membrane's surface grew by $ds at $g um"; exit 1; }
done
for g in 2 4
do
    worst=$(awk '/point\(s\) inside walls/ { if ($3 > m) m = $3 } END { print m + 0 }' \
        $runs/RBC_$g/log.rbcLbmFoam)
    echo "pore $g um: at most $worst point(s) inside walls at a time"
    [ "$worst" -le 4 ] || { echo "the membrane crossed the walls ($worst points) at $g um"; exit 1; }
done
[ -s template-pore/gapStudy/gapStudy.dat ] || { echo "no table"; exit 1; }
echo "rbcPore: critical gap in (2, 4] um, front of the blocked cell at $front m"
