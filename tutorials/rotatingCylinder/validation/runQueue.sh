#!/usr/bin/env bash
# The long-run campaign of docs/validation.md, one simulation at a time (the machine is
# shared by several engineers, 2 cores):
#   H-N6A3, insertion seeds 2021 (30 revolutions), 2022 and 2023 (20 revolutions);
#   LIGGGHTS 3.8 on the scene of seed 2021 (20 revolutions);
#   the end plates' friction 0.1 instead of 0.4 (seed 2021, 12 revolutions);
#   the one-way air (H-N6A3-air, seed 2021, 5 revolutions);
#   the pathlines of each run from revolution 10, and the table (collectValidation.py).
#   runQueue.sh            (each step skips what is done; ~2 h here under load)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
runs=${DEM_RUNS:-$here/../../../runs}
"$here/runLong.sh" H-N6A3 2021 base 30
[ -f "$runs/liggghts-H-N6A3-s2021/endZones.dat" ] || \
    python3 "$here/liggghts/runLiggghts.py" "$runs/H-N6A3-base-s2021/H-N6A3" "$runs/liggghts-H-N6A3-s2021" --revs 20
"$here/runLong.sh" H-N6A3 2022 base 20
"$here/runLong.sh" H-N6A3 2023 base 20
"$here/runLong.sh" H-N6A3 2021 wallMu0.1 12
"$here/runLong.sh" H-N6A3-air 2021 base 5
for r in "H-N6A3 2021 base 30" "H-N6A3 2022 base 20" "H-N6A3 2023 base 20"; do
    "$here/runLong.sh" $r pathlines
done
/usr/bin/python3 "$here/collectValidation.py" --runs "$runs" --out "$here/../../../docs/validation/drumRuns.md"
