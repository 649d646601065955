#!/bin/bash
# rbcPore.sh <tutorials dir> <work dir>: the red cell (RBC, Table 3 moduli) through a
# square pore (ctcFilter's ./Allrun -pore: a 10 um long pore in a 10 x 10 um
# channel, 0.5 um lattice), at 2 and 4 um only (the study's resolution set
# to 2 um: no bisection between them) and at 300 Pa, half the tutorial's
# drive. At 600 Pa the 2 um cell creeps into the pore for more than 1 ms
# with its edges stretched up to 26 times their rest length, and whether a
# point then tears off and leaves the lattice (inconclusive) changed with
# the rounding of one optimisation; at 300 Pa it stops at the entrance
# within 0.53 ms, its edges within 1.33 times rest, in every build tried.
# Asserted:
#  - blocked at 2 um and passed at 4 um: the critical gap lies in (2, 4] um,
#    well below the cell's 7.8 um diameter (it folds and squeezes) and
#    where experiments put it (red cells pass channels of about 2.7 x 3 um);
#  - the blocked cell stalled (the reason names the speed limit) with its
#    front inside the pore (beyond 12.5 um, the pore begins at 12 um;
#    measured 12.98 um), not merely in front of it;
#  - the passage is not bought with membrane area: the surface stays
#    within 3% of rest in 99% of the samples and ends within 2% (a red
#    cell's membrane ruptures at 3-4% area strain; the area terms hold it,
#    and the 2 um pore would need more area than the cell has); measured
#    at 4 um 0.8-0.9% (99%), 1.8% at most, and 0.01% at 2 um;
#  - the walls hold the squeezed membrane: at no time more than 8 of its
#    400 points (2%) inside a wall, and any inside in under 2% of the steps
#    (the wall force, 4 pN, is capped at a tenth of the cutoff, floor 0.1;
#    a point pressed into a pore corner by the jet can cross for a while;
#    measured at 4 um at most 1-2, in 327-629 of 87 400 steps, none at
#    2 um);
#  - the outcome table and plot are written.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
tutorials_copy "$1" "$2" ctcFilter rbcConstriction
foamDictionary -entry resolution -set 2 system/gapStudyDict.pore > /dev/null
foamDictionary -entry drive/value -set 300 system/gapStudyDict.pore > /dev/null
./Allrun -pore > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
cat log.rbcGapStudy-pore
s=template-pore/gapStudy/gapStudy.summary
grep -q "critical gap RBC: between 2 um (blocked) and 4 um (passed)" $s \
    || { echo "expected the red cell blocked at 2 um and passed at 4 um"; cat $s; exit 1; }
runs=template-pore/gapStudy/runs
o2=$runs/RBC_2/postProcessing/passage/0/outcome
grep -q "slower than" $o2 || { echo "the 2 um run was not blocked by a stall"; cat $o2; exit 1; }
front=$(awk '!/^#/ { f = $3 } END { print f }' $runs/RBC_2/postProcessing/passage/0/passage.dat)
awk -v f="$front" 'BEGIN { exit !(f > 12.5e-6) }' \
    || { echo "the blocked cell's front ($front m) is not inside the pore (12-22 um)"; exit 1; }
for g in 2 4
do
    st=$runs/RBC_$g/postProcessing/cells/0/cellStatistics.dat
    ds=$(awk '!/^#/ { if (S0 == "") S0 = $11; printf "%.6f\n", $11/S0 - 1 }' $st)
    last=$(echo "$ds" | tail -1)
    # the percentiles of |S/S0 - 1|: growth and shrinkage alike
    read -r p99 top < <(echo "$ds" | awk '{ print ($1 < 0 ? -$1 : $1) }' | sort -g \
        | awk '{ a[NR] = $1 } END { printf "%.4f %.4f\n", a[int(0.99*NR)], a[NR] }')
    echo "pore $g um: |surface change| 99th percentile $p99, at the end $last, largest $top"
    awk -v p="$p99" -v l="$last" 'BEGIN { exit !(p < 0.03 && l < 0.02 && l > -0.02) }' \
        || { echo "the membrane's surface was not held at $g um"; exit 1; }
done
for g in 2 4
do
    # the solver's totals: "Points inside walls in N of M steps, at most K
    # at once" (no line: none inside at any time)
    read -r n m k < <(awk '/^Points inside walls in/ { print $5, $7, $11 }' $runs/RBC_$g/log.rbcLbmFoam) || true
    [ -n "${n:-}" ] || { echo "pore $g um: no point inside a wall at any time"; continue; }
    echo "pore $g um: points inside walls in $n of $m steps, at most $k at once"
    awk -v n="$n" -v m="$m" -v k="$k" 'BEGIN { exit !(k <= 8 && n < 0.02*m) }' \
        || { echo "the membrane crossed the walls at $g um"; exit 1; }
    # the study's table and summary say it (they had not)
    grep -q "^RBC $g .* $n [0-9.e+-]* \"" template-pore/gapStudy/gapStudy.dat \
        || { echo "gapStudy.dat lacks the $n steps with points in walls at $g um"; exit 1; }
    grep -q "warning: RBC at $g um [a-z]* with points inside walls in $n steps, at most $k at once" \
        template-pore/gapStudy/gapStudy.summary \
        || { echo "the summary does not warn of the points in walls at $g um"; exit 1; }
done
[ -s template-pore/gapStudy/gapStudy.dat ] || { echo "no table"; exit 1; }
# each decided run's largest membrane stretch in the table, and a note in
# the summary for each above 3 times its rest area (the 4 um pass: 22)
while read -r t g o st
do
    echo "$t at $g um $o: largest membrane stretch $st"
    awk -v x="$st" 'BEGIN { exit !(x >= 1) }' || { echo "no stretch in the table for $t at $g um"; exit 1; }
    if awk -v x="$st" 'BEGIN { exit !(x > 3) }'
    then
        grep -q "^note: $t at $g um $o with a membrane triangle at [0-9.]* times its rest area: the membrane tore locally" \
            template-pore/gapStudy/gapStudy.summary || { echo "no note of the tear at $g um"; exit 1; }
    fi
done < <(awk '!/^#/ && ($3 == "passed" || $3 == "blocked") { print $1, $2, $3, $10 }' template-pore/gapStudy/gapStudy.dat)
echo "rbcPore: critical gap in (2, 4] um, front of the blocked cell at $front m"
