#!/usr/bin/env bash
# Cost of the graphic process to the solver: the H-N3A3 drum (300 particles, 0.5 s settling
# + rotation) with graphics off and on at the reference's interval of 100 DEM steps (one
# frame per case time step), interleaved runs, the fastest of each. The solver's wall time
# is measured around the solver alone (the graphic process may still be drawing after it).
#   off       no 'graphics' entry
#   spool     frames handed over and written to the spool, no graphic process running
#   gp        the same with demGraphicProcess beside it (--max-backlog 10: live, drops what it
#             cannot draw in time; the solver never waits either way)
# Serial solver: the graphic process has the second core of this 2-core machine. 2 ranks:
# no core is free, the graphic process competes with the solver.
#
# Usage: bench/graphicProcess/run.sh [endTime, default 1.0 s] [repeats, default 3]
#        DEM_BENCH_RANKS="1 2" (default) the rank counts to run
# Output: a markdown table (docs/graphics.md)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
[ -n "${DEM_BENCH_NO_BUILD:-}" ] || "$top/Allwmake" -q >/dev/null
. "$top/etc/bashrc"
endTime=${1:-1.0}
repeats=${2:-3}
work=$(mktemp -d "${TMPDIR:-/tmp}/demBench-graphics-XXXXXX")
trap 'rm -rf "$work"' EXIT

base=$work/base
mkdir -p "$base"
src=$top/tutorials/rotatingCylinder/H-N3A3
cp -r "$src/constant" "$src/system" "$base/"
sed -i "s|#include \"../../common/|#include \"$top/tutorials/rotatingCylinder/common/|" \
    "$base/system/"* "$base/constant/demCloudProperties"
cp "$top/tutorials/meshes/drumOGrid/system/bfcMeshDict" "$base/system/"
echo "endTime $endTime; writeInterval $endTime;" >> "$base/system/controlDict"
( cd "$base" && bfcMesh > log.bfcMesh 2>&1 && demInsertParticles > log.ins 2>&1 )
cat > "$base/system/decomposeParDict" <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (2 1 1); }
DICT
( cd "$base" && decomposePar > log.decomposePar 2>&1 )

solverFailed() { echo "demParticleFoam failed in $1:" >&2; tail -20 "$1/log.demParticleFoam" >&2; exit 1; }

# one run: prints the solver's wall time [s]
runOnce() {
    local mode=$1 np=$2 c=$work/run
    rm -rf "$c"
    cp -r "$base" "$c"
    case $mode in
        off) echo '#remove graphics' >> "$c/constant/demCloudProperties" ;;
        *) printf 'graphics\n{\n    interval    100;\n    outline     cylinder;\n}\n' \
               >> "$c/constant/demCloudProperties" ;;
    esac
    local gp=
    if [ "$mode" = gp ]; then
        ( cd "$c" && exec demGraphicProcess --parent $$ --max-backlog 10 --no-movie \
            > log.demGraphicProcess 2>&1 ) &
        gp=$!
        sleep 3     # the graphic process has started (VTK loaded) before the solver
    fi
    # wall time, and the CPU time (user + sys) of the solver's processes
    local cmd=(demParticleFoam)
    [ "$np" = 1 ] || cmd=(mpirun -np "$np" --oversubscribe demParticleFoam -parallel)
    ( cd "$c" && /usr/bin/time -o time.txt -f "%e %U %S" "${cmd[@]}" > log.demParticleFoam 2>&1 ) \
        || solverFailed "$c"
    if [ -n "$gp" ]; then
        wait "$gp"
        grep -E "frames drawn" "$c/log.demGraphicProcess" | sed 's/^.*] //' >> "$work/gp.$np.log"
    fi
    if [ "$mode" != off ]; then
        grep -E "^graphics: frame" "$c/log.demParticleFoam" | tail -1 >> "$work/spool.$mode.$np.log"
    fi
    awk '{printf "%.3f %.3f\n", $1, $2 + $3}' "$c/time.txt"
}

ranks=${DEM_BENCH_RANKS:-1 2}
declare -A best cpu
for np in $ranks; do
    for r in $(seq "$repeats"); do
        for mode in off spool gp; do
            read -r t u < <(runOnce "$mode" "$np")
            key=$mode.$np
            best[$key]=$(python3 -c "print(min(float('${best[$key]:-1e9}'), $t))")
            cpu[$key]=$(python3 -c "print(min(float('${cpu[$key]:-1e9}'), $u))")
            echo "run $r: $mode on $np rank(s): wall $t s, solver CPU $u s" >&2
        done
    done
done

nFrames=$(python3 -c "print(int(round($endTime / 1e-3)) + 1)")
echo "H-N3A3, $endTime s simulated ($nFrames frames at 100 DEM steps), fastest of $repeats interleaved runs:"
echo
echo "| ranks | graphics off [s] | spool only [s] | with demGraphicProcess [s] | spool / off | with graphic process / off | solver CPU s: off, spool, with graphic process |"
echo "|---|---|---|---|---|---|---|"
for np in $ranks; do
    python3 -c "
off, sp, gp = ${best[off.$np]}, ${best[spool.$np]}, ${best[gp.$np]}
cpu = '%.2f, %.2f, %.2f' % (${cpu[off.$np]}, ${cpu[spool.$np]}, ${cpu[gp.$np]})
print('| %d | %.2f | %.2f | %.2f | %.3f | %.3f | %s |' % ($np, off, sp, gp, sp / off, gp / off, cpu))"
done
echo
echo "Solver's last graphics line (spool, gp) and the graphic process's summary per run:"
for f in "$work"/spool.*.log "$work"/gp.*.log; do
    [ -f "$f" ] && { echo "$(basename "$f"):"; sed 's/^/    /' "$f"; }
done
