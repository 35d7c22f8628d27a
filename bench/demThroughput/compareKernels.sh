#!/usr/bin/env bash
# Seconds of two or more builds of the DEM kernel (libdemKernel.so) on the benchmark drum,
# interleaved (build 1, build 2, ..., build 1, ...) so that a load change hits all of them;
# one driver (demThroughput) linked at run time to each library. As root the runs are
# SCHED_FIFO (chrt -f 50). Prints each run, then per build the fastest and the median
# particle-steps per second and in how many rounds it beat the first build.
#
# Usage: bench/demThroughput/compareKernels.sh N STEPS WARMUP ROUNDS LIBDIR... [-- driver args]
#   LIBDIR: a folder with libdemKernel.so (e.g. platforms/linux64GccDPInt32Opt/lib of a build,
#           or a copy of it); the first is the reference
#   driver args: passed to demThroughput (e.g. -- -model linearSpringDashpot)
# Example (docs/performance.md, staged contacts):
#   bench/demThroughput/compareKernels.sh 20000 1000 2000 6 OLD/lib NEW/lib
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$root/etc/bashrc" >/dev/null
[ $# -ge 5 ] || { sed -n 2,13p "$0"; exit 2; }
n=$1; steps=$2; warmup=$3; rounds=$4; shift 4
libs=(); extra=()
while [ $# -gt 0 ]; do
    if [ "$1" = -- ]; then shift; extra=("$@"); break; fi
    [ -f "$1/libdemKernel.so" ] || { echo "no libdemKernel.so in $1" >&2; exit 1; }
    libs+=("$(cd "$1" && pwd)"); shift
done
exe=$(command -v demThroughput) || { echo "demThroughput not built (./Allwmake)" >&2; exit 1; }
rt=(); [ "$(id -u)" = 0 ] && rt=(chrt -f 50)
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for r in $(seq "$rounds"); do
    # the order rotates from round to round: the later runs of a round are often the faster
    for j in "${!libs[@]}"; do
        k=$(( (j + r - 1) % ${#libs[@]} ))
        res=$(LD_LIBRARY_PATH="${libs[$k]}:${LD_LIBRARY_PATH:-}" "${rt[@]}" "$exe" -n "$n" \
            -steps "$steps" -warmup "$warmup" "${extra[@]}" 2>&1 | grep '^RESULT') \
            || { echo "demThroughput failed with ${libs[$k]}" >&2; exit 1; }
        psps=$(sed -n 's/.* psps=\([^ ]*\).*/\1/p' <<<"$res")
        hash=$(sed -n 's/.*stateHash=\([^ ]*\).*/\1/p' <<<"$res")
        echo "round $r build $((k + 1)) ${libs[$k]}: $psps particle-steps/s, stateHash $hash"
        echo "$r $k $psps $hash" >> "$out"
    done
done
python3 - "$out" "${libs[@]}" <<'PY'
import sys, statistics
rows = [l.split() for l in open(sys.argv[1])]
libs = sys.argv[2:]
by = {}
for r, k, p, h in rows:
    by.setdefault(int(k), {})[int(r)] = (float(p), h)
hashes = {h for d in by.values() for _, h in d.values()}
ref = by[0]
for k, lib in enumerate(libs):
    v = [p for p, _ in by[k].values()]
    wins = sum(1 for r, (p, _) in by[k].items() if p > ref[r][0])
    print(f"build {k + 1} ({lib}): fastest {max(v):.3e}, median {statistics.median(v):.3e}"
          + (f", faster than build 1 in {wins} of {len(v)} rounds" if k else ""))
print("stateHash " + ("the same in every run" if len(hashes) == 1 else "DIFFERS: " + " ".join(sorted(hashes))))
PY
