#!/usr/bin/env bash
# Case test: demPimpleFoam on the laminar plane channel, serial and (with an argument N)
# on N processors; asserts on the Poiseuille profile and, in parallel, that the
# reconstructed field equals the serial one.
#   planeChannel.sh        serial
#   planeChannel.sh N      serial + parallel on N ranks, compared
#   planeChannel.sh 1 0.5  serial with a uniform liquid fraction alphac = 0.5 (0/alphac)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
np=${1:-1}
alphac=${2:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-planeChannel-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

run() { local d=$1; shift; ( cd "$d" && "$@" > "log.$1" 2>&1 ) || { echo "FAIL: $* in $d"; tail -20 "$d/log.$1"; exit 1; }; }

cp -r "$DEM_PROJECT_DIR/tests/cases/planeChannel" "$work/serial"
if [ -n "$alphac" ]; then
    sed -e 's/class       volScalarField;/class       volScalarField;/' \
        -e 's/object      p;/object      alphac;/' -e 's/\[0 2 -2 0 0 0 0\]/[0 0 0 0 0 0 0]/' \
        -e "s/internalField   uniform 0;/internalField   uniform $alphac;/" \
        "$work/serial/0/p" > "$work/serial/0/alphac"
fi
run "$work/serial" blockMesh
run "$work/serial" demPimpleFoam
run "$work/serial" postProcess -func writeCellCentres -latestTime

if [ "$np" -gt 1 ]; then
    cp -r "$DEM_PROJECT_DIR/tests/cases/planeChannel" "$work/parallel"
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/; s/n           (1 2 1);/n           (1 $np 1);/" \
        "$work/parallel/system/decomposeParDict"
    run "$work/parallel" blockMesh
    run "$work/parallel" decomposePar
    ( cd "$work/parallel" && mpirun -np "$np" --oversubscribe demPimpleFoam -parallel > log.demPimpleFoam 2>&1 ) \
        || { echo "FAIL: mpirun -np $np demPimpleFoam"; tail -20 "$work/parallel/log.demPimpleFoam"; exit 1; }
    [ -d "$work/parallel/processor$((np - 1))/8" ] || { echo "FAIL: processor$((np - 1))/8 not written"; exit 1; }
    run "$work/parallel" reconstructPar -latestTime
    run "$work/parallel" postProcess -func writeCellCentres -latestTime
    "$DEM_PYTHON" "$here/checkPlaneChannel.py" "$work/parallel" 8 --compare "$work/serial"
else
    grep -q "Liquid fraction alphac: ${alphac:+read}" "$work/serial/log.demPimpleFoam" \
        || { echo "FAIL: demPimpleFoam did not report the liquid fraction source"; exit 1; }
    "$DEM_PYTHON" "$here/checkPlaneChannel.py" "$work/serial" 8 --alphac "${alphac:-1}"
fi
