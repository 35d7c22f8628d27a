#!/usr/bin/python3
"""Laminar Hagen-Poiseuille flow in the periodic bfcMesh pipe (the O-grid of
tutorials/meshes/periodicPipeOGrid: R = 25 mm, L = 90 mm, cyclic ends),
demPimpleFoam without particles (alphac = 1), driven by a fixed kinematic
pressure gradient G (demOscillatingPressureGradient with a switch velocity
that is never reached). Exact steady solution:

    u(r) = G (R^2 - r^2) / (4 nu),   Q = pi G R^4 / (8 nu)

nu = 1e-3 m2/s, G = 0.64 m/s2: u(0) = 0.1 m/s, Re = u(0) D / nu = 5. The run
starts from rest and goes to t = 2.5 s (4 viscous times R^2/nu: the slowest
start-up mode has decayed to 1e-10). For each refinement the script writes the
errors of the flow rate, the centre velocity and the profile, the observed
order and the wall time (docs/verification/hagenPoiseuille.md, .png).

Usage (from a shell with etc/bashrc sourced):
    python3 docs/verification/hagenPoiseuille.py [n1 n2 ...]
        (default n = 6 12 24 cells per side of the central square; 2n/3
         radial, 4 axial)
    python3 docs/verification/hagenPoiseuille.py --test [n1 n2 ...]
        (CTest: asserts the bounds below, writes no table)
    --out DIR: the table and figure into DIR, not docs/verification (the long
    test verification.hagenPoiseuille.published compares it with the committed one)
"""
import math, os, shutil, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import verificationCommon as vc
vc.reexec_with_numpy()
import numpy as np

R, L, nu, G = 0.025, 0.09, 1e-3, 0.64
uc = G * R**2 / (4 * nu)
Qex = math.pi * G * R**4 / (8 * nu)
template = os.path.join(vc.here, 'cases', 'hagenPoiseuille')
meshDict = os.path.join(vc.project, 'tutorials', 'meshes', 'periodicPipeOGrid', 'system', 'bfcMeshDict')

args = sys.argv[1:]
test = '--test' in args
ns = [int(a) for a in args if a != '--test'] or ([6, 12] if test else [6, 12, 24])


def run_case(work, n):
    nr, nz = max(2, (2 * n) // 3), 4
    case = os.path.join(work, f'n{n}')
    shutil.copytree(template, case)
    shutil.copy(meshDict, os.path.join(case, 'system', 'bfcMeshDict'))
    d = os.path.join(case, 'system', 'bfcMeshDict')
    vc.set_entry(d, 'n', n)
    vc.set_entry(d, 'nr', nr)
    vc.set_entry(d, 'nz', nz)
    text = open(d).read().replace('maxIter          2000;', 'maxIter          20000;')
    open(d, 'w').write(text)
    # the PISO loop on this mesh is stable only for nu dt/h^2 below about 2
    # (an explicit part of the viscous term, see the .md): dt ~ h^2
    dt = 0.01 * (6.0 / n)**2
    vc.set_entry(os.path.join(case, 'system', 'controlDict'), 'deltaT', f'{dt:.6g}')
    tMesh = vc.run(case, 'bfcMesh', '-noDecompose')
    tRun = vc.run(case, 'demPimpleFoam')
    (t1, n1), (t2, n2) = vc.times(case)[-2:]
    C, V = vc.cell_geometry(case, n2)
    U = vc.read_internal_field(os.path.join(case, n2, 'U'))
    Uhalf = vc.read_internal_field(os.path.join(case, n1, 'U'))
    r = np.hypot(C[:, 0], C[:, 1])
    uex = G * (R**2 - r**2) / (4 * nu)
    du = U[:, 2] - uex
    # sum u V / L is the flow rate of a fully developed flow
    Q = float(np.sum(U[:, 2] * V)) / L
    centre = r <= r.min() * (1 + 1e-6)
    row = dict(n=n, nr=nr, dt=dt, steps=round(2.5 / dt), cells=len(V), h=2 * R / (2 * n + 2 * nr),
               eQ=abs(Q - Qex) / Qex,
               ec=float(np.max(np.abs(du[centre]))) / uc,
               emax=float(np.max(np.abs(du))) / uc,
               eL2=float(np.sqrt(np.sum(du**2 * V) / np.sum(V))) / uc,
               eVol=abs(np.sum(V) - math.pi * R**2 * L) / (math.pi * R**2 * L),
               change=float(np.max(np.abs(U[:, 2] - Uhalf[:, 2]))) / uc,
               cross=float(np.max(np.hypot(U[:, 0], U[:, 1]))) / uc,
               tMesh=tMesh, tRun=tRun)
    # what is left of the start-up transient: its slowest mode decays as
    # exp(-j0^2 nu t/R^2), so the change over the last interval bounds it
    decay = math.exp(-2.4048**2 * nu * (t2 - t1) / R**2)
    row['steady'] = row['change'] * decay / (1 - decay)
    print(f'n = {n:3d}: {row["cells"]:6d} cells, flow rate error {row["eQ"]:.3e}, centre '
          f'{row["ec"]:.3e}, max {row["emax"]:.3e}, L2 {row["eL2"]:.3e}, '
          f'run {tRun:.1f} s (mesh {tMesh:.1f} s)', flush=True)
    return row


rows = []
work = tempfile.mkdtemp(prefix='demVerif-hagenPoiseuille.')
try:
    for n in ns:
        rows.append(run_case(work, n))
finally:
    if not os.environ.get('DEM_KEEP_TEST_CASES'):
        shutil.rmtree(work, ignore_errors=True)


def order(key, i):
    if i == 0:
        return ''
    return f'{vc.order(rows[i-1][key], rows[i][key], rows[i-1]["h"], rows[i]["h"]):.2f}'


if test:
    # the coarse pair: second order within a margin, steady, no cross flow
    ok = True
    checks = [('flow rate error at n = 6 < 3e-2', rows[0]['eQ'] < 3e-2),
              ('L2 profile error at n = 6 < 1.5e-2', rows[0]['eL2'] < 1.5e-2),
              ('steady: start-up transient left < 1e-8 u(0)', all(r['steady'] < 1e-8 for r in rows)),
              ('cross flow < 1e-4 u(0)', all(r['cross'] < 1e-4 for r in rows))]
    if len(rows) > 1:
        p = vc.order(rows[0]['eQ'], rows[1]['eQ'], rows[0]['h'], rows[1]['h'])
        checks.append((f'observed order of the flow rate error {p:.2f} in (1.7, 2.5)', 1.7 < p < 2.5))
    for what, good in checks:
        print(('ok   ' if good else 'FAIL ') + what)
        ok = ok and good
    print('PASS' if ok else 'FAIL')
    sys.exit(0 if ok else 1)

with open(os.path.join(vc.outdir, 'hagenPoiseuille.md'), 'w') as f:
    f.write('# Laminar Hagen-Poiseuille flow in the bfcMesh pipe\n\n')
    f.write('Reproduce: `python3 docs/verification/hagenPoiseuille.py` (from a shell with `etc/bashrc` '
            'sourced; the CTest `verification.hagenPoiseuille` runs n = 6, 12 and asserts the bounds).\n\n')
    f.write('Periodic pipe of `tutorials/meshes/periodicPipeOGrid` (R = 25 mm, L = 90 mm, cyclic ends), '
            'n cells per side of the central square, 2n/3 radial, 4 axial; demPimpleFoam without particles '
            '(alphac = 1), fixed kinematic pressure gradient G = 0.64 m/s² '
            '(`demOscillatingPressureGradient`, switch velocity never reached), nu = 1e-3 m²/s, '
            'from rest to t = 2.5 s (4 R²/nu) with dt = 0.01 (6/n)² s (Euler, linear, PISO 2 correctors, '
            '1 non-orthogonal corrector).\n\n')
    f.write('Exact: u(r) = G (R² − r²)/(4 nu) (u(0) = 0.1 m/s, Re = 5), Q = pi G R⁴/(8 nu). '
            'Measured: flow rate Q = Σ u_z V / L; centre = the cells nearest the axis, |u − u(r)| / u(0) '
            'at their centres; max and volume-weighted L2 of u − u(r) over all cells, / u(0). '
            'Mesh volume error for reference (the polygonal wall). h = D/(2n + 2 nr).\n\n')
    f.write('| n | cells | h [mm] | flow rate error | order | centre error | order | max error | L2 error | order | '
            'volume error | demPimpleFoam wall time [s] | bfcMesh [s] |\n')
    f.write('|---|---|---|---|---|---|---|---|---|---|---|---|---|\n')
    for i, r in enumerate(rows):
        f.write(f'| {r["n"]} | {r["cells"]} | {1e3*r["h"]:.3f} | {r["eQ"]:.3e} | {order("eQ", i)} | '
                f'{r["ec"]:.3e} | {order("ec", i)} | {r["emax"]:.3e} | {r["eL2"]:.3e} | {order("eL2", i)} | '
                f'{r["eVol"]:.2e} | {r["tRun"]:.1f} | {r["tMesh"]:.1f} |\n')
    f.write('\nSteady state: the largest change of u_z over the last 1.25 s is '
            f'{max(r["change"] for r in rows):.1e} u(0), so what is left of the start-up transient '
            f'(slowest mode exp(−2.405² nu t/R²)) is below {max(r["steady"] for r in rows):.1e} u(0); '
            f'the largest cross-flow speed '
            f'{max(r["cross"] for r in rows):.1e} u(0).\n')
    p = [vc.order(rows[i-1]['eQ'], rows[i]['eQ'], rows[i-1]['h'], rows[i]['h']) for i in range(1, len(rows))]
    ratio = [r['eQ'] / r['eVol'] for r in rows]
    f.write(f'\n**Verdict.** Second order in the mesh size for every measure (observed orders of the flow-rate '
            f'error {", ".join(f"{x:.2f}" for x in p)}). The flow-rate error is {min(ratio):.2f}–{max(ratio):.2f} '
            'times the relative volume error of the mesh: most of it is the polygonal wall (the faces are chords '
            'of the circle, so the section is slightly smaller than pi R² and Q ~ R⁴). The run time grows like '
            'cells x steps ~ n⁴ because the time step has to shrink like h².\n\n'
            '**Time-step limit (found here).** With dt = 0.05 s at n = 6 (nu dt/h² = 8) and dt = 0.01 s at n = 12 '
            '(nu dt/h² = 6.4) the run diverges: a cross-flow mode, seeded at the cyclic ends (round-off, the '
            'cell centres of the end layers differ by ~2 µm), grows until the pressure solver fails. pimpleFoam '
            'of OpenFOAM v1912 on the same mesh and case does the same, so it is not demPimpleFoam\'s weighting; '
            'with 4 axial cells it happens, with one axial cell not. nu dt/h² = 1.6 (the dt used here) is '
            'stable. The Euler-implicit viscous term should not need this: the explicit part of the laminar '
            'stress (div(nuEff dev2(T(grad U)))) and the PISO loop are the suspects; not investigated further.\n')

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
h = np.array([r['h'] for r in rows]) * 1e3
for key, lab, m in [('eQ', 'flow rate', 'o-'), ('ec', 'centre velocity', 's-'), ('eL2', 'profile (L2)', '^-'),
                    ('emax', 'profile (max)', 'v-')]:
    a1.loglog(h, [r[key] for r in rows], m, label=lab)
    a2.loglog([r['tRun'] for r in rows], [r[key] for r in rows], m, label=lab)
a1.loglog(h, rows[0]['eQ'] * (h / h[0])**2, 'k--', label='slope 2')
a1.set_xlabel('h = D/(2n + 2nr) [mm]'); a1.set_ylabel('relative error')
a1.set_title('Hagen-Poiseuille: error against mesh size')
a1.grid(True, which='both', alpha=0.3); a1.legend(fontsize=8)
a2.set_xlabel('demPimpleFoam wall time [s] (250 (n/6)² steps)'); a2.set_ylabel('relative error')
a2.set_title('error against run time')
a2.grid(True, which='both', alpha=0.3); a2.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(vc.outdir, 'hagenPoiseuille.png'), dpi=110)
print('wrote hagenPoiseuille.md and hagenPoiseuille.png')
