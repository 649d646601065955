#!/bin/bash
# storageVariants.sh <channel case> <work dir>: the channel run in AA with
# populations and collision in double (the default) and with 'storage
# single; arithmetic single;' in constant/lbmProperties, 2000 steps (2e-4 s,
# the inlet's start-up ramp and its flow through the channel): the solver
# says which it ran, and the two agree to 1e-4 in velocity (relative L2)
# and pressure drop. Float keeps 7 digits of f - w, and the float
# collision rounds a few times a step (measured here: 4.7e-6 in velocity,
# 3.1e-6 in pressure drop; single storage with double arithmetic, about
# 4e-8); 1e-4 is 20 times the measured differences.
source "$(dirname "$0")/caseCopy.sh" || exit 1
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
for v in double single
do
    ( variant_copy "$src" "$work" $v 2e-4 2e-4
      if [ $v = single ]
      then
          foamDictionary -entry storage -add single constant/lbmProperties > /dev/null
          foamDictionary -entry arithmetic -add single constant/lbmProperties > /dev/null
      fi
      run_case
    ) || exit 1
done
grep -q "double storage, double arithmetic, AA propagation" "$work/double/log.rbcLbmFoam" \
    || { echo "the double run's log does not say double storage and arithmetic"; exit 1; }
grep -q "single storage, single arithmetic, AA propagation" "$work/single/log.rbcLbmFoam" \
    || { echo "the single run's log does not say single storage and arithmetic"; exit 1; }
cd "$work/single" || exit 1
compare_passes ../double 1e-4 1e-4 log.compare \
    "single storage and arithmetic against double" || exit 1
echo "storageVariants: passed"
