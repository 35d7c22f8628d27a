#!/usr/bin/env bash
# Case test: a shaken bed in a box with periodic z ends (tests/cases/demPeriodicBox),
# stopped at a write time and restarted, ends bit for bit where the uninterrupted run
# ends, serial or on N processors. Particles cross the periodic ends (counted from the
# jumps between writes). On N processors, two more decompositions: z slabs (the periodic
# direction cut, processorCyclic faces between processors at the ends) and a ragged cut
# of 5 x 5 cells (cyclic faces on both sides of a cut); each ends bit for bit where the
# serial run ends.
#   periodicRestart.sh [N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
np=${1:-1}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-periodicRestart-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

run() { runOn "$1" "$np" demParticleFoam; }
prepare() {
    local d=$1 endTime=$2
    cp -r "$DEM_PROJECT_DIR/tests/cases/demPeriodicBox" "$d"
    sed -i "s/^endTime .*/endTime         $endTime;/; s/^deltaT .*/deltaT          1e-3;/;
            s/^writeControl .*/writeControl    runTime;/; s/^writeInterval .*/writeInterval   0.005;/" \
        "$d/system/controlDict"
    sed -i 's/^    seed        2021;/    seed        2021;\n    UFluctuation 1.0;/' "$d/constant/demCloudProperties"
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/" "$d/system/decomposeParDict"
    [ "$np" = 2 ] && sed -i "s/n           (2 2 1);/n           (2 1 1);/" "$d/system/decomposeParDict"
    [ -n "${DECOMP:-}" ] && sed -i "s/n           ([0-9 ]*);/n           ($DECOMP);/" "$d/system/decomposeParDict"
    # 4 x 4 cells across: the simple decomposition cuts along planes
    sed -i "s/(5 5 9)/(${CELLS:-4 4 9})/" "$d/system/blockMeshDict"
    runIn "$d" blockMesh
    runIn "$d" demInsertParticles
    [ "$np" -gt 1 ] && runIn "$d" decomposePar
    return 0
}

prepare "$work/straight" 0.05
run "$work/straight"
prepare "$work/restarted" 0.025
run "$work/restarted"
sed -i "s/^startFrom .*/startFrom       latestTime;/; s/^endTime .*/endTime         0.05;/" \
    "$work/restarted/system/controlDict"
run "$work/restarted"
others=()
if [ "$np" -gt 1 ]; then
    runIn "$work/straight" reconstructPar
    runIn "$work/restarted" reconstructPar -latestTime
    np=1 prepare "$work/serial" 0.05
    runIn "$work/serial" demParticleFoam
    # z slabs: particles wrapped through the ends change processor
    DECOMP="1 1 $np" CELLS="4 4 12" prepare "$work/splitPeriodic" 0.05
    # 5 x 5 cells across: the simple cuts are not planes, lines along z are split
    CELLS="5 5 9" prepare "$work/splitLines" 0.05
    for d in "$work/splitPeriodic" "$work/splitLines"; do
        run "$d"
        runIn "$d" reconstructPar
        others+=("$d")
    done
    # (the serial mesh is 4 x 4 x 9; these two have other meshes: compared with their
    # own serial runs)
    for d in "${others[@]}"; do
        cp -r "$d" "$d.serial"
        rm -rf "$d.serial"/processor* "$d.serial"/0.0[0-9]*
        runIn "$d.serial" demParticleFoam
    done
else
    ln -s "$work/straight" "$work/serial"
fi

"$DEM_PYTHON" - "$work/straight" "$work/restarted" "$work/serial" "${others[@]}" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
def cloud(case, t):
    d = f"{case}/{t}/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    o = np.argsort(ids)
    return ids[o], read_cloud_field(f"{d}/x")[o], read_cloud_field(f"{d}/U")[o], read_cloud_field(f"{d}/omega")[o]
times = ["0"] + ["%g" % (0.005 * k) for k in range(1, 11)]
zs = [cloud(sys.argv[1], t)[1][:, 2] for t in times]
crossings = sum(int(np.sum(np.abs(b - a) > 0.045)) for a, b in zip(zs, zs[1:]))
inside = all(((z >= 0) & (z < 0.09)).all() for z in zs)
a, b = cloud(sys.argv[1], "0.05"), cloud(sys.argv[2], "0.05")
ok = np.array_equal(a[0], b[0]) and crossings > 0 and inside
dx, du, dw = (np.abs(a[k] - b[k]).max() for k in (1, 2, 3))
print(f"{crossings} crossings of the periodic ends between writes; written z inside [0, 0.09): {inside}")
print(f"restarted vs uninterrupted: max |dx| = {dx:.3e} m, |dU| = {du:.3e} m/s, |domega| = {dw:.3e} 1/s")
c = cloud(sys.argv[3], "0.05")
ex, eu, ew = (np.abs(a[k] - c[k]).max() for k in (1, 2, 3))
print(f"uninterrupted vs serial: max |dx| = {ex:.3e} m, |dU| = {eu:.3e} m/s, |domega| = {ew:.3e} 1/s")
ok = ok and np.array_equal(a[0], c[0]) and max(dx, du, dw, ex, eu, ew) == 0
for d in sys.argv[4:]:
    p, q = cloud(d, "0.05"), cloud(d + ".serial", "0.05")
    err = max(np.abs(p[k] - q[k]).max() for k in (1, 2, 3))
    zs = [cloud(d + ".serial", t)[1][:, 2] for t in times]
    cross = sum(int(np.sum(np.abs(b - a) > 0.045)) for a, b in zip(zs, zs[1:]))
    print(f"{os.path.basename(d)}: decomposed vs serial max difference {err:.3e}; "
          f"{cross} crossings of the periodic ends")
    ok = ok and np.array_equal(p[0], q[0]) and err == 0 and cross > 0
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
