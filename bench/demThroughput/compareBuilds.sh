#!/usr/bin/env bash
# Particle-steps per second of two builds of demThroughput (e.g. before and after a change),
# interleaved A B B A A B ... on the same machine; the fastest and the median of R runs of each,
# with the spread, and in how many rounds the new build was faster. Each build runs its own
# driver, so builds whose classes differ in layout can be compared.
#
# Usage: bench/demThroughput/compareBuilds.sh OLD_PLATFORM_DIR NEW_PLATFORM_DIR [R] [N:STEPS[:WARMUP[:MODEL[:IDS[:START]]]]] ...]
#   *_PLATFORM_DIR: a platforms/linux64GccDPInt32Opt folder (bin/demThroughput, lib/libdemKernel.so)
#   default sizes: 300:20000 20000:1000 (warm-up steps = timed steps unless given; MODEL the
#   contact law, hertzMindlin unless given, e.g. 20000:2000:2000:linearSpringDashpot; IDS the
#   id order, lattice unless given, or shuffled: a mixed bed's, demThroughput -ids; START a
#   state file of demThroughput -save that both builds start from, e.g. the benchmark's
#   settled bed: demThroughput -n N -warmup 0 -steps 10000 -wall mesh -save FILE).
#   As root the runs are SCHED_FIFO (chrt -f 50).
set -euo pipefail
. "$(cd "$(dirname "$0")/../.." && pwd)/etc/bashrc"
[ $# -ge 2 ] || { sed -n 2,14p "$0"; exit 2; }
old=$1; new=$2; R=${3:-3}; shift 2; [ $# -gt 0 ] && shift
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(300:20000 20000:1000)
rt=(); [ "$(id -u)" = 0 ] && rt=(chrt -f 50)
psps() {   # dir n steps warmup model ids start -> particle-steps/s
    local idArg=(); [ "$6" = lattice ] || idArg=(-ids "$6")
    [ -z "$7" ] || idArg+=(-start "$7")
    LD_LIBRARY_PATH="$1/lib:${LD_LIBRARY_PATH:-}" "${rt[@]}" "$1/bin/demThroughput" -n "$2" \
        -steps "$3" -warmup "$4" -model "$5" "${idArg[@]}" 2>/dev/null \
        | sed -n 's/.* psps=\([0-9.e+]*\) .*/\1/p' | grep . \
        || { echo "compareBuilds.sh: no result from $1/bin/demThroughput -n $2 (a driver older than an option given?)" >&2; exit 1; }
}
for s in "${sizes[@]}"; do
    IFS=: read -r n steps warmup model ids start <<<"$s"
    start=${start:-}
    [ -z "$start" ] || [ -s "$start" ] || { echo "compareBuilds.sh: no state file $start" >&2; exit 2; }
    warmup=${warmup:-$steps}; model=${model:-hertzMindlin}; ids=${ids:-lattice}
    a=(); b=()
    for ((k = 0; k < R; ++k)); do
        # the order alternates (old new, new old, ...): the second run of a pair is often
        # the faster one (measured at 300 particles: whichever of two builds ran second won
        # 6 of 6 rounds, and 8 of 8 with the two swapped)
        if ((k % 2 == 0)); then
            a+=("$(psps "$old" "$n" "$steps" "$warmup" "$model" "$ids" "$start")"); b+=("$(psps "$new" "$n" "$steps" "$warmup" "$model" "$ids" "$start")")
        else
            b+=("$(psps "$new" "$n" "$steps" "$warmup" "$model" "$ids" "$start")"); a+=("$(psps "$old" "$n" "$steps" "$warmup" "$model" "$ids" "$start")")
        fi
    done
    python3 - "$n $model $ids${start:+ start $start}" "${a[*]}" "${b[*]}" <<'PY'
import sys, statistics as st
n, a, b = sys.argv[1], [float(x) for x in sys.argv[2].split()], [float(x) for x in sys.argv[3].split()]
print(f"N {n}: old {max(a):.3e} (spread {min(a)/max(a):.2f}-1, median {st.median(a):.3e}), "
      f"new {max(b):.3e} (spread {min(b)/max(b):.2f}-1, median {st.median(b):.3e}) particle-steps/s; "
      f"new/old {max(b)/max(a):.3f} (medians {st.median(b)/st.median(a):.3f}); "
      f"new faster in {sum(y > x for x, y in zip(a, b))} of {len(a)} rounds")
PY
done
