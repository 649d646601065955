/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Description
    Whether the run starts later than the case's first time directory (a
    restart, or a run continued from a written time): the files a run
    writes with each time (uniform/cellState, uniform/latticeState) are
    then expected there, and their absence is worth a word.

\*---------------------------------------------------------------------------*/
#ifndef laterThanFirstTime_H
#define laterThanFirstTime_H

#include "Time.H"

namespace Foam
{

inline bool laterThanFirstTime(const Time& runTime)
{
    scalar first = GREAT;
    for (const instant& t : runTime.times())
    {
        if (t.name() != runTime.constant()) first = min(first, t.value());
    }
    return runTime.value() > first + 0.5*runTime.deltaTValue();
}

} // End namespace Foam

#endif
