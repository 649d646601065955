#!/bin/bash
# dryRun.sh <rbcConstriction dir> <work dir>: rbcLbmFoam -dry-run reads
# and checks the case (mesh, lattice, conditions, cells, contact) and stops
# before the first step, writing no time. OpenFOAM's own -dry-run swaps the
# mesh for a one-column mesh, which no lattice can be: it had failed on
# every case with "not a uniform hex mesh". A broken case fails the dry
# run with its fatal error, as the run would. A dry run over a finished
# run leaves its files as they were: it had emptied the statistics files
# of postProcessing (cellStatistics.dat, passage.dat), opening them anew.
# U typed in mm/s and p in Pa are warned about with their units, so is
# adjustTimeStep, and a cell placed within its wall cutoff of a wall is
# noted.
source "$(dirname "$0")/caseCopy.sh" || exit 1
source "$(dirname "$0")/expectFatal.sh" || exit 1
case_copy "$1" "$2"
./Allclean > /dev/null
./makeMesh 4 > log.makeMesh || exit 1
blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; exit 1; }
rbcLbmFoam -dry-run > log.dry 2>&1 || { tail -20 log.dry; echo "dry run failed"; exit 1; }
grep -q "^Dry run: the case is read and checked; no time step made" log.dry \
    || { tail log.dry; echo "no dry-run note"; exit 1; }
grep -q "^Starting time loop" log.dry && { echo "the dry run stepped"; exit 1; }
[ "$(foamListTimes -withZero 2>/dev/null | tr '\n' ' ')" = "0 " ] \
    || { echo "the dry run wrote a time"; exit 1; }
# a short run (with forces on the walls), then a dry run over it
foamDictionary -entry endTime -set 2e-5 system/controlDict > /dev/null || exit 1
foamDictionary -entry writeInterval -set 1e-5 system/controlDict > /dev/null || exit 1
foamDictionary -entry forces -add "{ patches (\".*wall.*\"); writeInterval 10; }" \
    constant/lbmProperties > /dev/null || exit 1
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -20 log.rbcLbmFoam; echo "the short run failed"; exit 1; }
outputs() { find postProcessing membranes membranes.pvd -type f -printf '%p %s %T@\n' | sort; }
outputs > before.txt
[ "$(grep -c "\.dat " before.txt)" -ge 3 ] || { cat before.txt; echo "the run wrote no statistics"; exit 1; }
sleep 1
rbcLbmFoam -dry-run > log.dry2 2>&1 || { tail -20 log.dry2; echo "dry run failed"; exit 1; }
outputs > after.txt
diff before.txt after.txt || { echo "the dry run changed the run's files"; exit 1; }
# values a user types in other units, which pass the lattice's checks at a
# small deltaT: warned about with the unit (they had shown only as advice
# about deltaT or the cells): U in mm/s, p in Pa
cp 0/U U.orig; cp 0/p p.orig; cp system/controlDict controlDict.orig
foamDictionary -entry deltaT -set 1e-9 system/controlDict > /dev/null || exit 1
foamDictionary -entry boundaryField/inlet/value -set "uniform (5 0 0)" 0/U > /dev/null || exit 1
rbcLbmFoam -dry-run > log.dryUnits 2>&1 || { tail -20 log.dryUnits; echo "dry run (U in mm/s) failed"; exit 1; }
grep -q "|U| = 5 m/s (patch inlet) is fast for a microfluidic device: U is in m/s" log.dryUnits \
    || { grep -A3 Warning log.dryUnits; echo "no warning of U in mm/s"; exit 1; }
cp U.orig 0/U
foamDictionary -entry boundaryField/outlet -set "{ type fixedValue; value uniform 51; }" 0/p > /dev/null || exit 1
rbcLbmFoam -dry-run > log.dryUnits2 2>&1 || { tail -20 log.dryUnits2; echo "dry run (p in Pa) failed"; exit 1; }
grep -q "|p| = 51 m2/s2 (patch outlet) is 52275 Pa at rho 1025 kg/m3: p is the kinematic pressure" log.dryUnits2 \
    || { grep -A3 Warning log.dryUnits2; echo "no warning of p in Pa"; exit 1; }
cp p.orig 0/p; cp controlDict.orig system/controlDict
# pimpleFoam's adjustTimeStep, which the lattice cannot follow: warned
# about (it had been ignored without a word); the density's source shown
foamDictionary -entry adjustTimeStep -add yes system/controlDict > /dev/null || exit 1
rbcLbmFoam -dry-run > log.dryAdjust 2>&1 || { tail -20 log.dryAdjust; echo "dry run (adjustTimeStep) failed"; exit 1; }
grep -q "adjustTimeStep yes in .*system/controlDict\" is ignored: the lattice steps with the fixed deltaT" log.dryAdjust \
    || { grep -A3 Warning log.dryAdjust; echo "no warning of adjustTimeStep"; exit 1; }
grep -q "^    rho 1025 kg/m3, nu 1.5e-06 m2/s$" log.dryAdjust || { echo "rho and nu not shown"; exit 1; }
cp controlDict.orig system/controlDict
# a cell placed within its wall cutoff of a wall: noted (it had not been)
cp constant/cellProperties cellProperties.orig
foamDictionary -entry cells/rbc0/position -set "(10e-6 1.5e-6 5e-6)" constant/cellProperties > /dev/null || exit 1
rbcLbmFoam -dry-run > log.dryNear 2>&1 || { tail -20 log.dryNear; echo "dry run (near a wall) failed"; exit 1; }
grep -q "Contact: cell rbc0 (id 0), of type RBC, starts with [0-9]* point(s) within its wall cutoff 5e-07 m of a wall" log.dryNear \
    || { grep Contact log.dryNear; echo "no note of the cell placed near a wall"; exit 1; }
! grep -q "starts with" log.dry || { echo "the tutorial's cell noted as near a wall"; exit 1; }
cp cellProperties.orig constant/cellProperties
foamDictionary -entry cells/rbc0/position -set "(10e-6 1e-6 5e-6)" \
    constant/cellProperties > /dev/null || exit 1
meshed=1 solverArgs=-dry-run expect_fatal dryRun cellOutside "points outside the fluid"
echo "dryRun: the case checked without a step; a broken one refused"
