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

    Every keyword of the option's dictionary is checked before OpenFOAM
    reads any (a misspelt one would keep its default): the option's own
    level takes what fv::option reads there (type, libs, active, log,
    <type>Coeffs); the coefficients, the <type>Coeffs sub-dictionary if
    given, else that same level, take what cellSetOption reads
    (selectionMode, cellSet, cellZone, points, timeStart, duration), fields,
    direction and the drive's own keywords.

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

        //- The derived drive's coefficient keywords
        const wordList driveKeys_;

        //- dict, after its keywords and those of its coefficients are
        //  checked (for the initialiser list: before cellSetOption reads)
        static const dictionary& checkedOptionDict
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const wordList& driveKeys
        );

        //- Read 'fields' and 'direction' (FatalIOError naming the keyword)
        void readDriveCoeffs();

        //- Check the keywords of dict, the option's dictionary given to read()
        void checkDriveKeywords(const dictionary& dict) const;

        //- A keyword of coeffs_ that must be > 0
        scalar readPositive(const word& key) const;

        //- The source vector of the step being solved, given its velocity
        virtual vector drive(const volVectorField& U) = 0;


public:

        //- driveKeys: the derived drive's coefficient keywords
        demUniformPressureGradient
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh,
            const wordList& driveKeys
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
