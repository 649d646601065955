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
echo "gapStudyBadInput: passed"
