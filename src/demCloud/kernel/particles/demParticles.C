/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/
#include "demParticles.H"
#include "demErrors.H"

#include <cmath>

std::size_t Foam::dem::demParticles::add
(
    particleId pid, int speciesIndex, double r, double density,
    const vec3& pos, const vec3& vel, const vec3& w, bool isGhost
)
{
    if (!std::isfinite(r) || !(r > 0)) throw parameterError("radius", r, "> 0", "particle");
    if (!std::isfinite(density) || !(density > 0)) throw parameterError("density", density, "> 0", "particle");
    const double m = density*4.0/3.0*pi*r*r*r;
    x.push_back(pos);
    v.push_back(vel);
    omega.push_back(w);
    f.push_back(vec3::Zero());
    torque.push_back(vec3::Zero());
    fExt.push_back(vec3::Zero());
    tExt.push_back(vec3::Zero());
    dragCoeff.push_back(0);
    uFluid.push_back(vec3::Zero());
    dragImpulse.push_back(vec3::Zero());
    rotDragCoeff.push_back(0);
    omegaFluid.push_back(vec3::Zero());
    radius.push_back(r);
    mass.push_back(m);
    inertia.push_back(0.4*m*r*r);
    species.push_back(speciesIndex);
    id.push_back(pid);
    orderKey.push_back(0);
    ghost.push_back(isGhost ? 1 : 0);
    return x.size() - 1;
}

namespace
{
template<class T>
void moveLast(std::vector<T>& a, std::size_t i)
{
    a[i] = a.back();
    a.pop_back();
}

template<class T>
void permute(std::vector<T>& a, const std::vector<std::size_t>& perm)
{
    std::vector<T> b(perm.size());
    for (std::size_t k = 0; k < perm.size(); ++k) b[k] = a[perm[k]];
    a.swap(b);
}
} // namespace

void Foam::dem::demParticles::remove(std::size_t i)
{
    moveLast(x, i); moveLast(v, i); moveLast(omega, i); moveLast(f, i);
    moveLast(torque, i); moveLast(fExt, i); moveLast(tExt, i);
    moveLast(dragCoeff, i); moveLast(uFluid, i); moveLast(dragImpulse, i); moveLast(rotDragCoeff, i); moveLast(omegaFluid, i);
    moveLast(radius, i); moveLast(mass, i); moveLast(inertia, i);
    moveLast(species, i); moveLast(id, i); moveLast(orderKey, i); moveLast(ghost, i);
}

void Foam::dem::demParticles::clearGhosts()
{
    for (std::size_t i = size(); i-- > 0;)
    {
        if (ghost[i]) remove(i);
    }
}

void Foam::dem::demParticles::reorder(const std::vector<std::size_t>& perm)
{
    permute(x, perm); permute(v, perm); permute(omega, perm); permute(f, perm);
    permute(torque, perm); permute(fExt, perm); permute(tExt, perm);
    permute(dragCoeff, perm); permute(uFluid, perm); permute(dragImpulse, perm); permute(rotDragCoeff, perm); permute(omegaFluid, perm);
    permute(radius, perm); permute(mass, perm); permute(inertia, perm);
    permute(species, perm); permute(id, perm); permute(orderKey, perm); permute(ghost, perm);
}

std::size_t Foam::dem::demParticles::memoryBytes() const
{
    return 10*x.capacity()*sizeof(vec3)
        + 5*radius.capacity()*sizeof(double)
        + species.capacity()*sizeof(int)
        + id.capacity()*sizeof(particleId)
        + orderKey.capacity()*sizeof(std::uint32_t)
        + ghost.capacity();
}

void Foam::dem::demParticles::clear()
{
    x.clear(); v.clear(); omega.clear(); f.clear(); torque.clear();
    fExt.clear(); tExt.clear(); dragCoeff.clear(); uFluid.clear(); dragImpulse.clear(); rotDragCoeff.clear(); omegaFluid.clear(); radius.clear(); mass.clear(); inertia.clear();
    species.clear(); id.clear(); orderKey.clear(); ghost.clear();
}
