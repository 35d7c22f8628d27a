/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Structure-of-arrays particle storage. Ghosts (ghost[i] != 0) are read-only
    halo copies: they take part in contacts but are not integrated.
    dragCoeff/uFluid: the fluid drag F = beta (uFluid - v). It is not part of
    f: each half kick integrates it exactly for the frozen f and uFluid
    (exponential relaxation towards uFluid + f/beta), so that a particle whose
    response time m/beta is far below the DEM step stays stable and relaxes
    within one fluid step. dragImpulse accumulates the impulse the drag gave
    the particle since the caller last reset it (the fluid's share).
    rotDragCoeff/omegaFluid: the fluid torque beta_r (omegaFluid - omega) on a
    rotating particle, integrated the same way in the spin kicks.
    fExt/tExt are the per-particle hooks for the fluid coupling (pressure
    gradient, lift...): they are added to the contact forces each step and
    kept until the caller changes them.
\*---------------------------------------------------------------------------*/
#ifndef demParticles_H
#define demParticles_H

#include "demTypes.H"

#include <vector>

namespace Foam
{
namespace dem
{

class demParticles
{
public:
    std::vector<vec3> x;        //!< position
    std::vector<vec3> v;        //!< velocity
    std::vector<vec3> omega;    //!< angular velocity
    std::vector<vec3> f;        //!< force of the last evaluation, without the drag
    std::vector<vec3> torque;   //!< total torque of the last evaluation
    std::vector<vec3> fExt;     //!< external force hook (fluid coupling)
    std::vector<vec3> tExt;     //!< external torque hook
    std::vector<double> dragCoeff;  //!< fluid drag beta [kg/s]: F = beta (uFluid - v)
    std::vector<vec3> uFluid;       //!< fluid velocity seen by the particle
    std::vector<vec3> dragImpulse;  //!< drag impulse since the last reset [N s]
    std::vector<double> rotDragCoeff;  //!< fluid torque beta_r [kg m2/s]: T = beta_r (omegaFluid - omega)
    std::vector<vec3> omegaFluid;      //!< half the fluid's vorticity at the particle
    std::vector<double> radius;
    std::vector<double> mass;
    std::vector<double> inertia;  //!< 2/5 m r^2
    std::vector<int> species;
    std::vector<particleId> id;
    //- The pair sums' order: each particle adds its contacts in increasing
    //  (orderKey, id) of the partner (all 0: in increasing id). A spatial key
    //  that moves with the particle (see demSystem::setOrderKeys)
    std::vector<std::uint32_t> orderKey;
    std::vector<unsigned char> ghost;

    std::size_t size() const { return x.size(); }

    //- Append one particle, returns its storage index
    std::size_t add
    (
        particleId pid, int speciesIndex, double r, double density,
        const vec3& pos, const vec3& vel = vec3::Zero(),
        const vec3& w = vec3::Zero(), bool isGhost = false
    );

    //- Remove particle i (the last one takes its place)
    void remove(std::size_t i);

    //- Remove all ghosts
    void clearGhosts();

    //- Reorder storage: new index k holds old index perm[k]
    void reorder(const std::vector<std::size_t>& perm);

    //- Bytes held by the arrays (capacity)
    std::size_t memoryBytes() const;

    void clear();
};

} // namespace dem
} // namespace Foam

#endif
