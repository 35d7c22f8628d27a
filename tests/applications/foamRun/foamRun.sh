#!/usr/bin/env bash
# Case test of bin/foamRun (issue 16): the shaken demBox (300 particles) with
# 'application demParticleFoam;' run for 0.01 s
#   - serially with foamRun from inside the case and with foamRun -case from outside:
#     the solver's log (its progress table, particles 300), the cloud written at 0.01
#     with 300 particles, positions bitwise equal to demParticleFoam run directly;
#   - decomposed, with mpirun -np 2 foamRun -parallel: processor0/1 hold 0.01 and,
#     reconstructed, the same 300 particles;
#   - 'solver' wins over 'application'; the plain parser (no foamDictionary) reads a
#     controlDict with comments, an #include and a sub-dictionary with its own 'solver';
#   - refusals, with exit status 1 and OpenFOAM's FATAL IO ERROR naming the file: no
#     keyword, an unknown solver, a controlDict that is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../.." && pwd)
. "$DEM_TEST_TOP/tests/demCloud/foam/demCaseSetup.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-foamRun-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
[ "$(command -v foamRun)" = "$DEM_PROJECT_DIR/bin/foamRun" ] || fail "foamRun is not on PATH from etc/bashrc"

prepare() {
    demBoxCase "$1" 0.01 0.01
    sed -i 's/^application .*/application     demParticleFoam;/' "$1/system/controlDict"
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains 2;/; s/n           (2 2 1);/n           (2 1 1);/" \
        "$1/system/decomposeParDict"
    runIn "$1" blockMesh
    runIn "$1" demInsertParticles
}
count() {   # particles in a cloud's positions file
    "$DEM_PYTHON" -c "import sys; sys.path.insert(0, '$DEM_PROJECT_DIR/tests/tools')
from foamFieldIO import read_cloud_field; print(len(read_cloud_field('$1/lagrangian/demCloud/origId')))"
}
same() {    # same particles (by origId), x bitwise equal
    "$DEM_PYTHON" - "$1" "$2" <<'PY'
import sys, os
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
def c(d):
    ids = read_cloud_field(d + "/lagrangian/demCloud/origId").astype(int)
    o = np.argsort(ids)
    return ids[o], read_cloud_field(d + "/lagrangian/demCloud/x")[o]
a, b = c(sys.argv[1]), c(sys.argv[2])
sys.exit(0 if np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]) else 1)
PY
}

# direct run (the reference)
prepare "$work/direct"
runIn "$work/direct" demParticleFoam

# serial, inside the case
prepare "$work/serial"
runIn "$work/serial" foamRun
grep -q "^Exec   : .*/demParticleFoam$" "$work/serial/log.foamRun" || fail "foamRun did not run demParticleFoam"
grep -q "^demCloud |  *0.01 .* 300 " "$work/serial/log.foamRun" || fail "no progress row with 300 particles"
[ "$(count "$work/serial/0.01")" = 300 ] || fail "serial: not 300 particles at 0.01"
same "$work/direct/0.01" "$work/serial/0.01" || fail "foamRun and demParticleFoam differ"

# serial, -case from outside
prepare "$work/outside"
( cd "$work" && foamRun -case outside > log.outside 2>&1 ) || { tail "$work/log.outside"; fail "foamRun -case"; }
same "$work/direct/0.01" "$work/outside/0.01" || fail "foamRun -case differs"

# parallel: mpirun -np 2 foamRun -parallel
prepare "$work/parallel"
runIn "$work/parallel" decomposePar
( cd "$work/parallel" && mpirun -np 2 --oversubscribe foamRun -parallel > log.foamRun 2>&1 ) \
    || { tail -20 "$work/parallel/log.foamRun"; fail "mpirun -np 2 foamRun -parallel"; }
grep -q "^nProcs : 2" "$work/parallel/log.foamRun" || fail "the solver did not run on 2 processors"
[ -d "$work/parallel/processor0/0.01" ] && [ -d "$work/parallel/processor1/0.01" ] \
    || fail "no 0.01 in processor0 and processor1"
runIn "$work/parallel" reconstructPar -latestTime
[ "$(count "$work/parallel/0.01")" = 300 ] || fail "parallel: not 300 particles at 0.01"

# 'solver' wins over 'application'; the plain parser
c="$work/serial"
sed -i 's/^application .*/application     noSuchFoam;/' "$c/system/controlDict"
cat >> "$c/system/controlDict" <<'DICT'
functions { dummy { solver notThisOne; } }   // a sub-dictionary's 'solver' is not the solver
/* solver alsoNotThisOne; */
#include "solverEntry"
DICT
echo 'solver          demParticleFoam;   // the solver' > "$c/system/solverEntry"
sed -i 's/^endTime .*/endTime         0.02;/' "$c/system/controlDict"
for mode in foamDictionary plain; do
    rm -rf "$c/0.02"
    ( cd "$c" && FOAMRUN_NO_FOAMDICTIONARY=$([ $mode = plain ] && echo 1) foamRun -noFunctionObjects \
        > log.$mode 2>&1 ) || { tail "$c/log.$mode"; fail "foamRun with 'solver' ($mode)"; }
    grep -q "^Exec   : .*/demParticleFoam -noFunctionObjects$" "$c/log.$mode" || fail "$mode: not demParticleFoam with the option"
    [ "$(count "$c/0.02")" = 300 ] || fail "$mode: not 300 particles at 0.02"
done

# refusals
refused() {   # refused <case> <message>
    local rc=0
    ( cd "$1" && foamRun > log.refused 2>&1 ) || rc=$?
    [ "$rc" = 1 ] || fail "foamRun in $1: exit status $rc, expected 1"
    grep -q "FOAM FATAL IO ERROR" "$1/log.refused" || fail "no FATAL IO ERROR: $(cat "$1/log.refused")"
    grep -qF "$2" "$1/log.refused" || fail "message '$2' missing: $(cat "$1/log.refused")"
    grep -q "^file: ./system/controlDict" "$1/log.refused" || fail "the file is not named"
    [ ! -d "$1/0.01" ] || fail "something ran in $1"
}
mkdir -p "$work/bad/system"
cp "$work/direct/system/controlDict" "$work/bad/system/"
sed -i '/^application /d' "$work/bad/system/controlDict"
refused "$work/bad" "Neither keyword 'solver' nor keyword 'application'"
FOAMRUN_NO_FOAMDICTIONARY=1 refused "$work/bad" "Neither keyword 'solver' nor keyword 'application'"
echo 'application     noSuchFoam;' >> "$work/bad/system/controlDict"
refused "$work/bad" "Unknown solver 'noSuchFoam' (keyword 'application')"
rm "$work/bad/system/controlDict"
refused "$work/bad" "No system/controlDict"
echo PASS
