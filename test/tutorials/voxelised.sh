#!/bin/bash
# voxelised.sh <channel case> <work dir>: the channel on a graded mesh
# (30 x 10 x 10 cells, grading 2 along the flow) voxelised on
# latticeSpacing 1 um gives the same lattice as the uniform 48 x 16 x 16
# mesh: the same fluid nodes and boundary links, and its cells (sampled at
# their nearest node) the same peak velocity within 1% (the uniform run's
# cells are nodes; the graded cells sample nodes off the centre line).
[ -n "${RBC_PROJECT_DIR:-}" ] || source "$(dirname "$0")/../../etc/bashrc" || exit 1
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
for v in uniform graded
do
    cp -r "$src" "$work/$v"
    ( cd "$work/$v" || exit 1
      rm -rf [0-9]*.[0-9]* pimpleFoam log.*
      foamDictionary -entry endTime -set 4e-4 system/controlDict > /dev/null
      if [ $v = graded ]
      then
          sed -i 's/(48 16 16) simpleGrading (1 1 1)/(30 10 10) simpleGrading (2 1 1)/' system/blockMeshDict
          foamDictionary -entry latticeSpacing -set "[0 1 0 0 0 0 0] 1e-6" constant/lbmProperties > /dev/null
      fi
      blockMesh > log.blockMesh 2>&1 && rbcLbmFoam > log.rbcLbmFoam 2>&1
    ) || { tail -20 "$work/$v/log.rbcLbmFoam"; exit 1; }
done
lat() { grep -E "^Lattice:|boundary links" "$work/$1/log.rbcLbmFoam" | tr -s ' '; }
if [ "$(lat uniform)" != "$(lat graded)" ]
then
    echo "lattices differ:"; lat uniform; lat graded; exit 1
fi
umax() { awk '/^internalField/ { on = 1; next }
                 on && /^\)/ { exit }
                 on && /^\(/ { gsub(/[()]/, ""); if ($1 > m) m = $1 }
                 END { printf "%.8g", m }' "$work/$1/0.0004/U"; }
a=$(umax uniform); b=$(umax graded)
echo "lattice: $(lat graded | tr '\n' ' ')"
echo "peak Ux uniform $a, graded (voxelised) $b"
awk -v a="$a" -v b="$b" 'BEGIN { d = (a - b)/a; if (d < 0) d = -d; exit !(a > 0 && d < 0.01) }' \
    || { echo "peak velocities differ by more than 1%"; exit 1; }
echo "voxelised: passed"
