#!/bin/bash
# meshScriptsBadInput.sh <tutorials dir> <work dir>: the tutorials' mesh
# and analysis scripts stop with status 1 and a message naming the
# argument, where an audit found them writing nonsense or a Python
# traceback: rbcConstriction/makeMesh with a gap of nan (a traceback) or
# 1e-3 um (a blockMeshDict of 7e12 cells), -posts 0 (a slit, the message
# saying posts must be positive) and a fifth length (ignored); a height
# given without a depth had been ignored and is now taken; micropost's
# makeMesh with -cells 0 (a division by zero) or -radius nan (nan
# vertices); rbcConstriction/analyse with the gap reversed (a negative
# transit time), one bound only (ignored), a word (a traceback) or a gap
# beyond the mesh ("did NOT pass")
source "$(dirname "$0")/caseCopy.sh" || exit 1
tut=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
fails() {   # name, message, command...
    local name=$1 msg=$2; shift 2
    "$@" > "log.$name" 2>&1
    local st=$?
    cat "log.$name"
    [ $st -eq 1 ] || { echo "$name: exit status $st, expected 1"; exit 1; }
    grep -Fq -e "$msg" "log.$name" || { echo "$name: message '$msg' not found"; exit 1; }
    ! grep -q Traceback "log.$name" || { echo "$name: a traceback"; exit 1; }
}
( cp -r "$tut/rbcConstriction" "$work/constriction" && cd "$work/constriction" || exit 1
  fails gapNaN "the lengths must be positive and finite" ./makeMesh nan
  fails gapInf "the lengths must be positive and finite" ./makeMesh inf
  fails gapTiny "cells of 0.001 um (gap 0.001 um in 1 cells): more than 2e+07" ./makeMesh 1e-3
  fails postsZero "-posts 0: the number of posts must be at least 1" ./makeMesh -posts 0 8
  fails fiveLengths "at most 4 lengths (gap length height depth), got 5" ./makeMesh 4 10 20 20 30
  ./makeMesh 4 10 20 > log.height || { cat log.height; exit 1; }
  grep -q "channel 60 x 20 x 10 um" log.height \
      || { cat log.height; echo "a height without a depth was not taken"; exit 1; }
  fails analyseReversed "the gap [30.0, 20.0] um must have 0 <= start < end" ./analyse 30 20
  fails analyseOne "give the gap's start and end along x (um), or nothing for 20 30" ./analyse 25
  fails analyseWord "the gap's start and end must be numbers (um), got ['abc', '30']" ./analyse abc 30
  blockMesh > log.blockMesh 2>&1 || { cat log.blockMesh; exit 1; }
  fails analyseBeyond "the gap [50.0, 70.0] um is not within the mesh's x range [0, 60] um" ./analyse 50 70
) || exit 1
( cp -r "$tut/micropost" "$work/micropost" && cd "$work/micropost" || exit 1
  fails cellsZero "cells and zcells >= 1" ./makeMesh -cells 0
  fails zcellsNegative "cells and zcells >= 1" ./makeMesh -zcells -4
  fails radiusNaN "0 < radius < pitch/2, inlet, outlet, height > 0 and finite" ./makeMesh -radius nan
) || exit 1
echo "meshScriptsBadInput: passed"
