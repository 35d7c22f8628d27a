#!/usr/bin/env bash
# Two sets of mpirun flags on one of parallelScaling.py's prepared scenes: 2-rank runs with
# the flags of demMpirunFlags less its single-host transport ("before") and with them
# ("after"), in turn (the order swapped each round). Prints each run's solver wall time and
# DEM wall seconds per simulated second, then per set the fastest and the median, and in how
# many rounds "after" was faster. As root the runs are SCHED_FIFO (chrt -f 50).
#
# Usage: bench/parallelScaling/compareFlags.sh CASE [R] [END]
#   CASE: a scene prepared by `parallelScaling.py --scenes SCENE --keep DIR` (DIR/SCENE, with
#         np2.processor*); R rounds (default 5); END: an earlier end time for the window
#         (e.g. one fluid step, to time the start alone; default the case's endTime)
# Example (docs/performance.md, "Open MPI's start"): compareFlags.sh W/drum300 5
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$root/etc/bashrc" > /dev/null
. "$root/etc/scripts/demDecomposition.sh"     # demMpirunFlags
. "$root/bench/parallelScaling/preparedCase.sh"   # restorePreparedCase
[ $# -ge 1 ] || { sed -n 2,12p "$0"; exit 2; }
case=$(cd "$1" && pwd); R=${2:-5}; end=${3:-}
cd "$case"
[ -d np2.processor0 ] && [ -d np2.processor1 ] || { echo "no np2.processor* in $case" >&2; exit 1; }
solver=$(foamDictionary -entry application -value system/controlDict)
start=$(foamDictionary -entry startTime -value system/controlDict)
rt=(); [ "$(id -u)" = 0 ] && rt=(chrt -f 50)
after=$(demMpirunFlags 2)
transport=" --mca pml ob1 --mca btl self,vader"
[[ $after == *"$transport" ]] || { echo "demMpirunFlags 2 names no transport here: '$after'" >&2; exit 1; }
before=${after%"$transport"}
# the end time: system/endTime where the case keeps it (the pipe), else controlDict
endFile=system/controlDict; [ -f system/endTime ] && endFile=system/endTime
cp "$endFile" "$endFile.compareFlags"
out=$(mktemp)
trap 'mv "$case/$endFile.compareFlags" "$case/$endFile"; rm -f "$out"' EXIT
[ -z "$end" ] || sed -i "s/^endTime .*/endTime $end;/" "$endFile"
for ((k = 1; k <= R; ++k)); do
    for j in 0 1; do
        set=$([ $(( (j + k) % 2 )) = 0 ] && echo before || echo after)
        flags=$([ "$set" = before ] && echo "$before" || echo "$after")
        restorePreparedCase "$start"
        t0=$EPOCHREALTIME
        # shellcheck disable=SC2086
        "${rt[@]}" mpirun -np 2 $flags "$solver" -parallel > log.compareFlags 2>&1
        t1=$EPOCHREALTIME
        wall=$(python3 -c "print('%.3f' % ($t1 - $t0))")
        # a window that ends off a write time prints no DEM time
        dem=$(grep -o 'DEM wall time per simulated s [0-9.e+-]*' log.compareFlags | tail -1 \
            | awk '{print $NF}' || true)
        echo "round $k: $set, wall $wall s, DEM ${dem:--} s per simulated s"
        echo "$k $set $wall" >> "$out"
    done
done
python3 - "$out" <<'PY'
import sys, statistics as st
rows = [l.split() for l in open(sys.argv[1])]
w = {s: [float(r[2]) for r in rows if r[1] == s] for s in ("before", "after")}
for s in ("before", "after"):
    print("%s: fastest %.3f s, median %.3f s" % (s, min(w[s]), st.median(w[s])))
print("after faster in %d of %d rounds" % (sum(a < b for b, a in zip(w["before"], w["after"])), len(w["after"])))
PY
