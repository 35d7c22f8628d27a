/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Fluid drag on a particle, F = beta (u - v), as the coefficient beta [kg/s]
    from the particle diameter d, the liquid fraction alpha of its cell, the
    slip speed |u - v| (u: interstitial fluid velocity), the fluid density
    rho and kinematic viscosity nu. Selected by name at run time:

    SchillerNaumann  single particle (Schiller & Naumann 1933):
        Re = d |u-v| / nu,  Cd = 24/Re (1 + 0.15 Re^0.687) (Re < 1000), 0.44
        beta = (1/2) rho Cd (pi d^2/4) |u - v|
    DiFelice         with the voidage function (Di Felice 1994):
        Re = alpha d |u-v| / nu,  Cd = (0.63 + 4.8/sqrt(Re))^2,
        chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2)
        beta = (1/2) rho Cd (pi d^2/4) alpha^(2 - chi) |u - v|
    Gidaspow         dense beds (Gidaspow 1994): Ergun for alpha <= 0.8,
        K = 150 (1-alpha)^2 mu/(alpha d^2) + 1.75 (1-alpha) rho |u-v|/d,
        Wen & Yu above,
        K = 0.75 Cd alpha (1-alpha) rho |u-v|/d alpha^-2.65,
        Cd = 24/Re (1 + 0.15 Re^0.687), Re = alpha d |u-v|/nu;
        K is per unit volume of mixture, so beta = K V_p/(1 - alpha)
        (computed without the division: finite as alpha -> 1)

    Every law tends to Stokes' beta = 3 pi rho nu d as Re -> 0 and alpha -> 1
    (Schiller-Naumann exactly; the others by their own fits).

SourceFiles
    demDragModel.C
\*---------------------------------------------------------------------------*/

#ifndef demDragModel_H
#define demDragModel_H

#include "word.H"
#include "wordList.H"

namespace Foam
{

class demDragModel
{
public:

    enum class law { SchillerNaumann, DiFelice, Gidaspow };

private:

    law law_;

public:

    //- Select by name (FatalError listing the allowed names otherwise)
    explicit demDragModel(const word& name);

    static wordList names();

    law type() const { return law_; }

    //- beta [kg/s] for diameter d, liquid fraction alpha, slip speed,
    //  fluid density rho and kinematic viscosity nu
    double beta(double d, double alpha, double slip, double rho, double nu) const;
};

} // End namespace Foam

#endif
