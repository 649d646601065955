#!/bin/bash
# gapStudyBadInput.sh <tutorials dir> <work dir>: rbcGapStudy stops with a
# fatal error naming the problem, not a Python traceback, and runs nothing,
# on: a template that is not a case, an option without its value, and a
# study dictionary that does not parse
source "$(dirname "$0")/caseCopy.sh" || exit 1
tut=$1; work=$2
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
check() {   # name, expected message, command...
    local name=$1 expect=$2; shift 2
    "$@" > "log.$name" 2>&1
    local status=$?
    cat "log.$name"
    [ $status -eq 1 ] || { echo "$name: exit status $status, expected 1"; exit 1; }
    grep -q "rbcGapStudy FATAL ERROR: $expect" "log.$name" \
        || { echo "$name: message '$expect' not found"; exit 1; }
    ! grep -q Traceback "log.$name" || { echo "$name: a traceback"; exit 1; }
}
mkdir -p notACase/system
cp "$tut/ctcFilter/system/gapStudyDict" notACase/system/
check notACase "the template .*notACase is not a case: 0, constant, system/controlDict missing" \
    rbcGapStudy -case notACase -parallel 1
[ ! -d notACase/gapStudy/runs/RBC_2 ] || { echo "notACase: runs were started"; exit 1; }
check noValue "option '-case' requires an argument" rbcGapStudy -case
cp -r "$tut/rbcConstriction" unparsable
cp "$tut/ctcFilter/system/gapStudyDict" unparsable/system/
echo "garbage {{{ ;" >> unparsable/system/gapStudyDict
check unparsable "cannot read .*unparsable/system/gapStudyDict" rbcGapStudy -case unparsable
# a type that no run could place: refused before any run (it had counted
# as blocked, and the study printed a design window)
cp -r "$tut/rbcConstriction" unknownType
cp "$tut/ctcFilter/system/gapStudyDict" unknownType/system/
foamDictionary -entry types -set "(RBC CTCC)" unknownType/system/gapStudyDict > /dev/null
check unknownType "types in .*gapStudyDict: cell type CTCC not found in .*unknownType/constant/cellTypes nor in the library" \
    rbcGapStudy -case unknownType
[ ! -d unknownType/gapStudy/runs/RBC_2 ] || { echo "unknownType: runs were started"; exit 1; }
cp -r unknownType misspelt
foamDictionary -entry types -set "(RBC CTC)" misspelt/system/gapStudyDict > /dev/null
foamDictionary -entry resoluton -add 0.5 misspelt/system/gapStudyDict > /dev/null
check misspelt "unknown entry 'resoluton' in .*gapStudyDict (did you mean 'resolution'?)" \
    rbcGapStudy -case misspelt
cp -r unknownType negativeValues
foamDictionary -entry types -set "(RBC CTC)" negativeValues/system/gapStudyDict > /dev/null
foamDictionary -entry endTime -set -1 negativeValues/system/gapStudyDict > /dev/null
check endTimeNegative "endTime in .*gapStudyDict must be > 0 (s), got -1" \
    rbcGapStudy -case negativeValues
foamDictionary -entry endTime -set 0.006 negativeValues/system/gapStudyDict > /dev/null
foamDictionary -entry gapStep -set -1 negativeValues/system/gapStudyDict > /dev/null
check gapStepNegative "gapStep in .*gapStudyDict must be >= 0" rbcGapStudy -case negativeValues
foamDictionary -entry gapStep -set 1 negativeValues/system/gapStudyDict > /dev/null
# a rotation for a type not studied (misspelt): the cell had met the gap unrotated
foamDictionary -entry rotation -set "{ RBc (90 0 0); }" negativeValues/system/gapStudyDict > /dev/null
check rotationType "rotation/RBc in .*gapStudyDict: RBc is not one of the types (RBC CTC); did you mean 'RBC'?" \
    rbcGapStudy -case negativeValues
foamDictionary -entry rotation -set "{ RBC (90 0 0); }" negativeValues/system/gapStudyDict > /dev/null
# a number with its unit: the message had been Python's, naming no entry
foamDictionary -entry resolution -set "0.25um" negativeValues/system/gapStudyDict > /dev/null
check unitInNumber "resolution in .*gapStudyDict: '0.25 um' is not a number" rbcGapStudy -case negativeValues
foamDictionary -entry resolution -set 0.25 negativeValues/system/gapStudyDict > /dev/null
foamDictionary -entry position -set "(10e-6 10e-6)" negativeValues/system/gapStudyDict > /dev/null
check positionTwo "position in .*gapStudyDict must be a point (x y z) in m" rbcGapStudy -case negativeValues
foamDictionary -entry position -set "(10e-6 10e-6 10e-6)" negativeValues/system/gapStudyDict > /dev/null
# an entry the solver needs missing from the study's passage: one fatal
# error naming gapStudyDict, from a dry run of the first run's case (every
# run had failed in turn, naming its generated cellProperties)
cp -r negativeValues noBlockedTime
foamDictionary -entry passage/blockedTime -remove noBlockedTime/system/gapStudyDict > /dev/null
check noBlockedTime "the runs of .*gapStudyDict fail rbcLbmFoam's checks" \
    rbcGapStudy -case noBlockedTime -parallel 1
grep -q "blockedTime" log.noBlockedTime || { echo "noBlockedTime: the entry not named"; exit 1; }
[ -z "$(ls noBlockedTime/gapStudy/runs 2>/dev/null)" ] || { echo "noBlockedTime: runs were made"; exit 1; }
# a studied type without wall contact: its cells went through the walls,
# and a 15 um CTC had "passed" a 2 um gap (status 0)
cp -r negativeValues noWallContact
foamDictionary -entry contact/walls/CTC -remove noWallContact/system/gapStudyDict > /dev/null
check noWallContact "contact/walls in .*gapStudyDict has no entry for CTC: its cells would get no wall repulsion" \
    rbcGapStudy -case noWallContact -parallel 1
[ -z "$(ls noWallContact/gapStudy/runs 2>/dev/null)" ] || { echo "noWallContact: runs were made"; exit 1; }
# a cell with a nucleus inside (CTC+nucleus): nothing but the pair
# repulsion of the two keeps the nucleus in, and the walls' keeps it out
# of them once pressed through the membrane; both are asked for, and the
# inner type must exist as any type must
# (the tutorial's dictionary has both: they are taken out, then put back
# one by one)
cp -r negativeValues nucleus
foamDictionary -entry contact/cells -remove nucleus/system/gapStudyDict > /dev/null
foamDictionary -entry types -set "(RBC CTC+nucleus)" nucleus/system/gapStudyDict > /dev/null
foamDictionary -entry contact/walls/nucleus -set "{ strength 1e-12; cutoff 0.5e-6; exponent 2; }" \
    nucleus/system/gapStudyDict > /dev/null
[ -z "$(foamDictionary -entry contact/cells nucleus/system/gapStudyDict 2>/dev/null)" ] \
    || { echo "nucleus: contact/cells still there"; exit 1; }
check nucleusNoPair "types in .*gapStudyDict: CTC+nucleus places a nucleus inside each CTC, but contact/cells has no pair of the two" \
    rbcGapStudy -case nucleus -parallel 1
foamDictionary -entry contact/cells -set "{ CTC_nucleus { types (CTC nucleus); strength 1e-11; cutoff 1.5e-6; exponent 2; } }" \
    nucleus/system/gapStudyDict > /dev/null
foamDictionary -entry contact/walls/nucleus -remove nucleus/system/gapStudyDict > /dev/null
check nucleusNoWalls "contact/walls in .*gapStudyDict has no entry for nucleus" \
    rbcGapStudy -case nucleus -parallel 1
foamDictionary -entry types -set "(RBC CTC+nucleas)" nucleus/system/gapStudyDict > /dev/null
check nucleusUnknown "types in .*gapStudyDict: cell type nucleas not found" \
    rbcGapStudy -case nucleus -parallel 1
foamDictionary -entry types -set "(RBC CTC+nucleus+nucleus)" nucleus/system/gapStudyDict > /dev/null
check nucleusTwo "types in .*gapStudyDict: CTC+nucleus+nucleus places more than one object inside a cell" \
    rbcGapStudy -case nucleus -parallel 1
[ -z "$(ls nucleus/gapStudy/runs 2>/dev/null)" ] || { echo "nucleus: runs were made"; exit 1; }
foamDictionary -entry reportInterval -add 0 negativeValues/system/gapStudyDict > /dev/null
check reportIntervalZero "reportInterval in .*gapStudyDict must be > 0 and at most 1e6 (s between progress lines), got 0" \
    rbcGapStudy -case negativeValues
foamDictionary -entry reportInterval -remove negativeValues/system/gapStudyDict > /dev/null
# a drive of 0 or below: -5e-3 had run every case with the flow reversed,
# 0 had ended with status 0 and "no window found"
foamDictionary -entry drive -set "{ type velocity; value -5e-3; }" negativeValues/system/gapStudyDict > /dev/null
check driveNegative "drive/value -0.005 in .*gapStudyDict must be > 0 (the velocity along flowDirection" \
    rbcGapStudy -case negativeValues
[ -z "$(ls negativeValues/gapStudy/runs 2>/dev/null)" ] || { echo "driveNegative: runs were made"; exit 1; }
foamDictionary -entry drive -set "{ type flowRate; value 0; }" negativeValues/system/gapStudyDict > /dev/null
check driveZero "drive/value 0.0 in .*gapStudyDict must be > 0 (the flowRate" \
    rbcGapStudy -case negativeValues
foamDictionary -entry drive -set "{ type velocity; value 5e-3; }" negativeValues/system/gapStudyDict > /dev/null
# parallel -1 had been taken as 0 (one run per core) without a word
check parallelNegative "-parallel -1 must be >= 0" rbcGapStudy -case negativeValues -parallel -1
foamDictionary -entry parallel -set -2 negativeValues/system/gapStudyDict > /dev/null
check parallelNegativeEntry "parallel -2 in .*gapStudyDict must be >= 0" rbcGapStudy -case negativeValues
# every run failing (the mesh command): the report says so and the status
# is 1, the design window undecided (runs that failed had counted as
# blocked, and then it had read "none found", as if no gap worked)
cp -r negativeValues failingRuns
foamDictionary -entry gapStep -set 1 failingRuns/system/gapStudyDict > /dev/null
foamDictionary -entry meshCommand -set '"./noSuchScript $gap"' failingRuns/system/gapStudyDict > /dev/null
rbcGapStudy -case failingRuns -parallel 1 > log.failingRuns 2>&1
status=$?
cat log.failingRuns
[ $status -eq 1 ] || { echo "failingRuns: exit status $status, expected 1"; exit 1; }
grep -q "design window: undecided: the critical gaps of RBC (failed at the largest gap 14 um: .*) and CTC (failed at .*) are not bracketed" log.failingRuns || { echo "failingRuns: a design window"; exit 1; }
grep -q "4 run(s) failed" log.failingRuns || { echo "failingRuns: the failed runs not reported"; exit 1; }
# the mesh command's own words in the reason (they had been in its log only)
grep -q "failed (status 127; see .*log.meshCommand): .*noSuchScript" log.failingRuns \
    || { echo "failingRuns: the mesh command's reason not given"; exit 1; }
! grep -q Traceback log.failingRuns || { echo "failingRuns: a traceback"; exit 1; }
echo "gapStudyBadInput: passed"
