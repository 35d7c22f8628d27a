/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcMeshDescription.H"
#include "HashSet.H"
#include "demKeywordCheck.H"

Foam::bfc::meshDescription::meshDescription(const dictionary& dict)
:
    dict_(dict),
    scale_(dict.getOrDefault<scalar>("convertToMeters", 1)),
    vertices_(dict.get<pointField>("vertices"))
{
    // the top level also holds the user's macros (n, nr, nz): only entries
    // that resemble a keyword without being one are refused
    checkDemKeywordTypos
    (
        dict,
        {"convertToMeters", "vertices", "blocks", "edges", "surfaces", "patches", "elliptic"},
        "bfcMeshDict"
    );
    if (!dict.isDict("blocks"))
    {
        FatalIOErrorInFunction(dict)
            << "keyword 'blocks' (a sub-dictionary of named blocks) missing"
            << exit(FatalIOError);
    }

    for (const entry& e : dict.subDict("blocks"))
    {
        if (!e.isDict()) continue;
        blocks_.append(new block(e.keyword(), e.dict(), vertices_));
    }
    if (blocks_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "keyword 'blocks' holds no block" << exit(FatalIOError);
    }

    readEdges();
    readSurfaces();
    readPatches();
}


void Foam::bfc::meshDescription::readEdges()
{
    if (!dict_.isDict("edges")) return;

    for (const entry& e : dict_.subDict("edges"))
    {
        if (!e.isDict()) continue;
        autoPtr<curvedEdge> ce = curvedEdge::New(e.keyword(), vertices_, e.dict());
        const edge key(ce->start(), ce->end());
        if (edgeIndex_.found(key))
        {
            FatalIOErrorInFunction(e.dict())
                << "edge " << e.keyword() << ": keyword 'vertices' " << key
                << " already used by edge " << edges_[edgeIndex_[key]].name()
                << exit(FatalIOError);
        }
        edgeIndex_.insert(key, edges_.size());
        edges_.append(ce.ptr());
    }
}


void Foam::bfc::meshDescription::readSurfaces()
{
    if (!dict_.isDict("surfaces")) return;

    for (const entry& e : dict_.subDict("surfaces"))
    {
        if (!e.isDict()) continue;
        surfaces_.append(surface::New(e.keyword(), e.dict()).ptr());
    }
}


void Foam::bfc::meshDescription::readPatches()
{
    if (!dict_.isDict("patches"))
    {
        FatalIOErrorInFunction(dict_)
            << "keyword 'patches' (a sub-dictionary of named patches) missing"
            << exit(FatalIOError);
    }

    static const wordHashSet allowedTypes
    ({"patch", "wall", "cyclic", "symmetryPlane", "symmetry", "empty"});

    facePatch_.setSize(blocks_.size(), FixedList<label, 6>(-1));

    const dictionary& pDicts = dict_.subDict("patches");
    for (const entry& e : pDicts)
    {
        if (!e.isDict()) continue;
        const dictionary& pd = e.dict();

        patchInfo p;
        p.name = e.keyword();
        p.type = pd.get<word>("type");
        p.surface = -1;
        // only what is read here: a misspelt 'project' would silently leave
        // the patch unprojected
        wordList valid({"type", "faces", "project"});
        if (p.type == "cyclic") valid.append("neighbourPatch");
        checkDemKeywords(pd, valid, "patch " + p.name, false);

        if (!allowedTypes.found(p.type))
        {
            FatalIOErrorInFunction(pd)
                << "patch " << p.name << ": unknown keyword 'type' value "
                << p.type << nl << "Allowed values: " << allowedTypes.sortedToc()
                << exit(FatalIOError);
        }

        if (p.type == "cyclic")
        {
            p.neighbourPatch = pd.get<word>("neighbourPatch");
            if (!pDicts.isDict(p.neighbourPatch))
            {
                FatalIOErrorInFunction(pd)
                    << "patch " << p.name << ": keyword 'neighbourPatch' names"
                    << " a missing patch " << p.neighbourPatch << nl
                    << "Patches: " << pDicts.toc() << exit(FatalIOError);
            }
        }

        word surfName;
        if (pd.readIfPresent("project", surfName))
        {
            forAll(surfaces_, s)
            {
                if (surfaces_[s].name() == surfName) p.surface = s;
            }
            if (p.surface < 0)
            {
                wordList names(surfaces_.size());
                forAll(surfaces_, s) names[s] = surfaces_[s].name();
                FatalIOErrorInFunction(pd)
                    << "patch " << p.name << ": keyword 'project' names a"
                    << " missing surface " << surfName << nl
                    << "Surfaces: " << names << exit(FatalIOError);
            }
        }

        const faceList faces(pd.get<faceList>("faces"));
        const label patchi = patches_.size();
        for (const face& f : faces)
        {
            label found = -1;
            forAll(blocks_, b)
            {
                const label fi = f.size() == 4 ? blocks_[b].findFace(f) : -1;
                if (fi < 0) continue;
                found = b;
                if (facePatch_[b][fi] >= 0)
                {
                    FatalIOErrorInFunction(pd)
                        << "patch " << p.name << ": keyword 'faces': face "
                        << f << " (block " << blocks_[b].name() << " face "
                        << block::faceNames[fi] << ") is already in patch "
                        << patches_[facePatch_[b][fi]].name
                        << exit(FatalIOError);
                }
                facePatch_[b][fi] = patchi;
                p.blockFaces.append(labelPair(b, fi));
            }
            if (found < 0)
            {
                FatalIOErrorInFunction(pd)
                    << "patch " << p.name << ": keyword 'faces': face " << f
                    << " is not a face of any block" << exit(FatalIOError);
            }
        }

        if (p.surface >= 0)
        {
            for (const labelPair& bf : p.blockFaces)
            {
                const face fv = blocks_[bf.first()].faceVertices(bf.second());
                forAll(fv, i)
                {
                    const edge key(fv[i], fv.nextLabel(i));
                    if (edgeIndex_.found(key)) continue;
                    labelList& s = edgeSurfaces_(key);
                    if (!s.found(p.surface)) s.append(p.surface);
                }
            }
        }

        patches_.append(p);
    }
}


Foam::label Foam::bfc::meshDescription::faceSurface
(
    const label b,
    const label f
) const
{
    const label p = facePatch_[b][f];
    return p >= 0 ? patches_[p].surface : -1;
}


const Foam::bfc::curvedEdge* Foam::bfc::meshDescription::findEdge
(
    const label a,
    const label b
) const
{
    const auto iter = edgeIndex_.cfind(edge(a, b));
    return iter.found() ? &edges_[*iter] : nullptr;
}


const Foam::labelList& Foam::bfc::meshDescription::edgeSurfaces
(
    const label a,
    const label b
) const
{
    static const labelList none;
    const auto iter = edgeSurfaces_.cfind(edge(a, b));
    return iter.found() ? *iter : none;
}


Foam::label Foam::bfc::meshDescription::nSubDomains() const
{
    label n = 0;
    for (const block& b : blocks_)
    {
        for (const label s : b.subDomains()) n = max(n, s + 1);
    }
    return n;
}
