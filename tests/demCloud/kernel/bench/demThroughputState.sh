#!/usr/bin/env bash
# The benchmark driver's shared start (issue 12): demThroughput -save / -start, on which
# bench/demThroughput/demThroughput.py --settle rests (every code's runs begin from the
# state our kernel saved).
#   - the round trip is exact: a saved state started again and saved at once is the same
#     file byte for byte (17 digits; positions, velocities and spins);
#   - a run from the state is the same run each time, and moves the bed;
#   - the peers' data file holds the saved positions, velocities and spins;
#   - a state of another size, a missing file, a malformed line and -ids shuffled with
#     -start are refused with a message that names the file.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../../../.." && pwd)
. "$top/etc/bashrc"
exe=$(command -v demThroughput) || { echo "FAIL: demThroughput not built (./Allwmake)"; exit 1; }
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-throughputState-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
run() { "$exe" "$@" > out.log 2>&1 || { tail -5 out.log; fail "demThroughput $* exited $?"; }; }

run -n 300 -warmup 0 -steps 300 -save a.state
[ "$(head -1 a.state | cut -d' ' -f1-3)" = "demThroughput state 300" ] || fail "header of a.state: $(head -1 a.state)"
[ "$(wc -l < a.state)" -eq 301 ] || fail "a.state has $(wc -l < a.state) lines, not 301"
run -n 300 -warmup 0 -steps 0 -start a.state -save b.state
cmp -s a.state b.state || fail "the round trip -save, -start, -save changed the state"
run -n 300 -warmup 0 -steps 200 -start a.state -save c1.state
run -n 300 -warmup 0 -steps 200 -start a.state -save c2.state
cmp -s c1.state c2.state || fail "two runs from the same state differ"
cmp -s a.state c1.state && fail "200 steps from the state left it unchanged"

# the peers' scene: the state's values in the data file (17 digits: the same doubles)
mkdir peers
run -n 300 -warmup 0 -steps 0 -start a.state -liggghts peers
"${DEM_PYTHON:-python3}" - a.state peers/particles.data <<'PY' || fail "the state file or the peers' particles.data does not hold the saved doubles"
import sys
state = [l.split() for l in open(sys.argv[1]).read().splitlines()[1:]]
data = open(sys.argv[2]).read()
atoms = data.split("Atoms\n\n")[1].split("\n\nVelocities")[0].splitlines()
vel = data.split("Velocities\n\n")[1].strip().splitlines()
assert len(atoms) == len(state) == len(vel), (len(atoms), len(state), len(vel))
for s, a, v in zip(state, atoms, vel):
    a, v = a.split(), v.split()
    assert a[0] == s[0] and v[0] == s[0], (a[0], v[0], s[0])
    # x y z (after id, type, diameter, density); vx vy vz wx wy wz
    assert [float(q) for q in a[4:7]] == [float(q) for q in s[1:4]], (a, s)
    assert [float(q) for q in v[1:7]] == [float(q) for q in s[4:10]], (v, s)
# the state holds every double exactly: each number is its own %.17g form (a file with
# fewer digits would not start the peers and ours from the run's state)
short = [q for l in state for q in l[1:] if "%.17g" % float(q) != q]
assert not short, "numbers not written with 17 digits, e.g. %s" % short[:3]
# the settled bed spins: the spins must have reached the peers
assert any(float(q) != 0 for l in vel for q in l.split()[4:7])
print("particles.data: %d particles, positions, velocities and spins as saved" % len(state))
PY

refused() {   # expected message part, then the driver's options
    local what=$1; shift
    if "$exe" "$@" > bad.log 2>&1; then fail "demThroughput $* was accepted"; fi
    grep -q -- "$what" bad.log || { cat bad.log; fail "demThroughput $*: no message with '$what'"; }
}
refused "-start a.state: the state of 300 particles" -n 301 -start a.state
refused "-start missing.state: cannot open" -n 300 -start missing.state
sed '5s/.*/5 1 2 3/' a.state > short.state
refused "-start short.state: line 5" -n 300 -start short.state
echo "not a state" > other.state
refused "-start other.state: not a state file" -n 300 -start other.state
refused "only with -ids lattice" -n 300 -start a.state -ids shuffled
echo "PASS: demThroughput -save/-start: exact round trip, reproducible runs, the peers' scene, refusals"
