#!/usr/bin/env bash
# Case test of insertion from files and cases (issue 16). A bed of 300 particles (N3, A3)
# settles for 0.15 s in one demBox case; a second case gets it
#   - from a CSV file with a header (columns shuffled, a comment, a blank line),
#   - from an OpenFOAM List file (FoamFile header, ((x) (U) (omega) species d) records),
#   - from the first case's cloud at its latest time (type case), and the same in binary;
# each time the count, species, diameters, positions, velocities and spins equal the
# settled bed's bit for bit. Then each refusal fires with its FATAL IO ERROR naming the file
# and line: an unknown species, an overlap, a particle outside the mesh, an unknown CSV
# column, an unknown species in the List file, a time the source case does not have.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-fileInsertion-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# the settled bed
demBoxCase "$work/bed" 0.15 0.15
sed -i '/UFluctuation/d' "$work/bed/constant/demCloudProperties"
runIn "$work/bed" blockMesh
runIn "$work/bed" demInsertParticles
runIn "$work/bed" demParticleFoam
[ -d "$work/bed/0.15/lagrangian/demCloud" ] || fail "the bed was not written at 0.15"

# a case whose 'insertion' is replaced: target <dir> <insertion body>
target() {
    demBoxCase "$1" 0.15 0.15
    "$DEM_PYTHON" - "$1/constant/demCloudProperties" "$2" <<'PY'
import sys
path, body = sys.argv[1], sys.argv[2]
text = open(path).read()
i = text.index("\ninsertion")
j = text.index("{", i)
depth, k = 0, j
while True:
    depth += {"{": 1, "}": -1}.get(text[k], 0)
    k += 1
    if depth == 0:
        break
open(path, "w").write(text[:i] + "\ninsertion\n{\n" + body + "\n}" + text[k:])
PY
    runIn "$1" blockMesh
}

# the bed as CSV and as List
"$DEM_PYTHON" - "$work/bed/0.15/lagrangian/demCloud" "$work" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
d, out = sys.argv[1], sys.argv[2]
x, U, w = (read_cloud_field(f"{d}/{f}") for f in ("x", "U", "omega"))
dia, sp = read_cloud_field(f"{d}/d"), read_cloud_field(f"{d}/speciesId").astype(int)
names = ["N3", "A3"]
r = lambda v: repr(float(v))
with open(f"{out}/bed.csv", "w") as f:
    f.write("# the settled bed of demBox, 0.15 s\nspecies, x, y, z, d, u, v, w, wx, wy, wz\n\n")
    for i in range(len(x)):
        f.write(", ".join([names[sp[i]]] + [r(v) for v in (*x[i], dia[i], *U[i], *w[i])]) + "\n")
with open(f"{out}/bed.dat", "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class List; object bed; }\n\n%d\n(\n" % len(x))
    for i in range(len(x)):
        v = lambda a: "(" + " ".join(r(c) for c in a) + ")"
        f.write("    (%s %s %s %s %s)\n" % (v(x[i]), v(U[i]), v(w[i]), names[sp[i]], r(dia[i])))
    f.write(")\n")
print("bed: %d particles, %s" % (len(x), np.bincount(sp).tolist()))
PY
cp "$work/bed.csv" "$work/bed.dat" "$work/bed/constant/"

same() {   # same <inserted case>: time 0 equals the bed at 0.15, bit for bit
    "$DEM_PYTHON" - "$work/bed/0.15/lagrangian/demCloud" "$1/0/lagrangian/demCloud" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
a, b = sys.argv[1], sys.argv[2]
ok = True
for f in ("x", "U", "omega", "d", "speciesId"):
    u, v = read_cloud_field(f"{a}/{f}"), read_cloud_field(f"{b}/{f}")
    if u.shape != v.shape or not np.array_equal(u, v):
        print("FAIL: %s differs (%s vs %s)" % (f, u.shape, v.shape))
        ok = False
ids = read_cloud_field(f"{b}/origId").astype(int)
if not np.array_equal(ids, np.arange(len(ids))) or len(ids) != 300:
    print("FAIL: origId is not 0..299")
    ok = False
print("%s: %d particles %s" % (b, len(ids), "equal" if ok else "DIFFER"))
sys.exit(0 if ok else 1)
PY
}

target "$work/csv" '    type file; file "<constant>/bed.csv";'
cp "$work/bed.csv" "$work/csv/constant/"
runIn "$work/csv" demInsertParticles
grep -q "Read 300 particles from .*bed.csv\" (csv)" "$work/csv/log.demInsertParticles" || fail "csv: not read"
same "$work/csv" || fail "csv insertion differs from the bed"

target "$work/list" '    type file; file "<constant>/bed.dat";'
cp "$work/bed.dat" "$work/list/constant/"
runIn "$work/list" demInsertParticles
same "$work/list" || fail "List insertion differs from the bed"

target "$work/fromCase" '    type case; case "../bed"; time latestTime;'
runIn "$work/fromCase" demInsertParticles
same "$work/fromCase" || fail "case insertion differs from the bed"

# the source written in binary (a restart of the bed's last time to 0.16, binary)
cp -r "$work/bed" "$work/bedBinary"
sed -i "s/^writeFormat .*/writeFormat     binary;/; s/^startFrom .*/startFrom       latestTime;/; s/^endTime .*/endTime         0.15;/" \
    "$work/bedBinary/system/controlDict"
( cd "$work/bedBinary" && foamFormatConvert -time 0.15 > log.foamFormatConvert 2>&1 ) || fail "foamFormatConvert"
grep -aq "format      binary" "$work/bedBinary/0.15/lagrangian/demCloud/x" || fail "the binary source is not binary"
target "$work/fromBinary" '    type case; case "../bedBinary"; time 0.15;'
runIn "$work/fromBinary" demInsertParticles
same "$work/fromBinary" || fail "case insertion from binary differs from the bed"

# refusals: refused <case> <file pattern and line> <message>
refused() {
    local c=$1 at=$2 msg=$3
    ( cd "$c" && demInsertParticles -overwrite > log.refused 2>&1 ) && fail "accepted: $msg"
    grep -q "FOAM FATAL IO ERROR" "$c/log.refused" || { cat "$c/log.refused"; fail "no FATAL IO ERROR for: $msg"; }
    grep -qF "$msg" "$c/log.refused" || { tail -15 "$c/log.refused"; fail "message '$msg' missing"; }
    grep -qE "^file: .*$at" "$c/log.refused" || { tail -15 "$c/log.refused"; fail "no 'file: ...$at' for: $msg"; }
    echo "refused: $msg ($(grep -E '^file: ' "$c/log.refused"))"
}
csv="$work/csv/constant/bed.csv"
# data rows start on line 4; the 5th particle is on line 8
cp "$work/bed.csv" "$csv"; sed -i '8s/^[NA]3,/XX,/' "$csv"
refused "$work/csv" "bed.csv at line 8." "unknown species 'XX'"
cp "$work/bed.csv" "$csv"; sed -n 4p "$work/bed.csv" | sed 's/, \([-0-9.e]*\), /, \1, /' >> "$csv"
refused "$work/csv" "bed.csv at line 304." "overlaps the one of"
grep -q "overlaps the one of .*bed.csv line 4 " "$work/csv/log.refused" || fail "the overlapped particle's line is not named"
cp "$work/bed.csv" "$csv"; sed -i '10s/^\([NA]3\), [^,]*,/\1, 0.2,/' "$csv"
refused "$work/csv" "bed.csv at line 10." "is (partly) outside the mesh"
cp "$work/bed.csv" "$csv"; sed -i '2s/, wz/, foo/' "$csv"
refused "$work/csv" "bed.csv at line 2." "Unknown column 'foo'"
cp "$work/bed.csv" "$csv"; sed -i '12s/, [^,]*$/, zz/' "$csv"
refused "$work/csv" "bed.csv at line 12." "column 'wz' = 'zz' is not a finite number"
lst="$work/list/constant/bed.dat"
cp "$work/bed.dat" "$lst"; sed -i '9s/ N3 / Q7 /; 9s/ A3 / Q7 /' "$lst"
refused "$work/list" "bed.dat at line 9." "unknown species 'Q7'"
sed -i 's/time latestTime;/time 9;/' "$work/fromCase/constant/demCloudProperties"
refused "$work/fromCase" "demCloudProperties" "Time 9 is not a time of the source case"
echo PASS
