#!/bin/bash
# waitPolicy.sh <case> <work dir>: the waiting threads of rbcLbmFoam spin
# 300 rounds, then sleep, unless the user chose a policy (waitPolicy.H
# executes the program again with GOMP_SPINCOUNT=300: libgomp reads it
# before main). With libgomp's long spin, one busy process beside a
# 2-thread run on 2 cores had made it 2-18 times slower. Checked: the log names the policy
# in force for each way of setting it (and that nothing waits on one
# thread); the program executed again keeps
# its arguments (-case from another directory) and writes the same fields
# as a run under the policy the user gave
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2"
short_case 2e-5
here=$PWD
run() {   # run <log> <env...>: rbcLbmFoam -case from /, on 2 threads
    local log=$1; shift
    rm -rf "$here"/[0-9]*.[0-9]* "$here"/[1-9]*
    (cd / && env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_NUM_THREADS=2 "$@" \
        rbcLbmFoam -case "$here") > "$log" 2>&1 \
        || { tail -20 "$log"; exit 1; }
    grep "^Threads" "$log"
}
expect() { grep -q "$2" "$1" || { echo "$1: expected '$2'"; exit 1; }; }

run log.default
expect log.default "^Threads : 2 (OpenMP, OMP_NUM_THREADS); waiting threads spin 300 rounds, then sleep (GOMP_SPINCOUNT"
cp 2e-05/U U.default
run log.active OMP_WAIT_POLICY=active
expect log.active "waiting threads spin (OMP_WAIT_POLICY=active)"
cmp -s U.default 2e-05/U || { echo "U differs between the wait policies"; exit 1; }
run log.passive OMP_WAIT_POLICY=passive
expect log.passive "waiting threads sleep (OMP_WAIT_POLICY=passive)"
cmp -s U.default 2e-05/U || { echo "U differs between the wait policies"; exit 1; }
run log.spin GOMP_SPINCOUNT=1000
expect log.spin "waiting threads spin 1000 rounds, then sleep (GOMP_SPINCOUNT"
cmp -s U.default 2e-05/U || { echo "U differs between the wait policies"; exit 1; }
# one thread: nothing waits (the log had claimed libgomp's long spin)
rm -rf "$here"/[0-9]*.[0-9]* "$here"/[1-9]*
(cd / && env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_NUM_THREADS=1 rbcLbmFoam -case "$here") > log.one 2>&1 \
    || { tail -20 log.one; exit 1; }
grep "^Threads" log.one
expect log.one "^Threads : 1 (OpenMP, OMP_NUM_THREADS); one thread, so no thread waits for another"
cmp -s U.default 2e-05/U || { echo "U differs between 1 and 2 threads"; exit 1; }
echo "waitPolicy: a short spin by default, the user's policy kept, the same fields"
