/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fv::demOscillatingPressureGradient

Description
    Drives a periodic flow with a uniform pressure gradient whose sign is
    reversed whenever the velocity along the drive direction at a probe point
    reaches a set value: the oscillating liquid flow of Ushijima & Nezu
    (section 3.4: the gradient is altered when the axial velocity at the pipe
    centre reaches 1.5 m/s).

    The source is the kinematic pressure gradient G (m/s2) along 'direction':
    S = sign*G*direction per unit volume, added unweighted to the momentum
    equation (in the fraction-weighted equations the pressure gradient is not
    weighted by the liquid fraction). The probe value is that of the cell
    holding 'probeLocation' (found once; in parallel the owning processor's
    value is broadcast).

    Every reversal is logged (Info) and appended to
    postProcessing/<name>/<startTime>/switching.dat (time, probe velocity,
    new sign). The current sign and the number of reversals are written to
    <time>/uniform/<name>Properties at write times and read back on restart.

Usage
    \verbatim
    oscillatingDrive
    {
        type            demOscillatingPressureGradient;
        selectionMode   all;
        fields          (U);
        direction       (0 0 1);   // drive direction (normalised)
        gradient        40;        // |G| [m/s2] > 0
        probeLocation   (0 0 0.045);
        switchVelocity  1.5;       // [m/s] > 0
        initialSign     1;         // +1 or -1 (optional, default 1)
    }
    \endverbatim

SourceFiles
    demOscillatingPressureGradient.C
\*---------------------------------------------------------------------------*/

#ifndef demOscillatingPressureGradient_H
#define demOscillatingPressureGradient_H

#include "demUniformPressureGradient.H"
#include "OFstream.H"
#include "autoPtr.H"

namespace Foam
{
namespace fv
{

class demOscillatingPressureGradient
:
    public demUniformPressureGradient
{
    // Private data

        scalar gradient_;
        point probeLocation_;
        scalar switchVelocity_;

        //- Cell of the probe on this processor (-1: another processor's)
        label probeCell_;

        //- Current sign of the gradient (+1 or -1)
        scalar sign_;

        //- Number of reversals so far
        label nSwitches_;

        //- Time index at which the switch test was last done
        label lastCheckedTimeIndex_;

        //- The switching history file (master only)
        autoPtr<OFstream> historyFile_;


    // Private Member Functions

        void readCoeffs();

        //- Velocity along the drive direction at the probe (all processors)
        scalar probeVelocity(const volVectorField& U) const;

        //- Once per time step: reverse the sign if the probe reached the limit
        void checkSwitch(const volVectorField& U);

        void writeProps() const;

        //- The signed gradient of this step (reversed first if due)
        virtual vector drive(const volVectorField& U);


public:

    TypeName("demOscillatingPressureGradient");


    // Constructors

        demOscillatingPressureGradient
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );

        demOscillatingPressureGradient
        (
            const demOscillatingPressureGradient&
        ) = delete;

        void operator=(const demOscillatingPressureGradient&) = delete;


    virtual ~demOscillatingPressureGradient() = default;


    // Member Functions

        scalar sign() const { return sign_; }
        label nSwitches() const { return nSwitches_; }

        //- Writes the state at write times
        virtual void correct(volVectorField& U);

        virtual bool read(const dictionary& dict);
};

} // End namespace fv
} // End namespace Foam

#endif
