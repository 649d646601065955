#!/bin/bash
# gapStudyNucleus.sh <rbcConstriction dir> <work dir>: rbcGapStudy with a
# studied type that holds a second object (types (bead bead+core), as
# CTC+nucleus): each bead+core run places a rigid core 4 um across inside
# the 6 um library bead, the passage followed on the bead. A core well
# inside a rigid bead must not change its passage: both types' critical
# gaps are the bead's diameter, bracketed the same (5 um blocked, 6 um
# passed), and the core stays inside at every run (the solver's check of
# a nucleus's points outside its cell finds none). The core's type file
# counts as an input of the runs: changed, they are run again.
# (About 30 s on 2 cores: 8 runs of 2-4 s, twice.)
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
rm -rf constant/cellTypes; mkdir constant/cellTypes
cat > constant/cellTypes/core <<'TYPE'
FoamFile { version 2.0; format ascii; class dictionary; object core; }
// A rigid core 4 um across (the library bead's moduli), inside the bead
units       micro;
mesh        { shape sphere; radius 2; nodes 200; }
mass        40;         // pg: stable at dt 2e-7 s with these moduli
friction    1.17;
forces
{
    stretching  { ks  40; }
    bending     { kb  8; }
    localArea   { kal 50; }
    globalArea  { kag 500; }
    volume      { kv  5000; }
}
TYPE
cat > system/gapStudyDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object gapStudyDict; }
meshCommand   "./makeMesh $gap";
gapStep       1;
types         (bead bead+core);
gaps          (4 8);
resolution    1;
position      (9e-6 6e-6 5e-6);
passage       { gap (20e-6 30e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
contact
{
    walls
    {
        bead { strength 1e-12; cutoff 0.5e-6; exponent 2; }
        core { strength 1e-12; cutoff 0.5e-6; exponent 2; }
    }
    cells { bead_core { types (bead core); strength 1e-11; cutoff 0.8e-6; exponent 2; } }
}
endTime       0.006;
parallel      2;
reportInterval 1;
DICT
# (the solver's own progress lines every 0.5 s, for the study's)
foamDictionary -entry reportInterval -set 0.5 constant/lbmProperties > /dev/null
rbcGapStudy > log.rbcGapStudy 2>&1 || { cat log.rbcGapStudy; exit 1; }
cat log.rbcGapStudy
# progress of the runs going on, every reportInterval (1 s; a run takes 2-4)
# (the solver's own progress lines come every 0.5 s: the runs, of 2-4
# s, have them while they go)
grep -E -m1 "^rbcGapStudy: [0-9]+ of [0-9]+ runs of this round done; running: .*bead(\+core)? at [0-9]+ um: t = [0-9.e-]+ ms of 6 ms, step [0-9]+, [0-9.]+ steps/s, [0-9.]+ MLUPS, ETA at most" log.rbcGapStudy \
    || { echo "no progress line of the runs going on"; exit 1; }
bracket() { sed -n "s/.*critical gap $1: between \([0-9.]*\) um (blocked) and \([0-9.]*\) um (passed).*/\1 \2/p" gapStudy/gapStudy.summary; }
b=$(bracket bead); c=$(bracket 'bead+core')
echo "bead: $b; bead+core: $c"
[ "$b" = "5 6" ] || { echo "bead: critical gap '$b', expected 5 6 (its diameter)"; exit 1; }
[ "$c" = "$b" ] || { echo "bead+core: critical gap '$c', expected the bead's ($b)"; exit 1; }
# each bead+core run has the core inside the bead, and it stayed there
n=0
for d in gapStudy/runs/bead+core_*; do
    grep -q "c1 { type core; .* inside c0; }" $d/constant/cellProperties \
        || { echo "$d: no core inside the bead"; grep cells $d/constant/cellProperties; exit 1; }
    ! grep -q "outside its cell" $d/log.rbcLbmFoam \
        || { grep -m2 "outside its cell" $d/log.rbcLbmFoam; echo "$d: the core left the bead"; exit 1; }
    n=$((n + 1))
done
[ $n -ge 3 ] || { echo "only $n bead+core runs"; exit 1; }
for d in gapStudy/runs/bead_*; do
    ! grep -q "c1 {" $d/constant/cellProperties || { echo "$d: a core in the bead alone"; exit 1; }
done
# the core's type changed: the runs are run again (its file is the
# template's, copied into every run, so the bead's runs too)
sed -i 's/^friction    1.17;/friction    1.2;/' constant/cellTypes/core
rbcGapStudy > log.rbcGapStudy.2 2>&1 || { cat log.rbcGapStudy.2; exit 1; }
again=$(grep -c "bead+core at gap .*run again: its inputs had changed" log.rbcGapStudy.2 || true)
[ "$again" = "$n" ] || { cat log.rbcGapStudy.2; echo "after the core's change: $again of $n core runs redone"; exit 1; }
echo "gapStudyNucleus: passed"
