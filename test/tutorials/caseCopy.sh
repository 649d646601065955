# caseCopy.sh, sourced by the tutorial tests: the project environment
# (OpenFOAM tools, rbcLbmFoam; also outside ./Alltest), and
#   case_copy <case> <work dir>   a fresh copy of the case, entered
[ -n "${RBC_PROJECT_DIR:-}" ] \
    || source "$(dirname "${BASH_SOURCE[0]}")/../../etc/bashrc" || exit 1
case_copy()
{
    rm -rf "$2"; mkdir -p "$(dirname "$2")"; cp -r "$1" "$2"; cd "$2" || exit 1
}
