#!/usr/bin/env bash
# The pair sums' order on a mixed bed: particle-steps per second of one build of
# demThroughput with the ids of the fill lattice in fill order ('lattice', the walk by id
# follows the space) and shuffled ('shuffled': a bed that has mixed, the same scene), each in
# the id order and in the spatial order (spatialSumOrder: keys once at the start, and new keys
# every K steps, which prices the build that follows new keys). The variants run interleaved
# (v1 v2 ... v1 v2 ...), R rounds; printed: the fastest and the median of each, and its ratio
# to the shuffled bed in the id order.
#
# Usage: bench/demThroughput/sumOrder.sh [R] [N:STEPS:K ...]
#   default: 3 rounds, 20000:1000:500 200000:300:200 (warm-up 100 steps). As root the runs are
#   SCHED_FIFO (chrt -f 50); give the core with taskset (e.g. taskset -c 1 bash sumOrder.sh).
set -euo pipefail
. "$(cd "$(dirname "$0")/../.." && pwd)/etc/bashrc"
R=${1:-3}; [ $# -gt 0 ] && shift
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(20000:1000:500 200000:300:200)
rt=(); [ "$(id -u)" = 0 ] && rt=(chrt -f 50)
bin="$DEM_PROJECT_DIR/platforms/$WM_OPTIONS/bin/demThroughput"
for s in "${sizes[@]}"; do
    IFS=: read -r n steps K <<<"$s"
    variants=("-ids shuffled" "-ids shuffled -orderKeys 100000000" "-ids shuffled -orderKeys $K"
              "-ids lattice" "-ids lattice -orderKeys 100000000")
    results=()
    for ((r = 0; r < R; ++r)); do
        for v in "${variants[@]}"; do
            # shellcheck disable=SC2086
            p=$("${rt[@]}" "$bin" -n "$n" -warmup 100 -steps "$steps" $v 2>/dev/null \
                | sed -n 's/.* psps=\([0-9.e+]*\) .*/\1/p')
            results+=("$v=$p")
        done
    done
    python3 - "$n" "$steps" "$K" "${results[@]}" <<'PY'
import sys, statistics as st
n, steps, K = sys.argv[1:4]
runs = {}
for item in sys.argv[4:]:
    v, p = item.rsplit("=", 1)
    runs.setdefault(v, []).append(float(p))
base = max(runs["-ids shuffled"])
names = {"-ids shuffled": "mixed bed, id order",
         "-ids shuffled -orderKeys 100000000": "mixed bed, spatial order (keys once)",
         f"-ids shuffled -orderKeys {K}": f"mixed bed, spatial order (new keys every {K} steps)",
         "-ids lattice": "fill order, id order",
         "-ids lattice -orderKeys 100000000": "fill order, spatial order (keys once)"}
print(f"N {n}, {steps} timed steps, {len(next(iter(runs.values())))} rounds:")
for v, ps in runs.items():
    print(f"  {names[v]:<52} fastest {max(ps):.3e}  median {st.median(ps):.3e}  "
          f"x{max(ps)/base:.2f} the mixed bed's id order")
PY
done
