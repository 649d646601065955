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

#include <algorithm>

namespace Foam
{

struct stretchSetup
{
    rbc::membrane::Vec3 axis, transverse;
    rbc::membrane::Points x0;
    rbc::membrane::StretchPatches patches;

    //- The entries of system/stretchingDict (both utilities read it: a
    //  misspelled one is a fatal error in either)
    static void checkEntries(const dictionary& sd)
    {
        rbcFatal::onlyEntries
        (
            sd,
            {
                "cellType", "position", "rotation", "axis", "transverse",
                "forces", "sweep", "fluidForces", "patch", "mode", "rampTime",
                "checkTime", "tolerance", "maxTime", "residual", "measured"
            }
        );
    }

    //- The pulls: forces (N), or sweep { from; to; steps; } (steps + 1
    //  forces), not both
    static scalarList forces(const dictionary& sd)
    {
        scalarList f;
        if (sd.found("sweep"))
        {
            if (sd.found("forces"))
            {
                FatalIOErrorInFunction(sd)
                    << "both forces and sweep are given: the pulls are one or"
                    << " the other" << exit(FatalIOError);
            }
            const dictionary& sw = sd.subDict("sweep");
            rbcFatal::onlyEntries(sw, {"from", "to", "steps"});
            const scalar from = sw.get<scalar>("from");
            const scalar to = sw.get<scalar>("to");
            const label steps = sw.get<label>("steps");
            rbcFatal::require(sw, "steps", steps, steps >= 1, ">= 1");
            for (label i = 0; i <= steps; ++i) f.append(from + (to - from)*i/steps);
        }
        else
        {
            f = sd.get<scalarList>("forces");
        }
        rbcFatal::require
        (
            sd, sd.found("sweep") ? "sweep" : "forces", f,
            !f.empty() && min(f) >= 0,
            "a list of pulls >= 0, at least one (N, on each patch; 0: the cell at rest)"
        );
        return f;
    }

    //- The measurements (force N, axial and transverse diameter m), in
    //  increasing force: the fit's hold test and its curve take the last
    //  as the largest. Required: at least one
    static List<vector> measured(const dictionary& sd, const bool required)
    {
        const List<vector> m = required
            ? sd.get<List<vector>>("measured")
            : sd.getOrDefault<List<vector>>("measured", List<vector>());
        if (required && m.empty())
        {
            FatalIOErrorInFunction(sd)
                << "measured is empty: at least one (force axial transverse)"
                << " triple (N m m) is needed to fit" << exit(FatalIOError);
        }
        forAll(m, i)
        {
            const vector& v = m[i];
            if (!(v.x() >= 0) || !(i == 0 || v.x() > m[i - 1].x()))
            {
                FatalIOErrorInFunction(sd)
                    << "measured: the forces must be >= 0 (N) and increasing;"
                    << " entry " << i << " is " << v << exit(FatalIOError);
            }
            // (diameters typed in um, 12.34 for 12.34e-6 m, had given an
            // rms error of 1e7 um and a "calibrated" type)
            if (!(v.y() > 1e-7 && v.y() < 1e-3 && v.z() > 1e-7 && v.z() < 1e-3))
            {
                FatalIOErrorInFunction(sd)
                    << "measured: entry " << i << " is " << v << ": the"
                    << " diameters are in m, allowed (1e-7, 1e-3) (a red"
                    << " cell's 7.8 um is 7.8e-6)" << exit(FatalIOError);
            }
        }
        return m;
    }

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
        if (pd.found("radius") && pd.found("fraction"))
        {
            FatalIOErrorInFunction(pd)
                << "both radius and fraction are given: a patch is one or the"
                << " other" << exit(FatalIOError);
        }
        const scalar fraction = pd.getOrDefault<scalar>("fraction", 0.02);
        const scalar radius = pd.getOrDefault<scalar>("radius", 1e-6);
        rbcFatal::require
        (
            // (0.5 had been allowed here and refused by the membrane
            // library's exception, uncaught: the tool terminated)
            pd, "fraction", fraction, fraction > 0 && fraction < 0.5,
            "in (0, 0.5) (the share of the points in each patch; the two"
            " patches must not meet)"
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
        // (a radius past the cell's middle had put every point in both
        // patches, and the pulls cancelled: the rest shape at every force)
        label shared = 0;
        for (const auto i : patches.minus)
        {
            shared += std::count(patches.plus.begin(), patches.plus.end(), i);
        }
        if (shared)
        {
            FatalIOErrorInFunction(pd)
                << "the contact patches (" << label(patches.minus.size())
                << " and " << label(patches.plus.size()) << " of the "
                << label(x0.size()) << " points) share " << shared
                << " points: the patch is larger than half the cell (a"
                << " smaller radius or fraction)" << exit(FatalIOError);
        }
    }
};

} // End namespace Foam

#endif
