#!/usr/bin/env bash
# Soak (issue 15): 1e7 DEM steps on 2 processors of an elastic gas (e = 1, mu = 0, no
# gravity: it never settles) in the closed demBox, cut once at mid-width, so that particles
# cross the processor patch all the run long. The solver checks its inventory (count, mass,
# id set) at every DEM step (checkParticlesEveryStep: a change stops it with a FatalError).
# This script samples the resident memory (VmRSS in /proc/<pid>/status) of both ranks every
# few seconds while it runs, prints the samples, and asserts
#   - flat memory: for each rank, the largest RSS after the warm-up minus the RSS at its end
#     is below SOAK_RSS_KB (a leak of a few bytes per step or per migration grows by MB);
#   - the DEM steps done (the log's steps) >= the steps asked for;
#   - as many particles at the end as were inserted (the log's first and last rows);
#   - at least SOAK_MIN_MIGRATIONS migrations in the log, and the gas still moving (its
#     kinetic energy at the end at least half of that at the start: e = 1, mu = 0).
#   soak.sh [DEM steps]       (default SOAK_STEPS or 1e7)
#   SOAK_PARTICLES      particles per species (default 150: 300 in all)
#   SOAK_SAMPLE         seconds between memory samples (default 5)
#   SOAK_WARMUP         seconds of warm-up before the reference sample (default 60)
#   SOAK_RSS_KB         allowed growth after the warm-up [kB] (default 2048)
#   SOAK_MIN_MIGRATIONS (default one per 100 DEM steps)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
steps=${1:-${SOAK_STEPS:-10000000}}
steps=$("$DEM_PYTHON" -c "print(int(float('$steps')))")
nEach=${SOAK_PARTICLES:-150}
sample=${SOAK_SAMPLE:-5}
warmup=${SOAK_WARMUP:-60}
maxGrowth=${SOAK_RSS_KB:-2048}
minMigrations=${SOAK_MIN_MIGRATIONS:-$((steps / 100))}
# the DEM step, fixed (no sub-stepping: the step count is endTime/dt), t_c/11.5 of the N3 pair
dt=4e-6
end=$("$DEM_PYTHON" -c "print('%.12g' % ($steps*$dt))")
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-soak-XXXXXX")
mpiPid=
trap '[ -z "$mpiPid" ] || kill "$mpiPid" 2>/dev/null || true
      [ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

# the shaken demBox of the case tests, turned into an elastic frictionless gas at up to
# 3 m/s per component over the whole box; ten writes
case=$work/soak
demBoxCase "$case" "$end" "$("$DEM_PYTHON" -c "print('%.12g' % ($end/10))")"
cp=$case/constant/demCloudProperties
sed -i "s/UFluctuation 1.0;/UFluctuation 3;/;
        s/max     (0.048 0.030 0.088);/max     (0.048 0.048 0.088);/;
        s/^\( *\)e   *0\.[0-9]*;/\1e           1;/; s/^\( *\)mu  *0\.4;/\1mu          0;/;
        s/^\( *\)N3 *150;/\1N3      $nEach;/; s/^\( *\)A3 *150;/\1A3      $nEach;/;
        s/^timeStep .*/timeStep        $dt;/; s/^autoSubStep .*/autoSubStep     no;/;
        s/^timeStep /checkParticlesEveryStep yes;\ntimeStep /" "$cp"
grep -q "UFluctuation 3;" "$cp" && grep -q "N3      $nEach;" "$cp" && grep -q "autoSubStep     no;" "$cp" \
    && grep -q "checkParticlesEveryStep yes;" "$cp" && ! grep -q "e  *0\.\|mu  *0\.4" "$cp" \
    || { echo "FAIL: case set-up of $case"; exit 1; }
sed -i 's/^value .*/value           (0 0 0);/' "$case/constant/g"
# one cut at mid-width: a plane (6 cells across)
sed -i 's/^\( *hex (0 1 2 3 4 5 6 7)\) ([0-9]* [0-9]* \([0-9]*\))/\1 (6 6 \2)/' "$case/system/blockMeshDict"
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains 2;/; s/n           (2 2 1);/n           (2 1 1);/" \
    "$case/system/decomposeParDict"
grep -q "(6 6 [0-9]*)" "$case/system/blockMeshDict" && grep -q "(2 1 1)" "$case/system/decomposeParDict" \
    || { echo "FAIL: mesh set-up of $case"; exit 1; }
runIn "$case" blockMesh
runIn "$case" demInsertParticles
runIn "$case" decomposePar

# the run in the background; its two ranks are mpirun's demParticleFoam children
( cd "$case" && exec mpirun -np 2 --oversubscribe demParticleFoam -parallel > log.demParticleFoam 2>&1 ) &
mpiPid=$!
start=$(date +%s)
ranks=
for _ in $(seq 100); do
    ranks=$(ps -o pid= -C demParticleFoam | tr -s ' \n' ' ' | sed 's/^ //; s/ $//') || true
    # only this run's ranks: their working folder is the case
    mine=
    for p in $ranks; do
        [ "$(readlink "/proc/$p/cwd" 2>/dev/null)" = "$case" ] && mine="$mine $p"
    done
    ranks=${mine# }
    [ "$(wc -w <<<"$ranks")" = 2 ] && break
    kill -0 "$mpiPid" 2>/dev/null || break
    sleep 0.2
done
[ "$(wc -w <<<"$ranks")" = 2 ] || { echo "FAIL: the two ranks of $case not found"; tail -25 "$case/log.demParticleFoam"; exit 1; }
echo "ranks $ranks; $steps DEM steps of dt = $dt s ($end s), $((2 * nEach)) particles"
samples=$work/rss.dat
echo "# seconds VmRSS [kB] of each rank ($ranks)" > "$samples"
while kill -0 "$mpiPid" 2>/dev/null; do
    row="$(( $(date +%s) - start ))"
    for p in $ranks; do
        row="$row $(awk '/^VmRSS:/ {print $2}' "/proc/$p/status" 2>/dev/null || true)"
    done
    # a rank that has exited leaves its column empty: the sample is not kept
    [ "$(wc -w <<<"$row")" = 3 ] && echo "$row" >> "$samples"
    sleep "$sample"
done
rc=0; wait "$mpiPid" || rc=$?
mpiPid=
wall=$(( $(date +%s) - start ))
if [ "$rc" != 0 ]; then
    echo "FAIL: mpirun -np 2 demParticleFoam exited with $rc after $wall s"
    tail -25 "$case/log.demParticleFoam"
    exit 1
fi

"$DEM_PYTHON" - "$case/log.demParticleFoam" "$samples" "$steps" "$((2 * nEach))" "$minMigrations" \
    "$warmup" "$maxGrowth" "$wall" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
from demLogTable import read_progress
log, samples, steps, n, need, warmup, maxGrowth, wall = sys.argv[1:]
steps, n, need, warmup, maxGrowth, wall = int(steps), int(n), int(need), float(warmup), float(maxGrowth), float(wall)
ok = True
def fail(msg):
    global ok
    ok = False
    print("FAIL:", msg)
rows = read_progress(open(log).read())[0]
first, last = rows[0], rows[-1]
done, migrated = int(last["steps"]), int(last["migrations"])
print(f"{done} DEM steps in {wall:.0f} s ({done / max(wall, 1):.0f} steps/s), {migrated} migrations, "
      f"particles {first['particles']} -> {last['particles']}, kinetic energy "
      f"{first['kinetic [J]']} -> {last['kinetic [J]']} J")
if done < steps:
    fail(f"{done} DEM steps done, {steps} asked for")
if int(first["particles"]) != n or int(last["particles"]) != n:
    fail(f"particles {first['particles']} at the start, {last['particles']} at the end, {n} inserted")
if migrated < need:
    fail(f"only {migrated} migrations (need {need}): the particles do not cross")
if float(last["kinetic [J]"]) < 0.5 * float(first["kinetic [J]"]):
    fail("the gas has lost half its kinetic energy: it settles, the crossings stop")
# the memory samples: seconds, then one column per rank
S = [list(map(float, l.split())) for l in open(samples) if not l.startswith("#")]
# every sample whose RSS differs from the one before it, and the last
shown = [s for i, s in enumerate(S) if i == 0 or i == len(S) - 1 or s[1:] != S[i - 1][1:]]
print(f"memory samples [s: VmRSS kB of rank 0, rank 1], {len(S)} taken, those that changed:")
print("  " + "; ".join(f"{int(s[0])}: {int(s[1])} {int(s[2])}" for s in shown))
after = [s for s in S if s[0] >= warmup]
if len(after) < 3:
    fail(f"{len(after)} samples after the warm-up of {warmup:g} s: the run is too short to judge")
else:
    for r in (1, 2):
        ref, peak = after[0][r], max(s[r] for s in after)
        print(f"rank {r - 1}: RSS {int(ref)} kB at {after[0][0]:.0f} s (end of warm-up), "
              f"max {int(peak)} kB after it, growth {int(peak - ref)} kB (allowed {maxGrowth:g} kB)")
        if peak - ref > maxGrowth:
            fail(f"rank {r - 1}: the memory grows by {peak - ref:g} kB after the warm-up")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
