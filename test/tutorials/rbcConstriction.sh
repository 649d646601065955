#!/bin/bash
# rbcConstriction.sh <tutorial dir> <work dir>: a red cell through a 4 um
# gap (thicker than the cell's 2.5 um, narrower than its 7.8 um diameter):
# it must pass, keep its volume within 2%, and no point may enter a wall;
# once it has left through the outlet the membrane files are empty
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
./Allrun
grep -q "^passed 1" postProcessing/transit.summary || { echo "the cell did not pass"; exit 1; }
awk '$1 == "dV" { exit !($2 < 0.02) }' postProcessing/transit.summary \
    || { echo "volume changed by more than 2%"; exit 1; }
if grep -q "inside walls" log.rbcLbmFoam; then echo "points entered a wall"; exit 1; fi
grep -q "left through the outlet" log.rbcLbmFoam || { echo "no outlet removal logged"; exit 1; }
# the passage monitor agrees with ./analyse: passed, the same transit time
# (both from the centroid at the statistics interval, 50 steps = 5 us)
outcome=postProcessing/passage/0/outcome
[ "$(foamDictionary -entry outcome -value $outcome)" = passed ] \
    || { echo "passage monitor: not passed"; cat $outcome; exit 1; }
tm=$(foamDictionary -entry transitTime -value $outcome)
ta=$(awk '$1 == "transit" { print $2 }' postProcessing/transit.summary)
awk -v a="$tm" -v b="$ta" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-5) }' \
    || { echo "passage monitor transit $tm s, analyse $ta s"; exit 1; }
echo "passage monitor: passed, transit $tm s (analyse $ta s)"
# every write time after the cell left has its membrane file, without
# points (the series had ended at the last time with a cell, which
# ParaView kept showing, parked at the outlet)
last=$(foamListTimes -latestTime | tail -1)
grep -q "timestep=\"$last\".*membranes_$last.vtp" membranes.pvd \
    || { echo "membranes.pvd lists no file for the last time $last"; tail -3 membranes.pvd; exit 1; }
grep -q 'NumberOfPoints="0"' "membranes/membranes_$last.vtp" \
    || { echo "membranes_$last.vtp: points of a cell that had left"; exit 1; }
echo "rbcConstriction: passed the gap, volume held, no wall crossing"
