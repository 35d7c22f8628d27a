#!/usr/bin/env bash
# Case test: a run stopped at a write time and restarted from it continues as if it had
# not stopped (positions, velocities and spins at the end equal, contact history read
# back), serial or on N processors; with DEM_WRITE_FORMAT=binary in binary (every
# cloud file at the restart time checked to be binary; the equality is bitwise); with
# DEM_SUM_ORDER=spatial the pair sums in the spatial order (its keys read back).
#   restart.sh [N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
np=${1:-1}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-restart-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

run() { runOn "$1" "$np" demParticleFoam; }
prepare() {
    local d=$1 endTime=$2
    demBoxCase "$d" "$endTime" 0.025
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/; s/n           (2 2 1);/n           ($np 1 1);/" \
        "$d/system/decomposeParDict"
    # DEM_SUM_ORDER=spatial: the pair sums in the spatial order, new keys every
    # DEM_ORDER_KEY_INTERVAL (20) case steps: the restart at step 25 must read back the
    # keys it was written with and take new ones at the steps the uninterrupted run does
    # (both runs' keys are compared at the end)
    if [ "${DEM_SUM_ORDER:-id}" = spatial ]; then
        sed -i "s/^timeStep /spatialSumOrder yes;\norderKeyInterval ${DEM_ORDER_KEY_INTERVAL:-20};\ntimeStep /" \
            "$d/constant/demCloudProperties"
    fi
    runIn "$d" blockMesh
    runIn "$d" demInsertParticles
    [ "$np" -gt 1 ] && runIn "$d" decomposePar
    return 0
}

prepare "$work/straight" ${END2:-0.05}
run "$work/straight"

prepare "$work/restarted" 0.025
run "$work/restarted"
sed -i "s/^startFrom .*/startFrom       latestTime;/; s/^endTime .*/endTime         ${END2:-0.05};/" "$work/restarted/system/controlDict"
run "$work/restarted"
grep -q "contactHistory" <(ls "$work/restarted/$([ "$np" -gt 1 ] && echo processor0/)0.025/lagrangian/demCloud") \
    || { echo "FAIL: no contact history written at 0.025"; exit 1; }
if [ "${DEM_SUM_ORDER:-id}" = spatial ]; then
    grep -q "orderKey" <(ls "$work/restarted/$([ "$np" -gt 1 ] && echo processor0/)0.025/lagrangian/demCloud") \
        || { echo "FAIL: no order keys written at 0.025"; exit 1; }
fi
if [ "${DEM_WRITE_FORMAT:-ascii}" = binary ]; then
    for f in x U omega d speciesId origId contactHistory contactHistoryKeys f torque positions; do
        grep -aq "^    format      binary;" \
            "$work/restarted/$([ "$np" -gt 1 ] && echo processor0/)0.025/lagrangian/demCloud/$f" \
            || { echo "FAIL: $f at 0.025 is not binary"; exit 1; }
    done
fi
if [ "$np" -gt 1 ]; then
    runIn "$work/straight" reconstructPar -latestTime
    runIn "$work/restarted" reconstructPar -latestTime
fi

"$DEM_PYTHON" - "$work/straight" "$work/restarted" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
def cloud(case):
    d = f"{case}/" + os.environ.get("END2", "0.05") + "/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    o = np.argsort(ids)
    return ids[o], read_cloud_field(f"{d}/x")[o], read_cloud_field(f"{d}/U")[o], read_cloud_field(f"{d}/omega")[o]
a, b = cloud(sys.argv[1]), cloud(sys.argv[2])
ok = np.array_equal(a[0], b[0])
if ok:
    dx, du, dw = (np.abs(a[k] - b[k]).max() for k in (1, 2, 3))
    print(f"restarted vs uninterrupted: max |dx| = {dx:.3e} m, |dU| = {du:.3e} m/s, |domega| = {dw:.3e} 1/s")
    ok = dx == 0 and du == 0 and dw == 0
    if os.environ.get("DEM_SUM_ORDER") == "spatial":
        def keys(case):
            d = f"{case}/" + os.environ.get("END2", "0.05") + "/lagrangian/demCloud"
            return read_cloud_field(f"{d}/orderKey")[np.argsort(read_cloud_field(f"{d}/origId").astype(int))]
        ka, kb = keys(sys.argv[1]), keys(sys.argv[2])
        print(f"order keys at the end: {np.count_nonzero(ka != kb)} of {len(ka)} differ")
        ok = ok and np.array_equal(ka, kb) and np.count_nonzero(ka) > 0
else:
    print("FAIL: particle sets differ")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
