#!/usr/bin/env bash
# Case test of the run-time demMixingAnalysis functionObject (issue 16): the shaken demBox
# (300 particles) run to 0.03 s, written every 0.01 s, with the functionObject 'mixing'
# (libdemAnalysis.so, writeControl writeTime, the keys of demAnalysisBox's
# demMixingAnalysisDict #included), serially or on N processors. The utility demMixingAnalysis
# run afterwards on the same times (0.01 to 0.03) must write byte-identical tables; each
# table has its 3 times.
#   mixingFunctionObject.sh [N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../.." && pwd)
. "$DEM_TEST_TOP/tests/demCloud/foam/demCaseSetup.sh"
np=${1:-1}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-mixingFO-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

c="$work/box"
demBoxCase "$c" 0.03 0.01
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/; s/n           (2 2 1);/n           ($np 1 1);/" \
    "$c/system/decomposeParDict"
cp "$DEM_PROJECT_DIR/tests/cases/demAnalysisBox/system/demMixingAnalysisDict" "$c/system/"
cat >> "$c/system/controlDict" <<'DICT'
functions
{
    mixing
    {
        type            demMixingAnalysis;
        libs            ("libdemAnalysis.so");
        writeControl    writeTime;
        #include        "demMixingAnalysisDict"
    }
}
DICT
runIn "$c" blockMesh
runIn "$c" demInsertParticles
[ "$np" -gt 1 ] && runIn "$c" decomposePar
runOn "$c" "$np" demParticleFoam
[ -d "$c/postProcessing/mixing" ] || { tail -30 "$c/log.demParticleFoam"; fail "the functionObject wrote nothing"; }
runOn "$c" "$np" demMixingAnalysis -time '0.01:'
for f in mixing.dat centreOfMass.dat axialDistribution.dat radialDistribution.dat bed.dat bedSurface.dat; do
    a="$c/postProcessing/mixing/$f" b="$c/postProcessing/demMixingAnalysis/$f"
    [ -s "$a" ] || fail "the functionObject wrote no $f"
    cmp -s "$a" "$b" || { diff "$a" "$b" | head -5; fail "$f of the functionObject differs from the utility's"; }
done
times=$(grep -v '^#' "$c/postProcessing/mixing/mixing.dat" | awk '{print $1}' | tr '\n' ' ')
[ "$times" = "0.01 0.02 0.03 " ] || fail "functionObject times: $times"
n=$(grep -v '^#' "$c/postProcessing/mixing/mixing.dat" | awk '{print $2}' | sort -u)
[ "$n" = 300 ] || fail "particles per row: $n"
echo "functionObject tables equal the utility's at $times(np $np)"
echo PASS
