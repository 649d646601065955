#!/bin/bash
# restartVoxelised.sh <micropost dir> <work dir>: a restart on a voxelised
# mesh (the micropost's O-grid, latticeSpacing: 21 760 cells for 161 680
# fluid nodes) continues the run. Steady flow to 50 us, then two steps
# from the written time against the same two steps of the uninterrupted
# run (rbcCompareCases on U and the pressure drop):
#  - from the written uniform/latticeState (each fluid node's rho and u):
#    U within 2% (relative L2; measured 0.71%, what an equilibrium restart
#    loses near the post; 0.16% on the uniform channel mesh), pressure
#    drop within 1e-4 (measured 2e-6);
#  - without it, or with it cut short (a warning), from U and p
#    interpolated (cellPoint) at every node: within 10% (measured 5.7%:
#    the cells are coarser than the lattice).
# Before, only each cell's nearest node was set and the other 87% started
# at rest: U 88% off and the pressure drop 80%.
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2/run"
./Allclean > /dev/null 2>&1
./makeMesh > log.makeMesh 2>&1 || { cat log.makeMesh; exit 1; }
foamDictionary -entry endTime -set 5e-5 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 5e-5 system/controlDict > /dev/null
run_case || exit 1
[ -s 5e-05/uniform/latticeState ] || { echo "no 5e-05/uniform/latticeState written"; exit 1; }
# the uninterrupted run to 2 steps later (a copy that started at 0)
cp -r . ../straight && cd ../straight && rm -rf 5e-05 || exit 1
foamDictionary -entry endTime -set 5.01e-5 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 5.01e-5 system/controlDict > /dev/null
rbcLbmFoam > log.straight 2>&1 || { tail log.straight; exit 1; }
cd ../run
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
foamDictionary -entry endTime -set 5.01e-5 system/controlDict > /dev/null
foamDictionary -entry writeControl -set timeStep system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 2 system/controlDict > /dev/null
rbcLbmFoam > log.restart 2>&1 || { tail log.restart; exit 1; }
grep -q "restart: the fluid nodes from .*5e-05/uniform/latticeState" log.restart \
    || { echo "the restart did not read latticeState"; exit 1; }
compare_passes ../straight 0.02 1e-4 log.compare "restart from latticeState" || exit 1
# a state cut short (a run killed while it wrote): a warning, the nodes
# from U and p
rm -rf 5.01e-05
head -c 1000000 5e-05/uniform/latticeState > latticeState.cut
mv latticeState.cut 5e-05/uniform/latticeState
rbcLbmFoam > log.restartCut 2>&1 || { tail log.restartCut; exit 1; }
grep -q "latticeState\" cannot be read .*: the nodes start from U and p" log.restartCut \
    || { echo "a cut latticeState was not warned about"; exit 1; }
compare_passes ../straight 0.10 0.05 log.compareCut "restart from a cut latticeState" || exit 1
rm -rf 5.01e-05 5e-05/uniform/latticeState
rbcLbmFoam > log.restartFields 2>&1 || { tail log.restartFields; exit 1; }
grep -q "no .*latticeState\": the nodes start from U and p, interpolated" log.restartFields \
    || { echo "the restart without latticeState did not say so"; exit 1; }
compare_passes ../straight 0.10 0.05 log.compareFields "restart from U and p" || exit 1
echo "restartVoxelised: the voxelised flow continues after a restart"
