/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    One immersed object: positions, velocities and forces of its points,
    and the external forces applied to it.

    External forces (Cimrak et al. 2012, Sect. 1): pointForce adds a
    force to chosen points (optical tweezers: a patch of points per bead),
    cellForce a total force shared equally by all points (gravity, a
    uniform pull).

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_Cell_H
#define rbcMembrane_Cell_H

#include "CellType.H"

namespace rbc
{
namespace membrane
{

struct Cell
{
    //- Label of the cell (unique in a run)
    int id;

    const CellType* type;

    //- Positions X, velocities v, total force F of the points
    Points x, v, F;

    //- Drag on each point, -xi (v - u(X)), of the last update
    Points drag;

    //- External force on each point (empty: none)
    Points pointForce;

    //- External force on the whole cell, shared equally by its points
    Vec3 cellForce = Vec3::Zero();

    Cell(int id_, const CellType& t, const Points& x0, const Vec3& v0)
    :
        id(id_),
        type(&t),
        x(x0),
        v(x0.size(), v0),
        F(x0.size(), Vec3::Zero()),
        drag(x0.size(), Vec3::Zero())
    {}

    std::size_t size() const { return x.size(); }

    //- Add the external force f on points idx (total shared equally)
    void addPatchForce(const std::vector<int>& idx, const Vec3& f)
    {
        if (pointForce.empty()) pointForce.assign(x.size(), Vec3::Zero());
        for (int i : idx) pointForce[i] += f/double(idx.size());
    }

    Vec3 centroid() const { return type->mesh().centroid(x); }

    Vec3 meanVelocity() const
    {
        Vec3 s = Vec3::Zero();
        for (const Vec3& p : v) s += p;
        return s/double(v.size());
    }

    double volume() const { return type->mesh().volume(x); }
    double surface() const { return type->mesh().surface(x); }
};

} // End namespace membrane
} // End namespace rbc

#endif
