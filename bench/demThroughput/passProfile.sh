#!/usr/bin/env bash
# Where the pair loop's time goes, pass by pass: builds a copy of the DEM kernel and of the
# benchmark driver with -DDEM_PASS_PROFILE (src/demCloud/kernel/system/demPassProfile.H) in a
# folder of its own (the normal build is not touched), runs the driver for each size and prints
# per size the time-stamp cycles per particle-particle contact of each pass of the pair loop,
# summed over the warm-up and the timed steps. The counter runs at a constant rate (not the
# core's clock). The marks cost under 1 % of a run: the profiled build against the normal one,
# compareBuilds.sh NORMAL PROFILED 4 20000:2000:2000:::STATE (settled bed), gave 0.993 (medians
# 0.992); keep the folder with DEM_PASS_PROFILE_DIR to compare it so (it holds bin/ and lib/).
#
# Usage: bench/demThroughput/passProfile.sh [N:STEPS:WARMUP[:SETTLE] ...]
#   default 20000:2000:2000:10000 200000:500:2000:10000 (demThroughput.py's windows and
#   start). SETTLE > 0: the runs start from the
#   bed that the lattice fill becomes after SETTLE steps in the faceted drum (as
#   demThroughput.py --settle; the settling run is not profiled, its state is kept in the build
#   folder for later calls); 0 or left out: from the lattice. Runs bound to core
#   $DEM_BENCH_CPU (default 1; set it to "" for none), SCHED_FIFO as root. The build folder is
#   $DEM_PASS_PROFILE_DIR (default a temporary folder, removed at the end).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
. "$root/etc/bashrc"
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(20000:2000:2000:10000 200000:500:2000:10000)
work=${DEM_PASS_PROFILE_DIR:-}
if [ -z "$work" ]; then work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; fi
mkdir -p "$work/lib" "$work/bin"
rm -rf "$work/kernel" "$work/driver"
cp -r "$root/src/demCloud/kernel" "$work/kernel"
cp -r "$root/bench/demThroughput" "$work/driver"
rm -rf "$work/kernel/lnInclude" "$work/kernel/Make/$WM_OPTIONS" "$work/driver/Make/$WM_OPTIONS"
# the copy's own flags, headers, library and driver
sed -i 's/^EXE_INC = \\$/EXE_INC = -DDEM_PASS_PROFILE \\/' "$work/kernel/Make/options"
grep -q DEM_PASS_PROFILE "$work/kernel/Make/options" || { echo "passProfile.sh: cannot set the flag in kernel/Make/options" >&2; exit 1; }
sed -i "s#-I\$(DEM_SRC)/demCloud/kernel/lnInclude#-I$work/kernel/lnInclude#" "$work/driver/Make/options"
sed -i "s#-L\$(FOAM_USER_LIBBIN)#-L$work/lib#" "$work/driver/Make/options"
sed -i "s#^LIB = .*#LIB = $work/lib/libdemKernel#" "$work/kernel/Make/files"
sed -i "s#^EXE = .*#EXE = $work/bin/demThroughput#" "$work/driver/Make/files"
echo "building the profiled kernel in $work ..."
(wmake -s libso "$work/kernel" && wmake -s "$work/driver") > "$work/log.build" 2>&1 \
    || { tail -20 "$work/log.build" >&2; exit 1; }
pin=(); cpu=${DEM_BENCH_CPU-1}; [ -n "$cpu" ] && pin=(taskset -c "$cpu")
rt=(); [ "$(id -u)" = 0 ] && rt=(chrt -f 50)
drv() { LD_LIBRARY_PATH="$work/lib:${LD_LIBRARY_PATH:-}" "${pin[@]}" "${rt[@]}" "$work/bin/demThroughput" "$@"; }
lines=()
for s in "${sizes[@]}"; do
    IFS=: read -r n steps warmup settle <<<"$s"
    settle=${settle:-0}
    startArgs=()
    if [ "$settle" -gt 0 ]; then
        state="$work/start.$n.$settle.state"
        if [ ! -s "$state" ]; then
            echo "N=$n: settling $settle steps (not profiled) ..."
            drv -n "$n" -warmup 0 -steps "$settle" -wall mesh -save "$state" > "$work/log.settle.$n" 2>&1 \
                || { tail -5 "$work/log.settle.$n" >&2; exit 1; }
        fi
        startArgs=(-start "$state")
    fi
    out=$(drv -n "$n" -steps "$steps" -warmup "$warmup" "${startArgs[@]}" 2>&1)
    prof=$(grep '^PASSPROFILE' <<<"$out") || { echo "$out" | tail -5 >&2; exit 1; }
    res=$(grep '^RESULT' <<<"$out")
    get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$2"; }
    lines+=("$(printf '| %s | %s | %s + %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |' \
        "$n" "$([ "$settle" -gt 0 ] && echo "settled $settle" || echo lattice)" "$warmup" "$steps" \
        "$(get ppContactsPerParticle "$res")" "$(get slotsPerContact "$prof")" \
        "$(get filter "$prof")" "$(get geometry "$prof")" "$(get rootsAndVelocities "$prof")" \
        "$(get springs "$prof")" "$(get law "$prof")" "$(get scatter "$prof")" \
        "$(get totalPerContact "$prof")" "$(get psps "$res")")")
done
echo "| N | start | steps (warm-up + timed) | contacts/particle | slots/contact | filter | geometry | roots and velocities | springs | law | scatter | total | particle-steps/s |"
echo "|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
printf '%s\n' "${lines[@]}"
echo "(passes: time-stamp cycles per particle-particle contact, over the warm-up and the timed"
echo " steps together; contacts per particle: over the timed steps; slots: list slots per contact;"
echo " particle-steps/s: the timed steps, marks included)"
