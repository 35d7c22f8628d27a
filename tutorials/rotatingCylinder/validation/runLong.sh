#!/usr/bin/env bash
# Long drum runs for docs/validation.md (issue 14): one scratch copy of a case per
# (case, seed, variant), run serially under nice, then demMixingAnalysis over the
# developed state.
#   runLong.sh <case> <seed> [variant] [revolutions]
#     case     H-N3A3 | H-N6A3 | I-N3A3 | I-N6A3 | H-N6A3-air (demPimpleFoam, one-way, in air)
#     seed     demInsertParticles' insertion/seed
#     variant  base (default) | wallMu0.1 | wallMu0.8 | wallE0.5 | rolling | hertz
#              | fineSteps (sub-steps for t_c/20 instead of t_c/10: 5 instead of 3 per 1e-5 s
#                in the N3 cases, 3 instead of 2 in the N6 cases, whose shortest contact in
#                use is A3-A3)
#              | noSubSteps (the reference's dt = 1e-5 s as it stands: 4.6 steps per N3-N3
#                contact, 8.2 per A3-A3 contact)
#     revolutions after the 0.5 s settling (default 100); calling again with more
#     revolutions continues the run from its last written time
#   runLong.sh <case> <seed> [variant] [revolutions] pathlines
#     after the run: the pathlines of the developed bed, from revolution 10 on (or from
#     half-way in a shorter run; demPathlines, demGraphicProcess pathlines)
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
    fineSteps)
        sed -i "s/^timeStepRatio .*/timeStepRatio   20;/" $cpc
        grep -q "^timeStepRatio   20;" $cpc || { echo "runLong.sh: timeStepRatio not set" >&2; exit 1; } ;;
    noSubSteps)
        # the stability check asks for t_c/10 unless the ratio is lowered: t_c/4 admits 1e-5 s
        sed -i "s/^autoSubStep .*/autoSubStep     no;/; s/^timeStepRatio .*/timeStepRatio   4;/" $cpc
        grep -q "^autoSubStep     no;" $cpc || { echo "runLong.sh: autoSubStep not set" >&2; exit 1; } ;;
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
    if [ -n "$last" ] && python3 -c "import sys; sys.exit(0 if float('$last') >= float('$tEnd') - 1e-9 else 1)"; then
        echo "$tag is at t = $last already"
    else
    echo "Running $solver from t = ${last:-0} to $tEnd (log.$solver.$tEnd)"
    nice -n 19 "$solver" > "log.$solver.$tEnd" 2>&1 || { tail -25 "log.$solver.$tEnd"; exit 1; }
    fi
    analyse "$tag"
    echo "Done $tag to t = $tEnd: $dir"
elif [ "$step" = pathlines ]; then
    # The time- and cell-averaged velocities need many snapshots, not close ones: the
    # 0.25 s writes of revolution 10 to 30 (88 times) are as many as the tutorial's
    # 0.05 s writes of 2-11.25 s
    # from revolution 10, or from half-way in a shorter run
    tFrom=$(python3 -c "print(round(0.5 + min(10, $revs/2)/0.93, 2))")
    cp "$tut/common/demPathlinesDict" system/
    runApp demPathlines -time "$tFrom:"
    # the case description a graphics run writes (the drum's outline and the species)
    mkdir -p postProcessing/demGraphics/frames
    python3 - "$tag" <<'PY' > postProcessing/demGraphics/frames/demGraphics.json
import json, sys
print(json.dumps({"format": "demGraphics 1", "case": sys.argv[1], "cloud": "demCloud", "nRanks": 1,
    "timeStep": 1e-5, "interval": 25000, "timeInterval": 0, "axis": "z", "outline": "cylinder",
    "sliceNormal": [1, 0, 0], "boundsMin": [-0.025, -0.025, 0], "boundsMax": [0.025, 0.025, 0.09],
    "species": [{"name": "N3", "diameter": 0.0033}, {"name": "N6", "diameter": 0.0064},
                {"name": "A3", "diameter": 0.0033}]}, indent=2))
PY
    nice -n 19 demGraphicProcess pathlines --case . --title "$tag, t = $tFrom-$(foamListTimes -latestTime | tail -1) s" \
        > log.demPathlinesPlot 2>&1 || tail -5 log.demPathlinesPlot
    grep "lines;" log.demPathlinesPlot || true
    echo "Pathlines of $tag: $dir/postProcessing/demPathlines"
else
    echo "unknown step $step (turn or pathlines)" >&2; exit 1
fi
