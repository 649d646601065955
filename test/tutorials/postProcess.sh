#!/bin/bash
# postProcess.sh <channel case> <work dir>: rbcLbmFoam -postProcess runs
# function objects on the written times as pimpleFoam -postProcess does
# (it had answered "Invalid option"); wallShearStress, which needs a
# laminar model that the lattice run does not register, among them. In the
# developed channel (mean 1 cm/s, 16 x 16 um square, nu 1.5e-6 m2/s) the
# mean wall shear over the middle half (12-36 um) is that of a square duct,
# f Re = 56.91 (White's series): tau/rho = 56.91 nu U/(8 a) = 6.67e-3
# m2/s2, within 8%: OpenFOAM's wall gradient takes the first cell centre,
# half a cell from the wall, which on a parabola reads d/a = 3% low, more
# near the corners (measured -6.2%); the run's pressure drop is 0.3% from
# the developed duct's (README)
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2"
rm -rf [0-9]*.[0-9]* [1-9]* postProcessing pimpleFoam log.*
foamDictionary -entry writeInterval -set 6e-4 system/controlDict > /dev/null
run_case || exit 1
rbcLbmFoam -postProcess -func wallShearStress -latestTime > log.postProcess 2>&1 \
    || { tail -20 log.postProcess; echo "rbcLbmFoam -postProcess failed"; exit 1; }
grep -q "pimpleFoam -postProcess" log.postProcess || { echo "not pimpleFoam's"; exit 1; }
f=0.0006/wallShearStress
[ -f "$f" ] || { echo "no $f"; exit 1; }
grep "min/max(walls)" log.postProcess
postProcess -func writeCellCentres -latestTime > log.cellCentres 2>&1 \
    || { tail log.cellCentres; echo "writeCellCentres failed"; exit 1; }
python3 - 0.0006/wallShearStress 0.0006/C <<'PY' || exit 1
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
sys.exit(0 if against and abs(mean/ref - 1) <= 0.08 else 1)
PY
echo "postProcess: rbcLbmFoam -postProcess runs wallShearStress; the wall shear is the duct's"
