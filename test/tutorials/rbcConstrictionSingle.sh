#!/bin/bash
# rbcConstrictionSingle.sh <tutorial dir> <work dir>: the rbcConstriction
# tutorial (a red cell through a 4 um gap) with 'storage single;
# arithmetic single;' in constant/lbmProperties, against the same run in
# double: the same outcome (passed), the same transit time (at the
# monitor's 5 us interval), and the cell's largest elongation and volume
# change within 1e-4 relative of double's. Measured: elongation 1.3941605
# against 1.3941529 (5e-6 relative), volume change 6.33301e-4 against
# 6.33282e-4 (3e-5 relative), transit 540 us in both; 1e-4 is 18 times the
# elongation's difference and 3 times the volume change's.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
for v in double single
do
    cp -r "$src" "$work/$v"
    (
        cd "$work/$v"
        ./Allclean > /dev/null
        if [ $v = single ]
        then
            foamDictionary -entry storage -add single constant/lbmProperties > /dev/null
            foamDictionary -entry arithmetic -add single constant/lbmProperties > /dev/null
        fi
        ./Allrun > log.Allrun 2>&1 || { tail -20 log.Allrun; exit 1; }
    )
done
grep -q "single storage, single arithmetic" "$work/single/log.rbcLbmFoam" \
    || { echo "the single run's log does not say single storage and arithmetic"; exit 1; }
value() { awk -v k="$2" '$1 == k { print $2 }' "$work/$1/postProcessing/transit.summary"; }
for v in double single
do
    [ "$(value $v passed)" = 1 ] || { echo "$v: the cell did not pass"; exit 1; }
done
[ "$(value double transit)" = "$(value single transit)" ] \
    || { echo "transit: $(value double transit) s (double), $(value single transit) s (single)"; exit 1; }
for k in elongation dV
do
    a=$(value double $k); b=$(value single $k)
    echo "$k: double $a, single $b"
    awk -v a="$a" -v b="$b" 'BEGIN { d = (a - b)/a; if (d < 0) d = -d; exit !(d <= 1e-4) }' \
        || { echo "$k differs by more than 1e-4 relative"; exit 1; }
done
echo "rbcConstrictionSingle: the same passage in single storage and arithmetic"
