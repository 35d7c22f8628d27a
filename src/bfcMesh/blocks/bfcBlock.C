/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bfcBlock.H"
#include "demKeywordCheck.H"
#include "unitConversion.H"

const Foam::FixedList<Foam::word, 6> Foam::bfc::block::faceNames
({"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"});

const Foam::label Foam::bfc::block::faceCorners[6][4] =
{
    {0, 4, 7, 3},
    {1, 2, 6, 5},
    {0, 1, 5, 4},
    {3, 7, 6, 2},
    {0, 3, 2, 1},
    {4, 5, 6, 7}
};

const Foam::label Foam::bfc::block::edgeCorners[12][2] =
{
    {0, 1}, {3, 2}, {7, 6}, {4, 5},
    {0, 3}, {1, 2}, {5, 6}, {4, 7},
    {0, 4}, {1, 5}, {2, 6}, {3, 7}
};


Foam::label Foam::bfc::block::cornerBit(const label c, const label d)
{
    static const label bits[8][3] =
    {
        {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
        {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}
    };
    return bits[c][d];
}


Foam::label Foam::bfc::block::faceNumber(const word& name)
{
    forAll(faceNames, f)
    {
        if (faceNames[f] == name) return f;
    }
    return -1;
}


Foam::bfc::block::block
(
    const word& name,
    const dictionary& dict,
    const pointField& vertices
)
:
    name_(name),
    vertices_(dict.get<FixedList<label, 8>>("vertices")),
    n_(dict.get<FixedList<label, 3>>("cells")),
    grading_(dict.getOrDefault<FixedList<scalar, 3>>
    (
        "grading", FixedList<scalar, 3>(1.0)
    )),
    subDomains_(1, 0)
{
    checkDemKeywords
    (
        dict, {"vertices", "cells", "grading", "attraction", "subDomain"},
        "bfcMeshDict block " + name_, false
    );
    forAll(vertices_, c)
    {
        if (vertices_[c] < 0 || vertices_[c] >= vertices.size())
        {
            FatalIOErrorInFunction(dict)
                << "block " << name_ << ": keyword 'vertices': label "
                << vertices_[c] << " out of range 0.." << vertices.size() - 1
                << exit(FatalIOError);
        }
        for (label c2 = 0; c2 < c; ++c2)
        {
            if (vertices_[c2] == vertices_[c])
            {
                FatalIOErrorInFunction(dict)
                    << "block " << name_ << ": keyword 'vertices': degenerate"
                    << " block, vertex " << vertices_[c] << " repeated at"
                    << " corners " << c2 << " and " << c
                    << exit(FatalIOError);
            }
        }
    }

    forAll(n_, d)
    {
        if (n_[d] < 1)
        {
            FatalIOErrorInFunction(dict)
                << "block " << name_ << ": keyword 'cells': count " << n_[d]
                << " in direction " << d << " must be >= 1"
                << exit(FatalIOError);
        }
        if (grading_[d] <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "block " << name_ << ": keyword 'grading': ratio "
                << grading_[d] << " must be > 0" << exit(FatalIOError);
        }
    }

    // Corner check: the three edges leaving every corner (oriented along
    // +xi) must form a right-handed frame of non-vanishing volume
    for (label c = 0; c < 8; ++c)
    {
        vector e[3];
        for (label d = 0; d < 3; ++d)
        {
            // the corner differing from c only in bit d
            label other = -1;
            for (label c2 = 0; c2 < 8; ++c2)
            {
                bool ok = true;
                for (label d2 = 0; d2 < 3; ++d2)
                {
                    const bool same = cornerBit(c2, d2) == cornerBit(c, d2);
                    if ((d2 == d) == same) ok = false;
                }
                if (ok) other = c2;
            }
            e[d] = vertices[vertices_[other]] - vertices[vertices_[c]];
            if (cornerBit(c, d) == 1) e[d] = -e[d];
        }
        const scalar l = mag(e[0])*mag(e[1])*mag(e[2]);
        const scalar J = l > VSMALL ? ((e[0] ^ e[1]) & e[2])/l : 0;
        if (J < 1e-3)
        {
            FatalIOErrorInFunction(dict)
                << "block " << name_ << ": keyword 'vertices': "
                << (J < -1e-3 ? "inverted" : "degenerate")
                << " corner " << c << " (vertex " << vertices_[c]
                << ", scaled Jacobian " << J << ")" << nl
                << "    the vertices must follow the blockMesh hex order"
                << " (right-handed)" << exit(FatalIOError);
        }
    }

    // Sub-domain: a label or 4 labels (split by nearest xMin xMax yMin yMax)
    const entry* sdEntry = dict.findEntry("subDomain", keyType::LITERAL);
    if (sdEntry)
    {
        ITstream& is = sdEntry->stream();
        token t(is);
        is.putBack(t);
        if (t.isNumber())
        {
            subDomains_ = labelList(1, readLabel(is));
        }
        else
        {
            is >> subDomains_;
        }
        if (subDomains_.size() != 1 && subDomains_.size() != 4)
        {
            FatalIOErrorInFunction(dict)
                << "block " << name_ << ": keyword 'subDomain' needs a label"
                << " or 4 labels (xMin xMax yMin yMax), got " << subDomains_
                << exit(FatalIOError);
        }
        forAll(subDomains_, i)
        {
            if (subDomains_[i] < 0)
            {
                FatalIOErrorInFunction(dict)
                    << "block " << name_ << ": keyword 'subDomain' must be"
                    << " >= 0" << exit(FatalIOError);
            }
        }
    }

    if (dict.isDict("attraction"))
    {
        const dictionary& aDict = dict.subDict("attraction");
        for (const entry& e : aDict)
        {
            if (!e.isDict()) continue;
            const dictionary& d = e.dict();
            checkDemKeywords
            (
                d, {"face", "amplitude", "decay"},
                "bfcMeshDict block " + name_ + " attraction " + e.keyword(), false
            );
            const word faceName(d.get<word>("face"));
            attraction a;
            a.face = faceNumber(faceName);
            if (a.face < 0)
            {
                FatalIOErrorInFunction(d)
                    << "block " << name_ << ": attraction " << e.keyword()
                    << ": unknown keyword 'face' value " << faceName << nl
                    << "Allowed values: " << faceNames << exit(FatalIOError);
            }
            a.amplitude = d.get<scalar>("amplitude");
            a.decay = d.getOrDefault<scalar>("decay", 5);
            attraction_.append(a);
        }
    }

    points_.setSize(nPoints(), Zero);
}


Foam::FixedList<Foam::label, 3> Foam::bfc::block::cornerIJK
(
    const label c
) const
{
    FixedList<label, 3> ijk;
    for (label d = 0; d < 3; ++d)
    {
        ijk[d] = cornerBit(c, d)*n_[d];
    }
    return ijk;
}


Foam::label Foam::bfc::block::localCorner(const label v) const
{
    forAll(vertices_, c)
    {
        if (vertices_[c] == v) return c;
    }
    return -1;
}


Foam::face Foam::bfc::block::faceVertices(const label f) const
{
    face fv(4);
    for (label i = 0; i < 4; ++i)
    {
        fv[i] = vertices_[faceCorners[f][i]];
    }
    return fv;
}


Foam::label Foam::bfc::block::findFace(const face& f) const
{
    for (label fi = 0; fi < 6; ++fi)
    {
        if (face::sameVertices(faceVertices(fi), f)) return fi;
    }
    return -1;
}


Foam::label Foam::bfc::block::subDomain
(
    const label i,
    const label j,
    const label
) const
{
    if (subDomains_.size() == 1)
    {
        return subDomains_[0];
    }

    // the sector of the cell centre seen from the middle of the (xi_1, xi_2)
    // square: [-45, 45) deg xMax, [45, 135) yMax, [135, 225) xMin,
    // [225, 315) yMin. The half-open sectors share the diagonal cells out
    // evenly (one diagonal each).
    const scalar u = (i + 0.5)/n_[0] - 0.5;
    const scalar v = (j + 0.5)/n_[1] - 0.5;
    scalar angle = radToDeg(std::atan2(v, u)) + 45 + 1e-9;
    if (angle < 0) angle += 360;
    static const label sectorFace[4] = {1, 3, 0, 2};
    const label best = sectorFace[min(label(angle/90), label(3))];
    return subDomains_[best];
}
