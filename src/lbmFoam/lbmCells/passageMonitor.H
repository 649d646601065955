/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Class
    Foam::passageMonitor

Description
    Follows one cell through a gap and decides the outcome of the passage,
    the primitive of a gap study (lbmCells holds one per followed cell):
    - passed: the centroid leaves the gap region (beyond its far end along
      the flow direction) within the run;
    - blocked: the cell's leading point has come within its wall
      contact's cutoff of the gap entrance (setReach) and
      the centroid moves slower than blockedSpeed (along the flow) for
      blockedTime without the centroid leaving the gap region;
    - inconclusive: the run ends first (the reason says where the cell is
      and how fast it moves), or the cell was removed before an outcome.
    It also measures the transit time (centroid from the gap entrance to
    its exit) and the largest elongation (extent along the flow over the
    extent at the start). Once decided it can stop the run (stopAtOutcome,
    default yes), so that a study spends no time after the answer.

    Written: postProcessing/passage/<startTime>/passage.dat (time,
    centroid and leading point along the flow, speed, elongation; every
    statisticsInterval) and postProcessing/passage/<startTime>/outcome, a
    dictionary (foamDictionary -entry outcome -value ... reads it). With
    several cells followed (cells (...)) each has these files in
    postProcessing/passage/<startTime>/<cell>/, and the folder above holds
    the table of all outcomes, outcomes.dat.

Usage
    constant/cellProperties:
    \verbatim
    passage
    {
        cell            rbc0;           // the cell followed, or
        // cells        (rbc0 rbc1 ctc0);   // several (the run stops once
                                        // all are decided)
        gap             (20e-6 30e-6);  // gap region along flowDirection (m)
        blockedSpeed    2.5e-5;         // m/s, centroid along the flow
        blockedTime     5e-4;           // s below blockedSpeed: blocked
        stopAtOutcome   yes;            // end the run once decided
    }
    \endverbatim

SourceFiles
    passageMonitor.C

\*---------------------------------------------------------------------------*/
#ifndef passageMonitor_H
#define passageMonitor_H

#include "dictionary.H"
#include "OFstream.H"
#include "Time.H"
#include "autoPtr.H"
#include "point.H"

#include <vector>

namespace Foam
{

class passageMonitor
{
public:

    enum class Outcome { none, passed, blocked, inconclusive };

private:

    const Time& runTime_;
    word cellName_;
    int cellId_;
    word typeName_;

    //- See setReach (0 by default)
    scalar reach_ = 0;

    //- The leading point along the flow at the last sample
    scalar lastHi_ = 0;
    vector dir_;
    scalar gapStart_, gapEnd_;
    scalar blockedSpeed_, blockedTime_;
    bool stopAtOutcome_;

    // State

        scalar restExtent_;
        scalar tEnter_;
        scalar tSlow_;
        scalar maxElongation_;
        scalar lastS_, lastSpeed_;

        //- Time of the last sample, if any
        bool sampled_ = false;
        scalar tSample_ = 0;
        Outcome outcome_;
        string reason_;
        scalar tOutcome_;

    //- postProcessing/passage/<startTime>
    fileName outDir_;

    autoPtr<OFstream> series_;

    void decide(const Outcome o, const string& reason);

public:

    //- From the passage dictionary, for cell cellName; the flow direction
    //  is cellProperties'. Files go to postProcessing/passage/<startTime>
    //  (and its subfolder cellName when ownFolder; none opened unless
    //  openFiles: a dry run)
    passageMonitor
    (
        const dictionary& dict,
        const Time& runTime,
        const vector& flowDirection,
        const word& cellName,
        const bool ownFolder,
        const bool openFiles = true
    );

    const word& cellName() const { return cellName_; }

    //- The gap region along the flow direction (m)
    scalar gapStart() const { return gapStart_; }
    scalar gapEnd() const { return gapEnd_; }

    //- Set once the followed cell is placed
    //- The distance (m) short of the gap's entrance at which the cell's
    //  front counts as having reached it: its wall contact's cutoff, at
    //  which the walls of an obstacle at the entrance hold it (a cell held
    //  so had never been called blocked)
    void setReach(const scalar d) { reach_ = d; }

    void setCell(const int id, const word& type)
    {
        cellId_ = id;
        typeName_ = type;
    }

    int cellId() const { return cellId_; }

    //- The monitor's state (rest extent, entry and slow times, largest
    //  elongation, outcome) as a dictionary entry named for the cell, for
    //  uniform/cellState: a restart goes on from it
    void writeState(Ostream& os) const;

    //- Take up the state writeState wrote
    void readState(const dictionary& d);

    //- Sample the cell: points and centroid in SI (m), mean velocity (m/s)
    void sample
    (
        const std::vector<point>& points,
        const point& centroid,
        const vector& velocity
    );

    //- The followed cell left the system (outlet) before an outcome, its
    //  centroid then at centroid (m)
    void cellRemoved(const point& centroid);

    //- Whether the cell was sampled at the current time
    bool sampledNow() const
    {
        return sampled_ && tSample_ == runTime_.value();
    }

    //- At the end of the run: inconclusive if still undecided; writes the
    //  outcome file
    void finish();

    Outcome outcome() const { return outcome_; }

    const word& typeName() const { return typeName_; }

    //- Time of the outcome (s, -1: none)
    scalar outcomeTime() const { return tOutcome_; }

    //- Centroid from the gap entrance to its exit (s, -1: not passed)
    scalar transitTime() const
    {
        return outcome_ == Outcome::passed ? tOutcome_ - tEnter_ : -1;
    }

    scalar maxElongation() const { return maxElongation_; }

    bool stopRequested() const
    {
        return stopAtOutcome_ && outcome_ != Outcome::none;
    }

    static const char* name(const Outcome o);
};

} // End namespace Foam

#endif
