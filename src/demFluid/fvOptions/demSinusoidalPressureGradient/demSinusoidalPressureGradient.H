/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fv::demSinusoidalPressureGradient

Description
    Drives a periodic flow with a uniform pressure gradient that varies
    sinusoidally in time, S(t) = amplitude cos(2 pi frequency t + phase)
    along 'direction' (a kinematic gradient, m/s2, per unit volume): the
    Womersley flow in a pipe. OpenFOAM v1912's semiImplicitSource takes
    constant rates only, hence this option.

    The source is evaluated at the time of the step being solved (the new
    time level, as the Euler-implicit ddt needs) and, as in
    demOscillatingPressureGradient, added unweighted to the
    fraction-weighted momentum equation (the pressure gradient is not
    weighted by the liquid fraction).

Usage
    \verbatim
    drive
    {
        type            demSinusoidalPressureGradient;
        selectionMode   all;
        fields          (U);
        direction       (0 0 1);   // drive direction (normalised)
        amplitude       0.1;       // [m/s2] > 0
        frequency       1;         // [1/s] > 0
        phase           0;         // [rad] (optional, default 0)
    }
    \endverbatim

SourceFiles
    demSinusoidalPressureGradient.C
\*---------------------------------------------------------------------------*/

#ifndef demSinusoidalPressureGradient_H
#define demSinusoidalPressureGradient_H

#include "demUniformPressureGradient.H"

namespace Foam
{
namespace fv
{

class demSinusoidalPressureGradient
:
    public demUniformPressureGradient
{
    // Private data

        scalar amplitude_;
        scalar frequency_;
        scalar phase_;


    // Private Member Functions

        void readCoeffs();

        //- The gradient at the time of the step being solved
        virtual vector drive(const volVectorField& U);


public:

    TypeName("demSinusoidalPressureGradient");


    // Constructors

        demSinusoidalPressureGradient
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );

        demSinusoidalPressureGradient
        (
            const demSinusoidalPressureGradient&
        ) = delete;

        void operator=(const demSinusoidalPressureGradient&) = delete;


    virtual ~demSinusoidalPressureGradient() = default;


    // Member Functions

        //- The kinematic pressure gradient (source per unit volume) at time t
        vector gradient(const scalar t) const;

        virtual bool read(const dictionary& dict);
};

} // End namespace fv
} // End namespace Foam

#endif
