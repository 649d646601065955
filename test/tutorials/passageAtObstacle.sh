#!/bin/bash
# passageAtObstacle.sh <channel tutorial dir> <work dir>: a 7 um tumour
# cell carried by a pressure drop against a 4 x 4 um post that spans a
# 40 x 12 x 12 um channel's height (flow passes beside it) stops at the
# post's face, held there by its wall contact (cutoff 0.5 um): its front
# ends about one cutoff short of the face, where the passage gap begins
# (x = 18 um). The passage monitor must call it blocked (it had reported
# "inconclusive" at endTime, the front never reaching the gap's entrance),
# and a cell that is not held must still pass: the two red cells beside
# it go through (a user's case from an audit, with 1 um lattice).
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"; cd "$work"
mkdir -p 0 constant/cellTypes system
cp "$src"/system/{controlDict,fvSchemes,fvSolution} system/
cp "$src"/constant/{transportProperties,turbulenceProperties,lbmProperties} constant/
foamDictionary -entry endTime -set 0.004 system/controlDict > /dev/null
foamDictionary -entry deltaT -set 1e-7 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.001 system/controlDict > /dev/null
python3 - <<'PY'
x, y = (0, 18, 22, 40), (0, 4, 8, 12)
v = [(a, b, c) for c in (0, 12) for b in y for a in x]
idx = {p: i for i, p in enumerate(v)}
def hexa(i, j):
    c = [(x[i], y[j]), (x[i+1], y[j]), (x[i+1], y[j+1]), (x[i], y[j+1])]
    return " ".join(str(idx[(a, b, z)]) for z in (0, 12) for a, b in c)
blocks = [(i, j) for j in range(3) for i in range(3) if (i, j) != (1, 1)]
out = ["FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }",
       "scale 1e-6;", "vertices (" + " ".join(f"({a} {b} {c})" for a, b, c in v) + ");",
       "blocks ("]
out += [f"  hex ({hexa(i, j)}) ({x[i+1]-x[i]} {y[j+1]-y[j]} 12) simpleGrading (1 1 1)" for i, j in blocks]
face = lambda i, j: " ".join(str(idx[p]) for p in
                             [(x[i], y[j], 0), (x[i], y[j], 12), (x[i], y[j+1], 12), (x[i], y[j+1], 0)])
out += [");", "boundary (",
        "  inlet { type patch; faces (" + " ".join(f"({face(0, j)})" for j in range(3)) + "); }",
        "  outlet { type patch; faces (" + " ".join(f"({face(3, j)})" for j in range(3)) + "); }",
        ");", "defaultPatch { name walls; type wall; }"]
open("system/blockMeshDict", "w").write("\n".join(out) + "\n")
PY
cat > 0/U <<'F'
FoamFile { version 2.0; format ascii; class volVectorField; object U; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField { inlet { type zeroGradient; } outlet { type zeroGradient; } walls { type noSlip; } }
F
cat > 0/p <<'F'
FoamFile { version 2.0; format ascii; class volScalarField; object p; }
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField { inlet { type fixedValue; value uniform 0.05; } outlet { type fixedValue; value uniform 0; } walls { type zeroGradient; } }
F
sed 's/^\( *radius *\)[0-9.]*;.*/\13.5;/' "$RBC_PROJECT_DIR/etc/cellTypes/CTC" > constant/cellTypes/CTC
grep -q "radius *3.5;" constant/cellTypes/CTC || { echo "the 7 um CTC was not made"; exit 1; }
cat > constant/cellProperties <<'F'
FoamFile { version 2.0; format ascii; class dictionary; object cellProperties; }
cells
{
    ctc0 { type CTC; position (7e-6 6e-6 6e-6); }
    rbc0 { type RBC; position (14e-6 2e-6 6e-6); rotation (90 0 0); }
    rbc1 { type RBC; position (14e-6 10e-6 6e-6); rotation (90 0 0); }
}
flowDirection (1 0 0);
statisticsInterval 10;
contact
{
    walls { RBC { strength 1e-12; cutoff 0.5e-6; } CTC { strength 1e-12; cutoff 0.5e-6; } }
    cells
    {
        rbcrbc { types (RBC RBC); strength 1e-12; cutoff 0.8e-6; }
        ctcrbc { types (CTC RBC); strength 1e-12; cutoff 0.8e-6; }
    }
}
passage { cells (ctc0 rbc0 rbc1); gap (18e-6 22e-6); blockedSpeed 1e-4; blockedTime 3e-4; }
outlet { direction (1 0 0); position 36e-6; reinsert false; }
F
blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; exit 1; }
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -30 log.rbcLbmFoam; exit 1; }
cat postProcessing/passage/0/outcomes.dat
o=postProcessing/passage/0/ctc0/outcome
[ "$(foamDictionary -entry outcome -value $o)" = blocked ] \
    || { cat $o; echo "the CTC held at the post's face is not called blocked"; exit 1; }
# held one contact cutoff short of the face: the front below x = 18 um
front=$(foamDictionary -entry reason -value $o | sed -n 's/.*leading point at \([-0-9.e]*\) m.*/\1/p')
awk -v f="$front" 'BEGIN { exit !(f > 17.4e-6 && f < 18e-6) }' \
    || { echo "the CTC's front at $front m, expected within the cutoff short of 18 um"; exit 1; }
for c in rbc0 rbc1; do
    [ "$(foamDictionary -entry outcome -value postProcessing/passage/0/$c/outcome)" = passed ] \
        || { cat postProcessing/passage/0/$c/outcome; echo "$c did not pass beside the post"; exit 1; }
done
echo "passageAtObstacle: the CTC held at the post is blocked (front at $front m), the red cells pass"
