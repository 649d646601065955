#!/bin/bash
# runTutorial.sh <tutorial dir> <work dir>: run a tutorial's Allrun on a
# copy and check that its results open with foamToVTK
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allrun
last=$(foamListTimes -latestTime 2>/dev/null | tail -1)
[ -n "$last" ] && [ -f "$last/U" ] && [ -f "$last/p" ] \
    || { echo "no U and p in the latest time '$last'"; exit 1; }
foamToVTK -latestTime > log.foamToVTK 2>&1 \
    || { tail -20 log.foamToVTK; exit 1; }
# (v1912 writes the cells as VTK/<case>_<step>/internal.vtu, XML)
[ -n "$(find VTK -name 'internal.vtu' -size +0 2>/dev/null | head -1)" ] \
    || { echo "foamToVTK wrote no internal.vtu"; ls -R VTK | head; exit 1; }
echo "runTutorial: $src passed; latest time $last converted by foamToVTK"
