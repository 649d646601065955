#!/bin/bash
# cellPair.sh <rbcConstriction dir> <work dir>: two red cells in plasma at
# rest in the straight channel (makeMesh 12: no constriction), pushed
# rim to rim (1.2 um apart) by opposite forces of 300 pN for 3 ms, then
# released.
# While pushed, contact (cutoff 1 um, above the 0.62 um mesh edge) keeps them
# apart: no point of one inside the other at any check (every 50 steps),
# none in a wall, and the closest points stay at least 1/20 of the cutoff
# apart (50 nm). Released, they separate: the closest approach grows by
# 10% or more (the repulsion and the cells' elastic recoil; nothing acts
# beyond the cutoff in fluid at rest, so they stop within it).
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
cat > constant/cellProperties <<'CELLS'
FoamFile { version 2.0; format ascii; class dictionary; object cellProperties; }
cells
{
    left  { type RBC; position (24.5e-6 6e-6 5e-6); rotation (90 0 0);
            force (3e-10 0 0); forceUntil 3e-3; }
    right { type RBC; position (33.5e-6 6e-6 5e-6); rotation (90 0 0);
            force (-3e-10 0 0); forceUntil 3e-3; }
}
flowDirection       (1 0 0);
statisticsInterval  50;
contact
{
    walls { RBC { strength 1e-12; cutoff 0.5e-6; exponent 2; } }
    cells { RBC_RBC { types (RBC RBC); strength 1e-12; cutoff 1e-6; exponent 2; } }
}
CELLS
foamDictionary -entry boundaryField/inlet/value -set "uniform (0 0 0)" 0/U > /dev/null
foamDictionary -entry endTime -set 0.005 system/controlDict > /dev/null
./makeMesh 12 > /dev/null
blockMesh > log.blockMesh 2>&1
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -30 log.rbcLbmFoam; exit 1; }
if grep -Eq "inside walls|inside cell" log.rbcLbmFoam; then
    grep -Em3 "inside walls|inside cell" log.rbcLbmFoam; echo "points crossed"; exit 1
fi
awk '!/^#/ {
        if ($3 > 0) { print "points inside the other cell at", $1; bad = 1 }
        if ($1 <= 3e-3) { if ($2 >= 0 && (!seen || $2 < dmin)) { dmin = $2; seen = 1 } }
        else last = $2
    }
    END {
        if (!seen) { print "the cells never came within the cutoff"; exit 1 }
        printf "closest approach while pushed %.4g m; at the end %.4g m (-1: beyond the cutoff)\n", dmin, last
        if (bad) exit 1
        if (dmin < 0.05*1e-6) { print "closer than 1/20 of the cutoff"; exit 1 }
        if (last >= 0 && last < 1.1*dmin) { print "the cells did not separate"; exit 1 }
    }' postProcessing/cells/0/contact.dat
echo "cellPair: pushed together without overlap, separated when released"
