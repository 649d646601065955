#!/bin/bash
# postStudy.sh <tutorials dir> <work dir>: ctcFilter's post-spacing study
# (./Allrun -postStudy: two 6 um posts across an 18 um deep channel, RBC,
# WBC and CTC of the library, pass (RBC WBC), spacings 2-14 um). Asserted,
# as for the constriction (ctcFilter.sh): the red cell passes spacings
# well below its 7.8 um diameter (edge-on it passes the smallest, 2 um);
# the 10 um WBC, softer than the CTC, is blocked at 3 um or more (below a
# third of its diameter) and passes at 7 um or less; the 15 um CTC,
# stiff, is blocked at spacings up to at least 8 um (8 um pore filters
# retain CTCs) and passes the largest, 14 um; the design window is
# reported, runs from the WBC's critical spacing to the CTC's and
# contains 8 um; the study ends with status 0. Measured: the WBC blocked
# at 4, passed at 5 um; the CTC blocked at 11, passed at 12 um (window
# 5-11 um).
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
tutorials_copy "$1" "$2" ctcFilter rbcConstriction
./Allrun -postStudy > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
cat log.rbcGapStudy-posts
s=template-posts/gapStudy/gapStudy.summary
grep -q "critical gap RBC: not bracketed (passes already at the smallest gap 2 um)" $s \
    || { echo "the red cell does not pass the 2 um spacing"; cat $s; exit 1; }
b=$(sed -n 's/.*critical gap CTC: between \([0-9.]*\) um (blocked) and \([0-9.]*\) um (passed).*/\1/p' $s)
[ -n "$b" ] || { echo "CTC critical spacing not bracketed"; cat $s; exit 1; }
awk -v b="$b" 'BEGIN { exit !(b >= 8 && b < 14) }' || { echo "CTC blocked up to $b um, expected 8 to 13"; exit 1; }
wb=$(sed -n 's/.*critical gap WBC: between \([0-9.]*\) um (blocked) and \([0-9.]*\) um (passed).*/\1 \2/p' $s)
[ -n "$wb" ] || { echo "WBC critical spacing not bracketed"; cat $s; exit 1; }
read -r wb wp <<< "$wb"
awk -v b="$wb" -v p="$wp" 'BEGIN { exit !(b >= 3 && p <= 7) }' || { echo "WBC blocked at $wb, passed at $wp um, expected blocked at 3 or more, passed at 7 or less"; exit 1; }
grep -q "design window: gaps from $wp to $b um pass RBC WBC and block CTC" $s \
    || { echo "no design window $wp-$b um"; cat $s; exit 1; }
[ -f template-posts/gapStudy/gapStudy.png ] || { echo "no plot"; exit 1; }
# a cell type of the tutorial's cellTypes/ goes into the template (an edit
# in the template's own constant/cellTypes had gone with ./Allclean): the
# library's CTC copied unchanged, every run resumed, the summary naming it
mkdir -p cellTypes && cp "$RBC_PROJECT_DIR/etc/cellTypes/CTC" cellTypes/
./Allrun -postStudy > log.Allrun2 2>&1 || { cat log.Allrun2; exit 1; }
n=$(grep -c "^rbcGapStudy: run " log.Allrun2 || true)
r=$(grep -c "(resumed)" log.Allrun2 || true)
[ "$n" = "$r" ] && [ "$r" -gt 0 ] || { cat log.Allrun2; echo "resumed $r of $n runs"; exit 1; }
grep -q "^cell types: RBC (library .*), WBC (library .*), CTC (template constant/cellTypes/CTC)$" $s \
    || { grep "cell types" $s; echo "the tutorial's CTC not taken"; exit 1; }
echo "postStudy: the posts' spacing window $wp to $b um, passing RBC and WBC"
