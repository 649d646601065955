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
# The row is mirror-symmetric about the channel's mid-plane y = 15 um and
# about z = 5 um: the outer posts' forces are mirror images (F_x equal,
# F_y opposite) and no post feels a force along z, to 1e-9 of F_x (the
# lattice is symmetric too; measured: round-off, 1e-25 N against 1e-8).
# A ghost node as near two patches' faces (below a post's foot) had taken
# the octree's pick, which differed between mirror-image nodes: F_z of
# the outer posts 6.3e-12 and -1.1e-12 N
f() { grep -v '^#' postProcessing/forces/0/force_$1.dat | tail -1 | cut -d' ' -f1-4; }
echo "$(f post0) $(f post1) $(f post2)" | awk '{
    s = $2 > 0 ? $2 : -$2; tol = 1e-9*s
    d = function_abs($2 - $10) + function_abs($3 + $11)
    z = function_abs($4) + function_abs($8) + function_abs($12)
    printf "post0 (%g %g %g), post1 (%g %g %g), post2 (%g %g %g) N\n", $2, $3, $4, $6, $7, $8, $10, $11, $12
    exit !(d <= tol && z <= tol && function_abs($7) <= tol) }
    function function_abs(v) { return v < 0 ? -v : v }' \
    || { echo "the posts' forces are not mirror-symmetric"; exit 1; }
foamToVTK -latestTime > log.foamToVTK 2>&1 || { tail -20 log.foamToVTK; exit 1; }
echo "postRow: passed"
