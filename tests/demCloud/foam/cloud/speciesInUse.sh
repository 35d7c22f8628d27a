#!/usr/bin/env bash
# Case test (issue 10): the Verlet skin, the halo, the spatial order's cells and the
# time-step check follow the species in use (particles on any processor, or an injection),
# not every species the dictionary lists. The demBox fixture (N3 and A3, d 3.3 mm) with a
# third species N9 (d 9 mm, a thousand times stiffer: its pairs are the shortest contacts)
# that has no particles:
#   - the log names N9 as left out, the skin is 0.1 x 3.3 mm (not 0.1 x 9 mm), and the
#     sub-steps are the fixture's (N9's pairs would need several times more);
#   - the run is bitwise equal to the fixture without N9 (id order: the results do not
#     depend on the skin; a different sub-step would change every bit);
#   - with an injection of N9 the species is in use from the start: skin 0.1 x 9 mm, and
#     the sub-steps resolve N9's pairs;
#   - with N > 1: the halo width is 3.3 mm + skin, and the decomposed run in the spatial
#     order (whose cells are the diameter in use: the processors must agree on it) is
#     bitwise equal to the serial one.
#   speciesInUse.sh [N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
np=${1:-1}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-speciesInUse-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
end=0.05

addN9()   # case: a third species, 9 mm, listed but not inserted (the repeated 'species'
{         # dictionary merges into the fixture's: N3, A3, N9)
    printf '%s\n' 'species { N9 { diameter 9e-3; density 1140; E 5.0e4; kn 5.0e7; nu 0.46; e 0.77; mu 0.4; } }' \
        >> "$1/constant/demCloudProperties"
}
skinIs()   # log, expected skin [m]: the log's 'Verlet skin' to 1e-12 relative
{
    local v
    v=$(grep -o 'Verlet skin [0-9.e+-]*' "$1" | head -1 | awk '{print $3}')
    "$DEM_PYTHON" -c "import sys; sys.exit(0 if abs(float('${v:-nan}') - $2) <= 1e-12*$2 else 1)" \
        || { echo "FAIL: Verlet skin ${v:-none} in $1, expected $2"; exit 1; }
}
subSteps()   # log: the sub-steps per DEM step of the stability report
{
    grep -o 'in [0-9]* sub-step(s)' "$1" | head -1 | awk '{print $2}'
}
sameClouds()   # case-a case-b label fields...: the clouds at $end bitwise equal field by field
{              # (sorted by origId), and the particles moved (case a's time 0 to $end)
    local a=$1 b=$2 label=$3; shift 3
    "$DEM_PYTHON" - "$a" "$b" "$end" "$label" "$@" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
a, b, t, label, fields = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
def cloud(case, time):
    d = f"{case}/{time}/lagrangian/demCloud"
    ids = read_cloud_field(f"{d}/origId").astype(int)
    o = np.argsort(ids)
    return ids[o], {f: np.asarray(read_cloud_field(f"{d}/{f}"))[o] for f in fields if time != "0" or f == "x"}
ia, fa = cloud(a, t)
ib, fb = cloud(b, t)
moved = np.linalg.norm(fa["x"] - cloud(a, "0")[1]["x"], axis=1).max()
ok = len(ia) == 300 and np.array_equal(ia, ib) and moved > 1e-3
diffs = {f: float(np.abs(fa[f] - fb[f]).max()) if ok else float("nan") for f in fields}
print(f"{label}: " + ", ".join(f"max |d{f}| {d:.3e}" for f, d in diffs.items())
      + f" (particles moved up to {moved*1e3:.1f} mm)")
ok = ok and all(d == 0.0 for d in diffs.values())
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
}
prepare()   # case
{
    runIn "$1" blockMesh
    runIn "$1" demInsertParticles
}

demBoxCase "$work/plain" $end $end
prepare "$work/plain"
runIn "$work/plain" demParticleFoam

demBoxCase "$work/unused" $end $end
addN9 "$work/unused"
prepare "$work/unused"
runIn "$work/unused" demParticleFoam
log="$work/unused/log.demParticleFoam"
grep -q "3 species" "$log" || { echo "FAIL: N9 not read as a third species:"; grep 'species' "$log" | head; exit 1; }
grep -q "species 1(N9) without particles or injection: .* largest diameter in use, 0.0033" "$log" \
    || { echo "FAIL: no log line naming N9 as left out"; grep -i 'species' "$log" | head; exit 1; }
skinIs "$log" 0.00033
nPlain=$(subSteps "$work/plain/log.demParticleFoam"); nUnused=$(subSteps "$log")
[ -n "$nPlain" ] && [ "$nUnused" = "$nPlain" ] \
    || { echo "FAIL: ${nUnused:-no} sub-steps with the unused N9, ${nPlain:-none} without"; exit 1; }
n9Pairs='(N9-|-N9:).*dashpot limit'   # the report's lines of N9's pairs (checked below to match)
! grep -E "$n9Pairs" "$log" \
    || { echo "FAIL: a pair of the unused N9 in the time-step check (above)"; exit 1; }
echo "unused N9 left out: skin 0.00033 m, $nUnused sub-steps as without it"

sameClouds "$work/plain" "$work/unused" "with and without the unused N9" x U

# an injected species is in use from the start, before any of its particles arrives
demBoxCase "$work/injected" 0.002 0.002
addN9 "$work/injected"
printf '%s\n' 'injection
{
    region { type box; min (0.01 0.01 0.05); max (0.04 0.04 0.08); }
    species { N9 1; }
    rate 1000; start 0.001; end 0.002; velocity (0 0 0); seed 7; maxAttempts 20;
}' >> "$work/injected/constant/demCloudProperties"
runIn "$work/injected" blockMesh
runIn "$work/injected" demParticleFoam
skinIs "$work/injected/log.demParticleFoam" 0.0009
nInjected=$(subSteps "$work/injected/log.demParticleFoam")
grep -qE "$n9Pairs" "$work/injected/log.demParticleFoam" \
    || { echo "FAIL: the injected N9's pairs not in the time-step check (or the report's format changed)"; exit 1; }
[ "${nInjected:-0}" -ge $((3*nPlain)) ] \
    || { echo "FAIL: ${nInjected:-no} sub-steps with N9 injected, not N9's (>= 3 x $nPlain)"; exit 1; }
grep -q "species 2(N3 A3) without particles or injection" "$work/injected/log.demParticleFoam" \
    || { echo "FAIL: N3 and A3 (no particles, not injected) not reported as left out"; exit 1; }
echo "injected N9 in use: skin 0.0009 m, $nInjected sub-steps"

[ "$np" -gt 1 ] || exit 0

# decomposed, the spatial sum order (cells of the diameter in use) with new keys every 7 steps
for c in unusedSpatial parallel; do
    demBoxCase "$work/$c" $end $end
    addN9 "$work/$c"
    sed -i 's/^timeStep /spatialSumOrder yes;\norderKeyInterval 7;\ntimeStep /' "$work/$c/constant/demCloudProperties"
    prepare "$work/$c"
done
runIn "$work/unusedSpatial" demParticleFoam
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/" "$work/parallel/system/decomposeParDict"
[ "$np" = 2 ] && sed -i "s/n           (2 2 1);/n           (2 1 1);/" "$work/parallel/system/decomposeParDict"
runIn "$work/parallel" decomposePar
runParallel "$work/parallel" "$np" demParticleFoam
runIn "$work/parallel" reconstructPar -latestTime
grep -q "halo width 0.00363" "$work/parallel/log.demParticleFoam" \
    || { echo "FAIL: halo not 3.3 mm + skin:"; grep 'halo' "$work/parallel/log.demParticleFoam"; exit 1; }
echo "halo width 0.00363 m on $np processors"
sameClouds "$work/unusedSpatial" "$work/parallel" "spatial order, serial against decomposed" x U orderKey
