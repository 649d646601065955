#!/bin/bash
# beadBlocked.sh <rbcConstriction dir> <work dir>: a stiff bead 6 um across
# carried against the 4 um gap of the constriction case must stop in front
# of it: its centre stays upstream of the gap entrance (x = 20 um) and its
# leading edge less than its radius (3 um) into the slit (a rigid sphere's
# front cap would reach 0.76 um into it; this bead, 500-5000 times as stiff
# as a red cell but not rigid, is pressed 2 um in: measured centre
# 18.96 um, leading edge 21.99 um), it comes to rest (below 2% of the
# 5 mm/s inlet velocity), its volume holds within 1%, and no point enters
# a wall at any step
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
cat > constant/cellTypes/bead <<'TYPE'
FoamFile { version 2.0; format ascii; class dictionary; object bead; }
// A stiff bead: a sphere 6 um across with moduli 500-5000 times the RBC's
units       micro;
mesh        { shape sphere; radius 3; nodes 400; }
mass        2;          // pg: stable at dt 2e-7 with these moduli (1.8 < 2)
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
cells { bead0 { type bead; position (9e-6 6e-6 5e-6); } }
flowDirection       (1 0 0);
statisticsInterval  50;
contact { walls { bead { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
passage { cell bead0; gap (20e-6 30e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
CELLS
foamDictionary -entry endTime -set 0.004 system/controlDict > /dev/null
./makeMesh 4 > /dev/null
blockMesh > log.blockMesh 2>&1
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -30 log.rbcLbmFoam; exit 1; }
if grep -q "inside walls" log.rbcLbmFoam; then
    grep -m3 "inside walls" log.rbcLbmFoam; echo "bead points entered a wall"; exit 1
fi
# last statistics line: time id type cx cy cz vx vy vz V S extents
stats=postProcessing/cells/0/cellStatistics.dat
awk '!/^#/ { if (!n++) V0 = $10; last = $0; lx = $4 + 0.5*$12 } END {
    split(last, f); v = sqrt(f[7]^2 + f[8]^2 + f[9]^2)
    printf "bead: centroid x %.3f um, leading edge %.3f um, speed %.3g m/s, volume change %.3f%%\n",
        f[4]*1e6, lx*1e6, v, 100*(f[10]/V0 - 1)
    if (f[4] >= 20e-6) { print "the bead entered the gap"; exit 1 }
    if (lx >= 23e-6) { print "the bead is squeezing into the gap"; exit 1 }
    if (v > 0.02*5e-3) { print "the bead is still moving"; exit 1 }
    d = f[10]/V0 - 1; if (d < 0) d = -d; if (d > 0.01) { print "volume not held"; exit 1 }
}' "$stats"
# the passage monitor calls it blocked and ends the run before endTime
outcome=postProcessing/passage/0/outcome
[ "$(foamDictionary -entry outcome -value $outcome)" = blocked ] \
    || { echo "passage monitor: not blocked"; cat $outcome; exit 1; }
tb=$(foamDictionary -entry time -value $outcome)
awk -v t="$tb" 'BEGIN { exit !(t < 0.004) }' || { echo "run not stopped at the outcome ($tb s)"; exit 1; }
grep -q "passage decided" log.rbcLbmFoam || { echo "no early end logged"; exit 1; }
echo "passage monitor: blocked at $tb s, run ended there"
echo "beadBlocked: stopped in front of the gap, no wall crossing"
