#!/usr/bin/env bash
# How waiting ranks wait: one of parallelScaling.py's prepared scenes run serially, on 2 ranks
# that yield their core while they wait (mpi_yield_when_idle 1, etc/bashrc's default) and on
# 2 ranks that poll (mpi_yield_when_idle 0, what demMpirunFlags passes when each rank has a
# core), in turn (serial, yielding, polling, serial, ...). Prints each run's solver wall time
# and DEM wall seconds per simulated second, then per mode the fastest and the median and in
# how many rounds polling beat yielding. As root the runs are SCHED_FIFO (chrt -f 50).
#
# Usage: bench/parallelScaling/compareWaits.sh CASE [R] [PLATFORM_DIR]
#   CASE: a scene prepared by `parallelScaling.py --scenes SCENE --keep DIR` (DIR/SCENE, with
#         np2.processor*); R rounds (default 3); PLATFORM_DIR: the build to run (default: this
#         checkout's platforms/linux64GccDPInt32Opt)
# Example (docs/performance.md, "Waiting ranks that poll"): compareWaits.sh W/drum300 9
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$root/etc/bashrc" > /dev/null
[ $# -ge 1 ] || { sed -n 2,13p "$0"; exit 2; }
case=$(cd "$1" && pwd); R=${2:-3}; plat=$(cd "${3:-$root/platforms/linux64GccDPInt32Opt}" && pwd)
cd "$case"
[ -d np2.processor0 ] && [ -d np2.processor1 ] || { echo "no np2.processor* in $case" >&2; exit 1; }
solver=$(foamDictionary -entry application -value system/controlDict)
start=$(foamDictionary -entry startTime -value system/controlDict)
rt=(); [ "$(id -u)" = 0 ] && rt=(chrt -f 50)
. "$root/bench/parallelScaling/preparedCase.sh"   # restorePreparedCase
out=$(mktemp)
trap 'rm -f "$out"' EXIT
modes=(serial yielding polling)
for ((k = 1; k <= R; ++k)); do
    # the order rotates from round to round: the later runs of a round are often the faster
    for j in 0 1 2; do
        mode=${modes[$(( (j + k - 1) % 3 ))]}
        restorePreparedCase "$start"
        t0=$(date +%s.%N)
        case $mode in
            serial)   LD_LIBRARY_PATH="$plat/lib:$LD_LIBRARY_PATH" "${rt[@]}" "$plat/bin/$solver" \
                          > log.compareWaits 2>&1 ;;
            yielding) "${rt[@]}" mpirun -np 2 --mca mpi_yield_when_idle 1 \
                          -x LD_LIBRARY_PATH="$plat/lib:$LD_LIBRARY_PATH" "$plat/bin/$solver" \
                          -parallel > log.compareWaits 2>&1 ;;
            polling)  "${rt[@]}" mpirun -np 2 --mca mpi_yield_when_idle 0 \
                          -x LD_LIBRARY_PATH="$plat/lib:$LD_LIBRARY_PATH" "$plat/bin/$solver" \
                          -parallel > log.compareWaits 2>&1 ;;
        esac
        t1=$(date +%s.%N)
        wall=$(python3 -c "print('%.2f' % ($t1 - $t0))")
        dem=$(grep -o 'DEM wall time per simulated s [0-9.e+-]*' log.compareWaits | tail -1 \
            | awk '{print $NF}')
        echo "round $k: $mode, wall $wall s, DEM ${dem:--} s per simulated s"
        echo "$k $mode $wall ${dem:--}" >> "$out"
    done
done
python3 - "$out" <<'PY'
import sys, statistics as st
rows = [l.split() for l in open(sys.argv[1])]
def col(mode, i):
    v = [r[i] for r in rows if r[1] == mode]
    return [float(x) for x in v] if "-" not in v else None
for what, i in (("solver wall s", 2), ("DEM s per simulated s", 3)):
    s, y, p = col("serial", i), col("yielding", i), col("polling", i)
    if not (s and y and p):
        continue
    f = lambda a: "%.2f, %.2f" % (min(a), st.median(a))
    print("%s (fastest, median): serial %s | yielding %s | polling %s" % (what, f(s), f(y), f(p)))
    print("  speed-up, fastest: yielding %.2f, polling %.2f; medians: yielding %.2f, polling %.2f;"
          " polling faster than yielding in %d of %d rounds"
          % (min(s)/min(y), min(s)/min(p), st.median(s)/st.median(y), st.median(s)/st.median(p),
             sum(b < a for a, b in zip(y, p)), len(p)))
PY
