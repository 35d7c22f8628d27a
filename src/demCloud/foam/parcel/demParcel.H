/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demParcel

Description
    A DEM particle as OpenFOAM's lagrangian I/O sees it: the particle base
    (position on the mesh, origProcId, origId) plus diameter d, velocity U,
    angular velocity omega and species index.

    Used only to read and write clouds in the standard layout
    (<time>/lagrangian/<cloud>/{positions,coordinates,origProcId,origId,d,U,
    omega,speciesId,x}) that decomposePar, reconstructPar, foamToVTK and
    ParaView's reader understand. The DEM kernel keeps its particles in its
    own structure-of-arrays storage; no tracking is done through this class.

SourceFiles
    demParcel.C
    demParcelIO.C
\*---------------------------------------------------------------------------*/

#ifndef demParcel_H
#define demParcel_H

#include "particle.H"
#include "IOstream.H"
#include "autoPtr.H"

namespace Foam
{

class demParcel;
template<class ParticleType> class Cloud;

Ostream& operator<<(Ostream&, const demParcel&);

class demParcel
:
    public particle
{
    // Private data

        scalar d_;
        vector U_;
        vector omega_;
        label speciesId_;

        //- The exact position (the particle base keeps barycentric
        //  coordinates, whose round trip changes the last bits): written as
        //  field x and preferred on reading, so that decomposition,
        //  reconstruction and restarts keep positions bit for bit
        vector x_;


public:

    //- Fields written after the particle base, for binary streaming
    static const std::size_t sizeofFields;

    //- Tracking is never used: the Cloud template only needs the type
    class trackingData
    :
        public particle::trackingData
    {
    public:
        template<class TrackCloudType>
        trackingData(const TrackCloudType& cloud)
        :
            particle::trackingData(cloud)
        {}
    };


    // Constructors

        //- Construct at a position inside cell celli (searched if -1)
        demParcel
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli,
            const scalar d,
            const vector& U,
            const vector& omega,
            const label speciesId
        );

        //- Construct from Istream (the positions file)
        demParcel
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new demParcel(*this));
        }

        //- Factory for reading a cloud
        class iNew
        {
            const polyMesh& mesh_;

        public:
            iNew(const polyMesh& mesh) : mesh_(mesh) {}

            autoPtr<demParcel> operator()(Istream& is) const
            {
                return autoPtr<demParcel>::New(mesh_, is, true);
            }
        };


    // Member functions

        scalar d() const { return d_; }
        const vector& U() const { return U_; }
        const vector& omega() const { return omega_; }
        label speciesId() const { return speciesId_; }
        const vector& exactPosition() const { return x_; }


    // I/O

        static void readFields(Cloud<demParcel>& c);
        static void writeFields(const Cloud<demParcel>& c);

        friend Ostream& operator<<(Ostream&, const demParcel&);
};

} // End namespace Foam

#endif
