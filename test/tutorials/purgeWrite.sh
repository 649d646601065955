#!/bin/bash
# purgeWrite.sh <rbcConstriction dir> <work dir>: with purgeWrite 2 in
# controlDict OpenFOAM keeps the start time and the last 2 written times;
# the membranes (membranes/*.vtp and membranes.pvd, which ParaView reads)
# must follow: they had kept every write. Run to 2 ms, writing every
# 0.5 ms: times 0, 0.0015 and 0.002, and the same three membrane files;
# with timeFormat fixed the files are named as the time directories.
source "$(dirname "$0")/caseCopy.sh" || exit 1
case_copy "$1" "$2"
./Allclean > /dev/null
./makeMesh 4 > log.makeMesh || exit 1
foamDictionary -entry endTime -set 0.002 system/controlDict > /dev/null
foamDictionary -entry writeInterval -set 0.0005 system/controlDict > /dev/null
foamDictionary -entry purgeWrite -set 2 system/controlDict > /dev/null 2>&1 \
    || foamDictionary -entry purgeWrite -add 2 system/controlDict > /dev/null
run_case || exit 1
times=$(foamListTimes -withZero 2>/dev/null | tr '\n' ' ')
files=$(cd membranes && ls membranes_*.vtp | sed 's/membranes_\(.*\)\.vtp/\1/' | sort -g | tr '\n' ' ')
listed=$(sed -n 's/.*timestep="\([^"]*\)".*/\1/p' membranes.pvd | tr '\n' ' ')
echo "time directories: $times; membrane files: $files; membranes.pvd: $listed"
[ "$times" = "0 0.0015 0.002 " ] || { echo "unexpected time directories"; exit 1; }
[ "$files" = "0 0.0015 0.002 " ] || { echo "membrane files not purged with the times"; exit 1; }
[ "$listed" = "0 0.0015 0.002 " ] || { echo "membranes.pvd lists purged times"; exit 1; }
# timeFormat fixed: the membrane files are named as the time directories
# (membranes_0.0015.vtp had stood beside 0.00150)
rm -rf 0.* [1-9]* membranes membranes.pvd postProcessing
foamDictionary -entry timeFormat -set fixed system/controlDict > /dev/null || exit 1
foamDictionary -entry timePrecision -set 5 system/controlDict > /dev/null || exit 1
run_case || exit 1
times=$(foamListTimes -withZero 2>/dev/null | tr '\n' ' ')
files=$(cd membranes && ls membranes_*.vtp | sed 's/membranes_\(.*\)\.vtp/\1/' | sort -g | tr '\n' ' ')
echo "timeFormat fixed: time directories $times; membrane files $files"
# (the start time's file as its directory, 0: it had been membranes_0.00000)
[ "$times" = "0 0.00150 0.00200 " ] && [ "$files" = "$times" ] \
    || { echo "the membrane files are not named as the time directories"; exit 1; }
echo "purgeWrite: the membranes follow the time directories"
