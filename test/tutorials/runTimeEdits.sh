#!/bin/bash
# runTimeEdits.sh <channel case> <work dir>: edits of system/controlDict
# while rbcLbmFoam runs (runTimeModifiable true, fileModificationSkew 0),
# made once its time loop has started:
#   1. deltaT changed: the lattice's time step is fixed at the start, and
#      OpenFOAM's clock had gone on at the new deltaT (the time labelled
#      2 ms held 1.36 ms of flow); now a fatal error, the last written time
#      kept;
#   2. a probes function object added: the solver had decided at start-up
#      only whether to form U and p every step, so the new probe logged U
#      frozen between writes; now its values move from step to step.
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2"
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing pimpleFoam log.*
foamDictionary -entry runTimeModifiable -set true system/controlDict > /dev/null
foamDictionary -entry OptimisationSwitches -add "{ fileModificationSkew 0; }" \
    system/controlDict > /dev/null
blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; exit 1; }
cp system/controlDict controlDict.orig
# no run left behind, whatever way the script ends
pid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null' EXIT
# live <file> <foamDictionary arguments>: edit a copy and move it in place,
# so that the running solver never reads a half-written file
live() {
    local f=$1; shift
    cp "$f" "$f.edit" && foamDictionary "$@" "$f.edit" > /dev/null && mv "$f.edit" "$f" \
        || { echo "edit of $f failed"; exit 1; }
}
# start <endTime> <log>: rbcLbmFoam in the background, back once its
# time loop runs
start() {
    foamDictionary -entry endTime -set "$1" system/controlDict > /dev/null
    rbcLbmFoam > "$2" 2>&1 &
    pid=$!
    for _ in $(seq 600); do
        grep -q "^Starting time loop" "$2" 2>/dev/null && return 0
        kill -0 $pid 2>/dev/null || break
        sleep 0.1
    done
    tail -20 "$2"; echo "the run did not start"; exit 1
}

# 1. deltaT (1e-7 s) doubled; the run would take a minute or more
start 0.05 log.deltaT
sleep 0.5
live system/controlDict -entry deltaT -set 2e-7
timeout 300 tail --pid=$pid -f /dev/null
wait $pid; status=$?; pid=
[ $status -eq 1 ] || { tail -20 log.deltaT; echo "deltaT edit: status $status, expected 1"; exit 1; }
grep -q "deltaT changed during the run, from 1e-07 to 2e-07 s" log.deltaT \
    || { tail -20 log.deltaT; echo "deltaT edit: no fatal error naming it"; exit 1; }
grep -q "restart from it (startFrom latestTime) with the new deltaT" log.deltaT \
    || { echo "deltaT edit: no advice"; exit 1; }
echo "deltaT edit: $(grep -m1 'deltaT changed' log.deltaT)"

# 1b. nu, lbmProperties and turbulenceProperties edited: the lattice took
# them at the start (and OpenFOAM had re-read them without a word): a
# warning for each, once, and the run goes on with its values
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing
cp controlDict.orig system/controlDict
cp constant/transportProperties transportProperties.orig
cp constant/lbmProperties lbmProperties.orig
cp constant/turbulenceProperties turbulenceProperties.orig
start 2e-3 log.constant
sleep 0.2
live constant/transportProperties -entry nu -set "[0 2 -1 0 0 0 0] 3e-6"
live constant/lbmProperties -entry collisionModel -set BGK
# (the laminar model's dictionary, which OpenFOAM would re-read: it had
# stopped the run, its Stokes model asking for a 'laminar' sub-dictionary)
live constant/turbulenceProperties -entry simulationType -set RAS
wait $pid || { tail -20 log.constant; echo "the run with edited constants failed"; exit 1; }
pid=
cp transportProperties.orig constant/transportProperties
cp lbmProperties.orig constant/lbmProperties
cp turbulenceProperties.orig constant/turbulenceProperties
for f in transportProperties lbmProperties turbulenceProperties; do
    [ "$(grep -c "constant/$f\" changed during the run" log.constant)" = 1 ] \
        || { grep -A3 "changed during" log.constant; echo "$f: not warned once"; exit 1; }
done
grep -q "the lattice keeps nu = 1.5e-06 m2/s" log.constant || { echo "nu kept not said"; exit 1; }
echo "constant edits: $(grep -c 'changed during the run' log.constant) warnings"

# 2. a probe at the channel's centre, every step, added while it runs
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing
cp controlDict.orig system/controlDict
foamDictionary -entry writeInterval -set 3e-3 system/controlDict > /dev/null
start 3e-3 log.probe
sleep 0.2
live system/controlDict -entry functions -add "{ centre { type probes; libs (sampling);
    fields (U); probeLocations ((24e-6 8e-6 8e-6)); writeControl timeStep;
    writeInterval 1; } }"
wait $pid || { tail -20 log.probe; echo "probe run failed"; exit 1; }
pid=
grep -q "Function objects act between write times" log.probe \
    || { echo "the function object added was not seen"; exit 1; }
f=$(ls postProcessing/centre/*/U 2>/dev/null | head -1)
[ -n "$f" ] || { echo "no probe output"; exit 1; }
# the run writes only at its end: fields formed at write times alone hold
# 0/U's internal field, (0 0 0), at every sample; formed every step, the
# probed centre moves at about 2 cm/s in every sample but the first (taken
# in the step the function object came, before the solver saw it)
awk '!/^#/ { gsub(/[()]/, ""); n++; if ($2 + 0 <= 0) zero++ }
     END { printf "probe: %d samples, %d without the flow\n", n, zero
           exit !(n >= 200 && zero <= 1) }' "$f" \
    || { echo "the probe added at run time logged frozen fields"; exit 1; }
echo "runTimeEdits: deltaT change refused, a function object added at run time sees the fields of its steps"
