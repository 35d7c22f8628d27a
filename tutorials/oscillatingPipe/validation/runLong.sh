#!/usr/bin/env bash
# Long oscillating-pipe runs for docs/validation.md (issue 14, rows P1 and P2): a scratch
# copy of the tutorial per variant, run by its Allrun (settling, then the coupled run)
# under nice, with a frame every 0.2 s instead of 0.02 s (a 40 s run would draw 2000).
#   runLong.sh [variant] [endTime] [nProcs]
#     variant  base (default) | rolling (muR 0.1 for every pair, constantTorque)
#              | weak (drive gradient 0.75 m/s2: half the default, a period twice as long)
#              | roughWall (particle-wall friction 1.0 instead of 0.4: can the wall hold
#                the bed's bottom layer, which slides as a block in base and rolling?)
#     endTime  default 30.4 s: 0.4 s settling + 30 s (about 7.5 periods at G = 1.5 m/s2)
#     nProcs   default 1; calling again with a later endTime continues the run
# Runs go to $DEM_RUNS (default <project>/runs, git-ignored): oscillatingPipe-<variant>/.
# After the run: postProcessing/demMixingAnalysis/{bed,bedform}.dat and the plots.
set -euo pipefail
variant=${1:-base}; end=${2:-30.4}; np=${3:-1}
here=$(cd "$(dirname "$0")" && pwd)
tut=$(cd "$here/.." && pwd)
. "$tut/../../etc/bashrc"
runs=${DEM_RUNS:-$DEM_PROJECT_DIR/runs}
dir="$runs/oscillatingPipe-$variant"
if [ ! -d "$dir" ]; then
    mkdir -p "$runs"
    cp -r "$tut" "$dir"
    rm -rf "$dir/validation"
    # the copy may sit anywhere: its Allrun finds this project, not ../../etc/bashrc
    sed -i "s|^\. \.\./\.\./etc/bashrc|. $DEM_PROJECT_DIR/etc/bashrc|" "$dir/Allrun" "$dir/Allclean"
    sed -i "s|\.\./meshes/|$(dirname "$tut")/meshes/|" "$dir/Allrun"
    (cd "$dir" && ./Allclean > /dev/null)
    cp="$dir/constant/demCloudProperties"
    sed -i "s/^\( *interval  *\)2000;/\120000;/" "$cp"
    case $variant in
        base|weak) ;;
        rolling)
            sed -i "s/^contactModel .*/&\nrollingModel    constantTorque;/" "$cp"
            sed -i "s/mu 0.4; }/mu 0.4; muR 0.1; }/" "$cp" ;;
        roughWall)
            sed -i "s/^\( *pipe {.*\)mu 0.4; }/\1mu 1.0; }/" "$cp"
            grep -q "pipe {.*mu 1.0; }" "$cp" || { echo "runLong.sh: wall friction not set" >&2; exit 1; } ;;
        *) echo "runLong.sh: unknown variant '$variant' (base, rolling, weak or roughWall)" >&2
           rm -rf "$dir"; exit 1 ;;
    esac
fi
cd "$dir"
[ "$variant" = weak ] && export OSCPIPE_GRADIENT=0.75
# the whole Allrun (its solver, analysis and plots) niced: the runs share the machine
nice -n 19 ./Allrun "$end" "$np"
echo "Done oscillatingPipe-$variant to t = $end: $dir"
