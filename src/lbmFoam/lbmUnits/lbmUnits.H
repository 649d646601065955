/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Class
    Foam::lbmUnits

Description
    Conversion between SI and lattice units (MODEL.md section 1):
        nu_lb = nu dt/dx^2,  tau = 3 nu_lb + 1/2,  u_lb = u dt/dx,
        p_lb = p dt^2/dx^2 (kinematic p),  rho_lb = 1 + p_lb/c_s^2,
        g_lb = g dt^2/dx (acceleration, i.e. force density/rho).

\*---------------------------------------------------------------------------*/
#ifndef lbmUnits_H
#define lbmUnits_H

#include "scalar.H"
#include "vector.H"

namespace Foam
{

class lbmUnits
{
    //- Lattice spacing (m)
    scalar dx_;

    //- Lattice time step (s)
    scalar dt_;

public:

    lbmUnits(const scalar dx, const scalar dt) : dx_(dx), dt_(dt) {}

    scalar dx() const { return dx_; }
    scalar dt() const { return dt_; }

    scalar nuToLattice(const scalar nu) const { return nu*dt_/(dx_*dx_); }
    scalar tau(const scalar nu) const { return 3*nuToLattice(nu) + 0.5; }

    vector uToLattice(const vector& u) const { return u*dt_/dx_; }
    vector uToSI(const vector& u) const { return u*dx_/dt_; }

    //- Kinematic pressure (m2/s2) to lattice density and back
    scalar pToRho(const scalar p) const { return 1 + 3*p*dt_*dt_/(dx_*dx_); }
    scalar rhoToP(const scalar rho) const
    {
        return (rho - 1)/3*dx_*dx_/(dt_*dt_);
    }

    //- Acceleration (m/s2) to lattice force density
    vector gToLattice(const vector& g) const { return g*dt_*dt_/dx_; }

    //- Lattice force (per node) to N, with fluid density rho (kg/m3)
    vector forceToSI(const vector& F, const scalar rho) const
    {
        return F*rho*dx_*dx_*dx_*dx_/(dt_*dt_);
    }

    // Immersed objects, with fluid density rho (kg/m3): SI to lattice
    // (length dx, time dt, mass rho dx^3)

        scalar lengthToLattice(const scalar L) const { return L/dx_; }

        scalar massToLattice(const scalar m, const scalar rho) const
        {
            return m/(rho*dx_*dx_*dx_);
        }

        //- Force (N)
        scalar forceToLattice(const scalar F, const scalar rho) const
        {
            return F*dt_*dt_/(rho*dx_*dx_*dx_*dx_);
        }

        //- Pressure, force per area (N/m2)
        scalar pressureToLattice(const scalar p, const scalar rho) const
        {
            return p*dt_*dt_/(rho*dx_*dx_);
        }

        //- Tension, force per length (N/m)
        scalar tensionToLattice(const scalar T, const scalar rho) const
        {
            return T*dt_*dt_/(rho*dx_*dx_*dx_);
        }

        //- Energy, force times length (J)
        scalar energyToLattice(const scalar E, const scalar rho) const
        {
            return E*dt_*dt_/(rho*dx_*dx_*dx_*dx_*dx_);
        }

        //- Friction coefficient (N s/m = kg/s)
        scalar frictionToLattice(const scalar xi, const scalar rho) const
        {
            return xi*dt_/(rho*dx_*dx_*dx_);
        }

    //- deltaT for a given tau (s)
    scalar dtForTau(const scalar tau, const scalar nu) const
    {
        return (tau - 0.5)/3*dx_*dx_/nu;
    }
};

} // End namespace Foam

#endif
