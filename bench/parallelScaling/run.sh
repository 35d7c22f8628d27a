#!/usr/bin/env bash
# Wall time per simulated second of the four rotating-cylinder tutorials on 1, 2 and 4
# ranks, and the share of the DEM time spent in the parallel exchange (migration, halo
# ghosts, the global rebuild decision, including the wait for neighbours).
#
# Usage: bench/parallelScaling/run.sh [simulated seconds, default 0.8: 0.5 s settling
#        + 0.3 s rotation]     Output: a markdown table on stdout (docs/performance.md)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
[ -n "${DEM_BENCH_NO_BUILD:-}" ] || "$top/Allwmake" -q >/dev/null
. "$top/etc/bashrc"
endTime=${1:-0.8}
work=$(mktemp -d "${TMPDIR:-/tmp}/demBench-parallel-XXXXXX")
trap 'rm -rf "$work"' EXIT

echo "| case | ranks | particles | wall s per simulated s | exchange share (largest over ranks) |"
echo "|---|---|---|---|---|"
for case in H-N3A3 H-N6A3 I-N3A3 I-N6A3; do
    src="$top/tutorials/rotatingCylinder/$case"
    for np in 1 2 4; do
        c="$work/$case-$np"
        mkdir -p "$c"
        cp -r "$src/constant" "$src/system" "$c/"
        ln -s "$top/tutorials/rotatingCylinder/common" "$work/common" 2>/dev/null || true
        sed -i "s|#include \"../../common/|#include \"$top/tutorials/rotatingCylinder/common/|" \
            "$c/system/"* "$c/constant/demCloudProperties"
        cp "$top/tutorials/meshes/drumOGrid/system/bfcMeshDict" "$c/system/"
        echo "endTime $endTime; writeInterval $endTime;" >> "$c/system/controlDict"
        ( cd "$c" && bfcMesh > log.bfcMesh 2>&1 && demInsertParticles > log.ins 2>&1 )
        if [ "$np" = 1 ]; then
            ( cd "$c" && demParticleFoam > log.run 2>&1 )
        else
            if [ "$np" = 2 ]; then
                cat > "$c/system/decomposeParDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method simple;
coeffs { n (2 1 1); }
DICT
            fi
            ( cd "$c" && decomposePar > log.dp 2>&1 && \
              mpirun -np "$np" --oversubscribe demParticleFoam -parallel > log.run 2>&1 )
        fi
        read -r n w x < <("$DEM_PYTHON" -c "import sys; sys.path.insert(0, '$top/tests/tools')
from demLogTable import read_progress
r = read_progress(open('$c/log.run').read())[0][-1]
print(r['particles'], r['wall/sim [s/s]'], r['exchange [%]'] + ' %')")
        printf "| %s | %s | %s | %.1f | %s |\n" "$case" "$np" "$n" "$w" "$x"
    done
done
echo
echo "Machine: $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')); $endTime simulated s each."
