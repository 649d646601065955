#!/bin/bash
# ctcFilter.sh <tutorials dir> <work dir>: the gap study of the ctcFilter
# tutorial (RBC and CTC of the library on the constriction template, gaps
# 2-14 um). Asserted: the red cell passes gaps well below its 7.8 um
# diameter (here a slit: it passes the smallest, 2 um); the 15 um CTC is
# blocked at gaps up to at least 8 um (8 um pore filters retain CTCs) and
# passes the largest; a design window is reported and contains 8 um.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
tut=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
cp -r "$tut/ctcFilter" "$tut/rbcConstriction" "$work/"
cd "$work/ctcFilter"
./Allclean > /dev/null
./Allrun > log.Allrun 2>&1 || { cat log.Allrun log.rbcGapStudy 2>/dev/null; exit 1; }
cat log.rbcGapStudy
s=template/gapStudy/gapStudy.summary
grep -q "critical gap RBC: not bracketed (passes already at the smallest gap 2 um)" $s \
    || grep -Eq "critical gap RBC: between [0-9.]+ um \(blocked\) and [2-4](\.[0-9]+)? um" $s \
    || { echo "RBC critical gap not at or below 4 um"; cat $s; exit 1; }
b=$(sed -n 's/.*critical gap CTC: between \([0-9.]*\) um (blocked).*/\1/p' $s)
[ -n "$b" ] || { echo "CTC critical gap not bracketed"; cat $s; exit 1; }
awk -v b="$b" 'BEGIN { exit !(b >= 8) }' || { echo "CTC passes below 8 um (blocked up to $b)"; exit 1; }
w=$(sed -n 's/design window: gaps from \([0-9.]*\) to \([0-9.]*\) um.*/\1 \2/p' $s)
[ -n "$w" ] || { echo "no design window"; cat $s; exit 1; }
awk -v w="$w" 'BEGIN { split(w, a, " "); exit !(a[1] <= 8 && a[2] >= 8) }' \
    || { echo "window $w does not contain 8 um"; exit 1; }
[ -s template/gapStudy/gapStudy.dat ] || { echo "no table"; exit 1; }
echo "ctcFilter: window $w um (RBC passes, CTC blocked up to $b um)"
