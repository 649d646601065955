#!/bin/bash
# rbcPoreSkalak.sh <tutorials dir> <work dir>: the library's RBCskalak (the
# Skalak law, C = 400: a membrane that keeps its area) through the square
# pore of ctcFilter's ./Allrun -pore (a 10 um long pore in a 10 x 10 um
# channel, 0.5 um lattice, 600 Pa), at 2.5 and 3 um only (resolution 0.5:
# no bisection). There RBC (Table 3, neo-Hookean springs and area terms)
# passes 2.5 um in 5.0 ms and 3 um in 2.0 ms, its surface growing by up to
# 7.5%, above the 3-4% at which a red cell's membrane ruptures (README).
# A cell of 135 um2 and 92 um3 that keeps both fits no cylinder narrower
# than about 2.8 um, a square of 2.48 um of the same cross-section, and red
# cells pass channels of about 2.7 x 3 um. Asserted:
#  - blocked at 2.5 um, passed at 3 um (measured: passed in 1.93 ms);
#  - its surface within 3% of rest at all times in both runs (measured at
#    most 1.3% and 1.8%) and its volume within 2% (0.9% and 1.4%);
#  - the walls hold it: at no time more than 8 of its 400 points inside a
#    wall, and any inside in under 2% of the steps (measured: none).
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
tutorials_copy "$1" "$2" ctcFilter rbcConstriction
d=system/gapStudyDict.pore
foamDictionary -entry types -set "(RBCskalak)" $d > /dev/null
foamDictionary -entry gaps -set "(2.5 3)" $d > /dev/null
foamDictionary -entry resolution -set 0.5 $d > /dev/null
foamDictionary -entry rotation -set "{ RBCskalak (90 0 0); }" $d > /dev/null
foamDictionary -entry contact/walls -set \
    "{ RBCskalak { strength 4e-12; cutoff 0.5e-6; exponent 2; floor 0.1; } }" $d > /dev/null
./Allrun -pore > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
cat log.rbcGapStudy-pore
s=template-pore/gapStudy/gapStudy.summary
grep -q "critical gap RBCskalak: between 2.5 um (blocked) and 3 um (passed)" $s \
    || { echo "expected RBCskalak blocked at 2.5 um and passed at 3 um"; cat $s; exit 1; }
runs=template-pore/gapStudy/runs
for g in 2.5 3
do
    st=$runs/RBCskalak_$g/postProcessing/cells/0/cellStatistics.dat
    read -r dS dV < <(awk '!/^#/ { if (S0 == "") { S0 = $11; V0 = $10 }
        s = $11/S0 - 1; if (s < 0) s = -s; if (s > a) a = s
        v = $10/V0 - 1; if (v < 0) v = -v; if (v > b) b = v }
        END { printf "%.5f %.5f\n", a, b }' $st)
    echo "pore $g um: largest |surface change| $dS, |volume change| $dV"
    awk -v s="$dS" -v v="$dV" 'BEGIN { exit !(s < 0.03 && v < 0.02) }' \
        || { echo "the membrane's surface or volume was not held at $g um"; exit 1; }
    read -r n m k < <(awk '/^Points inside walls in/ { print $5, $7, $11 }' \
        $runs/RBCskalak_$g/log.rbcLbmFoam) || true
    [ -n "${n:-}" ] || { echo "pore $g um: no point inside a wall at any time"; continue; }
    echo "pore $g um: points inside walls in $n of $m steps, at most $k at once"
    awk -v n="$n" -v m="$m" -v k="$k" 'BEGIN { exit !(k <= 8 && n < 0.02*m) }' \
        || { echo "the membrane crossed the walls at $g um"; exit 1; }
done
echo "rbcPoreSkalak: blocked at 2.5 um, passed at 3 um, the membrane's area held"
