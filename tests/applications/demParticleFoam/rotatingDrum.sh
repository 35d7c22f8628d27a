#!/usr/bin/env bash
# Case test of the drum tutorials (issue 15): the inputs of tutorials/rotatingCylinder/<case>
# (bfcMesh O-grid, 300 particles of Table 2, the exact cylinder wall, the end plates from
# the mesh patches, tilted gravity for the I- cases), shortened: settling to 0.25 s, the
# walls rotating from 0.25 s (a startTime inside the run), end at 0.5 s. Serially and on 4
# processors (blocks: the four bfcMesh sub-blocks, which meet at the drum axis; slabs:
# axial slabs). Asserts
#   - the decomposed run equals the serial one bit for bit (positions, velocities, spins);
#   - before the start the bed lies at the bottom: mean angle about the axis within 3 deg
#     of the bottom, mean speed below 20 mm/s (settling);
#   - the rotation drags the bed: within 0.25 s of the start its mean angle rises toward
#     the rising wall (the side the bottom of the wall moves to) by 15 to 35 deg (about
#     the friction angle atan 0.4 = 21.8 deg; the bed then slips back and rises again),
#     and 0.05 s after the start the particles touching the wall move azimuthally with
#     it on average, no faster than it.
#   rotatingDrum.sh H-N3A3|H-N6A3|I-N3A3|I-N6A3 [nProcs [blocks|slabs]]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
caseName=${1:-H-N3A3}; np=${2:-4}; decomposition=${3:-blocks}
[ -d "$DEM_PROJECT_DIR/tutorials/rotatingCylinder/$caseName" ] || { echo "unknown case $caseName" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-rotatingDrum-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# setUp <dir>: the tutorial's own inputs (not what a run of it left there), shortened
setUp() {
    local top=$1 c=$1/$caseName
    mkdir -p "$c"
    cp -r "$DEM_PROJECT_DIR/tutorials/rotatingCylinder/common" "$top/"
    cp -r "$DEM_PROJECT_DIR/tutorials/rotatingCylinder/$caseName/"{constant,system} "$c/"
    rm -rf "$c/constant/polyMesh" "$c/constant/cellDecomposition" "$c/system/decomposeParDict"
    cp "$DEM_PROJECT_DIR/tutorials/meshes/drumOGrid/system/bfcMeshDict" "$c/system/"
    printf 'endTime         0.5;\nwriteInterval   0.05;\n' >> "$top/common/controlDict.common"
    sed -i 's/^\( *startTime  *\)0.5;/\10.25;/' "$top/common/demCloudProperties.common"
    grep -q "startTime   0.25;" "$top/common/demCloudProperties.common" || fail "set-up (startTime)"
    # no graphic process here (drumGraphicProcess.sh tests it)
    "$DEM_PYTHON" - "$top/common/demCloudProperties.common" <<'PY'
import re, sys
p = sys.argv[1]; s = open(p).read()
s, n = re.subn(r"\ngraphics\s*\{[^}]*\}\n", "\n", s)
assert n == 1, "no graphics block"
open(p, "w").write(s)
PY
    ( cd "$c" && bfcMesh > log.bfcMesh 2>&1 && demInsertParticles > log.demInsertParticles 2>&1 ) \
        || { tail -20 "$c"/log.*; fail "set-up of $c"; }
}

setUp "$work/serial"
( cd "$work/serial/$caseName" && demParticleFoam > log.demParticleFoam 2>&1 ) \
    || { tail -20 "$work/serial/$caseName/log.demParticleFoam"; fail "serial demParticleFoam"; }

setUp "$work/parallel"
c="$work/parallel/$caseName"
if [ "$decomposition" = blocks ]; then
    [ "$np" = 4 ] || fail "blocks needs 4 processors"
    cat > "$c/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 4;
method          manual;
manualCoeffs    { dataFile "cellDecomposition"; }
DICT
else
    cat > "$c/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $np;
method          simple;
coeffs          { n (1 1 $np); }
DICT
fi
sed -i 's/^timeStep /checkParticlesEveryStep yes;\ntimeStep /' "$work/parallel/common/demCloudProperties.common"
grep -q "^checkParticlesEveryStep yes;" "$work/parallel/common/demCloudProperties.common" || fail "set-up (checkParticlesEveryStep)"
( cd "$c" && decomposePar > log.decomposePar 2>&1 \
    && mpirun -np "$np" --oversubscribe demParticleFoam -parallel > log.demParticleFoam 2>&1 \
    && reconstructPar -lagrangianFields '(".*")' > log.reconstructPar 2>&1 ) \
    || { tail -20 "$c"/log.*; fail "decomposed run on $np processors ($decomposition)"; }

"$DEM_PYTHON" - "$work/serial/$caseName" "$c" "$np" "$decomposition" <<'PY'
import sys, os, math, re
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
serial, par, np_, how = sys.argv[1:5]
ok = True
def fail(msg):
    global ok
    ok = False
    print("FAIL:", msg)
def cloud(case, t):
    d = f"{case}/{t}/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    o = np.argsort(ids)
    return {k: read_cloud_field(f"{d}/{k}")[o] for k in ("x", "U", "omega", "d")} | {"id": ids[o]}
s_end, p_end = cloud(serial, "0.5"), cloud(par, "0.5")
if len(s_end["id"]) != 300 or not np.array_equal(s_end["id"], p_end["id"]):
    fail(f"particle sets differ: serial {len(s_end['id'])}, {np_} processors {len(p_end['id'])}")
else:
    d = {k: float(np.abs(s_end[k] - p_end[k]).max()) for k in ("x", "U", "omega")}
    print(f"serial vs {np_} processors ({how}) at 0.5 s: max |dx| {d['x']:.1e} m, |dU| {d['U']:.1e} m/s, |domega| {d['omega']:.1e} 1/s")
    if any(v != 0.0 for v in d.values()):
        fail("the decomposed run is not bitwise equal to the serial one")
# the rotation: 0.93 rev/s about +z; the bottom of the wall moves to +x (omega x r at
# r = (0, -R, 0)), so the bed is dragged toward +x: angles from the bottom, > 0 toward +x
R, omega = 0.025, 2 * math.pi * 0.93
def angle(c):
    return math.degrees(float(np.mean(np.arctan2(c["x"][:, 0], -c["x"][:, 1]))))
def wall_layer_speed(c):
    """Mean azimuthal speed of the particles touching the wall (centres within 0.6 d)."""
    r = np.hypot(c["x"][:, 0], c["x"][:, 1])
    layer = r > R - 0.6 * c["d"]
    e_theta = np.stack([-c["x"][:, 1], c["x"][:, 0]], axis=1) / r[:, None]
    v_theta = np.sum(c["U"][:, :2] * e_theta, axis=1)
    return (float(v_theta[layer].mean()) if layer.any() else float("nan")), int(layer.sum())
start = cloud(serial, "0.25")
a0, v0 = angle(start), float(np.linalg.norm(start["U"], axis=1).mean())
after = {t: cloud(serial, t) for t in ("0.3", "0.35", "0.4", "0.45", "0.5")}
angles = {t: angle(c) for t, c in after.items()}
aMax = max(angles.values())
vw, nw = wall_layer_speed(after["0.3"])
print(f"bed angle {a0:+.2f} deg at the start (mean speed {v0*1e3:.1f} mm/s), then "
      + ", ".join(f"{a:+.1f}" for a in angles.values()) + " deg at 0.3 .. 0.5 s; "
      f"wall layer ({nw} particles) at 0.3 s: azimuthal speed {vw:.4f} m/s, the wall's {omega*R:.4f}")
if abs(a0) > 3:
    fail(f"the settled bed is not at the bottom ({a0:+.2f} deg)")
if v0 > 0.02:
    fail(f"the bed has not settled before the rotation (mean speed {v0:.3e} m/s)")
# the wall lifts the bed to about the friction angle, atan(0.4) = 21.8 deg
if not 15 < aMax - a0 < 35:
    fail(f"the rotation lifted the bed by at most {aMax - a0:+.2f} deg (expected 15 to 35)")
if not 0 < vw <= omega * R:
    fail(f"the wall layer does not move with the wall ({vw:.4f} m/s)")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
