#!/bin/bash
# cellForceOnWall.sh <rbcConstriction dir> <work dir>: the forces on
# patches count what the cells put on the walls. A stiff bead 6 um across
# in a closed box of plasma (16 x 12 x 12 um, walls all round, at rest) is
# pushed towards the wall x = 0 (patch left) by an external force F of
# -200 pN along x. Nothing else acts on the box's contents, so once they
# move steadily the walls take all of F (momentum balance of the box):
#   - while the bead drifts, through the fluid (the drag it gives the
#     fluid, carried to all the walls as pressure and shear);
#   - once it rests on the left wall, through its contact: the fluid then
#     carries nothing, and the force is the cells' column alone, on left.
# Checked (N = 500 steps between samples; measured in brackets):
#   - drifting (2 ms): the total within 0.1% of F (1.2e-5; the contents
#     still accelerate a little), the cells' column below 0.1% (0: no
#     point near a wall);
#   - at rest (12 ms, the end): the total within 1e-5 of F (below 1e-8),
#     the fluid's part below 0.1% (1e-6); the left patch's total within
#     1e-5 (1.4e-7) and its cells' column within 1e-4 (1e-6); the other
#     walls below 0.1% of F (2e-4: the fluid's transverse push on the
#     links at the box's edges, which the left patch's cancels).
# Before the cells' share was counted the resting bead read 0 N.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"; cd "$work"
mkdir -p 0 constant/cellTypes system
cp "$src"/constant/transportProperties "$src"/constant/turbulenceProperties constant/
cp "$src"/system/fvSchemes "$src"/system/fvSolution system/
cat > system/controlDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application     rbcLbmFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         0.012;
deltaT          2e-07;
writeControl    runTime;
writeInterval   0.012;
writeFormat     binary;
DICT
cat > system/blockMeshDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1e-6;
vertices ((0 0 0) (16 0 0) (16 12 0) (0 12 0) (0 0 12) (16 0 12) (16 12 12) (0 12 12));
blocks (hex (0 1 2 3 4 5 6 7) (16 12 12) simpleGrading (1 1 1));
boundary
(
    left  { type wall; faces ((0 4 7 3)); }
    walls { type wall; faces ((1 2 6 5) (0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
DICT
cat > 0/U <<'FIELD'
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField { left { type noSlip; } walls { type noSlip; } }
FIELD
cat > 0/p <<'FIELD'
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField { left { type zeroGradient; } walls { type zeroGradient; } }
FIELD
cat > constant/lbmProperties <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object lbmProperties; }
collisionModel  TRT;
magic           0.1875;
rho             [1 -3 0 0 0 0 0] 1025;
checkInterval   500;
forces          { patches (left walls); writeInterval 500; }
DICT
cat > constant/cellTypes/bead <<'TYPE'
FoamFile { version 2.0; format ascii; class dictionary; object bead; }
units       micro;
mesh        { shape sphere; radius 3; nodes 400; }
mass        2;          // pg
friction    1.17;       // pg/us
forces
{
    stretching  { ks  4; }      // nN
    bending     { kb  0.8; }    // nN
    localArea   { kal 5; }      // nN
    globalArea  { kag 50; }     // nN
    volume      { kv  500; }    // nN/um2
}
TYPE
cat > constant/cellProperties <<'CELLS'
FoamFile { version 2.0; format ascii; class dictionary; object cellProperties; }
cells { bead0 { type bead; position (8.5e-6 6e-6 6e-6); force (-2e-10 0 0); } }
statisticsInterval  500;
contact { walls { bead { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
CELLS
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -30 log.rbcLbmFoam; exit 1; }
if grep -q "inside walls" log.rbcLbmFoam; then
    grep -m3 "inside walls" log.rbcLbmFoam; echo "bead points entered a wall"; exit 1
fi
d=postProcessing/forces/0
grep -q '^# Time total_x total_y total_z fluid_x fluid_y fluid_z cells_x cells_y cells_z' $d/force.dat \
    || { head -5 $d/force.dat; echo "force.dat: no fluid and cells columns"; exit 1; }
# the bead's centroid: drifting at the sample near 2 ms, resting at the end
stats=postProcessing/cells/0/cellStatistics.dat
awk '!/^#/ { if ($1 > 0.0019 && $1 < 0.0021) print "drift", $1, $4, $7; last = $0 }
     END { split(last, f); print "rest", f[1], f[4], f[7] }' $stats
awk '!/^#/ && $1 > 0.0019 && $1 < 0.0021 { if ($4 < 4.5e-6 || -$7 < 1e-4) bad = 1; n++ }
     END { if (!n || bad) { print "the bead does not drift freely at 2 ms"; exit 1 } }' $stats
awk '!/^#/ { last = $0 } END { split(last, f); v = sqrt(f[7]^2 + f[8]^2 + f[9]^2)
     if (f[4] > 4e-6 || v > 1e-6) { print "the bead is not at rest on the left wall"; exit 1 } }' $stats
# force.dat: time, total, fluid, cells; F = -2e-10 N along x
check() {   # check <file> <time or last> <what> <awk test on t (total), f, c>
    local line
    if [ "$2" = last ]; then line=$(grep -v '^#' "$1" | tail -1)
    else line=$(grep -v '^#' "$1" | awk -v t="$2" '$1 + 0 >= t - 1e-12 { print; exit }'); fi
    [ -n "$line" ] || { echo "$1: no sample at $2"; exit 1; }
    echo "$line" | awk -v what="$3" "{ tx = \$2; ty = \$3; tz = \$4; fx = \$5; cx = \$8
        printf \"%s (%s s): total (%.7g %.4g %.4g) N, fluid_x %.4g, cells_x %.7g\\n\", what, \$1, tx, ty, tz, fx, cx
        if (!($4)) { print what \": FAILED\"; exit 1 } }"
}
check $d/force.dat 0.002 "all walls, drifting" \
    'tx < -0.999*2e-10 && tx > -1.001*2e-10 && cx*cx < (1e-3*2e-10)^2'
check $d/force.dat last "all walls, at rest" \
    'tx < -0.99999*2e-10 && tx > -1.00001*2e-10 && fx*fx < (1e-3*2e-10)^2 && ty*ty + tz*tz < (1e-5*2e-10)^2'
check $d/force_left.dat last "left, at rest" \
    'tx < -0.99999*2e-10 && tx > -1.00001*2e-10 && cx < -0.9999*2e-10 && cx > -1.0001*2e-10'
check $d/force_walls.dat last "other walls, at rest" \
    'tx*tx + ty*ty + tz*tz < (1e-3*2e-10)^2'
echo "cellForceOnWall: the walls take the bead's force, through the fluid and through its contact"
