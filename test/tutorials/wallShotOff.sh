#!/bin/bash
# wallShotOff.sh <rbcConstriction dir> <work dir>: a red cell off the
# centre line (y = 5 um in a 20 x 20 um channel) at a 2 um slit. With the
# default floor of the wall contact (0.01: the force capped at 10^4 times
# the strength) a point that entered the wall is kicked off through the
# fluid and leaves the lattice at 2.3 ms; the fatal error had blamed the
# moduli or the outlet only. It must name the wall contact, the steps
# with points in walls, and the floor; with floor 0.1, as the message
# advises, the same cell passes the slit. In both the membrane is pinched
# at the slit's corner: a triangle at 3 times its rest area at 1.96 ms,
# inside the wall, 60 to 100 times later (the same at 0.5 um cells: 3
# times at 1.235 ms, 61 times in the pass). The stop must name it, at the
# wall (the pass's log gives its largest stretch).
source "$(dirname "$0")/caseCopy.sh" || exit 1
source "$(dirname "$0")/expectFatal.sh" || exit 1
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
rm -rf constant/cellTypes
./makeMesh 2 10 20 20 > /dev/null || exit 1
cells()   # cells <extra wall-contact entries>
{
    cat > constant/cellProperties <<CELLS
FoamFile { version 2.0; format ascii; class dictionary; object cellProperties; }
cells { c0 { type RBC; position (10e-6 5e-6 10e-6); rotation (90 0 0); } }
flowDirection       (1 0 0);
statisticsInterval  50;
contact { walls { RBC { strength 1e-12; cutoff 0.5e-6; exponent 2; $1 } } }
passage { cell c0; gap (20e-6 30e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
CELLS
}
foamDictionary -entry endTime -set 0.006 system/controlDict > /dev/null
cells ""
expect_fatal wallShotOff defaultFloor "Points of the cells had entered walls in [0-9]+ step\(s\) of this run.*Raise the floor of contact/walls"
grep -q "is outside the lattice" log.rbcLbmFoam || { echo "not the point off the lattice"; exit 1; }
grep -A1 "had entered walls" log.rbcLbmFoam | head -2 | cut -c1-200
grep -Eq "had a membrane triangle at [0-9.]+ times its rest area .*, inside a wall\): the membrane tore locally before it diverged\. At a wall, a pinch: the wall contact held points .*; see the wall contact below\." log.rbcLbmFoam \
    || { echo "the stop does not name the pinch at the wall"; exit 1; }
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing
cells "floor 0.1;"
rbcLbmFoam > log.floor 2>&1 || { tail -20 log.floor; echo "floor 0.1: the run failed"; exit 1; }
got=$(foamDictionary -entry outcome -value postProcessing/passage/0/outcome)
[ "$got" = passed ] || { echo "floor 0.1: $got, expected passed"; exit 1; }
grep "^Largest membrane stretch" log.floor
echo "wallShotOff: the fatal error names the wall contact and the pinch; with floor 0.1 the cell passes"
