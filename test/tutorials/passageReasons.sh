#!/bin/bash
# passageReasons.sh <rbcConstriction dir> <work dir>: the reason an
# undecided passage gives names the cell's real state.
# 1. A run that makes no step (endTime half a deltaT): a warning, and the
#    outcome has the cell where it was placed, x = 9 um (it had said "the
#    centroid at 0 m": the cell was never sampled).
# 2. The outlet before the gap (14 um) and no sample before it
#    (statisticsInterval beyond the run): the cell is removed with its
#    centroid at the plane, within the step's motion (it had been reported
#    as "the run ended (time limit)" at the stale centroid).
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2"
./Allclean > /dev/null
./makeMesh 4 > log.makeMesh || exit 1
short_case 1e-7
rbcLbmFoam > log.noStep 2>&1 || { tail -20 log.noStep; exit 1; }
grep -q "no step is made" log.noStep || { echo "no warning for a run without a step"; exit 1; }
reason() { foamDictionary -entry reason -value postProcessing/passage/0/outcome | tr -d '"'; }
r=$(reason); echo "no step: $r"
case "$r" in
    *"centroid at 9e-06 m"*) ;;
    *) echo "the reason does not give the placed centroid"; exit 1 ;;
esac

rm -rf postProcessing [0-9]*.[0-9]* [1-9]*
foamDictionary -entry endTime -set 0.0008 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.0008 system/controlDict > /dev/null
foamDictionary -entry statisticsInterval -set 100000 constant/cellProperties > /dev/null
foamDictionary -entry outlet/position -set 14e-6 constant/cellProperties > /dev/null
rbcLbmFoam > log.outlet 2>&1 || { tail -20 log.outlet; exit 1; }
grep -q "left through the outlet" log.outlet || { tail log.outlet; echo "the cell did not reach the outlet"; exit 1; }
r=$(reason); echo "outlet: $r"
python3 - "$r" <<'PY' || exit 1
import re, sys
m = re.search(r"removed by the outlet before an outcome, its centroid at ([-0-9.e+]+) m", sys.argv[1])
assert m, "the reason does not name the removal"
x = float(m.group(1))
# the centroid moves about 0.002 um a step there: within 0.1 um
assert 14e-6 <= x < 14.1e-6, "centroid %g m is not at the plane" % x
print("removed at %.4g m (plane 1.4e-05)" % x)
PY
echo "passageReasons: the undecided outcomes name the cell's state"
