#!/usr/bin/env bash
# Parallel case test (demPimpleFoam, two-way): 200 particles of 0.5 mm (s.g. 2), shaken,
# settle through water in the closed box of tests/cases/settlingBox across the processor
# boundaries (the box is cut at mid-height, so particles migrate within fluid steps and
# their contacts cross the cut). Serial and N-processor runs must agree: the fluid's
# parallel sums differ from the serial ones at round-off only, so particle positions and
# liquid velocities must agree to 1e-12 (a particle that lost its drag for one fluid step
# after a migration would be off by about 1e-6 m, a ghost without its drag in the
# dashpot prediction by more than 1e-9).
# With N = restart: a serial run stopped at 0.015 s and restarted must end bit for bit
# where the uninterrupted run ends (liquid fraction, particle forces and the fluid's sink
# are rebuilt from the written state); restart2, restart4: the same on 2 or 4 processors
# (the decomposed run stopped, restarted from its processor folders, against the
# uninterrupted decomposed run: the ghosts, the halo's void-fraction shares and the
# neighbour buffers are rebuilt from the written state too).
#   coupledParallel.sh N [kernel]   (N 2: cut at mid-height; 4: also at mid-width;
#                                    N restart, restart2, restart4: restart checks;
#                                    kernel divided (default), centre or gaussian)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
np=${1:-2}
kernel=${2:-divided}
# restart mode and the processors of both runs (1: serial)
restart=no; ranks=$np
case $np in
    restart) restart=yes; ranks=1 ;;
    restart[0-9]*) restart=yes; ranks=${np#restart} ;;
    [0-9]*) ;;
    *) echo "coupledParallel.sh: N must be 2, 4, restart, restart2 or restart4, not '$np'" >&2; exit 2 ;;
esac
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-coupledParallel-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

runIn() {
    local d=$1; shift
    ( cd "$d" && "$@" > "log.$1" 2>&1 ) || { echo "FAIL: $* in $d"; tail -25 "$d/log.$1"; exit 1; }
}
prepare() {
    local d=$1
    cp -r "$DEM_PROJECT_DIR/tests/cases/settlingBox" "$d"
    sed -i 's/^    mode            oneWay;/    mode            twoWay;/;
            s/^    voidFraction    centre;/    voidFraction    '"$kernel"';/;
            s/region { type box; min ([^)]*); max ([^)]*); }/region { type box; min (0.002 0.022 0.002); max (0.018 0.038 0.018); }/;
            s/particles { S 1; }/particles { S 200; }/;
            s/^    seed        1;/    seed        1;\n    UFluctuation 0.05;/' "$d/constant/demCloudProperties"
    sed -i 's/^endTime .*/endTime         0.03;/; s/^writeInterval .*/writeInterval   0.015;/' \
        "$d/system/controlDict"
    local n="(1 2 1)" nsub=$ranks; [ "$ranks" = 4 ] && n="(2 2 1)"; [ "$ranks" = 1 ] && n="(1 1 1)"
    cat > "$d/system/decomposeParDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $nsub;
method          simple;
coeffs          { n $n; delta 0.001; }
EOF
    if [ "$kernel" = gaussian ]; then
        # a kernel over about 3 x 3 x 3 cells, inside the halo
        sed -i 's/^    voidFraction    gaussian;/    voidFraction    gaussian;\n    kernelRadius    0.008;/;
                s/^timeStep /haloWidth       0.008;\ntimeStep /' "$d/constant/demCloudProperties"
    fi
    grep -q "S 200" "$d/constant/demCloudProperties" || { echo "FAIL: case set-up"; exit 1; }
    runIn "$d" blockMesh
    runIn "$d" demInsertParticles
}

# runTo <case> <endTime>: serially, or decomposed (decomposePar at the first call) on
# $ranks processors, continuing from the latest time
runTo() {
    local d=$1
    sed -i "s/^endTime .*/endTime         $2;/; s/^startFrom .*/startFrom       latestTime;/" \
        "$d/system/controlDict"
    if [ "$ranks" = 1 ]; then
        runIn "$d" demPimpleFoam
        return
    fi
    [ -d "$d/processor0" ] || runIn "$d" decomposePar
    ( cd "$d" && mpirun -np "$ranks" --oversubscribe demPimpleFoam -parallel > "log.demPimpleFoam.$2" 2>&1 ) \
        || { echo "FAIL: mpirun -np $ranks demPimpleFoam to $2"; tail -25 "$d/log.demPimpleFoam.$2"; exit 1; }
}
reconstructIfDecomposed() {
    [ "$ranks" = 1 ] || runIn "$1" reconstructPar -latestTime -lagrangianFields '(".*")'
}

# the reference: serial for N processors, uninterrupted on N processors for a restart
prepare "$work/serial"
if [ "$restart" = yes ]; then
    runTo "$work/serial" 0.03
    reconstructIfDecomposed "$work/serial"
else
    runIn "$work/serial" demPimpleFoam
fi
prepare "$work/parallel"
if [ "$restart" = yes ]; then
    runTo "$work/parallel" 0.015
    [ "$ranks" = 1 ] || [ -d "$work/parallel/processor0/0.015/lagrangian/demCloud" ] \
        || { echo "FAIL: no decomposed cloud written at 0.015"; exit 1; }
    runTo "$work/parallel" 0.03
    reconstructIfDecomposed "$work/parallel"
else
    runIn "$work/parallel" decomposePar
    ( cd "$work/parallel" && mpirun -np "$np" --oversubscribe demPimpleFoam -parallel > log.demPimpleFoam 2>&1 ) \
        || { echo "FAIL: mpirun -np $np demPimpleFoam"; tail -25 "$work/parallel/log.demPimpleFoam"; exit 1; }
    runIn "$work/parallel" reconstructPar -latestTime
fi

"$DEM_PYTHON" - "$work/serial" "$work/parallel" "$np" "$kernel" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field, read_internal_field
def cloud(case, t="0.03"):
    d = f"{case}/{t}/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    o = np.argsort(ids)
    return ids[o], read_cloud_field(f"{d}/x")[o], read_cloud_field(f"{d}/U")[o]
(ids_s, x_s, v_s), (ids_p, x_p, v_p) = cloud(sys.argv[1]), cloud(sys.argv[2])
if len(ids_s) != 200 or not np.array_equal(ids_s, ids_p):
    print("FAIL: particle sets differ:", len(ids_s), len(ids_p)); sys.exit(1)
x0 = cloud(sys.argv[1], "0")[1]
crossed = int(np.sum((x0[:, 1] - 0.03) * (x_s[:, 1] - 0.03) < 0))
U_s = read_internal_field(f"{sys.argv[1]}/0.03/U", 768)
U_p = read_internal_field(f"{sys.argv[2]}/0.03/U", 768)
a_s = read_internal_field(f"{sys.argv[1]}/0.03/alphac", 768)
a_p = read_internal_field(f"{sys.argv[2]}/0.03/alphac", 768)
dx, dv = np.abs(x_s - x_p).max(), np.abs(v_s - v_p).max()
dU, da = np.abs(U_s - U_p).max(), np.abs(a_s - a_p).max()
print(f"{crossed} particles crossed the mid-height cut; liquid speed up to {np.abs(U_s).max():.2e} m/s")
restart = sys.argv[3].startswith("restart")
what = f"uninterrupted vs restarted ({sys.argv[3]})" if restart else f"serial vs {sys.argv[3]} processors"
print(f"{what} ({sys.argv[4]} kernel): max |dx| = {dx:.2e} m, |dv| = {dv:.2e} m/s, "
      f"|dU| = {dU:.2e} m/s, |d alphac| = {da:.2e}")
tol = 0.0 if restart else 1e-12    # a restart is exact; round-off of the parallel sums: ≤ 2e-13 measured
ok = crossed > 0 and max(dx, dv, dU, da) <= tol and np.abs(U_s).max() > 1e-6
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
