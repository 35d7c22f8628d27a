/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demWallPatches.H"
#include "demErrors.H"
#include "demSpeciesDict.H"
#include "wallPolyPatch.H"
#include "mathematicalConstants.H"
#include "mergePoints.H"

namespace
{

Foam::dem::vec3 toVec3(const Foam::vector& v)
{
    return Foam::dem::vec3(v.x(), v.y(), v.z());
}

Foam::vector unitVector(const Foam::dictionary& dict, const Foam::word& key)
{
    Foam::vector v = dict.get<Foam::vector>(key);
    if (Foam::mag(v) < Foam::VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Keyword '" << key << "' is a zero vector" << Foam::exit(Foam::FatalIOError);
    }
    return v/Foam::mag(v);
}

} // End anonymous namespace


Foam::HashTable<Foam::label> Foam::readDemWallMaterials
(
    const dictionary& cloudDict,
    dem::demSpeciesTable& table
)
{
    HashTable<label> index;
    const dictionary& mats = cloudDict.subDict("wallMaterials");
    for (const entry& e : mats)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(mats)
                << "Entry '" << e.keyword() << "' in 'wallMaterials' is not a "
                << "material sub-dictionary" << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        dem::wallMaterial w;
        w.name = e.keyword();
        w.youngsModulus = d.get<scalar>("E");
        w.poissonRatio = d.get<scalar>("nu");
        w.restitution = d.get<scalar>("e");
        w.friction = d.get<scalar>("mu");
        if (d.found("kn")) w.kn = d.get<scalar>("kn");
        try
        {
            index.insert(w.name, table.addWallMaterial(w));
        }
        catch (const dem::parameterError& err)
        {
            FatalIOErrorInFunction(d)
                << "Wall material " << w.name << ": " << err.what()
                << exit(FatalIOError);
        }
    }
    return index;
}


Foam::dem::demWallMotion Foam::readDemWallMotion(const dictionary& dict)
{
    dem::demWallMotion m;
    const word motion = dict.getOrDefault<word>("motion", "fixed");
    if (motion == "fixed")
    {
    }
    else if (motion == "translating")
    {
        m.U = toVec3(dict.get<vector>("U"));
    }
    else if (motion == "rotating")
    {
        const vector axis = unitVector(dict, "axis");
        scalar omega = 0;
        if (dict.found("omega") == dict.found("revolutionsPerSecond"))
        {
            FatalIOErrorInFunction(dict)
                << "A rotating wall needs exactly one of 'omega' (rad/s) or "
                << "'revolutionsPerSecond'" << exit(FatalIOError);
        }
        omega = dict.found("omega")
            ? dict.get<scalar>("omega")
            : constant::mathematical::twoPi*dict.get<scalar>("revolutionsPerSecond");
        m.origin = toVec3(dict.get<vector>("origin"));
        m.Omega = toVec3(omega*axis);
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Unknown wall 'motion' " << motion
            << "; allowed: fixed translating rotating" << exit(FatalIOError);
    }
    return m;
}


void Foam::addDemWallPatches
(
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const HashTable<label>& materials,
    dem::demWalls& walls
)
{
    const dictionary& wallsDict = cloudDict.subDict("walls");
    const polyBoundaryMesh& patches = mesh.boundaryMesh();

    for (const entry& e : wallsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(wallsDict)
                << "Entry '" << e.keyword() << "' in 'walls' is not a wall "
                << "sub-dictionary" << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        const word patchName = e.keyword();
        const label patchi = patches.findPatchID(patchName);
        if (patchi < 0)
        {
            FatalIOErrorInFunction(wallsDict)
                << "Wall '" << patchName << "' is not a patch of the mesh; "
                << "patches: " << patches.names() << exit(FatalIOError);
        }
        if (!isA<wallPolyPatch>(patches[patchi]))
        {
            FatalIOErrorInFunction(wallsDict)
                << "Patch '" << patchName << "' is of type "
                << patches[patchi].type() << ", not wall" << exit(FatalIOError);
        }

        const word material = d.get<word>("material");
        if (!materials.found(material))
        {
            FatalIOErrorInFunction(d)
                << "Unknown wall 'material' " << material << "; defined in "
                << "'wallMaterials': " << materials.sortedToc()
                << exit(FatalIOError);
        }
        const label mat = materials[material];
        const dem::demWallMotion motion = readDemWallMotion(d);

        const word geometry = d.getOrDefault<word>("geometry", "patch");
        if (geometry == "cylinder")
        {
            walls.addCylinder
            (
                toVec3(d.get<vector>("origin")), toVec3(unitVector(d, "axis")),
                readPositiveScalar(d, "radius"), true, mat, motion
            );
        }
        else if (geometry == "plane")
        {
            walls.addPlane
            (
                toVec3(d.get<vector>("point")), toVec3(unitVector(d, "normal")),
                mat, motion
            );
        }
        else if (geometry == "patch")
        {
            // Gather the patch's faces from all processors (walls are small)
            const polyPatch& pp = patches[patchi];
            List<pointField> procPoints(Pstream::nProcs());
            List<faceList> procFaces(Pstream::nProcs());
            procPoints[Pstream::myProcNo()] = pp.localPoints();
            procFaces[Pstream::myProcNo()] = pp.localFaces();
            Pstream::gatherList(procPoints);
            Pstream::gatherList(procFaces);
            Pstream::scatterList(procPoints);
            Pstream::scatterList(procFaces);

            dem::demTriSurface surf;
            surf.material = mat;
            surf.motion = motion;
            label offset = 0;
            forAll(procPoints, proci)
            {
                for (const point& p : procPoints[proci])
                {
                    surf.points.push_back(toVec3(p));
                }
                for (const face& f : procFaces[proci])
                {
                    // fan from the first vertex: exact for planar faces
                    for (label k = 1; k + 1 < f.size(); ++k)
                    {
                        surf.triangles.push_back
                        ({{
                            int(offset + f[0]),
                            int(offset + f[k]),
                            int(offset + f[k + 1])
                        }});
                    }
                }
                offset += procPoints[proci].size();
            }
            // Points shared between processors are duplicated: harmless for
            // contacts (each triangle is tested), except that an edge seen
            // from two processors' copies could count twice; merge them.
            if (Pstream::parRun())
            {
                pointField pts(surf.points.size());
                forAll(pts, i)
                {
                    pts[i] = point(surf.points[i][0], surf.points[i][1], surf.points[i][2]);
                }
                labelList oldToNew;
                pointField merged;
                const scalar tol = 1e-9*mag(boundBox(pts).span());
                Foam::mergePoints(pts, tol, false, oldToNew, merged);
                surf.points.clear();
                for (const point& p : merged) surf.points.push_back(toVec3(p));
                for (auto& t : surf.triangles)
                {
                    for (int& v : t) v = int(oldToNew[v]);
                }
            }
            walls.addSurface(surf);
        }
        else
        {
            FatalIOErrorInFunction(d)
                << "Unknown wall 'geometry' " << geometry
                << "; allowed: patch cylinder plane" << exit(FatalIOError);
        }
    }
}
