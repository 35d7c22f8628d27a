#!/bin/bash
# Laminar pipe meshed by bfcMesh (O-grid, 5 blocks -> 4 sub-domains), run with
# pimpleFoam serially and on 4 processors (decomposePar with the generated
# decomposeParDict, method manual); asserts:
#   - checkMesh: "Mesh OK."
#   - decomposePar: 4 processors with the same number of cells
#   - the reconstructed parallel U and p equal the serial ones
#     (max |dU|/max|U| < 1e-8, max |dp|/max|p| < 1e-8)
set -eu
: "${DEM_PROJECT_DIR:?source etc/bashrc first}"
command -v bfcMesh > /dev/null || . "$DEM_PROJECT_DIR/etc/bashrc"

work=$(mktemp -d "${TMPDIR:-/tmp}/bfcPipe.XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cp -r "$DEM_PROJECT_DIR/tests/cases/bfcPipeLaminar" "$work/serial"
cd "$work/serial"
bfcMesh > log.bfcMesh 2>&1 || fail "bfcMesh (see $work/serial/log.bfcMesh)"
grep -q "elliptic: converged" log.bfcMesh || fail "elliptic iteration did not converge"
checkMesh > log.checkMesh 2>&1 || fail "checkMesh"
grep -q "^Mesh OK." log.checkMesh || fail "checkMesh reports errors"

cp -r "$work/serial" "$work/parallel"

pimpleFoam > log.pimpleFoam 2>&1 || fail "serial pimpleFoam"

cd "$work/parallel"
decomposePar > log.decomposePar 2>&1 || fail "decomposePar"
[ -d processor3 ] && [ ! -d processor4 ] || fail "expected 4 processors"
counts=$(grep "Number of cells =" log.decomposePar | awk '{print $NF}' | sort -u | wc -l)
[ "$counts" -eq 1 ] || fail "processors have different cell counts: $(grep 'Number of cells' log.decomposePar)"
mpirun -np 4 --oversubscribe pimpleFoam -parallel > log.pimpleFoam 2>&1 || fail "parallel pimpleFoam"
reconstructPar -latestTime > log.reconstructPar 2>&1 || fail "reconstructPar"

python3 - "$work/serial/0.5" "$work/parallel/0.5" <<'PY'
import re, sys
def field(path):
    txt = open(path).read()
    m = re.search(r'internalField\s+nonuniform\s+List<(\w+)>\s*\n?(\d+)\s*\n?\(', txt)
    n = int(m.group(2)); body = txt[m.end():]
    vals = re.findall(r'\(([^()]*)\)' if m.group(1) == 'vector' else r'([-+0-9.eE]+)', body)[:n]
    if m.group(1) == 'vector':
        return [tuple(map(float, v.split())) for v in vals]
    return [(float(v),) for v in vals]
for name in ('U', 'p'):
    s = field(f'{sys.argv[1]}/{name}'); p = field(f'{sys.argv[2]}/{name}')
    assert len(s) == len(p), f'{name}: {len(s)} vs {len(p)} cells'
    scale = max(max(abs(c) for c in v) for v in s)
    diff = max(max(abs(a - b) for a, b in zip(u, v)) for u, v in zip(s, p))
    print(f'{name}: {len(s)} cells, max |serial - parallel| = {diff:.3e}, max |{name}| = {scale:.3e}')
    assert scale > 0 and diff <= 1e-8*scale, f'{name}: serial and parallel differ'
PY
echo "PASS: serial and 4-processor pimpleFoam agree on the bfcMesh pipe"
