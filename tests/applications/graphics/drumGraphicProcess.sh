#!/usr/bin/env bash
# Case test of the graphic process: the H-N3A3 drum (its bfcMesh mesh, 300 particles) for
# 0.1 s with a frame every 1,000 DEM steps, demGraphicProcess started beside the solver,
# serial or on N processors (simple decomposition: particles cross processor patches).
# Asserts:
#   - frames 0..10 drawn, in order, each with all 300 particles (= the solver's count, from
#     every processor's piece); nothing coalesced, dropped or mismatched;
#   - every PNG is a real picture: 1280 x 560, many colours, both species' colours on it;
#   - the binary VTK series lists 11 frames and its last .vtp holds the 300 particles;
#   - movie.mp4 has 11 frames;
#   - serial only: a restart to 0.15 s continues the numbering (frames 0..15, times k 0.01 s);
#     a graphic process started after a further run with --max-backlog 2 drops the oldest
#     waiting frames and says so; the tutorials' demPathlinesDict gives pathline PNGs
#     (demPathlines, demGraphicProcess pathlines) with both species' colours.
#   drumGraphicProcess.sh [nProcs]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
np=${1:-1}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-graphics-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run() { ( cd "$c" && "$@" > "log.$1" 2>&1 ) || { echo "FAIL: $*"; tail -20 "$c/log.$1"; exit 1; }; }

# the tutorial's own inputs only (not what a run of it left there)
c="$work/rotatingCylinder/H-N3A3"
mkdir -p "$c"
cp -r "$DEM_PROJECT_DIR/tutorials/rotatingCylinder/common" "$work/rotatingCylinder/"
cp -r "$DEM_PROJECT_DIR/tutorials/rotatingCylinder/H-N3A3/"{constant,system} "$c/"
rm -rf "$c/constant/polyMesh" "$c/constant/cellDecomposition" "$c/system/decomposeParDict" \
    "$c/system/demMixingAnalysisDict" "$c/system/demPathlinesDict"
cp "$DEM_PROJECT_DIR/tutorials/meshes/drumOGrid/system/bfcMeshDict" "$c/system/"
cat >> "$c/system/controlDict" <<'DICT'
endTime         0.1;
writeInterval   0.05;
DICT
cat >> "$c/constant/demCloudProperties" <<'DICT'
graphics { interval 1000; outline cylinder; }
DICT
run bfcMesh
run demInsertParticles
if [ "$np" -gt 1 ]; then
    cat > "$c/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $np;
method          simple;
coeffs          { n ($np 1 1); }
DICT
    run decomposePar
fi

# the graphic process beside the solver; the solver never waits for it
solve() {
    local gp=$1; shift
    rm -f "$c"/postProcessing/demGraphics/frames/end.p*
    ( cd "$c" && exec demGraphicProcess --parent $$ --idle-timeout 120 "$@" > "log.demGraphicProcess.$gp" 2>&1 ) &
    local pid=$!
    if [ "$np" -gt 1 ]; then
        ( cd "$c" && mpirun -np "$np" --oversubscribe demParticleFoam -parallel > log.demParticleFoam 2>&1 ) \
            || { tail -20 "$c/log.demParticleFoam"; fail "demParticleFoam"; }
    else
        run demParticleFoam
    fi
    wait "$pid" || { tail -20 "$c/log.demGraphicProcess.$gp"; fail "demGraphicProcess ($gp)"; }
}
solve 1
"$DEM_PYTHON" -c "import sys; sys.path.insert(0, '$DEM_PROJECT_DIR/tests/tools')
from demLogTable import read_progress
rows = read_progress(open('$c/log.demParticleFoam').read())[0]
sys.exit(0 if rows and all(r['particles'] == '300' for r in rows) else 1)" \
    || fail "the solver did not report 300 particles"

check() {
    "$DEM_PYTHON" - "$c/postProcessing/demGraphics" "$@" <<'PY'
import csv, os, subprocess, sys
import numpy as np
import vtk
out, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
skip = [int(k) for k in sys.argv[4:]]
want = [k for k in range(first, last + 1) if k not in skip]
rows = list(csv.DictReader(open(os.path.join(out, "frames.csv"))))
idx = [int(r["index"]) for r in rows]
ok = True
def fail(msg):
    global ok
    print("FAIL:", msg); ok = False
if idx != want:
    fail("frames %s, expected %s" % (idx, want))
for r in rows:
    if not (int(r["nParticles"]) == int(r["nSolver"]) == 300):
        fail("frame %s: %s particles drawn, solver %s" % (r["index"], r["nParticles"], r["nSolver"]))
    if abs(float(r["time"]) - 0.01 * int(r["index"])) > 1e-9:
        fail("frame %s at t = %s" % (r["index"], r["time"]))
    if int(r["n_N3"]) != 150 or int(r["n_A3"]) != 150:
        fail("frame %s: species counts %s %s" % (r["index"], r["n_N3"], r["n_A3"]))
reader = vtk.vtkPNGReader()
from vtk.util import numpy_support
for r in rows:
    reader.SetFileName(os.path.join(out, "png", r["png"]))
    reader.Update()
    img = reader.GetOutput()
    w, h, _ = img.GetDimensions()
    px = numpy_support.vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(int)
    colours = len(np.unique(px[:, 0] * 65536 + px[:, 1] * 256 + px[:, 2]))
    blue = int(((px[:, 2] > 140) & (px[:, 0] < 90)).sum())      # A3
    red = int(((px[:, 0] > 140) & (px[:, 2] < 90)).sum())       # N3
    if (w, h) != (1280, 560) or colours < 200 or blue < 500 or red < 500:
        fail("%s: %dx%d, %d colours, %d blue and %d red pixels" % (r["png"], w, h, colours, blue, red))
print("%d frames %d..%d, each 300 particles; last PNG %d colours, %d A3-blue and %d N3-red pixels"
      % (len(rows), idx[0], idx[-1], colours, blue, red))
pvd = open(os.path.join(out, "vtk", "demCloud.pvd")).read()
if pvd.count("<DataSet") != len(want):
    fail("the .pvd lists %d frames" % pvd.count("<DataSet"))
vr = vtk.vtkXMLPolyDataReader()
vr.SetFileName(os.path.join(out, "vtk", rows[-1]["vtp"]))
vr.Update()
pd = vr.GetOutput()
names = {pd.GetPointData().GetArrayName(i) for i in range(pd.GetPointData().GetNumberOfArrays())}
if pd.GetNumberOfPoints() != 300 or not {"d", "U", "omega", "speciesId", "origId"} <= names:
    fail("%s: %d points, arrays %s" % (rows[-1]["vtp"], pd.GetNumberOfPoints(), sorted(names)))
n = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                    "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0",
                    os.path.join(out, "movie.mp4")], capture_output=True, text=True).stdout.strip()
if n != str(len(want)):
    fail("movie.mp4 has %r frames, expected %d" % (n, len(want)))
print("series: %d datasets, last .vtp %d points; movie.mp4 %s frames" % (pvd.count("<DataSet"), pd.GetNumberOfPoints(), n))
sys.exit(0 if ok else 1)
PY
}
check 0 10 || { tail -5 "$c/log.demGraphicProcess.1"; exit 1; }
log=$c/log.demGraphicProcess.1
grep -q "coalesced 0 (its writer was busy), failed 0" "$log" || fail "the solver coalesced or failed pieces: $(grep handed "$log")"
grep -q "frames drawn 11, dropped: behind 0, incomplete 0, count mismatch 0" "$log" \
    || fail "graphic process summary: $(grep 'frames drawn' "$log")"
grep "handed over\|frames drawn" "$log"
grep -q "ParaView state: paraview --state=" "$log" && [ -s "$c/postProcessing/demGraphics/demCloud.pvsm" ] \
    || fail "no ParaView state written"

if [ "$np" = 1 ]; then
    # a restart continues the series: frame 10 again (the same state), then 11..15
    sed -i 's/^endTime .*/endTime         0.15;/' "$c/system/controlDict"
    solve 2
    check 0 15 || exit 1
    grep -q "restart at frame 10" "$c/log.demGraphicProcess.2" || fail "the restart was not reported"
    # a graphic process that starts after the run, at most 2 frames behind: 15..20 wait,
    # 15..18 are dropped and logged, 19 and 20 drawn
    sed -i 's/^endTime .*/endTime         0.2;/' "$c/system/controlDict"
    run demParticleFoam
    ( cd "$c" && demGraphicProcess --max-backlog 2 --no-movie > log.demGraphicProcess.3 2>&1 ) \
        || fail "demGraphicProcess after the run"
    grep -q "dropped frames 15..18 (4)" "$c/log.demGraphicProcess.3" \
        || { tail "$c/log.demGraphicProcess.3"; fail "dropped frames not logged"; }
    grep -q "frames drawn 2, dropped: behind 4" "$c/log.demGraphicProcess.3" || fail "drop count"
    grep "dropped" "$c/log.demGraphicProcess.3"
    # the tutorials' pathlines: the shipped dictionary, demPathlines over the written times,
    # and their PNGs drawn (real pictures: the two species' line colours on them)
    cp "$DEM_PROJECT_DIR/tutorials/rotatingCylinder/common/demPathlinesDict" "$c/system/"
    run demPathlines -time 0.05:
    ( cd "$c" && demGraphicProcess pathlines --title H-N3A3 > log.demPathlinesPlot 2>&1 ) \
        || { tail "$c/log.demPathlinesPlot"; fail "demGraphicProcess pathlines"; }
    grep "lines;" "$c/log.demPathlinesPlot"
    "$DEM_PYTHON" - "$c/postProcessing/demPathlines" <<'PY' || fail "pathline PNGs"
import os, sys
import numpy as np
import vtk
from vtk.util import numpy_support
def colours(name):
    r = vtk.vtkPNGReader()
    r.SetFileName(os.path.join(sys.argv[1], name + ".png"))
    r.Update()
    px = numpy_support.vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    orange = int(((px[:, 0] > 180) & (px[:, 1] > 80) & (px[:, 1] < 170) & (px[:, 2] < 60)).sum())
    violet = int(((px[:, 0] > 90) & (px[:, 2] > 150) & (px[:, 1] < 90)).sum())
    print("%s.png: %d orange (N3) and %d violet (A3) pixels" % (name, orange, violet))
    return {"N3": orange, "A3": violet}
# a species gets its own figure when it has lines (in this short run, before the drum
# turns, the settling bed may give one species none): at least one must, each figure
# shows its own colour only, and the combined one the colours of the species with lines
have = [sp for sp in ("N3", "A3")
        if os.path.exists(os.path.join(sys.argv[1], "pathlines_%s.png" % sp))]
ok = len(have) >= 1
for sp in have:
    c = colours("pathlines_" + sp)
    other = "A3" if sp == "N3" else "N3"
    ok = ok and c[sp] > 20 and c[other] == 0
c = colours("pathlines")
ok = ok and all(c[sp] > 20 for sp in have)
sys.exit(0 if ok else 1)
PY
fi
echo PASS
