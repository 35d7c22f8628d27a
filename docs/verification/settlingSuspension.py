#!/usr/bin/python3
"""A settling suspension in a closed box: the liquid's pressure difference
against the particles' buoyant weight, and the solid volume of the liquid
fraction against the particles' volume.

1500 spheres (d = 1 mm, 2000 kg/m3) start at rest between z = 40 and 80 mm of
a 20 x 20 x 100 mm box of still water (no-slip bottom and top, periodic in x
and y: docs/verification/cases/settlingSuspension), two-way coupled, Di Felice
drag, divided void fraction. What demPimpleFoam's equations say (p kinematic,
without the hydrostatic part; the particles get the buoyancy (m - rho V_p) g
in the DEM and what the liquid gives them, the drag and, with
pressureGradientForce, -V_p rho grad p; the liquid loses the same, cell by
cell). Integrating the liquid's z-momentum over the box (periodic sides, no
flux through the walls, no normal viscous stress at a no-slip wall) and adding
the particles' momentum equations:

    A (p_bottom - p_top) rho = W + sum_i m a_z,i + d/dt int rho alphac u_z dV
    W = N (m - rho V_p) g      (the buoyant weight of the suspended particles)

Once the particles settle steadily (a = 0, the liquid's momentum constant) the
pressure difference carries W alone, with or without the pressure-gradient
force: the physical answer (the mixture's weight in excess of the hydrostatic
one). The script runs both and checks each term.

Usage (from a shell with etc/bashrc sourced):
    python3 docs/verification/settlingSuspension.py
    python3 docs/verification/settlingSuspension.py --test   (CTest: pressureGradientForce yes,
                                                              0.15 s, asserts, no table)
Writes docs/verification/settlingSuspension.md and .png (--out DIR: into DIR instead; the long test
verification.settlingSuspension.published compares that table with the committed one).
"""
import math, os, re, shutil, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import verificationCommon as vc
import numpy as np

rho, d, rhoP, gz = 1000.0, 1e-3, 2000.0, 9.81
Vp = math.pi / 6 * d**3
m = rhoP * Vp
A = 0.02 * 0.02
template = os.path.join(vc.here, 'cases', 'settlingSuspension')
test = '--test' in sys.argv[1:]
variants = [('yes', 'on')] if test else [('no', 'off'), ('yes', 'on')]
tEnd = 0.15 if test else 0.3


def layers(C, field):
    zs = np.unique(np.round(C[:, 2], 9))
    return zs, np.array([field[np.abs(C[:, 2] - z) < 1e-9].mean() for z in zs])


results = {}
work = tempfile.mkdtemp(prefix='demVerif-suspension.')
try:
    for pgf, label in variants:
        case = os.path.join(work, f'pgf-{label}')
        shutil.copytree(template, case)
        props = os.path.join(case, 'constant', 'demCloudProperties')
        text = open(props).read()
        text = re.sub(r'(?m)^(    pressureGradientForce\s+)\S+;', r'\g<1>' + pgf + ';', text)
        open(props, 'w').write(text)
        vc.set_entry(os.path.join(case, 'system', 'controlDict'), 'endTime', f'{tEnd:g}')
        vc.run(case, 'blockMesh')
        vc.run(case, 'demInsertParticles')
        wall = vc.run(case, 'demPimpleFoam')
        ts = [(t, n) for t, n in vc.times(case) if t > 0]
        ncells = len(vc.read_internal_field(os.path.join(case, ts[0][1], 'U')))
        C, Vc = vc.cell_geometry(case, ts[-1][1])
        data = {}
        for t, n in ts:
            cl = os.path.join(case, n, 'lagrangian', 'demCloud')
            p = vc.read_internal_field(os.path.join(case, n, 'pMean'))[:, 0]
            U = vc.read_internal_field(os.path.join(case, n, 'U'), ncells)
            a = vc.read_internal_field(os.path.join(case, n, 'alphac'), ncells)[:, 0]
            X = vc.read_cloud_field(os.path.join(cl, 'x')).reshape(-1, 3)
            V = vc.read_cloud_field(os.path.join(cl, 'U')).reshape(-1, 3)
            D = vc.read_cloud_field(os.path.join(cl, 'd'))
            data[t] = dict(pMean=p, U=U, a=a, X=X, V=V, D=D)
        rows = []
        tl = [t for t, n in ts]
        for k in range(1, len(tl)):
            # the window (t0, t]: pMean is p averaged over it, the momenta are
            # those of the written fields at its ends
            t0, t = tl[k - 1], tl[k]
            s, s0 = data[t], data[t0]
            Vps = np.pi / 6 * s['D']**3
            W = np.sum((rhoP - rho) * Vps) * gz
            zs, pm = layers(C, s['pMean'])
            dp = rho * (pm[0] - pm[-1])      # bottom layer minus top layer [Pa]
            # dp/dz at the particles (mid-window positions) from the layer
            # averages: the suspension is uniform across the periodic section
            dpdz = np.gradient(pm, zs) * rho
            zmid = 0.5 * (s['X'][:, 2] + s0['X'][:, 2])
            # the pressure-gradient force on the particles (its reaction is the liquid's)
            pgTerm = np.sum(Vps * np.interp(zmid, zs, dpdz)) if pgf == 'yes' else 0.0
            acc = np.sum(rhoP * Vps * (s['V'][:, 2] - s0['V'][:, 2])) / (t - t0)
            mom = [rho * np.sum(data[tt]['a'] * data[tt]['U'][:, 2] * Vc) for tt in (t0, t)]
            fluidAcc = (mom[1] - mom[0]) / (t - t0)
            solid = float(np.sum((1 - s['a']) * Vc))
            volP = float(np.sum(Vps))
            zp = s['X'][:, 2]
            c = volP / (A * (np.percentile(zp, 99) - np.percentile(zp, 1)))
            rows.append(dict(t=t, t0=t0, N=len(Vps), W=W, Adp=A * dp, acc=acc, pg=pgTerm, fluidAcc=fluidAcc,
                             balance=(A * dp - (W + acc + fluidAcc)) / W,
                             eW=(A * dp - W) / W, c=c,
                             vs=-float(np.mean(s['V'][:, 2])), eVol=(solid - volP) / volP,
                             zmin=float(min(zp.min(), s0['X'][:, 2].min())),
                             zmax=float(max(zp.max(), s0['X'][:, 2].max()))))
        results[label] = dict(rows=rows, wall=wall, zs=zs, pm=pm * rho, tEnd=tl[-1])
        for r in rows:
            print(f'pgf {label:3s} t = {r["t"]:.2f} s: A dp = {1e3*r["Adp"]:.4f} mN, W = {1e3*r["W"]:.4f} mN '
                  f'({100*r["eW"]:+.2f} %), balance {r["balance"]:+.1e}, '
                  f'particle accel {1e3*r["acc"]:.4f} mN, pg {1e3*r["pg"]:.4f} mN, fluid accel '
                  f'{1e3*r["fluidAcc"]:.4f} mN, v_s {1e3*r["vs"]:.2f} mm/s, volume {r["eVol"]:+.1e}', flush=True)
        print(f'wall time {wall:.1f} s', flush=True)
finally:
    if not os.environ.get('DEM_KEEP_TEST_CASES'):
        shutil.rmtree(work, ignore_errors=True)


def steady(rows):
    """The write intervals once the particles settle steadily: their
    acceleration below 1 % of W, the particles clear of both walls."""
    return [r for r in rows if abs(r['acc']) < 0.01 * r['W']
            and r['zmin'] > 2 * d and r['zmax'] < 0.1 - 2 * d]


def steady_mean(rows):
    """Averages over the steady intervals (equal lengths): A dp, W, and the
    momentum rates, whose mean is the change over the whole steady period."""
    st = steady(rows)
    if not st:
        return None
    m = {k: float(np.mean([r[k] for r in st])) for k in ['Adp', 'W', 'acc', 'fluidAcc', 'pg', 'c']}
    m['n'], m['t0'], m['t1'] = len(st), st[0]['t0'], st[-1]['t']
    m['eW'] = (m['Adp'] - m['W']) / m['W']
    m['balance'] = (m['Adp'] - (m['W'] + m['acc'] + m['fluidAcc'])) / m['W']
    return m


if test:
    rows = results['on']['rows']
    m = steady_mean(rows)
    checks = [(f'steady settling reached ({m["n"] if m else 0} of {len(rows)} write intervals)',
               m is not None and m['n'] >= 4)]
    if m:
        checks.append((f'steady mean: A dp = buoyant weight within 5 % (pressureGradientForce yes): {100*m["eW"]:+.2f} %',
                       abs(m['eW']) < 0.05))
    checks += [('momentum balance of our equations within 1 % of W in every interval: max '
                f'{max(abs(r["balance"]) for r in rows):.1e}', all(abs(r['balance']) < 0.01 for r in rows)),
               ('solid volume of alphac = particle volume within 1e-9: max '
                f'{max(abs(r["eVol"]) for r in rows):.1e}', all(abs(r['eVol']) < 1e-9 for r in rows))]
    vc.finish(checks)

with open(os.path.join(vc.outdir, 'settlingSuspension.md'), 'w') as f:
    f.write('# Settling suspension in a closed box: pressure difference against buoyant weight\n\n')
    f.write('Reproduce: `python3 docs/verification/settlingSuspension.py` (from a shell with `etc/bashrc` '
            'sourced; the CTest `verification.settlingSuspension` runs the pressureGradientForce-yes case to '
            '0.15 s and asserts).\n\n')
    f.write('1500 spheres (d = 1 mm, 2000 kg/m³) start at rest between z = 40 and 80 mm of a 20 x 20 x 100 mm '
            'box of still water (no-slip bottom and top, periodic in x and y, cells 5 mm: '
            '`docs/verification/cases/settlingSuspension`), two-way coupled, Di Felice drag, divided void '
            'fraction, fluid step 1 ms; written every 10 ms.\n\n')
    f.write('What our equations give (p kinematic without the hydrostatic part; the particles get the '
            'buoyancy (m − rho V_p) g in the DEM and what the liquid gives them, the drag and, with '
            '`pressureGradientForce`, −V_p rho grad p; the liquid loses the same, cell by cell): integrating '
            'the liquid\'s z-momentum over the box and adding the particles\' equations of motion,\n\n'
            '    A (p_bottom − p_top) rho = W + Σ m a_z + d/dt ∫ rho alphac u_z dV,   W = Σ (m − rho V_p) g.\n\n'
            'Settling steadily (no accelerations), A Δp = W with or without the pressure-gradient force: '
            'the physical answer (the excess of the mixture\'s weight over the hydrostatic one).\n\n'
            'Measured, for each 10 ms write interval: Δp = difference of the layer-averaged p between the '
            'bottom and the top cell layers (both in clear liquid), p averaged over the interval '
            '(`fieldAverage`, restarted at every write: the instantaneous p carries a step-to-step response '
            'to d(alphac)/dt, as the particles\' volume moves between cells, of several W); the accelerations '
            'from the particle velocities and ∫ rho alphac u_z dV written at the interval\'s ends; the '
            'pressure-gradient force on the particles (listed, not a term of the balance: the liquid takes '
            'its reaction) from the layer averages at mid-interval positions; '
            '"balance" = (A Δp − right-hand side)/W; c = N V_p /(A x the height of the particles\' 1–99 % '
            'range); volume = (Σ (1 − alphac) V_cell − Σ V_p)/Σ V_p.\n\n')
    f.write('## Steady settling: means over the steady intervals\n\n')
    f.write('| pressureGradientForce | intervals | c | mean A Δp [mN] | W [mN] | (A Δp − W)/W | '
            'mean Σ m a_z [mN] | mean liquid momentum rate [mN] | '
            'mean Σ V_p ρ ∂p/∂z [mN] | balance | wall time [s] |\n')
    f.write('|---|---|---|---|---|---|---|---|---|---|---|\n')
    for label in [v[1] for v in variants]:
        m = steady_mean(results[label]['rows'])
        if m is None:
            f.write(f'| {label} | none | | | | | | | | | |\n')
            continue
        f.write(f'| {label} | {m["n"]} ({m["t0"]:.2f}–{m["t1"]:.2f} s) | {m["c"]:.4f} | {1e3*m["Adp"]:.4f} | '
                f'{1e3*m["W"]:.4f} | {100*m["eW"]:+.2f} % | {1e3*m["acc"]:.4f} | '
                f'{1e3*m["fluidAcc"]:.4f} | {1e3*m["pg"]:.4f} | {m["balance"]:+.1e} | '
                f'{results[label]["wall"]:.1f} |\n')
    f.write('\n')
    moff = steady_mean(results['off']['rows'])
    mon = steady_mean(results['on']['rows']) if 'on' in results else None
    if moff and mon:
        vol = max(abs(r['eVol']) for R in results.values() for r in R['rows'])
        bal = max(abs(r['balance']) for R in results.values() for r in R['rows'])
        f.write(f'**Verdict.** In every 10 ms interval the pressure difference equals the buoyant weight plus '
                f'the momentum rates to {bal:.1e} W (the momentum the particles receive is what the liquid '
                f'loses), and the liquid fraction holds the particles\' volume to {vol:.0e}. Settling '
                f'steadily, the mean of A Δp is the buoyant weight: {100*moff["eW"]:+.2f} % without, '
                f'{100*mon["eW"]:+.2f} % with the pressure-gradient force (single 10 ms intervals scatter by '
                'about ±25 %, carried by the liquid\'s momentum, which the moving void fraction stirs). '
                'Before commit 601c8dc the liquid did not take the reaction of the pressure-gradient force '
                'and, with it, A Δp was W/(1 + c), 5.8 % low, as this page showed.\n\n')
    for label in [v[1] for v in variants]:
        R = results[label]
        f.write(f'## pressureGradientForce {label} (demPimpleFoam wall time {R["wall"]:.1f} s for '
                f'{R["tEnd"]:g} s)\n\n')
        f.write('| t [s] | settling speed [mm/s] | particles z range [mm] | c | A Δp [mN] | W [mN] | '
                '(A Δp − W)/W | Σ m a_z [mN] | Σ V_p ρ ∂p/∂z [mN] | '
                'liquid momentum rate [mN] | balance | volume error |\n')
        f.write('|---|---|---|---|---|---|---|---|---|---|---|---|\n')
        st = steady(R['rows'])
        for r in R['rows']:
            mark = ' (steady)' if r in st else ''
            f.write(f'| {r["t"]:.2f}{mark} | {1e3*r["vs"]:.2f} | {1e3*r["zmin"]:.1f}–{1e3*r["zmax"]:.1f} | '
                    f'{r["c"]:.4f} | {1e3*r["Adp"]:.4f} | {1e3*r["W"]:.4f} | {100*r["eW"]:+.2f} % | '
                    f'{1e3*r["acc"]:.4f} | {1e3*r["pg"]:.4f} | '
                    f'{1e3*r["fluidAcc"]:.4f} | {r["balance"]:+.1e} | {r["eVol"]:+.1e} |\n')
        f.write('\n')

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
fig, ax = plt.subplots(1, 2, figsize=(12, 4.3))
for label, c in zip([v[1] for v in variants], ['C0', 'C1']):
    R = results[label]
    t = [r['t'] for r in R['rows']]
    ax[0].plot(t, [1e3 * r['Adp'] for r in R['rows']], 'o-', color=c, ms=3,
               label=f'A Δp, pressureGradientForce {label}')
    ax[0].plot(t, [1e3 * (r['W'] + r['acc'] + r['fluidAcc']) for r in R['rows']], 'x:', color=c,
               label=f'W + momentum rates ({label})')
    ax[1].plot(R['pm'], 1e3 * R['zs'], '-', color=c, label=f'p at t = {R["tEnd"]:g} s, pgf {label}')
R = results[variants[0][1]]
ax[0].plot([r['t'] for r in R['rows']], [1e3 * r['W'] for r in R['rows']], 'k--', label='W (buoyant weight)')
ax[0].set_xlabel('t [s]'); ax[0].set_ylabel('force [mN]'); ax[0].set_title('pressure difference x area')
ax[1].set_xlabel('layer-averaged p [Pa] (hydrostatic part excluded)'); ax[1].set_ylabel('z [mm]')
ax[1].set_title('pressure through the box')
for a in ax:
    a.grid(True, alpha=0.3); a.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(vc.outdir, 'settlingSuspension.png'), dpi=110)
print('wrote settlingSuspension.md and settlingSuspension.png')
