#!/usr/bin/python3
"""Oscillating laminar flow in the periodic bfcMesh pipe against the Womersley
solution. The pipe of hagenPoiseuille.py (R = 25 mm, cyclic ends, n = 12:
2112 cells), nu = 1e-3 m2/s, driven by the kinematic pressure gradient
G cos(omega t) (demSinusoidalPressureGradient, src/demFluid), G = 4 m/s2,
omega = 40 rad/s: Womersley number alpha = R sqrt(omega/nu) = 5. Exact
periodic solution of du/dt = G cos(omega t) + nu lap(u):

    u(r, t) = Re{ G/(i omega) [1 - J0(i^(3/2) alpha r/R)/J0(i^(3/2) alpha)] e^(i omega t) }

The run starts from rest; after 7 periods (the start-up transient, slowest mode
exp(-2.405^2 nu t/R^2), has decayed to 1e-4 of the amplitude) the velocity
of the cells along a radius is fitted over the 8th period with
a cos(omega t) + b sin(omega t) + c; amplitude and phase are compared with
the exact ones, for several time steps (first order: Euler).

Usage (from a shell with etc/bashrc sourced):
    python3 docs/verification/womersley.py [N1 N2 ...]   (steps per period, default 64 128 256 512)
Writes docs/verification/womersley.md and .png (--out DIR: into DIR instead; the long test
verification.womersley.published compares that table with the committed one).
"""
import cmath, math, os, shutil, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import verificationCommon as vc
import numpy as np

R, L, nu, G, omega = 0.025, 0.09, 1e-3, 4.0, 40.0
alpha = R * math.sqrt(omega / nu)
T = 2 * math.pi / omega
nPeriods = 8
n, nr, nz = 12, 8, 4
template = os.path.join(vc.here, 'cases', 'womersley')
meshDict = os.path.join(vc.project, 'tutorials', 'meshes', 'periodicPipeOGrid', 'system', 'bfcMeshDict')
Ns = [int(a) for a in sys.argv[1:]] or [64, 128, 256, 512]


def J0(z):
    """Bessel J0 of a complex argument, by its power series (|z| < 10 here)."""
    s, term, k = 0j, 1 + 0j, 0
    while abs(term) > 1e-17 * max(1.0, abs(s)) or k < 5:
        s += term
        k += 1
        term *= -(z * z / 4) / (k * k)
    return s


def exact_phasor(r):
    """Complex amplitude U(r) of u = Re{U e^(i omega t)}."""
    k = cmath.exp(1.5j * math.pi / 2) * alpha / R   # i^(3/2) alpha / R
    return G / (1j * omega) * (1 - J0(k * r) / J0(k * R))


def mesh(work):
    base = os.path.join(work, 'mesh')
    shutil.copytree(template, base)
    shutil.copy(meshDict, os.path.join(base, 'system', 'bfcMeshDict'))
    d = os.path.join(base, 'system', 'bfcMeshDict')
    for key, val in [('n', n), ('nr', nr), ('nz', nz)]:
        vc.set_entry(d, key, val)
    text = open(d).read().replace('maxIter          2000;', 'maxIter          20000;')
    open(d, 'w').write(text)
    vc.run(base, 'bfcMesh', '-noDecompose')
    C, V = vc.cell_geometry(base, '0')
    # the probes: the centres of the cells of the second axial layer (the
    # probe of a cell centre gives that cell's value)
    layer = np.abs(C[:, 2] - 1.5 * L / nz) < 0.25 * L / nz
    P = C[layer]
    P = P[np.argsort(np.hypot(P[:, 0], P[:, 1]))]
    return base, P


def run_case(work, base, P, N):
    case = os.path.join(work, f'N{N}')
    shutil.copytree(base, case, ignore=shutil.ignore_patterns('0.*', 'log.*'))
    dt = T / N
    cd = os.path.join(case, 'system', 'controlDict')
    vc.set_entry(cd, 'deltaT', f'{dt:.12g}')
    vc.set_entry(cd, 'endTime', f'{nPeriods * T:.12g}')
    vc.set_entry(cd, 'writeInterval', f'{nPeriods * T:.12g}')
    pts = '\n'.join(f'            ({x:.12g} {y:.12g} {z:.12g})' for x, y, z in P)
    with open(cd, 'a') as f:
        f.write('functions\n{\n    probes\n    {\n        type probes;\n        libs ("libsampling.so");\n'
                f'        timeStart {(nPeriods - 1) * T - 0.5 * dt:.12g};\n'
                '        writeControl timeStep;\n        writeInterval 1;\n        fields (U);\n'
                f'        probeLocations\n        (\n{pts}\n        );\n    }}\n}}\n')
    wall = vc.run(case, 'demPimpleFoam')
    data = np.loadtxt(os.path.join(case, 'postProcessing', 'probes', '0', 'U'),
                      converters=None, comments='#', dtype=str)
    t = data[:, 0].astype(float)
    # columns: time, then (ux uy uz) per probe with brackets
    vals = np.array([[float(s.strip('()')) for s in row[1:]] for row in data])
    uz = vals[:, 2::3]
    last = t > (nPeriods - 1) * T + 1e-9
    A = np.column_stack([np.cos(omega * t[last]), np.sin(omega * t[last]), np.ones(last.sum())])
    coef, *_ = np.linalg.lstsq(A, uz[last], rcond=None)
    # u = a cos + b sin = Re{(a - i b) e^(i omega t)}
    Uc = coef[0] - 1j * coef[1]
    r = np.hypot(P[:, 0], P[:, 1])
    Ue = np.array([exact_phasor(x) for x in r])
    scale = abs(exact_phasor(0.0))
    row = dict(N=N, dt=dt, wall=wall, r=r, Uc=Uc, Ue=Ue,
               eAmp0=(abs(Uc[0]) - abs(Ue[0])) / abs(Ue[0]),
               ePhase0=float(np.angle(Uc[0] / Ue[0])),
               eProfile=float(np.max(np.abs(Uc - Ue))) / scale,
               mean=float(np.max(np.abs(coef[2]))) / scale,
               t=t, uz0=uz[:, 0])
    print(f'N = {N:4d} (dt = {dt:.3e} s): centre amplitude error {row["eAmp0"]:+.3e}, phase error '
          f'{row["ePhase0"]:+.3e} rad, profile error {row["eProfile"]:.3e}, wall {wall:.1f} s', flush=True)
    return row


rows = []
work = tempfile.mkdtemp(prefix='demVerif-womersley.')
try:
    base, P = mesh(work)
    for N in Ns:
        rows.append(run_case(work, base, P, N))
finally:
    if not os.environ.get('DEM_KEEP_TEST_CASES'):
        shutil.rmtree(work, ignore_errors=True)


def order(key, i):
    if i == 0:
        return ''
    return f'{vc.order(abs(rows[i-1][key]), abs(rows[i][key]), rows[i-1]["dt"], rows[i]["dt"]):.2f}'


with open(os.path.join(vc.outdir, 'womersley.md'), 'w') as f:
    f.write('# Oscillating laminar pipe flow against the Womersley solution\n\n')
    f.write('Reproduce: `python3 docs/verification/womersley.py` (from a shell with `etc/bashrc` sourced).\n\n')
    f.write(f'The periodic pipe of [hagenPoiseuille.md](hagenPoiseuille.md) with n = {n} ({n*n + 4*n*nr} '
            f'cells per section, {nz} axial), nu = 1e-3 m²/s, driven by the kinematic pressure gradient '
            f'G cos(omega t), G = {G:g} m/s², omega = {omega:g} rad/s (`demSinusoidalPressureGradient`, '
            f'src/demFluid): Womersley number alpha = R sqrt(omega/nu) = {alpha:.2f}, period {T:.4f} s. '
            f'From rest for {nPeriods} periods; the velocity of the {len(P)} cells of one cross-section is '
            'fitted over the last period with a cos + b sin + c.\n\n')
    f.write('Exact: u(r, t) = Re{ G/(i omega) [1 − J0(i^(3/2) alpha r/R)/J0(i^(3/2) alpha)] e^(i omega t) } '
            f'(centre amplitude {abs(rows[0]["Ue"][0]):.6f} m/s, phase {math.degrees(np.angle(rows[0]["Ue"][0])):.2f}° '
            'against the gradient). Measured: the centre cell\'s amplitude error (relative) and phase error '
            '(rad, + = leads), the largest |U_fit(r) − U_exact(r)| over the section (complex amplitudes) / '
            '|U_exact(0)|; what is left of the start-up transient shows as the fitted mean c.\n\n')
    f.write('| steps per period | dt [s] | centre amplitude error | order | centre phase error [rad] | order | '
            'profile error | order | fitted mean / amplitude | demPimpleFoam wall time [s] |\n')
    f.write('|---|---|---|---|---|---|---|---|---|---|\n')
    for i, r in enumerate(rows):
        f.write(f'| {r["N"]} | {r["dt"]:.3e} | {r["eAmp0"]:+.3e} | {order("eAmp0", i)} | {r["ePhase0"]:+.3e} | '
                f'{order("ePhase0", i)} | {r["eProfile"]:.3e} | {order("eProfile", i)} | {r["mean"]:.1e} | '
                f'{r["wall"]:.1f} |\n')

    lead = [r['ePhase0'] / (math.pi / r['N']) for r in rows]
    pp = [vc.order(rows[i-1]['eProfile'], rows[i]['eProfile'], rows[i-1]['dt'], rows[i]['dt'])
          for i in range(1, len(rows))]
    f.write(f'\n**Verdict.** First order in the time step, as Euler-implicit time stepping should be (observed '
            f'orders of the profile error {", ".join(f"{x:.2f}" for x in pp)}). The error is mostly a phase '
            'lead: backward Euler answers the forcing e^(i omega t) with 1/((1 − e^(−i omega dt))/dt + ...) '
            '≈ 1/(i omega (1 − i omega dt/2)), a lead of omega dt/2 = pi/N; the measured centre phase error is '
            f'{min(lead):.2f}–{max(lead):.2f} times pi/N. The amplitude error tends to the spatial error of '
            'this mesh (of the order of the steady centre error at n = 12 in hagenPoiseuille.md) as dt shrinks. '
            'Steps per period below 64 were not run: on this mesh nu dt/h² must stay below about 2 '
            '(see hagenPoiseuille.md).\n')

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
fig, ax = plt.subplots(1, 3, figsize=(15, 4.3))
dts = [r['dt'] for r in rows]
ax[0].loglog(dts, [abs(r['eAmp0']) for r in rows], 'o-', label='centre amplitude')
ax[0].loglog(dts, [abs(r['ePhase0']) for r in rows], 's-', label='centre phase [rad]')
ax[0].loglog(dts, [r['eProfile'] for r in rows], '^-', label='profile (max, complex)')
ax[0].loglog(dts, [rows[0]['eProfile'] * x / dts[0] for x in dts], 'k--', label='slope 1')
ax[0].set_xlabel('dt [s]'); ax[0].set_ylabel('error'); ax[0].set_title(f'Womersley (alpha = {alpha:.1f}): error against dt')
ax[1].loglog([r['wall'] for r in rows], [r['eProfile'] for r in rows], '^-', label='profile')
ax[1].loglog([r['wall'] for r in rows], [abs(r['ePhase0']) for r in rows], 's-', label='centre phase')
ax[1].set_xlabel('demPimpleFoam wall time [s]'); ax[1].set_ylabel('error'); ax[1].set_title('error against run time')
best = rows[-1]
rr = np.linspace(0, R, 200)
for k, ph in enumerate(np.linspace(0, 2 * math.pi, 8, endpoint=False)):
    ue = [(exact_phasor(x) * cmath.exp(1j * ph)).real for x in rr]
    ax[2].plot(1e3 * rr, ue, '-', color=f'C{k}', lw=1)
    ax[2].plot(1e3 * best['r'], (best['Uc'] * np.exp(1j * ph)).real, 'o', color=f'C{k}', ms=3)
ax[2].set_xlabel('r [mm]'); ax[2].set_ylabel('u_z [m/s]')
ax[2].set_title(f'profiles at 8 phases (lines exact, dots N = {best["N"]})')
for a in ax:
    a.grid(True, which='both', alpha=0.3)
ax[0].legend(fontsize=7); ax[1].legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(vc.outdir, 'womersley.png'), dpi=110)
print('wrote womersley.md and womersley.png')
