#!/bin/bash
# badCellInput.sh <kind> <case> <work dir>: break the cells of a copy of a
# case (sphereDrag) in one way and check that rbcLbmFoam stops with a
# non-zero status and a clear message naming the problem
source "$(dirname "$0")/caseCopy.sh" || exit 1
kind=$1; src=$2; work=$3
# shellcheck source=expectFatal.sh
source "$(dirname "$0")/expectFatal.sh"
case_copy "$src" "$work"
./Allclean > /dev/null 2>&1
set_entry() { foamDictionary -entry "$2" -set "$3" "$1" > /dev/null || exit 1; }
foamDictionary -entry endTime -set 1e-7 system/controlDict > /dev/null
type=constant/cellTypes/ellipsoid

# A tetrahedron as ASCII STL: faces given as vertex triples
tet() {
    local v=("0 0 0" "4 0 0" "0 4 0" "0 0 4")
    echo "solid tet"
    for f in "$@"; do
        set -- $f
        echo " facet normal 0 0 0"; echo "  outer loop"
        for i in "$1" "$2" "$3"; do echo "   vertex ${v[$i]}"; done
        echo "  endloop"; echo " endfacet"
    done
    echo "endsolid tet"
}
file_mesh() {
    foamDictionary -entry mesh -set "{ shape file; file \"constant/$1\"; }" \
        $type > /dev/null || exit 1
}

case "$kind" in
unknownCellType)
    set_entry constant/cellProperties cells/sphere/type erythrocyte
    expect="cell type erythrocyte not found"
    ;;
cellTooFast)      # 100 m/s: 5 lattice spacings per step
    set_entry constant/cellProperties cells/sphere/velocity "(100 0 0)"
    expect="lattice spacings per step, above maxLatticeVelocity 0.1"
    ;;
outsidePeriodic)  # x = 200 um in the 40 um long periodic box (um taken
                  # for m would wrap into a valid position)
    set_entry constant/cellProperties cells/sphere/position "(200e-6 12.5e-6 12.5e-6)"
    expect="position \\(0.0002 1.25e-05 1.25e-05\\) m lies outside the domain along x: allowed 0 to 4e-05 m"
    ;;
duplicateName)    # a second cell of the same name (OpenFOAM's reader
                  # would merge the two into one cell)
    python3 - constant/cellProperties <<'PY' || exit 1
import sys
p = sys.argv[1]
s = open(p).read()
i = s.index("    sphere\n")
j = s.index("    }\n", i) + 6
open(p, "w").write(s[:j] + s[i:j] + s[j:])
PY
    expect="cells/sphere is given twice"
    ;;
emptyCellType)    # the file is there but empty
    : > $type
    expect="ellipsoid\" is there but not an OpenFOAM dictionary"
    ;;
emptyCellProperties)  # not a run without cells
    : > constant/cellProperties
    expect="cellProperties\" is there but not an OpenFOAM dictionary"
    ;;
cellOutside)      # centroid 2 um from a wall: the sphere (r = 4 um) cuts it
    set_entry constant/cellProperties cells/sphere/position "(20e-6 2e-6 12.5e-6)"
    expect="points outside the fluid"
    ;;
cellTooLarge)     # a spheroid 30 um across in the 25 um box: no position
                  # fits it (it had been told to move)
    set_entry $type mesh "{ shape spheroid; axialRadius 4; transverseRadius 15; nodes 2000; }"
    expect="The cell is larger than the domain \\(along y 2\\.99[0-9e.-]* m against 2\\.5e-05 m; z 2\\.99[0-9e.-]* m against 2\\.5e-05 m\\): no position fits it"
    ;;
openMesh)         # a tetrahedron without its fourth face
    tet "0 2 1" "0 1 3" "1 2 3" > constant/open.stl
    file_mesh open.stl
    expect="the surface is open"
    ;;
inwardMesh)       # all four faces reversed
    tet "0 1 2" "0 3 1" "1 3 2" "0 2 3" > constant/inward.stl
    file_mesh inward.stl
    expect="triangles point inward"
    ;;
nonManifold)      # two tetrahedra sharing one vertex only
    { tet "0 2 1" "0 1 3" "1 2 3" "0 3 2" | sed '$d'
      tet "0 2 1" "0 1 3" "1 2 3" "0 3 2" | sed '1d' \
          | awk '/vertex/ {print "   vertex", -$2, -$3, -$4; next} {print}'
    } > constant/twoTets.stl
    file_mesh twoTets.stl
    expect="Euler characteristic|non-manifold"
    ;;
unknownForce)
    foamDictionary -entry forces/stretch -set "{ ks 1; }" $type > /dev/null
    expect="force term stretch unknown"
    ;;
unstableDrag)     # friction 1000 times the tutorial's: 1.52 x its points per lattice area
    set_entry $type friction 10
    expect="points per lattice area = 1\.52.* \(allowed at most 1\.5\).*A deltaT below"
    ;;
unstableModuli)   # a stretching modulus 1e5 times the tutorial's
    set_entry $type forces/stretching/ks 5000
    expect="unstable at deltaT"
    ;;
badUnits)
    set_entry $type units cgs
    expect="units cgs unknown"
    ;;
misspelledCellEntry)   # a cell's velocty was ignored: the cell started at rest
    foamDictionary -entry cells/sphere/velocty -add "(1e-3 0 0)" \
        constant/cellProperties > /dev/null || exit 1
    expect="unknown entry 'velocty' \\(did you mean 'velocity'\\?\\)"
    ;;
misspelledTopEntry)    # statisticInterval was ignored: the default 10 taken
    foamDictionary -entry statisticInterval -add 50 \
        constant/cellProperties > /dev/null || exit 1
    expect="unknown entry 'statisticInterval' \\(did you mean 'statisticsInterval'\\?\\)"
    ;;
misspelledTypeEntry)   # a cell type's mesh/node (for nodes) was ignored
    foamDictionary -entry mesh/node -add 200 $type > /dev/null || exit 1
    expect="unknown entry 'node' \\(did you mean 'nodes'\\?\\)"
    ;;
tooFewNodes)      # 3 nodes: the message had named the radii too
    foamDictionary -entry mesh/surfacePerNode -remove $type > /dev/null || exit 1
    foamDictionary -entry mesh/nodes -add 3 $type > /dev/null || exit 1
    expect="nodes 3 out of range: a generated membrane needs at least 12 nodes"
    ;;
overlap)          # a second sphere 3 um from the first (radius 4 um)
    foamDictionary -entry cells/second -set \
        "{ type ellipsoid; position (23e-6 12.5e-6 12.5e-6); }" \
        constant/cellProperties > /dev/null
    expect="cells.second.: the cell overlaps cell sphere \\(id 0\\)"
    ;;
unstableContact)  # wall repulsion 1e-6 N at 0.5 um: far too stiff for m_ib and dt
    foamDictionary -entry contact -set \
        "{ walls { ellipsoid { strength 1e-6; cutoff 0.5e-6; exponent 2; } } }" \
        constant/cellProperties > /dev/null
    expect="contact with ellipsoid is unstable at deltaT = .*Lower strength below"
    ;;
nucleusOutside)   # a "nucleus" as large as its host, 1 um off its centre
    foamDictionary -entry cells/nucleus -set \
        "{ type ellipsoid; position (21e-6 12.5e-6 12.5e-6); rotation (0 90 0); inside sphere; }" \
        constant/cellProperties > /dev/null
    expect="the nucleus must lie inside cell sphere \\(id 0\\)"
    ;;
nucleusHostMissing)   # inside a cell that is not there
    foamDictionary -entry cells/nucleus -set \
        "{ type bead; position (20e-6 12.5e-6 12.5e-6); inside membrane; }" \
        constant/cellProperties > /dev/null
    expect="inside membrane: no cell membrane is placed before nucleus"
    ;;
nucleusWithoutContact)   # a 6 um bead inside the 8 um sphere, no repulsion between them
    foamDictionary -entry cells/nucleus -set \
        "{ type bead; position (20e-6 12.5e-6 12.5e-6); inside sphere; }" \
        constant/cellProperties > /dev/null
    expect="contact/cells has no repulsion between types bead and ellipsoid"
    ;;
nucleusReinsert)   # cells re-inserted at the outlet, one with a nucleus
    foamDictionary -entry cells/nucleus -set \
        "{ type bead; position (20e-6 12.5e-6 12.5e-6); inside sphere; }" \
        constant/cellProperties > /dev/null
    foamDictionary -entry contact -set \
        "{ cells { sb { types (ellipsoid bead); strength 1e-12; cutoff 1e-6; exponent 2; } } }" \
        constant/cellProperties > /dev/null
    foamDictionary -entry outlet -set \
        "{ direction (1 0 0); position 35e-6; reinsert true; }" \
        constant/cellProperties > /dev/null
    expect="reinsert is not supported with nuclei"
    ;;
misspelledContactEntry)   # contact/walls/<type>/flor: the default floor had stayed
    foamDictionary -entry contact -set \
        "{ walls { ellipsoid { strength 1e-14; cutoff 1e-6; flor 0.1; } } }" \
        constant/cellProperties > /dev/null || exit 1
    expect="unknown entry 'flor' \\(did you mean 'floor'\\?\\)"
    ;;
wallCutoffInMicrons)   # contact/walls/<type>/cutoff 0.5 (um for m): the set-up had hung
    foamDictionary -entry contact -set \
        "{ walls { ellipsoid { strength 1e-14; cutoff 0.5; } } }" \
        constant/cellProperties > /dev/null || exit 1
    expect="cutoff 0.5 m \\(500000 lattice spacings\\). Allowed: at most 1e-05 m"
    ;;
pairCutoffInMetres)   # contact/cells/<pair>/cutoff 1: every point pair repelled at the cap
    foamDictionary -entry contact -set \
        "{ cells { pair { types (ellipsoid ellipsoid); strength 1e-14; cutoff 1; } } }" \
        constant/cellProperties > /dev/null || exit 1
    expect="cutoff 1 m \\(1000000 lattice spacings\\). Allowed: at most 1e-05 m"
    ;;
misspelledPassageEntry)   # passage/stopAtOutcom: the default yes had stayed
    foamDictionary -entry passage -set \
        "{ cell sphere; gap (25e-6 30e-6); blockedSpeed 1e-4; blockedTime 1e-4; stopAtOutcom no; }" \
        constant/cellProperties > /dev/null || exit 1
    expect="unknown entry 'stopAtOutcom' \\(did you mean 'stopAtOutcome'\\?\\)"
    ;;
misspelledOutletEntry)    # outlet/reinsrt: the cell had not come back
    foamDictionary -entry outlet -set \
        "{ direction (1 0 0); position 35e-6; reinsrt true; }" \
        constant/cellProperties > /dev/null || exit 1
    expect="unknown entry 'reinsrt' \\(did you mean 'reinsert'\\?\\)"
    ;;
misspelledModulus)    # a second key in forces/localArea had been ignored
    foamDictionary -entry forces/localArea/kag -add 0.5 $type > /dev/null || exit 1
    expect="unknown entry 'kag' \\(did you mean 'kal'\\?\\)"
    ;;
outletUpstream)   # the outlet plane behind the cell: removed at the first step
    foamDictionary -entry outlet -set "{ direction (1 0 0); position 5e-6; }" \
        constant/cellProperties > /dev/null || exit 1
    expect="position 5e-06 m: cell sphere .* starts beyond it"
    ;;
outletOutside)    # the outlet plane beyond the domain: it never acts
    foamDictionary -entry outlet -set "{ direction (1 0 0); position 520e-6; }" \
        constant/cellProperties > /dev/null || exit 1
    expect="position 0.00052 m lies outside the domain along direction \\(1 0 0\\): allowed \\(0, 4e-05\\) m"
    ;;
passageGapBehind)   # the gap behind the cell: "passed" at once, transit 0 s
    foamDictionary -entry passage -set \
        "{ cell sphere; gap (2e-6 5e-6); blockedSpeed 1e-4; blockedTime 1e-4; }" \
        constant/cellProperties > /dev/null || exit 1
    expect="gap \\(2e-06 5e-06\\) m: cell sphere starts beyond its end \\(centroid at 2e-05 m"
    ;;
passageGapOutside)  # the gap beyond the domain: never decided
    foamDictionary -entry passage -set \
        "{ cell sphere; gap (200e-6 210e-6); blockedSpeed 1e-4; blockedTime 1e-4; }" \
        constant/cellProperties > /dev/null || exit 1
    expect="gap \\(0.0002 0.00021\\) m lies outside the domain along flowDirection \\(1 0 0\\): allowed within \\(0 4e-05\\) m"
    ;;
bothNodeCounts)     # nodes beside surfacePerNode: one had been ignored
    foamDictionary -entry mesh/nodes -add 200 $type > /dev/null || exit 1
    expect="nodes and surfacePerNode both given: give one"
    ;;
scaleToVolumeNegative)   # it had aborted with the mesh library's exception
    foamDictionary -entry mesh/scaleToVolume -add -5 $type > /dev/null || exit 1
    expect="scaleToVolume -5 must be > 0 \\(the rest volume"
    ;;
tooManyNodes)     # 200 000 nodes had run on for minutes without a word
    foamDictionary -entry mesh/surfacePerNode -remove $type > /dev/null || exit 1
    foamDictionary -entry mesh/nodes -add 200000 $type > /dev/null || exit 1
    expect="nodes 200000 out of range: allowed 12 to 20000 for a generated membrane"
    ;;
pointForcesEmpty)   # an empty list had been skipped without a word
    set_entry constant/cellProperties cells/sphere/pointForces \
        "{ left { points (); force (-1e-10 0 0); } }"
    expect="points \\(\\): no point to apply the force \\(-1e-10 0 0\\) N to"
    ;;
pointForceTearsOff)   # 10 nN on one point, far within the cell's Stokes
                  # limit: the point was torn off and left the lattice, and
                  # the stop's message had not named the point force
    set_entry constant/cellProperties cells/sphere/pointForces \
        "{ pull { points (0); force (0 1e-8 0); } }"
    foamDictionary -entry endTime -set 2e-6 system/controlDict > /dev/null
    expect="Cell 0 carries pointForces \\(constant/cellProperties\\), up to 1e-08 N on a point"
    ;;
cellTooSmall)     # radii typed in m in a type of units micro: a cell of 8e-12 m
                  # had been refused only as a drag instability
    foamDictionary -entry mesh -set \
        "{ shape spheroid; axialRadius 4e-6; transverseRadius 4e-6; nodes 400; }" \
        $type > /dev/null || exit 1
    expect="cell type ellipsoid: its mesh spans only .* lattice spacings .*: the lattice does not resolve it"
    ;;
contactExponentHuge)   # 400 had been refused as unstable for a strength
                  # "below 3.7e-252 N", the exponent not named
    foamDictionary -entry contact -set \
        "{ walls { ellipsoid { strength 1e-12; cutoff 0.5e-6; exponent 400; } } }" \
        constant/cellProperties > /dev/null || exit 1
    expect="exponent 400 must be in \\(0, 12\\]"
    ;;
forceTooStrong)   # 1 N had thrown a point 1e6 spacings out in the first step
    set_entry constant/cellProperties cells/sphere/force "(1 0 0)"
    expect="force of 1 N on a cell of type ellipsoid would drive it at about .* lattice spacings per step"
    ;;
rotationHuge)     # 1e30 degrees had been taken
    set_entry constant/cellProperties cells/sphere/rotation "(1e30 0 0)"
    expect="rotation \\(1e\\+30 0 0\\) \\(degrees about x, y and z\\): each angle must lie in \\[-360, 360\\]"
    ;;
contactStrengthNegative)   # one message for the three entries had named none
    foamDictionary -entry contact -set \
        "{ walls { ellipsoid { strength -1e-12; cutoff 0.5e-6; } } }" \
        constant/cellProperties > /dev/null || exit 1
    expect="strength -1e-12 must be > 0 \\(N: the force scale"
    ;;
contactUnknownType)   # the message had not said where the type was named
    foamDictionary -entry contact -set \
        "{ walls { blob { strength 1e-12; cutoff 0.5e-6; } } }" \
        constant/cellProperties > /dev/null || exit 1
    expect="cell type blob \\(named in contact/walls of .*constant/cellProperties\\) not found"
    ;;
passageUnknownCell)   # several cells followed, one of them not placed
    foamDictionary -entry passage -set \
        "{ cells (sphere ghost); gap (20e-6 30e-6); blockedSpeed 1e-4; blockedTime 1e-4; }" \
        constant/cellProperties > /dev/null
    expect="cell ghost is not one of the cells placed"
    ;;
*)
    echo "unknown kind $kind"; exit 2
    ;;
esac

expect_fatal badCellInput "$kind" "$expect"
echo "badCellInput $kind: fatal error as expected (status $status)"
