#!/usr/bin/env bash
# The long-run campaign of docs/validation.md, one simulation at a time (the machine is
# shared): H-N6A3 30 revolutions with 3 insertion seeds, LIGGGHTS on the scene of seed
# 2021 for 20 revolutions, the pathlines of the developed bed, then the table.
#   runQueue.sh [revolutions (30)] [LIGGGHTS revolutions (20)]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
revs=${1:-30}; ligRevs=${2:-20}
runs=${DEM_RUNS:-$here/../../../runs}
"$here/runLong.sh" H-N6A3 2021 base "$revs"
[ -f "$runs/liggghts-H-N6A3-s2021/endZones.dat" ] || \
    python3 "$here/liggghts/runLiggghts.py" "$runs/H-N6A3-base-s2021/H-N6A3" "$runs/liggghts-H-N6A3-s2021" --revs "$ligRevs"
"$here/runLong.sh" H-N6A3 2022 base "$revs"
"$here/runLong.sh" H-N6A3 2023 base "$revs"
"$here/runLong.sh" H-N6A3 2021 base "$revs" pathlines
python3 "$here/collectValidation.py" --runs "$runs" --out "$here/../../../docs/validation/drumRuns.md"
