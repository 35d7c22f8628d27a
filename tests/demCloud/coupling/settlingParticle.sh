#!/usr/bin/env bash
# Case test (demPimpleFoam, one-way): a 0.5 mm particle of specific gravity 2 settles from
# rest in still water. Its velocity at every written time must follow the solution of
#     m dv/dt = (m - rho_f V) g - beta(v) v,   beta = 3 pi rho_f nu d (1 + 0.15 Re^0.687)
# (Schiller-Naumann, Re = d v / nu), and reach the terminal velocity of that law. The drag
# coefficient is taken at the start of each 1 ms fluid step (the particle relaxes with it
# over the DEM steps): a first-order lag of about 0.4 % of v_t while the particle
# accelerates (response time ~ 10 ms); the terminal velocity itself agrees to 1e-6.
#   settlingParticle.sh [drag model]    (SchillerNaumann, or DiFelice: alpha = 1)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../../../etc/bashrc"
model=${1:-SchillerNaumann}
work=$(mktemp -d "${TMPDIR:-/tmp}/demTest-settling-XXXXXX")
trap '[ -n "${DEM_KEEP_TEST_CASES:-}" ] || rm -rf "$work"' EXIT
c="$work/case"
cp -r "$DEM_PROJECT_DIR/tests/cases/settlingBox" "$c"
sed -i "s/    drag            SchillerNaumann;/    drag            $model;/" "$c/constant/demCloudProperties"
for app in blockMesh demInsertParticles demPimpleFoam; do
    ( cd "$c" && $app > log.$app 2>&1 ) || { echo "FAIL: $app"; tail -20 "$c/log.$app"; exit 1; }
done
"$DEM_PYTHON" - "$c" "$model" <<'PY'
import sys, os, glob
sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np
from foamFieldIO import read_cloud_field
case, model = sys.argv[1], sys.argv[2]
d, rp, rf, nu, g = 5e-4, 2000.0, 1000.0, 1e-6, 9.81
V = np.pi / 6 * d**3
m = rp * V
def beta(v):
    Re = d * abs(v) / nu
    if model == "SchillerNaumann":
        return 3 * np.pi * rf * nu * d * (1 + 0.15 * Re**0.687)
    # Di Felice with the liquid fraction of the particle's 5 mm cell
    a = 1 - V / 0.005**3
    Re = max(a * Re, 1e-12)
    chi = 3.7 - 0.65 * np.exp(-0.5 * (1.5 - np.log10(Re))**2)
    return 0.5 * rf * (0.63 + 4.8 / np.sqrt(Re))**2 * np.pi * d * d / 4 * a**(2 - chi) * abs(v)
def rhs(v):
    return (m - rf * V) * g / m - beta(v) * v / m
# the exact solution, by RK4 with a small step
ts = np.linspace(0, 0.15, 150001)
vs = np.zeros_like(ts)
for k in range(1, len(ts)):
    h = ts[k] - ts[k - 1]; v = vs[k - 1]
    k1 = rhs(v); k2 = rhs(v + h / 2 * k1); k3 = rhs(v + h / 2 * k2); k4 = rhs(v + h * k3)
    vs[k] = v + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
vt = vs[-1]
times = sorted(float(t) for t in os.listdir(case) if t.replace('.', '', 1).isdigit() and float(t) > 0)
err = 0.0
for t in times:
    tn = ("%g" % t)
    U = read_cloud_field(f"{case}/{tn}/lagrangian/demCloud/U").reshape(-1, 3)
    vsim = -U[0, 1]
    vex = np.interp(t, ts, vs)
    err = max(err, abs(vsim - vex) / vt)
    print(f"t = {t:5.3f} s: v = {vsim:.6f} m/s, exact {vex:.6f} m/s")
errT = abs(vsim - vt) / vt
print(f"terminal velocity ({model}) {vt:.6f} m/s, computed {vsim:.6f} m/s (error {errT:.1e}, "
      f"tolerance 1e-4); max |v - v_exact| / v_terminal = {err:.2e} (tolerance 6e-3)")
ok = err < 6e-3 and errT < 1e-4
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
