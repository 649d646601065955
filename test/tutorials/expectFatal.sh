# expectFatal.sh, sourced by the bad-input tests:
#   expect_fatal <test name> <kind> <message regex>
# meshes the case in the current directory (unless meshed is set), runs
# rbcLbmFoam (with the options in solverArgs, if set) and checks that it
# stopped with a fatal error (non-zero status, not a timeout or a signal)
# whose log matches the message
expect_fatal()
{
    local name=$1 kind=$2 expect=$3
    [ -n "${meshed:-}" ] \
        || blockMesh > log.blockMesh 2>&1 || { tail log.blockMesh; exit 1; }
    timeout 120 rbcLbmFoam ${solverArgs:-} > log.rbcLbmFoam 2>&1
    status=$?
    tail -25 log.rbcLbmFoam
    if [ $status -eq 0 ] || [ $status -eq 124 ] || [ $status -gt 128 ]
    then
        echo "$name $kind: expected a fatal error, got exit status $status"
        exit 1
    fi
    if ! grep -Eq "$expect" log.rbcLbmFoam
    then
        echo "$name $kind: message /$expect/ not found"
        exit 1
    fi
}
