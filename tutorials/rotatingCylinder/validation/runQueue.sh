#!/usr/bin/env bash
# The run campaign of docs/validation.md, one simulation at a time (the machine is shared
# by several engineers, 2 cores, load 6-7: a simulated second cost 30-130 s of wall time):
#   H-N6A3, insertion seeds 2021 (30 revolutions), 2022 and 2023 (10 revolutions);
#   LIGGGHTS 3.8 on the scene of seed 2021 (10 revolutions);
#   the end plates' friction 0.1 instead of 0.4 (seed 2021, 10 revolutions);
#   H-N6A3 in air, one-way coupled (H-N6A3-air, seed 2021, 5 revolutions: ~5x the cost);
#   I-N3A3, H-N3A3, I-N6A3 (seed 2021, 10 revolutions); seeds 2022, 2023 on to 20;
#   the pathlines of each run from revolution 10, or from half-way, and the tables.
#   runQueue.sh            (each step skips what is done)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
runs=${DEM_RUNS:-$here/../../../runs}
"$here/runLong.sh" H-N6A3 2021 base 30
[ -f "$runs/liggghts-H-N6A3-s2021/endZones.dat" ] || \
    python3 "$here/liggghts/runLiggghts.py" "$runs/H-N6A3-base-s2021/H-N6A3" "$runs/liggghts-H-N6A3-s2021" --revs 10
"$here/runLong.sh" H-N6A3 2022 base 10
"$here/runLong.sh" H-N6A3 2023 base 10
"$here/runLong.sh" H-N6A3 2021 wallMu0.1 10
"$here/runLong.sh" H-N6A3-air 2021 base 5
for c in I-N3A3 H-N3A3 I-N6A3; do
    "$here/runLong.sh" $c 2021 base 10
done
for r in "H-N6A3 2021 base 30" "H-N6A3 2022 base 10" "H-N6A3 2023 base 10" "H-N6A3 2021 wallMu0.1 10" \
         "I-N3A3 2021 base 10" "H-N3A3 2021 base 10" "I-N6A3 2021 base 10"; do
    "$here/runLong.sh" $r pathlines
done
"$here/runLong.sh" H-N6A3 2022 base 20
"$here/runLong.sh" H-N6A3 2023 base 20
for w in "5 10" "10 30"; do
    set -- $w
    /usr/bin/python3 "$here/collectValidation.py" --runs "$runs" --from-rev "$1" --to-rev "$2" \
        --out "$here/../../../docs/validation/drumRuns_rev$1-$2.md"
done
/usr/bin/python3 "$here/plotCompare.py" --runs "$runs" -o "$here/../../../docs/validation/H-N6A3_runs.png"
