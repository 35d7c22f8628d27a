#!/usr/bin/env bash
# Long drum runs for docs/validation.md (issue 14): one scratch copy of a case per
# (case, seed, variant), run serially under nice, then demMixingAnalysis over the
# developed state.
#   runLong.sh <case> <seed> [variant] [revolutions]
#     case     H-N3A3 | H-N6A3 | I-N3A3 | I-N6A3 | H-N6A3-air (demPimpleFoam, one-way, in air)
#     seed     demInsertParticles' insertion/seed
#     variant  base (default) | wallMu0.1 | wallMu0.8 | wallE0.5 | rolling | hertz
#     revolutions after the 0.5 s settling (default 100); calling again with more
#     revolutions continues the run from its last written time
#   runLong.sh <case> <seed> [variant] [revolutions] pathlines
#     after the run: a copy of its last time turns 5 s more, written every 0.05 s,
#     for the pathlines of the developed bed (demPathlines, demGraphicProcess pathlines)
# Runs go to $DEM_RUNS (default <project>/runs, git-ignored): <case>-<variant>-s<seed>/.
# Particles are written every 0.25 s (the analysis of the developed state needs no more).
set -euo pipefail
caseName=$1; seed=$2; variant=${3:-base}; revs=${4:-100}; step=${5:-turn}
here=$(cd "$(dirname "$0")" && pwd)
tut=$(cd "$here/.." && pwd)
. "$tut/../../etc/bashrc"
runs=${DEM_RUNS:-$DEM_PROJECT_DIR/runs}
tag="$caseName-$variant-s$seed"
top="$runs/$tag"
dir="$top/$caseName"
mkdir -p "$top"
if [ ! -d "$dir" ]; then
    cp -r "$tut/common" "$top/common"
    cp -r "$tut/$caseName" "$dir"
    (cd "$dir" && ./Allclean)
    cp "$tut/../meshes/drumOGrid/system/bfcMeshDict" "$dir/system/"
fi
cd "$dir"
firstSetup=yes; [ -f .setupDone ] && firstSetup=no
runApp() { echo "Running $* (log.$1)"; nice -n 19 "$@" > "log.$1" 2>&1 || { tail -25 "log.$1"; exit 1; }; }

# End of the turning phase: settling 0.5 s + revs/0.93 s, on the 0.25 s grid
tEnd=$(python3 -c "import math; print(math.ceil((0.5 + $revs/0.93)/0.25)*0.25)")

cp=constant/demCloudProperties
if [ "$firstSetup" = yes ]; then
cpc=../common/demCloudProperties.common
sed -i "s/seed  *[0-9]*;/seed        $seed;/" $cp
# no graphic process in the long runs (frames every 0.02 s for 100 s would be 5000 PNGs)
python3 - "$cpc" <<'PY'
import re, sys
p = sys.argv[1]; s = open(p).read()
s = re.sub(r"\ngraphics\s*\{[^}]*\}\n", "\n", s)
open(p, "w").write(s)
PY
case $variant in
    base) ;;
    wallMu0.1|wallMu0.8|wallE0.5)
        # end plates of their own material (the cylinder wall keeps 'drum')
        key=${variant#wall}; par=$(echo "$key" | sed 's/[0-9.]*$//' | tr 'ME' 'me'); val=${key#Mu}; val=${val#E}
        [ "$par" = m ] && par=mu
        python3 - "$cpc" "$par" "$val" <<'PY'
import re, sys
p, par, val = sys.argv[1:]; s = open(p).read()
plate = "plate { E 5.0e4; kn 5.0e4; nu 0.46; e 0.8; mu 0.4; }"
plate = re.sub(r"\b%s [0-9.e]+;" % par, "%s %s;" % (par, val), plate)
s = s.replace("drum { E 5.0e4; kn 5.0e4; nu 0.46; e 0.8; mu 0.4; }",
              "drum { E 5.0e4; kn 5.0e4; nu 0.46; e 0.8; mu 0.4; }\n    " + plate)
s = s.replace("front { $rotation; }", "front { $rotation; material plate; }")
s = s.replace("back  { $rotation; }", "back  { $rotation; material plate; }")
open(p, "w").write(s)
PY
        ;;
    rolling)
        sed -i "s/^contactModel .*/&\nrollingModel    constantTorque;/" $cpc
        sed -i "s/mu 0.4; }/mu 0.4; muR 0.1; }/" $cpc ;;
    hertz)
        sed -i "s/^contactModel .*/contactModel    hertzMindlin;/; s/ kn 5.0e4;//" $cpc ;;
    *) echo "unknown variant $variant" >&2; exit 1 ;;
esac
touch .setupDone
fi

setTimes() { # endTime writeInterval
    sed -i "/^endTime/d; /^writeInterval/d" ../common/controlDict.common
    printf 'endTime         %s;\nwriteInterval   %s;\n' "$1" "$2" >> ../common/controlDict.common
}
analyse() {
    cp "$tut/common/demMixingAnalysisDict" system/
    runApp demMixingAnalysis
    "$DEM_PYTHON" "$DEM_PROJECT_DIR/applications/utilities/postProcessing/demMixingAnalysis/plotMixing.py" \
        postProcessing/demMixingAnalysis --title "$1" > log.plotMixing 2>&1 || tail -5 log.plotMixing
}
if [ "$step" = turn ]; then
    [ -f constant/polyMesh/faces ] || runApp bfcMesh
    [ -d 0/lagrangian/demCloud ] || runApp demInsertParticles
    [ -d 0.orig ] && [ ! -f 0/U ] && cp 0.orig/* 0/
    setTimes "$tEnd" 0.25
    last=$(foamListTimes -latestTime 2>/dev/null | tail -1)
    # a time cut short by a kill (no cloud) would restart with no particles
    if [ -n "$last" ] && [ "$last" != 0 ] && [ ! -f "$last/lagrangian/demCloud/positions" ]; then
        echo "removing $last (no cloud written)"; rm -rf "$last"
        last=$(foamListTimes -latestTime 2>/dev/null | tail -1)
    fi
    solver=$(foamDictionary -entry application -value system/controlDict)
    echo "Running $solver from t = ${last:-0} to $tEnd (log.$solver.$tEnd)"
    nice -n 19 "$solver" > "log.$solver.$tEnd" 2>&1 || { tail -25 "log.$solver.$tEnd"; exit 1; }
    analyse "$tag"
    echo "Done $tag to t = $tEnd: $dir"
elif [ "$step" = pathlines ]; then
    last=$(foamListTimes -latestTime | tail -1)
    pdir="$top/$caseName-pathlines"
    rm -rf "$pdir"; mkdir -p "$pdir"
    cp -r constant system "$last" "$pdir/"
    cp -r ../common "$top/common-pathlines"
    cd "$pdir"
    sed -i "s#../../common/#../../common-pathlines/#" constant/demCloudProperties system/controlDict
    sed -i "/^endTime/d; /^writeInterval/d" ../common-pathlines/controlDict.common
    tP=$(python3 -c "print($last + 5)")
    printf 'endTime         %s;\nwriteInterval   0.05;\n' "$tP" >> ../common-pathlines/controlDict.common
    runApp "$(foamDictionary -entry application -value system/controlDict)"
    cp "$tut/common/demPathlinesDict" system/
    runApp demPathlines -time "$last:"
    nice -n 19 demGraphicProcess pathlines --case . --title "$tag, t = $last-$tP s" > log.demPathlinesPlot 2>&1 \
        || tail -5 log.demPathlinesPlot
    grep "lines;" log.demPathlinesPlot || true
    echo "Pathlines of $tag: $pdir/postProcessing/demPathlines"
else
    echo "unknown step $step (turn or pathlines)" >&2; exit 1
fi
