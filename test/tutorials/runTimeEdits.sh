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
foamDictionary -entry deltaT -set 2e-7 system/controlDict > /dev/null
timeout 300 tail --pid=$pid -f /dev/null
wait $pid; status=$?
[ $status -eq 1 ] || { tail -20 log.deltaT; echo "deltaT edit: status $status, expected 1"; exit 1; }
grep -q "deltaT changed during the run, from 1e-07 to 2e-07 s" log.deltaT \
    || { tail -20 log.deltaT; echo "deltaT edit: no fatal error naming it"; exit 1; }
grep -q "restart from it (startFrom latestTime) with the new deltaT" log.deltaT \
    || { echo "deltaT edit: no advice"; exit 1; }
echo "deltaT edit: $(grep -m1 'deltaT changed' log.deltaT)"

# 1b. nu and lbmProperties edited: OpenFOAM re-reads them, but the lattice
# took them at the start (it had said nothing): a warning for each, once,
# and the run goes on with its values
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing
cp controlDict.orig system/controlDict
cp constant/transportProperties transportProperties.orig
cp constant/lbmProperties lbmProperties.orig
start 2e-3 log.constant
sleep 0.2
foamDictionary -entry nu -set "[0 2 -1 0 0 0 0] 3e-6" constant/transportProperties > /dev/null
foamDictionary -entry collisionModel -set BGK constant/lbmProperties > /dev/null
wait $pid || { tail -20 log.constant; echo "the run with edited constants failed"; exit 1; }
cp transportProperties.orig constant/transportProperties
cp lbmProperties.orig constant/lbmProperties
for f in transportProperties lbmProperties; do
    [ "$(grep -c "constant/$f\" changed during the run" log.constant)" = 1 ] \
        || { grep -A3 "changed during" log.constant; echo "$f: not warned once"; exit 1; }
done
grep -q "the lattice keeps nu = 1.5e-06 m2/s" log.constant || { echo "nu kept not said"; exit 1; }
echo "constant edits: $(grep -c 'changed during the run' log.constant) warnings"

# 2. a probe at the channel's centre, every step, added while it runs
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing
cp controlDict.orig system/controlDict
foamDictionary -entry writeInterval -set 1e-3 system/controlDict > /dev/null
start 3e-3 log.probe
sleep 0.2
foamDictionary -entry functions -add "{ centre { type probes; libs (sampling);
    fields (U); probeLocations ((24e-6 8e-6 8e-6)); writeControl timeStep;
    writeInterval 1; } }" system/controlDict > /dev/null
wait $pid || { tail -20 log.probe; echo "probe run failed"; exit 1; }
grep -q "Function objects act between write times" log.probe \
    || { echo "the function object added was not seen"; exit 1; }
f=$(ls postProcessing/centre/*/U 2>/dev/null | head -1)
[ -n "$f" ] || { echo "no probe output"; exit 1; }
# the first 200 samples after the probe came (between two writes, 1e-3 s
# = 10 000 steps apart): the probed U moves from step to step while the
# flow develops (it had repeated the last write's)
awk '!/^#/ && n < 200 { gsub(/[()]/, ""); n++; if (n > 1 && $2 == u) same++; u = $2 }
     END { printf "probe: %d samples, %d equal to the one before\n", n, same
           exit !(n >= 200 && same < 20) }' "$f" \
    || { echo "the probe added at run time logged frozen fields"; exit 1; }
echo "runTimeEdits: deltaT change refused, a function object added at run time sees the fields of its steps"
