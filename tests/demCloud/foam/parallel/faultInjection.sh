#!/usr/bin/env bash
# Parallel case test: every detector of the processor exchange fires, with its message,
# when its fault is injected into the shaken box on 2 processors (test-only switch
# DEM_TEST_FAULT of demProcessorExchange), and the run stops with a non-zero exit instead
# of going on with a lost, duplicated or escaped particle:
#   dropEmigrant        an emigrant is removed but never sent  -> "left ... were adopted"
#   duplicateImmigrant  an immigrant is adopted twice          -> "lost or duplicated"
#   leaveMesh           a particle is moved out of every processor's cells
#                                                              -> "away from any processor patch"
#   (no fault)          decomposePar's addressing file removed -> "faceProcAddressing"
#   (no fault)          the start time without the cloud       -> "No particles of cloud"
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-faults-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

demBoxCase "$work/base" 0.02 0.02
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains 2;/; s/n           (2 2 1);/n           (2 1 1);/" \
    "$work/base/system/decomposeParDict"
runIn "$work/base" blockMesh
runIn "$work/base" demInsertParticles
runIn "$work/base" decomposePar

fail=0
expectFatal()   # <name> <message regex> [env assignment]
{
    local name=$1 pattern=$2 c="$work/$1"
    cp -r "$work/base" "$c"
    shift 2
    [ "$name" = missingAddressing ] && rm -f "$c"/processor0/constant/polyMesh/faceProcAddressing*
    [ "$name" = missingCloud ] && rm -rf "$c"/processor*/0/lagrangian
    local rc=0
    ( cd "$c" && env "$@" mpirun -np 2 --oversubscribe demParticleFoam -parallel > log.run 2>&1 ) || rc=$?
    if [ "$rc" -eq 0 ]; then
        echo "FAIL: $name: the run ended normally"; fail=1
    elif grep -Eq "$pattern" "$c/log.run"; then
        echo "ok: $name stopped the run (exit $rc): $(grep -Eo "$pattern.{0,60}" "$c/log.run" | head -1)"
    else
        echo "FAIL: $name: exit $rc without the message /$pattern/"; tail -15 "$c/log.run"; fail=1
    fi
}
expectFatal dropEmigrant "DEM particles left their processors at step [0-9]+ but [0-9]+ were adopted" DEM_TEST_FAULT=dropEmigrant
expectFatal duplicateImmigrant "DEM particles lost or duplicated at step [0-9]+" DEM_TEST_FAULT=duplicateImmigrant
expectFatal leaveMesh "left the mesh of processor [0-9]+ away from any processor patch" DEM_TEST_FAULT=leaveMesh
expectFatal missingAddressing "faceProcAddressing" DEM_TEST_FAULT=
expectFatal missingCloud "No particles of cloud demCloud at the start time 0" DEM_TEST_FAULT=
expectFatal unknownFault "DEM_TEST_FAULT = nonsense" DEM_TEST_FAULT=nonsense
[ "$fail" = 0 ] && echo PASS || { echo FAIL; exit 1; }
