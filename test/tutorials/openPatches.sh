#!/bin/bash
# openPatches.sh <channel case> <work dir>: the open-boundary conditions of
# pimpleFoam cases that read the face flux phi (inletOutlet and
# pressureInletOutletVelocity for U, totalPressure for p) at the channel's
# outlet. The lattice condition is the same fixed pressure as with
# zeroGradient U and fixedValue p, totalPressure holding its p0, so the
# runs must give the reference run's interior U and p to the last written
# digit, and the conditions must be evaluated in the written times (finite
# outlet values; these types once stopped the solver at its first write
# with "request for surfaceScalarField phi ... failed").
source "$(dirname "$0")/caseCopy.sh" || exit 1
src=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
p0=0.05     # m2/s2, kinematic, as the case's p
for v in reference inletOutlet pressureInletOutletVelocity
do
    ( variant_copy "$src" "$work" $v 2e-4 1e-4
      if [ $v = reference ]
      then
          foamDictionary -entry boundaryField/outlet -set \
              "{ type fixedValue; value uniform $p0; }" 0/p > /dev/null
      else
          foamDictionary -entry boundaryField/outlet -set \
              "{ type totalPressure; p0 uniform $p0; value uniform 0; }" 0/p > /dev/null
          if [ $v = inletOutlet ]
          then
              foamDictionary -entry boundaryField/outlet -set \
                  "{ type inletOutlet; inletValue uniform (0 0 0); value uniform (0 0 0); }" \
                  0/U > /dev/null
          else
              foamDictionary -entry boundaryField/outlet -set \
                  "{ type pressureInletOutletVelocity; value uniform (0 0 0); }" 0/U > /dev/null
          fi
      fi
      run_case
    ) || exit 1
done
set -e
interior() { sed -n '/^internalField/,/^)/p' "$work/$1/0.0002/$2"; }
for v in inletOutlet pressureInletOutletVelocity
do
    grep -q "p0 held as the static pressure" "$work/$v/log.rbcLbmFoam" \
        || { echo "$v: totalPressure's p0 not reported"; exit 1; }
    for f in U p
    do
        [ -n "$(interior reference $f)" ] || { echo "no interior $f"; exit 1; }
        [ "$(interior reference $f)" = "$(interior $v $f)" ] \
            || { echo "$v: interior $f differs from the reference"; exit 1; }
    done
    for f in U p
    do
        # the outlet's written values (phi's sign decides inflow): finite
        vals=$(sed -n '/^    outlet/,/^    }/p' "$work/$v/0.0002/$f")
        echo "$vals" | grep -q "^value\|value " \
            || { echo "$v: no outlet value written for $f"; exit 1; }
        ! echo "$vals" | grep -qi "nan\|inf" \
            || { echo "$v: outlet $f not finite"; exit 1; }
    done
    echo "$v: interior U and p as the reference, outlet $(sed -n '/^    outlet/,/^    }/p' "$work/$v/0.0002/p" | grep -m1 type | tr -s ' ')"
done
echo "openPatches: passed"
