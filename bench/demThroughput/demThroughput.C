/*---------------------------------------------------------------------------*\
    demFoam: CFD-DEM for OpenFOAM v1912
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    demThroughput

Description
    Benchmark driver of the DEM kernel: a dense rotating drum (no fluid).
    The drum (radius R, length 2R, axis y, period 2 s) is sized so that the
    N beads (d = 3 mm, glass-like, Hertz-Mindlin with tangential history,
    e = 0.5, mu = 0.5, E = 5e7 Pa) fill ~35 % of it; beads start on an FCC
    lattice (neighbours 1.0005 d apart) in its lower part, a dense bed that
    gravity compresses during the warm-up steps.

    Prints one line "RESULT key=value ..." with particle-steps/s, contacts
    per particle, memory and a hash of the final state (stateHash: equal
    for two builds whose arithmetic is bitwise the same). With -liggghts DIR it also writes the same
    scene for LIGGGHTS 3.8 (data file, STL drum, input script in.drum) and
    for LAMMPS (input script in.drum.lammps, analytic rotating cylinder) to
    DIR.

Usage
    demThroughput -n N [-steps S] [-warmup W] [-wall cylinder|mesh]
        [-model hertzMindlin|linearSpringDashpot] [-liggghts DIR] [-facets F]
        [-reorder n]   (Morton reordering of the storage every n list builds,
                        default 0: never)
        [-ids lattice|shuffled]   (ids in fill order, or shuffled as in a
                        bed that has mixed: the same scene, partners spread
                        over memory; the storage is then in id order)
        [-prefetchFrom n]   (the kernel's prefetchMinParticles)
        [-orderKeys n]   (spatialSumOrder, new order keys every n steps;
                        default 0: the id order)
        [-save FILE]   (the state at the end, in id order: positions,
                        velocities and spins with 17 digits, for -start)
        [-start FILE]  (start from a saved state instead of the lattice:
                        the same N; the peers' scene gets the same state,
                        without springs, as ours)
        [-progress K]  (print the contacts per particle every K timed steps)
\*---------------------------------------------------------------------------*/
#include "demSystem.H"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>
#include <sys/resource.h>
#include <xmmintrin.h>

using namespace Foam::dem;

namespace
{
const double d = 0.003;
const double rho = 2500;
const double E = 5e7;
const double nu = 0.3;
const double e = 0.5;
const double mu = 0.5;
const double period = 2.0;
const double dt = 1e-5;

double cpuSeconds()
{
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec)
        + 1e-6*double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

long maxRssKb()
{
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

//- Drum surface: side (nf facets around, rings along y) and two end caps
demTriSurface drumMesh(double R, double L, int nf)
{
    demTriSurface s;
    const int nRing = std::max(1, int(std::round(L/(2*pi*R/nf))));
    for (int j = 0; j <= nRing; ++j)
        for (int i = 0; i < nf; ++i)
        {
            const double a = 2*pi*i/nf;
            s.points.push_back(vec3(R*std::cos(a), L*j/nRing, R*std::sin(a)));
        }
    for (int j = 0; j < nRing; ++j)
        for (int i = 0; i < nf; ++i)
        {
            const int p0 = j*nf + i, p1 = j*nf + (i + 1) % nf;
            const int p2 = p0 + nf, p3 = p1 + nf;
            s.triangles.push_back({{p0, p1, p3}});
            s.triangles.push_back({{p0, p3, p2}});
        }
    for (int c = 0; c < 2; ++c)
    {
        const int centre = int(s.points.size());
        s.points.push_back(vec3(0, c*L, 0));
        for (int i = 0; i < nf; ++i)
        {
            const int p0 = c*nRing*nf + i, p1 = c*nRing*nf + (i + 1) % nf;
            s.triangles.push_back({{centre, p0, p1}});
        }
    }
    return s;
}

void writeStl(const demTriSurface& s, const std::string& file)
{
    std::ofstream os(file);
    os.precision(10);
    os << "solid drum\n";
    for (const auto& t : s.triangles)
    {
        const vec3& a = s.points[t[0]];
        const vec3& b = s.points[t[1]];
        const vec3& c = s.points[t[2]];
        const vec3 n = (b - a).cross(c - a).normalized();
        os << " facet normal " << n[0] << ' ' << n[1] << ' ' << n[2] << "\n  outer loop\n";
        for (const vec3* p : {&a, &b, &c})
        {
            os << "   vertex " << (*p)[0] << ' ' << (*p)[1] << ' ' << (*p)[2] << '\n';
        }
        os << "  endloop\n endfacet\n";
    }
    os << "endsolid drum\n";
}

//- Storage indices in increasing particle id (the state file's and the
//  state hash's order)
std::vector<std::size_t> idOrder(const demParticles& P)
{
    std::vector<std::size_t> byId(P.size());
    for (std::size_t i = 0; i < byId.size(); ++i) byId[i] = i;
    std::sort(byId.begin(), byId.end(),
        [&](std::size_t i, std::size_t j) { return P.id[i] < P.id[j]; });
    return byId;
}

//- The state file of -save / -start: a header line "demThroughput state
//  N R", then per particle, in id order: id x y z vx vy vz wx wy wz
bool writeState(const std::string& file, const demSystem& sys, double R)
{
    const demParticles& P = sys.particles();
    const std::vector<std::size_t> byId = idOrder(P);
    std::FILE* f = std::fopen(file.c_str(), "w");
    if (!f)
    {
        std::fprintf(stderr, "-save %s: cannot write the file\n", file.c_str());
        return false;
    }
    std::fprintf(f, "demThroughput state %zu %.17g\n", P.size(), R);
    for (const std::size_t i : byId)
    {
        std::fprintf(f, "%llu", static_cast<unsigned long long>(P.id[i]));
        for (const vec3* q : {&P.x[i], &P.v[i], &P.omega[i]})
        {
            std::fprintf(f, " %.17g %.17g %.17g", (*q)[0], (*q)[1], (*q)[2]);
        }
        std::fprintf(f, "\n");
    }
    const bool ok = std::fclose(f) == 0;
    if (!ok) std::fprintf(stderr, "-save %s: write failed (disk full?)\n", file.c_str());
    return ok;
}

//- Read a state written by writeState for N particles in a drum of radius R
//  (another N or R: refused; ids must be 1..N in order)
bool readState
(
    const std::string& file, long N, double R, std::vector<std::array<double, 9>>& state
)
{
    std::ifstream in(file);
    if (!in)
    {
        std::fprintf(stderr, "-start %s: cannot open the file\n", file.c_str());
        return false;
    }
    std::string w1, w2;
    long n = -1;
    double r = 0;
    if (!(in >> w1 >> w2 >> n >> r) || w1 != "demThroughput" || w2 != "state")
    {
        std::fprintf(stderr, "-start %s: not a state file of demThroughput -save\n",
            file.c_str());
        return false;
    }
    if (n != N || std::abs(r - R) > 1e-12*R)
    {
        std::fprintf(stderr, "-start %s: the state of %ld particles in a drum of radius %g m,"
            " not of -n %ld (radius %g m)\n", file.c_str(), n, r, N, R);
        return false;
    }
    state.assign(std::size_t(N), {});
    for (long i = 0; i < N; ++i)
    {
        unsigned long long id = 0;
        in >> id;
        for (double& q : state[std::size_t(i)]) in >> q;
        if (!in || id != static_cast<unsigned long long>(i + 1))
        {
            std::fprintf(stderr, "-start %s: line %ld: expected particle %ld with 9 numbers\n",
                file.c_str(), i + 2, i + 1);
            return false;
        }
    }
    return true;
}
} // namespace

int main(int argc, char** argv)
{
    long N = 300, steps = 2000, warmup = 2000;
    int facets = 0;
    int reorder = 0;
    std::string ids = "lattice";
    long prefetchFrom = -1;
    long orderKeys = 0;
    std::string wall = "cylinder", model = "hertzMindlin", ligDir;
    std::string saveFile, startFile;
    long progress = 0;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string k = argv[i], v = argv[i + 1];
        if (k == "-n") N = std::atol(v.c_str());
        else if (k == "-steps") steps = std::atol(v.c_str());
        else if (k == "-warmup") warmup = std::atol(v.c_str());
        else if (k == "-wall") wall = v;
        else if (k == "-model") model = v;
        else if (k == "-liggghts") ligDir = v;
        else if (k == "-facets") facets = std::atoi(v.c_str());
        else if (k == "-reorder") reorder = std::atoi(v.c_str());
        else if (k == "-ids") ids = v;
        else if (k == "-prefetchFrom") prefetchFrom = std::atol(v.c_str());
        else if (k == "-orderKeys") orderKeys = std::atol(v.c_str());
        else if (k == "-save") saveFile = v;
        else if (k == "-start") startFile = v;
        else if (k == "-progress") progress = std::atol(v.c_str());
        else
        {
            std::fprintf(stderr, "unknown option %s\n", k.c_str());
            return 1;
        }
    }
    if (std::getenv("DEM_FTZ")) _mm_setcsr(_mm_getcsr() | 0x8040);
    const long rss0 = maxRssKb();

    // drum size: bed = N v_p/0.6 = 40 % of pi R^2 (2R)
    const double vp = pi*d*d*d/6;
    const double R = std::cbrt(N*vp/0.6/0.4/(2*pi));
    const double L = 2*R;
    if (facets <= 0) facets = std::max(24, int(2*pi*R/(1.5*d)));

    demSpeciesTable t;
    speciesParams s;
    s.name = "beads";
    s.diameter = d;
    s.density = rho;
    s.youngsModulus = E;
    s.poissonRatio = nu;
    s.restitution = e;
    s.friction = mu;
    t.addSpecies(s);
    wallMaterial w;
    w.name = "drum";
    w.youngsModulus = E;
    w.poissonRatio = nu;
    w.restitution = e;
    w.friction = mu;
    t.addWallMaterial(w);

    demSettings set;
    set.contactModel = model;
    set.gravity = vec3(0, 0, -9.81);
    set.skinFactor = 0.1;
    set.reorderInterval = reorder;
    if (prefetchFrom >= 0) set.prefetchMinParticles = std::size_t(prefetchFrom);
    set.spatialSumOrder = orderKeys > 0;
    set.deterministicSum = std::getenv("DEM_SCATTER") == nullptr;
    demSystem sys(t, set);
    demWallMotion rot;
    rot.Omega = vec3(0, 2*pi/period, 0);
    const demTriSurface mesh = drumMesh(R, L, facets);
    if (wall == "mesh")
    {
        demTriSurface m = mesh;
        m.motion = rot;
        sys.walls().addSurface(m);
    }
    else
    {
        sys.walls().addCylinder(vec3::Zero(), vec3::UnitY(), R, true, 0, rot);
        sys.walls().addPlane(vec3::Zero(), vec3::UnitY(), 0, rot);
        sys.walls().addPlane(vec3(0, L, 0), -vec3::UnitY(), 0, rot);
    }

    // FCC lattice sites (nearest neighbours 1.0005 d apart: a dense bed that
    // is compressed by gravity at once) inside the drum, lowest first
    const double a = std::sqrt(2.0)*1.0005*d;
    const vec3 basis[4] = {vec3(0, 0, 0), vec3(0.5, 0.5, 0), vec3(0.5, 0, 0.5), vec3(0, 0.5, 0.5)};
    std::vector<vec3> sites;
    // inscribed radius of the faceted drum minus a margin
    const double Rin = R*std::cos(pi/facets) - 0.5*d - 0.05*d;
    for (double z = -Rin; z <= Rin; z += a)
        for (double x = -Rin; x <= Rin; x += a)
            for (double y = 0.55*d; y <= L - 0.55*d; y += a)
                for (const vec3& b : basis)
                {
                    const vec3 p = vec3(x, y, z) + a*b;
                    if (p[0]*p[0] + p[2]*p[2] > Rin*Rin || p[1] > L - 0.55*d) continue;
                    sites.push_back(p);
                }
    std::stable_sort(sites.begin(), sites.end(),
        [](const vec3& p, const vec3& q) { return p[2] < q[2]; });
    if (long(sites.size()) < N)
    {
        std::fprintf(stderr, "only %zu sites for %ld particles\n", sites.size(), N);
        return 1;
    }
    std::uint64_t seed = 1234567;
    auto rnd = [&]()
    {
        seed = seed*6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11)/double(1ull << 53) - 0.5;
    };
    // ids: in lattice order (lowest first, as a fresh fill), or shuffled (a
    // mixed bed, whose id order no longer follows the positions)
    std::vector<particleId> idOf(N);
    for (long i = 0; i < N; ++i) idOf[i] = particleId(i + 1);
    if (ids == "shuffled")
    {
        // a generator of its own: the scene is the lattice one but for the ids
        std::uint64_t shuffleSeed = 7654321;
        for (long i = N - 1; i > 0; --i)
        {
            shuffleSeed = shuffleSeed*6364136223846793005ull + 1442695040888963407ull;
            std::swap(idOf[i], idOf[long((shuffleSeed >> 11) % std::uint64_t(i + 1))]);
        }
    }
    if (ids != "lattice" && ids != "shuffled")
    {
        std::fprintf(stderr, "-ids %s: expected lattice or shuffled\n", ids.c_str());
        return 1;
    }
    // the start: positions, velocities, spins
    std::vector<std::array<double, 9>> init;
    if (startFile.empty())
    {
        for (long i = 0; i < N; ++i)
        {
            const vec3 v(0.01*rnd(), 0.01*rnd(), 0.01*rnd());
            sites[i] += 2e-4*d*vec3(rnd(), rnd(), rnd());   // break the lattice symmetry
            init.push_back({{sites[i][0], sites[i][1], sites[i][2], v[0], v[1], v[2], 0, 0, 0}});
        }
    }
    else if (ids != "lattice")
    {
        std::fprintf(stderr, "-start %s: only with -ids lattice (the file holds the ids)\n",
            startFile.c_str());
        return 1;
    }
    else if (!readState(startFile, N, R, init))
    {
        return 1;
    }
    for (long i = 0; i < N; ++i)
    {
        const auto& q = init[i];
        sys.addParticle(idOf[i], 0, d, vec3(q[0], q[1], q[2]), vec3(q[3], q[4], q[5]),
            vec3(q[6], q[7], q[8]));
    }

    if (!ligDir.empty())
    {
        writeStl(mesh, ligDir + "/drum.stl");
        std::ofstream da(ligDir + "/particles.data");
        da.precision(17);
        da << "LIGGGHTS data file (demThroughput)\n\n" << N << " atoms\n1 atom types\n\n"
           << -R - 0.01 << ' ' << R + 0.01 << " xlo xhi\n"
           << -0.01 << ' ' << L + 0.01 << " ylo yhi\n"
           << -R - 0.01 << ' ' << R + 0.01 << " zlo zhi\n\nAtoms\n\n";
        for (long i = 0; i < N; ++i)
        {
            da << i + 1 << " 1 " << d << ' ' << rho << ' ' << init[i][0] << ' '
               << init[i][1] << ' ' << init[i][2] << '\n';
        }
        da << "\nVelocities\n\n";
        for (long i = 0; i < N; ++i)
        {
            da << i + 1 << ' ' << init[i][3] << ' ' << init[i][4] << ' ' << init[i][5]
               << ' ' << init[i][6] << ' ' << init[i][7] << ' ' << init[i][8] << '\n';
        }
        std::ofstream in(ligDir + "/in.drum");
        in  << "# LIGGGHTS 3.8 rotating drum, same scene as demThroughput -n " << N << "\n"
            << "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
            << "communicate single vel yes\nunits si\n"
            << "read_data particles.data\n"
            << "neighbor " << 0.1*d << " bin\nneigh_modify delay 0\n"
            << "fix m1 all property/global youngsModulus peratomtype " << E << "\n"
            << "fix m2 all property/global poissonsRatio peratomtype " << nu << "\n"
            << "fix m3 all property/global coefficientRestitution peratomtypepair 1 " << e << "\n"
            << "fix m4 all property/global coefficientFriction peratomtypepair 1 " << mu << "\n"
            << "pair_style gran model hertz tangential history\npair_coeff * *\n"
            << "timestep " << dt << "\n"
            << "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n"
            << "fix cad all mesh/surface file drum.stl type 1\n"
            << "fix walls all wall/gran model hertz tangential history mesh n_meshes 1 meshes cad\n"
            << "fix rot all move/mesh mesh cad rotate origin 0. 0. 0. axis 0. 1. 0. period "
            << period << "\n"
            << "fix integr all nve/sphere\n"
            << "compute cc all contact/atom\ncompute csum all reduce sum c_cc\n"
            << "thermo_style custom step atoms c_csum\nthermo 100\nthermo_modify lost ignore norm no\n"
            << "run " << warmup << "\n"
            << "run " << steps << "\n";

        // LAMMPS (Debian package, GRANULAR): the same beads and drum, with
        // the analytic cylinder of the 'cylinder' wall (a closed cylindrical
        // region turning about its axis: side and end caps rotate with it)
        // and Hertz-Mindlin with history (pair granular: hertz/material,
        // Tsuji damping from the restitution, Mindlin tangential, Coulomb)
        std::ofstream lm(ligDir + "/in.drum.lammps");
        const std::string law = "hertz/material " + std::to_string(E) + " " + std::to_string(e)
            + " " + std::to_string(nu) + " tangential mindlin NULL 1.0 " + std::to_string(mu)
            + " damping tsuji";
        lm.precision(12);
        lm  << "# LAMMPS rotating drum, same scene as demThroughput -n " << N << "\n"
            << "atom_style sphere\natom_modify map array\nboundary f f f\n"
            << "comm_modify vel yes\nunits si\n"
            << "read_data particles.data\n"
            << "neighbor " << 0.1*d << " bin\nneigh_modify delay 0\n"
            << "pair_style granular\npair_coeff * * " << law << "\n"
            << "timestep " << dt << "\n"
            << "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n"
            << "variable theta equal 2*PI*time/" << period << "\n"
            << "region drum cylinder y 0 0 " << R << " 0 " << L
            << " side in rotate v_theta 0 0 0 0 1 0 units box\n"
            << "fix walls all wall/gran/region granular " << law << " region drum\n"
            << "fix integr all nve/sphere\n"
            << "compute cc all contact/atom\ncompute csum all reduce sum c_cc\n"
            << "thermo_style custom step atoms c_csum\nthermo 100\nthermo_modify lost ignore norm no\n"
            << "run " << warmup << "\n"
            << "run " << steps << "\n";
    }

    // storage in id order, as the cloud keeps it
    if (ids == "shuffled" && reorder == 0) sys.sortById();
    // spatial sum order: new keys every orderKeys steps (counted from the
    // start, as a solver would from its time index)
    long nStep = 0;
    const auto step = [&]()
    {
        if (orderKeys > 0 && nStep % orderKeys == 0) sys.setOrderKeys();
        sys.step();
        ++nStep;
    };
    if (orderKeys > 0) sys.setOrderKeys();
    const auto& rep = sys.initialise(dt);
    std::fprintf(stderr, "%s\n", rep.summary().c_str());
    for (long k = 0; k < warmup; ++k) step();
    double cSum = 0, wSum = 0;
    long cN = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    for (long k = 0; k < steps; ++k)
    {
        step();
        if (k % 100 == 0)
        {
            cSum += double(sys.nContacts());
            wSum += double(sys.nWallContacts());
            ++cN;
        }
        if (progress > 0 && (k + 1) % progress == 0)
        {
            std::fprintf(stderr, "step %ld: %.3f contacts per particle\n", warmup + k + 1,
                2*double(sys.nContacts())/double(N));
        }
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpuSeconds() - c0;
    const long rss1 = maxRssKb();
    std::size_t lost = 0;
    for (std::size_t i = 0; i < sys.particles().size(); ++i)
    {
        const vec3& x = sys.particles().x[i];
        if (x[0]*x[0] + x[2]*x[2] > R*R*1.01 || x[1] < -0.01 || x[1] > L + 0.01) ++lost;
    }
    // bitwise fingerprint of the final state (positions, velocities, spins in id
    // order): two builds that claim identical arithmetic must print the same
    std::uint64_t hash = 1469598103934665603ull;
    {
        const demParticles& P = sys.particles();
        for (const std::size_t i : idOrder(P))
        {
            for (const vec3* q : {&P.x[i], &P.v[i], &P.omega[i]})
            {
                const unsigned char* b = reinterpret_cast<const unsigned char*>(q->data());
                for (std::size_t k = 0; k < 3*sizeof(double); ++k)
                {
                    hash = (hash ^ b[k])*1099511628211ull;
                }
            }
        }
    }
    if (!saveFile.empty() && !writeState(saveFile, sys, R)) return 1;
    std::printf("RESULT code=demFoam wall=%s model=%s N=%ld steps=%ld seconds=%.4f "
        "cpuSeconds=%.4f psps=%.4e cpuPsps=%.4e ppContactsPerParticle=%.3f wallContactsPerParticle=%.3f "
        "kernelBytesPerParticle=%.1f peakRssBytesPerParticle=%.1f rebuilds=%zu lost=%zu R=%.4f slotsPerParticle=%.2f "
        "stateHash=%016llx\n",
        wall.c_str(), model.c_str(), N, steps, secs, cpu, double(N)*double(steps)/secs,
        double(N)*double(steps)/cpu,
        2*cSum/cN/double(N), wSum/cN/double(N),
        double(sys.memoryBytes())/double(N), 1024.0*double(rss1 - rss0)/double(N),
        sys.nRebuilds(), lost, R, double(sys.nPairSlots())/double(N),
        static_cast<unsigned long long>(hash));
    return 0;
}
