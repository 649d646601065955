#!/bin/bash
# ctcFilter.sh <tutorials dir> <work dir>: the ctcFilter tutorial. First
# the row of posts with three 8 um gaps, three red cells and one 15 um
# tumour cell with its nucleus in the flow: every red cell passes, the
# tumour cell is blocked and its nucleus stays inside it (the run ends
# once all four are decided). Then the gap study
# (RBC and CTC of the library on the constriction template, gaps
# 2-14 um). Asserted: the red cell passes gaps well below its 7.8 um
# diameter (here a slit: it passes the smallest, 2 um); the 15 um CTC is
# blocked at gaps up to at least 8 um (8 um pore filters retain CTCs) and
# passes the largest; with its nucleus inside it is blocked at least up to
# the CTC's own largest blocking gap, the nucleus staying inside; a design
# window is reported and contains 8 um.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
tutorials_copy "$1" "$2" ctcFilter rbcConstriction
./Allrun > log.Allrun 2>&1 || { cat log.Allrun log.rbcGapStudy 2>/dev/null; exit 1; }
cat log.rbcGapStudy
o=posts-case/postProcessing/passage/0/outcomes.dat
[ -s $o ] || { echo "no outcome table of the posts"; exit 1; }
cat $o
[ "$(awk '$2 == "RBC" && $3 == "passed"' $o | wc -l)" -eq 3 ] \
    || { echo "not all three red cells passed the 8 um gaps"; exit 1; }
awk '$1 == "ctc0" && $2 == "CTC" && $3 == "blocked" { ok = 1 } END { exit !ok }' $o \
    || { echo "the tumour cell was not blocked at the posts"; exit 1; }
# the nucleus stays inside the tumour cell: no point of one inside the other
c=posts-case/postProcessing/cells/0/contact.dat
[ -s $c ] || { echo "no contact statistics of the posts"; exit 1; }
awk '!/^#/ && $3 != 0 { bad = 1 } END { exit bad }' $c \
    || { echo "points of a cell inside another (the nucleus left its cell?)"; exit 1; }
grep -q "passage decided" posts-case/log.rbcLbmFoam \
    || { echo "the posts run did not end on the decided passages"; exit 1; }
s=template/gapStudy/gapStudy.summary
grep -q "critical gap RBC: not bracketed (passes already at the smallest gap 2 um)" $s \
    || grep -Eq "critical gap RBC: between [0-9.]+ um \(blocked\) and [2-4](\.[0-9]+)? um" $s \
    || { echo "RBC critical gap not at or below 4 um"; cat $s; exit 1; }
b=$(sed -n 's/.*critical gap CTC: between \([0-9.]*\) um (blocked).*/\1/p' $s)
[ -n "$b" ] || { echo "CTC critical gap not bracketed"; cat $s; exit 1; }
awk -v b="$b" 'BEGIN { exit !(b >= 8) }' || { echo "CTC passes below 8 um (blocked up to $b)"; exit 1; }
# the CTC with its nucleus: a stiff inclusion cannot let it through a gap
# the CTC alone is blocked by (its largest blocking gap at least the
# CTC's), and the nucleus stays inside in every run of it
bn=$(sed -n 's/.*critical gap CTC+nucleus: between \([0-9.]*\) um (blocked).*/\1/p' $s)
[ -n "$bn" ] || { echo "CTC+nucleus critical gap not bracketed"; cat $s; exit 1; }
awk -v b="$b" -v bn="$bn" 'BEGIN { exit !(bn >= b) }' \
    || { echo "CTC+nucleus passes a gap the CTC alone is blocked by ($bn < $b um)"; exit 1; }
for d in template/gapStudy/runs/CTC+nucleus_*; do
    grep -q "c1 { type nucleus; .* inside c0; }" $d/constant/cellProperties \
        || { echo "$d: no nucleus inside the CTC"; exit 1; }
    ! grep -q "outside its cell" $d/log.rbcLbmFoam || { echo "$d: the nucleus left the CTC"; exit 1; }
done
w=$(sed -n 's/design window: gaps from \([0-9.]*\) to \([0-9.]*\) um.*/\1 \2/p' $s)
[ -n "$w" ] || { echo "no design window"; cat $s; exit 1; }
awk -v w="$w" 'BEGIN { split(w, a, " "); exit !(a[1] <= 8 && a[2] >= 8) }' \
    || { echo "window $w does not contain 8 um"; exit 1; }
[ -s template/gapStudy/gapStudy.dat ] || { echo "no table"; exit 1; }
# the runs that bound the window: RBC at its lower and upper edges, CTC blocked at its
# upper edge and passing just above it; not CTC at the lower edge (it had
# been listed for its gap alone)
set -- $w
p=$(sed -n 's/.*critical gap CTC: between [0-9.]* um (blocked) and \([0-9.]*\) um.*/\1/p' $s)
bounds=$(sed -n 's/^runs that bound the window (in gapStudy\/; each with its .foam and membranes.pvd): //p' $s)
for r in "RBC_$1" "RBC_$2" "CTC_$2" "CTC_$p"; do
    echo " $bounds " | grep -q "/$r " || { echo "bounding run $r not listed: $bounds"; exit 1; }
done
# the RBC run at the window's upper edge too, and passed there (the window
# had taken it for granted from the lower edge)
grep -q "^RBC $2 passed " template/gapStudy/gapStudy.dat \
    || { echo "RBC not run, or not passed, at the window's upper edge $2 um"; exit 1; }
echo " $bounds " | grep -q "/CTC_$1 " && { echo "CTC_$1 listed as bounding the window"; exit 1; }
# the posts case without the nucleus's walls entry: the log notes that
# the nucleus would feel no walls out of its cell (it had passed silently,
# where the study asks for the entry)
cp -r posts-case posts-noNucleusWalls
foamDictionary -entry contact/walls/nucleus -remove posts-noNucleusWalls/constant/cellProperties > /dev/null
(cd posts-noNucleusWalls && rbcLbmFoam -dry-run > log.dry 2>&1) || { tail posts-noNucleusWalls/log.dry; exit 1; }
grep -q "Contact: walls: no entry for nucleus, which is inside other cells" posts-noNucleusWalls/log.dry \
    || { echo "no note of the nucleus without wall contact"; exit 1; }
echo "ctcFilter: window $w um (RBC passes, CTC blocked up to $b um)"
