"""A 0.5 mm particle of specific gravity 2 settling from rest in still water
(tests/cases/settlingBox): the exact solution of

    m dv/dt = (m - rho_f V) g - beta(v) v

for the case's drag law, and the comparison of a finished run with it. Used by
tests/demCloud/coupling/settlingParticle.sh (the case test) and by
docs/verification/settlingParticle.py (error against the steps and run time).

    python3 settlingParticle.py <case> [SchillerNaumann|DiFelice]
        prints the comparison, exits 1 when it is outside the test's tolerances
"""
import functools, os, sys
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foamFieldIO import read_cloud_field  # noqa: E402

d, rp, rf, nu, g = 5e-4, 2000.0, 1000.0, 1e-6, 9.81
V = np.pi / 6 * d**3
m = rp * V
cellVolume = 0.005**3          # the particle's cell in settlingBox (DiFelice's alpha)

# the case test's tolerances
tolTerminal, tolTransient = 1e-8, 6e-3    # measured: 2.8e-9 and 3.9e-3 (docs/coupling.md)


def beta(v, model):
    Re = d * abs(v) / nu
    if model == 'SchillerNaumann':
        return 3 * np.pi * rf * nu * d * (1 + 0.15 * Re**0.687)
    # Di Felice with the liquid fraction of the particle's 5 mm cell
    a = 1 - V / cellVolume
    Re = max(a * Re, 1e-12)
    chi = 3.7 - 0.65 * np.exp(-0.5 * (1.5 - np.log10(Re))**2)
    return 0.5 * rf * (0.63 + 4.8 / np.sqrt(Re))**2 * np.pi * d * d / 4 * a**(2 - chi) * abs(v)


@functools.lru_cache(maxsize=None)
def exact(model, tEnd=0.15, n=150000):
    """Times and settling speeds of the exact solution (RK4, small step)."""
    def rhs(v):
        return (m - rf * V) * g / m - beta(v, model) * v / m
    ts = np.linspace(0, tEnd, n + 1)
    vs = np.zeros_like(ts)
    for k in range(1, len(ts)):
        h = ts[k] - ts[k - 1]
        v = vs[k - 1]
        k1 = rhs(v); k2 = rhs(v + h / 2 * k1); k3 = rhs(v + h / 2 * k2); k4 = rhs(v + h * k3)
        vs[k] = v + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return ts, vs


def compare(case, model):
    """The run's settling speed at every written time against the exact one:
    dict with the rows (t, v, v_exact), v_t, the terminal-velocity error and
    the largest transient error, both relative to v_t."""
    ts, vs = exact(model)
    vt = vs[-1]
    times = []
    for t in os.listdir(case):
        try:
            if float(t) > 0:
                times.append((float(t), t))
        except ValueError:
            pass
    rows, err = [], 0.0
    for t, name in sorted(times):
        U = read_cloud_field(os.path.join(case, name, 'lagrangian', 'demCloud', 'U')).reshape(-1, 3)
        vsim = -U[0, 1]
        vex = float(np.interp(t, ts, vs))
        err = max(err, abs(vsim - vex) / vt)
        rows.append((t, vsim, vex))
    return dict(rows=rows, vt=vt, errTerminal=abs(rows[-1][1] - vt) / vt, errTransient=err,
                ts=ts, vs=vs)


if __name__ == '__main__':
    case, model = sys.argv[1], (sys.argv[2] if len(sys.argv) > 2 else 'SchillerNaumann')
    r = compare(case, model)
    for t, v, vex in r['rows']:
        print(f't = {t:5.3f} s: v = {v:.6f} m/s, exact {vex:.6f} m/s')
    print(f'terminal velocity ({model}) {r["vt"]:.6f} m/s, computed {r["rows"][-1][1]:.6f} m/s '
          f'(error {r["errTerminal"]:.1e}, tolerance {tolTerminal:g}); max |v - v_exact| / v_terminal = '
          f'{r["errTransient"]:.2e} (tolerance {tolTransient:g})')
    ok = r['errTransient'] < tolTransient and r['errTerminal'] < tolTerminal
    print('PASS' if ok else 'FAIL')
    sys.exit(0 if ok else 1)
