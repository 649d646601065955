#!/bin/bash
# postRow.sh <tutorials dir> <work dir>: the postRow tutorial (it takes its
# case files from ../micropost, so both are copied), then its output read
# by foamToVTK
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
tutorials_copy "$1" "$2" postRow micropost
./Allrun
[ "$(grep -c '^force_post[0-2]:' log.compareForces)" -eq 3 ] \
    || { echo "expected the force on each of the 3 posts"; exit 1; }
foamToVTK -latestTime > log.foamToVTK 2>&1 || { tail -20 log.foamToVTK; exit 1; }
echo "postRow: passed"
