/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demWallPatches.H"
#include "demErrors.H"
#include "demSpeciesDict.H"
#include "wallPolyPatch.H"
#include "mathematicalConstants.H"
#include "Tuple2.H"
#include "Map.H"
#include "labelIOList.H"
#include "HashSet.H"

#include <algorithm>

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

//- The faces of wall patch 'patchi' as a triangulated surface, numbered as
//  in the undecomposed mesh (so that every decomposition evaluates the same
//  triangles in the same order): in parallel the processors' faces and
//  points are put back in their global order through the face and point
//  addressing that decomposePar writes.
Foam::dem::demTriSurface patchSurface(const Foam::fvMesh& mesh, Foam::label patchi)
{
    using namespace Foam;
    const polyPatch& pp = mesh.boundaryMesh()[patchi];

    // Global face label and global point labels of this processor's faces
    labelList faceOrder(pp.size());
    faceList faces(pp.size());
    pointField pts(mesh.points());
    labelList pointGlobal(identity(mesh.nPoints()));
    forAll(pp, i) faceOrder[i] = pp.start() + i;

    if (Pstream::parRun())
    {
        const fileName dir = mesh.time().path()/mesh.facesInstance()/polyMesh::meshSubDir;
        IOobject faceIO
        (
            "faceProcAddressing", mesh.facesInstance(), polyMesh::meshSubDir,
            mesh, IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        IOobject pointIO
        (
            "pointProcAddressing", mesh.facesInstance(), polyMesh::meshSubDir,
            mesh, IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        label ok = faceIO.typeHeaderOk<labelIOList>(true)
                && pointIO.typeHeaderOk<labelIOList>(true) ? 1 : 0;
        reduce(ok, minOp<label>());
        if (!ok)
        {
            FatalErrorInFunction
                << "Wall patch " << pp.name() << ": the parallel DEM needs the "
                << "faceProcAddressing and pointProcAddressing of decomposePar "
                << "in " << dir << " to number the wall as the undecomposed "
                << "mesh does" << exit(FatalError);
        }
        const labelIOList faceAddr(faceIO);
        const labelIOList pointAddr(pointIO);
        forAll(pp, i) faceOrder[i] = mag(faceAddr[pp.start() + i]) - 1;
        pointGlobal = pointAddr;
    }
    forAll(pp, i)
    {
        const face& f = pp[i];
        faces[i] = face(labelList(f.size()));
        forAll(f, k) faces[i][k] = pointGlobal[f[k]];
    }
    // coordinates by global point label
    List<Tuple2<label, point>> usedPoints;
    {
        labelHashSet used;
        for (const face& f : pp) for (const label p : f) used.insert(p);
        for (const label p : used.sortedToc())
        {
            usedPoints.append(Tuple2<label, point>(pointGlobal[p], pts[p]));
        }
    }

    // All processors' parts, in global face order
    List<labelList> procOrder(Pstream::nProcs());
    List<faceList> procFaces(Pstream::nProcs());
    List<List<Tuple2<label, point>>> procPoints(Pstream::nProcs());
    procOrder[Pstream::myProcNo()] = faceOrder;
    procFaces[Pstream::myProcNo()] = faces;
    procPoints[Pstream::myProcNo()] = usedPoints;
    Pstream::gatherList(procOrder);
    Pstream::gatherList(procFaces);
    Pstream::gatherList(procPoints);
    Pstream::scatterList(procOrder);
    Pstream::scatterList(procFaces);
    Pstream::scatterList(procPoints);

    Map<point> coords;
    for (const auto& list : procPoints) for (const auto& t : list) coords.set(t.first(), t.second());
    DynamicList<Tuple2<label, face>> all;
    forAll(procFaces, proci)
    {
        forAll(procFaces[proci], i)
        {
            all.append(Tuple2<label, face>(procOrder[proci][i], procFaces[proci][i]));
        }
    }
    std::sort
    (
        all.begin(), all.end(),
        [](const Tuple2<label, face>& a, const Tuple2<label, face>& b)
        { return a.first() < b.first(); }
    );

    // Points numbered by first appearance, as primitivePatch::localPoints
    dem::demTriSurface surf;
    Map<label> local;
    for (const auto& t : all)
    {
        const face& f = t.second();
        for (const label g : f)
        {
            if (local.insert(g, label(surf.points.size())))
            {
                surf.points.push_back(toVec3(coords[g]));
            }
        }
        // fan from the first vertex: exact for planar faces
        for (label k = 1; k + 1 < f.size(); ++k)
        {
            surf.triangles.push_back
            ({{int(local[f[0]]), int(local[f[k]]), int(local[f[k + 1]])}});
        }
    }
    return surf;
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
        checkDemKeywords
        (
            d, {"E", "nu", "e", "mu", "muR", "kn", "rigid"},
            "Wall material " + w.name, false
        );
        w.rigid = d.getOrDefault<bool>("rigid", false);
        // a rigid wall has no compliance: E and nu are not needed
        w.youngsModulus = w.rigid ? d.getOrDefault<scalar>("E", 0) : d.get<scalar>("E");
        w.poissonRatio = w.rigid ? d.getOrDefault<scalar>("nu", 0.3) : d.get<scalar>("nu");
        w.restitution = d.get<scalar>("e");
        w.friction = d.get<scalar>("mu");
        w.rollingFriction = d.getOrDefault<scalar>("muR", 0);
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


Foam::word Foam::demWallMotionName(const dictionary& dict)
{
    return dict.getOrDefault<word>("motion", "fixed");
}


Foam::word Foam::demWallGeometryName(const dictionary& dict)
{
    return dict.getOrDefault<word>("geometry", "patch");
}


const Foam::wordList& Foam::demWallChoiceKeywords()
{
    static const wordList keys
    {
        "U", "axis", "origin", "omega", "revolutionsPerSecond", "startTime",
        "radius", "point", "normal"
    };
    return keys;
}


Foam::wordList Foam::demWallMotionKeywords(const word& motion)
{
    // a fixed wall has no motion to start: startTime only for the others
    if (motion == "translating") return {"U", "startTime"};
    if (motion == "rotating") return {"origin", "axis", "omega", "revolutionsPerSecond", "startTime"};
    return {};
}


Foam::wordList Foam::demWallGeometryKeywords(const word& geometry)
{
    // a patch wall is the mesh's faces: no keywords of its own
    if (geometry == "cylinder") return {"origin", "axis", "radius"};
    if (geometry == "plane") return {"point", "normal"};
    return {};
}


Foam::dem::demWallMotion Foam::readDemWallMotion(const dictionary& dict)
{
    dem::demWallMotion m;
    const word motion = demWallMotionName(dict);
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


void Foam::applyDemWallMotions
(
    const List<demScheduledMotion>& motions,
    scalar time,
    dem::demWalls& walls
)
{
    for (const demScheduledMotion& m : motions)
    {
        const dem::demWallMotion now =
            time >= m.startTime ? m.motion : dem::demWallMotion();
        switch (m.type)
        {
            case demScheduledMotion::kind::plane:
                walls.planes[m.index].motion = now; break;
            case demScheduledMotion::kind::cylinder:
                walls.cylinders[m.index].motion = now; break;
            case demScheduledMotion::kind::surface:
                walls.surfaces[m.index].motion = now; break;
        }
    }
}


Foam::List<Foam::demScheduledMotion> Foam::addDemWallPatches
(
    const fvMesh& mesh,
    const dictionary& cloudDict,
    const HashTable<label>& materials,
    dem::demWalls& walls
)
{
    DynamicList<demScheduledMotion> scheduled;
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
        // the keywords of every motion and geometry (readDemWallMotion and below;
        // those of another motion or geometry are reported by demUnusedEntries)
        wordList valid{"material", "motion"};
        valid.append(demWallChoiceKeywords());
        valid.append("geometry");
        checkDemKeywords(d, valid, "Wall " + patchName, false);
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
        const scalar startTime = d.getOrDefault<scalar>("startTime", -GREAT);

        const word geometry = demWallGeometryName(d);
        if (geometry == "cylinder")
        {
            const label i = walls.addCylinder
            (
                toVec3(d.get<vector>("origin")), toVec3(unitVector(d, "axis")),
                readPositiveScalar(d, "radius"), true, mat, motion
            );
            scheduled.append({demScheduledMotion::kind::cylinder, i, motion, startTime});
        }
        else if (geometry == "plane")
        {
            const label i = walls.addPlane
            (
                toVec3(d.get<vector>("point")), toVec3(unitVector(d, "normal")),
                mat, motion
            );
            scheduled.append({demScheduledMotion::kind::plane, i, motion, startTime});
        }
        else if (geometry == "patch")
        {
            dem::demTriSurface surf = patchSurface(mesh, patchi);
            surf.material = mat;
            surf.motion = motion;
            const label i = walls.addSurface(surf);
            scheduled.append({demScheduledMotion::kind::surface, i, motion, startTime});
        }
        else
        {
            FatalIOErrorInFunction(d)
                << "Unknown wall 'geometry' " << geometry
                << "; allowed: patch cylinder plane" << exit(FatalIOError);
        }
    }
    return List<demScheduledMotion>(scheduled);
}
