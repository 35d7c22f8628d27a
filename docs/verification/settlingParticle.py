#!/usr/bin/python3
"""A single particle settling in still liquid (the case test
tests/demCloud/coupling/settlingParticle.sh on tests/cases/settlingBox, its
exact solution and comparison from tests/tools/settlingParticle.py): error of
the terminal velocity and of the approach to it against the fluid step and the
DEM step, with the wall time, for Schiller-Naumann and Di Felice drag.

    m dv/dt = (m - rho_f V) g - beta(v) v,   d = 0.5 mm, rho_p = 2000 kg/m3,
    water (nu = 1e-6 m2/s), one-way coupling, 0.15 s from rest

Usage (from a shell with etc/bashrc sourced):
    python3 docs/verification/settlingParticle.py
Writes docs/verification/settlingParticle.md and .png (--out DIR: into DIR instead; the long test
verification.settlingParticle.published compares that table with the committed one).
"""
import os, shutil, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import verificationCommon as vc
import settlingParticle as sp   # tests/tools, on the path through verificationCommon
import numpy as np

template = os.path.join(vc.project, 'tests', 'cases', 'settlingBox')
# (fluid step, DEM step): the fluid step at a fixed DEM step, then the DEM
# step at the test's fluid step (1 ms, DEM 0.1 ms is the case test itself)
fluidSeries = [(5e-3, 1e-4), (2.5e-3, 1e-4), (1e-3, 1e-4), (5e-4, 1e-4), (2.5e-4, 1e-4)]
demSeries = [(1e-3, 1e-3), (1e-3, 5e-4), (1e-3, 2.5e-4), (1e-3, 1e-4), (1e-3, 5e-5)]
models = ['SchillerNaumann', 'DiFelice']


def run_case(work, model, dtF, dtD):
    case = os.path.join(work, f'{model}-{dtF:g}-{dtD:g}')
    if os.path.exists(case):
        return None
    shutil.copytree(template, case)
    props = os.path.join(case, 'constant', 'demCloudProperties')
    text = open(props).read().replace('    drag            SchillerNaumann;', f'    drag            {model};')
    open(props, 'w').write(text)
    vc.set_entry(props, 'timeStep', f'{dtD:g}')
    vc.set_entry(os.path.join(case, 'system', 'controlDict'), 'deltaT', f'{dtF:g}')
    vc.run(case, 'blockMesh')
    vc.run(case, 'demInsertParticles')
    wall = vc.run(case, 'demPimpleFoam')
    r = sp.compare(case, model)
    row = dict(model=model, dtF=dtF, dtD=dtD, wall=wall, vt=r['vt'], eT=r['errTerminal'],
               eTr=r['errTransient'], rows=r['rows'])
    print(f'{model:16s} fluid dt {dtF:g} s, DEM dt {dtD:g} s: terminal error {row["eT"]:.2e}, '
          f'transient {row["eTr"]:.2e}, wall {wall:.1f} s', flush=True)
    return row


results = {m: {'fluid': [], 'dem': []} for m in models}
work = tempfile.mkdtemp(prefix='demVerif-settling.')
try:
    for model in models:
        for key, series in [('fluid', fluidSeries), ('dem', demSeries)]:
            for dtF, dtD in series:
                row = run_case(work, model, dtF, dtD)
                if row is None:   # (1 ms, 0.1 ms) is in both series
                    row = next(r for r in results[model]['fluid'] if r['dtF'] == dtF and r['dtD'] == dtD)
                results[model][key].append(row)
finally:
    if not os.environ.get('DEM_KEEP_TEST_CASES'):
        shutil.rmtree(work, ignore_errors=True)


def order(series, i, key, hkey):
    if i == 0:
        return ''
    a, b = series[i - 1], series[i]
    if a[key] <= 0 or b[key] <= 0:
        return ''
    return f'{vc.order(a[key], b[key], a[hkey], b[hkey]):.2f}'


with open(os.path.join(vc.outdir, 'settlingParticle.md'), 'w') as f:
    f.write('# A single particle settling in still liquid\n\n')
    f.write('Reproduce: `python3 docs/verification/settlingParticle.py` (from a shell with `etc/bashrc` '
            'sourced). The case, the exact solution and the comparison are those of the case test '
            '`demFluidCoupling.settlingParticle.*` (`tests/demCloud/coupling/settlingParticle.sh`, '
            '`tests/tools/settlingParticle.py`); here the fluid step and the DEM step are varied.\n\n')
    f.write('A 0.5 mm particle of density 2000 kg/m³ settles from rest in still water (nu = 1e-6 m²/s) in '
            'the closed 20 x 60 x 20 mm box of `tests/cases/settlingBox`, one-way coupling, 0.15 s. Exact: '
            'the solution of m dv/dt = (m − rho_f V) g − beta(v) v for the drag law '
            '(Schiller–Naumann: beta = 3 pi rho_f nu d (1 + 0.15 Re^0.687); Di Felice with the liquid '
            'fraction of the particle\'s 5 mm cell), by RK4 with a 1 µs step. Measured: the particle '
            'velocity at every 0.01 s; "terminal" = |v(0.15 s) − v_t| / v_t, "transient" = '
            'max over the written times of |v − v_exact| / v_t. Wall time: demPimpleFoam alone (about a second: '
            'its start-up and the writes dominate, so it says little about the steps).\n\n')
    for model in models:
        vt = results[model]['fluid'][0]['vt']
        f.write(f'## {model} (v_t = {vt:.6f} m/s)\n\n')
        for key, hkey, what in [('fluid', 'dtF', 'fluid step (DEM step 0.1 ms)'),
                                ('dem', 'dtD', 'DEM step (fluid step 1 ms)')]:
            s = results[model][key]
            f.write(f'Against the {what}:\n\n')
            f.write('| fluid step [s] | DEM step [s] | terminal error | transient error | order | wall time [s] |\n')
            f.write('|---|---|---|---|---|---|\n')
            for i, r in enumerate(s):
                f.write(f'| {r["dtF"]:g} | {r["dtD"]:g} | {r["eT"]:.2e} | {r["eTr"]:.2e} | '
                        f'{order(s, i, "eTr", hkey)} | {r["wall"]:.1f} |\n')
            f.write('\n')

    f.write('**Verdict.** ')
    for model in models:
        fs, ds = results[model]['fluid'], results[model]['dem']
        spread = max(r['eTr'] for r in ds) / min(r['eTr'] for r in ds) - 1
        pf = [vc.order(fs[i-1]['eTr'], fs[i]['eTr'], fs[i-1]['dtF'], fs[i]['dtF']) for i in range(1, len(fs))]
        f.write(f'{model}: terminal velocity to {max(r["eT"] for r in fs + ds):.0e} in every run; the transient '
                f'error falls with the fluid step (observed orders {", ".join(f"{x:.2f}" for x in pf)}) and '
                f'does not depend on the DEM step (spread {100*spread:.2g} % from {ds[0]["dtD"]:g} to '
                f'{ds[-1]["dtD"]:g} s). ')
    f.write('The drag coefficient is taken once per fluid step (at its start) and the particle relaxes with '
            'it over the DEM steps; the DEM step does not enter the error, the frozen coefficient does '
            '(first order in the fluid step, the particle\'s response time being ~10 ms).\n')

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
for model, c in zip(models, ['C0', 'C1']):
    for key, hkey, m, lab in [('fluid', 'dtF', 'o-', 'fluid step'), ('dem', 'dtD', 's--', 'DEM step')]:
        s = results[model][key]
        ax[0].loglog([r[hkey] for r in s], [r['eTr'] for r in s], m, color=c, label=f'{model}, {lab}')
        ax[1].loglog([r['wall'] for r in s], [r['eTr'] for r in s], m, color=c, label=f'{model}, {lab}')
    r = results[model]['fluid'][2]
    ts, vs = sp.exact(model)
    ax[2].plot(ts, vs, '-', color=c, lw=1, label=f'{model}, exact')
    ax[2].plot([t for t, v, ve in r['rows']], [v for t, v, ve in r['rows']], 'o', color=c, ms=4,
               label=f'{model}, demPimpleFoam (1 ms / 0.1 ms)')
ax[0].set_xlabel('step [s]'); ax[0].set_ylabel('max |v - v_exact| / v_t')
ax[0].set_title('transient error against the step')
ax[1].set_xlabel('demPimpleFoam wall time [s]'); ax[1].set_ylabel('max |v - v_exact| / v_t')
ax[1].set_title('transient error against run time')
ax[2].set_xlabel('t [s]'); ax[2].set_ylabel('settling velocity [m/s]'); ax[2].set_title('approach to v_t')
for a in ax:
    a.grid(True, which='both', alpha=0.3); a.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(vc.outdir, 'settlingParticle.png'), dpi=110)
print('wrote settlingParticle.md and settlingParticle.png')
