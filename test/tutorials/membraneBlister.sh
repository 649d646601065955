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
# walls), and the walls only as its consequence; rbcGapStudy's reason for
# such a failed run must say the membrane had torn first. A fast
# divergence (a drag instability), whose triangles stretch only in its
# last steps, must not be called a tear. The library's WBC (kag 1)
# passes the same spacing, its largest triangle below 3 times its area
# (measured 1.2 at 7 um, 1.4-1.8 at 4-6 um).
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
# (written at 2.9 ms, within the tear: a restart from there must go on
# counting it)
foamDictionary -entry writeInterval -set 0.0029 system/controlDict > /dev/null
expect_fatal membraneBlister kag10 "cell c0 \(id 0\) had a membrane triangle at [0-9.]+ times its rest area at time [0-9.e-]+ s \(above 3 times at every check from time [0-9.e-]+ s, [0-9]+ steps before the stop, first at \([-0-9.e ]+\) m, [0-9.e-]+ m behind its centroid along the flow, more than [0-9.e-]+ m from any wall\): the membrane tore locally before it diverged\. Its local terms, stretching \(ks\) and localArea \(kal\).*lowering those"
grep -q "entered walls only after that stretch" log.rbcLbmFoam \
    || { echo "the walls entered after the blister not named its consequence"; exit 1; }
if grep -q "had entered walls" log.rbcLbmFoam
then
    echo "the stop still blames the wall contact"; exit 1
fi
grep -q "is outside the lattice" log.rbcLbmFoam || { echo "not the point off the lattice"; exit 1; }
since=$(grep -o "at every check from time [0-9.e-]* s, [0-9]* steps" log.rbcLbmFoam)
echo "uninterrupted: $since"
# the restart from 2.9 ms: the tear kept in uniform/cellState, the same
# onset, and the steps counted from it (the ascii fields restart to 8
# digits: the stop may come a step or two apart; measured 430 and 431)
grep -q "since *0.00286" 0.0029/uniform/cellState || { sed -n '/^stretch/,/^}/p' 0.0029/uniform/cellState; echo "no tear in the state"; exit 1; }
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
mv log.rbcLbmFoam log.uninterrupted
meshed=1 expect_fatal membraneBlister kag10Restart "the membrane tore locally before it diverged"
again=$(grep -o "at every check from time [0-9.e-]* s, [0-9]* steps" log.rbcLbmFoam)
echo "restarted: $again"
python3 - "$since" "$again" <<'PY' || { echo "after the restart: '$again', not as '$since'"; exit 1; }
import re, sys
a, b = (re.search(r"time ([0-9.e-]+) s, ([0-9]+) steps", x).groups() for x in sys.argv[1:])
sys.exit(0 if a[0] == b[0] and abs(int(a[1]) - int(b[1])) <= 5 else 1)
PY
foamDictionary -entry startFrom -set startTime system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.0005 system/controlDict > /dev/null
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing membranes membranes.pvd constant/cellTypes
rbcLbmFoam > log.library 2>&1 || { tail -20 log.library; echo "the library's WBC: the run failed"; exit 1; }
got=$(foamDictionary -entry outcome -value postProcessing/passage/0/outcome)
[ "$got" = passed ] || { echo "the library's WBC at 7 um: $got, expected passed"; exit 1; }
top=$(sed -n 's/^Largest membrane stretch: a triangle at \([0-9.]*\) times.*/\1/p' log.library)
grep "^Largest membrane stretch" log.library
python3 -c "import sys; sys.exit(0 if 1 < float('$top') < 3 else 1)" \
    || { echo "largest stretch '$top' not in (1, 3)"; exit 1; }
# rbcGapStudy: the failed runs' reasons say the membrane had torn first
# (the kag-10 WBC at 6 and 7 um both diverge so)
mkdir -p constant/cellTypes
cp "$RBC_PROJECT_DIR/etc/cellTypes/WBC" constant/cellTypes/WBC
foamDictionary -entry forces/globalArea/kag -set 10 constant/cellTypes/WBC > /dev/null || exit 1
cat > system/gapStudyDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object gapStudyDict; }
meshCommand   "./makeMesh -posts 2 -centre $gap 6 18";
gapStep       1;
types         (WBC);
gaps          (6 7);
resolution    1;
position      (12e-6 0 9e-6);
passage       { gap (30e-6 36e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
endTime       0.008;
contact       { walls { WBC { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
drive         { type velocity; value 5e-3; }
parallel      2;
DICT
rbcGapStudy > log.rbcGapStudy 2>&1 && { cat log.rbcGapStudy; echo "the study should have failed"; exit 1; }
[ "$(grep -c "reason: rbcLbmFoam failed (status 1): .*(the membrane had torn locally first, a triangle at [0-9.]* times its rest area: the cell type's ks and kal, or kv and kag" log.rbcGapStudy)" = 2 ] \
    || { cat log.rbcGapStudy; echo "the failed runs' reasons do not say the membrane had torn first"; exit 1; }
rm -rf gapStudy constant/cellTypes system/gapStudyDict
# a fast divergence: a red cell on cells of 0.5 um at the time step of
# 1 um cells (the drag coupling 1.38, above its warning of 0.9) diverges
# within 54 steps, its triangles stretched 4.8 times at the check of step
# 50: the divergence's own stretch, not a tear before it
./makeMesh -cell 0.5 -deltaT 2e-7 2 10 20 20 > /dev/null || exit 1
cat > constant/cellProperties <<CELLS
FoamFile { version 2.0; format ascii; class dictionary; object cellProperties; }
cells { c0 { type RBC; position (10e-6 5e-6 10e-6); rotation (90 0 0); } }
flowDirection       (1 0 0);
statisticsInterval  50;
contact { walls { RBC { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
CELLS
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing membranes membranes.pvd
expect_fatal membraneBlister fast "cell c0 \(id 0\) had a membrane triangle at [0-9.]+ times its rest area at time [0-9.e-]+ s, above 3 times only from [0-9]+ step\(s\) before the stop \(checked every 50\): the divergence's own stretch, not its cause"
grep -q "the membrane tore locally" log.rbcLbmFoam && { echo "a fast divergence's stretch called a tear"; exit 1; }
echo "membraneBlister: the blister named in the stop; the library's WBC passes 7 um (largest stretch $top)"
