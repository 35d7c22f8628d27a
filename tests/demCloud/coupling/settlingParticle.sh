#!/usr/bin/env bash
# Case test (demPimpleFoam, one-way): a 0.5 mm particle of specific gravity 2 settles from
# rest in still water. Its velocity at every written time must follow the solution of
#     m dv/dt = (m - rho_f V) g - beta(v) v,   beta = 3 pi rho_f nu d (1 + 0.15 Re^0.687)
# (Schiller-Naumann, Re = d v / nu), and reach the terminal velocity of that law. The drag
# coefficient is taken at the start of each 1 ms fluid step (the particle relaxes with it
# over the DEM steps): a first-order lag of about 0.4 % of v_t while the particle
# accelerates (response time ~ 10 ms); the terminal velocity itself agrees to 1e-6.
#   settlingParticle.sh [drag model]    (SchillerNaumann, or DiFelice: alpha = 1)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
model=${1:-SchillerNaumann}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-settling-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
c="$work/case"
cp -r "$DEM_PROJECT_DIR/tests/cases/settlingBox" "$c"
sed -i "s/    drag            SchillerNaumann;/    drag            $model;/" "$c/constant/demCloudProperties"
for app in blockMesh demInsertParticles demPimpleFoam; do
    ( cd "$c" && $app > log.$app 2>&1 ) || { echo "FAIL: $app"; tail -20 "$c/log.$app"; exit 1; }
done
# the exact solution and the comparison: shared with docs/verification/settlingParticle.py
"$DEM_PYTHON" "$DEM_PROJECT_DIR/tests/tools/settlingParticle.py" "$c" "$model"
