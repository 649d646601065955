#include "lbmPatches.H"
#include "fatalExit.H"

Foam::lbmPatchKind Foam::classifyPatch
(
    const volVectorField& U,
    const volScalarField& p,
    const label patchi
)
{
    const fvPatchVectorField& Up = U.boundaryField()[patchi];
    const fvPatchScalarField& pp = p.boundaryField()[patchi];
    const word& name = Up.patch().name();
    const word Ut = Up.type();
    const word pt = pp.type();

    const wordList UwallTypes{"noSlip", "fixedValue", "movingWallVelocity"};
    const wordList UopenTypes
        {"zeroGradient", "inletOutlet", "pressureInletOutletVelocity"};
    const wordList pFixedTypes{"fixedValue", "totalPressure"};
    const wordList pFreeTypes
        {"zeroGradient", "fixedFluxPressure", "calculated"};

    if (Up.patch().coupled() || Ut == "cyclic")
    {
        // (a cyclicAMI pair had been told it was cyclic for U)
        if (Ut != "cyclic")
        {
            FatalIOErrorInField(U)
                << "boundaryField/" << name << ": patch '" << name << "' is"
                << " coupled with U '" << Ut << "', which rbcLbmFoam does not"
                << " support. Supported coupled patches: cyclic (a"
                << " translational pair of matching faces: a periodic"
                << " direction of the lattice)" << exit(FatalIOError);
        }
        if (pt != "cyclic")
        {
            FatalIOErrorInField(p)
                << "boundaryField/" << name << ": patch '" << name << "' is cyclic for U but '" << pt
                << "' for p" << exit(FatalIOError);
        }
        return {"periodic", "periodic"};
    }

    if (UwallTypes.found(Ut))
    {
        if (!pFreeTypes.found(pt))
        {
            FatalIOErrorInField(p)
                << "boundaryField/" << name << ": patch '" << name << "': U is '" << Ut << "', so p must"
                << " be one of " << rbcFatal::joined(pFreeTypes).c_str() << ", not '" << pt << "'."
                << nl << "    (A wall or a velocity inlet leaves p free; a"
                << " pressure-driven inlet or outlet fixes p with an open U"
                << " condition: one of " << rbcFatal::joined(UopenTypes).c_str() << ".)"
                << exit(FatalIOError);
        }
        if (Ut == "noSlip")
        {
            return {"wall", "bounceBack"};
        }
        const vectorField& Uf = Up;
        const vectorField nf(Up.patch().nf());
        const scalar Umax = Uf.size() ? gMax(mag(Uf)) : 0;
        if (Umax <= VSMALL)
        {
            return {"wall", "bounceBack"};
        }
        const scalar Un = gMax(mag(Uf & nf));
        if (Ut == "movingWallVelocity" || Un <= 1e-12*Umax)
        {
            return {"movingWall", "velocityBounceBack"};
        }
        return {"velocityInlet", "velocityBounceBack"};
    }

    if (UopenTypes.found(Ut))
    {
        if (!pFixedTypes.found(pt))
        {
            FatalIOErrorInField(p)
                << "boundaryField/" << name << ": patch '" << name << "': U is '" << Ut << "', so p must"
                << " fix the pressure (one of " << rbcFatal::joined(pFixedTypes).c_str() << "), not '"
                << pt << "'." << exit(FatalIOError);
        }
        return {"fixedPressure", "pressureNonEquilibrium"};
    }

    FatalIOErrorInField(U)
        << "boundaryField/" << name << ": patch '" << name << "' has U condition '" << Ut
        << "', which rbcLbmFoam does not support." << nl
        << "    Supported for U: " << rbcFatal::joined(UwallTypes).c_str()
        << " (walls and velocity inlets, with p one of "
        << rbcFatal::joined(pFreeTypes).c_str() << "); "
        << rbcFatal::joined(UopenTypes).c_str()
        << " (pressure inlets and outlets, with p one of "
        << rbcFatal::joined(pFixedTypes).c_str() << "); cyclic."
        << exit(FatalIOError);

    return {"", ""};
}

// ************************************************************************* //
