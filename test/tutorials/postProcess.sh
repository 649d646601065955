#!/bin/bash
# postProcess.sh <channel case> <work dir>: wallShearStress, which needs
# the laminar model of constant/turbulenceProperties, as a function object
# of the run (the solver registers the model, lbmLaminar: it had stopped
# with "Unable to find turbulence model") and by rbcLbmFoam -postProcess,
# which runs function objects on the written times as pimpleFoam
# -postProcess does (it had answered "Invalid option"). In the developed
# channel (mean 1 cm/s, 16 x 16 um square, nu 1.5e-6 m2/s) the mean wall
# shear over the middle half (12-36 um) is that of a square duct,
# f Re = 56.91 (White's series): tau/rho = 56.91 nu U/(8 a) = 6.67e-3
# m2/s2, within 8%: OpenFOAM's wall gradient takes the first cell centre,
# half a cell from the wall, which on a parabola reads d/a = 3% low, more
# near the corners (measured -6.2%); the run's pressure drop is 0.3% from
# the developed duct's (README). The two agree face by face within 1e-6
# of the largest shear (3.4e-8 measured): the run's from the fields in
# memory, -postProcess's from U as written (writePrecision 8 in the case,
# whose rounding of 5e-9 the gradient magnifies by the cell's U over its
# difference to the wall's, about 10). With writePhi yes the written
# phi serves OpenFOAM's own postProcess (flowRatePatch): the outlet's flux
# within 1e-4 of the inlet's (2e-5 measured: the flow still developing)
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2"
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing pimpleFoam log.*
foamDictionary -entry writeInterval -set 6e-4 system/controlDict > /dev/null
cat >> system/controlDict <<'FO'
functions
{
    wallShear
    {
        type            wallShearStress;
        libs            (fieldFunctionObjects);
        patches         (walls);
        writeControl    writeTime;
    }
}
FO
foamDictionary -entry writePhi -add yes constant/lbmProperties > /dev/null
run_case || exit 1
grep -q "Selecting laminar stress model Stokes" log.rbcLbmFoam \
    || { echo "the run registered no laminar model"; exit 1; }
[ -f 0.0006/wallShearStress ] || { echo "the run's function object wrote no 0.0006/wallShearStress"; exit 1; }
mv 0.0006/wallShearStress wallShearStress.run
foamDictionary -remove -entry functions system/controlDict > /dev/null
rbcLbmFoam -postProcess -func wallShearStress -latestTime > log.postProcess 2>&1 \
    || { tail -20 log.postProcess; echo "rbcLbmFoam -postProcess failed"; exit 1; }
grep -q "pimpleFoam -postProcess" log.postProcess || { echo "not pimpleFoam's"; exit 1; }
# -dry-run beside it: refused by rbcLbmFoam, with the reason (pimpleFoam
# had answered "Invalid option" with its own usage)
st=0; rbcLbmFoam -postProcess -dry-run > log.dryPost 2>&1 || st=$?
[ $st -eq 1 ] && grep -q "dry-run and -postProcess together" log.dryPost \
    || { cat log.dryPost; echo "-postProcess -dry-run: status $st"; exit 1; }
f=0.0006/wallShearStress
[ -f "$f" ] || { echo "no $f"; exit 1; }
grep "min/max(walls)" log.postProcess
postProcess -func writeCellCentres -latestTime > log.cellCentres 2>&1 \
    || { tail log.cellCentres; echo "writeCellCentres failed"; exit 1; }
python3 - 0.0006/wallShearStress 0.0006/C wallShearStress.run <<'PY' || exit 1
import re, sys
def walls(path):
    s = open(path).read()
    i = s.index("walls", s.index("boundaryField"))
    m = re.search(r"value\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", s[i:])
    n = int(m.group(1))
    body = s[i + m.end():]
    v = re.findall(r"\(([^()]+)\)", body)[:n]
    return [tuple(map(float, x.split())) for x in v]
tau, C = walls(sys.argv[1]), walls(sys.argv[2])
assert len(tau) == len(C) and tau, "wall lists differ"
mid = [t[0] for t, c in zip(tau, C) if 12e-6 < c[0] < 36e-6]
mean = -sum(mid)/len(mid)
ref = 56.91*1.5e-6*0.01/(8*16e-6)
print("mean wall shear over the middle half: %.4e m2/s2 (%d faces), square duct %.4e: %+.1f%%"
      % (mean, len(mid), ref, 100*(mean/ref - 1)))
against = all(t[0] < 0 for t, c in zip(tau, C) if 12e-6 < c[0] < 36e-6)
run = walls(sys.argv[3])
assert len(run) == len(tau), "the run's wall list differs"
scale = max(abs(x) for t in tau for x in t)
diff = max(abs(a - b) for r, t in zip(run, tau) for a, b in zip(r, t))/scale
print("run-time function object against -postProcess: largest difference %.1e of the largest shear" % diff)
sys.exit(0 if against and abs(mean/ref - 1) <= 0.08 and diff <= 1e-6 else 1)
PY
[ -f 0.0006/phi ] || { echo "writePhi yes wrote no 0.0006/phi"; exit 1; }
q() {
    postProcess -func "flowRatePatch(name=$1)" -latestTime > log.flowRate.$1 2>&1 \
        || { tail log.flowRate.$1; exit 1; }
    awk '/sum\('"$1"'\) of phi/ { v = $NF } END { print (v < 0 ? -v : v) }' log.flowRate.$1
}
qi=$(q inlet) && qo=$(q outlet) || { echo "postProcess flowRatePatch failed"; exit 1; }
echo "written phi: flux inlet $qi, outlet $qo m3/s"
awk -v a="$qi" -v b="$qo" 'BEGIN { d = (a - b)/a; if (d < 0) d = -d; exit !(a > 0 && d < 1e-4) }' \
    || { echo "outlet flux from the written phi is not the inlet's"; exit 1; }
echo "postProcess: wallShearStress during the run and by rbcLbmFoam -postProcess; the wall shear is the duct's"
