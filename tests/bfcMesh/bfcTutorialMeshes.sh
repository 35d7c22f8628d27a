#!/bin/bash
# Every tutorial mesh under tutorials/meshes: bfcMesh converges, checkMesh
# reports "Mesh OK.", the quality report is written, decomposePar gives 4
# processors (the O-grids with equal cell counts).
set -eu
: "${DEM_PROJECT_DIR:?source etc/bashrc first}"
command -v bfcMesh > /dev/null || . "$DEM_PROJECT_DIR/etc/bashrc"

work=$(mktemp -d "${TMPDIR:-/tmp}/bfcTutorials.XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for src in "$DEM_PROJECT_DIR"/tutorials/meshes/*/; do
    name=$(basename "$src")
    [ -f "$src/system/bfcMeshDict" ] || continue
    mkdir -p "$work/$name"
    cp -r "$src/system" "$work/$name/"
    cd "$work/$name"
    bfcMesh > log.bfcMesh 2>&1 || fail "$name: bfcMesh"
    grep -q "elliptic: converged" log.bfcMesh || fail "$name: elliptic iteration did not converge"
    [ -s postProcessing/bfcMesh/quality.dat ] || fail "$name: no quality report"
    checkMesh > log.checkMesh 2>&1 || fail "$name: checkMesh"
    grep -q "^Mesh OK." log.checkMesh || fail "$name: checkMesh reports errors"
    decomposePar > log.decomposePar 2>&1 || fail "$name: decomposePar"
    [ -d processor3 ] && [ ! -d processor4 ] || fail "$name: expected 4 processors"
    case $name in *OGrid*|*4Blocks*)
        n=$(grep "Number of cells =" log.decomposePar | awk '{print $NF}' | sort -u | wc -l)
        [ "$n" -eq 1 ] || fail "$name: unequal sub-domains";;
    esac
    echo "$name: OK ($(grep -m1 'elliptic: converged' log.bfcMesh))"
done
echo "PASS"
