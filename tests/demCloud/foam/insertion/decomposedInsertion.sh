#!/usr/bin/env bash
# Parallel case test: demInsertParticles on N processors gives, after reconstructPar, the same
# particle set (ids, positions, species) as the serial run; foamToVTK reads the cloud.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../../etc/bashrc"
np=${1:-4}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-insertion-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
run() { local d=$1; shift; ( cd "$d" && "$@" > "log.$1" 2>&1 ) || { echo "FAIL: $* in $d"; tail -20 "$d/log.$1"; exit 1; }; }

cp -r "$DEM_PROJECT_DIR/tests/cases/demBox" "$work/serial"
run "$work/serial" blockMesh
run "$work/serial" demInsertParticles
run "$work/serial" foamToVTK

cp -r "$DEM_PROJECT_DIR/tests/cases/demBox" "$work/parallel"
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/" "$work/parallel/system/decomposeParDict"
[ "$np" = 2 ] && sed -i "s/n           (2 2 1);/n           (2 1 1);/" "$work/parallel/system/decomposeParDict"
run "$work/parallel" blockMesh
run "$work/parallel" decomposePar
( cd "$work/parallel" && mpirun -np "$np" --oversubscribe demInsertParticles -parallel > log.demInsertParticles 2>&1 ) \
    || { echo "FAIL: mpirun demInsertParticles"; tail -20 "$work/parallel/log.demInsertParticles"; exit 1; }
for p in $(seq 0 $((np - 1))); do
    [ -f "$work/parallel/processor$p/0/lagrangian/demCloud/origId" ] \
        || { echo "FAIL: processor$p wrote no cloud"; exit 1; }
done
run "$work/parallel" reconstructPar -withZero

"$DEM_PYTHON" - "$work/serial" "$work/parallel" "$np" <<'PY'
import sys, os, glob
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
s, p, np_ = sys.argv[1], sys.argv[2], int(sys.argv[3])
def cloud(case):
    d = f"{case}/0/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    order = np.argsort(ids)
    sp = read_cloud_field(f"{d}/speciesId").astype(int)[order]
    dd = read_cloud_field(f"{d}/d")[order]
    x = read_cloud_field(f"{d}/x")[order]      # exact positions (17 digits)
    return ids[order], sp, dd, x
ids_s, sp_s, d_s, x_s = cloud(s)
ids_p, sp_p, d_p, x_p = cloud(p)
ok = True
if len(ids_s) != 300 or not np.array_equal(ids_s, np.arange(300)):
    print("FAIL: serial cloud has", len(ids_s), "particles or ids not 0..299"); ok = False
if not np.array_equal(ids_s, ids_p):
    print("FAIL: reconstructed ids differ from serial"); ok = False
elif not (np.array_equal(sp_s, sp_p) and np.array_equal(d_s, d_p)):
    print("FAIL: species or diameters differ"); ok = False
else:
    dx = np.abs(x_s - x_p).max()
    print(f"max |x_serial - x_parallel| = {dx:.2e} m")
    if dx != 0:
        print("FAIL: positions differ"); ok = False
# particles per processor add up, none duplicated
counts = [len(read_cloud_field(f"{p}/processor{i}/0/lagrangian/demCloud/origId")) for i in range(np_)]
print("particles per processor:", counts)
if sum(counts) != 300 or min(counts) == 0:
    print("FAIL: processor counts", counts); ok = False
# foamToVTK wrote the cloud (v1912: VTK/lagrangian/<cloud>/<cloud>_<index>.vtp) with every particle
import re
vtk = glob.glob(f"{s}/VTK/lagrangian/demCloud/*.vt[pk]")
if not vtk:
    print("FAIL: foamToVTK wrote no lagrangian file"); ok = False
else:
    txt = open(vtk[0], errors="ignore").read(4000)
    m = re.search(r"NumberOfPoints='(\d+)'", txt) or re.search(r"POINTS\s+(\d+)", txt)
    if not m or int(m.group(1)) != 300:
        print("FAIL: VTK cloud has", m.group(1) if m else "no", "points"); ok = False
    else:
        print("foamToVTK: 300 particles in", os.path.relpath(vtk[0], s))
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
