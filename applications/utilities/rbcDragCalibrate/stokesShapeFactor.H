/*---------------------------------------------------------------------------*\
    rbcLbmFoam: rbcDragCalibrate

Description
    Stokes drag of a spheroid moving along its symmetry axis, relative to
    a sphere of the transverse radius b: K = F/(6 pi mu b U) (MODEL.md
    section 7, after Datta and Srivastava 1999):
      prolate, a > b, e^2 = 1 - b^2/a^2:
        F = 16 pi mu a e^3 U/((1 + e^2) ln((1 + e)/(1 - e)) - 2e)
      oblate, a < b, e^2 = 1 - a^2/b^2:
        F = 8 pi mu b e^3 U/(e sqrt(1 - e^2) - (1 - 2e^2) asin e)
    K = 0.905, 0.951, 1, 1.050, 1.102, 1.153, 1.204 for a = 2..8, b = 4.

\*---------------------------------------------------------------------------*/
#ifndef stokesShapeFactor_H
#define stokesShapeFactor_H

#include <cmath>

inline double stokesShapeFactor(const double a, const double b)
{
    if (std::abs(a - b) < 1e-9*b) return 1;
    if (a > b)
    {
        const double e = std::sqrt(1 - b*b/(a*a));
        const double F =
            16*a*e*e*e/((1 + e*e)*std::log((1 + e)/(1 - e)) - 2*e);
        return F/(6*b);
    }
    const double e = std::sqrt(1 - a*a/(b*b));
    const double F =
        8*b*e*e*e/(e*std::sqrt(1 - e*e) - (1 - 2*e*e)*std::asin(e));
    return F/(6*b);
}

#endif
