#!/usr/bin/env bash
# Case test: the demOscillatingPressureGradient drive on the laminar plane channel.
# The flow is linear in the drive, so the centre velocity under a piecewise-constant
# gradient is a superposition of start-up (Stokes first problem in a channel) solutions;
# the reversal times logged by the source must match those of the exact series.
#   oscillatingChannel.sh [N]    N > 1: on N processors
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
np=${1:-1}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-oscChannel-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
c="$work/case"
cp -r "$DEM_PROJECT_DIR/tests/cases/planeChannel" "$c"
sed -i 's/^endTime .*/endTime         6;/; s/^deltaT .*/deltaT          0.0025;/; s/^writeInterval .*/writeInterval   3;/' "$c/system/controlDict"
echo 'libs ("libdemFluid.so");' >> "$c/system/controlDict"
sed -i 's/internalField   uniform (1 0 0);/internalField   uniform (0 0 0);/' "$c/0/U"
cat > "$c/system/fvOptions" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }
drive
{
    type            demOscillatingPressureGradient;
    selectionMode   all;
    fields          (U);
    direction       (1 0 0);
    gradient        1;
    probeLocation   (0.5 0.525 0.05);
    switchVelocity  0.8;
}
DICT
( cd "$c" && blockMesh > log.blockMesh 2>&1 )
if [ "$np" -gt 1 ]; then
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/; s/n           (1 2 1);/n           (1 $np 1);/" "$c/system/decomposeParDict"
    ( cd "$c" && decomposePar > log.decomposePar 2>&1 && mpirun -np "$np" --oversubscribe demPimpleFoam -parallel > log.demPimpleFoam 2>&1 ) \
        || { echo "FAIL: parallel run"; tail -20 "$c/log.demPimpleFoam"; exit 1; }
else
    ( cd "$c" && demPimpleFoam > log.demPimpleFoam 2>&1 ) || { echo "FAIL: demPimpleFoam"; tail -20 "$c/log.demPimpleFoam"; exit 1; }
fi
"$DEM_PYTHON" "$here/checkOscillatingChannel.py" "$c"

# Bad input: each refused with the keyword (and range) named
if [ "$np" = 1 ]; then
    cp "$c/system/fvOptions" "$work/fvOptions.good"
    while IFS='|' read -r key value expect; do
        cp "$work/fvOptions.good" "$c/system/fvOptions"
        sed -i "s|^    $key .*|    $key $value;|" "$c/system/fvOptions"
        if ( cd "$c" && demPimpleFoam > log.bad 2>&1 ); then
            echo "FAIL: $key $value was accepted"; exit 1
        fi
        grep -q "$expect" "$c/log.bad" || { echo "FAIL: no '$expect' in the error:"; tail -15 "$c/log.bad"; exit 1; }
        echo "refused as expected: $key $value"
    done <<'BAD'
gradient|-1|Keyword 'gradient' of drive = -1 is out of range: allowed range (0, inf)
switchVelocity|0|Keyword 'switchVelocity' of drive = 0 is out of range
probeLocation|(5 0.525 0.05)|is outside the mesh
direction|(0 0 0)|Keyword 'direction' of drive is a zero vector
BAD
    # a misspelt keyword is refused with the closest valid one (not left at its default)
    cp "$work/fvOptions.good" "$c/system/fvOptions"
    sed -i "s|^    switchVelocity |    switchVelocty |" "$c/system/fvOptions"
    if ( cd "$c" && demPimpleFoam > log.bad 2>&1 ); then
        echo "FAIL: switchVelocty was accepted"; exit 1
    fi
    grep -q "unknown keyword 'switchVelocty' (did you mean 'switchVelocity'?)" "$c/log.bad" \
        || { echo "FAIL: no clear error for switchVelocty:"; tail -15 "$c/log.bad"; exit 1; }
    echo "refused as expected: switchVelocty"
    # the option's own level too: with the coefficients in <type>Coeffs, a misspelt 'active'
    sed -n '1,2p' "$work/fvOptions.good" > "$c/system/fvOptions"
    cat >> "$c/system/fvOptions" <<'DICT'
{
    type            demOscillatingPressureGradient;
    activ           yes;
    demOscillatingPressureGradientCoeffs
    {
        selectionMode all; fields (U); direction (1 0 0); gradient 1;
        probeLocation (0.5 0.525 0.05); switchVelocity 0.8;
    }
}
DICT
    if ( cd "$c" && demPimpleFoam > log.bad 2>&1 ); then
        echo "FAIL: activ was accepted"; exit 1
    fi
    grep -q "fvOption drive: unknown keyword 'activ' (did you mean 'active'?)" "$c/log.bad" \
        && grep -q "system/fvOptions" "$c/log.bad" \
        || { echo "FAIL: no clear error for activ:"; tail -15 "$c/log.bad"; exit 1; }
    echo "refused as expected: activ"
fi
