#!/usr/bin/env bash
# Case test: a short version of tutorials/oscillatingPipe (its mesh, dictionaries, fields and
# fvOption; the drive at 5 m/s2), with 200 S- and 100 L-particles moving along the axis and
# the water already flowing at 1.4 m/s, so that within 0.06 s of coupled run the particles
# cross the cyclic ends and the drive reverses. Asserts:
#   - particle count, species counts and mass the same at every written time; every position
#     inside [0, L] along the axis; particles did cross an end (wrapped, same id);
#   - the solid volume of the liquid fraction, sum (1 - alphac) V, equals the particles'
#     volume at every written time (twoWay, divided, nothing clipped);
#   - the drive reversed at the first step at which the centre velocity reached 1.5 m/s;
#     the centre accelerates at about +G before and -G after (the core of the flow).
#   oscillatingPipe.sh [nProcs]     (default 1; 4: decomposePar by the 4 bfcMesh sub-blocks,
#                                    mpirun -np 4, reconstructPar; 2: two slabs along the
#                                    axis, the second cut across the cyclic ends, as the
#                                    tutorial decomposes for 2 ranks)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
np=${1:-1}
# 4: the decomposition is bfcMesh's, one sub-block per processor; 2: axial slabs
case $np in 1|2|4) ;; *) echo "FAIL: nProcs must be 1, 2 (axial slabs) or 4 (the 4 bfcMesh sub-blocks), not $np"; exit 1 ;; esac
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-oscillatingPipe-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
tut="$DEM_PROJECT_DIR/tutorials/oscillatingPipe"
c="$work/case"
mkdir -p "$c"
cp -r "$tut/0.orig" "$tut/constant" "$tut/system" "$c/"
# only the tutorial's own inputs (not what a run of it generated)
rm -rf "$c/constant/polyMesh" "$c/constant/cellDecomposition" "$c/constant/driveGradient" \
    "$c/system/bfcMeshDict" "$c/system/decomposeParDict" "$c/system/endTime"
run() { ( cd "$c" && "$@" > "log.$1" 2>&1 ) || { echo "FAIL: $*"; tail -20 "$c/log.$1"; exit 1; }; }
# the tutorial writes binary; this copy uses its ASCII option (tests/tools/foamFieldIO.py
# reads the volume fields alphac and V in ASCII only)
sed -i 's/^writeFormat .*/writeFormat     ascii;/' "$c/system/controlDict"
grep -q "^writeFormat     ascii;" "$c/system/controlDict" || { echo "FAIL: writeFormat not set"; exit 1; }

# the tutorial's mesh (half the periodicPipe4Blocks resolution, as its Allrun makes it)
sed -e 's/^n      12;/n      6; /' -e 's/^nz     36;/nz     18; /' \
    "$DEM_PROJECT_DIR/tutorials/meshes/periodicPipe4Blocks/system/bfcMeshDict" > "$c/system/bfcMeshDict"
# fewer particles, inserted moving at 1.2 m/s along the axis
sed -i -e 's/particles   { S 1067; L 533; }/particles   { S 200; L 100; }\n    U           (0 0 1.2);/' \
    "$c/constant/demCloudProperties"
grep -q 'S 200; L 100' "$c/constant/demCloudProperties" || { echo "FAIL: insertion not edited"; exit 1; }
sed -i 's/^internalField   uniform (0 0 0);/internalField   uniform (0 0 1.4);/' "$c/0.orig/U"
run bfcMesh
run demInsertParticles
cp "$c"/0.orig/* "$c/0/"
# 0.06 s in steps of 1 ms; the drive at 5 m/s2 reaches 1.5 m/s from 1.4 within ~0.02 s
echo "endTime 0.06; writeInterval 0.01; deltaT 1e-3;" > "$c/system/endTime"
echo "gradient 5;" > "$c/constant/driveGradient"
if [ "$np" = 2 ]; then
    # against a serial run over the first 0.01 s (10 fluid steps, 4,000 DEM steps, particles
    # wrapped through the ends and migrating across the cyclic cut): the linear solvers
    # converged to 1e-13 without a relative tolerance, so that the two runs differ by the
    # parallel sums' round-off only (later the contacts amplify it)
    "$DEM_PYTHON" - "$c/system/fvSolution" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s, n1 = re.subn(r"solver +GAMG;\s*smoother +DIC;\s*tolerance +1e-7;\s*relTol +0.01;",
                "solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0;", s)
s, n2 = re.subn(r"solver +smoothSolver;\s*smoother +symGaussSeidel;\s*tolerance +1e-8;",
                "solver PBiCGStab; preconditioner DILU; tolerance 1e-13;", s)
if (n1, n2) != (1, 1):
    sys.exit("FAIL: the tutorial's linear solvers were not found in fvSolution")
open(p, "w").write(s)
PY
    cp -r "$c" "$work/serial"
    echo "endTime 0.01; writeInterval 0.01; deltaT 1e-3;" > "$work/serial/system/endTime"
    ( cd "$work/serial" && demPimpleFoam > log.demPimpleFoam 2>&1 ) \
        || { echo "FAIL: serial demPimpleFoam"; tail -20 "$work/serial/log.demPimpleFoam"; exit 1; }
fi
if [ "$np" -gt 1 ]; then
    if [ "$np" = 2 ]; then
        . "$DEM_PROJECT_DIR/etc/scripts/demDecomposition.sh"
        ( cd "$c" && demWriteSimpleDecomposition 1 1 2 )
    fi
    run decomposePar
    if [ "$np" = 2 ]; then
        grep -q "processorCyclic" "$c/processor0/constant/polyMesh/boundary" \
            || { echo "FAIL: the axial slabs do not meet across the cyclic ends"; exit 1; }
    fi
    ( cd "$c" && mpirun -np "$np" --oversubscribe demPimpleFoam -parallel > log.demPimpleFoam 2>&1 ) \
        || { echo "FAIL: mpirun -np $np demPimpleFoam"; tail -20 "$c/log.demPimpleFoam"; exit 1; }
    run reconstructPar
else
    run demPimpleFoam
fi
run postProcess -func writeCellVolumes -time 0:

"$DEM_PYTHON" - "$c" "$work/serial" <<'PY'
import glob, os, sys
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field, read_internal_field
case, serial = sys.argv[1], sys.argv[2]
L, rho = 0.09, 2000.0
G, dt, us = 5.0, 1e-3, 1.5
ok = True
def check(cond, msg):
    global ok
    print(("ok:   " if cond else "FAIL: ") + msg)
    ok = ok and bool(cond)

times = sorted((d for d in os.listdir(case) if d.replace(".", "", 1).isdigit()), key=float)
check(len(times) == 7, f"written times {times}")
ncell = len(read_internal_field(f"{case}/{times[-1]}/V"))
ref = None
z_prev = None
wrapped = 0
for t in times:
    cl = f"{case}/{t}/lagrangian/demCloud"
    x = read_cloud_field(f"{cl}/x").reshape(-1, 3)
    d = read_cloud_field(f"{cl}/d")
    sp = read_cloud_field(f"{cl}/speciesId").astype(int)
    ids = read_cloud_field(f"{cl}/origId").astype(int) * 16 + read_cloud_field(f"{cl}/origProcId").astype(int)
    order = np.argsort(ids)
    x, d, sp, ids = x[order], d[order], sp[order], ids[order]
    vol = np.pi / 6 * d**3
    state = (len(d), np.bincount(sp, minlength=2).tolist(), rho * vol.sum(), ids.tolist())
    if ref is None:
        ref = state
        check(ref[0] == 300 and ref[1] == [200, 100], f"t = {t}: 300 particles, 200 S + 100 L")
    else:
        check(state[0] == ref[0] and state[1] == ref[1] and state[3] == ref[3]
              and abs(state[2] - ref[2]) <= 1e-12 * ref[2],
              f"t = {t}: {state[0]} particles {state[1]}, mass {state[2]:.9e} kg "
              f"(start {ref[2]:.9e}), same ids")
    check(x[:, 2].min() >= 0 and x[:, 2].max() <= L,
          f"t = {t}: axial positions in [{x[:, 2].min():.5f}, {x[:, 2].max():.5f}] m within [0, {L}]")
    if z_prev is not None and len(z_prev) == len(x):
        wrapped += int(np.sum(x[:, 2] < z_prev - L / 2))
    z_prev = x[:, 2]
    if float(t) > 0:
        a = read_internal_field(f"{case}/{t}/alphac", ncell)[:, 0]
        V = read_internal_field(f"{case}/{t}/V", ncell)[:, 0]
        solid = np.sum((1 - a) * V)
        err = abs(solid - vol.sum()) / vol.sum()
        check(err < 1e-9, f"t = {t}: sum (1 - alphac) V = {solid:.9e} m3, particles "
              f"{vol.sum():.9e} m3 (relative {err:.1e}, tolerance 1e-9)")
check(wrapped > 10, f"{wrapped} crossings of the cyclic end z = L -> 0 between written times")
if os.path.isdir(f"{serial}/0.01"):
    def cloud(d):
        cl = f"{d}/lagrangian/demCloud"
        ids = read_cloud_field(f"{cl}/origId").astype(int) * 16 + read_cloud_field(f"{cl}/origProcId").astype(int)
        o = np.argsort(ids)
        return ids[o], read_cloud_field(f"{cl}/x").reshape(-1, 3)[o], read_cloud_field(f"{cl}/U").reshape(-1, 3)[o]
    (ip, xp, up), (i1, x1, u1) = cloud(f"{case}/0.01"), cloud(f"{serial}/0.01")
    z0 = cloud(f"{case}/0")[1][:, 2]
    crossed = int(np.sum(np.abs(xp[:, 2] - z0) > L / 2)) if len(z0) == len(xp) else 0
    ncell = len(read_internal_field(f"{serial}/0.01/U"))
    dU = np.abs(read_internal_field(f"{case}/0.01/U", ncell) - read_internal_field(f"{serial}/0.01/U", ncell)).max()
    same = np.array_equal(ip, i1)
    dx = np.abs(xp - x1).max() if same else np.inf
    du = np.abs(up - u1).max() if same else np.inf
    check(same and dx < 1e-12 and du < 1e-9 and dU < 1e-9 and crossed > 0,
          f"t = 0.01 against the serial run: max |dx| {dx:.1e} m (tolerance 1e-12), particle "
          f"|dU| {du:.1e}, liquid |dU| {dU:.1e} m/s (1e-9); {crossed} particles through the ends")

sw = sorted(glob.glob(f"{case}/postProcessing/oscillatingDrive/*/switching.dat"))
rows = np.loadtxt(sw[0], comments="#", ndmin=2) if sw else np.zeros((0, 4))
check(len(rows) >= 1, f"{len(rows)} reversal(s) of the drive")
if len(rows):
    t1, u1, s1 = rows[0, :3]
    pr = sorted(glob.glob(f"{case}/postProcessing/centreProbe/*/U"))
    tp, uz = [], []
    for line in open(pr[0]):
        if line.startswith("#"):
            continue
        w = line.replace("(", " ").replace(")", " ").split()
        tp.append(float(w[0])); uz.append(float(w[3]))
    tp, uz = np.array(tp), np.array(uz)
    # the reversal at t1 follows the velocity of the step before (t1 - dt): the first
    # step at which it reached the switch velocity
    k = int(np.argmin(np.abs(tp - (t1 - dt))))
    check(s1 == -1 and abs(uz[k] - u1) < 1e-9 and u1 >= us and uz[:k].max() < us,
          f"first reversal at t = {t1:g} s: the centre velocity {u1:.4f} m/s of the step "
          f"before is the first >= {us} (max before {uz[:k].max():.4f}), new sign {s1:+.0f}")
    rate_before = (uz[k] - uz[0]) / (tp[k] - tp[0])
    after = tp > t1
    rate_after = (uz[after][-1] - u1) / (tp[after][-1] - tp[k])
    check(0.5 * G < rate_before < 2 * G and -2 * G < rate_after < -0.5 * G,
          f"centre acceleration {rate_before:+.2f} m/s2 before the reversal, "
          f"{rate_after:+.2f} m/s2 after it (|G| = {G})")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY

# The graphics frames of the coupled run (no graphic process here, so they stay in the
# spool): every frame complete (all processors' pieces, the solver's count), and after the
# start the liquid's slice on the plane x = 0 (cells cut by it, U flowing, alphac in (0, 1])
PYTHONPATH="$DEM_PROJECT_DIR/applications/utilities/postProcessing/demGraphicProcess" \
    "$DEM_PYTHON" - "$c/postProcessing/demGraphics/frames" "$np" <<'PY'
import sys
import numpy as np
from demGraphicsSpoolReader import Frame, Piece, Spool
spool, np_ = Spool(sys.argv[1]), int(sys.argv[2])
frames = spool.scan()
ok = sorted(frames) == [0, 1, 2, 3] and all(len(p) == np_ for p in frames.values())
print(("ok:   " if ok else "FAIL: ") + "frames %s with %s pieces" % (sorted(frames), [len(p) for p in frames.values()]))
for k in sorted(frames):
    f = Frame([Piece(p) for p in frames[k].values()])
    uz = f.sliceU[:, 2] if len(f.sliceU) else np.zeros(1)
    good = f.complete() and f.nParticles == 300 and (k == 0 or (
        len(f.sliceAlpha) > 50 and np.abs(f.sliceCentre[:, 0]).max() < 0.005
        and 0 < f.sliceAlpha.min() and f.sliceAlpha.max() <= 1 and uz.mean() > 0.5))
    print(("ok:   " if good else "FAIL: ") + "frame %d: %d particles (solver %d), %d slice cells, "
          "alphac %.3f..%.3f, mean Uz %.3f m/s" % (k, f.nParticles, f.nGlobal, len(f.sliceAlpha),
          f.sliceAlpha.min() if len(f.sliceAlpha) else 0, f.sliceAlpha.max() if len(f.sliceAlpha) else 0,
          uz.mean()))
    ok = ok and good
sys.exit(0 if ok else 1)
PY
