#!/usr/bin/python3
"""H-N6A3 in LIGGGHTS 3.8 on the scene of our run: the same drum, particles,
initial positions and contact law, to tell a difference from the experiment
apart from a defect of ours (issue 14).

Usage: runLiggghts.py <our run's case folder> <out folder> [--revs 30] [--dt 1e-5]
                      [--model hooke] [--no-run]

Scene, from our case (written by demInsertParticles, so the seeds match):
  - particles: 0/lagrangian/demCloud/{x,d,speciesId} (N6 -> type 1, A3 -> type 2)
  - drum: cylinder R = 25 mm about z, z in [0, 90] mm, end plates, as an STL of
    120 facets around (the polygon lies within 9 um of the circle), type 3,
    its surface turning at 0.93 rev/s about +z after 0.5 s of settling
    (surface_ang_vel: the geometry stays, as in ours; fix move/mesh was 12x
    slower per step here)
  - contact: hooke/stiffness (linear spring-dashpot) with our kn = 5e4 N/m,
    kt = 2(1 - nu)/(2 - nu) kn, damping from our beta(e) per type pair,
    gamma = 2 beta sqrt(k/m*) (LIGGGHTS multiplies it by m*), mu = 0.4;
    e of particle pairs the mean of the species' (our rule), walls e = 0.8
Writes a dump every 0.25 s and, from the dumps, endZones.dat and
crossSection.dat in the columns of demMixingAnalysis (endZoneMeasures.py).
"""
import argparse
import math
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(here))
import endZoneMeasures as ezm  # noqa: E402

R, L = 0.025, 0.09
OMEGA_REV = 0.93
T_SETTLE = 0.5
KN, NU, MU = 5.0e4, 0.46, 0.4
SPECIES = {1: ("N6", 6.4e-3, 1140.0, 0.78), 2: ("A3", 3.3e-3, 3600.0, 0.82)}
E_WALL = 0.8


def read_field_counted(path):
    """OpenFOAM ascii list: '<N>\n(\n...\n)' after the header."""
    txt = open(path).read()
    m = re.search(r"\n(\d+)\s*\n\(", txt)
    if not m:
        raise SystemExit(f"runLiggghts: cannot read {path}")
    n = int(m.group(1))
    body = txt[m.end():]
    if body.lstrip().startswith("("):
        vals = re.findall(r"\(([^()]*)\)", body)[:n]
        return [tuple(map(float, v.split())) for v in vals]
    return [float(v) for v in body.split(")")[0].split()][:n]


def beta(e):
    le = math.log(e)
    return -le / math.sqrt(le * le + math.pi * math.pi)


def write_stl(path, nTheta=120, nZ=1):
    def tri(f, a, b, c):
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        m = math.sqrt(sum(x * x for x in n)) or 1
        f.write("facet normal %g %g %g\n outer loop\n" % tuple(x / m for x in n))
        for p in (a, b, c):
            f.write("  vertex %.9g %.9g %.9g\n" % p)
        f.write(" endloop\nendfacet\n")
    with open(path, "w") as f:
        f.write("solid drum\n")
        pts = [(R * math.cos(2 * math.pi * i / nTheta), R * math.sin(2 * math.pi * i / nTheta))
               for i in range(nTheta)]
        for j in range(nZ):
            z0, z1 = L * j / nZ, L * (j + 1) / nZ
            for i in range(nTheta):
                (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % nTheta]
                tri(f, (x0, y0, z0), (x1, y1, z0), (x1, y1, z1))
                tri(f, (x0, y0, z0), (x1, y1, z1), (x0, y0, z1))
        for z in (0.0, L):
            for i in range(nTheta):
                (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % nTheta]
                tri(f, (0.0, 0.0, z), (x0, y0, z), (x1, y1, z))
        f.write("endsolid drum\n")


def pair_matrix(fn):
    rows = []
    for i in (1, 2, 3):
        rows.append(" ".join("%.10g" % fn(i, j) for j in (1, 2, 3)))
    return " ".join(rows)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--revs", type=float, default=30)
    ap.add_argument("--dt", type=float, default=1e-5)
    ap.add_argument("--no-run", action="store_true")
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    os.makedirs(os.path.join(a.out, "post"), exist_ok=True)

    cdir = os.path.join(a.case, "0", "lagrangian", "demCloud")
    x = read_field_counted(os.path.join(cdir, "x"))
    d = read_field_counted(os.path.join(cdir, "d"))
    sp = read_field_counted(os.path.join(cdir, "speciesId"))
    # our species order in demCloudProperties.common: N3 0, N6 1, A3 2
    typeOf = {1: 1, 2: 2}
    n = len(x)
    with open(os.path.join(a.out, "particles.data"), "w") as f:
        f.write("LIGGGHTS data file (H-N6A3, from %s)\n\n%d atoms\n3 atom types\n\n" % (a.case, n))
        f.write("%g %g xlo xhi\n%g %g ylo yhi\n%g %g zlo zhi\n\nAtoms\n\n"
                % (-R - 0.005, R + 0.005, -R - 0.005, R + 0.005, -0.005, L + 0.005))
        for i in range(n):
            t = typeOf[int(sp[i])]
            f.write("%d %d %.12g %.12g %.12g %.12g %.12g\n"
                    % (i + 1, t, d[i], SPECIES[t][2], x[i][0], x[i][1], x[i][2]))
    write_stl(os.path.join(a.out, "drum.stl"))

    mass = {t: SPECIES[t][2] * math.pi / 6 * SPECIES[t][1] ** 3 for t in (1, 2)}
    kt = 2 * (1 - NU) / (2 - NU) * KN

    def mstar(i, j):
        if i == 3 and j == 3:
            return 1.0
        if i == 3 or j == 3:
            return mass[j if i == 3 else i]
        return mass[i] * mass[j] / (mass[i] + mass[j])

    def e(i, j):
        if i == 3 or j == 3:
            return E_WALL
        return 0.5 * (SPECIES[i][3] + SPECIES[j][3])

    tTurn = a.revs / OMEGA_REV
    nSettle = int(round(T_SETTLE / a.dt))
    nTurn = int(round(tTurn / a.dt))
    nDump = int(round(0.25 / a.dt))
    dmin = min(s[1] for s in SPECIES.values())
    with open(os.path.join(a.out, "in.drum"), "w") as f:
        f.write(f"""# LIGGGHTS 3.8: H-N6A3 on the scene of {a.case} (runLiggghts.py)
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data particles.data
neighbor {0.5 * dmin} bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 3 {pair_matrix(lambda i, j: KN)}
fix m2 all property/global kt peratomtypepair 3 {pair_matrix(lambda i, j: kt)}
fix m3 all property/global gamman peratomtypepair 3 {pair_matrix(lambda i, j: 2 * beta(e(i, j)) * math.sqrt(KN / mstar(i, j)))}
fix m4 all property/global gammat peratomtypepair 3 {pair_matrix(lambda i, j: 2 * beta(e(i, j)) * math.sqrt(kt / mstar(i, j)))}
fix m5 all property/global coefficientFriction peratomtypepair 3 {pair_matrix(lambda i, j: MU)}
fix m6 all property/global youngsModulus peratomtype 5e4 5e4 5e4
fix m7 all property/global poissonsRatio peratomtype {NU} {NU} {NU}
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {a.dt}
fix gravi all gravity 9.81 vector 0.0 -1.0 0.0
fix cad all mesh/surface file drum.stl type 3
fix walls all wall/gran model hooke/stiffness tangential history mesh n_meshes 1 meshes cad
fix integr all nve/sphere
thermo_style custom step atoms ke
thermo {nDump}
thermo_modify lost ignore norm no
dump d1 all custom {nDump} post/dump.*.txt id type x y z vx vy vz radius
run {nSettle}
# the geometry stays, the wall surface turns (as in our drums)
unfix walls
unfix cad
fix cad all mesh/surface file drum.stl type 3 surface_ang_vel origin 0. 0. 0. axis 0. 0. 1. omega {2 * math.pi * OMEGA_REV}
fix walls all wall/gran model hooke/stiffness tangential history mesh n_meshes 1 meshes cad
run {nTurn}
""")
    if a.no_run:
        return 0
    rc = subprocess.call(["nice", "-n", "19", "liggghts", "-in", "in.drum", "-log", "log.liggghts"],
                         cwd=a.out, stdout=open(os.path.join(a.out, "log.stdout"), "w"),
                         stderr=subprocess.STDOUT)
    if rc != 0:
        raise SystemExit(f"runLiggghts: liggghts failed ({rc}), see {a.out}/log.liggghts")
    analyse(a.out, a.dt)
    return 0


def analyse(out, dt):
    frames = []
    post = os.path.join(out, "post")
    for name in os.listdir(post):
        m = re.match(r"dump\.(\d+)\.txt$", name)
        if m:
            frames.append((int(m.group(1)) * dt, os.path.join(post, name)))
    frames.sort()
    rows = []
    for t, path in frames:
        lines = open(path).read().splitlines()
        i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
        cols = lines[i].split()[2:]
        parts = []
        for l in lines[i + 1:]:
            v = dict(zip(cols, l.split()))
            ty = int(v["type"])
            parts.append((SPECIES[ty][0], (float(v["x"]), float(v["y"]), float(v["z"])),
                          2 * float(v["radius"])))
        rows.append((t, parts))
    ezm.write_tables(out, rows, ["N6", "A3"], {"N6": 6.4e-3, "A3": 3.3e-3},
                     width=0.0064, length=L, rising=(1, 0, 0), up=(0, 1, 0))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
