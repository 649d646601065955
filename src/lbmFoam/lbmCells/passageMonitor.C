#include "passageMonitor.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::passageMonitor::passageMonitor
(
    const dictionary& dict,
    const Time& runTime,
    const vector& flowDirection,
    const word& cellName,
    const bool ownFolder,
    const bool openFiles
)
:
    runTime_(runTime),
    cellName_(cellName),
    cellId_(-1),
    dir_(flowDirection/mag(flowDirection)),
    gapStart_(0),
    gapEnd_(0),
    blockedSpeed_(dict.get<scalar>("blockedSpeed")),
    blockedTime_(dict.get<scalar>("blockedTime")),
    stopAtOutcome_(dict.getOrDefault<bool>("stopAtOutcome", true)),
    restExtent_(-1),
    tEnter_(-1),
    tSlow_(-1),
    maxElongation_(0),
    lastS_(0),
    lastSpeed_(0),
    outcome_(Outcome::none),
    tOutcome_(-1)
{
    const List<scalar> gap = dict.get<List<scalar>>("gap");
    if (gap.size() != 2 || !(gap[1] > gap[0]))
    {
        FatalIOErrorInFunction(dict)
            << "gap must be (start end) along flowDirection in m with"
            << " end > start, got " << gap << exit(FatalIOError);
    }
    gapStart_ = gap[0];
    gapEnd_ = gap[1];
    if (!(blockedSpeed_ > 0) || !(blockedTime_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "blockedSpeed (m/s) and blockedTime (s) must be positive,"
            << " got " << blockedSpeed_ << " and " << blockedTime_
            << exit(FatalIOError);
    }

    outDir_ =
        runTime_.globalPath()/"postProcessing"/"passage"
       /Time::timeName(runTime_.startTime().value());
    if (ownFolder) outDir_ = outDir_/cellName_;
    if (!openFiles) return;
    mkDir(outDir_);
    series_.reset(new OFstream(outDir_/"passage.dat"));
    series_().precision(8);
    series_()
        << "# cell " << cellName_ << ", gap [" << gapStart_ << ", " << gapEnd_
        << "] m along " << dir_ << nl
        << "# time(s) centroid(m) leadingPoint(m) speed(m/s) elongation"
        << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const char* Foam::passageMonitor::name(const Outcome o)
{
    switch (o)
    {
        case Outcome::passed: return "passed";
        case Outcome::blocked: return "blocked";
        case Outcome::inconclusive: return "inconclusive";
        default: return "none";
    }
}


void Foam::passageMonitor::decide(const Outcome o, const string& reason)
{
    if (outcome_ != Outcome::none) return;
    outcome_ = o;
    reason_ = reason;
    tOutcome_ = runTime_.value();
    Info<< "Passage of cell " << cellName_ << " (" << typeName_ << "): "
        << name(o) << " at time " << runTime_.timeName() << ": " << reason_
        << nl;
    if (o == Outcome::passed)
    {
        Info<< "    transit time " << tOutcome_ - tEnter_ << " s, largest"
            << " elongation " << maxElongation_ << nl;
    }
    Info<< endl;
}


void Foam::passageMonitor::sample
(
    const std::vector<point>& points,
    const point& centroid,
    const vector& velocity
)
{
    scalar lo = GREAT, hi = -GREAT;
    for (const point& p : points)
    {
        const scalar s = p & dir_;
        lo = min(lo, s);
        hi = max(hi, s);
    }
    if (restExtent_ < 0) restExtent_ = hi - lo;
    const scalar elong = (hi - lo)/max(restExtent_, VSMALL);
    const scalar s = centroid & dir_;
    const scalar v = velocity & dir_;
    const scalar t = runTime_.value();
    lastS_ = s;
    lastHi_ = hi;
    lastSpeed_ = v;
    tSample_ = t;
    sampled_ = true;
    series_()
        << t << ' ' << s << ' ' << hi << ' ' << v << ' ' << elong << endl;
    if (outcome_ != Outcome::none) return;

    maxElongation_ = max(maxElongation_, elong);
    if (tEnter_ < 0 && s >= gapStart_) tEnter_ = t;

    if (s > gapEnd_)
    {
        if (tEnter_ < 0) tEnter_ = t;
        decide
        (
            Outcome::passed,
            "the centroid left the gap region at " + Foam::name(s) + " m"
        );
        return;
    }
    // In front of or in the gap: slow for blockedTime once the leading
    // point has reached the entrance, or come within the wall contact's
    // reach of it
    if (hi >= gapStart_ - reach_ && mag(v) < blockedSpeed_)
    {
        if (tSlow_ < 0) tSlow_ = t;
        if (t - tSlow_ >= blockedTime_ - 0.5*runTime_.deltaTValue())
        {
            decide
            (
                Outcome::blocked,
                "the centroid stayed at " + Foam::name(s) + " m, slower than "
              + Foam::name(blockedSpeed_) + " m/s for "
              + Foam::name(t - tSlow_) + " s (leading point at "
              + Foam::name(hi) + " m, the gap's entrance at "
              + Foam::name(gapStart_) + " m)"
            );
        }
    }
    else
    {
        tSlow_ = -1;
    }
}


void Foam::passageMonitor::writeState(Ostream& os) const
{
    os.beginBlock(cellName_);
    os.writeEntry("restExtent", restExtent_);
    os.writeEntry("enterTime", tEnter_);
    os.writeEntry("slowSince", tSlow_);
    os.writeEntry("maxElongation", maxElongation_);
    os.writeEntry("outcome", word(name(outcome_)));
    os.writeEntry("outcomeTime", tOutcome_);
    os.writeEntry("reason", reason_);
    os.endBlock();
}


void Foam::passageMonitor::readState(const dictionary& d)
{
    restExtent_ = d.get<scalar>("restExtent");
    tEnter_ = d.get<scalar>("enterTime");
    tSlow_ = d.get<scalar>("slowSince");
    maxElongation_ = d.get<scalar>("maxElongation");
    const word o = d.get<word>("outcome");
    outcome_ =
        o == "passed" ? Outcome::passed
      : o == "blocked" ? Outcome::blocked
      : o == "inconclusive" ? Outcome::inconclusive
      : Outcome::none;
    tOutcome_ = d.get<scalar>("outcomeTime");
    reason_ = d.get<string>("reason");
}


void Foam::passageMonitor::cellRemoved(const point& centroid)
{
    decide
    (
        Outcome::inconclusive,
        "the cell was removed by the outlet before an outcome, its centroid"
        " at " + Foam::name(centroid & dir_) + " m"
    );
}


void Foam::passageMonitor::finish()
{
    decide
    (
        Outcome::inconclusive,
        "the run ended undecided with the centroid at " + Foam::name(lastS_)
      + " m moving at " + Foam::name(lastSpeed_) + " m/s, its leading point"
        " at " + Foam::name(lastHi_) + " m"
      + (
            lastHi_ < gapStart_ - reach_
          ? " short of the gap's entrance at " + Foam::name(gapStart_)
          + " m (a cell is blocked only once its front is within "
          + Foam::name(reach_) + " m of it, its wall contact's cutoff)"
          : std::string()
        )
    );
    OFstream os(outDir_/"outcome");
    os.precision(8);
    os  << "FoamFile { version 2.0; format ascii; class dictionary;"
        << " object outcome; }" << nl << nl
        << "cell            " << cellName_ << ';' << nl
        << "type            " << typeName_ << ';' << nl
        << "outcome         " << name(outcome_) << ';' << nl
        << "reason          \"" << reason_.c_str() << "\";" << nl
        << "time            " << tOutcome_ << ";    // s" << nl
        << "transitTime     " << transitTime()
        << ";    // s, centroid from the gap entrance to its exit (-1: none)"
        << nl
        << "maxElongation   " << maxElongation_
        << ";    // extent along the flow over the starting extent" << nl;
    Info<< "Passage outcome written to " << os.name() << endl;
}

// ************************************************************************* //
