#!/bin/bash
# velocityGuard.sh <channel case> <work dir>: the lattice-velocity guard
# (maxLatticeVelocity, 0.1) holds for the flow as it develops, not only for
# the inputs. An inlet of 0.9 m/s passes the input check (lattice velocity
# 0.09), but the flow starting from rest reaches about 0.2 (2 m/s) within
# 200 steps; it had run on with no word (a pressure drive, whose inputs
# carry no velocity, likewise). The run warns with the velocity, the
# limit and the deltaT that keeps it, and goes on (it stops at 0.4); the
# tutorial's 1 cm/s run stays below the guard and says nothing.
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2"
short_case 3e-5
rbcLbmFoam > log.slow 2>&1 || { tail -20 log.slow; exit 1; }
if grep -q "above maxLatticeVelocity" log.slow; then
    grep -m1 "above maxLatticeVelocity" log.slow; echo "warned at 1 cm/s"; exit 1
fi
grep "^Largest lattice velocity" log.slow \
    || { echo "no largest lattice velocity in the log"; exit 1; }
sed -i 's/uniform (0.01 0 0)/uniform (0.9 0 0)/' 0/U
grep -q "uniform (0.9 0 0)" 0/U || { echo "inlet not set"; exit 1; }
rbcLbmFoam > log.fast 2>&1 || { tail -20 log.fast; echo "the run stopped"; exit 1; }
grep -q "lattice velocity 0.09 (limit 0.1)" log.fast \
    || { echo "the input check did not see 0.09"; exit 1; }
grep -Eq "the flow reaches lattice velocity 0\.[12][0-9]* .*above maxLatticeVelocity 0\.1 .*deltaT < [0-9.e-]+ s" log.fast \
    || { tail -30 log.fast; echo "no warning of the flow above the guard"; exit 1; }
grep -m1 "the flow reaches lattice velocity" log.fast
echo "velocityGuard: the developing flow is checked against maxLatticeVelocity"
