#!/usr/bin/env bash
# Parallel case test: a shaken box of 300 particles (walls, gravity, contacts, many
# particles crossing processor patches and the corner where four processors meet)
# run for 2,500 DEM steps serially and on N processors with every DEM step's particle
# count, mass and id set checked; after reconstructPar the trajectories must agree with
# the serial run (the test asserts the agreement that docs/parallel.md states), the
# serial run with Morton reordering of its storage on.
# With DEM_ROLLING=epsd (or constantTorque) the box has rolling resistance and writes its
# contacts: the processors' contact files together must equal the serial one, each pair once.
#   decomposedDEM.sh N
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
np=${1:-4}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-parallelDEM-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

demBoxCase "$work/serial" ${END:-0.05} ${END:-0.05}
# With DEM_SUM_ORDER=id the pair sums in the id order (the cloud's default) in both runs,
# and the serial run reorders its storage along a Morton curve every 3 list builds: results
# must not depend on the storage order either. Otherwise the spatial order (spatialSumOrder,
# which keeps the storage in its own order) with new keys every 7 case steps: the keys must
# travel with the particles.
if [ "${DEM_SUM_ORDER:-spatial}" = id ]; then
    sed -i 's/^timeStep /reorderInterval 3;\ntimeStep /' "$work/serial/constant/demCloudProperties"
else
    sed -i 's/^timeStep /spatialSumOrder yes;\norderKeyInterval 7;\ntimeStep /' "$work/serial/constant/demCloudProperties"
fi
runIn "$work/serial" blockMesh
runIn "$work/serial" demInsertParticles
runIn "$work/serial" demParticleFoam

demBoxCase "$work/parallel" ${END:-0.05} ${END:-0.05}
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/" "$work/parallel/system/decomposeParDict"
[ "$np" = 2 ] && sed -i "s/n           (2 2 1);/n           (2 1 1);/" "$work/parallel/system/decomposeParDict"
sed -i 's/^timeStep /checkParticlesEveryStep yes;\ntimeStep /' "$work/parallel/constant/demCloudProperties"
if [ "${DEM_SUM_ORDER:-spatial}" != id ]; then
    sed -i 's/^timeStep /spatialSumOrder yes;\norderKeyInterval 7;\ntimeStep /' "$work/parallel/constant/demCloudProperties"
fi
runIn "$work/parallel" blockMesh
runIn "$work/parallel" demInsertParticles
runIn "$work/parallel" decomposePar
runParallel "$work/parallel" "$np" demParticleFoam
runIn "$work/parallel" reconstructPar -latestTime
# the particles must have crossed processor patches (all processors' count at the last
# write, from the log's progress table)
migrated=$("$DEM_PYTHON" -c "import sys; sys.path.insert(0, '$DEM_PROJECT_DIR/tests/tools')
from demLogTable import read_progress
print(read_progress(open('$work/parallel/log.demParticleFoam').read())[0][-1]['migrations'])") || migrated=
echo "migrations (all processors): ${migrated:-none}"
[ "${migrated:-0}" -ge 10 ] || { echo "FAIL: fewer than 10 migrations: the test does not test migration"; exit 1; }
# the halo must be exercised: ghosts on the processors at the last write (on every one in
# the short run, while the shaken box still fills it; at least one after the long settling)
# and the balance line there
balance=$(grep -o 'particles per processor [0-9]* .. [0-9]* (imbalance max/mean [0-9.e+-]*), ghosts per processor [0-9]* .. [0-9]*' \
    "$work/parallel/log.demParticleFoam" | tail -1)
echo "balance at the last write: ${balance:-none}"
minGhosts=$(echo "$balance" | sed -n 's/.*ghosts per processor \([0-9]*\) .. .*/\1/p')
maxGhosts=$(echo "$balance" | sed -n 's/.*ghosts per processor [0-9]* .. \([0-9]*\)$/\1/p')
if [ "${END:-0.05}" = 0.05 ]; then need=${minGhosts:-0}; else need=${maxGhosts:-0}; fi
[ "$need" -ge 1 ] || { echo "FAIL: ghosts per processor ${minGhosts:-?} .. ${maxGhosts:-?} (or no balance line): the halo is not exercised"; exit 1; }

"$DEM_PYTHON" - "$work/serial" "$work/parallel" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
read_x = lambda d: read_cloud_field(f"{d}/x")
def cloud(case, t=os.environ.get("END", "0.05")):
    d = f"{case}/{t}/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    o = np.argsort(ids)
    return ids[o], read_x(d)[o], read_cloud_field(f"{d}/U")[o]
ids_s, x_s, u_s = cloud(sys.argv[1])
ids_p, x_p, u_p = cloud(sys.argv[2])
ok = len(ids_s) == 300 and np.array_equal(ids_s, ids_p)
if not ok:
    print("FAIL: particle sets differ:", len(ids_s), len(ids_p))
else:
    x0 = cloud(sys.argv[1], "0")[1]
    moved = np.linalg.norm(x_s - x0, axis=1)
    dx = np.abs(x_s - x_p).max()
    du = np.abs(u_s - u_p).max()
    print(f"particles moved up to {moved.max()*1e3:.1f} mm (mean {moved.mean()*1e3:.1f} mm)")
    print(f"max |x_serial - x_parallel| = {dx:.3e} m, max |U_serial - U_parallel| = {du:.3e} m/s")
    # positions are written with 17 significant digits: bitwise-equal runs agree exactly
    ok = dx == 0.0 and du == 0.0
if ok and os.environ.get("DEM_ROLLING"):
    import glob
    t = os.environ.get("END", "0.05")
    def contacts(case):
        rows = []
        for f in sorted(glob.glob(f"{case}/postProcessing/demContacts/{t}/contacts*.dat")):
            rows += [l.split() for l in open(f) if not l.startswith("#")]
        return sorted(rows)
    cs, cp = contacts(sys.argv[1]), contacts(sys.argv[2])
    mr = max((abs(float(r[16])) + abs(float(r[17])) + abs(float(r[18])) for r in cs), default=0)
    print(f"contacts at {t}: serial {len(cs)}, processors together {len(cp)}; largest rolling torque {mr:.3e} N m")
    ok = len(cs) > 50 and cs == cp and mr > 0
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY

# Bad input: a halo narrower than the largest particle plus the skin is refused at start
sed -i 's/^timeStep /haloWidth 0.001;\ntimeStep /' "$work/parallel/constant/demCloudProperties"
if ( cd "$work/parallel" && mpirun -np "$np" --oversubscribe demParticleFoam -parallel > log.badHalo 2>&1 ); then
    echo "FAIL: haloWidth 0.001 was accepted"; exit 1
fi
grep -q "Keyword 'haloWidth' = 0.001 is out of range: allowed range \[" "$work/parallel/log.badHalo" \
    || { echo "FAIL: no clear haloWidth error:"; grep -A3 FATAL "$work/parallel/log.badHalo" | head; exit 1; }
echo "haloWidth 0.001 refused as expected"

# Morton reordering is refused in parallel runs (the exchange keeps per-particle state)
sed -i 's/^haloWidth 0.001;/reorderInterval 3;/' "$work/parallel/constant/demCloudProperties"
if ( cd "$work/parallel" && mpirun -np "$np" --oversubscribe demParticleFoam -parallel > log.badReorder 2>&1 ); then
    echo "FAIL: reorderInterval 3 was accepted in parallel"; exit 1
fi
grep -q "Keyword 'reorderInterval' = 3 is not supported in parallel runs" "$work/parallel/log.badReorder" \
    || { echo "FAIL: no clear reorderInterval error:"; grep -A3 FATAL "$work/parallel/log.badReorder" | head; exit 1; }
echo "reorderInterval 3 refused in parallel as expected"

# The sums' order: spatialSumOrder yes together with reorderInterval, and orderKeyInterval 0,
# are refused (serially) with the keyword and the allowed values
refused() {   # entries, expected message
    cp "$work/serial/constant/demCloudProperties" "$work/serial/constant/demCloudProperties.orig"
    sed -i "s/^timeStep /$1\ntimeStep /" "$work/serial/constant/demCloudProperties"
    if ( cd "$work/serial" && demParticleFoam > log.badOrder 2>&1 ); then
        echo "FAIL: '$1' was accepted"; exit 1
    fi
    grep -q "$2" "$work/serial/log.badOrder" \
        || { echo "FAIL: no clear error for '$1':"; grep -A4 FATAL "$work/serial/log.badOrder" | head; exit 1; }
    mv "$work/serial/constant/demCloudProperties.orig" "$work/serial/constant/demCloudProperties"
    echo "'$1' refused as expected"
}
sed -i '/^reorderInterval /d; /^spatialSumOrder /d' "$work/serial/constant/demCloudProperties"
refused "spatialSumOrder yes;\nreorderInterval 3;" "Keyword 'spatialSumOrder' = yes with 'reorderInterval' = 3"
refused "orderKeyInterval 0;" "Keyword 'orderKeyInterval' = 0 is out of range: allowed range \[1, inf)"
