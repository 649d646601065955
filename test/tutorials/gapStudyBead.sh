#!/bin/bash
# gapStudyBead.sh <rbcConstriction dir> <work dir>: rbcGapStudy on the
# constriction template with the library's rigid bead (6 um) over gaps 4-8
# um at the lattice's 1 um: its critical gap must be its diameter within
# one lattice spacing (smallest passing gap 5..7 um, the largest blocking
# one just below it). Run again in place, the study resumes every run and
# gives the same answer; a run redone from scratch gives the same outcome
# and transit time to the last digit.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
rm -rf constant/cellTypes
cat > system/gapStudyDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object gapStudyDict; }
meshCommand   "./makeMesh $gap";
gapStep       1;
types         (bead);
gaps          (4 8);
resolution    0.25;
position      (9e-6 6e-6 5e-6);
passage       { gap (20e-6 30e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
contact       { walls { bead { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
endTime       0.006;
parallel      1;
DICT
rbcGapStudy > log.rbcGapStudy 2>&1 || { cat log.rbcGapStudy; exit 1; }
cat log.rbcGapStudy
grep -q "bisecting to 1 um" log.rbcGapStudy || { echo "resolution not limited to gapStep"; exit 1; }
line=$(grep "critical gap bead" gapStudy/gapStudy.summary)
b=$(echo "$line" | sed -n 's/.*between \([0-9.]*\) um (blocked) and \([0-9.]*\) um (passed).*/\1/p')
p=$(echo "$line" | sed -n 's/.*between \([0-9.]*\) um (blocked) and \([0-9.]*\) um (passed).*/\2/p')
[ -n "$b" ] && [ -n "$p" ] || { echo "critical gap not bracketed: $line"; exit 1; }
awk -v b="$b" -v p="$p" 'BEGIN { exit !(p >= 5 && p <= 7 && p - b == 1) }' \
    || { echo "bead critical gap $b..$p um, expected its 6 um diameter within 1 um"; exit 1; }
[ -f gapStudy/gapStudy.dat ] && [ -f gapStudy/gapStudy.plot.dat ] || { echo "no study table"; exit 1; }
# the blocked run's reason in um, as the study's gaps (the solver's outcome
# file gives SI metres: "the centroid stayed at 1.4e-05 m ...")
grep "^bead $b blocked" gapStudy/gapStudy.dat | grep -q "stayed at [0-9.]* um, slower than 100 um/s" \
    || { echo "the blocked run's reason is not in um"; grep "^bead $b " gapStudy/gapStudy.dat; exit 1; }
! grep -q "[0-9] m[,) ]" gapStudy/gapStudy.dat || { echo "a reason in m"; cat gapStudy/gapStudy.dat; exit 1; }

# again in place: every run resumed, the same answer
cp gapStudy/gapStudy.summary log.summary.first
rbcGapStudy > log.rbcGapStudy.2 2>&1 || { cat log.rbcGapStudy.2; exit 1; }
n=$(grep -c "^rbcGapStudy: run " log.rbcGapStudy.2 || true)
r=$(grep -c "(resumed)" log.rbcGapStudy.2 || true)
[ "$n" = "$r" ] && [ "$r" -gt 0 ] || { echo "resumed $r of $n runs"; cat log.rbcGapStudy.2; exit 1; }
cmp -s log.summary.first gapStudy/gapStudy.summary || { echo "resumed study differs"; exit 1; }

# the run at the passing gap redone from scratch: the same outcome exactly
o=gapStudy/runs/bead_$p/postProcessing/passage/0/outcome
first="$(foamDictionary -entry outcome -value $o) $(foamDictionary -entry transitTime -value $o)"
rm -rf "gapStudy/runs/bead_$p"
rbcGapStudy > log.rbcGapStudy.3 2>&1 || { cat log.rbcGapStudy.3; exit 1; }
again="$(foamDictionary -entry outcome -value $o) $(foamDictionary -entry transitTime -value $o)"
[ "$first" = "$again" ] || { echo "repeated run: '$first' then '$again'"; exit 1; }

# runs too short to decide (endTime 20 us): every run inconclusive, the
# critical gap not bracketed, and the study ends with status 2 (it had
# ended with 0, as one with its answer)
mkdir short && cp -r 0 constant system makeMesh short/
(
    cd short
    sed -i 's/^gaps .*/gaps          (7 8);/; s/^endTime .*/endTime       2e-5;/' system/gapStudyDict
    status=0
    rbcGapStudy > log.rbcGapStudy 2>&1 || status=$?
    cat gapStudy/gapStudy.summary
    [ $status -eq 2 ] || { cat log.rbcGapStudy; echo "short: status $status, expected 2"; exit 1; }
    grep -q "critical gap bead: not bracketed (inconclusive at the largest gap 8 um: the run ended undecided" \
        gapStudy/gapStudy.summary || { echo "short: not reported as not bracketed"; exit 1; }
)

# a largest gap wider than the 12 um channel: said before the runs (it
# had shown only once the smaller gaps' runs were done)
mkdir wide && cp -r 0 constant system makeMesh wide/
(
    cd wide
    sed -i 's/^gaps .*/gaps          (7 14);/; s/^endTime .*/endTime       2e-5;/' system/gapStudyDict
    status=0
    rbcGapStudy > log.rbcGapStudy 2>&1 || status=$?
    grep -n "warning: the mesh command fails\|run 1:" log.rbcGapStudy
    w=$(grep -n "^rbcGapStudy: warning: the mesh command fails at the largest gap 14 um (makeMesh: gap 14 um must be at most 12 um" log.rbcGapStudy | cut -d: -f1)
    r=$(grep -n "^rbcGapStudy: run 1:" log.rbcGapStudy | cut -d: -f1)
    [ -n "$w" ] && [ -n "$r" ] && [ "$w" -lt "$r" ] || { cat log.rbcGapStudy; echo "wide: no warning before the runs"; exit 1; }
    [ $status -eq 1 ] || { echo "wide: status $status, expected 1 (a failed run)"; exit 1; }
)

# driven by a flow rate: 6e-13 m3/s through the 12 x 10 um inlet is 5 mm/s
# (the inlet area from the mesh), the bead passes 7 and 8 um
mkdir flow && cp -r 0 constant system makeMesh flow/
(
    cd flow
    sed -i 's/^gaps .*/gaps          (7 8);/' system/gapStudyDict
    echo 'drive { type flowRate; value 6e-13; }' >> system/gapStudyDict
    rbcGapStudy > log.rbcGapStudy 2>&1 || { cat log.rbcGapStudy; exit 1; }
    u=$(foamDictionary -entry boundaryField/inlet/value -value gapStudy/runs/bead_7/0/U)
    echo "flow-rate drive: inlet $u"
    echo "$u" | awk '{ gsub(/[()]/, ""); split($0, a, " "); d = a[2] - 0.005; if (d < 0) d = -d; exit !(d < 1e-9) }' \
        || { echo "inlet velocity $u, expected 0.005 m/s"; exit 1; }
    grep -q "passes already at the smallest gap 7 um" gapStudy/gapStudy.summary \
        || { cat gapStudy/gapStudy.summary; exit 1; }
)
# any gap (gapStep 0): makeMesh makes 4.5 um of 5 cells of 0.9 um, 7 um
# of 7 of 1 um, so the two runs have other lattices (and tau): the summary
# warns (it had been silent), and the table gives each run's spacing
mkdir anyGap && cp -r 0 constant system makeMesh anyGap/
(
    cd anyGap
    sed -i 's/^gaps .*/gaps          (4.5 7);/; s/^gapStep .*/gapStep       0;/; s/^resolution .*/resolution    2.5;/' system/gapStudyDict
    rbcGapStudy > log.rbcGapStudy 2>&1 || { cat log.rbcGapStudy; exit 1; }
    grep "warning: the runs differ in their lattice (dx 0.9 um tau .*, dx 1 um tau 1.4)" gapStudy/gapStudy.summary \
        || { cat gapStudy/gapStudy.summary; echo "no warning of the runs' lattices"; exit 1; }
    grep -q "^bead 4.5 .* 0.9 [0-9.]* 5 0 " gapStudy/gapStudy.dat \
        || { cat gapStudy/gapStudy.dat; echo "the run's lattice not in the table"; exit 1; }
)
# the first type's run failing at the smallest gap (here its mesh command,
# below 5 um) counts as not passing: the search goes on above it and finds
# the critical gap (it had ended with "not bracketed"); the study still
# ends with status 1 for the failed run
# rbcGapStudy in the case entered, which must end with status 1 (a failed
# run); its summary shown
study_with_a_failed_run() {
    local status=0
    rbcGapStudy > log.rbcGapStudy 2>&1 || status=$?
    cat gapStudy/gapStudy.summary
    [ $status -eq 1 ] || { cat log.rbcGapStudy; echo "$1: status $status, expected 1"; exit 1; }
}
mkdir failedLow && cp -r 0 constant system makeMesh failedLow/
(
    cd failedLow
    sed -i 's/^meshCommand .*/meshCommand   "test $gap -ge 5 \&\& .\/makeMesh $gap";/' system/gapStudyDict
    grep meshCommand system/gapStudyDict
    study_with_a_failed_run failedLow
    grep -q "critical gap bead: between 5 um (blocked) and 6 um (passed); undecided (failed or inconclusive, taken as not passing) at 4 um" \
        gapStudy/gapStudy.summary || { echo "failedLow: the critical gap not found above the failed run"; exit 1; }
)
# the window confirmed at its upper edge: with an 8 um bead to block, the
# window of the 6 um bead is 6 to 7 um; where the 6 um bead's run at 7 um
# fails (its mesh command, by the run's folder) the window is reported
# as not confirmed, not as found
mkdir unconfirmed && cp -r 0 constant system makeMesh unconfirmed/
(
    cd unconfirmed
    mkdir -p constant/cellTypes
    sed 's/object bead;/object big;/; s/^\( *radius *\)3;.*/\14;/; s/^mass .*/mass 40;/' \
        "$RBC_PROJECT_DIR/etc/cellTypes/bead" > constant/cellTypes/big
    grep -q "radius *4;" constant/cellTypes/big || { echo "big bead not made"; exit 1; }
    cat > system/gapStudyDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object gapStudyDict; }
meshCommand   "[ $(basename $PWD) != bead_7 ] && ./makeMesh $gap";
gapStep       1;
types         (bead big);
gaps          (6 10);
resolution    1;
position      (9e-6 6e-6 5e-6);
passage       { gap (20e-6 30e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
contact       { walls { bead { strength 1e-12; cutoff 0.5e-6; exponent 2; }
                        big { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
endTime       0.006;
parallel      1;
DICT
    study_with_a_failed_run unconfirmed
    grep -q "critical gap big: between 7 um (blocked) and 8 um (passed)" gapStudy/gapStudy.summary \
        || { echo "unconfirmed: the 8 um bead's critical gap is not 7-8 um"; exit 1; }
    grep -q "design window: not confirmed: bead passes at 6 um but is failed at 7 um, where big are blocked" \
        gapStudy/gapStudy.summary || { echo "unconfirmed: the window not reported as unconfirmed"; exit 1; }
)
# a type to block whose run fails (big2, a copy of big, its mesh command
# failing at 6 um) leaves its critical gap open: the window is undecided,
# not "none found" (which tells a designer that no gap works), and the
# other types' window is given, its lower edge marked as the end of the
# range studied (bead passes already at 6 um)
mkdir undecided && cp -r 0 constant system makeMesh undecided/
(
    cd undecided
    mkdir -p constant/cellTypes
    sed 's/object bead;/object big;/; s/^\( *radius *\)3;.*/\14;/; s/^mass .*/mass 40;/' \
        "$RBC_PROJECT_DIR/etc/cellTypes/bead" > constant/cellTypes/big
    sed 's/object big;/object big2;/' constant/cellTypes/big > constant/cellTypes/big2
    cat > system/gapStudyDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object gapStudyDict; }
meshCommand   "[ $(basename $PWD) != big2_6 ] && ./makeMesh $gap";
gapStep       1;
types         (bead big big2);
gaps          (6 8);
resolution    1;
position      (9e-6 6e-6 5e-6);
passage       { gap (20e-6 30e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
contact       { walls { bead { strength 1e-12; cutoff 0.5e-6; exponent 2; }
                        big { strength 1e-12; cutoff 0.5e-6; exponent 2; }
                        big2 { strength 1e-12; cutoff 0.5e-6; exponent 2; } } }
endTime       0.006;
parallel      1;
DICT
    study_with_a_failed_run undecided
    grep -q "design window: undecided: the critical gap of big2 (failed at 6 um: .*) is not bracketed; of the others, gaps from 6 to 7 um pass bead and block big (bead passes already at the smallest gap studied, 6 um: the window may reach lower)" \
        gapStudy/gapStudy.summary || { echo "undecided: the window not reported as undecided"; exit 1; }
    ! grep -q "none found" gapStudy/gapStudy.summary || { echo "undecided: reported as none found"; exit 1; }
)
echo "gapStudyBead: critical gap between $b and $p um (diameter 6 um); resumed $r runs; repeated run identical ($again)"
