#!/bin/bash
# rbcStretching.sh <tutorial dir> <work dir>: the stretching tutorial (its
# Allrun fails unless rbcStretch -check and rbcCalibrate -check pass), then
# the outputs a user opens
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
./Allrun
for f in postProcessing/stretching/membrane.dat postProcessing/stretching/fluid.dat \
         postProcessing/calibration/report.dat constant/cellTypes/RBCcalibrated
do
    [ -s "$f" ] || { echo "missing $f"; exit 1; }
done
# the Table 3 report: diameters grow (axial) and shrink (transverse) with force
awk '!/^#/ { if (n++ && ($2 <= a || $3 >= t)) bad = 1; a = $2; t = $3 }
     END { exit bad }' postProcessing/stretching/membrane.dat \
    || { echo "diameters not monotonic in force"; exit 1; }
grep -q DataSet membranes.pvd || { echo "no membranes written"; exit 1; }
# for ParaView: the fluid run's flow (a time directory with U and p) and
# the membrane-only equilibria as a series over the force (pN): one file
# per force of membrane.dat, with the cell's points (none had been written)
t=$(foamListTimes -latestTime | tail -1)
[ -n "$t" ] && [ -s "$t/U" ] && [ -s "$t/p" ] || { echo "no flow written (time '$t')"; exit 1; }
for F in $(awk '!/^#/ { print $1 }' postProcessing/stretching/membrane.dat); do
    v=postProcessing/stretching/membranes/membranes_$F.vtp
    grep -q "timestep=\"$F\"" postProcessing/stretching/membranes.pvd \
        || { echo "the equilibria's series has no force $F"; exit 1; }
    grep -q 'NumberOfPoints="400"' "$v" || { echo "$v: not the 400-point cell"; exit 1; }
done
# the finer mesh's run takes its type by option: stretchingDict as shipped
# (an interrupted Allrun had left it naming a type Allclean removes)
[ "$(foamDictionary -entry cellType -value system/stretchingDict)" = RBC ] \
    || { echo "Allrun changed system/stretchingDict"; exit 1; }
grep -q "^Stretching RBCcalibrated1000: 1000 points" log.rbcStretch.fine \
    || { echo "the finer mesh's run did not stretch RBCcalibrated1000"; exit 1; }

# Mesh dependence (README): the later forms (stretchingTension,
# bendingEnergy) with the moduli of RBClaterForms give the same axial
# diameter at 193 pN on 400 and 2000 points (measured 16.41 and 16.35 um,
# 0.4%; asserted 2%), where RBC's default forms lose 16% from 400 to
# 1000 points (16.49 to 13.92 um; asserted: more than 8%). On 400 points
# the later forms are Table 3's moduli: within 1% of RBC (16.41 against
# 16.49). Each table in its type's folder, the dictionary's type's left
# as it was
d193() {   # axial diameter at 193 pN of a membrane.dat
    awk '!/^#/ && $1 + 0 == 193 { print $2; found = 1 } END { exit !found }' "$1"
}
for t in RBClaterForms RBClaterForms_2000 RBCskalakC10 RBCskalakC10_2000 RBC1000; do
    [ -s postProcessing/stretching/$t/membrane.dat ] || { echo "no table of $t"; exit 1; }
done
seed400=$(d193 postProcessing/stretching/membrane.dat)
grep -q "^Stretching RBC: 400 points" log.rbcStretch || { echo "not the Table 3 run"; exit 1; }
later400=$(d193 postProcessing/stretching/RBClaterForms/membrane.dat)
later2000=$(d193 postProcessing/stretching/RBClaterForms_2000/membrane.dat)
seed1000=$(d193 postProcessing/stretching/RBC1000/membrane.dat)
grep -q "^Stretching RBClaterForms_2000: 2000 points" log.rbcStretch.RBClaterForms_2000 \
    || { echo "RBClaterForms_2000 is not the 2000-point cell"; exit 1; }
echo "axial diameter at 193 pN: later forms $later400 (400 points), $later2000 (2000);" \
     "seed's forms $seed400 (400), $seed1000 (1000) um"
awk -v a="$later400" -v b="$later2000" -v s="$seed400" -v f="$seed1000" 'BEGIN {
    d = (b - a)/a; if (d < 0) d = -d
    e = (a - s)/s; if (e < 0) e = -e
    exit !(d <= 0.02 && e <= 0.01 && (s - f)/s > 0.08) }' \
    || { echo "the later forms do not carry across meshes"; exit 1; }
# The Skalak law (RBCskalakC10) on 400 and 2000 points: both diameters at
# 193 pN within 1% (measured 16.126 and 16.123 um axial, 5.091 and 5.094
# transverse: 0.02% and 0.06%), its surface within 2% (1.4-1.6%, C = 10)
t193() {   # transverse diameter and surface change (%) at 193 pN
    awk '!/^#/ && $1 + 0 == 193 { print $3, $5; found = 1 } END { exit !found }' "$1"
}
sk400=$(d193 postProcessing/stretching/RBCskalakC10/membrane.dat)
sk2000=$(d193 postProcessing/stretching/RBCskalakC10_2000/membrane.dat)
read tr400 dS400 < <(t193 postProcessing/stretching/RBCskalakC10/membrane.dat)
read tr2000 dS2000 < <(t193 postProcessing/stretching/RBCskalakC10_2000/membrane.dat)
echo "Skalak law at 193 pN: axial $sk400 / $sk2000 um, transverse $tr400 / $tr2000 um," \
     "surface $dS400 / $dS2000 % (400 / 2000 points)"
awk -v a="$sk400" -v b="$sk2000" -v s="$tr400" -v t="$tr2000" -v p="$dS400" -v q="$dS2000" '
    function rel(x, y) { d = (y - x)/x; return d < 0 ? -d : d }
    BEGIN { exit !(rel(a, b) <= 0.01 && rel(s, t) <= 0.01 && p < 2 && q < 2 && p > -2 && q > -2) }' \
    || { echo "the Skalak cell depends on its mesh"; exit 1; }

# The library's RBCfitted is this calibration: its ks and kb within 1% of
# the fresh fit (a change of the membrane code that moves the fit fails
# here until etc/cellTypes/RBCfitted is refreshed), and, read from the
# library (the case has no copy), it reproduces Mills et al. (Table 2) to
# the calibration's bound of 0.3 um rms, better than the paper's Table 3
# moduli of RBC do in this code (0.65 um, the library's comment)
lib=${RBC_PROJECT_DIR:?}/etc/cellTypes/RBCfitted
[ ! -e constant/cellTypes/RBCfitted ] || { echo "case holds RBCfitted"; exit 1; }
for k in ks kb; do
    fit=$(foamDictionary -entry forces/$([ $k = ks ] && echo stretching || echo bending)/$k \
          -value constant/cellTypes/RBCcalibrated)
    shipped=$(foamDictionary -entry forces/$([ $k = ks ] && echo stretching || echo bending)/$k \
          -value "$lib")
    awk -v a="$fit" -v b="$shipped" -v k=$k 'BEGIN {
        d = (b - a)/a; if (d < 0) d = -d
        printf "%s: fitted %s, etc/cellTypes/RBCfitted %s (%.2g%%)\n", k, a, b, 100*d
        exit !(d <= 0.01) }' || { echo "RBCfitted is not the calibration"; exit 1; }
done
rms() {   # rms of the six diameters of "membrane: F = ..." lines against Table 2
    awk 'BEGIN { ax[67] = 12.34; tr[67] = 5.05; ax[130] = 14.17; tr[130] = 4.53
                 ax[193] = 15.3; tr[193] = 4.29 }
         /^membrane: F = / { f = $4 + 0; a = $7 + 0; t = $10 + 0
             if (!(f in ax)) { print "unexpected force " f; exit 1 }
             s += (a - ax[f])^2 + (t - tr[f])^2; n += 2 }
         END { if (n != 6) { print "found " n " diameters"; exit 1 }
               printf "%.4f\n", sqrt(s/n) }' "$1"
}
rbc=$(rms log.rbcStretch) || { echo "$rbc"; exit 1; }
foamDictionary -entry cellType -set RBCfitted system/stretchingDict > /dev/null
rbcStretch -mode membrane > log.rbcStretch.fitted 2>&1 \
    || { tail log.rbcStretch.fitted; exit 1; }
fitted=$(rms log.rbcStretch.fitted) || { echo "$fitted"; exit 1; }
grep -q "^Stretching RBCfitted: 400 points" log.rbcStretch.fitted \
    || { echo "RBCfitted not read"; exit 1; }
echo "rms diameter error against Mills et al.: RBC (Table 3) $rbc um," \
     "RBCfitted (library) $fitted um"
awk -v r="$rbc" -v f="$fitted" 'BEGIN { exit !(f <= 0.3 && f < r) }' \
    || { echo "RBCfitted does not reproduce Table 2"; exit 1; }

echo "rbcStretching: Table 3 run, fluid = membrane-only within 1%, calibration within bounds"
