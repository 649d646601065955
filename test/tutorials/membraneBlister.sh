#!/bin/bash
# membraneBlister.sh <rbcConstriction dir> <work dir>: a white cell (the
# library's WBC, 10 um) pushed at 5 mm/s into the 7 um spacing of two posts
# (makeMesh -posts 2 -centre 7 6 18, ctcFilter's post study). With the
# RBC's global area x 10 (kag 10 nN, the library's WBC before) the squeezed
# sphere keeps its area and loses volume, and against kv its pressure
# blows a blister at its rear: a triangle at 3 times its rest area at
# 2.86 ms, 68 times at 2.94, a point off the lattice at 2.95. The stop had
# blamed the wall contact (one point had entered a post in the last step)
# and advised its floor. The stop must name the stretch, from when a
# triangle passed 3 times its area (behind the centroid, away from the
# walls), and the walls only as its consequence. The library's WBC (kag 1)
# passes the same spacing, its largest triangle below 3 times its area
# (measured 1.4-1.8 at 5-7 um).
source "$(dirname "$0")/caseCopy.sh" || exit 1
source "$(dirname "$0")/expectFatal.sh" || exit 1
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
rm -rf constant/cellTypes
./makeMesh -posts 2 -centre 7 6 18 > /dev/null || exit 1
cat > constant/cellProperties <<CELLS
FoamFile { version 2.0; format ascii; class dictionary; object cellProperties; }
cells { c0 { type WBC; position (12e-6 0 9e-6); rotation (0 0 0); } }
flowDirection       (1 0 0);
statisticsInterval  50;
contact { walls { WBC { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
passage { cell c0; gap (30e-6 36e-6); blockedSpeed 1e-4; blockedTime 5e-4; stopAtOutcome yes; }
CELLS
foamDictionary -entry endTime -set 0.008 system/controlDict > /dev/null
mkdir -p constant/cellTypes
cp "$RBC_PROJECT_DIR/etc/cellTypes/WBC" constant/cellTypes/WBC
foamDictionary -entry forces/globalArea/kag -set 10 constant/cellTypes/WBC > /dev/null || exit 1
expect_fatal membraneBlister kag10 "Cell 0 had a membrane triangle at [0-9.]+ times its rest area at time [0-9.e-]+ s \(above 3 times from time [0-9.e-]+ s, at \([-0-9.e ]+\) m, [0-9.e-]+ m behind its centroid along the flow, more than [0-9.e-]+ m from any wall\): the membrane tore locally before it diverged\. Its local terms, stretching \(ks\) and localArea \(kal\).*lowering those"
grep -q "entered walls only after that stretch" log.rbcLbmFoam \
    || { echo "the walls entered after the blister not named its consequence"; exit 1; }
if grep -q "had entered walls" log.rbcLbmFoam
then
    echo "the stop still blames the wall contact"; exit 1
fi
grep -q "is outside the lattice" log.rbcLbmFoam || { echo "not the point off the lattice"; exit 1; }
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing membranes membranes.pvd constant/cellTypes
rbcLbmFoam > log.library 2>&1 || { tail -20 log.library; echo "the library's WBC: the run failed"; exit 1; }
got=$(foamDictionary -entry outcome -value postProcessing/passage/0/outcome)
[ "$got" = passed ] || { echo "the library's WBC at 7 um: $got, expected passed"; exit 1; }
top=$(sed -n 's/^Largest membrane stretch: a triangle at \([0-9.]*\) times.*/\1/p' log.library)
grep "^Largest membrane stretch" log.library
python3 -c "import sys; sys.exit(0 if 1 < float('$top') < 3 else 1)" \
    || { echo "largest stretch '$top' not in (1, 3)"; exit 1; }
echo "membraneBlister: the blister named in the stop; the library's WBC passes 7 um (largest stretch $top)"
