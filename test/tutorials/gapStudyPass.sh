#!/bin/bash
# gapStudyPass.sh <rbcConstriction dir> <work dir>: a study whose window
# must pass two types. Red and white cells must both get through a filter
# that holds tumour cells back (white cells that stay would clog it); with
# 'pass (RBC WBC)' the window is the gaps above both their critical gaps
# and below the CTC's. Two 6 um posts across an 18 um channel (makeMesh
# -posts 2 -centre), the library's RBC, WBC (10 um) and CTC (15 um) at
# 5 mm/s, spacings 4 to 12 um at a resolution of 4 um. Measured: the RBC
# passes 4 um, the WBC is blocked at 4 and passes 8, the CTC is blocked at
# 8 and passes 12: the window is 8 um, set from below by the WBC. Without
# 'pass' the WBC is one of the types to block, and the same runs (resumed,
# none run again) give the window 4 um, set by the WBC's blocked 4 um.
# 'pass' with a type not studied, or empty, is a fatal error; 'pass'
# listing every type leaves no window.
source "$(dirname "$0")/caseCopy.sh" || exit 1
set -e
src=$1; work=$2
case_copy "$src" "$work"
./Allclean > /dev/null
rm -rf constant/cellTypes
study() {   # study <pass entry>
    cat > system/gapStudyDict <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object gapStudyDict; }
meshCommand   "./makeMesh -posts 2 -centre \$gap 6 18";
gapStep       1;
types         (RBC WBC CTC);
$1
gaps          (4 12);
resolution    4;
position      (12e-6 0 9e-6);
rotation      { RBC (90 0 0); }
passage       { gap (30e-6 36e-6); blockedSpeed 1e-4; blockedTime 5e-4; }
endTime       0.008;
contact
{
    walls
    {
        RBC { strength 1e-12; cutoff 0.5e-6; exponent 2; }
        WBC { strength 1e-12; cutoff 0.5e-6; exponent 2; }
        CTC { strength 1e-12; cutoff 0.5e-6; exponent 2; }
    }
}
drive         { type velocity; value 5e-3; }
parallel      2;
DICT
}
summary() {   # summary <line expected>
    grep -qF "$1" gapStudy/gapStudy.summary \
        || { cat gapStudy/gapStudy.summary; echo "expected: $1"; exit 1; }
}
study "pass (RBC WBC);"
rbcGapStudy > log.pass 2>&1 || { cat log.pass; exit 1; }
cat log.pass
grep -q "rbcGapStudy: types RBC WBC CTC (to pass: RBC WBC)" log.pass || { echo "the types to pass not said"; exit 1; }
summary "critical gap WBC: between 4 um (blocked) and 8 um (passed)"
summary "critical gap CTC: between 8 um (blocked) and 12 um (passed)"
summary "design window: gaps from 8 to 8 um pass RBC WBC and block CTC"
summary "runs that bound the window (in gapStudy/; each with its .foam and membranes.pvd): runs/RBC_4 runs/RBC_8 runs/WBC_4 runs/WBC_8 runs/CTC_8 runs/CTC_12"
# without pass: the WBC to be blocked, the same runs
study ""
rbcGapStudy > log.first 2>&1 || { cat log.first; exit 1; }
grep -q "run again" log.first && { cat log.first; echo "a run was made again without pass"; exit 1; }
summary "design window: gaps from 4 to 4 um pass RBC and block WBC CTC"
# every type to pass: no window, said; the runs stand
study "pass (RBC WBC CTC);"
rbcGapStudy > log.all 2>&1 || { cat log.all; exit 1; }
summary "design window: none (pass lists every type, RBC WBC CTC: a window needs one or more types to block)"
# bad entries: fatal before any run
refused() {   # refused <pass entry> <log> <message regex>
    study "$1"
    local status=0
    rbcGapStudy > "$2" 2>&1 || status=$?
    [ $status = 1 ] && grep -q "$3" "$2" \
        || { cat "$2"; echo "'$1' not refused (status $status)"; exit 1; }
}
refused "pass (RBC BWC);" log.bad "pass in .*gapStudyDict: BWC is not one of the types (RBC WBC CTC); did you mean 'WBC'?"
refused "pass ();" log.empty "pass in .*gapStudyDict is empty"
grep -q "^rbcGapStudy: run " log.bad log.empty && { echo "a run before the fatal error"; exit 1; }
echo "gapStudyPass: window 8 um passing RBC and WBC, blocking CTC; 4 um with the WBC to block"
