/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fv::demUniformPressureGradient

Description
    Base of the drives of periodic flows by a uniform kinematic pressure
    gradient along 'direction' (m/s2 per unit volume): what the drive is at
    each step comes from the derived class (drive()), the reading of the
    common keywords and the source itself from here. The source is added
    unweighted to the fraction-weighted momentum equation (the pressure
    gradient of Eq. 3 of the reference is not weighted by the liquid
    fraction).

    Common keywords:
    \verbatim
        selectionMode   all;
        fields          (U);        // exactly one velocity field
        direction       (0 0 1);    // drive direction (normalised)
    \endverbatim

SourceFiles
    demUniformPressureGradient.C
\*---------------------------------------------------------------------------*/

#ifndef demUniformPressureGradient_H
#define demUniformPressureGradient_H

#include "cellSetOption.H"

namespace Foam
{
namespace fv
{

class demUniformPressureGradient
:
    public cellSetOption
{
protected:

        //- Unit drive direction
        vector direction_;

        //- Read 'fields' and 'direction' (FatalIOError naming the keyword)
        void readDriveCoeffs();

        //- Refuse keywords of coeffs_ other than the fvOption's own
        //  (selection, timing), 'fields', 'direction' and the drive's
        void checkDriveKeywords(const wordList& driveKeys) const;

        //- A keyword of coeffs_ that must be > 0
        scalar readPositive(const word& key) const;

        //- The source vector of the step being solved, given its velocity
        virtual vector drive(const volVectorField& U) = 0;


public:

        demUniformPressureGradient
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );

        virtual ~demUniformPressureGradient() = default;

        //- Source for the U equation
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Source for the fraction-weighted U equation: the same, unweighted
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );
};

} // End namespace fv
} // End namespace Foam

#endif
