#!/bin/bash
# functionObjects.sh <case> <work dir>: a function object of controlDict
# that acts between write times (fieldMinMax every 500 steps, the case
# written every 1000) reads U and p as they are at its own steps: they had
# been formed at write times only, so it logged the initial fields before
# the first write and repeated each write's state after it
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2"
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing pimpleFoam log.*
foamDictionary -entry endTime -set 2e-4 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 1e-4 system/controlDict > /dev/null
cat >> system/controlDict <<'FO'
functions
{
    minMax
    {
        type            fieldMinMax;
        libs            (fieldFunctionObjects);
        fields          (p);
        executeControl  timeStep;
        executeInterval 500;
        writeControl    timeStep;
        writeInterval   500;
    }
    // the outlet's flux at write times, from phi and from U's patch values
    phiOut
    {
        type            surfaceFieldValue;
        libs            (fieldFunctionObjects);
        regionType      patch;
        name            outlet;
        operation       sum;
        fields          (phi);
        writeFields     false;
        executeControl  writeTime;
        writeControl    writeTime;
    }
    uOut
    {
        $phiOut;
        operation       areaNormalIntegrate;
        fields          (U);
    }
}
FO
run_case || exit 1
grep -q "Function objects act between write times" log.rbcLbmFoam \
    || { echo "no note on the per-step fields"; exit 1; }
# formed only at the steps where minMax acts between writes (500 and 1500
# of 2000; every step before, 1998)
grep -q "U and p formed for function objects at 2 steps between write times" \
    log.rbcLbmFoam || { echo "the fields were not formed at 2 steps only"; \
    grep "formed for function" log.rbcLbmFoam; exit 1; }
# phi of the written times holds U's corrected patch values: the outlet's
# sum(phi) equals its integral of U.Sf to rounding (1e-12 relative); phi
# had been formed before U's patches were corrected and so held the flux
# of the write before (0 at the first write)
phiDat=postProcessing/phiOut/0/surfaceFieldValue.dat
uDat=postProcessing/uOut/0/surfaceFieldValue.dat
[ -f "$phiDat" ] && [ -f "$uDat" ] || { echo "no $phiDat or $uDat"; exit 1; }
paste <(grep -v '^#' "$phiDat") <(grep -v '^#' "$uDat") | awk '
    { n++; d = $2 - $4; if (d < 0) d = -d; s = $4 < 0 ? -$4 : $4
      print "outlet flux at " $1 " s: phi " $2 ", U.Sf " $4
      if (!(s > 0) || d > 1e-12*s) bad = 1 }
    END { if (n != 2 || bad) { print "phi is not the flux of U (" n " rows)"; exit 1 } }' \
    || exit 1
dat=postProcessing/minMax/0/fieldMinMax.dat
[ -f "$dat" ] || { echo "no $dat"; exit 1; }
# the largest p at 5e-5, 1e-4, 1.5e-4, 2e-4 s (the inlet's, as the flow
# settles from rest: it falls by about 1e-4 relative a half-write)
awk -F'\t' '$2 ~ /^p/ { print $1, $5 }' "$dat" > pmax.txt
cat pmax.txt
awk '{ t[NR] = $1; p[NR] = $2 }
     END {
         if (NR != 4) { print "expected 4 samples, got " NR; exit 1 }
         if (!(p[1] > 0)) { print "p at " t[1] " s is the initial field (" p[1] ")"; exit 1 }
         for (i = 2; i <= 4; ++i)
             if (p[i] == p[i - 1]) { print "p at " t[i] " s repeats " t[i - 1] " s"; exit 1 }
         print "functionObjects: the fields are those of each sample time"
     }' pmax.txt
# A function object acting onEnd, where endTime (2.5e-4 s) is no write
# time, reads that step's fields: they had been those of the last
# formation (the initial fields with no other function object)
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing log.*
foamDictionary -entry endTime -set 2.5e-4 system/controlDict > /dev/null
foamDictionary -remove -entry functions system/controlDict > /dev/null
cat >> system/controlDict <<'FO'
functions
{
    minMaxEnd
    {
        type            fieldMinMax;
        libs            (fieldFunctionObjects);
        fields          (p);
        executeControl  onEnd;
        writeControl    onEnd;
    }
}
FO
run_case || exit 1
dat=postProcessing/minMaxEnd/0/fieldMinMax.dat
[ -f "$dat" ] || { echo "no $dat"; exit 1; }
awk -F'\t' '$2 ~ /^p/ { print $1, $5 }' "$dat" > pend.txt
cat pend.txt
awk -v p2="$(awk '$1 == "0.0002" { print $2 }' pmax.txt)" '
     { n++; t = $1; p = $2 }
     END {
         if (n != 1 || t != "0.00025") { print "expected one sample at 0.00025, got " n; exit 1 }
         if (!(p > 0) || p == p2) { print "p at endTime is the initial or an earlier field (" p ")"; exit 1 }
         print "functionObjects: onEnd reads the fields of endTime"
     }' pend.txt
