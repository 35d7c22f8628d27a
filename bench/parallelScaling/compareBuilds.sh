#!/usr/bin/env bash
# Two builds of the solvers (e.g. before and after a change) on one of parallelScaling.py's
# scenes, serially and on 2 ranks, interleaved (old 1, new 1, old 2, new 2, then new first in the
# next round, ...); the fastest
# of R rounds of each, wall seconds of the solver process including its start (and, per run,
# the solver's DEM wall seconds per simulated second, printed by each round's line).
#
# Usage: bench/parallelScaling/compareBuilds.sh OLD_PLATFORM_DIR NEW_PLATFORM_DIR [R] [SCENE|CASE]
#   *_PLATFORM_DIR: a platforms/linux64GccDPInt32Opt folder (bin/ with the solver, and lib/)
#   SCENE: drum300, drum20k or pipe (default): prepared first by
#          `parallelScaling.py --scenes SCENE --keep DIR` (a few minutes)
#   CASE:  a scene prepared that way before (DIR/SCENE, with np2.processor*)
# The solver is the case's `application` (demParticleFoam for the drums, demPimpleFoam for
# the pipe). As root the timed runs are SCHED_FIFO (chrt -f 50), as in parallelScaling.py
# --realtime.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$root/etc/bashrc"
[ $# -ge 2 ] || { sed -n 2,12p "$0"; exit 2; }
old=$(cd "$1" && pwd); new=$(cd "$2" && pwd); R=${3:-3}; case=${4:-pipe}
if [ ! -d "$case" ]; then
    scene=$case
    work=$(mktemp -d /tmp/demBench-compare-XXXXXX)
    python3 "$root/bench/parallelScaling/parallelScaling.py" --scenes "$scene" --repeat 1 \
        --ranks 1 2 --no-liggghts --keep "$work" > "$work/log.prepare"
    case=$work/$scene
fi
cd "$case"
solver=$(foamDictionary -entry application -value system/controlDict)
[ -d np2.processor0 ] && [ -d np2.processor1 ] || { echo "no np2.processor* in $case" >&2; exit 1; }
start=$(foamDictionary -entry startTime -value system/controlDict)
rt=(); [ "$(id -u)" = 0 ] && rt=(chrt -f 50)
. "$root/bench/parallelScaling/preparedCase.sh"   # restorePreparedCase
run() {     # platform nprocs -> seconds
    restorePreparedCase "$start"
    local t0 t1
    t0=$(date +%s.%N)
    if [ "$2" = 1 ]; then
        LD_LIBRARY_PATH="$1/lib:$LD_LIBRARY_PATH" "${rt[@]}" "$1/bin/$solver" > log.compare 2>&1
    else
        # as the tutorials (demMpirunFlags): with a core per rank a waiting rank polls
        "${rt[@]}" mpirun -np "$2" --mca mpi_yield_when_idle 0 \
            -x LD_LIBRARY_PATH="$1/lib:$LD_LIBRARY_PATH" \
            "$1/bin/$solver" -parallel > log.compare 2>&1
    fi
    t1=$(date +%s.%N)
    python3 -c "print('%.3f' % ($t1 - $t0))"
}
declare -A T
for ((k = 0; k < R; ++k)); do
    # old first in odd rounds, new first in even ones: the second of two runs is often the
    # faster (bench/demThroughput/compareBuilds.sh)
    order="old new"; ((k % 2 == 1)) && order="new old"
    for np in 1 2; do
        for b in $order; do
            dir=$old; [ $b = new ] && dir=$new
            s=$(run "$dir" $np)
            T[$b$np]="${T[$b$np]:-} $s"
            # the solver's own DEM time (slowest rank), without start-up and writes
            d=$(grep -o 'DEM wall time per simulated s [0-9.e+-]*' log.compare | tail -1 \
                | awk '{print $NF}')
            echo "round $((k + 1)): $b, $np rank(s): $s s, DEM ${d:--} s per simulated s"
        done
    done
done
python3 - "${T[old1]}" "${T[new1]}" "${T[old2]}" "${T[new2]}" <<'PY'
import sys
o1, n1, o2, n2 = ([float(x) for x in a.split()] for a in sys.argv[1:])
f = lambda a: "%.2f s (spread %.0f %%)" % (min(a), 100 * (max(a) / min(a) - 1))
print("| build | serial | 2 ranks | speed-up |\n|---|---:|---:|---:|")
print("| old | %s | %s | %.2f |" % (f(o1), f(o2), min(o1) / min(o2)))
print("| new | %s | %s | %.2f |" % (f(n1), f(n2), min(n1) / min(n2)))
print("new/old: serial %.3f, 2 ranks %.3f (time ratio)" % (min(n1) / min(o1), min(n2) / min(o2)))
PY
