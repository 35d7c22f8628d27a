#!/usr/bin/env bash
# Case test of binary output (issue 16): the shaken demBox (300 particles, contact history)
# run to 0.02 s, written at 0.01 and 0.02, once with writeFormat ascii and once binary.
# Asserts:
#   - every cloud file of the binary run is binary; the particles (x U omega d speciesId
#     origId) at 0.02 are bitwise equal to the ASCII run's (17 digits);
#   - decomposePar (2 processors) and reconstructPar of the binary time give back the
#     same files' values bitwise;
#   - foamToVTK reads the binary cloud: 300 lagrangian points at the particles' positions
#     (to its Float32 output);
#   - demMixingAnalysis and demPathlines give byte-identical output for both runs;
#   - the binary cloud is smaller; prints the bytes per particle per write of both.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-binary-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for fmt in ascii binary; do
    DEM_WRITE_FORMAT=$fmt demBoxCase "$work/$fmt" 0.02 0.01
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains 2;/; s/n           (2 2 1);/n           (2 1 1);/" \
        "$work/$fmt/system/decomposeParDict"
    cp "$DEM_PROJECT_DIR/tests/cases/demAnalysisBox/system/demMixingAnalysisDict" "$work/$fmt/system/"
    cat > "$work/$fmt/system/demPathlinesDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object demPathlinesDict; }
grid { min (0.005 0.005 0.005); max (0.045 0.045 0.085); n (4 4 6); }
minSamples 1;
seeding { type cells; stride 2; }
maxSteps 50;
DICT
    runIn "$work/$fmt" blockMesh
    runIn "$work/$fmt" demInsertParticles
    runIn "$work/$fmt" demParticleFoam
done
b="$work/binary/0.02/lagrangian/demCloud"
for f in "$b"/*; do
    grep -aq "^    format      binary;" "$f" || fail "$(basename "$f") of the binary run is not binary"
done
grep -aq "^    format      ascii;" "$work/ascii/0.02/lagrangian/demCloud/x" || fail "the ASCII run's x is not ASCII"

equal() {   # equal <cloud dir> <cloud dir>: the same particles (origId; one origProcId
            # here), the same values bit for bit
    "$DEM_PYTHON" - "$@" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
a, b = sys.argv[1], sys.argv[2]
ok = True
# in the order of the particle ids (reconstructPar gathers the processors' in turn)
oa = np.argsort(read_cloud_field(a + "/origId"), kind="stable")
ob = np.argsort(read_cloud_field(b + "/origId"), kind="stable")
for f in ("x", "U", "omega", "d", "speciesId", "origId"):
    u, v = read_cloud_field(a + "/" + f)[oa], read_cloud_field(b + "/" + f)[ob]
    if u.shape != v.shape or not np.array_equal(u, v):
        print("FAIL: %s differs between %s and %s" % (f, a, b))
        ok = False
n = len(read_cloud_field(a + "/origId"))
if n != 300:
    print("FAIL: %d particles, expected 300" % n)
    ok = False
sys.exit(0 if ok else 1)
PY
}
equal "$work/ascii/0.02/lagrangian/demCloud" "$b" || fail "ASCII and binary runs differ"

# decomposePar and reconstructPar of the binary time
cp -r "$work/binary/0.02" "$work/written-0.02"
runIn "$work/binary" decomposePar -time 0.02
grep -aq "^    format      binary;" "$work/binary/processor1/0.02/lagrangian/demCloud/x" \
    || fail "decomposePar did not write binary"
rm -rf "$work/binary/0.02"
runIn "$work/binary" reconstructPar -time 0.02
equal "$work/written-0.02/lagrangian/demCloud" "$b" || fail "decomposePar + reconstructPar changed the cloud"

# foamToVTK reads the binary cloud
runIn "$work/binary" foamToVTK -ascii -time 0.02 -no-internal -no-boundary
vtk=$(find "$work/binary/VTK/lagrangian/demCloud" -name "*.vtp" | head -1)
[ -n "$vtk" ] || fail "foamToVTK wrote no lagrangian file"
"$DEM_PYTHON" - "$vtk" "$b" <<'PY' || fail "foamToVTK's points are not the particles"
import sys, os, re
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
text = open(sys.argv[1]).read()
n = int(re.search(r"NumberOfPoints='(\d+)'", text).group(1))
m = re.search(r"Name='Points'[^>]*format='ascii'>", text)
pts = np.array(text[m.end():].split("<")[0].split(), dtype=float).reshape(n, 3)
x = read_cloud_field(sys.argv[2] + "/x")
d = max(np.min(np.abs(pts - p).max(axis=1)) for p in x)
print("foamToVTK: %d points, each particle within %.1e m of one (Float32, 6 digits)" % (n, d))
sys.exit(0 if n == 300 and d < 1e-7 else 1)
PY

# the analysis utilities read both alike
for fmt in ascii binary; do
    runIn "$work/$fmt" demMixingAnalysis
    runIn "$work/$fmt" demPathlines
done
for f in demMixingAnalysis/mixing.dat demMixingAnalysis/centreOfMass.dat demMixingAnalysis/bed.dat \
         demPathlines/pathlines_N3.vtk demPathlines/averagedVelocity_A3.vtk; do
    cmp -s "$work/ascii/postProcessing/$f" "$work/binary/postProcessing/$f" || fail "$f differs"
done
[ "$(grep -vc '^#' "$work/binary/postProcessing/demMixingAnalysis/mixing.dat")" = 3 ] \
    || fail "mixing.dat has not 3 times"

# sizes
sa=$(cat "$work/ascii/0.02/lagrangian/demCloud"/* | wc -c)
sb=$(cat "$work/written-0.02/lagrangian/demCloud"/* | wc -c)
echo "cloud at 0.02 (300 particles, with forces and contact history): ASCII $sa B ($((sa / 300)) B/particle), binary $sb B ($((sb / 300)) B/particle)"
[ "$sb" -lt "$sa" ] || fail "binary is not smaller"
echo PASS
