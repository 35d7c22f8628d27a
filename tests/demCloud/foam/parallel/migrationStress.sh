#!/usr/bin/env bash
# Migration stress (issue 15): a gas of particles with random velocities and no gravity,
# elastic (e = 1), in the closed demBox or the z-periodic demPeriodicBox, crossing the
# processor patches back and forth (2 processors: one cut; 4: two cuts and the edge where
# four processors meet). periodicAxial cuts the periodic direction too (2 processors: z
# slabs, the second cut across the cyclic ends; 4: 2 x 2 in x and z, whose edges include
# the two where four processors meet through the cyclic ends), so that particles wrapped
# through the ends change processor and ghosts reach across them. The decomposed run checks its inventory (count, mass, id set) at
# every DEM step (checkParticlesEveryStep); the script asserts
#   - a minimum number of migrations, counted twice: the log's total, and, independently,
#     from the processor folders, the particles whose processor changed between two
#     writes (a lower bound of the total: a particle may go and come back in between);
#   - the same ids, once each, at every write, over the processors together;
#   - positions and velocities at the end bitwise equal to the serial run's.
#   migrationStress.sh N closed|periodic|periodicAxial [endTime] [speed] [particles per species]
# Defaults: 0.05 s at up to 3 m/s per velocity component, 2 x 500 particles (a few seconds
# of run time; thousands of migrations). The long label runs it with 1e6 and more.
#   MIN_MIGRATIONS   the required log total (default 1000 on 4 processors, 500 on 2)
#   MIGRATION_MU     the friction of every pair (default the fixture's 0.4; 0 with e = 1
#                    keeps the kinetic energy, and the crossing rate, for long runs)
#   MIGRATION_SKIN   the Verlet skin [m] (default 0.1 d): a wider skin rebuilds less often
#                    and migrates more particles per rebuild (long runs)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
np=${1:-2}; box=${2:-closed}; end=${3:-0.05}; speed=${4:-3}; nEach=${5:-500}
minMigrations=${MIN_MIGRATIONS:-$((np == 4 ? 1000 : 500))}
case $np in 2|4) ;; *) echo "migrationStress.sh: N must be 2 or 4, not '$np'" >&2; exit 2 ;; esac
case $box in
    closed) fixture=demBox ;;
    periodic|periodicAxial) fixture=demPeriodicBox ;;
    *) echo "migrationStress.sh: the box must be closed, periodic or periodicAxial, not '$box'" >&2; exit 2 ;;
esac
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-migrationStress-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
# about ten writes: the processor changes between writes are counted at each
writeInterval=$("$DEM_PYTHON" -c "print(float('$end')/10)")

setUp() {
    local d=$1
    cp -r "$DEM_PROJECT_DIR/tests/cases/$fixture" "$d"
    sed -i "s/^endTime .*/endTime         $end;/; s/^deltaT .*/deltaT          1e-3;/;
            s/^writeControl .*/writeControl    runTime;/; s/^writeInterval .*/writeInterval   $writeInterval;/" \
        "$d/system/controlDict"
    local cp=$d/constant/demCloudProperties
    # the whole box, elastic, a uniform random velocity in [-speed, speed]^3
    sed -i "s/^    seed        2021;/    seed        2021;\n    UFluctuation $speed;/;
            s/max     (0.048 0.030 0.088);/max     (0.048 0.048 0.088);/;
            s/^\( *\)e   *0\.[0-9]*;/\1e           1;/;
            s/^\( *\)mu  *0\.4;/\1mu          ${MIGRATION_MU:-0.4};/;
            s/^\( *\)N3 *150;/\1N3      $nEach;/; s/^\( *\)A3 *150;/\1A3      $nEach;/" "$cp"
    grep -q "UFluctuation $speed;" "$cp" && grep -q "N3      $nEach;" "$cp" \
        && ! grep -q "e  *0\." "$cp" || { echo "FAIL: case set-up of $d"; exit 1; }
    sed -i 's/^value .*/value           (0 0 0);/' "$d/constant/g"
    [ -z "${MIGRATION_SKIN:-}" ] || sed -i "s/^timeStep /skin            $MIGRATION_SKIN;\ntimeStep /" "$cp"
    # 6 x 6 cells across (and 10 along z where z is cut): the simple cuts are planes at
    # mid-width (and mid-length)
    local nz=9 n="2 2 1"
    [ "$np" = 2 ] && n="2 1 1"
    [ "$box" = periodicAxial ] && { nz=10; n=$([ "$np" = 2 ] && echo "1 1 2" || echo "2 1 2"); }
    sed -i "s/^\( *hex (0 1 2 3 4 5 6 7)\) ([0-9]* [0-9]* [0-9]*)/\1 (6 6 $nz)/" "$d/system/blockMeshDict"
    grep -q "(6 6 $nz)" "$d/system/blockMeshDict" || { echo "FAIL: mesh set-up of $d"; exit 1; }
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/" "$d/system/decomposeParDict"
    sed -i "s/n           (2 2 1);/n           ($n);/" "$d/system/decomposeParDict"
    grep -q "n           ($n);" "$d/system/decomposeParDict" || { echo "FAIL: decomposition set-up of $d"; exit 1; }
    runIn "$d" blockMesh
    runIn "$d" demInsertParticles
}

setUp "$work/serial"
runIn "$work/serial" demParticleFoam
setUp "$work/parallel"
sed -i 's/^timeStep /checkParticlesEveryStep yes;\ntimeStep /' "$work/parallel/constant/demCloudProperties"

runIn "$work/parallel" decomposePar
runParallel "$work/parallel" "$np" demParticleFoam
runIn "$work/parallel" reconstructPar -latestTime

migrated=$("$DEM_PYTHON" -c "import sys; sys.path.insert(0, '$DEM_PROJECT_DIR/tests/tools')
from demLogTable import read_progress
print(read_progress(open('$work/parallel/log.demParticleFoam').read())[0][-1]['migrations'])") || migrated=

"$DEM_PYTHON" - "$work/serial" "$work/parallel" "$np" "${migrated:-0}" "$minMigrations" "$end" "$((2 * nEach))" "$box" <<'PY'
import sys, os, glob
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
serial, par, np_, logged, need, end, n = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]), sys.argv[6], int(sys.argv[7])
box = sys.argv[8]
ok = True
def fail(msg):
    global ok
    ok = False
    print("FAIL:", msg)
# the processor of every id at every write of the decomposed run
times = sorted({os.path.basename(p) for p in glob.glob(f"{par}/processor0/[0-9]*")
                if os.path.isdir(f"{p}/lagrangian/demCloud")}, key=float)
if len(times) < 5:
    fail(f"only {len(times)} written times with a cloud in processor0")
owner_prev, z_prev, changed, wrapped = None, None, 0, 0
for t in times:
    owner, z = {}, {}
    for p in range(np_):
        d = f"{par}/processor{p}/{t}/lagrangian/demCloud"
        ids = read_cloud_field(f"{d}/origId").astype(int) if os.path.exists(f"{d}/origId") else np.array([], int)
        zs = read_cloud_field(f"{d}/x")[:, 2] if len(ids) else []
        for i, zi in zip(ids, zs):
            if i in owner:
                fail(f"t = {t}: particle {i} on processors {owner[i]} and {p}")
            owner[i] = p
            z[i] = zi
    if len(owner) != n:
        fail(f"t = {t}: {len(owner)} particles on the processors together, {n} inserted")
    if owner_prev is not None:
        changed += sum(1 for i, p in owner.items() if owner_prev.get(i) != p)
        # through the cyclic ends (z jumped by more than half the 90 mm box) onto another
        # processor: the migrations a decomposition across the periodic direction adds
        wrapped += sum(1 for i, p in owner.items()
                       if owner_prev.get(i) != p and abs(z[i] - z_prev[i]) > 0.045)
    owner_prev, z_prev = owner, z
print(f"{len(times)} writes; processor changes between writes: {changed} ({wrapped} through "
      f"the cyclic ends); migrations in the log: {logged}")
if box == "periodicAxial" and wrapped < 20:
    fail(f"only {wrapped} processor changes through the cyclic ends (need 20)")
# a quarter of the log's requirement, but no more than a quarter of the particles per
# write interval (over long intervals a particle is on either side by chance: a long run's
# million migrations leave at most n changes per interval to see)
need_changed = min(need // 4, (len(times) - 1) * n // 4)
if changed < need_changed:
    fail(f"only {changed} processor changes between writes (need {need_changed}): the particles do not cross")
if logged < max(need, changed):
    fail(f"the log counts {logged} migrations, fewer than {max(need, changed)}")
def cloud(case):
    d = f"{case}/{end}/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    o = np.argsort(ids)
    return ids[o], read_cloud_field(f"{d}/x")[o], read_cloud_field(f"{d}/U")[o]
ids_s, x_s, u_s = cloud(serial)
ids_p, x_p, u_p = cloud(par)
if len(ids_s) != n or not np.array_equal(ids_s, ids_p):
    fail(f"particle sets at {end} differ: {len(ids_s)} serial, {len(ids_p)} decomposed")
else:
    dx, du = np.abs(x_s - x_p).max(), np.abs(u_s - u_p).max()
    speed = np.linalg.norm(u_s, axis=1).mean()
    print(f"mean speed at the end {speed:.3f} m/s; max |x_serial - x_parallel| = {dx:.3e} m, "
          f"|U_serial - U_parallel| = {du:.3e} m/s")
    if dx != 0.0 or du != 0.0:
        fail("the decomposed run is not bitwise equal to the serial one")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
