#!/usr/bin/env bash
# Case test of the solver's progress table (issue 16): the shaken demBox (300 particles)
# written every 2 ms for 0.05 s (25 writes), serially or on N processors. Asserts, on the
# rows read back by their header (tests/tools/demLogTable.py):
#   - one aligned row per write, times 0.002 .. 0.05, steps proportional to time, particles 300
#     (summed over the processors), contacts and kinetic energy numbers;
#   - the header before row 1 and again before row 21;
#   - numbers at no more than 6 significant digits, ETA as h:mm:ss ending at 0:00:00;
#   - wall/sim x 0.05 s consistent with the run's ClockTime;
#   - exchange [%] "-" in serial; a number in (0, 100) and the migrations and rebuilds
#     columns and the particle imbalance (max/mean over processors, >= 1) in parallel;
#   - no line with a 10+ digit mantissa (the raw 17-digit line is gone).
#   progressTable.sh [N]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
DEM_TEST_TOP=$(cd "$here/../../../.." && pwd)
. "$here/../demCaseSetup.sh"
np=${1:-1}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-progress-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT

c="$work/box"
demBoxCase "$c" 0.05 0.002
sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $np;/; s/n           (2 2 1);/n           ($np 1 1);/" \
    "$c/system/decomposeParDict"
runIn "$c" blockMesh
runIn "$c" demInsertParticles
[ "$np" -gt 1 ] && runIn "$c" decomposePar
runOn "$c" "$np" demParticleFoam
sed -n '/^demCloud |/p' "$c/log.demParticleFoam" | head -4

"$DEM_PYTHON" - "$c/log.demParticleFoam" "$np" <<'PY'
import os, re, sys
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
from demLogTable import read_progress
text = open(sys.argv[1]).read()
np_ = int(sys.argv[2])
fails = []
def check(ok, msg):
    if not ok:
        fails.append(msg)
rows, headers = read_progress(text)
check(len(rows) == 25, "%d rows, expected 25 (one per write)" % len(rows))
check([i for i, _ in headers] == [0, 21], "headers at table lines %s, expected [0, 21]"
      % [i for i, _ in headers])
want = ["Time", "steps", "particles", "contacts", "kinetic [J]", "wall/sim [s/s]", "ETA",
        "exchange [%]"] + (["migrations", "rebuilds", "imbalance"] if np_ > 1 else [])
check(list(rows[0]) == want if rows else False, "columns %s" % (list(rows[0]) if rows else None))
def sigDigits(s):
    m = re.match(r"^-?(\d+)(?:\.(\d*))?(?:e[-+]\d+)?$", s)
    if not m:
        return None
    digits = (m.group(1) + (m.group(2) or "")).lstrip("0")
    return len(digits)
for k, r in enumerate(rows):
    t = 0.002*(k + 1)
    check(abs(float(r["Time"]) - t) < 1e-12, "row %d: time %s, expected %g" % (k, r["Time"], t))
    check(int(r["steps"]) == (k + 1)*int(rows[0]["steps"]) > 0, "row %d: steps %s" % (k, r["steps"]))
    check(int(r["particles"]) == 300, "row %d: particles %s" % (k, r["particles"]))
    check(int(r["contacts"]) >= 0, "row %d: contacts %s" % (k, r["contacts"]))
    for col in ("Time", "kinetic [J]", "wall/sim [s/s]"):
        n = sigDigits(r[col])
        check(n is not None and n <= 6, "row %d: %s = %s: not a number of <= 6 digits" % (k, col, r[col]))
    check(float(r["kinetic [J]"]) > 0, "row %d: kinetic energy %s" % (k, r["kinetic [J]"]))
    check(re.match(r"^\d+:[0-5]\d:[0-5]\d$", r["ETA"]) is not None, "row %d: ETA %s" % (k, r["ETA"]))
    if np_ > 1:
        x = float(r["exchange [%]"])
        check(0 < x < 100 and sigDigits(r["exchange [%]"]) <= 4, "row %d: exchange %s" % (k, r["exchange [%]"]))
        check(int(r["migrations"]) >= 0 and int(r["rebuilds"]) > 0, "row %d: %s %s"
              % (k, r["migrations"], r["rebuilds"]))
        check(1 <= float(r["imbalance"]) <= np_, "row %d: imbalance %s" % (k, r["imbalance"]))
    else:
        check(r["exchange [%]"] == "-", "row %d: serial exchange %s" % (k, r["exchange [%]"]))
if rows:
    check(rows[-1]["ETA"] == "0:00:00", "last ETA %s" % rows[-1]["ETA"])
    # wall/sim x simulated time: the run's wall time after set-up, at most its ClockTime
    # (whole seconds)
    clock = [float(x) for x in re.findall(r"ClockTime = ([0-9.e+-]+) s", text)]
    check(bool(clock), "no ClockTime in the log")
    if clock:
        est = float(rows[-1]["wall/sim [s/s]"])*0.05
        check(0 < est <= clock[-1] + 1, "wall/sim x 0.05 s = %g s, ClockTime %g s" % (est, clock[-1]))
    if np_ > 1:
        check(int(rows[-1]["migrations"]) >= 10, "only %s migrations" % rows[-1]["migrations"])
long_ = [l for l in text.splitlines() if re.search(r"\d\.\d{10,}", l) and "demCloud" in l]
check(not long_, "raw long numbers in the log: %s" % long_[:2])
for f in fails:
    print("FAIL:", f)
print("%d rows, %d headers: %s" % (len(rows), len(headers), "FAIL" if fails else "PASS"))
sys.exit(1 if fails else 0)
PY
