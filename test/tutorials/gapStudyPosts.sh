#!/bin/bash
# gapStudyPosts.sh <rbcConstriction dir> <work dir>: a post-spacing study.
# rbcGapStudy with the mesh command "makeMesh -posts 2 -centre $gap": two
# 6 um posts across the channel with three gaps of the spacing studied,
# the channel centred on y = 0 so that the middle gap lies on y = 0 at
# every spacing, where the cell is placed. The library's rigid bead (6 um)
# at spacings 4 and 8 um (the 1 um lattice): blocked at the middle gap's
# entrance at 4 um (measured: its front 1.3 um into the gap, which begins
# at x = 30 um, its centroid at 28.3 um), passed through the middle gap
# at 8 um, on the centre line (|cy| below 0.1 um; measured 3e-10 m). Without -centre the channel spans y from 0 and the middle gap
# moves with the spacing (10-14 um at spacing 4, 14-22 um at 8): the bead at
# y = 0 would meet a wall, not the gap.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
rm -rf constant/cellTypes
./makeMesh -posts 2 -centre 4 6 10 > log.makeMesh
grep -q "y from -12 to 12" log.makeMesh || { cat log.makeMesh; echo "not centred on y = 0"; exit 1; }
grep -q "// 2 posts leave 3 gaps of 4 um (y from -12 to -8, -2 to 2, 8 to 12)" system/blockMeshDict \
    || { grep '^//' system/blockMeshDict; echo "the middle gap is not on y = 0"; exit 1; }
# an odd number of posts puts a post on y = 0: said
./makeMesh -posts 3 -centre 4 6 10 | grep -q "warning: -centre with 3 post(s), an odd number: the middle post, not a gap, lies on y = 0" \
    || { echo "no warning of a post on the centre line"; exit 1; }
cat > system/gapStudyDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object gapStudyDict; }
meshCommand   "./makeMesh -posts 2 -centre $gap 6 10";
gapStep       1;
types         (bead);
gaps          (4 8);
resolution    4;
position      (15e-6 0 5e-6);
passage       { gap (30e-6 36e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
contact       { walls { bead { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
endTime       0.008;
parallel      2;
DICT
rbcGapStudy > log.rbcGapStudy 2>&1 || { cat log.rbcGapStudy; exit 1; }
cat log.rbcGapStudy
grep -q "critical gap bead: between 4 um (blocked) and 8 um (passed)" gapStudy/gapStudy.summary \
    || { cat gapStudy/gapStudy.summary; echo "expected the bead blocked at 4 um and passed at 8 um"; exit 1; }
# passed through the middle gap: the centroid's y stays within 0.1 um of
# 0 (the flow is symmetric about it)
o=gapStudy/runs/bead_4/postProcessing/passage/0/outcome
foamDictionary -entry reason -value $o
awk '!/^#/ { y = $5; if (y < 0) y = -y; if (y > m) m = y } END { printf "largest |cy| %.3g m\n", m; exit !(m < 1e-7) }' \
    gapStudy/runs/bead_8/postProcessing/cells/0/cellStatistics.dat \
    || { echo "the bead left the centre line at 8 um"; exit 1; }
# a longer endTime: both runs, decided at about 2.5 ms, stand (they had
# been run again; their outcome cannot change); an endTime before the
# 4 um run's decision (2.49 ms) but after the 8 um one's (2.45): the 4 um
# run again, the 8 um run stands
foamDictionary -entry endTime -set 0.01 system/gapStudyDict > /dev/null
rbcGapStudy > log.longer 2>&1 || { cat log.longer; exit 1; }
[ "$(grep -c "(resumed)" log.longer)" = 2 ] || { cat log.longer; echo "longer endTime: both decided runs should stand"; exit 1; }
foamDictionary -entry endTime -set 0.00247 system/gapStudyDict > /dev/null
rbcGapStudy > log.shorter 2>&1 || true
grep -q "run [0-9]: bead at gap 8 um: passed.*(resumed)" log.shorter \
    && grep -q "bead at gap 4 um: .*run again: its inputs had changed" log.shorter \
    || { cat log.shorter; echo "shorter endTime: the 4 um run should run again, the 8 um run stand"; exit 1; }
foamDictionary -entry endTime -set 0.008 system/gapStudyDict > /dev/null

# a study set up wrong: three posts (a post on the centre line) made 10 um
# long, the passage region left at 30-36 um. The summary says both (the
# mesh command's warning and the solver's had stood in the runs' logs
# only, and the summary read as a physical result)
mkdir misset && cp -r 0 constant system makeMesh misset/
(
    cd misset
    sed -i 's|^meshCommand .*|meshCommand   "./makeMesh -posts 3 -centre $gap 10 10";|' system/gapStudyDict
    st=0; rbcGapStudy > log.rbcGapStudy 2>&1 || st=$?
    cat gapStudy/gapStudy.summary
    grep -q "^warning (bead 4, bead 8 um): makeMesh: warning: -centre with 3 post(s), an odd number: the middle post, not a gap, lies on y = 0" \
        gapStudy/gapStudy.summary || { echo "misset: the mesh command's warning not in the summary"; exit 1; }
    grep -q "^warning (bead 4, bead 8 um): passage gap region of cell c0, 30 to 36 um, ends inside the narrowest section of the flow (the fewest fluid nodes across it), 30 to 40 um along x" \
        gapStudy/gapStudy.summary || { echo "misset: the passage region's warning not in the summary"; exit 1; }
)
echo "gapStudyPosts: a post-spacing study, the bead blocked at 4 um and passed at 8 um; a wrong set-up's warnings in the summary"
