#!/usr/bin/env bash
# ParaView readability (script test): a cloud written by demInsertParticles on tests/cases/demBox
# is read by ParaView's built-in OpenFOAMReader (case.foam, MeshRegions lagrangian/demCloud) with
# all 300 particles and the fields d, U, speciesId, origId; the snapshots of demCloudSnapshots,
# serial and on 2 processors (.pvtp pieces), read back with the same 300 particle ids.
# Fails when pvpython or xvfb-run is missing (after the file checks); exit 77 (CTest:
# skipped) instead with DEM_ALLOW_SKIP=1.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
haveParaView=1
command -v pvpython >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1 || haveParaView=0
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-paraview-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
run() { local d=$1; shift; ( cd "$d" && "$@" > "log.$1" 2>&1 ) || { echo "FAIL: $* in $d"; tail -20 "$d/log.$1"; exit 1; }; }

case=$work/demBox
cp -r "$DEM_PROJECT_DIR/tests/cases/demBox" "$case"
run "$case" blockMesh
run "$case" demInsertParticles
touch "$case/case.foam"
run "$case" demCloudSnapshots -name serial
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains 2;/; s/n           (2 2 1);/n           (2 1 1);/" \
    "$case/system/decomposeParDict"
run "$case" decomposePar
( cd "$case" && mpirun -np 2 --oversubscribe demCloudSnapshots -parallel -name parallel > log.mpirun 2>&1 ) \
    || { echo "FAIL: mpirun demCloudSnapshots"; tail -20 "$case/log.mpirun"; exit 1; }

# The snapshot files themselves (no ParaView needed): 2 pieces holding all 300 particles
snap=$case/VTK/demSnapshots
[ "$(grep -c '<Piece Source' "$snap/parallel_000000.pvtp")" = 2 ] || { echo "FAIL: .pvtp does not list 2 pieces"; exit 1; }
count() { grep -ho 'NumberOfPoints="[0-9]*"' "$@" | grep -o '[0-9]*' | awk '{s += $1} END {print s}'; }
[ "$(count "$snap"/parallel_000000/*.vtp)" = 300 ] || { echo "FAIL: the parallel pieces do not hold 300 particles"; exit 1; }
[ "$(count "$snap/serial_000000.vtp")" = 300 ] || { echo "FAIL: the serial snapshot does not hold 300 particles"; exit 1; }
echo "snapshot files: serial 300 particles, parallel 2 pieces with 300 particles"

if [ "$haveParaView" = 0 ]; then
    echo "pvpython or xvfb-run missing (apt-get install python3-paraview xvfb;"
    echo "etc/scripts/installPrerequisites installs them): ParaView reading not checked"
    # a failure, not a skip: CTest would report a skipped test among the passed ones
    [ "${DEM_ALLOW_SKIP:-0}" = 1 ] && { echo "SKIP (DEM_ALLOW_SKIP=1)"; exit 77; }
    echo "FAIL (DEM_ALLOW_SKIP=1 turns this into a skip on a machine without ParaView)"
    exit 1
fi

cat > "$work/check.py" <<'PY'
import sys
from paraview.simple import OpenFOAMReader, PVDReader
from paraview import servermanager as sm
case = sys.argv[1]
ok = True

def leaves(d):
    if d.IsA("vtkMultiBlockDataSet"):
        for i in range(d.GetNumberOfBlocks()):
            b = d.GetBlock(i)
            if b is not None:
                yield from leaves(b)
    else:
        yield d

def summary(d):
    n, names, ids = 0, set(), []
    for leaf in leaves(d):
        n += leaf.GetNumberOfPoints()
        pd = leaf.GetPointData()
        names |= {pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())}
        a = pd.GetArray("origId")
        if a is not None:
            ids += [int(a.GetValue(i)) for i in range(a.GetNumberOfTuples())]
    return n, names, sorted(ids)

r = OpenFOAMReader(FileName=case + "/case.foam")
r.SkipZeroTime = 0      # the cloud is at time 0
r.Refresh()             # rescan: the regions of time 0 become available
r.UpdatePipelineInformation()
print("OpenFOAMReader regions:", list(r.MeshRegions.Available))
r.MeshRegions = ["lagrangian/demCloud"]
r.LagrangianArrays = list(r.LagrangianArrays.Available)
r.UpdatePipeline(0.0)
n, names, ids = summary(sm.Fetch(r))
print("OpenFOAMReader: %d points, arrays %s" % (n, sorted(names)))
if n != 300 or not {"d", "U", "speciesId", "origId"} <= names or ids != list(range(300)):
    print("FAIL: expected 300 particles with d, U, speciesId, origId 0..299"); ok = False

for stem in ("serial", "parallel"):
    p = PVDReader(FileName=case + "/VTK/demSnapshots/%s.pvd" % stem)
    p.UpdatePipeline(0.0)
    n, names, pids = summary(sm.Fetch(p))
    print("%s snapshot: %d points, arrays %s" % (stem, n, sorted(names)))
    if n != 300 or pids != list(range(300)) or not {"d", "U", "speciesId", "origId"} <= names:
        print("FAIL: %s snapshot lacks particles or fields" % stem); ok = False
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY

xvfb-run -a pvpython "$work/check.py" "$case" > "$work/log.check" 2>&1 || { cat "$work/log.check"; exit 1; }
grep -E "points|regions|PASS|FAIL" "$work/log.check"
grep -q "^PASS" "$work/log.check"
