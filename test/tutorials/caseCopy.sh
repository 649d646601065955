# caseCopy.sh, sourced by the tutorial tests: the project environment
# (OpenFOAM tools, rbcLbmFoam; also outside ./Alltest), and
#   case_copy <case> <work dir>   a fresh copy of the case, entered
#   tutorials_copy <tutorials dir> <work dir> <case> <sibling...>
#                                 fresh copies of a tutorial and of the
#                                 tutorials it takes files from, side by
#                                 side; the first entered and cleaned
#   variant_copy <case> <work dir> <name> <endTime> [writeInterval]
#                                 a copy <work dir>/<name> of the case
#                                 without results, run to endTime (and
#                                 written every writeInterval), entered
#   short_case <endTime> [writeInterval]
#                                 the case entered without results, to
#                                 run to endTime (written at endTime, or
#                                 every writeInterval), meshed
#   run_case                      blockMesh and rbcLbmFoam in the case
#                                 entered, logged; the log's tail and
#                                 status 1 where either fails
#   compare_passes <ref> <tolU> <tolDp> <log> <what>
#                                 rbcCompareCases against ref within the
#                                 tolerances, logged; status 1 otherwise
[ -n "${RBC_PROJECT_DIR:-}" ] \
    || source "$(dirname "${BASH_SOURCE[0]}")/../../etc/bashrc" || exit 1
case_copy()
{
    rm -rf "$2"; mkdir -p "$(dirname "$2")"; cp -r "$1" "$2"; cd "$2" || exit 1
}
short_case()
{
    rm -rf [0-9]*.[0-9]* [1-9]* postProcessing pimpleFoam log.*
    foamDictionary -entry endTime -set "$1" system/controlDict > /dev/null
    foamDictionary -entry writeInterval -set "${2:-$1}" system/controlDict > /dev/null
    blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; exit 1; }
}
tutorials_copy()
{
    local tut=$1 work=$2 first=$3
    shift 2
    rm -rf "$work"; mkdir -p "$work"
    for c in "$@"; do cp -r "$tut/$c" "$work/" || exit 1; done
    cd "$work/$first" || exit 1
    ./Allclean > /dev/null
}
variant_copy()
{
    cp -r "$1" "$2/$3" && cd "$2/$3" || exit 1
    rm -rf [0-9]*.[0-9]* pimpleFoam log.*
    foamDictionary -entry endTime -set "$4" system/controlDict > /dev/null || exit 1
    if [ -n "${5:-}" ]
    then
        foamDictionary -entry writeInterval -set "$5" system/controlDict > /dev/null || exit 1
    fi
}
compare_passes()   # reference case, tolU, tolDp, log, what is compared
{
    rbcCompareCases -reference "$1" -tolU "$2" -tolDp "$3" > "$4" 2>&1
    local st=$?
    grep -E "relative|PASSED|FAILED|FATAL" "$4"
    [ $st -eq 0 ] && grep -q "PASSED: within tolerances" "$4" \
        || { echo "$5: status $st, not passed"; return 1; }
}
run_case()
{
    blockMesh > log.blockMesh 2>&1 && rbcLbmFoam > log.rbcLbmFoam 2>&1 \
        || { tail -20 log.blockMesh log.rbcLbmFoam; return 1; }
}
