#!/usr/bin/env bash
# Instruction counts of the DEM kernel's hot loop (valgrind callgrind: repeatable on a busy
# machine, unlike seconds) for two builds of demThroughput, e.g. before and after a change.
#
# Usage: bench/demThroughput/instructionCount.sh OLD_PLATFORM_DIR NEW_PLATFORM_DIR [N] [STEPS]
#   *_PLATFORM_DIR: a platforms/linux64GccDPInt32Opt folder (bin/demThroughput, lib/libdemKernel.so)
# Prints per build: total instructions, instructions in pairForces (inclusive), contacts per
# particle.
set -euo pipefail
. "$(cd "$(dirname "$0")/../.." && pwd)/etc/bashrc"   # the driver needs the OpenFOAM environment
[ $# -ge 2 ] || { sed -n 2,8p "$0"; exit 2; }
N=${3:-2000}; STEPS=${4:-500}
command -v valgrind >/dev/null || { echo "valgrind is not installed (apt-get install valgrind)" >&2; exit 1; }
tmp=$(mktemp -d)
for which in old new; do
    dir=$1; [ "$which" = new ] && dir=$2
    LD_LIBRARY_PATH="$dir/lib:${LD_LIBRARY_PATH:-}" valgrind --tool=callgrind \
        --callgrind-out-file="$tmp/$which.cg" "$dir/bin/demThroughput" -n "$N" -steps "$STEPS" \
        -warmup "$STEPS" > "$tmp/$which.out" 2>&1 \
        || { grep -v '^==' "$tmp/$which.out" | tail -5 >&2; exit 1; }
    total=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$tmp/$which.out")
    pair=$(callgrind_annotate --inclusive=yes "$tmp/$which.cg" 2>/dev/null \
        | grep 'pairForces' | head -1 | awk '{gsub(",", "", $1); print $1}' || true)
    contacts=$(sed -n 's/.*ppContactsPerParticle=\([0-9.]*\).*/\1/p' "$tmp/$which.out")
    echo "$which: instructions $total, pairForces $pair, contacts per particle $contacts"
done
rm -rf "$tmp"
