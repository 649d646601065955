#!/bin/bash
# badInput.sh <kind> <case> <work dir>: break a copy of a case in one way
# and check that rbcLbmFoam stops with a non-zero status and a clear
# message (never a crash, a hang or a silent NaN)
source "$(dirname "$0")/caseCopy.sh" || exit 1
kind=$1; src=$2; work=$3
# shellcheck source=expectFatal.sh
source "$(dirname "$0")/expectFatal.sh"
case_copy "$src" "$work"
rm -rf [0-9]*.[0-9]* pimpleFoam log.*
set_entry() { foamDictionary -entry "$2" -set "$3" "$1" > /dev/null || exit 1; }
# inlet and outlet of U and p as a coupled pair of the given type
coupled_fields() {
    for f in U p
    do
        set_entry 0/$f boundaryField/inlet "{ type $1; }"
        set_entry 0/$f boundaryField/outlet "{ type $1; }"
    done
}

case "$kind" in
emptyPatch)       # a 2-D case's empty patch: the message had named lbmProperties
    sed -i 's/type wall;/type empty;/' system/blockMeshDict
    grep -q "type empty;" system/blockMeshDict || exit 1
    foamDictionary -entry boundaryField/walls -set "{ type empty; }" 0/U > /dev/null || exit 1
    foamDictionary -entry boundaryField/walls -set "{ type empty; }" 0/p > /dev/null || exit 1
    expect="Patch 'walls' of .*constant/polyMesh/boundary\" is of type empty"
    ;;
misspelledForcesEntry)  # forces/writeIntrval: the default interval had stayed
    foamDictionary -entry forces -add "{ patches (walls); writeIntrval 10; }" \
        constant/lbmProperties > /dev/null || exit 1
    expect="unknown entry 'writeIntrval' \\(did you mean 'writeInterval'\\?\\)"
    ;;
transportModel)   # a non-Newtonian model pimpleFoam would take: ignored before
    set_entry constant/transportProperties transportModel CrossPowerLaw
    expect="transportModel CrossPowerLaw is not allowed: Newtonian"
    ;;
turbulenceModel)  # a RAS model for the lattice, which resolves the flow
    set_entry constant/turbulenceProperties simulationType RAS
    expect="simulationType RAS is not allowed: laminar"
    ;;
laminarModel)     # a viscoelastic laminar model: not the lattice's fluid
    foamDictionary -entry laminar -add "{ laminarModel Maxwell; }" \
        constant/turbulenceProperties > /dev/null || exit 1
    expect="laminarModel Maxwell is not allowed: Stokes"
    ;;
tauTooLarge)      # nu 1.2e-3 (plasma's dynamic viscosity in Pa s): tau 360;
                  # it had run on with density errors of 50% to divergence
    set_entry constant/transportProperties nu "[0 2 -1 0 0 0 0] 1.2e-3"
    expect="tau = 3 nu deltaT/dx\\^2 \\+ 1/2 = 360.5 is above maxTau = 10 .*"
    ;;
latticeSpacingTooFine)   # 1e-9 m for 1e-6: an allocation of 12 TB had
                  # ended in a bare "new cannot satisfy memory request"
    foamDictionary -entry latticeSpacing -add "[0 1 0 0 0 0 0] 1e-9" \
        constant/lbmProperties > /dev/null || exit 1
    expect="latticeSpacing 1e-09 m makes about .* lattice nodes .* GB of memory"
    ;;
latticeSpacingTooCoarse)   # 0.5 (um typed as m): refused as wider than
                  # "the narrowest gap, 0 m"
    foamDictionary -entry latticeSpacing -add "[0 1 0 0 0 0 0] 0.5" \
        constant/lbmProperties > /dev/null || exit 1
    expect="latticeSpacing 0.5 m is larger than the mesh, whose bounding box spans .* Allowed: latticeSpacing at most"
    ;;
tauTooSmall)      # tau = 3 nu dt/dx^2 + 1/2 = 0.50045
    set_entry system/controlDict deltaT 1e-10
    expect="tau .* is too close to 0.5"
    ;;
machTooHigh)      # 50 m/s at the inlet: lattice velocity 5
    set_entry 0/U boundaryField/inlet/value "uniform (50 0 0)"
    expect="exceeds maxLatticeVelocity"
    ;;
unsupportedPatch)
    set_entry 0/U boundaryField/walls/type slip
    expect="patch 'walls' has U condition 'slip'"
    ;;
cyclicAMIPatch)   # inlet and outlet a cyclicAMI pair (had been told it was
                  # cyclic for U but cyclicAMI for p)
    sed -i 's/inlet  { type patch;/inlet  { type cyclicAMI; neighbourPatch outlet; transform translational; separationVector (48e-6 0 0);/; s/outlet { type patch;/outlet { type cyclicAMI; neighbourPatch inlet; transform translational; separationVector (-48e-6 0 0);/' system/blockMeshDict
    coupled_fields cyclicAMI
    expect="patch 'inlet' is coupled with U 'cyclicAMI', which rbcLbmFoam does not support. Supported coupled patches: cyclic"
    ;;
rotationalCyclic) # a rotational cyclic pair (x = 0 onto y = 0 of a cube): it had
                  # run as periodic in x and y, the walls of x = 16 and
                  # y = 16 um ignored
    cat > system/blockMeshDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale   1e-6;
vertices ( (0 0 0) (16 0 0) (16 16 0) (0 16 0) (0 0 16) (16 0 16) (16 16 16) (0 16 16) );
blocks ( hex (0 1 2 3 4 5 6 7) (8 8 8) simpleGrading (1 1 1) );
boundary
(
    inlet  { type cyclic; neighbourPatch outlet; transform rotational; rotationAxis (0 0 1);
             rotationCentre (0 0 0); rotationAngle 90; faces ((0 4 7 3)); }
    outlet { type cyclic; neighbourPatch inlet; transform rotational; rotationAxis (0 0 1);
             rotationCentre (0 0 0); rotationAngle -90; faces ((0 1 5 4)); }
    walls  { type wall; faces ((1 2 6 5) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
DICT
    coupled_fields cyclic
    expect="Cyclic patch 'inlet' of .*constant/polyMesh/boundary\" is rotational: the lattice is periodic by translation only"
    ;;
partialCyclic)    # a cyclic pair on the lower half of x = 0 and x = 48 um, walls
                  # on the upper half: the whole face had been periodic (the
                  # upper block's flow that of an open channel)
    cat > system/blockMeshDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale   1e-6;
vertices ( (0 0 0) (48 0 0) (48 8 0) (0 8 0) (0 0 16) (48 0 16) (48 8 16) (0 8 16)
           (48 16 0) (0 16 0) (48 16 16) (0 16 16) );
blocks ( hex (0 1 2 3 4 5 6 7) (24 4 8) simpleGrading (1 1 1)
         hex (3 2 8 9 7 6 10 11) (24 4 8) simpleGrading (1 1 1) );
boundary
(
    inlet  { type cyclic; neighbourPatch outlet; faces ((0 4 7 3)); }
    outlet { type cyclic; neighbourPatch inlet; faces ((1 2 6 5)); }
    walls  { type wall; faces ((0 1 5 4) (9 11 10 8) (0 3 2 1) (3 9 8 2) (4 5 6 7)
                              (7 6 10 11) (3 7 11 9) (2 8 10 6)); }
);
DICT
    coupled_fields cyclic
    expect="Patch 'walls' of .* has face [0-9]+ \\(centre .*\\) on the x = 0 m face of the mesh's bounding box, along which the cyclic patches make the lattice periodic"
    ;;
closedInflow)     # the outlet a wall: 2.56e-12 m3/s in, nothing out (pimpleFoam
                  # refuses it; the lattice had filled until it diverged)
    set_entry 0/U boundaryField/outlet "{ type fixedValue; value uniform (0 0 0); }"
    set_entry 0/p boundaryField/outlet "{ type zeroGradient; }"
    expect="No patch sets the pressure .* \\(inlet\\) let in 2.56e-12 m3/s net"
    ;;
nonUniformMesh)
    sed -i 's/simpleGrading (1 1 1)/simpleGrading (2 1 1)/' system/blockMeshDict
    expect="not a uniform hex mesh: cell 0 is not an axis-aligned cube of side .* its bounding box spans \\(.*\\) m"
    ;;
missingEntry)
    foamDictionary -entry nu -remove constant/transportProperties > /dev/null
    expect="nu.*(undefined|not found)"
    ;;
unknownCollision)
    set_entry constant/lbmProperties collisionModel MRT
    expect="unknown collision model 'MRT', valid models: BGK TRT"
    ;;
unknownStorage)
    foamDictionary -entry storage -add half constant/lbmProperties > /dev/null || exit 1
    expect="storage 'half' unknown: the populations are stored in 'double' \\(default\\) or 'single'"
    ;;
unknownScheme)
    foamDictionary -entry scheme -add esotericTwist constant/lbmProperties > /dev/null || exit 1
    expect="scheme 'esotericTwist' unknown: the populations propagate by 'AA'"
    ;;
unknownArithmetic)
    foamDictionary -entry arithmetic -add half constant/lbmProperties > /dev/null || exit 1
    expect="arithmetic 'half' unknown: the collision computes in 'double' \\(default\\) or 'single'"
    ;;
arithmeticNeedsSingleStorage)   # single arithmetic on double storage
    foamDictionary -entry arithmetic -add single constant/lbmProperties > /dev/null || exit 1
    expect="arithmetic 'single' needs storage single and scheme AA \\(here storage double, scheme AA\\)"
    ;;
diverging)        # tau = 0.5015 at lattice velocity 0.09 (Re about 2900 on
                  # 16 nodes): stable start, blows up within 100 steps
    set_entry constant/lbmProperties checkInterval 10
    set_entry 0/U boundaryField/inlet/value "uniform (270 0 0)"
    set_entry system/controlDict deltaT 3.333333e-10
    set_entry system/controlDict writeControl timeStep
    set_entry system/controlDict writeInterval 50
    set_entry system/controlDict endTime 1e-6
    expect="diverged at time"
    ;;
overflowing)      # a body force of 0.05 in lattice units (tau 0.95): the
                  # populations overflow before the first check (step
                  # 200); with OpenFOAM's trapFpe on (FOAM_SIGFPE=true)
                  # the run died of SIGFPE without a message
    set_entry constant/lbmProperties bodyForce "[0 1 -2 0 0 0 0] (5e6 0 0)"
    set_entry system/controlDict endTime 1e-4
    set_entry system/controlDict writeInterval 2e-5
    expect="diverged at time 2e-05 s \\(step 200\\): not-a-number in density or velocity"
    ;;
bodyForceTooStrong)   # 0.1 in lattice units: maxLatticeVelocity within a step
    set_entry constant/lbmProperties bodyForce "[0 1 -2 0 0 0 0] (1e7 0 0)"
    expect="bodyForce \\(10000000 0 0\\) m/s2 is 0.1 in lattice units .* Allowed: \\|bodyForce\\| < 10000000 m/s2"
    ;;
parallelOption)   # OpenFOAM's own answer was "Invalid option '-parallel'"
    solverArgs=-parallel
    expect="rbcLbmFoam runs on the threads of one machine \\(OpenMP"
    ;;
negativeDensity)  # rho < 0 flipped the sign of the wall force silently
    set_entry constant/lbmProperties rho "[1 -3 0 0 0 0 0] -1025"
    expect="rho = -1025 kg/m3 must be > 0"
    ;;
misspelledEntry)  # it was ignored, and TRT (the default) ran
    foamDictionary -entry colisionModel -add BGK constant/lbmProperties > /dev/null || exit 1
    expect="unknown entry 'colisionModel' \\(did you mean 'collisionModel'\\?\\)"
    ;;
magicNegative)    # it had been refused with the collision model's own words
    set_entry constant/lbmProperties magic -1
    expect="magic -1 must be in \\(0, 1\\] \\(TRT's magic parameter"
    ;;
magicTooLarge)    # 1e6 had run without a word, the walls slipping
    set_entry constant/lbmProperties magic 1e6
    expect="magic 1000000 must be in \\(0, 1\\] \\(TRT's magic parameter"
    ;;
minTauBelowHalf)  # minTau 0 had let tau = 0.500045 run with a warning
    foamDictionary -entry minTau -add 0.4 constant/lbmProperties > /dev/null || exit 1
    expect="minTau 0.4 must be > 0.5 \\(the smallest tau accepted"
    ;;
maxTauBelowMinTau)   # it had said that tau 0.95 is too close to 0.5
    foamDictionary -entry minTau -add 5 constant/lbmProperties > /dev/null || exit 1
    foamDictionary -entry maxTau -add 1 constant/lbmProperties > /dev/null || exit 1
    expect="maxTau 1 must be above minTau"
    ;;
totalPressureTooHigh)   # its p0 had passed and diverged at the first check
    set_entry 0/p boundaryField/outlet "{ type totalPressure; p0 uniform 1e4; value uniform 0; }"
    expect="\\|p\\| = 10000 m2/s2 \\(patch outlet, p0\\) is a lattice density"
    ;;
reportIntervalNegative)   # it had been taken as a progress line every step
    set_entry constant/lbmProperties reportInterval -1
    expect="reportInterval -1 must be >= 0"
    ;;
latticeVelocityLimit)
    set_entry constant/lbmProperties maxLatticeVelocity -1
    expect="maxLatticeVelocity -1 must be in \\(0, 0.3\\]"
    ;;
velocityDimensions)
    set_entry 0/U dimensions "[0 1 0 0 0 0 0]"
    expect="dimensions \\[0 1 0 0 0 0 0\\] must be those of a velocity"
    ;;
pressureValueInPascal)  # 100 Pa typed as p (kinematic, m2/s2): lattice
                  # density 13; it had run on to "lattice density -5.9e+93"
                  # with advice about the velocity
    foamDictionary -entry boundaryField/outlet -set "{ type fixedValue; value uniform 100; }" \
        0/p > /dev/null || exit 1
    expect="\\|p\\| = 100 m2/s2 \\(patch outlet\\) is a lattice density .* allowed \\|p\\| < "
    ;;
missingFvSchemes)  # a case written from scratch without the schemes:
                   # OpenFOAM had said only "cannot find file"
    rm system/fvSchemes
    expect="system/fvSchemes is missing in .*: rbcLbmFoam reads the case as pimpleFoam does"
    ;;
pressureInPascal)  # p is kinematic (m2/s2), as for pimpleFoam
    set_entry 0/p dimensions "[1 -1 -2 0 0 0 0]"
    expect="must be those of the kinematic pressure p/rho"
    ;;
writeIntervalZero) # OpenFOAM's Time divides by it (SIGFPE before; blockMesh
                   # still does, so the mesh is made first)
    blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; exit 1; }
    meshed=1
    set_entry system/controlDict writeControl runTime
    set_entry system/controlDict writeInterval 0
    expect="writeInterval 0 must be > 0"
    ;;
viscosityDimensions)  # OpenFOAM aborts on it (a stack trace before)
    set_entry constant/transportProperties nu "[0 1 -1 0 0 0 0] 1e-6"
    expect="dimensions \\[0 1 -1 0 0 0 0\\] provided do not match the expected dimensions \\[0 2 -1 0 0 0 0\\]"
    ;;
narrowGap)        # micropost case: two posts 0.4 um apart (0.2 um at the
                  # side walls) on a 0.5 um lattice
    ./makeMesh -posts 2 -pitch 10.4 -radius 5 -cells 8 > /dev/null || exit 1
    expect="gaps of the mesh narrower than latticeSpacing 5e-07 m; the narrowest is 2e-07 m wide"
    ;;
narrowGapShallow) # the same posts in a channel 1 um deep (2 nodes): each
                  # gap node has the floor or the ceiling beside it, which
                  # had passed as a corner of two walls
    ./makeMesh -posts 2 -pitch 10.4 -radius 5 -cells 8 -height 1 -zcells 2 > /dev/null || exit 1
    expect="gaps of the mesh narrower than latticeSpacing 5e-07 m; the narrowest is 2e-07 m wide"
    ;;
*)
    echo "unknown kind $kind"; exit 2
    ;;
esac

expect_fatal badInput "$kind" "$expect"
if [ "$kind" = diverging ] || [ "$kind" = overflowing ]
then
    # the last written time is kept and holds finite values
    last=$(foamListTimes -withZero -latestTime 2>/dev/null | tail -1)
    [ -n "$last" ] && [ -f "$last/U" ] || { echo "no written time kept"; exit 1; }
    grep -q "last written time, $last, is kept" log.rbcLbmFoam \
        || { echo "message does not name the last written time $last"; exit 1; }
    if grep -qi nan "$last/U"; then echo "NaN written in $last/U"; exit 1; fi
    echo "last written time $last kept, finite"
fi
echo "badInput $kind: fatal error as expected (status $status)"
