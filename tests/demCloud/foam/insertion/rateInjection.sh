#!/usr/bin/env bash
# Case test (issue 16): rate-based injection during a demParticleFoam run. The demBox
# fixture starts empty and gets 2000 particles/s over [0.01, 0.08] s into a box high
# up, with the initial velocity (0 0 -0.5); writes every 0.02 s to 0.1 s. Asserts:
#   - the count at each write is floor(2000 (min(t, 0.08) - 0.01)) (no failed
#     placements in this sparse box) and the log line reports it;
#   - no overlap between particles or with the walls (none at all while they fall
#     freely, < 5 % of the radius once they land);
#   - free fall: up to t = 0.06 every particle has U = U0 + g (t - t_k), t_k the end
#     of the time step in which particle k became due (to 1e-9 m/s);
#   - restart: 0 -> 0.1 equals 0 -> 0.04, 0.04 -> 0.1 bit for bit (all fields and the
#     injection state);
#   - with N > 1: the same on N processors (N = 4: split 2 x 2, the region over the
#     corner where the four meet), and equal to the serial run bit for bit;
#   - a region too small for the rate: failed placements counted and logged, the
#     written count is the inserted one (and serial = N processors bit for bit);
#   - demPimpleFoam (two-way coupled) injects with the same counts;
#   - bad input: a negative rate, end <= start, an unknown species, a region outside
#     the mesh and an unknown keyword are refused naming the file and the keyword.
#   rateInjection.sh [N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
np=${1:-1}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-rateInjection-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

injectionDict='injection
{
    region
    {
        type    box;
        min     (0.005 0.005 0.05);
        max     (0.045 0.045 0.085);
    }
    species     { N3 0.5; A3 0.5; }
    rate        2000;
    start       0.01;
    end         0.08;
    velocity    (0 0 -0.5);
    seed        7;
    maxAttempts 20;
}'

# prepare <dir> <endTime> <np>: the empty box with the injection
prepare() {
    local d=$1 endTime=$2 n=$3
    cp -r "$DEM_PROJECT_DIR/tests/cases/demBox" "$d"
    sed -i "s/^endTime .*/endTime         $endTime;/; s/^deltaT .*/deltaT          1e-3;/;
            s/^writeControl .*/writeControl    runTime;/; s/^writeInterval .*/writeInterval   0.02;/" \
        "$d/system/controlDict"
    printf '%s\n' "$injectionDict" >> "$d/constant/demCloudProperties"
    # gravity along the tall side of the box
    sed -i 's/^value .*/value           (0 0 -9.81);/' "$d/constant/g"
    # 2: slabs across x; 4: the fixture's (2 2 1), a corner where four processors meet
    local split="($n 1 1)"; [ "$n" = 4 ] && split="(2 2 1)"
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $n;/; s/n           (2 2 1);/n           $split;/" \
        "$d/system/decomposeParDict"
    runIn "$d" blockMesh
    [ "$n" -gt 1 ] && runIn "$d" decomposePar
    return 0
}

prepare "$work/serial" 0.1 1
runIn "$work/serial" demParticleFoam

# the restart (on np processors)
prepare "$work/restarted" 0.04 "$np"
runOn "$work/restarted" "$np" demParticleFoam
sed -i "s/^startFrom .*/startFrom       latestTime;/; s/^endTime .*/endTime         0.1;/" \
    "$work/restarted/system/controlDict"
runOn "$work/restarted" "$np" demParticleFoam
grep -q "state read: 60 handled, 60 inserted, 0 failed" "$work/restarted/log.demParticleFoam" \
    || { echo "FAIL: the restart did not read the injection state"; exit 1; }
cases=("$work/serial" "$work/restarted")
if [ "$np" -gt 1 ]; then
    prepare "$work/parallel" 0.1 "$np"
    runParallel "$work/parallel" "$np" demParticleFoam
    for d in "$work/parallel" "$work/restarted"; do runIn "$d" reconstructPar; done
    cases+=("$work/parallel")
fi

"$DEM_PYTHON" - "${cases[@]}" <<'PY'
import sys, os, math, re
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
fields = ("x", "U", "omega", "d", "speciesId", "f")
def cloud(case, t):
    d = f"{case}/{t}/lagrangian/demCloud"
    if not os.path.isfile(f"{d}/origId"):
        return None
    key = read_cloud_field(f"{d}/origProcId").astype(np.int64) * 2**32 + read_cloud_field(f"{d}/origId").astype(np.int64)
    o = np.argsort(key)
    return {"id": key[o], **{f: read_cloud_field(f"{d}/{f}")[o] for f in fields}}

rate, start, end, dt, g, U0 = 2000.0, 0.01, 0.08, 1e-3, -9.81, np.array([0, 0, -0.5])
due = lambda t: 0 if t < start else int(math.floor(rate * (min(t, end) - start) + 1e-6))
# t_k: the end of the first step after which request k is due
tk = {}
for n in range(1, 101):
    for k in range(len(tk), due(n * dt)):
        tk[k] = n * dt
ok = True
def fail(msg):
    global ok
    ok = False
    print("FAIL:", msg)

serial = sys.argv[1]
log = open(f"{serial}/log.demParticleFoam").read()
for t in ("0.02", "0.04", "0.06", "0.08", "0.1"):
    c = cloud(serial, t)
    n = 0 if c is None else len(c["id"])
    want = due(float(t))
    print(f"t = {t}: {n} particles, floor(rate (t - start)) = {want}")
    if n != want:
        fail(f"{n} particles at {t}, expected {want}")
        continue
    if f"demCloud demCloud: injection inserted {want} of {want} requested (0 failed) by t = {t}" not in log:
        fail(f"no log line with the counts at {t}")
    ids = c["id"] - c["id"][0]
    if not np.array_equal(ids, np.arange(n)):
        fail(f"ids at {t} are not consecutive")
    x, r = c["x"], 0.5 * c["d"]
    gap = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2) - (r[:, None] + r[None, :])
    np.fill_diagonal(gap, np.inf)
    rel = (gap / np.minimum(r[:, None], r[None, :])).min()
    free = float(t) <= 0.06
    print(f"   smallest gap / smaller radius {rel:.3e}")
    if rel < (-1e-9 if free else -0.05):
        fail(f"overlap {rel:.3e} of the radius at {t}")
    lo = (x - r[:, None]).min(axis=0); hi = (x + r[:, None]).max(axis=0)
    # contacts with the walls once they land: up to 5 % of the radius
    tol = (1e-9 if free else 0.05) * r.max()
    if lo.min() < -tol or np.any(hi > np.array([0.05, 0.05, 0.09]) + tol):
        fail(f"particles outside the box at {t}: {lo} {hi}")
    if free:
        # the particles that never touched anything (no spin, no sideways velocity; an
        # early particle can catch up with a later one below it)
        k = c["id"] - c["id"][0]
        alone = (np.abs(c["omega"]).max(axis=1) == 0) & (np.abs(c["U"][:, :2]).max(axis=1) == 0)
        want_U = np.array([U0 + np.array([0, 0, g]) * (float(t) - tk[int(i)]) for i in k])
        err = np.abs(c["U"] - want_U)[alone].max()
        print(f"   free fall ({alone.sum()} of {n} untouched): max |U - (U0 + g (t - t_k))| = {err:.3e} m/s")
        if err > 1e-9 or alone.sum() < 0.8 * n:
            fail(f"free fall velocity off by {err} at {t} ({alone.sum()} untouched)")
    elif float(t) == 0.1 and c["x"][:, 2].min() > 0.01:
        fail("no particle reached the floor by 0.1")

ref = cloud(serial, "0.1")
for other in sys.argv[2:]:
    c = cloud(other, "0.1")
    same = c is not None and np.array_equal(ref["id"], c["id"]) and all(np.array_equal(ref[f], c[f]) for f in fields)
    print(f"{other.rsplit('/', 1)[-1]} vs serial at 0.1: {'bitwise equal' if same else 'DIFFERENT'}")
    if not same:
        if c is not None and len(c["id"]) == len(ref["id"]):
            print("   max |dx|", np.abs(c["x"] - ref["x"]).max())
        fail(f"{other} differs from the serial run")
    s1 = open(f"{serial}/0.1/uniform/demInjection").read().split("\n", 8)[-1]
    s2 = open(f"{other}/0.1/uniform/demInjection").read().split("\n", 8)[-1]
    if re.sub(r"\s+", " ", s1) != re.sub(r"\s+", " ", s2):
        fail(f"injection state at 0.1 differs in {other}")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY

# A region too small for the rate: placements fail, are counted and reported, and the
# particles inserted are written (serial, and on N processors bit for bit the same)
dense() {
    local d=$1 n=$2
    prepare "$d" 0.02 "$n"
    sed -i 's/min     (0.005 0.005 0.05);/min     (0.015 0.015 0.055);/;
            s/max     (0.045 0.045 0.085);/max     (0.035 0.035 0.07);/;
            s/^    rate        2000;/    rate        20000;/' "$d/constant/demCloudProperties"
    runOn "$d" "$n" demParticleFoam
    [ "$n" -gt 1 ] && runIn "$d" reconstructPar
    return 0
}
dense "$work/dense" 1
[ "$np" -gt 1 ] && dense "$work/denseParallel" "$np"
"$DEM_PYTHON" - "$work/dense" $([ "$np" -gt 1 ] && echo "$work/denseParallel") <<'PY'
import sys, os, re
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
ok = True
def fields(case):
    d = f"{case}/0.02/lagrangian/demCloud"
    key = read_cloud_field(f"{d}/origProcId").astype(np.int64) * 2**32 + read_cloud_field(f"{d}/origId").astype(np.int64)
    o = np.argsort(key)
    return [key[o]] + [read_cloud_field(f"{d}/{f}")[o] for f in ("x", "U", "d")]
for case in sys.argv[1:]:
    log = open(f"{case}/log.demParticleFoam").read()
    m = re.findall(r"injection inserted (\d+) of (\d+) requested \((\d+) failed, (\d+) since the last write", log)
    if not m:
        print(f"FAIL: {case}: no log line with failed placements"); ok = False; continue
    ins, req, failed, since = map(int, m[-1])
    n = len(fields(case)[0])
    print(f"{case.rsplit('/', 1)[-1]}: inserted {ins} of {req}, {failed} failed; {n} particles written")
    if req != 200 or ins + failed != req or failed == 0 or n != ins:
        print("FAIL: counts"); ok = False
if len(sys.argv) > 2:
    a, b = fields(sys.argv[1]), fields(sys.argv[2])
    same = len(a[0]) == len(b[0]) and all(np.array_equal(x, y) for x, y in zip(a, b))
    print("dense: parallel vs serial", "bitwise equal" if same else "DIFFERENT")
    ok = ok and same
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY

[ "$np" -gt 1 ] && exit 0

# demPimpleFoam (two-way coupled, water): particles injected into the settling box from an
# empty start; the counts at the writes follow the rate
p="$work/pimple"
cp -r "$DEM_PROJECT_DIR/tests/cases/settlingBox" "$p"
sed -i 's/^    mode            oneWay;/    mode            twoWay;/' "$p/constant/demCloudProperties"
cat >> "$p/constant/demCloudProperties" <<'EOF'
injection
{
    region { type box; min (0.002 0.040 0.002); max (0.018 0.056 0.018); }
    species { S 1; }
    rate 20000; start 0.002; end 0.012;
    velocity (0 -0.05 0);
    seed 3;
}
EOF
sed -i 's/^endTime .*/endTime         0.02;/; s/^writeInterval .*/writeInterval   0.01;/' "$p/system/controlDict"
runIn "$p" blockMesh
runIn "$p" demPimpleFoam
for w in "160 of 160 requested (0 failed) by t = 0.01" "200 of 200 requested (0 failed) by t = 0.02"; do
    grep -q "injection inserted $w" "$p/log.demPimpleFoam" \
        || { echo "FAIL: demPimpleFoam: no 'inserted $w'"; exit 1; }
done
n=$("$DEM_PYTHON" -c "import sys; sys.path.insert(0, '$DEM_PROJECT_DIR/tests/tools'); from foamFieldIO import read_cloud_field; print(len(read_cloud_field('$p/0.02/lagrangian/demCloud/origId')))")
[ "$n" = 200 ] || { echo "FAIL: demPimpleFoam: $n particles at 0.02, expected 200"; exit 1; }
echo "demPimpleFoam: 160 particles at 0.01, 200 at 0.02"

# Bad input: FatalIOError naming constant/demCloudProperties and the keyword
refuse() {
    local what=$1 pattern=$2 edit=$3
    local d="$work/bad-$what"
    rm -rf "$d"
    prepare "$d" 0.02 1
    sed -i "$edit" "$d/constant/demCloudProperties"
    if (cd "$d" && demParticleFoam > log.demParticleFoam 2>&1); then
        echo "FAIL: $what was accepted"; exit 1
    fi
    grep -q "constant/demCloudProperties" "$d/log.demParticleFoam" \
        || { echo "FAIL: $what: the error does not name the file"; tail -20 "$d/log.demParticleFoam"; exit 1; }
    grep -q -- "$pattern" "$d/log.demParticleFoam" \
        || { echo "FAIL: $what: no '$pattern' in the error"; tail -20 "$d/log.demParticleFoam"; exit 1; }
    echo "refused $what: $(grep -m1 -- "$pattern" "$d/log.demParticleFoam")"
}
refuse negativeRate "Keyword 'rate' = -5 is out of range: allowed range (0, inf)" \
    's/^    rate        2000;/    rate        -5;/'
refuse endBeforeStart "Keyword 'end' = 0.005.* is out of range: allowed range (0.01, inf)" \
    's/^    end         0.08;/    end         0.005;/'
refuse unknownSpecies "Unknown species 'B7' in the injection 'species'; allowed (defined in 'species'): N3 A3" \
    's/{ N3 0.5; A3 0.5; }/{ N3 0.5; B7 0.5; }/'
refuse regionOutsideMesh "The injection 'region' is not inside the mesh" \
    's/max     (0.045 0.045 0.085);/max     (0.045 0.045 0.12);/'
refuse unknownKeyword "unknown keyword 'rat' (did you mean 'rate'?)" \
    's/^    rate        2000;/    rate        2000;\n    rat         3;/'
refuse missingRate "Entry 'rate' not found" \
    's/^    rate        2000;//'
echo PASS
