#!/bin/bash
# voxelised.sh <channel case> <work dir>: the channel on a graded mesh
# (30 x 10 x 10 cells, grading 2 along the flow) voxelised on
# latticeSpacing 1 um gives the same lattice as the uniform 48 x 16 x 16
# mesh: the same fluid nodes and boundary links, and its cells
# (interpolated at their centres) the same bulk velocity within 1%. The
# same channel meshed twice as fine as the lattice: the outlet's flux from
# the written U within 2% of the inlet's (measured 1.3%: trilinear
# interpolation of the lattice's profile; 51% short when the ghosts of the
# inlet and outlet were taken as walls at rest). The channel rotated by 30
# degrees passes the narrow-gap check; a periodic direction that is not a
# whole number of spacings is warned about.
source "$(dirname "$0")/caseCopy.sh" || exit 1
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
for v in uniform graded fine
do
    ( variant_copy "$src" "$work" $v 4e-4
      if [ $v = graded ]
      then
          sed -i 's/(48 16 16) simpleGrading (1 1 1)/(30 10 10) simpleGrading (2 1 1)/' system/blockMeshDict
          foamDictionary -entry latticeSpacing -set "[0 1 0 0 0 0 0] 1e-6" constant/lbmProperties > /dev/null
      elif [ $v = fine ]
      then
          sed -i 's/(48 16 16) simpleGrading (1 1 1)/(96 32 32) simpleGrading (1 1 1)/' system/blockMeshDict
          foamDictionary -entry latticeSpacing -set "[0 1 0 0 0 0 0] 1e-6" constant/lbmProperties > /dev/null
      fi
      run_case
    ) || exit 1
done
lat() { grep -E "^Lattice:|boundary links" "$work/$1/log.rbcLbmFoam" | tr -s ' '; }
for v in graded fine
do
    if [ "$(lat uniform)" != "$(lat $v)" ]
    then
        echo "lattices differ:"; lat uniform; lat $v; exit 1
    fi
done
# The same lattice flow seen through two meshes: the bulk velocity (the
# volume-weighted mean of Ux over the cells; the graded cells are
# interpolated at their centres, the uniform ones are the nodes)
bulk() {
    ( cd "$work/$1" && postProcess -func writeCellVolumes -time 0.0004 > log.V 2>&1 ) || exit 1
    python3 - "$work/$1/0.0004" <<'PY'
import re, sys
def field(path, vec):
    s = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", s)
    n, body = int(m.group(1)), s[m.end():]
    if vec:
        return [float(v.split()[0]) for v in re.findall(r"\(([^()]*)\)", body)[:n]]
    return [float(v) for v in body.split()[:n]]
ux = field(sys.argv[1] + "/U", True); V = field(sys.argv[1] + "/V", False)
print("%.8g" % (sum(a*b for a, b in zip(ux, V))/sum(V)))
PY
}
a=$(bulk uniform); b=$(bulk graded)
echo "lattice: $(lat graded | tr '\n' ' ')"
echo "bulk Ux uniform $a, graded (voxelised) $b"
awk -v a="$a" -v b="$b" 'BEGIN { d = (a - b)/a; if (d < 0) d = -d; exit !(a > 0 && d < 0.01) }' \
    || { echo "bulk velocities differ by more than 1%"; exit 1; }
flux() {
    ( cd "$work/fine" && rbcLbmFoam -postProcess -func "flowRatePatch(name=$1)" \
        -time 0.0004 > log.flowRate.$1 2>&1 ) || exit 1
    awk '/sum\('"$1"'\) of phi/ { v = $NF } END { print (v < 0 ? -v : v) }' \
        "$work/fine/log.flowRate.$1"
}
# The channel rotated by 30 degrees about z is a lattice at 1 um: its
# corners narrow to nothing along an axis and are the lattice's staircase
# (they had been refused as gaps narrower than latticeSpacing)
( variant_copy "$src" "$work" rotated 4e-4
  foamDictionary -entry latticeSpacing -set "[0 1 0 0 0 0 0] 1e-6" constant/lbmProperties > /dev/null
  blockMesh > log.blockMesh 2>&1 && transformPoints -rotate-angle '((0 0 1) 30)' > log.transformPoints 2>&1 \
      || { echo "rotated mesh not made"; exit 1; }
  rbcLbmFoam -dry-run > log.rbcLbmFoam 2>&1 || { tail -12 log.rbcLbmFoam; exit 1; }
  grep "in corners of two walls" log.rbcLbmFoam
) || { echo "the rotated channel is refused"; exit 1; }
# The channel periodic along x (48 um) on a 0.7 um lattice: its period
# becomes 69 spacings, 48.3 um, said in a warning with the spacing that
# keeps it (it had changed silently)
( variant_copy "$src" "$work" periodic 4e-4
  sed -i 's/inlet  { type patch;/inlet  { type cyclic; neighbourPatch outlet;/; s/outlet { type patch;/outlet { type cyclic; neighbourPatch inlet;/' system/blockMeshDict
  for f in U p
  do
      foamDictionary -entry boundaryField/inlet -set "{ type cyclic; }" 0/$f > /dev/null
      foamDictionary -entry boundaryField/outlet -set "{ type cyclic; }" 0/$f > /dev/null
  done
  foamDictionary -entry latticeSpacing -set "[0 1 0 0 0 0 0] 0.7e-6" constant/lbmProperties > /dev/null
  blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; exit 1; }
  rbcLbmFoam -dry-run > log.rbcLbmFoam 2>&1 || { tail -12 log.rbcLbmFoam; exit 1; }
  grep -A1 "period of the mesh.s cyclic patches along x: 69 spacings" log.rbcLbmFoam | grep "latticeSpacing 6.9565217e-07 m keeps every period" \
      || { echo "no warning of the changed period"; grep -A4 Warning log.rbcLbmFoam; exit 1; }
) || exit 1
qi=$(flux inlet); qo=$(flux outlet)
echo "mesh twice as fine: flux inlet $qi, outlet $qo m3/s"
awk -v a="$qi" -v b="$qo" 'BEGIN { d = (a - b)/a; if (d < 0) d = -d; exit !(a > 0 && d < 0.02) }' \
    || { echo "outlet and inlet fluxes differ by more than 2%"; exit 1; }
echo "voxelised: passed"
