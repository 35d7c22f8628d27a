#!/usr/bin/env bash
# Parallel case test: a DEM run on 2 processors, stopped at a write time, reconstructed
# (reconstructPar) and continued (a) serially and (b) re-decomposed onto 4 processors,
# ends bit for bit where the uninterrupted serial run ends: positions, velocities, spins
# and the contact histories travel through reconstructPar and decomposePar exactly.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-redecomposed-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
T1=0.025 T2=0.05

decomposeInto() {   # <case> <np> [decomposePar options]
    local d=$1 np=$2; shift 2
    local n="($np 1 1)"; [ "$np" = 4 ] && n="(2 2 1)"
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/; s/^\( *n  *\)(.*);/\1$n;/" "$d/system/decomposeParDict"
    ( cd "$d" && decomposePar -force "$@" > log.decomposePar.$np 2>&1 ) || { echo "FAIL: decomposePar $np"; tail -20 "$d/log.decomposePar.$np"; exit 1; }
}

demBoxCase "$work/straight" $T2 0.025
runIn "$work/straight" blockMesh
runIn "$work/straight" demInsertParticles
runIn "$work/straight" demParticleFoam

demBoxCase "$work/first" $T1 0.025
runIn "$work/first" blockMesh
runIn "$work/first" demInsertParticles
decomposeInto "$work/first" 2
runParallel "$work/first" 2 demParticleFoam
# reconstructPar of v1912 skips lagrangian field-fields (the contact histories) unless
# lagrangian fields are named: its objects.empty() test where selectedFields.empty() was meant
runIn "$work/first" reconstructPar -time $T1 -lagrangianFields "(\".*\")"
ls "$work/first/$T1/lagrangian/demCloud" | grep -q contactHistory \
    || { echo "FAIL: no contact history reconstructed at $T1"; exit 1; }

# (a) continued serially from the reconstructed time
cp -r "$work/first" "$work/serial"
rm -rf "$work/serial"/processor*
sed -i "s/^startFrom .*/startFrom       latestTime;/; s/^endTime .*/endTime         $T2;/" "$work/serial/system/controlDict"
runIn "$work/serial" demParticleFoam

# (b) re-decomposed onto 4 processors at the reconstructed time
cp -r "$work/first" "$work/four"
sed -i "s/^startFrom .*/startFrom       latestTime;/; s/^endTime .*/endTime         $T2;/" "$work/four/system/controlDict"
decomposeInto "$work/four" 4 -time $T1
runParallel "$work/four" 4 demParticleFoam
runIn "$work/four" reconstructPar -time $T2

"$DEM_PYTHON" - "$work/straight" "$work/serial" "$work/four" $T2 <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
t = sys.argv[4]
def cloud(case):
    d = f"{case}/{t}/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    o = np.argsort(ids)
    return ids[o], read_cloud_field(f"{d}/x")[o], read_cloud_field(f"{d}/U")[o], read_cloud_field(f"{d}/omega")[o]
ref = cloud(sys.argv[1])
ok = len(ref[0]) == 300
for name, case in (("2 ranks -> reconstructPar -> serial", sys.argv[2]), ("2 ranks -> reconstructPar -> 4 ranks", sys.argv[3])):
    c = cloud(case)
    same = np.array_equal(ref[0], c[0])
    if not same:
        print(f"FAIL: {name}: particle sets differ"); ok = False; continue
    dx, du, dw = (np.abs(ref[k] - c[k]).max() for k in (1, 2, 3))
    print(f"{name} vs uninterrupted serial: max |dx| = {dx:.3e} m, |dU| = {du:.3e} m/s, |domega| = {dw:.3e} 1/s")
    ok = ok and dx == 0 and du == 0 and dw == 0
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
