#!/bin/bash
# gapWindow.sh <rbcConstriction dir> <work dir>: one gap, two cells of the
# library (etc/cellTypes, no constant/cellTypes in the case), one run each.
# In a 20 x 20 um channel with an 8 um gap (8 um pore filters retain
# circulating tumour cells), a 15 um CTC must be blocked in front of the
# gap and a red cell must pass; the passage monitor decides and ends each
# run. Neither may put a point inside a wall; the CTC keeps its volume
# within 1%.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
run_type()
{
    local type=$1 expect=$2 rot=$3
    case_copy "$src" "$work/$type"
    ./Allclean > /dev/null
    rm -rf constant/cellTypes
    ./makeMesh 8 10 20 20 > /dev/null
    cat > constant/cellProperties <<CELLS
FoamFile { version 2.0; format ascii; class dictionary; object cellProperties; }
cells { c0 { type $type; position (10e-6 10e-6 10e-6); rotation $rot; } }
flowDirection       (1 0 0);
statisticsInterval  50;
contact { walls { $type { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
passage { cell c0; gap (20e-6 30e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
CELLS
    blockMesh > log.blockMesh 2>&1
    rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -30 log.rbcLbmFoam; exit 1; }
    grep -q "Cell type $type from the library" log.rbcLbmFoam \
        || { echo "$type not read from the library"; exit 1; }
    if grep -q "inside walls" log.rbcLbmFoam; then
        grep -m3 "inside walls" log.rbcLbmFoam; echo "$type points entered a wall"; exit 1
    fi
    local o=postProcessing/passage/0/outcome
    local got; got=$(foamDictionary -entry outcome -value $o)
    echo "$type at the 8 um gap: $got at $(foamDictionary -entry time -value $o) s," \
         "largest elongation $(foamDictionary -entry maxElongation -value $o)"
    [ "$got" = "$expect" ] || { echo "$type: expected $expect"; cat $o; exit 1; }
    grep -q "passage decided" log.rbcLbmFoam || { echo "$type: run not ended at the outcome"; exit 1; }
}
run_type RBC passed "(90 0 0)"
run_type CTC blocked "(0 0 0)"
awk '!/^#/ { if (!n++) V0 = $10; V = $10 } END {
    d = V/V0 - 1; if (d < 0) d = -d
    printf "CTC volume change %.3f%%\n", 100*d; exit !(d < 0.01) }' \
    postProcessing/cells/0/cellStatistics.dat
echo "gapWindow: at 8 um the RBC passes and the CTC is blocked"
