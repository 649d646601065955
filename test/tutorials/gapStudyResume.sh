#!/bin/bash
# gapStudyResume.sh <tutorials dir> <work dir>: rbcGapStudy takes an
# earlier run's outcome only if the run was made from the same inputs.
# A two-run study (RBC, gaps 10 and 11 um, 0.6 ms each) is run; run again
# as it is, both runs are resumed; after endTime is changed both are run
# again (they had been resumed, their controlDict keeping the old endTime)
# and carry the new endTime; so are they after a change of the template's
# transportProperties, but not after a change of the study's parallel, nor
# after a type file no run uses is added (nor the library's RBC copied
# unchanged); the run's own type changed runs them again. Then SIGTERM during the first run of a study
# of two queued runs (-parallel 1): the study stops within seconds with
# status 1, no solver is left running and the second run is not started
# (the queued runs had been run to their end, and a killed study had left
# its solver running).
source "$(dirname "$0")/caseCopy.sh" || exit 1
tut=$1; work=$2
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
cp -r "$tut/rbcConstriction" template
( cd template && ./Allclean > /dev/null && rm -rf constant/cellTypes )
D=template/system/gapStudyDict
cp "$tut/ctcFilter/system/gapStudyDict" $D
foamDictionary -entry types -set "(RBC)" $D > /dev/null
foamDictionary -entry gaps -set "(10 11)" $D > /dev/null
foamDictionary -entry endTime -set 0.0006 $D > /dev/null
study() { rbcGapStudy -case template -parallel 1 > "log.$1" 2>&1; echo $? > "log.$1.status"; }
study first
grep "run [0-9]" log.first
[ "$(grep -c "run [0-9]: .* ([0-9]* s)$" log.first)" = 2 ] || { cat log.first; echo "first: two runs expected"; exit 1; }
study same
grep "run [0-9]" log.same
[ "$(grep -c "(resumed)" log.same)" = 2 ] || { echo "same inputs: both runs should be resumed"; exit 1; }
foamDictionary -entry endTime -set 0.0007 $D > /dev/null
study changed
grep "run [0-9]" log.changed
[ "$(grep -c "run again: its inputs had changed" log.changed)" = 2 ] \
    || { echo "changed endTime: both runs should be run again"; exit 1; }
for g in 10 11; do
    e=$(foamDictionary -entry endTime -value template/gapStudy/runs/RBC_$g/system/controlDict)
    [ "$e" = 0.0007 ] || { echo "RBC_$g: endTime $e, expected 0.0007"; exit 1; }
done
# a file of the template changed (the plasma's viscosity): run again too;
# an entry of the study that no run is made from (parallel, a comment):
# resumed (the study dictionary had counted as a template file)
foamDictionary -entry nu -set "[0 2 -1 0 0 0 0] 1.3e-6" template/constant/transportProperties > /dev/null
study template
[ "$(grep -c "run again: its inputs had changed" log.template)" = 2 ] \
    || { cat log.template; echo "changed template: both runs should be run again"; exit 1; }
foamDictionary -entry parallel -set 2 $D > /dev/null
echo "// a comment" >> $D
study entry
[ "$(grep -c "(resumed)" log.entry)" = 2 ] || { cat log.entry; echo "parallel and a comment changed: both runs should be resumed"; exit 1; }
# a walls entry for a type no run holds: resumed (the whole contact entry
# had counted for every run, so adding a type to a study ran all the
# others again)
foamDictionary -entry contact/walls/bead -set "{ strength 1e-12; cutoff 5e-07; exponent 2; }" $D > /dev/null
study otherContact
[ "$(grep -c "(resumed)" log.otherContact)" = 2 ] || { cat log.otherContact; echo "another type's contact added: both runs should be resumed"; exit 1; }
! grep -q "walls/CTC" template/gapStudy/runs/RBC_10/log.rbcLbmFoam \
    || { echo "the run's contact lists the CTC it does not hold"; exit 1; }
# a type file in the template that no run uses (a nucleus's, say): resumed
# (every file of constant/cellTypes had counted for every run); the run's
# own type given by the template, with another bending modulus: run again
mkdir -p template/constant/cellTypes
cp "$RBC_PROJECT_DIR/etc/cellTypes/nucleus" template/constant/cellTypes/
study unusedType
[ "$(grep -c "(resumed)" log.unusedType)" = 2 ] || { cat log.unusedType; echo "a type no run uses added: both runs should be resumed"; exit 1; }
cp "$RBC_PROJECT_DIR/etc/cellTypes/RBC" template/constant/cellTypes/
study sameType
[ "$(grep -c "(resumed)" log.sameType)" = 2 ] || { cat log.sameType; echo "the library's RBC copied unchanged: both runs should be resumed"; exit 1; }
# the summary says which file each type came from
grep -q "^cell types: RBC (template constant/cellTypes/RBC)$" template/gapStudy/gapStudy.summary \
    || { cat template/gapStudy/gapStudy.summary; echo "the type's file not named"; exit 1; }
foamDictionary -entry forces/bending/kb -set 0.002 template/constant/cellTypes/RBC > /dev/null
study ownType
[ "$(grep -c "run again: its inputs had changed" log.ownType)" = 2 ] \
    || { cat log.ownType; echo "the run's type changed: both runs should be run again"; exit 1; }
# a study of gaps 9 and 10: the 11 um run stays in runs/, and
# the summary says it is not of this study (it had not been mentioned)
foamDictionary -entry gaps -set "(9 10)" $D > /dev/null
study oneGap || true
grep -q "note: runs/ also holds 1 run(s) not of this study (other gaps or types, kept for a later study): RBC_11" \
    template/gapStudy/gapStudy.summary || { cat template/gapStudy/gapStudy.summary; echo "the earlier run not noted"; exit 1; }
foamDictionary -entry gaps -set "(10 11)" $D > /dev/null
# interrupted: a fresh study (other gaps), SIGTERM once the first solver runs
foamDictionary -entry gaps -set "(12 13)" $D > /dev/null
foamDictionary -entry endTime -set 0.01 $D > /dev/null
rbcGapStudy -case template -parallel 1 > log.term 2>&1 &
pid=$!
for _ in $(seq 300); do
    grep -q "^Starting time loop" template/gapStudy/runs/RBC_12/log.rbcLbmFoam 2>/dev/null && break
    sleep 0.1
done
grep -q "^Starting time loop" template/gapStudy/runs/RBC_12/log.rbcLbmFoam \
    || { kill $pid; echo "the first run did not start"; exit 1; }
t0=$(date +%s)
kill -TERM $pid
wait $pid
st=$?
dt=$(( $(date +%s) - t0 ))
tail -3 log.term
echo "SIGTERM: status $st after $dt s"
[ $st -eq 1 ] && [ $dt -le 15 ] || { echo "expected status 1 within 15 s"; exit 1; }
sleep 1
for p in $(pgrep -x rbcLbmFoam); do
    case "$(readlink /proc/$p/cwd)" in
        "$work"/*) echo "a solver of the study still runs ($p)"; exit 1 ;;
    esac
done
[ ! -d template/gapStudy/runs/RBC_13 ] || { echo "the queued run was started"; exit 1; }
echo "gapStudyResume: outcomes taken only from the same inputs; a stopped study stops its runs"
