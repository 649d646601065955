#!/bin/bash
# restart.sh <tutorial dir> <work dir>: a run restarted from a time
# directory continues with the cells where the earlier run had them.
# On the rbcConstriction case (1 um lattice, the cell moving at about
# 16 um/ms):
#   1. run 0 - 2 ms, writing every 0.5 ms: the reference;
#   2. a copy restarted from 1 ms (startFrom latestTime) to 2 ms; its
#      passage monitor continues the reference's (outcome, times,
#      largest elongation);
# The restarted run starts from the cell as written (centroid at 1 ms
# equal to 1e-12 m: 17 digits are written), and ends within 0.01 um (1%
# of the lattice spacing) of the reference centroid and within 0.5% of its
# extents. It is not bit for bit: the fluid restarts from the equilibrium
# of the written U and p, and the forces are recomputed from it; measured
# 1e-4 um and 1e-4 relative. The cell moves 16 um in the restarted
# millisecond, so a cell placed again from cellProperties fails by far.
#   3. after the cell left through the outlet (full run, 6 ms), a restart
#      from 6 ms places no cell and follows none;
#   4. a restart whose cellProperties gives the cell another type stops
#      with a fatal error naming the state file.
source "$(dirname "$0")/caseCopy.sh" || exit 1
source "$(dirname "$0")/expectFatal.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work/reference"
./Allclean > /dev/null
./makeMesh 4 > log.makeMesh
blockMesh > log.blockMesh 2>&1
foamDictionary -entry endTime -set 0.002 system/controlDict > /dev/null
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -20 log.rbcLbmFoam; exit 1; }
[ -f 0.001/uniform/cellState ] || { echo "no 0.001/uniform/cellState written"; exit 1; }

rm -rf "$work/restarted"
cp -r "$work/reference" "$work/restarted"
cd "$work/restarted"
rm -rf 0.0015 0.002 postProcessing
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -20 log.rbcLbmFoam; exit 1; }
grep -q "Restart: cells from" log.rbcLbmFoam || { echo "the restart did not read the cell state"; exit 1; }

# columns: time cell type cx cy cz vx vy vz volume surface dAlong dAcross1 dAcross2
ref=$work/reference/postProcessing/cells/0/cellStatistics.dat
res=postProcessing/cells/0.001/cellStatistics.dat
line() { awk -v t="$2" '$1 == t' "$1"; }
[ -n "$(line "$ref" 0.001)" ] && [ -n "$(line "$res" 0.002)" ] \
    || { echo "statistics lines missing"; exit 1; }
{ line "$ref" 0.001; line "$res" 0.001; line "$ref" 0.002; line "$res" 0.002; } | awk '
    { for (i = 4; i <= 14; ++i) v[NR, i] = $i }
    END {
        d0 = 0; d1 = 0; e = 0
        for (i = 4; i <= 6; ++i) {
            a = v[2, i] - v[1, i]; d0 += a*a
            b = v[4, i] - v[3, i]; d1 += b*b
        }
        d0 = sqrt(d0); d1 = sqrt(d1)
        for (i = 12; i <= 14; ++i) {
            r = (v[4, i] - v[3, i])/v[3, i]; if (r < 0) r = -r; if (r > e) e = r
        }
        moved = v[3, 4] - v[1, 4]
        printf "restart: start offset %.3g m, end offset %.3g m, extents %.3g relative, moved %.3g m\n", d0, d1, e, moved
        exit !(d0 <= 1e-12 && d1 <= 1e-8 && e <= 5e-3 && moved > 1e-5)
    }' || { echo "the restarted run does not continue the reference"; exit 1; }

# 2b. the passage monitor goes on from the state written with the cells:
# the same outcome, decision time and transit time as the reference, and
# its largest elongation within 1e-4 relative (the restart's 1e-4; it had
# measured the elongation against the shape at the restart, 1.108 against
# 1.398, and the transit from the restart)
out() { foamDictionary -entry "$2" -value "$1" | awk '{ print $1 }'; }
refOut=$work/reference/postProcessing/passage/0/outcome
resOut=postProcessing/passage/0.001/outcome
for k in outcome time transitTime maxElongation; do
    echo "passage $k: reference $(out "$refOut" $k), restarted $(out "$resOut" $k)"
done
[ "$(out "$refOut" outcome)" = passed ] && [ "$(out "$resOut" outcome)" = passed ] \
    && [ "$(out "$refOut" time)" = "$(out "$resOut" time)" ] \
    && [ "$(out "$refOut" transitTime)" = "$(out "$resOut" transitTime)" ] \
    && awk -v a="$(out "$refOut" maxElongation)" -v b="$(out "$resOut" maxElongation)" \
        'BEGIN { d = (a - b)/a; if (d < 0) d = -d; exit !(d <= 1e-4) }' \
    || { echo "the restarted passage monitor does not continue the reference's"; exit 1; }

# 2c. the start time's membrane file is the run before's, as written (the
# restart had rewritten it with the forces recomputed from the restored
# fluid: its largest point force 16 times the run's)
cmp "$work/reference/membranes/membranes_0.001.vtp" membranes/membranes_0.001.vtp \
    || { echo "the restart rewrote the start time's membrane file"; exit 1; }
# every time of the series is its time directory's (the series had given
# 6 digits, below the directory's time where timePrecision is higher)
pvd_times() { sed -n 's/.*timestep="\([^"]*\)".*file="membranes\/membranes_\([^"]*\)\.vtp".*/\1 \2/p' "$1"; }
pvd_times membranes.pvd | awk '{ if ($1 + 0 != $2 + 0) { print "series time " $1 " for " $2; bad = 1 } n++ }
    END { exit !(!bad && n >= 5) }' || { cat membranes.pvd; echo "series times not the directories'"; exit 1; }

# 3. the cell has left: nothing placed, nothing followed
case_copy "$src" "$work/left"
./Allclean > /dev/null
./makeMesh 4 > log.makeMesh
blockMesh > log.blockMesh 2>&1
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -20 log.rbcLbmFoam; exit 1; }
grep -q "left through the outlet" log.rbcLbmFoam || { echo "the cell did not leave"; exit 1; }
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
foamDictionary -entry endTime -set 0.0062 system/controlDict > /dev/null
rbcLbmFoam > log.restart 2>&1 || { tail -20 log.restart; exit 1; }
grep -q "rbc0 is not in .* (it left the domain): not placed" log.restart \
    || { echo "restart after the outlet: the cell was placed again"; exit 1; }
grep -q "^0 cell(s)" log.restart || { echo "restart after the outlet: cells placed"; exit 1; }

# 4. a state for another type
cd "$work/restarted"
rm -rf 0.0015 0.002 processor*
foamDictionary -entry cells/rbc0/type -set CTC constant/cellProperties > /dev/null
set +e
expect_fatal restart typeChanged "rbc0 is of type RBC in .*cellState.* but of type CTC"

# 5. a state with points in a wall beside a fluid node (one of the 8 nodes
# around them fluid), as a run leaves them where its wall monitor (the
# interpolated distance) and the nearest node's flag disagree (at a post's
# corner): the restart warns and runs. Deeper (no fluid node around), the
# state is not of this geometry. The cell of the 1 ms state is moved in z
# so that its lowest point lies 0.3 um, then 1.6 um, beyond the wall at
# z = 0 (1 um lattice, the first fluid node at 0.5 um; the restart had
# refused the first as "written for another geometry")
shifted()   # shifted <depth (m)>: a copy of the reference from 1 ms, entered
{
    rm -rf "$work/wall"; cp -r "$work/reference" "$work/wall"; cd "$work/wall"
    rm -rf 0.0015 0.002 postProcessing
    foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
    foamDictionary -entry endTime -set 0.00102 system/controlDict > /dev/null
    python3 - 0.001/uniform/cellState "$1" <<'PY'
import re, sys
path, depth = sys.argv[1], float(sys.argv[2])
s = open(path).read()
i = s.index("points"); j = s.index("velocities")
num = r"([-+0-9.eE]+)"
pts = re.findall(r"\(" + num + " " + num + " " + num + r"\)", s[i:j])
dz = -depth - min(float(p[2]) for p in pts)
body = re.sub(r"\(" + num + " " + num + " " + num + r"\)",
              lambda m: "(%s %s %.17g)" % (m.group(1), m.group(2), float(m.group(3)) + dz),
              s[i:j])
open(path, "w").write(s[:i] + body + s[j:])
PY
}
shifted 0.3e-6
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -20 log.rbcLbmFoam; echo "restart with points 0.3 um in a wall failed"; exit 1; }
grep -q "points restart in a wall, beside a fluid node" log.rbcLbmFoam \
    || { echo "no warning of the points in the wall"; exit 1; }
grep -m1 "points restart in a wall" log.rbcLbmFoam
shifted 1.6e-6
set +e
expect_fatal restart deepInWall "in a wall with no fluid node among the 8 around them.*written for another geometry"
# 6. an empty state is a fatal error, a missing one a warning (the cells
# placed from cellProperties; both had placed them anew without a word),
# and a cell of the state no longer in cellProperties is warned about
rm -rf "$work/state"; cp -r "$work/reference" "$work/state"; cd "$work/state"
rm -rf 0.0015 0.002 postProcessing
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
foamDictionary -entry endTime -set 0.00102 system/controlDict > /dev/null
cp 0.001/uniform/cellState cellState.orig
: > 0.001/uniform/cellState
meshed=1 expect_fatal restart emptyState "0.001/uniform/cellState.* is there but not an OpenFOAM dictionary"
rm 0.001/uniform/cellState
rbcLbmFoam > log.noState 2>&1 || { tail -20 log.noState; exit 1; }
grep -q "no .*0.001/uniform/cellState.*: the cells are placed as .*cellProperties.* says, at time 0.001" log.noState \
    || { echo "a restart without the cell state did not say so"; exit 1; }
rm -rf 0.00102 postProcessing
mv cellState.orig 0.001/uniform/cellState
sed -i 's/rbc0/rbcA/' constant/cellProperties
rbcLbmFoam > log.renamed 2>&1 || { tail -20 log.renamed; exit 1; }
grep -q "cell rbc0 of .*cellState.* is not in .*cellProperties.*: not restored" log.renamed \
    || { echo "a cell of the state missing from cellProperties was dropped silently"; exit 1; }
# 7. a point faster than the run's stop speed (0.4 lattice spacings per
# step) is not of a run that went on: refused, naming the state (1e5 m/s
# had been taken and thrown the point out of the lattice in the first
# step, the message not naming the state)
rm -rf "$work/fast"; cp -r "$work/reference" "$work/fast"; cd "$work/fast"
rm -rf 0.0015 0.002 postProcessing
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
python3 - 0.001/uniform/cellState <<'PY' || exit 1
import sys
p = sys.argv[1]
s = open(p).read()
i = s.index("velocities")
j = s.index("(", s.index("(", i) + 1)       # the first velocity
k = s.index(")", j)
open(p, "w").write(s[:j] + "(100000 0 0" + s[k:])
PY
meshed=1 expect_fatal restart pointTooFast "velocity \\(100000 0 0\\) m/s of point 0 in .*cellState.* lattice spacings per step, above the 0.4"
# 8. the series at a time precision above 6 (deltaT 1.2345678e-7 s,
# timePrecision 8): each time in membranes.pvd is its directory's
# (0.00024691356 had been listed as 0.000246914, and ParaView had shown
# the next write's membrane beside the flow); then a restart from the
# first write to the second keeps the third's entry, whose directory and
# file remain (it had been dropped: ParaView showed the later flow beside
# a frozen membrane)
rm -rf "$work/precision"; cp -r "$work/reference" "$work/precision"; cd "$work/precision"
rm -rf 0.* postProcessing membranes membranes.pvd
foamDictionary -entry writeControl -set timeStep system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 1000 system/controlDict > /dev/null
foamDictionary -entry timePrecision -set 8 system/controlDict > /dev/null
# (by sed, after foamDictionary, which writes every number to 6 digits)
sed -i 's/^deltaT .*/deltaT 1.2345678e-07;/; s/^endTime .*/endTime 0.00037037034;/' system/controlDict
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -20 log.rbcLbmFoam; exit 1; }
times=$(foamListTimes 2>/dev/null | tr '\n' ' ')
echo "precision: times $times"
[ "$(echo $times | wc -w)" = 3 ] && echo "$times" | grep -q "^0.00012345678 " \
    || { echo "expected 3 written times, the first 0.00012345678"; exit 1; }
pvd_times membranes.pvd | awk '{ if ($1 != $2) { print "series time " $1 " for " $2; bad = 1 } n++ }
    END { exit !(!bad && n == 4) }' || { cat membranes.pvd; echo "series times not the directories' names"; exit 1; }
first=$(echo $times | awk '{ print $1 }'); second=$(echo $times | awk '{ print $2 }'); third=$(echo $times | awk '{ print $3 }')
sed -i "s/^startFrom .*/startFrom startTime;/; s/^startTime .*/startTime $first;/; s/^endTime .*/endTime $second;/" \
    system/controlDict
grep -q "^deltaT 1.2345678e-07;" system/controlDict || { echo "deltaT changed"; exit 1; }
rbcLbmFoam > log.restart 2>&1 || { tail -20 log.restart; exit 1; }
grep -q "timestep=\"$third\".*membranes_$third.vtp" membranes.pvd \
    || { cat membranes.pvd; echo "the later time's entry dropped by a restart from an earlier time"; exit 1; }
[ "$(pvd_times membranes.pvd | wc -l)" = 4 ] || { cat membranes.pvd; echo "the series is not 0 and the three times"; exit 1; }

# 9. ids kept over a restart: of two cells, the first (a) gone from the
# state (as one that left through the outlet), the other (rbc0) stays
# cell 1 (it had become cell 0 in the files after the restart, a
# ParaView threshold on cellId losing it), and the statistics name the ids
rm -rf "$work/ids"; cp -r "$work/reference" "$work/ids"; cd "$work/ids"
rm -rf 0.* postProcessing membranes membranes.pvd
python3 - constant/cellProperties <<'PY' || exit 1
import sys
p = sys.argv[1]
s = open(p).read()
i = s.index("rbc0")
s = s[:i] + "a { type RBC; position (40e-6 6e-6 5e-6); rotation (90 0 0); }\n    " + s[i:]
open(p, "w").write(s)
PY
foamDictionary -entry contact/cells -add "{ rr { types (RBC RBC); strength 1e-12; cutoff 0.8e-6; } }" \
    constant/cellProperties > /dev/null
foamDictionary -entry endTime -set 0.0005 system/controlDict > /dev/null
rbcLbmFoam > log.rbcLbmFoam 2>&1 || { tail -20 log.rbcLbmFoam; exit 1; }
grep -q "^# cells (id = cellProperties name): 0 = a 1 = rbc0$" postProcessing/cells/0/cellStatistics.dat \
    || { head -2 postProcessing/cells/0/cellStatistics.dat; echo "the ids not named"; exit 1; }
foamDictionary -entry cells/a -remove 0.0005/uniform/cellState > /dev/null
foamDictionary -entry startFrom -set latestTime system/controlDict > /dev/null
foamDictionary -entry endTime -set 0.001 system/controlDict > /dev/null
rbcLbmFoam > log.restart 2>&1 || { tail -20 log.restart; exit 1; }
grep -q "^# cells (id = cellProperties name): 1 = rbc0$" postProcessing/cells/0.0005/cellStatistics.dat \
    || { head -2 postProcessing/cells/0.0005/cellStatistics.dat; echo "rbc0's id changed at the restart"; exit 1; }
awk '!/^#/ && $2 != 1 { bad = 1 } END { exit bad }' postProcessing/cells/0.0005/cellStatistics.dat \
    || { echo "a statistics line of another id than 1"; exit 1; }
[ "$(foamDictionary -entry cells/rbc0/id -value 0.001/uniform/cellState)" = 1 ] \
    && [ "$(foamDictionary -entry nextId -value 0.001/uniform/cellState)" = 2 ] \
    || { echo "the state's ids not kept"; exit 1; }
echo "restart: continues the run, skips cells that left, refuses another type, takes points a run left in a wall, says what it does without a state, refuses a point too fast, keeps the start time's membranes, the series' times and later entries, and the cells' ids"
