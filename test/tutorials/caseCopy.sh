# caseCopy.sh, sourced by the tutorial tests: the project environment
# (OpenFOAM tools, rbcLbmFoam; also outside ./Alltest), and
#   case_copy <case> <work dir>   a fresh copy of the case, entered
#   tutorials_copy <tutorials dir> <work dir> <case> <sibling...>
#                                 fresh copies of a tutorial and of the
#                                 tutorials it takes files from, side by
#                                 side; the first entered and cleaned
[ -n "${RBC_PROJECT_DIR:-}" ] \
    || source "$(dirname "${BASH_SOURCE[0]}")/../../etc/bashrc" || exit 1
case_copy()
{
    rm -rf "$2"; mkdir -p "$(dirname "$2")"; cp -r "$1" "$2"; cd "$2" || exit 1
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
