/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Description
    The load set-up of the stretching test shared by rbcStretch and
    rbcCalibrate, from system/stretchingDict: the cell placed at position
    and rotation (lattice units), the force axis and transverse direction,
    and the two contact patches (patch { radius (m) } or { fraction }).

\*---------------------------------------------------------------------------*/
#ifndef stretchSetup_H
#define stretchSetup_H

#include "lbmCells.H"
#include "stretchLoad.H"
#include "fatalExit.H"

namespace Foam
{

struct stretchSetup
{
    rbc::membrane::Vec3 axis, transverse;
    rbc::membrane::Points x0;
    rbc::membrane::StretchPatches patches;

    stretchSetup(const dictionary& sd, lbmCells& cells, const word& typeName)
    {
        namespace mb = rbc::membrane;
        const vector a = sd.get<vector>("axis");
        const vector t = sd.get<vector>("transverse");
        if (mag(a) < SMALL || mag(t) < SMALL)
        {
            FatalIOErrorInFunction(sd) << "axis and transverse must not be"
                << " zero" << exit(FatalIOError);
        }
        axis = mb::Vec3(a.x(), a.y(), a.z()).normalized();
        transverse = mb::Vec3(t.x(), t.y(), t.z()).normalized();
        // (a transverse along the axis had measured the axial diameter
        // twice, without a word)
        const scalar c = axis.dot(transverse);
        if (!(std::abs(c) <= 1e-3))
        {
            FatalIOErrorInFunction(sd)
                << "transverse " << t << " must be perpendicular to axis " << a
                << " (the diameter across the force): the angle between them"
                << " is " << radToDeg(std::acos(max(-1.0, min(1.0, c))))
                << " deg, allowed 90 +- 0.06 deg" << exit(FatalIOError);
        }
        x0 = cells.addCell
        (
            typeName, sd.get<point>("position"),
            sd.getOrDefault<vector>("rotation", Zero), Zero, sd.name()
        ).x;
        cells.clearCells();
        const dictionary& pd = sd.subDict("patch");
        const scalar dx = (cells.toSI(mb::Vec3(1, 0, 0)) - cells.toSI(mb::Vec3::Zero())).x();
        rbcFatal::onlyEntries(pd, {"radius", "fraction"});
        const scalar fraction = pd.getOrDefault<scalar>("fraction", 0.02);
        const scalar radius = pd.getOrDefault<scalar>("radius", 1e-6);
        rbcFatal::require
        (
            pd, "fraction", fraction, fraction > 0 && fraction <= 0.5,
            "in (0, 0.5] (the share of the points in each patch)"
        );
        rbcFatal::require
        (
            pd, "radius", radius, radius > 0, "> 0 (m, of each contact patch)"
        );
        patches = pd.found("fraction")
            ? mb::patchesByFraction(x0, axis, fraction)
            : mb::patchesByRadius(x0, axis, radius/dx);
        if (patches.minus.size() < 2 || patches.plus.size() < 2)
        {
            FatalIOErrorInFunction(pd)
                << "the contact patches hold " << label(patches.minus.size())
                << " and " << label(patches.plus.size()) << " points: at least"
                << " 2 each are needed (a larger radius or fraction)"
                << exit(FatalIOError);
        }
    }
};

} // End namespace Foam

#endif
